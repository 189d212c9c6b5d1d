// pqmesh info reports every file of ../shared/data as SOURCES.md describes it.
#include "CommandRunner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace pqmesh
{
namespace
{

TEST(PqmeshSharedData, InfoMatchesSources)
{
  struct Expected
  {
    const char* Name;
    int Points, Faces, FaceSize, BoundaryLoops, Genus;
  };
  // From ../shared/data/SOURCES.md.
  const Expected files[] = {
    { "Concerthall.off", 6897, 13535, 3, 1, 0 },
    { "aqua-center.off", 5000, 9669, 3, 3, 0 },
    { "dome.off", 5000, 9635, 3, 1, 0 },
    { "inspired_mesh.obj", 2244, 4288, 3, 1, 0 },
    { "lilium.obj", 3389, 6590, 3, 1, 0 },
    { "bumpytorus.stl", 15279, 30558, 3, 0, 1 },
    { "spot.obj", 11533, 23062, 3, 0, 0 },
    { "torus.obj", 2304, 4608, 3, 0, 1 },
    { "inspired_mesh_quads_Conjugate.off", 1749, 1633, 4, 1, 0 },
    { "M2_eq_quad2.obj", 920, 871, 4, 1, 0 },
    { "botanic-garden-bubble-0.obj", 1121, 1076, 4, 1, 0 },
  };
  for (const Expected& file : files)
  {
    SCOPED_TRACE(file.Name);
    const auto result = testing::RunPqmesh(
      std::string("info --json '") + PQMESH_SHARED_DIR + "/data/" + file.Name + "'");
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
    EXPECT_EQ(info["eulerCharacteristic"], 2 - 2 * file.Genus - file.BoundaryLoops);
  }
  // The text report says the same.
  const auto text = testing::RunPqmesh(std::string("info '") + PQMESH_SHARED_DIR + "/data/torus.obj'");
  EXPECT_NE(text.Out.find("genus                 1"), std::string::npos) << text.Out;
  EXPECT_NE(text.Out.find("faces                 4608 (4608 triangles)"), std::string::npos) << text.Out;
}

} // namespace
} // namespace pqmesh
