// The relative sphere's analytic representations and the relative curvature tensor: the
// envelope and inverse Weingarten map against closed forms and finite differences, rotations,
// S = s·R, the unit sphere giving back the classical tensor, conjugacy, non-convexity.
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "CurvatureErrors.h"
#include "Mesh/PointIndex.h"
#include "Relative/MeshRelativeSphere.h"
#include "Relative/NormalMatching.h"
#include "Relative/PrescribedUmbilics.h"
#include "Relative/RelativeCurvature.h"
#include "Relative/RelativeSphere.h"
#include "Relative/SphericalHarmonicRotation.h"
#include "Relative/SphericalHarmonics.h"
#include "Support/Error.h"
#include "Support/Parallel.h"

#include <gtest/gtest.h>

#include <random>
#include <tuple>

namespace pqmesh
{
namespace
{

std::vector<Eigen::Vector3d> RandomNormals(int count, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss;
  std::vector<Eigen::Vector3d> normals;
  while (static_cast<int>(normals.size()) < count)
  {
    const Eigen::Vector3d x(gauss(random), gauss(random), gauss(random));
    if (x.norm() > 1e-3)
    {
      normals.push_back(x.normalized());
    }
  }
  return normals;
}

// The envelope y(n) is the point with normal n on R, ⟨y, n⟩ = h, and dν⁻¹ is the derivative
// of y along the sphere of normals (central differences along two tangent directions).
void ExpectConsistent(const RelativeSphere& sphere, const Eigen::Vector3d& n, double tolerance)
{
  const SupportSample sample = sphere.Evaluate(n);
  EXPECT_NEAR(sample.Point.dot(n), sample.Value, 1e-12 * sample.Value);
  EXPECT_LT((sample.InverseWeingarten * n).norm(), 1e-9 * sample.InverseWeingarten.norm());
  EXPECT_LT((sample.InverseWeingarten - sample.InverseWeingarten.transpose()).norm(),
    1e-12 * sample.InverseWeingarten.norm());
  Eigen::Vector3d t1 = n.unitOrthogonal();
  const Eigen::Vector3d t2 = n.cross(t1);
  for (const Eigen::Vector3d& t : { t1, t2 })
  {
    const double step = 1e-5;
    const Eigen::Vector3d forward = sphere.Evaluate((n + step * t).normalized()).Point;
    const Eigen::Vector3d backward = sphere.Evaluate((n - step * t).normalized()).Point;
    const Eigen::Vector3d difference = (forward - backward) / (2 * step);
    EXPECT_LT((difference - sample.InverseWeingarten * t).norm(),
      tolerance * (1 + sample.InverseWeingarten.norm()))
      << sphere.Describe() << " at " << n.transpose();
  }
}

TEST(RelativeSphere, SphereEllipsoidSuperellipsoidAreConsistent)
{
  const auto sphere = RelativeSphere::Sphere(2.5);
  const auto ellipsoid = RelativeSphere::Ellipsoid(2, 0.7, 1.4);
  const auto superellipsoid = RelativeSphere::Superellipsoid(2, 0.7, 1.4, 2.5);
  for (const Eigen::Vector3d& n : RandomNormals(200, 1))
  {
    ExpectConsistent(*sphere, n, 1e-6);
    ExpectConsistent(*ellipsoid, n, 1e-6);
    ExpectConsistent(*superellipsoid, n, 1e-5);
    // The envelope lies on the surface the support function describes.
    const Eigen::Vector3d y = ellipsoid->Evaluate(n).Point;
    EXPECT_NEAR(
      std::pow(y.x() / 2, 2) + std::pow(y.y() / 0.7, 2) + std::pow(y.z() / 1.4, 2), 1, 1e-12);
    const Eigen::Vector3d z = superellipsoid->Evaluate(n).Point;
    EXPECT_NEAR(std::pow(std::abs(z.x() / 2), 2.5) + std::pow(std::abs(z.y() / 0.7), 2.5) +
                  std::pow(std::abs(z.z() / 1.4), 2.5),
      1, 1e-12);
    // ... with normal n: the implicit gradient is parallel to n.
    const Eigen::Vector3d gradient(y.x() / 4, y.y() / 0.49, y.z() / 1.96);
    EXPECT_LT((gradient.normalized() - n).norm(), 1e-12);
  }
  const SupportSample s = sphere->Evaluate(Eigen::Vector3d(0, 0.6, 0.8));
  EXPECT_NEAR(s.Value, 2.5, 1e-15);
  EXPECT_LT((s.Point - Eigen::Vector3d(0, 1.5, 2.0)).norm(), 1e-15);
}

TEST(RelativeSphere, PrincipalRadiiOfTheEllipsoid)
{
  // At the end of the a-axis of the ellipsoid (a, b, c) the principal radii are b²/a, c²/a.
  const auto ellipsoid = RelativeSphere::Ellipsoid(3, 2, 1);
  const SupportSample tip = ellipsoid->Evaluate(Eigen::Vector3d::UnitX());
  EXPECT_LT((tip.Point - Eigen::Vector3d(3, 0, 0)).norm(), 1e-15);
  EXPECT_NEAR(tip.InverseWeingarten(1, 1), 4.0 / 3, 1e-14);
  EXPECT_NEAR(tip.InverseWeingarten(2, 2), 1.0 / 3, 1e-14);
  // The superellipsoid with l = 2 is the ellipsoid.
  const auto round = RelativeSphere::Superellipsoid(3, 2, 1, 2);
  for (const Eigen::Vector3d& n : RandomNormals(50, 2))
  {
    const SupportSample a = ellipsoid->Evaluate(n), b = round->Evaluate(n);
    EXPECT_NEAR(a.Value, b.Value, 1e-12);
    EXPECT_LT((a.InverseWeingarten - b.InverseWeingarten).norm(), 1e-10);
  }
}

TEST(RelativeSphere, RotationRotatesEverything)
{
  auto ellipsoid = RelativeSphere::Ellipsoid(3, 2, 1);
  const auto fixed = RelativeSphere::Ellipsoid(3, 2, 1);
  const Eigen::Matrix3d q = RotationFromDegrees(30, -50, 115);
  ellipsoid->SetRotation(q);
  for (const Eigen::Vector3d& n : RandomNormals(50, 3))
  {
    const SupportSample rotated = ellipsoid->Evaluate(q * n);
    const SupportSample original = fixed->Evaluate(n);
    EXPECT_NEAR(rotated.Value, original.Value, 1e-12);
    EXPECT_LT((rotated.Point - q * original.Point).norm(), 1e-12);
    EXPECT_LT(
      (rotated.InverseWeingarten - q * original.InverseWeingarten * q.transpose()).norm(), 1e-12);
  }
  // 90° about x takes the y axis to z.
  EXPECT_LT(
    (RotationFromDegrees(90, 0, 0) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(),
    1e-15);
  EXPECT_THROW(ellipsoid->SetRotation(2 * Eigen::Matrix3d::Identity()), InputError);
  EXPECT_THROW(ellipsoid->SetRotation(-Eigen::Matrix3d::Identity()), InputError);
}

// The studio turns R with the mouse and writes the result as --sphere-rotate angles: the
// angles give back the rotation, and angles in range give back themselves.
TEST(RelativeSphere, DegreesFromRotationInvertsRotationFromDegrees)
{
  for (const Eigen::Vector3d& angles : { Eigen::Vector3d(30, -50, 115), Eigen::Vector3d(0, 0, 0),
         Eigen::Vector3d(-170, 80, -10), Eigen::Vector3d(180, 0, 0), Eigen::Vector3d(10, 89.9, 20),
         Eigen::Vector3d(0, -90, 0), Eigen::Vector3d(0, 0, -179) })
  {
    const Eigen::Matrix3d q = RotationFromDegrees(angles[0], angles[1], angles[2]);
    const Eigen::Vector3d back = DegreesFromRotation(q);
    EXPECT_LT((RotationFromDegrees(back[0], back[1], back[2]) - q).norm(), 1e-12) << angles;
    EXPECT_LE(std::abs(back[1]), 90.0 + 1e-9);
    if (std::abs(angles[1]) < 89 && angles[0] > -180 && angles[2] > -180)
    {
      EXPECT_LT((back - angles).norm(), 1e-9) << angles << " gave " << back;
    }
  }
  // Random rotations, uniformly.
  for (int i = 0; i < 200; ++i)
  {
    const Eigen::Matrix3d q = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const Eigen::Vector3d back = DegreesFromRotation(q);
    EXPECT_LT((RotationFromDegrees(back[0], back[1], back[2]) - q).norm(), 1e-12);
  }
}

TEST(RelativeSphere, BadParametersAreInputErrors)
{
  EXPECT_THROW(RelativeSphere::Sphere(0), InputError);
  EXPECT_THROW(RelativeSphere::Ellipsoid(1, -1, 1), InputError);
  EXPECT_THROW(RelativeSphere::Ellipsoid(1, std::nan(""), 1), InputError);
  EXPECT_THROW(RelativeSphere::Superellipsoid(1, 1, 1, 1), InputError);
  EXPECT_THROW(RelativeSphere::Superellipsoid(1, 1, 1, INFINITY), InputError);
  // Near a coordinate plane the boxy superellipsoid is flat: large, finite radii.
  const auto boxy = RelativeSphere::Superellipsoid(1, 1, 1, 4);
  const SupportSample s = boxy->Evaluate(Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(s.Point.allFinite() && s.InverseWeingarten.allFinite());
  EXPECT_GT(s.InverseWeingarten(0, 0), 1e10);
}

TEST(RelativeSphere, SurveyFindsTheMostAnisotropicNormal)
{
  // Ellipsoid (3, 2, 1): at the ends of the middle axis the radii are 9/2 and 1/2, ratio 9, the
  // largest; the smallest radius 1/3 is at the ends of the long axis.
  const RelativeSphereSurvey survey = SurveyRelativeSphere(*RelativeSphere::Ellipsoid(3, 2, 1));
  EXPECT_EQ(survey.Samples, 20000u);
  EXPECT_GT(survey.MaximumRatio, 8.9);
  EXPECT_LE(survey.MaximumRatio, 9.0 + 1e-9);
  EXPECT_GT(std::abs(survey.MaximumRatioNormal.y()), 0.99);
  EXPECT_NEAR(survey.MinimumRadius, 1.0 / 3, 1e-3);
  EXPECT_GT(std::abs(survey.MinimumRadiusNormal.x()), 0.99);
  EXPECT_NEAR(survey.MinimumAngleBound, std::acos(0.8) * 180 / M_PI, 0.1);
  EXPECT_NEAR(SurveyRelativeSphere(*RelativeSphere::Sphere(2)).MinimumAngleBound, 90, 1e-9);
}

// Every vertex valid, R convex at every normal, and k1R = k2R = 1/s within `tolerance`.
void ExpectRelativelyUmbilic(const RelativeCurvatureField& field, double s, double tolerance)
{
  EXPECT_EQ(field.NumNonConvex, 0u);
  for (Index v = 0; v < field.NumVertices(); ++v)
  {
    ASSERT_TRUE(field.Valid[v]) << "vertex " << v;
    EXPECT_NEAR(field.Curvatures(0, v) * s, 1, tolerance) << "vertex " << v;
    EXPECT_NEAR(field.Curvatures(1, v) * s, 1, tolerance) << "vertex " << v;
  }
}

TEST(RelativeCurvature, SurfaceSimilarToTheSphereIsRelativelyUmbilic)
{
  // S = s·R: k1R = k2R = 1/s and the Gauss image is S / s, for the exact field of S, and
  // within the estimator's error for stage 1's estimate.
  const double s = 2.5;
  const auto sphere = RelativeSphere::Ellipsoid(3, 2, 1);
  const auto surface = testing::MakeEllipsoid(3 * s, 2 * s, 1 * s);
  const GeneratedMesh generated = surface->Mesh(6000, 5);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const RelativeCurvatureField exact =
    ComputeRelativeCurvature(testing::TruthField(*surface, mesh), *sphere);
  ExpectRelativelyUmbilic(exact, s, 1e-9);
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    EXPECT_LT((exact.GaussImage.col(v) * s - mesh.Point(v)).norm(), 1e-9 * s);
  }
  const RelativeCurvatureField estimated =
    ComputeRelativeCurvature(EstimateCurvature(mesh), *sphere);
  std::vector<double> errors;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    errors.push_back(std::abs(estimated.Curvatures(0, v) * s - 1));
    errors.push_back(std::abs(estimated.Curvatures(1, v) * s - 1));
  }
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.01) << "median relative error of k1R, k2R";
}

TEST(RelativeCurvature, UnitSphereGivesBackTheClassicalTensor)
{
  const auto surface = testing::MakeTorus(2.0, 0.75);
  const GeneratedMesh generated = surface->Mesh(4000, 6);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField classical = EstimateCurvature(mesh);
  const RelativeCurvatureField relative =
    ComputeRelativeCurvature(classical, *RelativeSphere::Sphere(1));
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    ASSERT_TRUE(relative.Valid[v]);
    EXPECT_NEAR(relative.Curvatures(0, v), classical.Curvatures(0, v), 1e-12);
    EXPECT_NEAR(relative.Curvatures(1, v), classical.Curvatures(1, v), 1e-12);
    EXPECT_NEAR(std::abs(relative.Directions1.col(v).dot(classical.Directions1.col(v))), 1, 1e-9);
    EXPECT_NEAR(relative.Angles[v], 90, 1e-6);
    EXPECT_LT((relative.GaussImage.col(v) - classical.Normals.col(v)).norm(), 1e-15);
  }
}

TEST(RelativeCurvature, DirectionsAreConjugateAndThreadIndependent)
{
  const auto surface = testing::MakeTorus(2.0, 0.75);
  const GeneratedMesh generated = surface->Mesh(4000, 7);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField classical = EstimateCurvature(mesh);
  auto sphere = RelativeSphere::Superellipsoid(2, 0.7, 1.4, 2.5);
  sphere->SetRotation(RotationFromDegrees(10, 20, 30));
  SetThreadCount(1);
  const RelativeCurvatureField one = ComputeRelativeCurvature(classical, *sphere);
  SetThreadCount(0);
  const RelativeCurvatureField relative = ComputeRelativeCurvature(classical, *sphere);
  EXPECT_EQ(one.Curvatures, relative.Curvatures);
  EXPECT_EQ(one.Directions1, relative.Directions1);
  double smallestAngle = 90;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    ASSERT_TRUE(relative.Valid[v]);
    const Eigen::Matrix3d second = classical.Tensor(v); // II as a 3×3 form on the tangent plane
    const Eigen::Vector3d e1 = relative.Directions1.col(v), e2 = relative.Directions2.col(v);
    const double scale = std::abs(e1.dot(second * e1)) + std::abs(e2.dot(second * e2));
    EXPECT_LT(std::abs(e1.dot(second * e2)), 1e-12 * scale) << "vertex " << v;
    EXPECT_GE(relative.Curvatures(0, v), relative.Curvatures(1, v));
    EXPECT_GT(e1.cross(e2).dot(classical.Normals.col(v)), 0);
    smallestAngle = std::min(smallestAngle, relative.Angles[v]);
  }
  EXPECT_LT(smallestAngle, 80) << "a non-spherical R makes the directions non-orthogonal";
  EXPECT_GE(smallestAngle, SurveyRelativeSphere(*sphere).MinimumAngleBound - 0.5)
    << "thesis 2.2.3: no relative directions closer than R's conjugate directions allow";
}

TEST(RelativeCurvature, InvalidInputStaysInvalidNeverNaN)
{
  CurvatureField field(3);
  for (Index v = 0; v < 3; ++v)
  {
    field.SetInvalid(v, Eigen::Vector3d::UnitZ());
  }
  field.Valid[1] = 1;
  field.Curvatures.col(1) << 1, -1;
  const RelativeCurvatureField relative =
    ComputeRelativeCurvature(field, *RelativeSphere::Ellipsoid(1, 2, 3));
  EXPECT_FALSE(relative.Valid[0]);
  EXPECT_TRUE(relative.Valid[1]);
  EXPECT_TRUE(relative.Curvatures.allFinite() && relative.Directions1.allFinite() &&
              relative.GaussImage.allFinite());
}

} // namespace
} // namespace pqmesh

namespace pqmesh
{
namespace
{

TEST(RelativeSphere, SphericalHarmonicsAreConsistentAndRotate)
{
  auto sphere = RelativeSphere::SphericalHarmonics(
    FitSphericalHarmonics(*RelativeSphere::Ellipsoid(2, 1.5, 1), 12));
  EXPECT_EQ(sphere->Describe(), "spherical harmonics of degree 12");
  for (const Eigen::Vector3d& n : RandomNormals(30, 11))
  {
    ExpectConsistent(*sphere, n, 1e-6);
  }
  // A rotation of R is the rotation of its coefficients.
  const Eigen::Matrix3d q = RotationFromDegrees(10, 20, 30);
  const SphericalHarmonicCoefficients fitted = FitSphericalHarmonics(*sphere, 12);
  auto rotated = RelativeSphere::SphericalHarmonics(RotateSphericalHarmonics(fitted, q));
  sphere->SetRotation(q);
  for (const Eigen::Vector3d& n : RandomNormals(30, 12))
  {
    const SupportSample a = sphere->Evaluate(n), b = rotated->Evaluate(n);
    EXPECT_NEAR(a.Value, b.Value, 1e-12);
    EXPECT_LT((a.Point - b.Point).norm(), 1e-11);
    EXPECT_LT((a.InverseWeingarten - b.InverseWeingarten).norm(), 1e-10);
  }
}

TEST(RelativeSphere, SuperellipsoidFittedAtDegree35IsConvex)
{
  // The thesis' architectural example 1: a1 = 2, a2 = 0.7, a3 = 1.4, l = 2.5. Its support
  // function is not smooth where a normal lies in a coordinate plane (R is flat there), so the
  // expansion converges slowly, yet at degree 35 it is strictly convex.
  const auto analytic = RelativeSphere::Superellipsoid(2, 0.7, 1.4, 2.5);
  const SphericalHarmonicCoefficients fitted = FitSphericalHarmonics(*analytic, 35);
  const auto sphere = RelativeSphere::SphericalHarmonics(fitted);
  const RelativeSphereSurvey survey = SurveyRelativeSphere(*sphere, 100000);
  EXPECT_GT(survey.MinimumRadius, 0) << "at " << survey.MinimumRadiusNormal.transpose();
  // (The analytic R's smallest radius is 0.37; the fit's, 0.20, is where it rings most.)
  EXPECT_GT(survey.MinimumRadius, 0.1);
  double worst = 0;
  for (const Eigen::Vector3d& n : RandomNormals(2000, 13))
  {
    worst = std::max(worst, (sphere->Evaluate(n).Point - analytic->Evaluate(n).Point).norm());
  }
  EXPECT_LT(worst, 0.1) << "the envelope is close to the superellipsoid (largest axis 2)";
}

TEST(RelativeCurvature, SurfaceSimilarToASphericalHarmonicFitIsRelativelyUmbilic)
{
  // S = s·E with the exact field of S, R the spherical-harmonic fit of E: k1R = k2R = 1/s up to
  // the fit's truncation error, which falls geometrically with the degree (relative.md's
  // table): E (2, 1.5, 1) at degree 20 and the more eccentric (3, 2, 1) at degree 30.
  const double s = 2.5;
  for (const auto& [a, b, c, degree] : { std::tuple{ 2.0, 1.5, 1.0, 20 }, { 3.0, 2.0, 1.0, 30 } })
  {
    const auto sphere = RelativeSphere::SphericalHarmonics(
      FitSphericalHarmonics(*RelativeSphere::Ellipsoid(a, b, c), degree));
    const auto surface = testing::MakeEllipsoid(a * s, b * s, c * s);
    const GeneratedMesh generated = surface->Mesh(6000, 5);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    SCOPED_TRACE(std::to_string(a) + ", " + std::to_string(b) + ", " + std::to_string(c));
    ExpectRelativelyUmbilic(
      ComputeRelativeCurvature(testing::TruthField(*surface, mesh), *sphere), s, 1e-3);
  }
}

} // namespace
} // namespace pqmesh

namespace pqmesh
{
namespace
{

TriangleMesh EllipsoidMesh(double a, double b, double c, int vertices, std::uint64_t seed)
{
  const GeneratedMesh generated = testing::MakeEllipsoid(a, b, c)->Mesh(vertices, seed);
  return TriangleMesh(generated.Coordinates, generated.Faces);
}

TEST(RelativeSphere, MeshSimilarToTheSurfaceIsRelativelyUmbilic)
{
  // S = s·R as meshes, both curvatures estimated by stage 1: every normal of S matches R's
  // vertex exactly and k1R = k2R = 1/s at every vertex.
  const double s = 2.5;
  const TriangleMesh r = EllipsoidMesh(3, 2, 1, 3000, 8);
  const TriangleMesh surface(r.GetPoints() * s, r.GetFaces());
  const auto sphere = MakeMeshRelativeSphere(r);
  EXPECT_EQ(sphere->Describe(), "mesh of " + std::to_string(r.NumVertices()) + " vertices");
  const RelativeCurvatureField field =
    ComputeRelativeCurvature(EstimateCurvature(surface), *sphere);
  ExpectRelativelyUmbilic(field, s, 1e-3);
  for (Index v = 0; v < surface.NumVertices(); ++v)
  {
    EXPECT_LT((field.GaussImage.col(v) - r.Point(v)).norm(), 1e-9);
  }
}

TEST(RelativeSphere, MeshMatchesTheAnalyticSphereItApproximates)
{
  // R: an irregular mesh of the ellipsoid (3, 2, 1), inward-oriented (it is turned); S: another
  // mesh of 2.5 times that ellipsoid with its exact field. The match interpolates R's estimated
  // curvature between vertices: the relative curvatures are 1/s within R's estimation error.
  const double s = 2.5;
  const TriangleMesh outward = EllipsoidMesh(3, 2, 1, 8000, 9);
  std::vector<Face> inward = outward.GetFaces();
  for (Face& face : inward)
  {
    std::swap(face[1], face[2]);
  }
  MeshOptions keep;
  keep.OrientClosedOutward = false;
  const auto sphere = MakeMeshRelativeSphere(TriangleMesh(outward.GetPoints(), inward, keep));
  const auto surface = testing::MakeEllipsoid(3 * s, 2 * s, 1 * s);
  const GeneratedMesh generated = surface->Mesh(4000, 10);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const RelativeCurvatureField field =
    ComputeRelativeCurvature(testing::TruthField(*surface, mesh), *sphere);
  std::vector<double> errors;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    ASSERT_TRUE(field.Valid[v]);
    errors.push_back(
      std::max(std::abs(field.Curvatures(0, v) * s - 1), std::abs(field.Curvatures(1, v) * s - 1)));
  }
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.015) << "median (0.9% measured)";
  EXPECT_LT(errors[errors.size() * 95 / 100], 0.08) << "95th percentile (5.2% measured)";
}

TEST(RelativeSphere, TessellationIsOnROutwardWithItsRadii)
{
  auto sphere = RelativeSphere::Ellipsoid(3, 2, 1);
  sphere->SetRotation(RotationFromDegrees(0, 30, 0));
  const RelativeSphereSurface surface = TessellateRelativeSphere(*sphere, 3);
  EXPECT_EQ(surface.Faces.size(), 20u * 64);
  EXPECT_EQ(surface.Coordinates.cols(), 642);
  const Eigen::Matrix3d q = sphere->GetRotation();
  for (Index v = 0; v < surface.Coordinates.cols(); ++v)
  {
    const Eigen::Vector3d local = q.transpose() * surface.Coordinates.col(v);
    EXPECT_NEAR(local.cwiseQuotient(Eigen::Vector3d(3, 2, 1)).squaredNorm(), 1, 1e-12);
    EXPECT_GT(surface.Radii(0, v), 1.0 / 3 - 1e-9);
    EXPECT_LE(surface.Radii(0, v), surface.Radii(1, v));
  }
  for (const Face& f : surface.Faces)
  {
    const Eigen::Vector3d a = surface.Coordinates.col(f[0]), b = surface.Coordinates.col(f[1]),
                          c = surface.Coordinates.col(f[2]);
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0) << "outward";
  }
  EXPECT_THROW(TessellateRelativeSphere(*sphere, 9), InputError);
}

// How many normals of S the thesis' walk (algorithms 6.1/6.2) matches to a vertex that is not the
// best, checking that the index finds the best and the walk a local maximum.
std::size_t EarlyStops(const TriangleMesh& r, const Points& rNormals)
{
  const GeneratedMesh torus = testing::MakeTorus(2, 0.75)->Mesh(5000, 13);
  const TriangleMesh s(torus.Coordinates, torus.Faces);
  const Points sNormals = EstimateCurvature(s).Normals;
  const std::vector<Index> walked = MatchNormalsByWalk(s, sNormals, r, rNormals);
  const std::vector<Index> indexed = MatchNormalsByIndex(sNormals, PointIndex(rNormals));
  std::size_t early = 0;
  for (Index v = 0; v < s.NumVertices(); ++v)
  {
    const Eigen::Vector3d n = sNormals.col(v);
    const double best = rNormals.col(indexed[v]).dot(n);
    for (Index w = 0; w < r.NumVertices(); w += 97)
    {
      EXPECT_LE(rNormals.col(w).dot(n), best + 1e-15) << "the index finds the maximum";
    }
    for (const Index u : r.VertexNeighbors(walked[v]))
    {
      EXPECT_LE(rNormals.col(u).dot(n), rNormals.col(walked[v]).dot(n)) << "a local maximum";
    }
    early += rNormals.col(walked[v]).dot(n) < best - 1e-12 ? 1 : 0;
  }
  return early;
}

TEST(NormalMatching, TheIndexIsExactWhereTheThesisWalksStopEarly)
{
  // R with evenly spread normals (TessellateRelativeSphere, as the thesis recommends for a
  // mesh R): the walk finds the best vertex. An irregular mesh of a very anisotropic
  // ellipsoid: its normals form a skewed triangulation on which the walk often stops at a
  // vertex that no neighbour beats but another vertex does (thesis 6.1 expects it never to);
  // the index is exact for both.
  const auto ellipsoid = RelativeSphere::Ellipsoid(2, 0.7, 1.4);
  const RelativeSphereSurface even = TessellateRelativeSphere(*ellipsoid, 4);
  const std::size_t evenEarly =
    EarlyStops(TriangleMesh(even.Coordinates, even.Faces), even.Normals);
  EXPECT_LE(evenEarly, 5u);
  const TriangleMesh irregular = EllipsoidMesh(2, 0.7, 1.4, 4000, 12);
  const std::size_t irregularEarly = EarlyStops(irregular, EstimateCurvature(irregular).Normals);
  EXPECT_GT(irregularEarly, 100u);
  const Points& normals = even.Normals;
  const TriangleMesh r(even.Coordinates, even.Faces);
  int steps = 0;
  EXPECT_EQ(MatchNormalByWalk(r, normals, normals.col(7), 7, &steps), 7);
  EXPECT_EQ(steps, 0);
  EXPECT_EQ(MatchNormalByWalk(r, normals, -normals.col(7), 7, &steps),
    PointIndex(normals).Nearest(-normals.col(7)).Id);
  EXPECT_GT(steps, 10) << "from the antipode";
}

TEST(RelativeSphere, MeshThatIsNotConvexOrNotClosedIsRefused)
{
  const GeneratedMesh torus = testing::MakeTorus(2, 0.75)->Mesh(2000, 3);
  EXPECT_THROW(
    MakeMeshRelativeSphere(TriangleMesh(torus.Coordinates, torus.Faces)), NumericalError);
  const GeneratedMesh open = testing::MakeSaddle(1, 1)->Mesh(500, 3);
  EXPECT_THROW(MakeMeshRelativeSphere(TriangleMesh(open.Coordinates, open.Faces)), InputError);
  // A dent: one vertex of a sphere pushed inwards.
  const GeneratedMesh sphere = testing::MakeSphere(1)->Mesh(2000, 4);
  Points dented = sphere.Coordinates;
  dented.col(0) *= 0.8;
  try
  {
    MakeMeshRelativeSphere(TriangleMesh(dented, sphere.Faces));
    ADD_FAILURE() << "a dented sphere was accepted";
  }
  catch (const NumericalError& error)
  {
    EXPECT_NE(std::string(error.what()).find("not"), std::string::npos) << error.what();
  }
}

} // namespace
} // namespace pqmesh

namespace pqmesh
{
namespace
{

UmbilicTarget TargetAt(const testing::AnalyticSurface& surface, const Eigen::Vector3d& p)
{
  const testing::SurfaceTruth truth = surface.TruthAt(p);
  UmbilicTarget target;
  target.Normal = truth.Normal;
  target.Curvatures << truth.K1, truth.K2;
  target.Direction1 = truth.E1;
  target.Direction2 = truth.Normal.cross(truth.E1);
  return target;
}

TEST(PrescribedUmbilics, PrescribedPointsBecomeRelativeUmbilicsOfAConvexR)
{
  // Thesis example 5.13: two points at degree 3. On the ellipsoid (3, 2, 1), two points that
  // are not umbilics of the classical tensor.
  const auto surface = testing::MakeEllipsoid(3, 2, 1);
  const std::vector<Eigen::Vector3d> points = { Eigen::Vector3d(1.2, 0.9, 0).normalized(),
    Eigen::Vector3d(-0.4, 0.5, 0.7).normalized() };
  std::vector<UmbilicTarget> targets;
  for (const Eigen::Vector3d& direction : points)
  {
    // The point of the ellipsoid in that direction.
    const Eigen::Vector3d p = direction / direction.cwiseQuotient(Eigen::Vector3d(3, 2, 1)).norm();
    targets.push_back(TargetAt(*surface, p));
  }
  for (const int degree : { 3, 6 })
  {
    UmbilicPrescriptionOptions options;
    options.Degree = degree;
    const UmbilicPrescriptionResult result = PrescribeUmbilics(targets, options);
    EXPECT_EQ(result.Equations, 4);
    EXPECT_EQ(result.Rank, 4);
    EXPECT_EQ(
      result.Kernel.cols(), static_cast<Eigen::Index>((degree + 1) * (degree + 1) - 3 - 4 - 1));
    EXPECT_LT(result.Residual, 1e-12);
    EXPECT_TRUE(result.Convex()) << "degree " << degree << ": radius " << result.MinimumRadius;
    EXPECT_NEAR(result.Coefficients(0, 0), std::sqrt(4 * M_PI), 1e-12);
    // The points are relative umbilics: k1R = k2R.
    const auto sphere = RelativeSphere::SphericalHarmonics(result.Coefficients);
    CurvatureField field(static_cast<Index>(targets.size()));
    for (std::size_t i = 0; i < targets.size(); ++i)
    {
      const Index v = static_cast<Index>(i);
      field.Normals.col(v) = targets[i].Normal;
      field.Curvatures.col(v) = targets[i].Curvatures;
      field.Directions1.col(v) = targets[i].Direction1;
      field.Directions2.col(v) = targets[i].Direction2;
      field.Valid[v] = 1;
    }
    const RelativeCurvatureField relative = ComputeRelativeCurvature(field, *sphere);
    for (Index v = 0; v < relative.NumVertices(); ++v)
    {
      ASSERT_TRUE(relative.Valid[v]);
      EXPECT_NEAR(relative.Curvatures(0, v), relative.Curvatures(1, v),
        1e-9 * std::abs(relative.Curvatures(0, v)))
        << "degree " << degree << ", point " << v;
    }
    EXPECT_GT(result.MinimumRadius, result.MinimumNormRadius) << "the kernel was used";
  }
}

TEST(PrescribedUmbilics, SaddlePointsHaveNoConvexSolution)
{
  const auto saddle = testing::MakeSaddle(1, 1);
  std::vector<UmbilicTarget> targets = { TargetAt(*saddle, Eigen::Vector3d(0.1, 0.2, 0)) };
  targets[0].Curvatures << 0.8, -0.5; // opposite signs: dν⁻¹ would have to be indefinite
  const UmbilicPrescriptionResult result = PrescribeUmbilics(targets);
  EXPECT_FALSE(result.Convex());
  EXPECT_LT(result.Residual, 1e-12) << "the points are still umbilics of the (non-convex) R";
}

TEST(PrescribedUmbilics, BadTargetsAndTooManyPoints)
{
  UmbilicTarget bad;
  bad.Normal = Eigen::Vector3d(1, 1, 0);
  EXPECT_THROW(PrescribeUmbilics({ bad }), InputError);
  UmbilicPrescriptionOptions options;
  options.Degree = 1;
  EXPECT_THROW(PrescribeUmbilics({}, options), InputError);
  // 7 generic points at degree 2 (6 unknowns besides the mean): A h = 0 forces h = 0.
  const auto surface = testing::MakeEllipsoid(3, 2, 1);
  std::vector<UmbilicTarget> targets;
  for (const Eigen::Vector3d& n : RandomNormals(7, 30))
  {
    targets.push_back(TargetAt(*surface,
      n.cwiseProduct(Eigen::Vector3d(3, 2, 1)) /
        n.cwiseProduct(Eigen::Vector3d(3, 2, 1)).cwiseQuotient(Eigen::Vector3d(3, 2, 1)).norm()));
  }
  options.Degree = 2;
  EXPECT_THROW(PrescribeUmbilics(targets, options), NumericalError);
}

} // namespace
} // namespace pqmesh
