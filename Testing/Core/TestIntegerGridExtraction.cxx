// The quad mesh of an integer-grid map (Grid/IntegerGridExtraction.h): the whole chain from
// frames to quads on a torus (no cones: every vertex of valence 4) and an ellipsoid (cones at
// the umbilics: the only irregular vertices), judged as a fabricator would.
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "CurvatureErrors.h"
#include "Fields/ConjugateLineField.h"
#include "Fields/FrameFieldTopology.h"
#include "Fields/SmoothLineField.h"
#include "Grid/CutGraph.h"
#include "Grid/IntegerGridExtraction.h"
#include "Grid/SeamlessParameterization.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/PolygonQuality.h"
#include "Planarization/Planarization.h"
#include "Support/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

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
  IntegerGridMesh Grid;
  PolygonMeshQuality Quality;
};

GridRun Quadrangulate(const TriangleMesh& mesh, const FaceFrameField& frames, double spacing)
{
  GridRun run;
  run.Topology = ComputeFrameFieldTopology(mesh, frames);
  run.Cut = ComputeCutGraph(mesh, run.Topology);
  SeamlessParameterizationOptions options;
  options.Spacing = spacing;
  run.Map = ComputeSeamlessParameterization(mesh, run.Topology, run.Cut, options);
  run.Grid = ExtractIntegerGrid(mesh, run.Cut, run.Map);
  run.Quality = MeasurePolygonMesh(run.Grid.Mesh);
  return run;
}

// What a fabricator sees, as test properties named <prefix>_<figure> (the figures of quads.md:
// `PQMeshCoreTests --gtest_filter='IntegerGridExtraction.*' --gtest_output=xml:grid.xml`).
void RecordFabrication(const std::string& prefix, const PolygonMeshQuality& q)
{
  auto record = [&prefix](const char* name, double value)
  { ::testing::Test::RecordProperty(prefix + "_" + name, std::to_string(value)); };
  record("quad_fraction", q.QuadFraction);
  record("irregular", static_cast<double>(q.NumIrregularVertices));
  record("corner_p1_deg", q.CornerAngleP1 * kDegrees);
  record("corner_min_deg", q.MinCornerAngle * kDegrees);
  record("edge_ratio", q.MaxEdgeRatio);
  record("area_spread", q.AreaSpread);
  record("max_planarity", q.MaxPlanarity);
}

void RecordQuality(const GridRun& run, const std::string& prefix)
{
  ::testing::Test::RecordProperty(prefix + "_quads", static_cast<int>(run.Grid.NumQuads));
  ::testing::Test::RecordProperty(prefix + "_trimmed", static_cast<int>(run.Grid.NumTrimmed));
  ::testing::Test::RecordProperty(prefix + "_cones", static_cast<int>(run.Topology.Cones.size()));
  ::testing::Test::RecordProperty(prefix + "_flipped", static_cast<int>(run.Map.NumFlippedFaces));
  RecordFabrication(prefix, run.Quality);
}

// Stage 6 on a grid mesh, its figures recorded under <prefix>.
PlanarizationResult Planarized(
  const GridRun& run, const TriangleMesh& mesh, const std::string& prefix, double fairness = -1)
{
  PlanarizationOptions options;
  if (fairness >= 0)
  {
    options.FairWeight = fairness;
  }
  const PlanarizationResult pq = PlanarizeMesh(run.Grid.Mesh, mesh, {}, options);
  RecordFabrication(prefix, pq.Quality);
  ::testing::Test::RecordProperty(prefix + "_iterations", pq.Iterations);
  ::testing::Test::RecordProperty(prefix + "_mean_closeness_of_diagonal",
    std::to_string(pq.MeanCloseness() / pq.ReferenceDiagonal));
  return pq;
}

// No cell lost, no link that disagrees, and the mesh a manifold, oriented, of the surface's
// topology.
void ExpectWatertight(const GridRun& run, int eulerCharacteristic, Index boundaryLoops)
{
  EXPECT_EQ(run.Grid.NumIncompleteCells, 0);
  EXPECT_EQ(run.Grid.NumInconsistentLinks, 0);
  EXPECT_TRUE(run.Quality.IsManifold());
  EXPECT_TRUE(run.Quality.IsOriented());
  EXPECT_EQ(run.Quality.EulerCharacteristic, eulerCharacteristic);
  EXPECT_EQ(run.Quality.NumBoundaryLoops, boundaryLoops);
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
    const GridRun run =
      Quadrangulate(mesh, FaceFramesFromField(mesh, testing::TruthField(*torus, mesh)), 0.25);
    SCOPED_TRACE("seed " + std::to_string(seed));
    RecordQuality(run, "seed" + std::to_string(seed));
    ExpectWatertight(run, 0, 0);
    ASSERT_GT(run.Grid.NumQuads, 500);
    EXPECT_EQ(run.Grid.NumTrimmed, 0);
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
  for (std::uint64_t seed : { 1, 2, 3 })
  {
    const GeneratedMesh generated = ellipsoid->Mesh(8000, seed);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const GridRun run =
      Quadrangulate(mesh, FaceFramesFromField(mesh, testing::TruthField(*ellipsoid, mesh)), 0.15);
    SCOPED_TRACE("seed " + std::to_string(seed));
    RecordQuality(run, "seed" + std::to_string(seed));
    ExpectWatertight(run, 2, 0);
    // Every cone, and nothing else (8 cones of +1/4 on every seed measured).
    EXPECT_EQ(run.Quality.NumIrregularVertices, static_cast<Index>(run.Topology.Cones.size()));
    EXPECT_GE(run.Quality.NumIrregularVertices, 4);
  }
}

// A flat disc with constant frames at 60°: one chart, no cones. Inside, whole cells of valence
// 4; at the boundary, cells trimmed to the polygons of their inside corners and boundary
// crossings. Together they tile the disc: the areas add up to the disc's less the chords'
// segments, no cell is lost, the mesh is a manifold disc.
TEST(IntegerGridExtraction, DiscCellsAreTrimmedByTheBoundary)
{
  const auto disc = testing::MakeHeightField(
    "plane", [](double, double) { return HeightSample(); }, StarDomain());
  const GeneratedMesh generated = disc->Mesh(3000, 2);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  FaceFrameField frames;
  frames.U = Eigen::Vector3d(1, 0, 0).replicate(1, mesh.NumFaces());
  frames.V = Eigen::Vector3d(0.5, std::sqrt(0.75), 0).replicate(1, mesh.NumFaces());
  const GridRun run = Quadrangulate(mesh, frames, 0.1);
  RecordQuality(run, "disc");
  ExpectWatertight(run, 1, 1);
  EXPECT_GT(run.Grid.NumQuads, 200);
  EXPECT_GT(run.Grid.NumTrimmed, 20);
  EXPECT_EQ(run.Quality.NumIrregularVertices, 0);
  // The mesh's disc is a polygon of about 3000^(1/2) boundary edges inscribed in the unit circle.
  const double area = mesh.TotalArea();
  EXPECT_LT(run.Quality.Area, area);
  EXPECT_GT(run.Quality.Area, 0.99 * area);
  // Whole cells are exact rhombi of side 0.1 at 60°.
  const PolygonMesh& quads = run.Grid.Mesh;
  Index rhombi = 0;
  for (Index f = 0; f < quads.NumPolygons(); ++f)
  {
    const Span<Index> corners = quads.Polygons.Row(f);
    if (corners.size() != 4 || std::any_of(corners.begin(), corners.end(),
                                 [&](Index p) { return run.Grid.OnBoundary[p]; }))
    {
      continue;
    }
    ++rhombi;
    for (int k = 0; k < 4; ++k)
    {
      const Eigen::Vector3d a = quads.Coordinates.col(corners[k]);
      const Eigen::Vector3d b = quads.Coordinates.col(corners[(k + 1) % 4]);
      const Eigen::Vector3d c = quads.Coordinates.col(corners[(k + 2) % 4]);
      ASSERT_NEAR((b - a).norm(), 0.1, 1e-9);
      const double angle = std::acos((a - b).normalized().dot((c - b).normalized())) * kDegrees;
      ASSERT_NEAR(std::min(angle, 180 - angle), 60, 1e-6);
    }
  }
  EXPECT_EQ(rhombi, run.Grid.NumQuads);

  // A face the map flipped (marked so by hand, in the middle): the cells it meets are left out
  // and counted, a hole, not output misshapen.
  SeamlessParameterization flipped = run.Map;
  Index middle = 0;
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    const Face& face = mesh.GetFace(f);
    if ((mesh.Point(face[0]) + mesh.Point(face[1]) + mesh.Point(face[2])).norm() <
        (mesh.Point(mesh.GetFace(middle)[0]) + mesh.Point(mesh.GetFace(middle)[1]) +
          mesh.Point(mesh.GetFace(middle)[2]))
          .norm())
    {
      middle = f;
    }
  }
  flipped.Determinants[middle] = -1;
  const IntegerGridMesh holed = ExtractIntegerGrid(mesh, run.Cut, flipped);
  EXPECT_GE(holed.NumIncompleteCells, 1);
  EXPECT_EQ(holed.NumQuads + holed.NumIncompleteCells, run.Grid.NumQuads);
  EXPECT_EQ(holed.NumTrimmed, run.Grid.NumTrimmed);
  const PolygonMeshQuality holedQuality = MeasurePolygonMesh(holed.Mesh);
  EXPECT_EQ(holedQuality.NumBoundaryLoops, 2);
  EXPECT_TRUE(holedQuality.IsManifold());
}

// The default surface of `pqmesh run` from its estimated curvature (stage 1's defaults), at
// h 0.3 on a 10k-vertex mesh, with a smooth cross field pulled towards the principal directions
// (SmoothLineField, Symmetry 4, alignment 0.1 as stage 4's pair), then stage 6 on the result:
// the grid method before its own conjugate field (plan commit 8) and the aligned boundary
// (commit 9). Measured on 4 seeds (the map's default ScaleWeight 0.1): no flipped face, no hole
// (a disc), 14 cones and 14 irregular interior vertices (the lines method: 323), 97.5–97.6% of
// the cells whole quads, corner angles p1 73.6–74.2° (lines: 3.1°), edge ratio 10.1–14.1, area
// spread 7.3–8.5. After stage 6 (defaults): converged in 6–11 iterations, max planarity
// 1.6e-4–6.4e-4, mean closeness 0.033–0.037% of the diagonal, corner p1 62.6–63.9°, edge ratio
// 10.0–12.4, area spread 7.6–8.9; the smallest corners (4.7–6.0°) are the trimmed boundary
// cells' own.
TEST(IntegerGridExtraction, DefaultRoofFromItsEstimatedCurvature)
{
  const auto roof = testing::MakeDefaultRoof();
  for (std::uint64_t seed : { 1, 2, 3, 4 })
  {
    const GeneratedMesh generated = roof->Mesh(10000, seed);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const CurvatureField field = EstimateCurvature(mesh);
    SmoothLineFieldOptions crossOptions;
    crossOptions.Alignment = 0.1;
    crossOptions.Symmetry = 4;
    const SmoothLineFieldResult cross = ComputeSmoothLineField(mesh, field.Normals,
      PrincipalDirectionGuide(field, 1 / mesh.BoundingBox().diagonal().norm()), crossOptions);
    const GridRun run =
      Quadrangulate(mesh, FaceFramesFromCrossField(mesh, field.Normals, cross.Directions), 0.3);
    SCOPED_TRACE("seed " + std::to_string(seed));
    RecordQuality(run, "seed" + std::to_string(seed));
    const Index cells = run.Grid.NumQuads + run.Grid.NumTrimmed;
    EXPECT_GT(static_cast<double>(run.Grid.NumQuads) / static_cast<double>(cells), 0.96);
    EXPECT_EQ(run.Map.NumFlippedFaces, 0);
    ExpectWatertight(run, 1, 1);
    EXPECT_LE(run.Quality.NumIrregularVertices, 16);
    EXPECT_GT(run.Quality.CornerAngleP1 * kDegrees, 68);
    EXPECT_LT(run.Quality.MaxEdgeRatio, 25);
    EXPECT_LT(run.Quality.AreaSpread, 11);
    const std::string prefix = "seed" + std::to_string(seed);
    const PlanarizationResult pq = Planarized(run, mesh, prefix + "_pq");
    EXPECT_TRUE(pq.Converged);
    EXPECT_LE(pq.Quality.MaxPlanarity, 1e-3);
    EXPECT_LE(pq.MeanCloseness(), 1e-3 * pq.ReferenceDiagonal);
    EXPECT_GT(pq.Quality.CornerAngleP1 * kDegrees, 55);
    EXPECT_LT(pq.Quality.AreaSpread, 11);
    EXPECT_EQ(pq.Quality.NumIrregularVertices, run.Quality.NumIrregularVertices);
    // Stage 6 does not sharpen corners: the smallest stays the trimmed cells' own, about.
    EXPECT_GT(pq.Quality.MinCornerAngle, 0.9 * run.Quality.MinCornerAngle);
    if (seed == 1)
    {
      // With fairness 1 the rows stay smooth across the left bump (quads.md), and the edge
      // ratio and area spread meet the 8 (measured 7.7 and 7.9).
      const PlanarizationResult fair = Planarized(run, mesh, prefix + "_pq_fair1", 1);
      EXPECT_TRUE(fair.Converged);
      EXPECT_LE(fair.Quality.MaxPlanarity, 1e-3);
      EXPECT_LE(fair.MeanCloseness(), 1e-3 * fair.ReferenceDiagonal);
      EXPECT_GT(fair.Quality.CornerAngleP1 * kDegrees, 62);
      EXPECT_LT(fair.Quality.MaxEdgeRatio, 9);
      EXPECT_LT(fair.Quality.AreaSpread, 9);
    }
  }
}

// Stage 4's smooth conjugate pair as the frames works too, with more cones (18–20 on 4 seeds)
// and flips near them, which the local stiffening mostly removes (4–10 left, 4–8 cells lost
// around them; 59 flips without it on seed 1).
TEST(IntegerGridExtraction, DefaultRoofFromTheConjugatePair)
{
  const auto roof = testing::MakeDefaultRoof();
  const GeneratedMesh generated = roof->Mesh(10000, 1);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField field = EstimateCurvature(mesh);
  const ConjugateLineFieldResult pair = ComputeConjugateLineField(mesh, field, field);
  const GridRun run = Quadrangulate(mesh, FaceFramesFromField(mesh, pair.Field), 0.3);
  RecordQuality(run, "seed1");
  const Index cells = run.Grid.NumQuads + run.Grid.NumTrimmed + run.Grid.NumIncompleteCells;
  EXPECT_GT(static_cast<double>(run.Grid.NumQuads) / static_cast<double>(cells), 0.95);
  EXPECT_LT(static_cast<double>(run.Grid.NumIncompleteCells) / static_cast<double>(cells), 0.005);
  EXPECT_TRUE(run.Quality.IsManifold());
  EXPECT_LE(run.Quality.NumIrregularVertices, static_cast<Index>(run.Topology.Cones.size()));
  EXPECT_GT(run.Quality.CornerAngleP1 * kDegrees, 44);
  SeamlessParameterizationOptions unstiffened;
  unstiffened.Spacing = 0.3;
  unstiffened.StiffeningIterations = 0;
  const SeamlessParameterization plain =
    ComputeSeamlessParameterization(mesh, run.Topology, run.Cut, unstiffened);
  EXPECT_EQ(plain.StiffeningRounds, 0);
  EXPECT_GT(plain.NumFlippedFaces, 4 * run.Map.NumFlippedFaces);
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
