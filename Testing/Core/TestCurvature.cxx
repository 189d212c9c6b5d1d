// Curvature estimators: conventions, invariants, bad input and threads (fast tests, label
// "core"); the accuracy bars on irregular meshes of analytic surfaces are in
// TestCurvatureAccuracy.cxx (label "accuracy").
#include "AnalyticSurfaces.h"
#include "BadMeshes.h"
#include "Curvature/CurvatureEstimation.h"
#include "Curvature/CurvatureSmoothing.h"
#include "Curvature/FaceTensorCurvature.h"
#include "Curvature/IntegralInvariantCurvature.h"
#include "CurvatureErrors.h"
#include "Mesh/VertexNormals.h"
#include "Support/Parallel.h"

#include <gtest/gtest.h>

namespace pqmesh
{
namespace
{

const CurvatureMethod kMethods[] = { CurvatureMethod::JetFit, CurvatureMethod::FaceTensors,
  CurvatureMethod::IntegralInvariants };

CurvatureOptions Options(CurvatureMethod method)
{
  CurvatureOptions options;
  options.Method = method;
  options.Integral.RadiusFactor = 3;
  return options;
}

void ExpectWellFormed(const TriangleMesh& mesh, const CurvatureField& field)
{
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Eigen::Vector3d n = field.Normals.col(v);
    const Eigen::Vector3d e1 = field.Directions1.col(v);
    const Eigen::Vector3d e2 = field.Directions2.col(v);
    ASSERT_TRUE(
      field.Curvatures.col(v).allFinite() && n.allFinite() && e1.allFinite() && e2.allFinite())
      << "vertex " << v;
    ASSERT_TRUE(std::isfinite(field.Diagnostic[v]));
    if (!field.Valid[v])
    {
      EXPECT_EQ(field.Curvatures.col(v), Eigen::Vector2d::Zero());
      continue;
    }
    EXPECT_GE(field.Curvatures(0, v), field.Curvatures(1, v));
    EXPECT_NEAR(n.norm(), 1, 1e-12);
    EXPECT_NEAR(e1.norm(), 1, 1e-12);
    EXPECT_NEAR(e2.norm(), 1, 1e-12);
    EXPECT_NEAR(e1.dot(e2), 0, 1e-12);
    EXPECT_NEAR(e1.dot(n), 0, 1e-12);
    EXPECT_LT((e1.cross(e2) - n).norm(), 1e-12);
  }
}

TEST(Curvature, SphereWithOutwardNormalsIsPositive)
{
  const auto sphere = testing::MakeSphere(2.0);
  const GeneratedMesh generated = sphere->Mesh(6000, 5);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  for (CurvatureMethod method : kMethods)
  {
    SCOPED_TRACE(ToString(method));
    const CurvatureField field = EstimateCurvature(mesh, Options(method));
    ExpectWellFormed(mesh, field);
    std::vector<double> k;
    for (Index v = 0; v < mesh.NumVertices(); ++v)
    {
      EXPECT_EQ(field.Valid[v], 1);
      EXPECT_GT(field.Normals.col(v).dot(mesh.Point(v)), 0) << "outward";
      k.push_back(field.Curvatures(0, v));
      k.push_back(field.Curvatures(1, v));
    }
    std::nth_element(k.begin(), k.begin() + k.size() / 2, k.end());
    EXPECT_NEAR(k[k.size() / 2], 0.5, 0.02);
  }
  // The thesis' ball domain too.
  CurvatureOptions ball = Options(CurvatureMethod::IntegralInvariants);
  ball.Integral.Domain = IntegralInvariantDomain::Ball;
  ball.Integral.RadiusFactor = 5;
  const CurvatureField field = EstimateCurvature(mesh, ball);
  ExpectWellFormed(mesh, field);
  for (Index v = 0; v < mesh.NumVertices(); v += 97)
  {
    EXPECT_NEAR(field.Curvatures(0, v), 0.5, 0.03);
    EXPECT_NEAR(field.Curvatures(1, v), 0.5, 0.03);
  }
}

TEST(Curvature, ReversingTheOrientationNegatesAndSwaps)
{
  // An open surface oriented the other way: k1' = -k2, k2' = -k1, e1' along e2.
  const auto saddle = testing::MakeHeightField(
    "bowl-saddle",
    [](double x, double y)
    {
      HeightSample s;
      s.Value = 0.4 * x * x - 0.15 * y * y;
      s.Gradient = { 0.8 * x, -0.3 * y };
      s.Hessian << 0.8, 0, 0, -0.3;
      return s;
    },
    StarDomain{});
  const GeneratedMesh up = saddle->Mesh(3000, 2);
  GeneratedMesh down = up;
  for (Face& t : down.Faces)
  {
    std::swap(t[1], t[2]);
  }
  const TriangleMesh upMesh(up.Coordinates, up.Faces);
  const TriangleMesh downMesh(down.Coordinates, down.Faces);
  for (CurvatureMethod method : kMethods)
  {
    SCOPED_TRACE(ToString(method));
    const CurvatureField a = EstimateCurvature(upMesh, Options(method));
    const CurvatureField b = EstimateCurvature(downMesh, Options(method));
    for (Index v = 0; v < upMesh.NumVertices(); ++v)
    {
      if (!a.Valid[v] || upMesh.IsBoundaryVertex(v))
      {
        continue;
      }
      EXPECT_NEAR(b.Curvatures(0, v), -a.Curvatures(1, v), 1e-9);
      EXPECT_NEAR(b.Curvatures(1, v), -a.Curvatures(0, v), 1e-9);
      EXPECT_NEAR((b.Normals.col(v) + a.Normals.col(v)).norm(), 0, 1e-9);
      EXPECT_NEAR(std::abs(b.Directions1.col(v).dot(a.Directions2.col(v))), 1, 1e-6);
    }
  }
}

TEST(Curvature, ThreeAxisEllipsoidKeepsK1AndE1Apart)
{
  // Peers have shipped k1/k2 or direction swaps: on an ellipsoid with three different axes the
  // direction of the larger curvature must match the truth's e1 everywhere it is defined.
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = ellipsoid->Mesh(8000, 4);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  CurvatureOptions ball = Options(CurvatureMethod::IntegralInvariants);
  ball.Integral.Domain = IntegralInvariantDomain::Ball;
  std::vector<CurvatureOptions> all;
  for (CurvatureMethod method : kMethods)
  {
    all.push_back(Options(method));
  }
  all.push_back(ball);
  CurvatureOptions quartic = Options(CurvatureMethod::IntegralInvariants);
  quartic.Integral.PatchDegree = 4;
  quartic.Integral.RadiusFactor = 5;
  all.push_back(quartic);
  for (const CurvatureOptions& options : all)
  {
    SCOPED_TRACE(std::string(ToString(options.Method)) +
                 (options.Integral.Domain == IntegralInvariantDomain::Ball ? " ball" : "") +
                 " patch degree " + std::to_string(options.Integral.PatchDegree));
    const CurvatureField field = EstimateCurvature(mesh, options);
    ExpectWellFormed(mesh, field);
    const testing::CurvatureErrorReport report =
      testing::MeasureCurvatureErrors(mesh, field, *ellipsoid);
    EXPECT_LT(report.Interior.MedianAngle, 3.0) << report.Interior;
    EXPECT_LT(report.Interior.P95Angle, 15.0) << report.Interior;
    EXPECT_LT(report.Interior.MedianK, 0.12) << report.Interior;
  }
}

TEST(Curvature, PlanesAreExactlyFlat)
{
  const GeneratedMesh grid = testing::MakeGrid(12);
  GeneratedMesh jittered = grid;
  for (Eigen::Index v = 0; v < jittered.Coordinates.cols(); ++v)
  {
    jittered.Coordinates(0, v) += 0.2 * std::sin(3.0 * v);
    jittered.Coordinates(1, v) += 0.2 * std::cos(5.0 * v);
  }
  const TriangleMesh mesh(jittered.Coordinates, jittered.Faces);
  CurvatureOptions ball = Options(CurvatureMethod::IntegralInvariants);
  ball.Integral.Domain = IntegralInvariantDomain::Ball;
  for (const CurvatureOptions& options :
    { Options(CurvatureMethod::JetFit), Options(CurvatureMethod::FaceTensors),
      Options(CurvatureMethod::IntegralInvariants), ball })
  {
    const CurvatureField field = EstimateCurvature(mesh, options);
    ExpectWellFormed(mesh, field);
    for (Index v = 0; v < mesh.NumVertices(); ++v)
    {
      ASSERT_TRUE(field.Valid[v]);
      EXPECT_NEAR(field.Curvatures(0, v), 0, 1e-9);
      EXPECT_NEAR(field.Curvatures(1, v), 0, 1e-9);
    }
  }
}

TEST(Curvature, BallMomentsAreExact)
{
  // The ball neighbourhood of a point on a sphere of radius 1 is a lens of volume
  // pi r^3 (8 - 3 r) / 12; the mesh's, an inscribed polyhedron, converges at second order.
  const auto sphere = testing::MakeSphere(1.0);
  double previous = 1;
  for (int vertices : { 5000, 20000 })
  {
    const GeneratedMesh generated = sphere->Mesh(vertices, 3);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    for (double r : { 0.1, 0.3 })
    {
      const BallMoments moments = ComputeBallMoments(mesh, 100, r);
      ASSERT_TRUE(moments.Closed);
      const double exact = M_PI * r * r * r * (8 - 3 * r) / 12;
      const double error = std::abs(moments.Volume - exact) / exact;
      EXPECT_LT(error, 0.01) << vertices << " vertices, r " << r;
      if (r == 0.1)
      {
        EXPECT_LT(error, 0.5 * previous) << "second-order convergence";
        previous = error;
      }
      // By symmetry the first moment points along the normal.
      const Eigen::Vector3d normal = mesh.Point(100).normalized();
      EXPECT_LT((moments.First - moments.First.dot(normal) * normal).norm(), 1e-3 * r * r * r * r);
    }
  }
  // Near the boundary of an open surface the ball is not closed off.
  const GeneratedMesh grid = testing::MakeGrid(6);
  const TriangleMesh flat(grid.Coordinates, grid.Faces);
  EXPECT_FALSE(ComputeBallMoments(flat, 0, 0.5).Closed);
  const BallMoments middle = ComputeBallMoments(flat, 24, 1.5); // vertex (3, 3)
  ASSERT_TRUE(middle.Closed);
  EXPECT_NEAR(middle.Volume, 2 * M_PI / 3 * 1.5 * 1.5 * 1.5, 1e-12) << "a half ball";
}

// Multi-scale radii stop growing where the surface surely bends away within the next radius
// (r max|k| > 1 beyond the fit's noise): no graph over the tangent disc represents it there. On
// a noisy torus of tube radius 0.75 (|k| = 1.33 across the tube) with radii 0.3, 0.42, 0.6,
// 0.85 and 1.2, no vertex keeps 1.2 (r |k| = 1.6); without the stop 3,377 of the 6,000 did.
TEST(Curvature, MultiScaleRadiiStopWhereTheSurfaceBendsAway)
{
  const auto torus = testing::MakeTorus(2.0, 0.75);
  GeneratedMesh generated = torus->Mesh(6000, 4);
  testing::AddNormalNoise(generated, *torus, 0.1, 2);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  CurvatureOptions options = Options(CurvatureMethod::IntegralInvariants);
  options.Integral.Radius = 0.3;
  options.Integral.Scales = 5;
  options.Integral.PatchDegree = 4;
  const CurvatureField field = EstimateCurvature(mesh, options);
  int largest = 0;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    ASSERT_TRUE(field.Valid[v]);
    largest += field.Diagnostic[v] > 1.0 ? 1 : 0; // the selected radius
  }
  EXPECT_EQ(largest, 0);
}

TEST(Curvature, ResultsDoNotDependOnThreads)
{
  const auto torus = testing::MakeTorus(2.0, 0.75);
  const GeneratedMesh generated = torus->Mesh(6000, 8);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  std::vector<CurvatureOptions> settings;
  for (CurvatureMethod method : kMethods)
  {
    settings.push_back(Options(method));
  }
  CurvatureOptions multiScale = Options(CurvatureMethod::IntegralInvariants);
  multiScale.Integral.Scales = 3;
  settings.push_back(multiScale);
  for (CurvatureOptions options : settings)
  {
    const CurvatureMethod method = options.Method;
    options.SmoothingIterations = 2;
    SetThreadCount(1);
    const CurvatureField one = EstimateCurvature(mesh, options);
    SetThreadCount(0);
    const CurvatureField all = EstimateCurvature(mesh, options);
    EXPECT_EQ(one.Curvatures, all.Curvatures) << ToString(method);
    EXPECT_EQ(one.Directions1, all.Directions1) << ToString(method);
    EXPECT_EQ(one.Normals, all.Normals) << ToString(method);
    EXPECT_EQ(one.Valid, all.Valid) << ToString(method);
    EXPECT_EQ(one.Diagnostic, all.Diagnostic) << ToString(method);
  }
}

TEST(Curvature, BadNeighbourhoodsAreFlaggedNeverNaN)
{
  // A sphere, a lone triangle, an unreferenced point, and a fan of valence 200.
  GeneratedMesh mesh = testing::MakeSphere(1.0)->Mesh(800, 2);
  auto add = [&mesh](const Eigen::Vector3d& p)
  {
    mesh.Coordinates.conservativeResize(3, mesh.Coordinates.cols() + 1);
    mesh.Coordinates.col(mesh.Coordinates.cols() - 1) = p;
    return static_cast<Index>(mesh.Coordinates.cols() - 1);
  };
  const Index a = add({ 5, 0, 0 }), b = add({ 6, 0, 0 }), c = add({ 5, 1, 0 });
  mesh.Faces.push_back({ a, b, c });
  add({ 9, 9, 9 });
  const Index hub = add({ 0, 5, 0 });
  std::vector<Index> rim;
  for (int i = 0; i < 200; ++i)
  {
    const double t = 2 * M_PI * i / 200;
    rim.push_back(add({ std::cos(t), 5 + 0.2 * std::sin(3 * t), std::sin(t) }));
  }
  for (int i = 0; i < 200; ++i)
  {
    mesh.Faces.push_back({ hub, rim[i], rim[(i + 1) % 200] });
  }
  const TriangleMesh built(mesh.Coordinates, mesh.Faces);
  for (CurvatureMethod method : kMethods)
  {
    SCOPED_TRACE(ToString(method));
    CurvatureOptions options = Options(method);
    options.Integral.PatchDegree = 4; // the most demanding fit: 15 coefficients
    const CurvatureField field = EstimateCurvature(built, options);
    ExpectWellFormed(built, field);
    EXPECT_FALSE(field.Valid[a]) << "three vertices cannot be fitted";
    EXPECT_FALSE(field.Valid[built.NumVertices() - 202]) << "the unreferenced point";
  }
}

TEST(Curvature, SmoothingCarriesDirectionsIntoUmbilicRegions)
{
  // On a noisy, nearly umbilic ellipsoid the directions are mostly noise; smoothing makes
  // neighbouring directions agree (higher confidence) and averages the noise out of the tensors.
  const auto ellipsoid = testing::MakeEllipsoid(1.2, 1.0, 1.0);
  GeneratedMesh generated = ellipsoid->Mesh(4000, 6);
  testing::AddNormalNoise(generated, *ellipsoid, 0.05, 1);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  CurvatureOptions options = Options(CurvatureMethod::JetFit);
  const CurvatureField raw = EstimateCurvature(mesh, options);
  options.SmoothingIterations = 20;
  const CurvatureField smooth = EstimateCurvature(mesh, options);
  ExpectWellFormed(mesh, smooth);
  auto mean = [](const std::vector<double>& values)
  {
    double sum = 0;
    for (double v : values)
    {
      sum += v;
    }
    return sum / static_cast<double>(values.size());
  };
  EXPECT_GT(mean(DirectionConfidence(mesh, smooth)), mean(DirectionConfidence(mesh, raw)) + 0.05);
  const auto rawError = testing::MeasureCurvatureErrors(mesh, raw, *ellipsoid).Interior;
  const auto smoothError = testing::MeasureCurvatureErrors(mesh, smooth, *ellipsoid).Interior;
  EXPECT_LT(smoothError.MedianK, rawError.MedianK) << rawError << " -> " << smoothError;
}

TEST(Curvature, OptionsAreChecked)
{
  const GeneratedMesh grid = testing::MakeGrid(3);
  const TriangleMesh mesh(grid.Coordinates, grid.Faces);
  CurvatureOptions options;
  options.SmoothingIterations = -1;
  EXPECT_THROW(EstimateCurvature(mesh, options), InputError);
  options = {};
  options.Jet.Degree = 5;
  EXPECT_THROW(EstimateCurvature(mesh, options), InputError);
  options = {};
  options.Method = CurvatureMethod::IntegralInvariants;
  options.Integral.Radius = -1;
  options.Integral.RadiusFactor = 0;
  EXPECT_THROW(EstimateCurvature(mesh, options), InputError);
  options.Integral = {};
  options.Integral.PatchDegree = 5;
  EXPECT_THROW(EstimateCurvature(mesh, options), InputError);
  options.Integral = {};
  options.Integral.Scales = 0;
  EXPECT_THROW(EstimateCurvature(mesh, options), InputError);
  options.Integral.Scales = 3;
  options.Integral.ScaleRatio = 1;
  EXPECT_THROW(EstimateCurvature(mesh, options), InputError);
  options.Integral.ScaleRatio = 2;
  options.Integral.ConfidenceFactor = std::nan("");
  EXPECT_THROW(EstimateCurvature(mesh, options), InputError);
  options.Integral.ConfidenceFactor = 2;
  options.Integral.Domain = IntegralInvariantDomain::Ball;
  EXPECT_THROW(EstimateCurvature(mesh, options), InputError) << "multi-scale needs the patch";
  options.Integral.Domain = IntegralInvariantDomain::Patch;
  EXPECT_NO_THROW(EstimateCurvature(mesh, options));
  CurvatureMethod method;
  EXPECT_TRUE(ParseCurvatureMethod("ii", method));
  EXPECT_EQ(method, CurvatureMethod::IntegralInvariants);
  EXPECT_FALSE(ParseCurvatureMethod("best", method));
}

TEST(Curvature, ProgressCanCancel)
{
  const GeneratedMesh generated = testing::MakeSphere(1.0)->Mesh(3000, 1);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  for (CurvatureMethod method : kMethods)
  {
    CurvatureOptions options = Options(method);
    int calls = 0;
    options.Progress = [&calls](double fraction)
    {
      EXPECT_GE(fraction, 0.0);
      EXPECT_LE(fraction, 1.0);
      return ++calls < 3;
    };
    EXPECT_THROW(EstimateCurvature(mesh, options), CancelledError) << ToString(method);
  }
}

} // namespace
} // namespace pqmesh
