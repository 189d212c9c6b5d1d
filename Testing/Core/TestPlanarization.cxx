// Stage 6: PQ perturbation. A translational net (v_ij = a_i + b_j, planar quads by
// construction) with noise goes back to planarity; stage 5's meshes reach the bars
// near their surface with both solvers; fixed vertices stay; bad input is an InputError.
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "CurvatureErrors.h"
#include "IO/ObjReader.h"
#include "LineReport.h"
#include "Planarization/Planarization.h"
#include "Quads/QuadExtraction.h"
#include "SharedData.h"
#include "Support/Error.h"
#include "Support/Parallel.h"
#include "Support/ProcessMemory.h"
#include "TranslationalNets.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace pqmesh
{
namespace
{

using namespace testing;

TriangleMesh TranslationalReference()
{
  return testing::TranslationalReference(20000);
}

/// A translational net of 11 × 13 quads with 1% noise (of the spacing): the invariance tests'
/// input.
PolygonMesh NoisyNet()
{
  PolygonMesh net = TranslationalNet(11, 13, 3);
  AddCoordinateNoise(net, 0.01 * 2.0 / 12, 7);
  return net;
}

std::string Describe(const PlanarizationResult& r)
{
  std::ostringstream out;
  out << r.Iterations << " iterations" << (r.Converged ? "" : " (not converged)")
      << ", planarity max " << r.Quality.MaxPlanarity << " mean " << r.Quality.MeanPlanarity
      << ", |angle defect| max " << r.Quality.MaxAbsAngleDefect << ", closeness mean "
      << r.MeanCloseness() / r.ReferenceDiagonal << " max "
      << r.MaxCloseness() / r.ReferenceDiagonal << " of the diagonal; history max planarity:";
  for (const auto& step : r.History)
  {
    out << " " << step.MaxPlanarity;
  }
  return out.str();
}

TEST(Planarization, NoisyTranslationalNetBecomesPlanarAgain)
{
  const TriangleMesh reference = TranslationalReference();
  PolygonMesh net = TranslationalNet(21, 25, 3);
  ASSERT_LT(MeasurePolygonMesh(net).MaxPlanarity, 1e-12);
  AddCoordinateNoise(net, 0.01 * 2.0 / 24, 11);
  ASSERT_GT(MeasurePolygonMesh(net).MaxPlanarity, 1e-3);
  for (const auto solver : { PlanarizationSolver::SQP, PlanarizationSolver::Penalty })
  {
    PlanarizationOptions options;
    options.Solver = solver;
    options.Tolerance = 1e-7;
    options.ConstraintTolerance = 1e-7;
    const PlanarizationResult r = PlanarizeMesh(net, reference, {}, options);
    SCOPED_TRACE(
      std::string(solver == PlanarizationSolver::SQP ? "sqp: " : "penalty: ") + Describe(r));
    EXPECT_TRUE(r.Converged);
    EXPECT_LT(r.Quality.MaxPlanarity, 1e-6);
    EXPECT_LT(r.Quality.MaxAbsAngleDefect, 1e-6);
    // The noise was 1% of an edge; the result stays that close to the surface.
    EXPECT_LT(r.MaxCloseness(), 0.05 * 2.0 / 24);
    EXPECT_EQ(r.NumConstraints, 20 * 24);
    EXPECT_EQ(r.NumFairnessTriples, 2 * 19 * 23 + 2 * (19 + 23));
  }
}

TEST(Planarization, FixedBoundaryStaysWhereItIs)
{
  const TriangleMesh reference = TranslationalReference();
  PolygonMesh net = TranslationalNet(9, 11, 5);
  std::mt19937_64 random(2);
  std::normal_distribution<double> noise(0.0, 0.002);
  for (Index v = 0; v < net.NumPoints(); ++v)
  {
    net.Coordinates.col(v).z() += noise(random);
  }
  PlanarizationOptions options;
  options.Fix = FixedVertices::Boundary;
  const PlanarizationResult r = PlanarizeMesh(net, reference, {}, options);
  SCOPED_TRACE(Describe(r));
  EXPECT_TRUE(r.Converged);
  EXPECT_EQ(r.NumFixed, 2 * (9 + 11) - 4);
  for (int j = 0; j < 9; ++j)
  {
    for (int i = 0; i < 11; ++i)
    {
      if (i == 0 || j == 0 || i == 10 || j == 8)
      {
        EXPECT_EQ(r.Displacement[static_cast<std::size_t>(j * 11 + i)], 0.0);
      }
    }
  }
}

TEST(Planarization, AngleSumConstraintConvergesToo)
{
  // The thesis' constraint: slower (its gradient vanishes at planarity), but it gets there.
  const TriangleMesh reference = TranslationalReference();
  PolygonMesh net = TranslationalNet(11, 13, 3);
  AddCoordinateNoise(net, 0.005 * 2.0 / 12, 5);
  for (const auto solver : { PlanarizationSolver::SQP, PlanarizationSolver::Penalty })
  {
    PlanarizationOptions options;
    options.Solver = solver;
    options.Constraint = PlanarityConstraint::AngleSum;
    const PlanarizationResult r = PlanarizeMesh(net, reference, {}, options);
    SCOPED_TRACE(Describe(r));
    EXPECT_TRUE(r.Converged);
    EXPECT_LE(r.Quality.MaxPlanarity, 1e-3);
    EXPECT_LE(r.Quality.MaxAbsAngleDefect, 5e-4);
  }
}

TEST(Planarization, FixedCornersAndMask)
{
  const TriangleMesh reference = TranslationalReference();
  PolygonMesh net = TranslationalNet(9, 11, 5);
  AddCoordinateNoise(net, 0.003, 3);
  PlanarizationOptions options;
  options.Fix = FixedVertices::Corners;
  options.FixedMask.assign(static_cast<std::size_t>(net.NumPoints()), 0);
  options.FixedMask[50] = 1; // an interior vertex
  const PlanarizationResult r = PlanarizeMesh(net, reference, {}, options);
  SCOPED_TRACE(Describe(r));
  EXPECT_TRUE(r.Converged);
  EXPECT_EQ(r.NumFixed, 5);
  for (const Index v : { 0, 10, 88, 98, 50 })
  {
    EXPECT_EQ(r.Displacement[static_cast<std::size_t>(v)], 0.0) << v;
  }
}

TEST(Planarization, ScaleAndThreadsDoNotChangeTheResult)
{
  const TriangleMesh reference = TranslationalReference();
  const PolygonMesh net = NoisyNet();
  const PlanarizationResult r = PlanarizeMesh(net, reference);
  ASSERT_TRUE(r.Converged);
  ASSERT_GT(r.Iterations, 0);
  // Scaled by 1000: the same iterations and planarity, lengths scaled.
  const double s = 1000;
  PolygonMesh scaledNet = net;
  scaledNet.Coordinates *= s;
  const TriangleMesh scaledReference(s * reference.GetPoints(), reference.GetFaces());
  const PlanarizationResult scaled = PlanarizeMesh(scaledNet, scaledReference);
  EXPECT_EQ(scaled.Iterations, r.Iterations);
  EXPECT_NEAR(
    scaled.Quality.MaxPlanarity, r.Quality.MaxPlanarity, 1e-6 + 1e-3 * r.Quality.MaxPlanarity);
  EXPECT_NEAR(scaled.MaxCloseness(), s * r.MaxCloseness(), 1e-6 * s);
  // One thread and two give the same coordinates, bit for bit.
  SetThreadCount(1);
  const PlanarizationResult one = PlanarizeMesh(net, reference);
  SetThreadCount(2);
  const PlanarizationResult two = PlanarizeMesh(net, reference);
  SetThreadCount(0);
  EXPECT_TRUE(one.Converged);
  EXPECT_TRUE(one.Mesh.Coordinates == two.Mesh.Coordinates);
}

// A rigid motion of the net and its reference moves the result with them; renumbering the
// vertices renumbers it. Round-off may differ (other closest points, another fill-reducing
// order): measured below 1e-12 of the size, asserted to 1e-9.
TEST(Planarization, RigidMotionAndRenumberingMoveTheResult)
{
  const TriangleMesh reference = TranslationalReference();
  const PolygonMesh net = NoisyNet();
  const PlanarizationResult r = PlanarizeMesh(net, reference);
  ASSERT_TRUE(r.Converged);
  const double size = r.ReferenceDiagonal;

  const Eigen::Matrix3d rotation =
    (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  const Eigen::Vector3d shift(5, -3, 2);
  const auto move = [&](const Points& points)
  {
    Points moved = rotation * points;
    moved.colwise() += shift;
    return moved;
  };
  PolygonMesh movedNet = net;
  movedNet.Coordinates = move(net.Coordinates);
  const TriangleMesh movedReference(move(reference.GetPoints()), reference.GetFaces());
  const PlanarizationResult moved = PlanarizeMesh(movedNet, movedReference);
  EXPECT_EQ(moved.Iterations, r.Iterations);
  EXPECT_LT((moved.Mesh.Coordinates - move(r.Mesh.Coordinates)).cwiseAbs().maxCoeff(), 1e-9 * size);
  EXPECT_NEAR(moved.Quality.MaxPlanarity, r.Quality.MaxPlanarity, 1e-9);

  // Vertices in reverse order.
  const Index n = net.NumPoints();
  PolygonMesh renumbered = net;
  for (Index v = 0; v < n; ++v)
  {
    renumbered.Coordinates.col(n - 1 - v) = net.Coordinates.col(v);
  }
  for (Index& v : renumbered.Polygons.Values)
  {
    v = n - 1 - v;
  }
  const PlanarizationResult again = PlanarizeMesh(renumbered, reference);
  EXPECT_EQ(again.Iterations, r.Iterations);
  double largest = 0;
  for (Index v = 0; v < n; ++v)
  {
    largest = std::max(largest,
      (again.Mesh.Coordinates.col(n - 1 - v) - r.Mesh.Coordinates.col(v)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(largest, 1e-9 * size);
}

// Site coordinates: the net and its reference 1e7 sizes from the origin give the result moved.
// The corner guard's face normals summed absolute positions and pointed anywhere there.
TEST(Planarization, SiteCoordinatesMoveTheResult)
{
  const TriangleMesh reference = TranslationalReference();
  const PolygonMesh net = NoisyNet();
  const PlanarizationResult r = PlanarizeMesh(net, reference);
  ASSERT_TRUE(r.Converged);
  const double size = r.ReferenceDiagonal;
  for (const double offset : { 1e5, 1e7 })
  {
    SCOPED_TRACE("offset " + std::to_string(offset) + " sizes");
    const Eigen::Vector3d shift = offset * size * Eigen::Vector3d(0.6, -0.3, 0.74);
    PolygonMesh movedNet = net;
    movedNet.Coordinates.colwise() += shift;
    Points movedPoints = reference.GetPoints();
    movedPoints.colwise() += shift;
    const TriangleMesh movedReference(movedPoints, reference.GetFaces());
    const PlanarizationResult moved = PlanarizeMesh(movedNet, movedReference);
    EXPECT_TRUE(moved.Converged);
    EXPECT_EQ(moved.Iterations, r.Iterations);
    Points back = moved.Mesh.Coordinates;
    back.colwise() -= shift;
    EXPECT_LT((back - r.Mesh.Coordinates).cwiseAbs().maxCoeff(), 1e-6 * size);
    EXPECT_NEAR(
      moved.Quality.MaxPlanarity, r.Quality.MaxPlanarity, 1e-3 * r.Quality.MaxPlanarity + 1e-9);
    EXPECT_NEAR(moved.Quality.MaxAbsAngleDefect, r.Quality.MaxAbsAngleDefect, 1e-6);
  }
}

TEST(Planarization, FacesWithEveryCornerFixedAreLeftAlone)
{
  // A skew quad whose corners are all masked cannot become planar: it is neither a constraint
  // nor in the convergence test, and the rest still converges with both solvers.
  const TriangleMesh reference = TranslationalReference();
  PolygonMesh net = TranslationalNet(9, 11, 5);
  AddCoordinateNoise(net, 0.003, 3);
  const Span<Index> corners = net.Polygons.Row(40);
  net.Coordinates(2, corners[0]) += 0.02; // make it clearly skew
  for (const auto solver : { PlanarizationSolver::SQP, PlanarizationSolver::Penalty })
  {
    PlanarizationOptions options;
    options.Solver = solver;
    options.FixedMask.assign(static_cast<std::size_t>(net.NumPoints()), 0);
    for (const Index v : corners)
    {
      options.FixedMask[static_cast<std::size_t>(v)] = 1;
    }
    const PlanarizationResult r = PlanarizeMesh(net, reference, {}, options);
    SCOPED_TRACE(Describe(r));
    EXPECT_TRUE(r.Converged);
    EXPECT_LT(r.Iterations, 20);
    EXPECT_EQ(r.NumConstraints, 8 * 10 - 1);
    EXPECT_GT(r.Quality.Planarity[40], 1e-3); // the fixed face, as it was
    EXPECT_LE(r.History.back().MaxPlanarity, 1e-3);
  }
}

TEST(Planarization, StageFiveMeshesReachTheBars)
{
  struct Case
  {
    std::unique_ptr<AnalyticSurface> Surface;
    int Vertices;
  };
  std::vector<Case> cases;
  cases.push_back({ MakeDefaultRoof(), 20000 });
  cases.push_back({ MakeTorus(4, 1), 20000 });
  for (const Case& c : cases)
  {
    const GeneratedMesh generated = c.Surface->Mesh(c.Vertices, 3);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    std::vector<Umbilic> umbilics;
    const LineTracingResult lines = Trace(mesh, EstimateCurvature(mesh), {}, {}, &umbilics);
    const QuadExtractionResult quads = ExtractQuadMesh(mesh, lines.Lines, umbilics);
    for (const auto solver : { PlanarizationSolver::SQP, PlanarizationSolver::Penalty })
    {
      PlanarizationOptions options;
      options.Solver = solver;
      const PlanarizationResult r = PlanarizeMesh(quads.Mesh, mesh, quads.Lines, options);
      SCOPED_TRACE(c.Surface->Name() +
                   (solver == PlanarizationSolver::SQP ? " sqp: " : " penalty: ") + Describe(r));
      EXPECT_TRUE(r.Converged);
      EXPECT_LE(r.Quality.MaxPlanarity, 1e-3);
      EXPECT_LE(r.MeanCloseness(), 1e-3 * r.ReferenceDiagonal);
      EXPECT_LE(r.MaxCloseness(), 5e-3 * r.ReferenceDiagonal);
      // n-gons kept: stage 5 leaves no face with a reflex corner, and stage 6 keeps the
      // straight corners of T-junctions from turning reflex or their edges from collapsing.
      EXPECT_LE(r.Quality.MaxAbsAngleDefect, 5e-4);
    }
  }
}

// Only glibc's own allocator takes the settings; the sanitizers' replace it.
#if !defined(__GLIBC__) || defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_HWADDRESS__)
constexpr bool kGlibcAllocator = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) ||                         \
  __has_feature(hwaddress_sanitizer)
constexpr bool kGlibcAllocator = false;
#else
constexpr bool kGlibcAllocator = true;
#endif
#else
constexpr bool kGlibcAllocator = true;
#endif

// The command line keeps freed memory for reuse (a sixth of a 100k-quad run, planarization.md);
// glibc must accept both settings, and the result must not depend on the allocator.
TEST(Planarization, RetainingFreedMemoryChangesNothingButSpeed)
{
  const TriangleMesh reference = TranslationalReference();
  const PolygonMesh net = NoisyNet();
  const PlanarizationResult before = PlanarizeMesh(net, reference);
  EXPECT_EQ(RetainFreedMemory(), kGlibcAllocator);
  const PlanarizationResult after = PlanarizeMesh(net, reference);
  EXPECT_EQ(before.Iterations, after.Iterations);
  EXPECT_EQ((before.Mesh.Coordinates - after.Mesh.Coordinates).cwiseAbs().maxCoeff(), 0.0);
}

// Two quad meshes of ../shared/data that do not follow a conjugate net (botanic-garden-bubble-0,
// M2_eq_quad2), planarized near themselves: without the corner-angle guard planarity is met by
// shearing a few quads into slivers (corners of 1.2° and 0.04°, and the angle defect stays);
// with it (the default, 25°) both converge with every corner at the bound or above.
TEST(Planarization, UserMeshesAreNotShearedIntoSlivers)
{
  PQMESH_SKIP_WITHOUT_SHARED_DATA();
  for (const char* name : { "botanic-garden-bubble-0.obj", "M2_eq_quad2.obj" })
  {
    SCOPED_TRACE(name);
    const PolygonMesh quads = ReadObj(std::string(PQMESH_SHARED_DIR) + "/data/" + name);
    std::vector<Face> triangles;
    for (Index f = 0; f < quads.NumPolygons(); ++f)
    {
      const Span<Index> c = quads.Polygons.Row(f);
      for (std::size_t k = 1; k + 1 < c.size(); ++k)
      {
        triangles.push_back({ c[0], c[k], c[k + 1] });
      }
    }
    const TriangleMesh reference(quads.Coordinates, triangles);
    const PlanarizationResult guarded = PlanarizeMesh(quads, reference);
    EXPECT_TRUE(guarded.Converged);
    EXPECT_LE(guarded.Quality.MaxPlanarity, 1e-3);
    EXPECT_LE(guarded.Quality.MaxAbsAngleDefect, 5e-4);
    EXPECT_GT(guarded.Quality.MinCornerAngle * 180 / M_PI, 24.5);
    EXPECT_LT(guarded.MeanCloseness() / guarded.ReferenceDiagonal, 0.003);
    PlanarizationOptions off;
    off.MinimumCornerAngle = 0;
    const PlanarizationResult sheared = PlanarizeMesh(quads, reference, {}, off);
    EXPECT_LT(sheared.Quality.MinCornerAngle * 180 / M_PI, 5);
  }
}

TEST(Planarization, BadInputIsAnInputError)
{
  {
    PlanarizationOptions sharp;
    sharp.MinimumCornerAngle = 90;
    EXPECT_THROW(PlanarizeMesh(NoisyNet(), TranslationalReference(), {}, sharp), InputError);
  }
  const TriangleMesh reference = TranslationalReference();
  const PolygonMesh net = TranslationalNet(4, 4, 1);
  {
    PolygonMesh bad = net;
    bad.Polygons.Values[2] = 99;
    EXPECT_THROW(PlanarizeMesh(bad, reference), InputError);
  }
  {
    // A corner repeated next to itself is one corner; the face stays as it came.
    PolygonMesh repeated = net;
    AddCoordinateNoise(repeated, 0.02, 3);
    repeated.Polygons.Values.insert(
      repeated.Polygons.Values.begin() + 1, repeated.Polygons.Values[0]);
    for (std::size_t f = 1; f < repeated.Polygons.Offsets.size(); ++f)
    {
      ++repeated.Polygons.Offsets[f];
    }
    const PlanarizationResult r = PlanarizeMesh(repeated, reference);
    EXPECT_EQ(r.Mesh.Polygons.Row(0).size(), 5u);
    EXPECT_TRUE(r.Converged);
  }
  {
    PolygonMesh bad = net;
    bad.Polygons.Offsets[1] = 2; // a face of two corners
    EXPECT_THROW(PlanarizeMesh(bad, reference), InputError);
  }
  {
    PolygonMesh bad = net;
    bad.Coordinates(2, 5) = std::nan("");
    EXPECT_THROW(PlanarizeMesh(bad, reference), InputError);
  }
  {
    PolygonMesh pointsOnly;
    pointsOnly.Coordinates = net.Coordinates;
    const PlanarizationResult r = PlanarizeMesh(pointsOnly, reference);
    EXPECT_TRUE(r.Converged);
    EXPECT_EQ(r.Closeness.size(), static_cast<std::size_t>(net.NumPoints()));
  }
  EXPECT_THROW(PlanarizeMesh(net, reference, { { 0, 0 } }), InputError);
  PlanarizationOptions options;
  options.FixedMask = { 1, 0 };
  EXPECT_THROW(PlanarizeMesh(net, reference, {}, options), InputError);
  options = {};
  options.CloseWeight = -1;
  EXPECT_THROW(PlanarizeMesh(net, reference, {}, options), InputError);
  options = {};
  options.Tolerance = 0;
  EXPECT_THROW(PlanarizeMesh(net, reference, {}, options), InputError);
  options = {};
  options.ConvexityWeight = std::nan("");
  EXPECT_THROW(PlanarizeMesh(net, reference, {}, options), InputError);
  options = {};
  options.CornerAngle = 200;
  EXPECT_THROW(PlanarizeMesh(net, reference, {}, options), InputError);
  int calls = 0;
  EXPECT_THROW(PlanarizeMesh(net, reference, {}, {},
                 [&](double)
                 {
                   ++calls;
                   return false;
                 }),
    CancelledError);
  EXPECT_EQ(calls, 1);
}

} // namespace
} // namespace pqmesh
