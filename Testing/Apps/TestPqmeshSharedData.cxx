// pqmesh info reports every file of ../shared/data as SOURCES.md describes it.
#include "BadMeshes.h"
#include "CommandRunner.h"
#include "SharedData.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace pqmesh
{
namespace
{

TEST(PqmeshSharedData, InfoMatchesSources)
{
  PQMESH_SKIP_WITHOUT_SHARED_DATA();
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

// What a fabricator sees, for the three quad meshes other pipelines made: `pqmesh info`
// reproduces issue 28's table of them (corner angles of every face corner, the longest over
// the shortest edge of a face, face area p95/p5, interior vertices of valence other than 4).
TEST(PqmeshSharedData, InfoReportsWhatAFabricatorSees)
{
  PQMESH_SKIP_WITHOUT_SHARED_DATA();
  struct Row
  {
    const char* Name;
    double AngleP1, AngleMin, EdgeRatio, AreaSpread;
    int Irregular;
  };
  for (const Row& row : { Row{ "inspired_mesh_quads_Conjugate.off", 52, 40, 1.6, 1.6, 0 },
         Row{ "botanic-garden-bubble-0.obj", 57, 45, 5.2, 10.8, 4 },
         Row{ "M2_eq_quad2.obj", 68, 48, 4.1, 3.1, 2 } })
  {
    SCOPED_TRACE(row.Name);
    const auto result =
      testing::RunPqmesh("info --json '" + testing::SharedDataPath(row.Name) + "'");
    ASSERT_EQ(result.Code, 0) << result.Err;
    const nlohmann::json polygons = nlohmann::json::parse(result.Out)["polygonMesh"];
    EXPECT_EQ(polygons["quadFraction"], 1.0);
    // To the table's digits, within its rounding and the choice of percentile (nearest rank
    // here; measured 51.8 / 40.3, 1.57, 1.63; 56.5 / 45.0, 5.15, 10.72; 67.8 / 48.5, 4.07, 3.07).
    EXPECT_NEAR(polygons["cornerAngleP1"].get<double>(), row.AngleP1, 1.0);
    EXPECT_NEAR(polygons["minCornerAngle"].get<double>(), row.AngleMin, 1.0);
    EXPECT_NEAR(polygons["maxEdgeRatio"].get<double>(), row.EdgeRatio, 0.1);
    EXPECT_NEAR(polygons["areaSpread"].get<double>(), row.AreaSpread, 0.1);
    EXPECT_EQ(polygons["irregularVertices"], row.Irregular);
  }
}

// The end-to-end job on three real meshes: every output, and the stage issues' bars in
// summary.json (stage 6's: planarity 1e-3, angle defect 5e-4, closeness 0.1% / 0.5% of the
// diagonal; stage 5's topology and area). On lilium.obj lines pass within half an edge of
// umbilics and cross their separatrices there.
// Stage 1's automatic choice keeps the jet on every real mesh (curvature.md, Automatic): the
// small fits' residual (measured 0.0004h to 0.021h) is clean or the surfaces' own detail, so
// the figures documented on these meshes are the jet's.
TEST(PqmeshSharedData, AutomaticCurvatureKeepsTheJet)
{
  PQMESH_SKIP_WITHOUT_SHARED_DATA();
  const testing::TemporaryFolder folder;
  for (const testing::SharedDataFile& file : testing::SharedDataFiles())
  {
    SCOPED_TRACE(file.Name);
    const auto result = testing::RunPqmesh("curvature '" + testing::SharedDataPath(file.Name) +
                                           "' -o '" + folder.File("curvature.vtp") + "'");
    ASSERT_EQ(result.Code, 0) << result.Err;
    EXPECT_NE(result.Out.find("(auto: jet, noise "), std::string::npos) << result.Out;
  }
}

TEST(PqmeshSharedData, RunMeetsTheStageBars)
{
  PQMESH_SKIP_WITHOUT_SHARED_DATA();
  for (const char* name : { "inspired_mesh.obj", "aqua-center.off", "lilium.obj" })
  {
    SCOPED_TRACE(name);
    const testing::TemporaryFolder folder;
    const std::string out = folder.File("out");
    const auto result = testing::RunPqmesh(
      "-q run '" + testing::SharedDataPath(name) + "' -o '" + out + "' --image-size 400 300");
    ASSERT_EQ(result.Code, 0) << result.Err;
    for (const char* file : { "surface.vtp", "surface.png", "curvature.png", "relative.png",
           "umbilics.vtp", "umbilics.png", "lines.vtp", "lines.png", "quads.vtp", "quads.png",
           "pq.vtp", "pq.obj", "pq.png", "overview.png", "summary.json" })
    {
      EXPECT_GT(std::filesystem::file_size(out + "/" + file), 100u) << file;
    }
    std::ifstream in(out + "/summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    nlohmann::json quads, pq;
    for (const auto& stage : summary["stages"])
    {
      if (stage["stage"] == "quads")
      {
        quads = stage;
      }
      else if (stage["stage"] == "pq")
      {
        pq = stage;
      }
    }
    ASSERT_FALSE(quads.is_null());
    ASSERT_FALSE(pq.is_null());
    EXPECT_EQ(quads["topologyMatches"], true);
    EXPECT_NEAR(quads["areaRatio"].get<double>(), 1.0, 0.02);
    EXPECT_GT(quads["quadFraction"].get<double>(), 0.85);
    EXPECT_EQ(pq["converged"], true);
    EXPECT_LE(pq["maxPlanarity"].get<double>(), 1e-3);
    EXPECT_LE(pq["maxAbsAngleDefect"].get<double>(), 5e-4);
    EXPECT_LE(pq["meanClosenessOfDiagonal"].get<double>(), 1e-3);
    EXPECT_LE(pq["maxClosenessOfDiagonal"].get<double>(), 5e-3);
  }
}

} // namespace
} // namespace pqmesh
