// pqmesh info reports every file of ../shared/data as SOURCES.md describes it.
#include "CommandRunner.h"
#include "SharedData.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace pqmesh
{
namespace
{

TEST(PqmeshSharedData, InfoMatchesSources)
{
  for (const testing::SharedDataFile& file : testing::SharedDataFiles())
  {
    SCOPED_TRACE(file.Name);
    const auto result =
      testing::RunPqmesh("info --json '" + testing::SharedDataPath(file.Name) + "'");
    ASSERT_EQ(result.Code, 0) << result.Err;
    const nlohmann::json info = nlohmann::json::parse(result.Out);
    EXPECT_EQ(info["points"], file.Points);
    EXPECT_EQ(info["faces"], file.Faces);
    EXPECT_EQ(info["faceSizes"][std::to_string(file.FaceSize)], file.Faces);
    EXPECT_EQ(info["boundaryLoops"], file.BoundaryLoops);
    EXPECT_EQ(info["genus"], file.Genus);
    EXPECT_EQ(info["components"], 1);
    EXPECT_EQ(info["closed"], file.BoundaryLoops == 0);
    EXPECT_EQ(info["valid"], true);
    EXPECT_EQ(info["eulerCharacteristic"], file.EulerCharacteristic());
  }
  // The text report says the same.
  const auto text = testing::RunPqmesh("info '" + testing::SharedDataPath("torus.obj") + "'");
  EXPECT_NE(text.Out.find("genus                 1"), std::string::npos) << text.Out;
  EXPECT_NE(text.Out.find("faces                 4608 (4608 triangles)"), std::string::npos)
    << text.Out;
}

} // namespace
} // namespace pqmesh
