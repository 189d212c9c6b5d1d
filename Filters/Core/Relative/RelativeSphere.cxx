#include "Relative/RelativeSphere.h"

#include "Relative/SphericalHarmonics.h"
#include "Support/Error.h"
#include "Support/Parallel.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace pqmesh
{
namespace
{

/// A size R can have: 1e-100 to 1e100 (the relative curvatures, curvatures times R's radii,
/// and their squares stay normal doubles; R's scale does not matter, only its shape).
bool PositiveFinite(double value)
{
  return value >= 1e-100 && value <= 1e100;
}

class SphereR : public RelativeSphere
{
public:
  explicit SphereR(double radius)
    : Radius(radius)
  {
  }
  std::string Describe() const override
  {
    std::ostringstream out;
    out << "sphere " << Radius;
    return out.str();
  }

protected:
  SupportSample EvaluateLocal(const Eigen::Vector3d& m) const override
  {
    SupportSample sample;
    sample.Value = Radius;
    sample.Point = Radius * m;
    sample.InverseWeingarten = Radius * (Eigen::Matrix3d::Identity() - m * m.transpose());
    return sample;
  }

private:
  double Radius;
};

class EllipsoidR : public RelativeSphere
{
public:
  explicit EllipsoidR(const Eigen::Vector3d& axes)
    : Squares(axes.cwiseProduct(axes))
    , Axes(axes)
  {
  }
  std::string Describe() const override
  {
    std::ostringstream out;
    out << "ellipsoid " << Axes.x() << ", " << Axes.y() << ", " << Axes.z();
    return out.str();
  }

protected:
  SupportSample EvaluateLocal(const Eigen::Vector3d& m) const override
  {
    // h = sqrt(mᵀ A² m), ∇h = A² m / h, ∇²h = A² / h − (A² m)(A² m)ᵀ / h³.
    const Eigen::Vector3d stretched = Squares.cwiseProduct(m);
    const double h = std::sqrt(m.dot(stretched));
    SupportSample sample;
    sample.Value = h;
    sample.Point = stretched / h;
    sample.InverseWeingarten =
      Eigen::Matrix3d(Squares.asDiagonal()) / h - stretched * stretched.transpose() / (h * h * h);
    return sample;
  }

private:
  Eigen::Vector3d Squares;
  Eigen::Vector3d Axes;
};

class SuperellipsoidR : public RelativeSphere
{
public:
  SuperellipsoidR(const Eigen::Vector3d& axes, double l)
    : Axes(axes)
    , L(l)
    , Q(l / (l - 1))
  {
  }
  std::string Describe() const override
  {
    std::ostringstream out;
    out << "superellipsoid " << Axes.x() << ", " << Axes.y() << ", " << Axes.z() << ", " << L;
    return out.str();
  }

protected:
  SupportSample EvaluateLocal(const Eigen::Vector3d& m) const override
  {
    // s = Σ (a_i |m_i|)^q, h = s^(1/q); with u_i = a_i^q |m_i|^(q−1) sgn m_i:
    // ∇h = h^(1−q) u, ∇²h = (q − 1) h^(1−q) (diag(a_i^q |m_i|^(q−2)) − h^(−q) u uᵀ).
    Eigen::Vector3d u, diagonal;
    double s = 0;
    for (int i = 0; i < 3; ++i)
    {
      const double magnitude = std::max(std::abs(m(i)), 1e-150);
      const double weight = std::pow(Axes(i), Q);
      const double power = std::pow(magnitude, Q - 2); // |m_i|^(q−2)
      diagonal(i) = weight * power;
      u(i) = std::copysign(weight * power * magnitude, m(i));
      s += weight * power * magnitude * magnitude;
    }
    const double h = std::pow(s, 1 / Q);
    const double scale = std::pow(h, 1 - Q);
    SupportSample sample;
    sample.Value = h;
    sample.Point = scale * u;
    sample.InverseWeingarten =
      (Q - 1) * scale * (Eigen::Matrix3d(diagonal.asDiagonal()) - u * u.transpose() / s);
    return sample;
  }

private:
  Eigen::Vector3d Axes;
  double L, Q;
};

class SphericalHarmonicR : public RelativeSphere
{
public:
  explicit SphericalHarmonicR(const SphericalHarmonicCoefficients& coefficients)
    : Support(coefficients)
  {
  }
  std::string Describe() const override
  {
    return "spherical harmonics of degree " + std::to_string(Support.Coefficients().Degree());
  }

protected:
  SupportSample EvaluateLocal(const Eigen::Vector3d& m) const override
  {
    return Support.Evaluate(m);
  }

private:
  SphericalHarmonicSupport Support;
};

class SharingR : public RelativeSphere
{
public:
  explicit SharingR(std::shared_ptr<const RelativeSphere> base)
    : Base(std::move(base))
  {
  }
  std::string Describe() const override { return Base->Describe(); }

protected:
  SupportSample EvaluateLocal(const Eigen::Vector3d& m) const override { return Base->Evaluate(m); }

private:
  std::shared_ptr<const RelativeSphere> Base;
};

} // namespace

std::unique_ptr<RelativeSphere> RelativeSphere::Sharing(std::shared_ptr<const RelativeSphere> base)
{
  if (!base)
  {
    throw InputError("no relative sphere to share");
  }
  return std::make_unique<SharingR>(std::move(base));
}

std::unique_ptr<RelativeSphere> RelativeSphere::Sphere(double radius)
{
  if (!PositiveFinite(radius))
  {
    throw InputError("the relative sphere's radius must be positive (between 1e-100 and 1e100)");
  }
  return std::make_unique<SphereR>(radius);
}

std::unique_ptr<RelativeSphere> RelativeSphere::Ellipsoid(double a, double b, double c)
{
  if (!PositiveFinite(a) || !PositiveFinite(b) || !PositiveFinite(c))
  {
    throw InputError("the relative ellipsoid's axes must be positive (between 1e-100 and 1e100)");
  }
  return std::make_unique<EllipsoidR>(Eigen::Vector3d(a, b, c));
}

std::unique_ptr<RelativeSphere> RelativeSphere::Superellipsoid(
  double a, double b, double c, double l)
{
  if (!PositiveFinite(a) || !PositiveFinite(b) || !PositiveFinite(c))
  {
    throw InputError(
      "the relative superellipsoid's axes must be positive (between 1e-100 and 1e100)");
  }
  if (!(l > 1) || !std::isfinite(l))
  {
    throw InputError("the relative superellipsoid's exponent must be finite and above 1");
  }
  return std::make_unique<SuperellipsoidR>(Eigen::Vector3d(a, b, c), l);
}

std::unique_ptr<RelativeSphere> RelativeSphere::SphericalHarmonics(
  const SphericalHarmonicCoefficients& coefficients)
{
  if (!coefficients.Values.allFinite())
  {
    throw InputError("a spherical-harmonic coefficient of the relative sphere is not finite");
  }
  if (!(coefficients(0, 0) > 0))
  {
    throw InputError("the relative sphere's coefficient h_0^0 must be positive (it is " +
                     std::to_string(coefficients(0, 0)) + ")");
  }
  return std::make_unique<SphericalHarmonicR>(coefficients);
}

SupportSample RelativeSphere::Evaluate(const Eigen::Vector3d& n) const
{
  if (!n.allFinite() || !(n.squaredNorm() > 0))
  {
    throw InputError("the relative sphere was asked for the normal of a vector that is zero "
                     "or not finite");
  }
  SupportSample sample = this->EvaluateLocal(Rotation.transpose() * n);
  sample.Point = Rotation * sample.Point;
  sample.InverseWeingarten = Rotation * sample.InverseWeingarten * Rotation.transpose();
  return sample;
}

void RelativeSphere::SetRotation(const Eigen::Matrix3d& rotation)
{
  if (!rotation.allFinite() ||
      !(rotation.transpose() * rotation).isApprox(Eigen::Matrix3d::Identity(), 1e-9) ||
      !(std::abs(rotation.determinant() - 1) < 1e-9))
  {
    throw InputError("the relative sphere's rotation is not a rotation matrix");
  }
  Rotation = rotation;
}

Eigen::Vector3d FibonacciSphereNormal(std::size_t i, std::size_t count)
{
  const double golden = std::acos(-1.0) * (3 - std::sqrt(5.0));
  const double z = 1 - (2 * static_cast<double>(i) + 1) / static_cast<double>(count);
  const double rho = std::sqrt(std::max(0.0, 1 - z * z));
  const double phi = golden * static_cast<double>(i);
  return Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z);
}

namespace
{

/// R's principal radii at n, ascending: the tangential eigenvalues of dν⁻¹ (the third
/// eigenvector is n, eigenvalue 0).
Eigen::Vector2d PrincipalRadii(const RelativeSphere& sphere, const Eigen::Vector3d& n)
{
  const Eigen::Matrix3d map = sphere.Evaluate(n).InverseWeingarten;
  const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  Eigen::Matrix<double, 3, 2> frame;
  frame << t1, t2;
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(frame.transpose() * map * frame)
    .eigenvalues();
}

/// A local minimum of the smallest principal radius near `start`, by a compass search on the
/// sphere from an initial step of about the sample spacing down to 1e-10 rad.
void RefineMinimumRadius(
  const RelativeSphere& sphere, double step, Eigen::Vector3d& normal, double& radius)
{
  while (step > 1e-10)
  {
    const Eigen::Vector3d t1 = normal.unitOrthogonal(), t2 = normal.cross(t1);
    bool improved = false;
    for (const Eigen::Vector3d& direction : { t1, Eigen::Vector3d(-t1), t2, Eigen::Vector3d(-t2) })
    {
      const Eigen::Vector3d candidate = (normal + step * direction).normalized();
      const double value = PrincipalRadii(sphere, candidate)(0);
      if (value < radius)
      {
        radius = value;
        normal = candidate;
        improved = true;
        break;
      }
    }
    if (!improved)
    {
      step *= 0.5;
    }
  }
}

} // namespace

RelativeSphereSurvey SurveyRelativeSphere(const RelativeSphere& sphere, int samples)
{
  RelativeSphereSurvey survey;
  survey.Samples = static_cast<std::size_t>(std::max(samples, 1));
  std::vector<Eigen::Vector2d> radii(survey.Samples);
  ParallelFor(static_cast<Index>(survey.Samples),
    [&](Index begin, Index end)
    {
      for (Index i = begin; i < end; ++i)
      {
        radii[static_cast<std::size_t>(i)] = PrincipalRadii(
          sphere, FibonacciSphereNormal(static_cast<std::size_t>(i), survey.Samples));
      }
    });
  survey.MinimumRadius = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < survey.Samples; ++i)
  {
    const Eigen::Vector2d& r = radii[i];
    if (!r.allFinite())
    {
      // Not finite is not convex: reported as such and kept (later samples cannot hide it).
      survey.MinimumRadius = -std::numeric_limits<double>::infinity();
      survey.MinimumRadiusNormal = FibonacciSphereNormal(i, survey.Samples);
      break;
    }
    if (r(0) < survey.MinimumRadius)
    {
      survey.MinimumRadius = r(0);
      survey.MinimumRadiusNormal = FibonacciSphereNormal(i, survey.Samples);
    }
    if (r(0) > 0 && r(1) / r(0) > survey.MaximumRatio)
    {
      survey.MaximumRatio = r(1) / r(0);
      survey.MaximumRatioNormal = FibonacciSphereNormal(i, survey.Samples);
    }
  }
  if (std::isfinite(survey.MinimumRadius))
  {
    RefineMinimumRadius(sphere, 2 / std::sqrt(static_cast<double>(survey.Samples)),
      survey.MinimumRadiusNormal, survey.MinimumRadius);
  }
  const double toDegrees = 180 / std::acos(-1.0);
  survey.MinimumAngleBound =
    survey.MinimumRadius > 0
      ? std::acos((survey.MaximumRatio - 1) / (survey.MaximumRatio + 1)) * toDegrees
      : 0;
  return survey;
}

RelativeSphereSurface TessellateRelativeSphere(const RelativeSphere& sphere, int subdivisions)
{
  if (subdivisions < 0 || subdivisions > 8)
  {
    throw InputError("the relative sphere's tessellation level must be 0 to 8");
  }
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> normals = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
    { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 },
    { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<Face> faces = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 },
    { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 },
    { 9, 8, 1 } };
  for (Eigen::Vector3d& n : normals)
  {
    n.normalize();
  }
  for (int level = 0; level < subdivisions; ++level)
  {
    std::map<std::pair<Index, Index>, Index> midpoints;
    auto midpoint = [&](Index a, Index b)
    {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end())
      {
        return found->second;
      }
      normals.push_back(
        (normals[static_cast<std::size_t>(a)] + normals[static_cast<std::size_t>(b)]).normalized());
      const Index created = static_cast<Index>(normals.size() - 1);
      midpoints.emplace(key, created);
      return created;
    };
    std::vector<Face> finer;
    finer.reserve(faces.size() * 4);
    for (const Face& f : faces)
    {
      const Index ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({ f[0], ab, ca });
      finer.push_back({ f[1], bc, ab });
      finer.push_back({ f[2], ca, bc });
      finer.push_back({ ab, bc, ca });
    }
    faces = std::move(finer);
  }
  RelativeSphereSurface surface;
  const Index count = static_cast<Index>(normals.size());
  surface.Coordinates.resize(3, count);
  surface.Normals.resize(3, count);
  surface.Radii.resize(2, count);
  ParallelFor(count,
    [&](Index begin, Index end)
    {
      for (Index v = begin; v < end; ++v)
      {
        const Eigen::Vector3d& n = normals[static_cast<std::size_t>(v)];
        surface.Normals.col(v) = n;
        surface.Coordinates.col(v) = sphere.Evaluate(n).Point;
        surface.Radii.col(v) = PrincipalRadii(sphere, n);
      }
    });
  surface.Faces = std::move(faces);
  return surface;
}

Eigen::Matrix3d RotationFromDegrees(double rx, double ry, double rz)
{
  const double toRadians = std::acos(-1.0) / 180;
  return (Eigen::AngleAxisd(rz * toRadians, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(ry * toRadians, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rx * toRadians, Eigen::Vector3d::UnitX()))
    .toRotationMatrix();
}

Eigen::Vector3d DegreesFromRotation(const Eigen::Matrix3d& rotation)
{
  // rotation = Rz(a) Ry(b) Rx(c); Eigen's eulerAngles(2, 1, 0) gives (a, b, c) with a in
  // [0, pi], which is the same rotation as another triple: take the one with |b| <= pi / 2.
  Eigen::Vector3d zyx = rotation.eulerAngles(2, 1, 0);
  const double pi = std::acos(-1.0);
  if (std::abs(zyx[1]) > pi / 2)
  {
    zyx = Eigen::Vector3d(zyx[0] - pi, pi - zyx[1], zyx[2] - pi);
  }
  auto wrap = [pi](double angle)
  {
    angle = std::remainder(angle, 2 * pi);
    return angle <= -pi ? angle + 2 * pi : angle;
  };
  const double toDegrees = 180 / pi;
  return Eigen::Vector3d(wrap(zyx[2]), wrap(zyx[1]), wrap(zyx[0])) * toDegrees;
}

} // namespace pqmesh
