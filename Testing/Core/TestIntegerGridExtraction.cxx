// The quad mesh of an integer-grid map (Grid/IntegerGridExtraction.h): the whole chain from
// frames to quads on a torus (no cones: every vertex of valence 4) and an ellipsoid (cones at
// the umbilics: the only irregular vertices), judged as a fabricator would.
#include "AnalyticSurfaces.h"
#include "CurvatureErrors.h"
#include "Fields/FrameFieldTopology.h"
#include "Grid/CutGraph.h"
#include "Grid/IntegerGridExtraction.h"
#include "Grid/SeamlessParameterization.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/PolygonQuality.h"
#include "Support/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pqmesh
{
namespace
{

constexpr double kDegrees = 180 / 3.14159265358979323846;

struct GridRun
{
  FrameFieldTopology Topology;
  CutGraph Cut;
  SeamlessParameterization Map;
  IntegerGridQuads Quads;
  PolygonMeshQuality Quality;
};

GridRun Quadrangulate(const TriangleMesh& mesh, const CurvatureField& field, double spacing)
{
  GridRun run;
  run.Topology = ComputeFrameFieldTopology(mesh, FaceFramesFromField(mesh, field));
  run.Cut = ComputeCutGraph(mesh, run.Topology);
  SeamlessParameterizationOptions options;
  options.Spacing = spacing;
  run.Map = ComputeSeamlessParameterization(mesh, run.Topology, run.Cut, options);
  run.Quads = ExtractIntegerGrid(mesh, run.Cut, run.Map);
  PolygonMesh polygons;
  polygons.Coordinates = run.Quads.Coordinates;
  for (const std::array<Index, 4>& quad : run.Quads.Quads)
  {
    polygons.Polygons.Values.insert(polygons.Polygons.Values.end(), quad.begin(), quad.end());
    polygons.Polygons.Offsets.push_back(static_cast<Index>(polygons.Polygons.Values.size()));
  }
  run.Quality = MeasurePolygonMesh(polygons);
  return run;
}

void RecordQuality(const GridRun& run)
{
  ::testing::Test::RecordProperty("quads", static_cast<int>(run.Quads.Quads.size()));
  ::testing::Test::RecordProperty("irregular", static_cast<int>(run.Quality.NumIrregularVertices));
  ::testing::Test::RecordProperty(
    "corner_p1_deg", std::to_string(run.Quality.CornerAngleP1 * kDegrees));
  ::testing::Test::RecordProperty(
    "corner_min_deg", std::to_string(run.Quality.MinCornerAngle * kDegrees));
  ::testing::Test::RecordProperty("edge_ratio", std::to_string(run.Quality.MaxEdgeRatio));
  ::testing::Test::RecordProperty("area_spread", std::to_string(run.Quality.AreaSpread));
}

// The milestone of the plan: on a torus, a closed quad mesh, every vertex of valence 4, no cell
// left out, the quads about h wide and square where the frames are orthogonal.
TEST(IntegerGridExtraction, TorusIsAllQuadsOfValenceFour)
{
  const auto torus = testing::MakeTorus(4, 1);
  for (std::uint64_t seed : { 1, 2, 3 })
  {
    const GeneratedMesh generated = torus->Mesh(5000, seed);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const GridRun run = Quadrangulate(mesh, testing::TruthField(*torus, mesh), 0.25);
    SCOPED_TRACE("seed " + std::to_string(seed));
    RecordQuality(run);
    EXPECT_EQ(run.Quads.NumIncompleteCells, 0);
    EXPECT_EQ(run.Quads.NumInconsistentLinks, 0);
    ASSERT_GT(run.Quads.Quads.size(), 500u);
    EXPECT_TRUE(run.Quality.IsManifold());
    EXPECT_TRUE(run.Quality.IsOriented());
    EXPECT_EQ(run.Quality.NumBoundaryLoops, 0);
    EXPECT_EQ(run.Quality.EulerCharacteristic, 0);
    EXPECT_EQ(run.Quality.NumIrregularVertices, 0);
    // Area: the torus's, 4π² R r, less the chords' shortfall.
    const double area = 4 * 3.14159265358979323846 * 3.14159265358979323846 * 4;
    EXPECT_NEAR(run.Quality.Area / area, 1, 0.02);
    // Principal frames: corners near 90° (the quads are planar trapezoids of the net).
    EXPECT_GT(run.Quality.CornerAngleP1 * kDegrees, 80);
    EXPECT_LT(run.Quality.MaxEdgeRatio, 3);
    // The parallels' lengths vary from 2π·3 to 2π·5: the panels' areas by at most (5/3)².
    EXPECT_LT(run.Quality.AreaSpread, 2.8);
  }
}

// The ellipsoid's principal frames: cones at the four umbilics, the only irregular vertices
// (valence 3 at a +1/4 cone, 2 at a +1/2 one); a closed quad mesh of Euler characteristic 2.
TEST(IntegerGridExtraction, EllipsoidIrregularVerticesAreItsCones)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  for (std::uint64_t seed : { 1, 2 })
  {
    const GeneratedMesh generated = ellipsoid->Mesh(8000, seed);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const GridRun run = Quadrangulate(mesh, testing::TruthField(*ellipsoid, mesh), 0.15);
    SCOPED_TRACE("seed " + std::to_string(seed));
    RecordQuality(run);
    EXPECT_EQ(run.Quads.NumIncompleteCells, 0);
    EXPECT_EQ(run.Quads.NumInconsistentLinks, 0);
    EXPECT_TRUE(run.Quality.IsManifold());
    EXPECT_EQ(run.Quality.NumBoundaryLoops, 0);
    EXPECT_EQ(run.Quality.EulerCharacteristic, 2);
    EXPECT_LE(run.Quality.NumIrregularVertices, static_cast<Index>(run.Topology.Cones.size()));
    EXPECT_GE(run.Quality.NumIrregularVertices, 4);
  }
}

TEST(IntegerGridExtraction, ContinuousMapIsAnError)
{
  const auto torus = testing::MakeTorus(4, 1);
  const GeneratedMesh generated = torus->Mesh(800, 1);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const FrameFieldTopology topology =
    ComputeFrameFieldTopology(mesh, FaceFramesFromField(mesh, testing::TruthField(*torus, mesh)));
  const CutGraph cut = ComputeCutGraph(mesh, topology);
  SeamlessParameterizationOptions options;
  options.Spacing = 0.3;
  options.Integer = false;
  const SeamlessParameterization map =
    ComputeSeamlessParameterization(mesh, topology, cut, options);
  EXPECT_THROW(ExtractIntegerGrid(mesh, cut, map), InputError);
  EXPECT_THROW(ExtractIntegerGrid(mesh, CutGraph(), map), InputError);
}

} // namespace
} // namespace pqmesh
