// Real spherical harmonics: closed forms up to degree 3, orthonormality through the
// quadrature, the fit/evaluate round trip, rotations against direct evaluation, and the
// evaluator's value and derivatives against finite differences, at and near the poles too.
#include "BadMeshes.h"
#include "Relative/SphericalHarmonicRotation.h"
#include "Relative/SphericalHarmonics.h"
#include "Relative/SphericalHarmonicsFile.h"
#include "Support/Error.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

namespace pqmesh
{
namespace
{

const double kPi = std::acos(-1.0);

SphericalHarmonicCoefficients RandomCoefficients(int degree, unsigned seed, double decay = 1)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1, 1);
  SphericalHarmonicCoefficients c(degree);
  for (int l = 0; l <= degree; ++l)
  {
    for (int m = -l; m <= l; ++m)
    {
      c(l, m) = uniform(random) * std::pow(decay, l);
    }
  }
  return c;
}

Eigen::Vector3d RandomNormal(std::mt19937& random)
{
  std::normal_distribution<double> gauss;
  Eigen::Vector3d x;
  do
  {
    x = Eigen::Vector3d(gauss(random), gauss(random), gauss(random));
  } while (x.norm() < 1e-3);
  return x.normalized();
}

double Expand(const SphericalHarmonicCoefficients& c, const Eigen::Vector3d& n)
{
  return c.Values.dot(EvaluateSphericalHarmonics(c.Degree(), n));
}

TEST(SphericalHarmonics, ClosedFormsUpToDegreeThree)
{
  std::mt19937 random(1);
  for (int trial = 0; trial < 50; ++trial)
  {
    const Eigen::Vector3d n = trial == 0 ? Eigen::Vector3d::UnitZ() : RandomNormal(random);
    const double x = n.x(), y = n.y(), z = n.z();
    const Eigen::VectorXd Y = EvaluateSphericalHarmonics(3, n);
    auto at = [&](int l, int m) { return Y(static_cast<Eigen::Index>(l * (l + 1) + m)); };
    EXPECT_NEAR(at(0, 0), std::sqrt(1 / (4 * kPi)), 1e-15);
    const double c1 = std::sqrt(3 / (4 * kPi));
    EXPECT_NEAR(at(1, -1), c1 * y, 1e-15);
    EXPECT_NEAR(at(1, 0), c1 * z, 1e-15);
    EXPECT_NEAR(at(1, 1), c1 * x, 1e-15);
    EXPECT_NEAR(at(2, -2), std::sqrt(15 / (4 * kPi)) * x * y, 1e-14);
    EXPECT_NEAR(at(2, -1), std::sqrt(15 / (4 * kPi)) * y * z, 1e-14);
    EXPECT_NEAR(at(2, 0), std::sqrt(5 / (16 * kPi)) * (3 * z * z - 1), 1e-14);
    EXPECT_NEAR(at(2, 1), std::sqrt(15 / (4 * kPi)) * x * z, 1e-14);
    EXPECT_NEAR(at(2, 2), std::sqrt(15 / (16 * kPi)) * (x * x - y * y), 1e-14);
    EXPECT_NEAR(at(3, -3), std::sqrt(35 / (32 * kPi)) * y * (3 * x * x - y * y), 1e-14);
    EXPECT_NEAR(at(3, -2), std::sqrt(105 / (4 * kPi)) * x * y * z, 1e-14);
    EXPECT_NEAR(at(3, -1), std::sqrt(21 / (32 * kPi)) * y * (5 * z * z - 1), 1e-14);
    EXPECT_NEAR(at(3, 0), std::sqrt(7 / (16 * kPi)) * (5 * z * z * z - 3 * z), 1e-14);
    EXPECT_NEAR(at(3, 1), std::sqrt(21 / (32 * kPi)) * x * (5 * z * z - 1), 1e-14);
    EXPECT_NEAR(at(3, 2), std::sqrt(105 / (16 * kPi)) * z * (x * x - y * y), 1e-14);
    EXPECT_NEAR(at(3, 3), std::sqrt(35 / (32 * kPi)) * x * (x * x - 3 * y * y), 1e-14);
  }
}

TEST(SphericalHarmonics, QuadratureIsOrthonormalAndRecoversBandLimitedFunctions)
{
  // Y_l^m fitted is the unit vector e_lm: orthonormality through the quadrature.
  for (const auto& [l, m] : { std::pair{ 0, 0 }, { 3, -2 }, { 7, 7 }, { 12, -5 } })
  {
    SphericalHarmonicCoefficients unit(12);
    unit(l, m) = 1;
    const SphericalHarmonicCoefficients fitted =
      FitSphericalHarmonics([&](const Eigen::Vector3d& n) { return Expand(unit, n); }, 12, 24);
    EXPECT_LT((fitted.Values - unit.Values).cwiseAbs().maxCoeff(), 1e-13) << l << ", " << m;
  }
  // A random expansion of degree 60 comes back to round-off, with the default quadrature and
  // with the smallest exact one.
  const SphericalHarmonicCoefficients c = RandomCoefficients(60, 2);
  for (int quadrature : { 0, 120 })
  {
    const SphericalHarmonicCoefficients fitted =
      FitSphericalHarmonics([&](const Eigen::Vector3d& n) { return Expand(c, n); }, 60, quadrature);
    EXPECT_LT((fitted.Values - c.Values).cwiseAbs().maxCoeff(), 1e-12) << quadrature;
  }
  // Fitting to a lower degree than the function's gives its truncation.
  const SphericalHarmonicCoefficients low =
    FitSphericalHarmonics([&](const Eigen::Vector3d& n) { return Expand(c, n); }, 20, 80);
  EXPECT_LT((low.Values - c.Values.head(low.Values.size())).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SphericalHarmonics, RotationAgreesWithDirectEvaluation)
{
  std::mt19937 random(3);
  for (const int degree : { 1, 2, 5, 20, 60 })
  {
    const SphericalHarmonicCoefficients c = RandomCoefficients(degree, 4 + degree);
    const Eigen::Matrix3d q =
      Eigen::AngleAxisd(0.3 + degree, RandomNormal(random)).toRotationMatrix();
    const SphericalHarmonicCoefficients rotated = RotateSphericalHarmonics(c, q);
    double scale = c.Values.cwiseAbs().sum();
    for (int trial = 0; trial < 20; ++trial)
    {
      const Eigen::Vector3d n = RandomNormal(random);
      EXPECT_NEAR(Expand(rotated, n), Expand(c, q.transpose() * n), 1e-12 * scale)
        << "degree " << degree;
    }
    for (const Eigen::MatrixXd& block : SphericalHarmonicRotationMatrices(q, degree))
    {
      EXPECT_LT((block.transpose() * block - Eigen::MatrixXd::Identity(block.rows(), block.cols()))
                  .cwiseAbs()
                  .maxCoeff(),
        1e-10) // the recurrence's round-off grows with l: 1e-11 at degree 60
        << "orthogonal, degree " << (block.rows() - 1) / 2;
    }
  }
  EXPECT_THROW(RotateSphericalHarmonics(RandomCoefficients(3, 1), 2 * Eigen::Matrix3d::Identity()),
    InputError);
}

// h̃(x) = |x| h(x/|x|) by direct evaluation, for finite differences.
double Homogeneous(const SphericalHarmonicCoefficients& c, const Eigen::Vector3d& x)
{
  return x.norm() * Expand(c, x.normalized());
}

void ExpectDerivatives(const SphericalHarmonicSupport& support, const Eigen::Vector3d& n)
{
  const SphericalHarmonicCoefficients& c = support.Coefficients();
  const SupportSample sample = support.Evaluate(n);
  EXPECT_NEAR(sample.Value, Expand(c, n), 1e-12) << n.transpose();
  const double step = 1e-4;
  Eigen::Vector3d gradient;
  Eigen::Matrix3d hessian;
  for (int i = 0; i < 3; ++i)
  {
    const Eigen::Vector3d ei = step * Eigen::Vector3d::Unit(i);
    gradient(i) = (Homogeneous(c, n + ei) - Homogeneous(c, n - ei)) / (2 * step);
    for (int j = 0; j < 3; ++j)
    {
      const Eigen::Vector3d ej = step * Eigen::Vector3d::Unit(j);
      hessian(i, j) = (Homogeneous(c, n + ei + ej) - Homogeneous(c, n + ei - ej) -
                        Homogeneous(c, n - ei + ej) + Homogeneous(c, n - ei - ej)) /
                      (4 * step * step);
    }
  }
  EXPECT_LT((sample.Point - gradient).norm(), 1e-7 * (1 + gradient.norm())) << n.transpose();
  EXPECT_LT((sample.InverseWeingarten - hessian).norm(), 1e-5 * (1 + hessian.norm()))
    << n.transpose();
  EXPECT_LT((sample.InverseWeingarten * n).norm(), 1e-11 * (1 + hessian.norm()));
}

TEST(SphericalHarmonics, ValueGradientAndHessianMatchFiniteDifferences)
{
  std::mt19937 random(5);
  for (const int degree : { 0, 1, 2, 3, 8 })
  {
    SphericalHarmonicCoefficients c = RandomCoefficients(degree, 10 + degree);
    c(0, 0) = 10;
    const SphericalHarmonicSupport support(c);
    for (int trial = 0; trial < 20; ++trial)
    {
      ExpectDerivatives(support, RandomNormal(random));
    }
    // Both sides of the switch between the two frames (|z| = 1/√2), and near the poles.
    for (const double z : { std::sqrt(0.5) - 1e-9, std::sqrt(0.5) + 1e-9, 1 - 1e-6, 1.0 })
    {
      const double rho = std::sqrt(1 - z * z);
      ExpectDerivatives(support, Eigen::Vector3d(0.6 * rho, 0.8 * rho, z));
      ExpectDerivatives(support, Eigen::Vector3d(-0.8 * rho, 0.6 * rho, -z));
    }
  }
}

TEST(SphericalHarmonics, StableAtAndWithinANanoradianOfThePoles)
{
  SphericalHarmonicCoefficients c = RandomCoefficients(60, 6, 0.9);
  c(0, 0) = 40;
  const SphericalHarmonicSupport support(c);
  for (const double sign : { 1.0, -1.0 })
  {
    const SupportSample pole = support.Evaluate(sign * Eigen::Vector3d::UnitZ());
    ASSERT_TRUE(pole.Point.allFinite() && pole.InverseWeingarten.allFinite());
    for (const double angle : { 1e-9, 1e-12, 1e-15 })
    {
      for (const double azimuth : { 0.0, 1.0, 2.5, 4.0 })
      {
        const Eigen::Vector3d n(std::sin(angle) * std::cos(azimuth),
          std::sin(angle) * std::sin(azimuth), sign * std::cos(angle));
        const SupportSample near = support.Evaluate(n);
        // y and dν⁻¹ are smooth: within a nanoradian they move by about 1e-9 of their size.
        EXPECT_LT((near.Point - pole.Point).norm(), 1e-7 * pole.Point.norm());
        EXPECT_LT((near.InverseWeingarten - pole.InverseWeingarten).norm(),
          1e-6 * pole.InverseWeingarten.norm());
      }
    }
  }
}

TEST(SphericalHarmonics, PoleFrameIsRightUpToTheHighestDegree)
{
  // The pole frame's coefficients come from the rotation recurrence, whose round-off grows with
  // the degree: at kMaxDegree the values near the poles still match direct evaluation, and y
  // and dν⁻¹ are continuous where the evaluator switches frames (|z| = 1/√2).
  const int degree = SphericalHarmonicCoefficients::kMaxDegree;
  SphericalHarmonicCoefficients c = RandomCoefficients(degree, 17, 0.97);
  c(0, 0) = 60;
  const SphericalHarmonicSupport support(c);
  const double scale = c.Values.cwiseAbs().sum();
  std::mt19937 random(18);
  for (int trial = 0; trial < 200; ++trial)
  {
    Eigen::Vector3d n = RandomNormal(random);
    n.z() = std::copysign(0.75 + 0.25 * std::abs(n.z()), n.z());
    n.head<2>() *= std::sqrt(1 - n.z() * n.z()) / n.head<2>().norm();
    EXPECT_NEAR(support.Evaluate(n).Value, Expand(c, n), 1e-10 * scale) << n.transpose();
  }
  for (int trial = 0; trial < 50; ++trial)
  {
    const double azimuth = 0.13 * trial, z = std::sqrt(0.5);
    const Eigen::Vector3d below(std::cos(azimuth) * std::sqrt(0.5 + 1e-9),
      std::sin(azimuth) * std::sqrt(0.5 + 1e-9), std::sqrt(0.5 - 1e-9));
    const Eigen::Vector3d above(std::cos(azimuth) * std::sqrt(0.5 - 1e-9),
      std::sin(azimuth) * std::sqrt(0.5 - 1e-9), std::sqrt(0.5 + 1e-9));
    const SupportSample a = support.Evaluate(below), b = support.Evaluate(above);
    // The normals are 1.4e-9 rad apart: y moves by dν⁻¹ times that, dν⁻¹ by up to l³ times.
    const double step = (below - above).norm();
    EXPECT_LT((a.Point - b.Point).norm(), 2 * a.InverseWeingarten.norm() * step + 1e-9 * scale)
      << azimuth << " " << z;
    EXPECT_LT((a.InverseWeingarten - b.InverseWeingarten).norm(),
      (2.0 * degree * degree * degree * step + 1e-9 * degree * degree) * scale);
  }
}

TEST(SphericalHarmonics, BasisMapsAreThoseOfTheUnitExpansions)
{
  const int degree = 7;
  const SphericalHarmonicBasis basis(degree);
  std::mt19937 random(19);
  std::vector<Eigen::Vector3d> normals = { Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ() };
  for (int i = 0; i < 20; ++i)
  {
    normals.push_back(RandomNormal(random));
  }
  std::vector<Eigen::Matrix3d> maps;
  for (const Eigen::Vector3d& n : normals)
  {
    basis.Evaluate(n, maps);
    ASSERT_EQ(maps.size(), SphericalHarmonicCoefficients::Count(degree));
    for (std::size_t k = 0; k < maps.size(); ++k)
    {
      SphericalHarmonicCoefficients unit(degree);
      unit.Values(static_cast<Eigen::Index>(k)) = 1;
      const Eigen::Matrix3d expected = SphericalHarmonicSupport(unit).Evaluate(n).InverseWeingarten;
      EXPECT_LT((maps[k] - expected).norm(), 1e-12 * (1 + expected.norm()))
        << k << " at " << n.transpose();
    }
  }
}

TEST(SphericalHarmonics, PerturbationConditionOfCorollary56)
{
  // A small perturbation of a big sphere satisfies it; an ellipsoid with axes 1.1, 1, 1 has
  // radii of curvature only 20% apart and is convex, yet fails the (sufficient) condition.
  SphericalHarmonicCoefficients nearSphere = RandomCoefficients(4, 7, 1);
  nearSphere(0, 0) = 1e5 * std::sqrt(4 * kPi);
  const PerturbationCondition good = EvaluatePerturbationCondition(nearSphere, 2000);
  EXPECT_NEAR(good.Radius, 1e5, 1e-9);
  EXPECT_LT(good.Largest, 2e4);
  EXPECT_TRUE(good.Holds());
  EXPECT_GT(good.Largest, 0);
  const SphericalHarmonicCoefficients ellipsoid =
    FitSphericalHarmonics(*RelativeSphere::Ellipsoid(1.1, 1, 1), 12);
  EXPECT_FALSE(EvaluatePerturbationCondition(ellipsoid, 2000).Holds());
  EXPECT_GT(SurveyRelativeSphere(*RelativeSphere::SphericalHarmonics(ellipsoid)).MinimumRadius, 0);
}

TEST(SphericalHarmonics, BadDegreesAndCoefficientsAreInputErrors)
{
  EXPECT_THROW(SphericalHarmonicCoefficients(-1), InputError);
  EXPECT_THROW(
    SphericalHarmonicCoefficients(SphericalHarmonicCoefficients::kMaxDegree + 1), InputError);
  EXPECT_THROW(EvaluateSphericalHarmonics(-2, Eigen::Vector3d::UnitZ()), InputError);
  SphericalHarmonicCoefficients c(2);
  EXPECT_THROW(RelativeSphere::SphericalHarmonics(c), InputError) << "h_0^0 = 0";
  c(0, 0) = 1;
  c(2, 1) = std::nan("");
  EXPECT_THROW(RelativeSphere::SphericalHarmonics(c), InputError);
  EXPECT_THROW(
    FitSphericalHarmonics([](const Eigen::Vector3d&) { return std::nan(""); }, 3), NumericalError);
}

TEST(SphericalHarmonicsFile, RoundTripIsExact)
{
  const testing::TemporaryFolder folder;
  const SphericalHarmonicCoefficients c = RandomCoefficients(25, 21);
  WriteSphericalHarmonics(folder.File("r.json"), c);
  const SphericalHarmonicCoefficients back = ReadSphericalHarmonics(folder.File("r.json"));
  EXPECT_EQ(back.Degree(), 25);
  EXPECT_EQ(back.Values, c.Values) << "full precision";
}

TEST(SphericalHarmonicsFile, DefectsAreNamed)
{
  const testing::TemporaryFolder folder;
  const std::string header = R"("format": "pqmesh-spherical-harmonics", "version": 1, )";
  const std::pair<const char*, std::string> cases[] = {
    { "not a JSON file", "{ degree: 2" },
    { "not a spherical-harmonics file", R"({"format": "other", "version": 1})" },
    { "unsupported version", R"({"format": "pqmesh-spherical-harmonics", "version": 7})" },
    { "\"degree\" must be", "{" + header + R"("degree": -1, "coefficients": []})" },
    { "\"degree\" must be", "{" + header + R"("degree": 2.5, "coefficients": []})" },
    { "(degree + 1)² = 4", "{" + header + R"("degree": 1, "coefficients": [1, 0, 0]})" },
    { "coefficient 2 is not a finite number",
      "{" + header + R"("degree": 1, "coefficients": [1, 0, "x", 0]})" },
  };
  for (const auto& [defect, text] : cases)
  {
    const std::string path = folder.File("bad.json");
    std::ofstream(path) << text;
    try
    {
      ReadSphericalHarmonics(path);
      ADD_FAILURE() << "accepted: " << text;
    }
    catch (const FileError& error)
    {
      EXPECT_NE(std::string(error.what()).find(path), std::string::npos);
      EXPECT_NE(std::string(error.what()).find(defect), std::string::npos) << error.what();
    }
  }
  EXPECT_THROW(ReadSphericalHarmonics(folder.File("missing.json")), FileError);
  EXPECT_THROW(
    WriteSphericalHarmonics(folder.File("no/such/folder/r.json"), RandomCoefficients(2, 1)),
    FileError);
}

} // namespace
} // namespace pqmesh
