// Metamorphic tests of stages 1 to 4: the answer known relative to another run.
// Scaling S by s scales curvatures by 1/s and leaves directions; a rigid motion of S (and the
// same rotation of R) rotates directions and leaves curvatures; permuting vertices and faces
// permutes the results; umbilics move with the surface and keep their faces, barycentric
// coordinates and types. Every estimator is defined in a scale-free, frame-free way (rings,
// radii in mean edge lengths, local frames), so the tolerances are round-off: documented in
// Documentation/reliability.md.
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "LineReport.h"
#include "Relative/RelativeCurvature.h"
#include "Relative/RelativeSphere.h"
#include "UmbilicReport.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace pqmesh
{
namespace
{

struct Case
{
  const char* Name;
  CurvatureMethod Method;
};

const Case kCases[] = { { "jet", CurvatureMethod::JetFit },
  { "face", CurvatureMethod::FaceTensors }, { "ii", CurvatureMethod::IntegralInvariants } };

GeneratedMesh Surface()
{
  return testing::MakeTorus(2.0, 0.75)->Mesh(2500, 21);
}

CurvatureField Estimate(const GeneratedMesh& mesh, CurvatureMethod method)
{
  CurvatureOptions options;
  options.Method = method;
  return EstimateCurvature(TriangleMesh(mesh.Coordinates, mesh.Faces), options);
}

/// |a − b| over the largest |a|, for curvature arrays.
double RelativeDifference(const Eigen::Matrix2Xd& a, const Eigen::Matrix2Xd& b)
{
  return (a - b).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff();
}

/// The largest sin of the angle between corresponding directions (up to sign), over the vertices
/// where k1 and k2 differ by more than 1% of the scale (elsewhere directions are not defined).
double DirectionDifference(const Points& a, const Points& b, const Eigen::Matrix2Xd& k)
{
  const double scale = k.cwiseAbs().maxCoeff();
  double worst = 0;
  for (Index v = 0; v < a.cols(); ++v)
  {
    if (std::abs(k(0, v) - k(1, v)) > 0.01 * scale)
    {
      worst = std::max(worst, a.col(v).cross(b.col(v)).norm());
    }
  }
  return worst;
}

TEST(Metamorphic, ScalingScalesCurvatureAndKeepsDirections)
{
  const GeneratedMesh base = Surface();
  const auto sphere = RelativeSphere::Superellipsoid(2, 0.7, 1.4, 2.5);
  for (const Case& c : kCases)
  {
    const CurvatureField reference = Estimate(base, c.Method);
    const RelativeCurvatureField relativeReference = ComputeRelativeCurvature(reference, *sphere);
    for (const double s : { 1e-3, 1e3 })
    {
      GeneratedMesh scaled = base;
      scaled.Coordinates *= s;
      const CurvatureField field = Estimate(scaled, c.Method);
      EXPECT_EQ(field.Valid, reference.Valid) << c.Name;
      EXPECT_LT(RelativeDifference(reference.Curvatures, field.Curvatures * s), 1e-9)
        << c.Name << " " << s;
      EXPECT_LT(
        DirectionDifference(reference.Directions1, field.Directions1, reference.Curvatures), 1e-7)
        << c.Name << " " << s;
      const RelativeCurvatureField relative = ComputeRelativeCurvature(field, *sphere);
      EXPECT_LT(RelativeDifference(relativeReference.Curvatures, relative.Curvatures * s), 1e-9)
        << c.Name << " " << s;
    }
  }
}

TEST(Metamorphic, RigidMotionRotatesDirectionsAndKeepsCurvature)
{
  const GeneratedMesh base = Surface();
  const Eigen::Matrix3d q =
    Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(3.5, -2.0, 7.25);
  GeneratedMesh moved = base;
  moved.Coordinates = (q * base.Coordinates).colwise() + t;
  auto sphere = RelativeSphere::Superellipsoid(2, 0.7, 1.4, 2.5);
  auto rotatedSphere = RelativeSphere::Superellipsoid(2, 0.7, 1.4, 2.5);
  rotatedSphere->SetRotation(q);
  for (const Case& c : kCases)
  {
    const CurvatureField reference = Estimate(base, c.Method);
    const CurvatureField field = Estimate(moved, c.Method);
    EXPECT_EQ(field.Valid, reference.Valid) << c.Name;
    EXPECT_LT(RelativeDifference(reference.Curvatures, field.Curvatures), 1e-9) << c.Name;
    EXPECT_LT((q * reference.Normals - field.Normals).cwiseAbs().maxCoeff(), 1e-12) << c.Name;
    EXPECT_LT(
      DirectionDifference(q * reference.Directions1, field.Directions1, reference.Curvatures), 1e-7)
      << c.Name;
    const RelativeCurvatureField a = ComputeRelativeCurvature(reference, *sphere);
    const RelativeCurvatureField b = ComputeRelativeCurvature(field, *rotatedSphere);
    EXPECT_LT(RelativeDifference(a.Curvatures, b.Curvatures), 1e-9) << c.Name;
    EXPECT_LT(DirectionDifference(q * a.Directions1, b.Directions1, a.Curvatures), 1e-7) << c.Name;
    EXPECT_LT((q * a.GaussImage - b.GaussImage).cwiseAbs().maxCoeff(), 1e-12) << c.Name;
  }
}

// `base` with its vertices and faces shuffled (new vertex i is old vertex order[i]) and each
// face's corners rotated: the same triangles, starting elsewhere.
GeneratedMesh Permuted(const GeneratedMesh& base, unsigned seed, std::vector<Index>& order)
{
  std::mt19937 random(seed);
  order.resize(static_cast<std::size_t>(base.Coordinates.cols()));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), random);
  std::vector<Index> inverse(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    inverse[static_cast<std::size_t>(order[i])] = static_cast<Index>(i);
  }
  GeneratedMesh permuted;
  permuted.Coordinates.resize(3, base.Coordinates.cols());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    permuted.Coordinates.col(static_cast<Index>(i)) = base.Coordinates.col(order[i]);
  }
  for (const Face& f : base.Faces)
  {
    permuted.Faces.push_back({ inverse[f[1]], inverse[f[2]], inverse[f[0]] });
  }
  std::shuffle(permuted.Faces.begin(), permuted.Faces.end(), random);
  return permuted;
}

TEST(Metamorphic, PermutingVerticesAndFacesPermutesTheResults)
{
  const GeneratedMesh base = Surface();
  std::vector<Index> order;
  const GeneratedMesh permuted = Permuted(base, 4, order);
  const auto sphere = RelativeSphere::Ellipsoid(3, 2, 1);
  for (const Case& c : kCases)
  {
    const CurvatureField reference = Estimate(base, c.Method);
    const CurvatureField field = Estimate(permuted, c.Method);
    Eigen::Matrix2Xd back(2, field.NumVertices());
    Points directions(3, field.NumVertices());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      back.col(order[i]) = field.Curvatures.col(static_cast<Index>(i));
      directions.col(order[i]) = field.Directions1.col(static_cast<Index>(i));
      EXPECT_EQ(field.Valid[static_cast<Index>(i)], reference.Valid[order[i]]);
    }
    EXPECT_LT(RelativeDifference(reference.Curvatures, back), 1e-9) << c.Name;
    EXPECT_LT(DirectionDifference(reference.Directions1, directions, reference.Curvatures), 1e-7)
      << c.Name;
    const RelativeCurvatureField a = ComputeRelativeCurvature(reference, *sphere);
    const RelativeCurvatureField b = ComputeRelativeCurvature(field, *sphere);
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      back.col(order[i]) = b.Curvatures.col(static_cast<Index>(i));
    }
    EXPECT_LT(RelativeDifference(a.Curvatures, back), 1e-9) << c.Name;
  }
}

// The umbilics of an ellipsoid's estimated field under scaling, a rigid motion, permuted vertices
// and faces, and (on an open saddle) reversed faces: the same faces and barycentric coordinates
// (to round-off), positions transformed, the same types and separatrix counts.
void ExpectSameUmbilics(const UmbilicResult& a, const UmbilicResult& b, const Eigen::Matrix3d& q,
  const Eigen::Vector3d& t, double scale, bool sameFaces)
{
  ASSERT_EQ(a.Umbilics.size(), b.Umbilics.size()) << testing::Describe(a) << "\n"
                                                  << testing::Describe(b);
  EXPECT_EQ(a.IndexSum, b.IndexSum);
  for (const Umbilic& u : a.Umbilics)
  {
    const Eigen::Vector3d expected = scale * (q * u.Position) + t;
    const auto match = std::min_element(b.Umbilics.begin(), b.Umbilics.end(),
      [&](const Umbilic& x, const Umbilic& y)
      { return (x.Position - expected).norm() < (y.Position - expected).norm(); });
    EXPECT_LT((match->Position - expected).norm(), 1e-9 * std::max(scale, 1.0) * (1 + t.norm()));
    EXPECT_EQ(match->Type, u.Type);
    EXPECT_EQ(match->IndexValue, u.IndexValue);
    EXPECT_EQ(match->NumSeparatrices, u.NumSeparatrices);
    if (sameFaces)
    {
      EXPECT_EQ(match->Face, u.Face);
      EXPECT_LT((match->Barycentric - u.Barycentric).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(Metamorphic, UmbilicsMoveWithTheSurface)
{
  const GeneratedMesh base = testing::MakeEllipsoid(3, 2, 1)->Mesh(4000, 5);
  for (const Case& c : kCases)
  {
    SCOPED_TRACE(c.Name);
    const TriangleMesh mesh(base.Coordinates, base.Faces);
    const UmbilicResult reference = testing::Detect(mesh, Estimate(base, c.Method));
    ASSERT_FALSE(reference.Umbilics.empty());
    for (const double scale : { 1e-3, 1e3 })
    {
      GeneratedMesh scaled = base;
      scaled.Coordinates *= scale;
      const TriangleMesh m(scaled.Coordinates, scaled.Faces);
      ExpectSameUmbilics(reference, testing::Detect(m, Estimate(scaled, c.Method)),
        Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), scale, true);
    }
    const Eigen::Matrix3d q =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
    const Eigen::Vector3d t(3.5, -2.0, 7.25);
    GeneratedMesh moved = base;
    moved.Coordinates = (q * base.Coordinates).colwise() + t;
    const TriangleMesh m(moved.Coordinates, moved.Faces);
    ExpectSameUmbilics(reference, testing::Detect(m, Estimate(moved, c.Method)), q, t, 1.0, true);

    std::vector<Index> order;
    const GeneratedMesh permuted = Permuted(base, 9, order);
    const TriangleMesh p(permuted.Coordinates, permuted.Faces);
    ExpectSameUmbilics(reference, testing::Detect(p, Estimate(permuted, c.Method)),
      Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 1.0, false);
  }
  // Reversed faces of an open surface: normals and curvature signs flip, k1 and k2 swap; the
  // trisector of the monkey saddle stays where and what it is.
  const GeneratedMesh saddle = testing::MakeMonkeySaddle(0.3, 1.0)->Mesh(3000, 4);
  GeneratedMesh flipped = saddle;
  for (Face& f : flipped.Faces)
  {
    std::swap(f[1], f[2]);
  }
  const TriangleMesh a(saddle.Coordinates, saddle.Faces), b(flipped.Coordinates, flipped.Faces);
  ExpectSameUmbilics(testing::Detect(a, Estimate(saddle, CurvatureMethod::JetFit)),
    testing::Detect(b, Estimate(flipped, CurvatureMethod::JetFit)), Eigen::Matrix3d::Identity(),
    Eigen::Vector3d::Zero(), 1.0, false);
}

/// Total length of the lines of each family.
std::array<double, 2> FamilyLengths(const LineTracingResult& result)
{
  std::array<double, 2> lengths{ 0, 0 };
  for (const TracedLine& line : result.Lines)
  {
    lengths[static_cast<std::size_t>(line.Family - 1)] += line.Length;
  }
  return lengths;
}

// The line network of an ellipsoid's estimated field. Scaling by a power of ten changes the
// field by less than round-off in the comparisons that decide the network: the same lines
// through the same faces, points scaled. A rigid motion or permuted vertices and faces change
// the estimates at round-off, and the greedy construction is discontinuous where a line ends
// at distance exactly r from another or a seed at the SeedFactor bound, so the network may
// differ in detail; reversing the faces swaps the families (k1 and k2 swap roles). There the
// network is statistically the same: line counts within 20%, total length per family within
// 5%, coverage as good.
TEST(Metamorphic, CurvatureLinesMoveWithTheSurface)
{
  const GeneratedMesh base = testing::MakeEllipsoid(3, 2, 1)->Mesh(4000, 5);
  const TriangleMesh mesh(base.Coordinates, base.Faces);
  const LineTracingResult reference = testing::Trace(mesh, Estimate(base, CurvatureMethod::JetFit));
  ASSERT_GT(reference.Lines.size(), 20u);
  const auto expectSameLines = [&](const LineTracingResult& other, const Eigen::Matrix3d& q,
                                 const Eigen::Vector3d& t, double scale)
  {
    ASSERT_EQ(other.Lines.size(), reference.Lines.size()) << testing::Describe(other);
    double worst = 0;
    for (std::size_t l = 0; l < reference.Lines.size(); ++l)
    {
      const TracedLine& a = reference.Lines[l];
      const TracedLine& b = other.Lines[l];
      ASSERT_EQ(a.Faces, b.Faces);
      EXPECT_EQ(a.Family, b.Family);
      EXPECT_EQ(a.EndTermination, b.EndTermination);
      EXPECT_EQ(a.StartTermination, b.StartTermination);
      for (std::size_t i = 0; i < a.Points.size(); ++i)
      {
        worst = std::max(worst, (scale * (q * a.Points[i]) + t - b.Points[i]).norm() / scale);
      }
    }
    EXPECT_LT(worst, 1e-9 * (1 + t.norm()));
  };
  for (const double scale : { 1e-3, 1e3 })
  {
    GeneratedMesh scaled = base;
    scaled.Coordinates *= scale;
    const TriangleMesh m(scaled.Coordinates, scaled.Faces);
    expectSameLines(testing::Trace(m, Estimate(scaled, CurvatureMethod::JetFit)),
      Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), scale);
  }
  const Eigen::Matrix3d q =
    Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(3.5, -2.0, 7.25);
  GeneratedMesh moved = base;
  moved.Coordinates = (q * base.Coordinates).colwise() + t;
  const TriangleMesh m(moved.Coordinates, moved.Faces);

  const auto expectSimilar = [&](const LineTracingResult& other, bool swapped)
  {
    SCOPED_TRACE(testing::Describe(reference) + "\n" + testing::Describe(other));
    const std::array<double, 2> a = FamilyLengths(reference), b = FamilyLengths(other);
    for (std::size_t f = 0; f < 2; ++f)
    {
      const std::size_t g = swapped ? 1 - f : f;
      EXPECT_NEAR(static_cast<double>(other.NumLines[g]),
        static_cast<double>(reference.NumLines[f]),
        0.2 * static_cast<double>(reference.NumLines[f]));
      EXPECT_NEAR(b[g], a[f], 0.05 * a[f]);
      EXPECT_LT(other.UncoveredFraction[g], 0.02);
    }
  };
  std::vector<Index> order;
  const GeneratedMesh permuted = Permuted(base, 9, order);
  const TriangleMesh p(permuted.Coordinates, permuted.Faces);
  expectSimilar(testing::Trace(p, Estimate(permuted, CurvatureMethod::JetFit)), false);
  expectSimilar(testing::Trace(m, Estimate(moved, CurvatureMethod::JetFit)), false);
  GeneratedMesh flipped = base;
  for (Face& f : flipped.Faces)
  {
    std::swap(f[1], f[2]);
  }
  MeshOptions keep;
  keep.OrientClosedOutward = false;
  const TriangleMesh r(flipped.Coordinates, flipped.Faces, keep);
  expectSimilar(testing::Trace(r, EstimateCurvature(r)), true);
}

} // namespace
} // namespace pqmesh
