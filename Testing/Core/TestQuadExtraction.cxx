// Stage 5: quad meshes from the line networks of irregular meshes of analytic surfaces. The
// mesh covers the surface (area, Euler characteristic, boundary loops), is manifold and
// oriented like it, and is made of quads wherever the network is regular.
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "CurvatureErrors.h"
#include "LineReport.h"
#include "Quads/QuadExtraction.h"
#include "Support/Error.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pqmesh
{
namespace
{

using namespace testing;

struct Extracted
{
  LineTracingResult Lines;
  std::vector<Umbilic> Umbilics;
  QuadExtractionResult Quads;
};

Extracted TraceAndExtract(const TriangleMesh& mesh, const CurvatureField& field,
  const LineTracingOptions& lineOptions = {}, const QuadExtractionOptions& options = {})
{
  Extracted e;
  e.Lines = Trace(mesh, field, lineOptions, {}, &e.Umbilics);
  e.Quads = ExtractQuadMesh(mesh, e.Lines.Lines, e.Umbilics, options);
  return e;
}

std::string Describe(const QuadExtractionResult& q)
{
  std::ostringstream out;
  out << q.Quality.NumFaces << " faces (";
  for (std::size_t n = 3; n < q.Quality.FaceSizeCounts.size(); ++n)
  {
    if (q.Quality.FaceSizeCounts[n] > 0)
    {
      out << q.Quality.FaceSizeCounts[n] << "×" << n << " ";
    }
  }
  out << "), quads " << q.Quality.QuadFraction << ", valence";
  for (std::size_t k = 0; k < q.Quality.ValenceCounts.size(); ++k)
  {
    if (q.Quality.ValenceCounts[k] > 0)
    {
      out << " " << k << ":" << q.Quality.ValenceCounts[k];
    }
  }
  out << ", area ratio " << q.AreaRatio() << ", χ " << q.Quality.EulerCharacteristic << " (surface "
      << q.SurfaceEulerCharacteristic << "), loops " << q.Quality.NumBoundaryLoops << " ("
      << q.SurfaceBoundaryLoops << "), non-manifold " << q.Quality.NumNonManifoldEdges << "/"
      << q.Quality.NumNonManifoldVertices << ", misoriented " << q.Quality.NumMisorientedEdges
      << ", holes " << q.NumHoles << ", trimmed " << q.NumTrimmedEnds << ", umbilics joined "
      << q.NumUmbilicsJoined << " dropped " << q.NumUmbilicsDropped << ", planarity max "
      << q.Quality.MaxPlanarity << " mean " << q.Quality.MeanPlanarity << ", crossing angle min "
      << q.MinimumCrossingAngle << "° median " << q.MedianCrossingAngle << "°";
  return out.str();
}

/// Faces of four or more corners with a corner that turns against the face about its Newell
/// normal by more than the sine `straight` (0: reflex or straight corners count).
int NumNonConvexFaces(const QuadExtractionResult& q, double straight)
{
  int count = 0;
  for (Index f = 0; f < q.Mesh.NumPolygons(); ++f)
  {
    const Span<Index> corners = q.Mesh.Polygons.Row(f);
    const std::size_t n = corners.size();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i)
    {
      normal +=
        q.Mesh.Coordinates.col(corners[i]).cross(q.Mesh.Coordinates.col(corners[(i + 1) % n]));
    }
    for (std::size_t i = 0; i < n && n >= 4; ++i)
    {
      const Eigen::Vector3d p = q.Mesh.Coordinates.col(corners[i]);
      const Eigen::Vector3d u = q.Mesh.Coordinates.col(corners[(i + 1) % n]) - p;
      const Eigen::Vector3d w = q.Mesh.Coordinates.col(corners[(i + n - 1) % n]) - p;
      if (!(u.cross(w).dot(normal.normalized()) > -straight * u.norm() * w.norm()) ||
          (straight == 0 && !(u.cross(w).dot(normal) > 0)))
      {
        ADD_FAILURE() << "face " << f << " of " << n << " corners: corner " << i
                      << " is not convex";
        ++count;
        break;
      }
    }
  }
  return count;
}

void ExpectCovers(const QuadExtractionResult& q)
{
  EXPECT_TRUE(q.TopologyMatches());
  EXPECT_TRUE(q.Quality.IsManifold());
  EXPECT_TRUE(q.Quality.IsOriented());
  EXPECT_NEAR(q.AreaRatio(), 1.0, 0.02);
  EXPECT_EQ(q.NumHoles, 0);
}

TEST(QuadExtraction, TorusGivesQuadsOfValenceFour)
{
  const auto surface = MakeTorus(4, 1);
  const GeneratedMesh generated = surface->Mesh(30000, 5);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  for (const bool exact : { true, false })
  {
    const Extracted e =
      TraceAndExtract(mesh, exact ? TruthField(*surface, mesh) : EstimateCurvature(mesh));
    SCOPED_TRACE(std::string(exact ? "exact: " : "jet: ") + Describe(e.Quads));
    ExpectCovers(e.Quads);
    const PolygonMeshQuality& q = e.Quads.Quality;
    EXPECT_EQ(q.QuadFraction, 1.0);
    EXPECT_EQ(q.ValenceCounts.size(), 5u);
    EXPECT_EQ(q.ValenceCounts.back(), q.NumVertices);
    // Meridians and parallels cross at right angles; their quads are planar up to the
    // network's deviation from the true lines.
    EXPECT_GT(e.Quads.MedianCrossingAngle, 89.5);
    EXPECT_LT(q.MeanPlanarity, 1e-3);
  }
}

TEST(QuadExtraction, CylinderGivesQuadsAndKeepsItsTwoBoundaries)
{
  const auto surface = MakeCylinder(1, 4);
  const GeneratedMesh generated = surface->Mesh(20000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Extracted e = TraceAndExtract(mesh, EstimateCurvature(mesh));
  SCOPED_TRACE(Describe(e.Quads));
  ExpectCovers(e.Quads);
  EXPECT_EQ(e.Quads.Quality.QuadFraction, 1.0);
  EXPECT_EQ(e.Quads.Quality.NumBoundaryLoops, 2);
  EXPECT_EQ(e.Quads.Quality.ValenceCounts.size(), 5u);
}

TEST(QuadExtraction, SaddleKeepsItsAreaAndTopologyWithBoundaryFaces)
{
  const auto surface = MakeSaddle(1, 1);
  const GeneratedMesh generated = surface->Mesh(20000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Extracted e = TraceAndExtract(mesh, EstimateCurvature(mesh));
  SCOPED_TRACE(Describe(e.Quads));
  ExpectCovers(e.Quads);
  // No umbilic and no line ends inside: every interior vertex is a crossing of valence 4, and
  // the faces that are not quads touch the boundary (its corners cut grid cells).
  const QuadExtractionResult& q = e.Quads;
  EXPECT_EQ(q.NumTrimmedEnds, 0);
  EXPECT_EQ(q.Quality.ValenceCounts.size(), 5u);
  Index boundaryFaces = 0;
  for (Index f = 0; f < q.Mesh.NumPolygons(); ++f)
  {
    bool onBoundary = false;
    for (Index v : q.Mesh.Polygons.Row(f))
    {
      onBoundary = onBoundary || q.Kinds[static_cast<std::size_t>(v)] == kVertexBoundary ||
                   q.Kinds[static_cast<std::size_t>(v)] == kVertexCorner;
    }
    boundaryFaces += onBoundary ? 1 : 0;
    if (!onBoundary)
    {
      EXPECT_EQ(q.Mesh.Polygons.Row(f).size(), 4u) << "interior face " << f;
    }
  }
  EXPECT_GT(boundaryFaces, 50);
  EXPECT_GT(q.Quality.QuadFraction, 0.85);
}

TEST(QuadExtraction, EllipsoidIsQuadsAwayFromTheUmbilics)
{
  const auto surface = MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = surface->Mesh(30000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Extracted e = TraceAndExtract(mesh, TruthField(*surface, mesh));
  SCOPED_TRACE(Describe(e.Quads));
  ExpectCovers(e.Quads);
  ASSERT_EQ(e.Umbilics.size(), 4u);
  const QuadExtractionResult& q = e.Quads;
  EXPECT_GT(q.Quality.QuadFraction, 0.97);
  // The umbilics are vertices of the mesh.
  for (const Umbilic& u : e.Umbilics)
  {
    double nearest = 1e9;
    for (Index v = 0; v < q.Mesh.NumPoints(); ++v)
    {
      nearest = std::min(nearest, (q.Mesh.Coordinates.col(v) - u.Position).norm());
    }
    EXPECT_LT(nearest, 1e-9);
  }
  // Faces that are not quads: near an umbilic (within a fifth of the middle axis) or at a
  // line end (a T-junction).
  for (Index f = 0; f < q.Mesh.NumPolygons(); ++f)
  {
    const Span<Index> corners = q.Mesh.Polygons.Row(f);
    if (corners.size() == 4)
    {
      continue;
    }
    double nearest = 1e9;
    bool end = false;
    for (Index v : corners)
    {
      end = end || q.Kinds[static_cast<std::size_t>(v)] == kVertexEnd;
      for (const Umbilic& u : e.Umbilics)
      {
        nearest = std::min(nearest, (q.Mesh.Coordinates.col(v) - u.Position).norm());
      }
    }
    EXPECT_TRUE(end || nearest < 0.4) << "face " << f << " of " << corners.size() << " corners";
  }
}

TEST(QuadExtraction, DefaultSurfaceIsQuadDominant)
{
  const auto surface = MakeDefaultRoof();
  const GeneratedMesh generated = surface->Mesh(20000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Extracted e = TraceAndExtract(mesh, EstimateCurvature(mesh));
  SCOPED_TRACE(Describe(e.Quads));
  ExpectCovers(e.Quads);
  // Measured 0.9001 for this seed (jet; 0.903 before faces with reflex corners were cut,
  // 0.893 before boundary ends were snapped and closed lines' returns to their seed merged);
  // over the mesh seeds 1-8, 0.898-0.908. The bar sits below that spread; `pqmesh run`'s
  // 17,631-vertex mesh of the same roof gives 0.895, see quads.md.
  EXPECT_GE(e.Quads.Quality.QuadFraction, 0.89);
  // n-gons kept for stage 6, but no face that no planar convex panel could replace: the
  // folded faces at umbilics and runs of T-junctions are cut; the corners of T-junctions may
  // be straight to within 1°.
  EXPECT_GT(e.Quads.NumPolygonsSplit, 0);
  EXPECT_GT(e.Quads.Quality.FaceSizeCounts.size(), 5u); // n-gons are still there
  EXPECT_EQ(NumNonConvexFaces(e.Quads, kStraightCornerSine), 0);
  EXPECT_GT(e.Quads.NumTrimmedEnds, 0);
}

TEST(QuadExtraction, PlanarityImprovesAsTheNetworkGetsDenser)
{
  // Section 4.1: for a conjugate network the faces' non-planarity shrinks with their size.
  const auto surface = MakeTwoBumps();
  const GeneratedMesh generated = surface->Mesh(40000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField field = TruthField(*surface, mesh);
  double mean[2] = { 0, 0 };
  double median[2] = { 0, 0 };
  double spacing[2] = { 0.16, 0.08 };
  for (int i = 0; i < 2; ++i)
  {
    LineTracingOptions options;
    options.Spacing = spacing[i];
    const Extracted e = TraceAndExtract(mesh, field, options);
    SCOPED_TRACE(Describe(e.Quads));
    ExpectCovers(e.Quads);
    std::vector<double> quads;
    for (Index f = 0; f < e.Quads.Mesh.NumPolygons(); ++f)
    {
      if (e.Quads.Mesh.Polygons.Row(f).size() == 4)
      {
        quads.push_back(e.Quads.Quality.Planarity[static_cast<std::size_t>(f)]);
      }
    }
    std::sort(quads.begin(), quads.end());
    median[i] = quads[quads.size() / 2];
    mean[i] = e.Quads.Quality.MeanPlanarity;
  }
  // Halving the spacing halves the quads' median planarity (measured 1.3e-4 -> 6.8e-5); the
  // mean, which the n-gons' sub-quads dominate, drops less (2.9e-3 -> 1.7e-3).
  EXPECT_LT(median[1], 0.6 * median[0]) << median[0] << " -> " << median[1];
  EXPECT_LT(mean[1], 0.75 * mean[0]) << mean[0] << " -> " << mean[1];
}

TEST(QuadExtraction, SplitPolygonsLeavesConvexQuadsAndTriangles)
{
  const auto surface = MakeDefaultRoof();
  const GeneratedMesh generated = surface->Mesh(20000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  QuadExtractionOptions options;
  options.SplitPolygons = true;
  const Extracted e = TraceAndExtract(mesh, EstimateCurvature(mesh), {}, options);
  SCOPED_TRACE(Describe(e.Quads));
  ExpectCovers(e.Quads);
  const QuadExtractionResult& q = e.Quads;
  EXPECT_GT(q.NumPolygonsSplit, 0);
  EXPECT_LE(q.Quality.FaceSizeCounts.size(), 5u);
  EXPECT_EQ(NumNonConvexFaces(q, 0.0), 0);
}

// The extraction of a moved, scaled or reordered network is the same mesh, moved: every
// tolerance is relative to the mesh's size.
TEST(QuadExtraction, MovesScalesAndReordersWithTheNetwork)
{
  const auto surface = MakeDefaultRoof();
  const GeneratedMesh generated = surface->Mesh(8000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  std::vector<Umbilic> umbilics;
  const LineTracingResult network = Trace(mesh, EstimateCurvature(mesh), {}, {}, &umbilics);
  const QuadExtractionResult reference = ExtractQuadMesh(mesh, network.Lines, umbilics);
  ASSERT_TRUE(reference.TopologyMatches()) << Describe(reference);
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (const double scale : { 1e-3, 1.0, 1e3 })
  {
    SCOPED_TRACE("scale " + std::to_string(scale));
    const Eigen::Vector3d shift(10 * scale, -3 * scale, 7 * scale);
    auto move = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d
    { return scale * (rotation * p) + shift; };
    Points moved(3, generated.Coordinates.cols());
    for (Eigen::Index v = 0; v < moved.cols(); ++v)
    {
      moved.col(v) = move(generated.Coordinates.col(v));
    }
    const TriangleMesh movedMesh(moved, generated.Faces);
    std::vector<TracedLine> lines = network.Lines;
    for (TracedLine& line : lines)
    {
      for (Eigen::Vector3d& p : line.Points)
      {
        p = move(p);
      }
    }
    std::vector<Umbilic> movedUmbilics = umbilics;
    for (Umbilic& u : movedUmbilics)
    {
      u.Position = move(u.Position);
    }
    const QuadExtractionResult q = ExtractQuadMesh(movedMesh, lines, movedUmbilics);
    ASSERT_EQ(q.Mesh.NumPoints(), reference.Mesh.NumPoints());
    ASSERT_EQ(q.Mesh.Polygons.Values, reference.Mesh.Polygons.Values);
    EXPECT_EQ(q.Kinds, reference.Kinds);
    double worst = 0;
    for (Index v = 0; v < q.Mesh.NumPoints(); ++v)
    {
      worst = std::max(
        worst, (q.Mesh.Coordinates.col(v) - move(reference.Mesh.Coordinates.col(v))).norm());
    }
    EXPECT_LT(worst, 1e-9 * scale);
    EXPECT_NEAR(q.Quality.MeanPlanarity, reference.Quality.MeanPlanarity, 1e-9);
    EXPECT_NEAR(q.AreaRatio(), reference.AreaRatio(), 1e-9);

    // The lines in reverse order: a valid mesh of the same topology. Not always the same
    // faces: a face whose loop runs along a bridge of edges twice (an umbilic on a chain of
    // edges between two lines) is cut where its walk, which starts at the lowest edge id,
    // first repeats a vertex (measured: 1764 instead of 1768 faces on this mesh).
    std::reverse(lines.begin(), lines.end());
    const QuadExtractionResult reversed = ExtractQuadMesh(movedMesh, lines, movedUmbilics);
    EXPECT_TRUE(reversed.TopologyMatches()) << Describe(reversed);
    EXPECT_NEAR(
      reversed.Quality.NumFaces, reference.Quality.NumFaces, 0.005 * reference.Quality.NumFaces);
    EXPECT_NEAR(reversed.Quality.QuadFraction, reference.Quality.QuadFraction, 0.005);
  }
}

// Site coordinates: a model placed 1e7 model sizes from the origin (a surveyed site in metres)
// gives the same mesh, moved. Newell normals of absolute positions lost every digit there
// (38% quads instead of 87%).
TEST(QuadExtraction, SiteCoordinatesGiveTheSameMesh)
{
  const auto surface = MakeDefaultRoof();
  const GeneratedMesh generated = surface->Mesh(8000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  std::vector<Umbilic> umbilics;
  const LineTracingResult network = Trace(mesh, EstimateCurvature(mesh), {}, {}, &umbilics);
  const QuadExtractionResult reference = ExtractQuadMesh(mesh, network.Lines, umbilics);
  const double size = mesh.BoundingBox().diagonal().norm();
  for (const double offset : { 1e5, 1e7 })
  {
    SCOPED_TRACE("offset " + std::to_string(offset) + " model sizes");
    const Eigen::Vector3d shift = offset * size * Eigen::Vector3d(0.6, -0.3, 0.74);
    Points moved = generated.Coordinates;
    moved.colwise() += shift;
    const TriangleMesh movedMesh(moved, generated.Faces);
    std::vector<TracedLine> lines = network.Lines;
    for (TracedLine& line : lines)
    {
      for (Eigen::Vector3d& p : line.Points)
      {
        p += shift;
      }
    }
    std::vector<Umbilic> movedUmbilics = umbilics;
    for (Umbilic& u : movedUmbilics)
    {
      u.Position += shift;
    }
    const QuadExtractionResult q = ExtractQuadMesh(movedMesh, lines, movedUmbilics);
    ASSERT_EQ(q.Mesh.Polygons.Values, reference.Mesh.Polygons.Values);
    EXPECT_EQ(q.Kinds, reference.Kinds);
    double worst = 0;
    for (Index v = 0; v < q.Mesh.NumPoints(); ++v)
    {
      worst = std::max(
        worst, (q.Mesh.Coordinates.col(v) - shift - reference.Mesh.Coordinates.col(v)).norm());
    }
    // The shifted coordinates themselves are rounded to 1e-16 × the offset.
    EXPECT_LT(worst, 1e-13 * offset * size);
    EXPECT_NEAR(q.Quality.QuadFraction, reference.Quality.QuadFraction, 1e-12);
  }
}

// Both families started at one boundary point (a user seed on the boundary): the lines share
// that boundary vertex, and the extraction ends with the surface's topology.
TEST(QuadExtraction, LinesStartingAtOneBoundaryPoint)
{
  const auto surface = MakeSaddle(1, 1);
  const GeneratedMesh generated = surface->Mesh(6000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  // At 45°, where both principal directions (x and y) cross the boundary circle.
  UserSeed seed;
  double best = 1e9;
  for (Index v : mesh.BoundaryLoops()[0])
  {
    const double d =
      std::abs(mesh.Point(v).x() - mesh.Point(v).y()) + (mesh.Point(v).x() < 0 ? 9 : 0);
    if (d < best)
    {
      best = d;
      seed.Position = mesh.Point(v);
    }
  }
  std::vector<Umbilic> umbilics;
  const LineTracingResult network =
    Trace(mesh, TruthField(*surface, mesh), {}, { seed }, &umbilics);
  int atSeed = 0;
  for (const TracedLine& line : network.Lines)
  {
    atSeed += (line.Points.front() - seed.Position).norm() < 1e-9 ||
                  (line.Points.back() - seed.Position).norm() < 1e-9
                ? 1
                : 0;
  }
  EXPECT_EQ(atSeed, 2);
  const QuadExtractionResult q = ExtractQuadMesh(mesh, network.Lines, umbilics);
  SCOPED_TRACE(Describe(q));
  ExpectCovers(q);
  int corners = 0;
  for (Index v = 0; v < q.Mesh.NumPoints(); ++v)
  {
    if ((q.Mesh.Coordinates.col(v) - seed.Position).norm() < 1e-9)
    {
      ++corners;
      EXPECT_EQ(q.Kinds[static_cast<std::size_t>(v)], kVertexBoundary);
      EXPECT_GE(q.Lines[static_cast<std::size_t>(v)][0], 0);
      EXPECT_GE(q.Lines[static_cast<std::size_t>(v)][1], 0);
    }
  }
  EXPECT_EQ(corners, 1);
}

// A boundary circle crosses the saddle's lines obliquely everywhere: where it passes next to a
// crossing, the two lines' boundary vertices merge into one on the boundary (both lines end
// there), which turns pentagons into quads and never makes new triangles.
TEST(QuadExtraction, LinesReachingTheBoundaryTogetherEndTogether)
{
  const auto surface = MakeSaddle(1, 1);
  const GeneratedMesh generated = surface->Mesh(8000, 7);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  std::vector<Umbilic> umbilics;
  LineTracingOptions lineOptions;
  lineOptions.Spacing = 0.08;
  const LineTracingResult network =
    Trace(mesh, TruthField(*surface, mesh), lineOptions, {}, &umbilics);
  QuadExtractionOptions unsnapped;
  unsnapped.BoundarySnap = 0;
  const QuadExtractionResult before = ExtractQuadMesh(mesh, network.Lines, umbilics, unsnapped);
  const QuadExtractionResult after = ExtractQuadMesh(mesh, network.Lines, umbilics);
  SCOPED_TRACE("unsnapped: " + Describe(before) + "\nsnapped: " + Describe(after));
  ExpectCovers(before);
  ExpectCovers(after);
  EXPECT_EQ(before.NumBoundaryEndsSnapped, 0);
  // Measured 3 (pentagons, 40 → 37): the claim is that ends are snapped and pentagons go, not
  // the count of this one network (a bar at the measured 3 breaks on a harmless change).
  EXPECT_GT(after.NumBoundaryEndsSnapped, 0);
  const auto& b = before.Quality.FaceSizeCounts;
  const auto& a = after.Quality.FaceSizeCounts;
  EXPECT_LE(a[3], b[3]);
  EXPECT_LT(a[5], b[5]);
  EXPECT_GT(after.Quality.QuadFraction, before.Quality.QuadFraction);
  // Snapped vertices carry both lines and lie on the boundary circle (radius 1).
  int both = 0;
  for (Index v = 0; v < after.Mesh.NumPoints(); ++v)
  {
    const auto& lines = after.Lines[static_cast<std::size_t>(v)];
    if (after.Kinds[static_cast<std::size_t>(v)] == kVertexBoundary && lines[0] >= 0 &&
        lines[1] >= 0)
    {
      ++both;
      EXPECT_NEAR(after.Mesh.Coordinates.col(v).head<2>().norm(), 1.0, 0.01);
    }
  }
  EXPECT_GE(both, after.NumBoundaryEndsSnapped);
  // Faces keep distinct corners.
  for (Index f = 0; f < after.Mesh.NumPolygons(); ++f)
  {
    const Span<Index> row = after.Mesh.Polygons.Row(f);
    std::vector<Index> corners(row.begin(), row.end());
    std::sort(corners.begin(), corners.end());
    EXPECT_EQ(std::adjacent_find(corners.begin(), corners.end()), corners.end()) << "face " << f;
  }
}

// A sparse network on a torus (lines 1.5 tube radii apart): faces whose corners' normals turn
// by up to about 90° are faces like any other (a sign test on their turning alone could drop
// them).
TEST(QuadExtraction, SparseNetworkKeepsItsLargeFaces)
{
  const auto surface = MakeTorus(4, 1);
  const GeneratedMesh generated = surface->Mesh(8000, 5);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  LineTracingOptions options;
  options.Spacing = 1.5;
  const Extracted e = TraceAndExtract(mesh, TruthField(*surface, mesh), options);
  SCOPED_TRACE(Describe(e.Quads));
  EXPECT_EQ(e.Quads.NumHoles, 0);
  EXPECT_TRUE(e.Quads.TopologyMatches());
  EXPECT_EQ(e.Quads.Quality.QuadFraction, 1.0);
  EXPECT_LT(e.Quads.Quality.NumFaces, 80);
}

// A hole no line reaches is not covered silently: its outline is counted as a hole and the
// topology is reported as not the surface's.
TEST(QuadExtraction, HoleNoLineReachesIsReported)
{
  const auto surface = MakeSaddle(1, 1);
  const GeneratedMesh generated = surface->Mesh(20000, 3);
  const TriangleMesh full(generated.Coordinates, generated.Faces);
  const LineTracingResult network = Trace(full, TruthField(*surface, full));
  // The interior vertex farthest from every line: remove its faces.
  Index hole = kInvalidIndex;
  double farthest = 0;
  for (Index v = 0; v < full.NumVertices(); ++v)
  {
    if (full.IsBoundaryVertex(v) || full.Point(v).head<2>().norm() > 0.8)
    {
      continue;
    }
    double nearest = 1e9;
    for (const TracedLine& line : network.Lines)
    {
      for (const Eigen::Vector3d& p : line.Points)
      {
        nearest = std::min(nearest, (p - full.Point(v)).norm());
      }
    }
    if (nearest > farthest)
    {
      farthest = nearest;
      hole = v;
    }
  }
  ASSERT_GE(hole, 0);
  std::vector<Face> faces;
  for (const Face& f : generated.Faces)
  {
    if (f[0] != hole && f[1] != hole && f[2] != hole)
    {
      faces.push_back(f);
    }
  }
  const TriangleMesh mesh(generated.Coordinates, faces);
  ASSERT_EQ(mesh.BoundaryLoops().size(), 2u);
  std::vector<Umbilic> umbilics;
  const LineTracingResult lines = Trace(mesh, TruthField(*surface, mesh), {}, {}, &umbilics);
  const QuadExtractionResult q = ExtractQuadMesh(mesh, lines.Lines, umbilics);
  SCOPED_TRACE(Describe(q));
  // Lines end on the hole's loop (then it is a boundary like the other) or none does (then it
  // is reported).
  bool reached = false;
  for (const TracedLine& line : lines.Lines)
  {
    for (const Eigen::Vector3d& end : { line.Points.front(), line.Points.back() })
    {
      reached = reached || (end - full.Point(hole)).norm() < 3 * mesh.MeanEdgeLength();
    }
  }
  if (reached)
  {
    EXPECT_TRUE(q.TopologyMatches());
  }
  else
  {
    EXPECT_EQ(q.NumHoles, 1);
    EXPECT_FALSE(q.TopologyMatches());
    EXPECT_EQ(q.Quality.NumBoundaryLoops, 1);
  }
  EXPECT_FALSE(reached) << "the hole was reached: pick another place";
}

TEST(QuadExtraction, BadLinesAreInputErrors)
{
  const auto surface = MakeTorus(4, 1);
  const GeneratedMesh generated = surface->Mesh(3000, 5);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  TracedLine line;
  line.Points = { Eigen::Vector3d(5, 0, 0), Eigen::Vector3d(5, 0.1, 0) };
  line.Faces = { 0, 0 };
  line.Family = 3;
  EXPECT_THROW(ExtractQuadMesh(mesh, { line }), InputError);
  line.Family = 1;
  line.Faces = { 0, mesh.NumFaces() };
  EXPECT_THROW(ExtractQuadMesh(mesh, { line }), InputError);
  line.Faces = { 0, 0, 0 };
  EXPECT_THROW(ExtractQuadMesh(mesh, { line }), InputError);
  line.Faces = { 0, 0 };
  line.Points[1].x() = std::nan("");
  EXPECT_THROW(ExtractQuadMesh(mesh, { line }), InputError);
  // Points off their faces: lines of another mesh.
  const Face& f = mesh.GetFace(0);
  line.Points = { (mesh.Point(f[0]) + mesh.Point(f[1]) + mesh.Point(f[2])) / 3, mesh.Point(f[0]) };
  EXPECT_NO_THROW(ExtractQuadMesh(mesh, { line }));
  line.Points[1] += 0.1 * mesh.FaceNormal(0);
  try
  {
    ExtractQuadMesh(mesh, { line });
    ADD_FAILURE() << "no error";
  }
  catch (const InputError& error)
  {
    EXPECT_NE(std::string(error.what()).find("from its face 0"), std::string::npos) << error.what();
  }
  // No lines: nothing to make on a closed surface.
  EXPECT_EQ(ExtractQuadMesh(mesh, {}).Mesh.NumPolygons(), 0);
}

TEST(PolygonQuality, MeasuresPlanarityAndTopology)
{
  // A unit cube's six faces: planar, closed, χ = 2; lifting one corner makes its three faces
  // skew by a known amount.
  PolygonMesh cube;
  cube.Coordinates.resize(3, 8);
  for (int i = 0; i < 8; ++i)
  {
    cube.Coordinates.col(i) = Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  }
  const std::vector<std::array<Index, 4>> faces{ { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 },
    { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& f : faces)
  {
    cube.Polygons.Values.insert(cube.Polygons.Values.end(), f.begin(), f.end());
    cube.Polygons.Offsets.push_back(static_cast<Index>(cube.Polygons.Values.size()));
  }
  PolygonMeshQuality q = MeasurePolygonMesh(cube);
  EXPECT_EQ(q.EulerCharacteristic, 2);
  EXPECT_EQ(q.NumBoundaryLoops, 0);
  EXPECT_TRUE(q.IsManifold());
  EXPECT_TRUE(q.IsOriented());
  EXPECT_EQ(q.QuadFraction, 1.0);
  EXPECT_LT(q.MaxPlanarity, 1e-15);
  EXPECT_LT(q.MaxAbsAngleDefect, 1e-12);
  EXPECT_NEAR(q.Area, 6.0, 1e-12);
  EXPECT_EQ(q.ValenceCounts[3], 8);

  // Corner 7 up by h: face {4, 5, 7, 6} is skew, its planarity from the definition.
  const double h = 0.1;
  cube.Coordinates(2, 7) += h;
  q = MeasurePolygonMesh(cube);
  const Eigen::Vector3d a = cube.Coordinates.col(4), b = cube.Coordinates.col(5),
                        c = cube.Coordinates.col(7), d = cube.Coordinates.col(6);
  const Eigen::Vector3d n = (c - a).cross(d - b);
  const double expected =
    std::abs((b - a).dot(n)) / n.norm() / (0.5 * ((c - a).norm() + (d - b).norm()));
  EXPECT_NEAR(q.Planarity[1], expected, 1e-12);
  EXPECT_GT(q.Planarity[1], 0.02);
  EXPECT_GT(q.AngleDefect[1], 0.0);
  // Flipping one face breaks the orientation; removing it opens a boundary loop.
  std::reverse(cube.Polygons.Values.begin(), cube.Polygons.Values.begin() + 4);
  EXPECT_EQ(MeasurePolygonMesh(cube).NumMisorientedEdges, 4);
  cube.Polygons.Values.erase(cube.Polygons.Values.begin(), cube.Polygons.Values.begin() + 4);
  cube.Polygons.Offsets.erase(cube.Polygons.Offsets.begin());
  for (Index& o : cube.Polygons.Offsets)
  {
    o -= 4;
  }
  q = MeasurePolygonMesh(cube);
  EXPECT_EQ(q.NumBoundaryLoops, 1);
  EXPECT_EQ(q.EulerCharacteristic, 1);
}

} // namespace
} // namespace pqmesh
