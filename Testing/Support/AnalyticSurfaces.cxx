#include "AnalyticSurfaces.h"

#include "DefaultSurface.h"
#include "Random.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pqmesh
{
namespace testing
{

SurfaceTruth AnalyticSurface::TruthAt(const Eigen::Vector3d& p) const
{
  double value = 0;
  Eigen::Vector3d gradient;
  Eigen::Matrix3d hessian;
  Implicit(p, value, gradient, hessian);
  const double length = gradient.norm();
  SurfaceTruth truth;
  truth.Normal = gradient / length;
  // An orthonormal tangent basis and the shape operator in it.
  Eigen::Matrix<double, 3, 2> tangent;
  tangent.col(0) = truth.Normal.unitOrthogonal();
  tangent.col(1) = truth.Normal.cross(tangent.col(0));
  const Eigen::Matrix2d shape = tangent.transpose() * hessian * tangent / length;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(shape);
  truth.K2 = eigen.eigenvalues()(0);
  truth.K1 = eigen.eigenvalues()(1);
  truth.E2 = (tangent * eigen.eigenvectors().col(0)).normalized();
  truth.E1 = (tangent * eigen.eigenvectors().col(1)).normalized();
  return truth;
}

GeneratedMesh AnalyticSurface::MeshWithEdgeLength(double edgeLength, std::uint64_t seed) const
{
  RingMeshOptions options;
  options.EdgeLength = edgeLength;
  options.Seed = seed;
  GeneratedMesh mesh = MeshRingSurface(Rings(), options);
  // Orient the faces like the truth normals.
  std::size_t agree = 0;
  for (const Face& t : mesh.Faces)
  {
    const Eigen::Vector3d a = mesh.Coordinates.col(t[0]);
    const Eigen::Vector3d b = mesh.Coordinates.col(t[1]);
    const Eigen::Vector3d c = mesh.Coordinates.col(t[2]);
    agree += (b - a).cross(c - a).dot(TruthAt((a + b + c) / 3.0).Normal) > 0 ? 1 : 0;
  }
  if (2 * agree < mesh.Faces.size())
  {
    for (Face& t : mesh.Faces)
    {
      std::swap(t[1], t[2]);
    }
  }
  return mesh;
}

GeneratedMesh AnalyticSurface::Mesh(int vertices, std::uint64_t seed) const
{
  // The vertex count goes as 1 / h^2: rescale h until it is within 3% of the target.
  double h = 1.0;
  GeneratedMesh mesh = MeshWithEdgeLength(h, seed);
  for (int round = 0; round < 8; ++round)
  {
    const double ratio = static_cast<double>(mesh.Coordinates.cols()) / vertices;
    if (std::abs(ratio - 1.0) < 0.03)
    {
      break;
    }
    h *= std::sqrt(ratio);
    mesh = MeshWithEdgeLength(h, seed);
  }
  return mesh;
}

namespace
{

class Sphere final : public AnalyticSurface
{
public:
  explicit Sphere(double r)
    : R(r)
  {
  }
  std::string Name() const override { return "sphere"; }
  void Implicit(const Eigen::Vector3d& p, double& value, Eigen::Vector3d& gradient,
    Eigen::Matrix3d& hessian) const override
  {
    value = p.squaredNorm() - R * R;
    gradient = 2.0 * p;
    hessian = 2.0 * Eigen::Matrix3d::Identity();
  }
  bool IsOpen() const override { return false; }
  RingSurface Rings() const override
  {
    RingSurface s;
    s.StartsAtPoint = s.EndsAtPoint = true;
    const double r = R;
    s.Point = [r](double t, double theta)
    {
      const double phi = M_PI * t;
      return Eigen::Vector3d(r * std::sin(phi) * std::cos(theta),
        r * std::sin(phi) * std::sin(theta), r * std::cos(phi));
    };
    return s;
  }

private:
  double R;
};

class Ellipsoid final : public AnalyticSurface
{
public:
  Ellipsoid(double a, double b, double c)
    : Axes(a, b, c)
  {
  }
  std::string Name() const override { return "ellipsoid"; }
  void Implicit(const Eigen::Vector3d& p, double& value, Eigen::Vector3d& gradient,
    Eigen::Matrix3d& hessian) const override
  {
    const Eigen::Vector3d inv = Axes.cwiseInverse().cwiseAbs2();
    value = p.cwiseAbs2().dot(inv) - 1.0;
    gradient = 2.0 * p.cwiseProduct(inv);
    hessian = (2.0 * inv).asDiagonal();
  }
  bool IsOpen() const override { return false; }
  std::vector<KnownUmbilic> Umbilics() const override
  {
    // In the plane of the longest (L) and shortest (S) axes, at
    // +-L sqrt((L^2 - M^2) / (L^2 - S^2)) and +-S sqrt((M^2 - S^2) / (L^2 - S^2)).
    int order[3] = { 0, 1, 2 };
    std::sort(order, order + 3, [this](int i, int j) { return Axes[i] > Axes[j]; });
    const double L = Axes[order[0]], M = Axes[order[1]], S = Axes[order[2]];
    if (!(L > M && M > S))
    {
      return {};
    }
    const double u = L * std::sqrt((L * L - M * M) / (L * L - S * S));
    const double w = S * std::sqrt((M * M - S * S) / (L * L - S * S));
    std::vector<KnownUmbilic> umbilics;
    for (double su : { -1.0, 1.0 })
    {
      for (double sw : { -1.0, 1.0 })
      {
        KnownUmbilic umbilic;
        umbilic.Position[order[0]] = su * u;
        umbilic.Position[order[2]] = sw * w;
        umbilic.Index = 0.5;
        umbilics.push_back(umbilic);
      }
    }
    return umbilics;
  }
  RingSurface Rings() const override
  {
    RingSurface s;
    s.StartsAtPoint = s.EndsAtPoint = true;
    const Eigen::Vector3d axes = Axes;
    s.Point = [axes](double t, double theta)
    {
      const double phi = M_PI * t;
      return Eigen::Vector3d(axes.x() * std::sin(phi) * std::cos(theta),
        axes.y() * std::sin(phi) * std::sin(theta), axes.z() * std::cos(phi));
    };
    return s;
  }

private:
  Eigen::Vector3d Axes;
};

class Torus final : public AnalyticSurface
{
public:
  Torus(double major, double minor, const Eigen::Vector3d& axis)
    : Major(major)
    , Minor(minor)
    , ToLocal(Eigen::Quaterniond::FromTwoVectors(axis.normalized(), Eigen::Vector3d::UnitZ())
                .toRotationMatrix())
  {
  }
  std::string Name() const override { return "torus"; }
  void Implicit(const Eigen::Vector3d& world, double& value, Eigen::Vector3d& gradient,
    Eigen::Matrix3d& hessian) const override
  {
    // F = (rho - R)^2 + z^2 - r^2 in the torus' own frame, rho = sqrt(x^2 + y^2).
    const Eigen::Vector3d p = ToLocal * world;
    const double rho = std::hypot(p.x(), p.y());
    const double d = rho - Major;
    value = d * d + p.z() * p.z() - Minor * Minor;
    Eigen::Vector3d g(2 * d * p.x() / rho, 2 * d * p.y() / rho, 2 * p.z());
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    const double r3 = rho * rho * rho;
    h(0, 0) = 2 * (p.x() * p.x() / (rho * rho) + d * p.y() * p.y() / r3);
    h(1, 1) = 2 * (p.y() * p.y() / (rho * rho) + d * p.x() * p.x() / r3);
    h(0, 1) = h(1, 0) = 2 * (p.x() * p.y() / (rho * rho) - d * p.x() * p.y() / r3);
    h(2, 2) = 2;
    gradient = ToLocal.transpose() * g;
    hessian = ToLocal.transpose() * h * ToLocal;
  }
  bool IsOpen() const override { return false; }
  RingSurface Rings() const override
  {
    RingSurface s;
    s.PeriodicInT = true;
    const double R = Major, r = Minor;
    const Eigen::Matrix3d toWorld = ToLocal.transpose();
    s.Point = [R, r, toWorld](double t, double theta)
    {
      const double v = 2 * M_PI * t;
      return Eigen::Vector3d(toWorld * Eigen::Vector3d((R + r * std::cos(v)) * std::cos(theta),
                                         (R + r * std::cos(v)) * std::sin(theta), r * std::sin(v)));
    };
    return s;
  }

private:
  double Major;
  double Minor;
  Eigen::Matrix3d ToLocal;
};

class Cylinder final : public AnalyticSurface
{
public:
  Cylinder(double r, double length)
    : R(r)
    , Length(length)
  {
  }
  std::string Name() const override { return "cylinder"; }
  void Implicit(const Eigen::Vector3d& p, double& value, Eigen::Vector3d& gradient,
    Eigen::Matrix3d& hessian) const override
  {
    value = p.x() * p.x() + p.y() * p.y() - R * R;
    gradient = Eigen::Vector3d(2 * p.x(), 2 * p.y(), 0);
    hessian = Eigen::Vector3d(2, 2, 0).asDiagonal();
  }
  bool IsOpen() const override { return true; }
  RingSurface Rings() const override
  {
    RingSurface s;
    const double r = R, length = Length;
    s.Point = [r, length](double t, double theta)
    { return Eigen::Vector3d(r * std::cos(theta), r * std::sin(theta), length * (t - 0.5)); };
    return s;
  }

private:
  double R;
  double Length;
};

class Capsule final : public AnalyticSurface
{
public:
  Capsule(double r, double length)
    : R(r)
    , Length(length)
  {
  }
  std::string Name() const override { return "capsule"; }
  void Implicit(const Eigen::Vector3d& p, double& value, Eigen::Vector3d& gradient,
    Eigen::Matrix3d& hessian) const override
  {
    // F = distance to the half-line {z <= 0} of the axis − r: |p| − r above, ρ − r below.
    Eigen::Vector3d q = p;
    if (q.z() < 0)
    {
      q.z() = 0;
    }
    const double d = std::max(q.norm(), 1e-300);
    value = d - R;
    gradient = q / d;
    Eigen::Matrix3d projector = Eigen::Matrix3d::Identity();
    if (p.z() < 0)
    {
      projector(2, 2) = 0;
    }
    hessian = (projector - gradient * gradient.transpose()) / d;
  }
  bool IsOpen() const override { return true; }
  RingSurface Rings() const override
  {
    RingSurface s;
    s.StartsAtPoint = true;
    const double r = R, length = Length;
    const double arc = 0.5 * M_PI * r;
    s.Point = [r, length, arc](double t, double theta)
    {
      // t runs in arc length from the pole down the cap and the cylinder.
      const double along = t * (arc + length);
      if (along <= arc)
      {
        const double phi = along / r;
        return Eigen::Vector3d(r * std::sin(phi) * std::cos(theta),
          r * std::sin(phi) * std::sin(theta), r * std::cos(phi));
      }
      return Eigen::Vector3d(r * std::cos(theta), r * std::sin(theta), arc - along);
    };
    return s;
  }

private:
  double R;
  double Length;
};

class HeightFieldSurface final : public AnalyticSurface
{
public:
  HeightFieldSurface(std::string name, HeightFunction height, StarDomain domain)
    : Label(std::move(name))
    , Height(std::move(height))
    , Domain(std::move(domain))
  {
  }
  std::string Name() const override { return Label; }
  void Implicit(const Eigen::Vector3d& p, double& value, Eigen::Vector3d& gradient,
    Eigen::Matrix3d& hessian) const override
  {
    // F = z - f(x, y): grad F points up.
    const HeightSample f = Height(p.x(), p.y());
    value = p.z() - f.Value;
    gradient = Eigen::Vector3d(-f.Gradient.x(), -f.Gradient.y(), 1.0);
    hessian = Eigen::Matrix3d::Zero();
    hessian.topLeftCorner<2, 2>() = -f.Hessian;
  }
  bool IsOpen() const override { return true; }
  std::vector<KnownUmbilic> Umbilics() const override { return KnownUmbilics; }
  RingSurface Rings() const override
  {
    RingSurface s;
    s.StartsAtPoint = true;
    const HeightFunction height = Height;
    const StarDomain domain = Domain;
    s.Point = [height, domain](double t, double theta)
    {
      const Eigen::Vector2d xy = domain.At(t, theta);
      return Eigen::Vector3d(xy.x(), xy.y(), height(xy.x(), xy.y()).Value);
    };
    return s;
  }
  std::vector<KnownUmbilic> KnownUmbilics;

private:
  std::string Label;
  HeightFunction Height;
  StarDomain Domain;
};

StarDomain Disk(double radius)
{
  StarDomain domain;
  domain.RadiusX = domain.RadiusY = radius;
  return domain;
}

} // namespace

std::unique_ptr<AnalyticSurface> MakeSphere(double radius)
{
  return std::make_unique<Sphere>(radius);
}

std::unique_ptr<AnalyticSurface> MakeEllipsoid(double a, double b, double c)
{
  return std::make_unique<Ellipsoid>(a, b, c);
}

std::unique_ptr<AnalyticSurface> MakeTorus(
  double majorRadius, double minorRadius, const Eigen::Vector3d& axis)
{
  return std::make_unique<Torus>(majorRadius, minorRadius, axis);
}

std::unique_ptr<AnalyticSurface> MakeCylinder(double radius, double length)
{
  return std::make_unique<Cylinder>(radius, length);
}

std::unique_ptr<AnalyticSurface> MakeCapsule(double radius, double length)
{
  return std::make_unique<Capsule>(radius, length);
}

std::unique_ptr<AnalyticSurface> MakeHeightField(
  std::string name, HeightFunction height, StarDomain domain)
{
  return std::make_unique<HeightFieldSurface>(
    std::move(name), std::move(height), std::move(domain));
}

std::unique_ptr<AnalyticSurface> MakeSaddle(double radius, double extent)
{
  return MakeHeightField(
    "saddle",
    [radius](double x, double y)
    {
      HeightSample s;
      s.Value = (x * x - y * y) / (2 * radius);
      s.Gradient = { x / radius, -y / radius };
      s.Hessian << 1 / radius, 0, 0, -1 / radius;
      return s;
    },
    Disk(extent));
}

std::unique_ptr<AnalyticSurface> MakeMonkeySaddle(double a, double extent)
{
  auto surface = std::make_unique<HeightFieldSurface>(
    "monkey-saddle",
    [a](double x, double y)
    {
      HeightSample s;
      s.Value = a * (x * x * x - 3 * x * y * y);
      s.Gradient = { 3 * a * (x * x - y * y), -6 * a * x * y };
      s.Hessian << 6 * a * x, -6 * a * y, -6 * a * y, -6 * a * x;
      return s;
    },
    Disk(extent));
  // The Hessian (6a)(x, -y; -y, -x) turns as -theta around the origin: the curvature
  // directions turn by -theta/2, a star (trisector) of index -1/2.
  surface->KnownUmbilics.push_back({ Eigen::Vector3d::Zero(), -0.5 });
  return surface;
}

std::unique_ptr<AnalyticSurface> MakeTwoBumps()
{
  StarDomain domain;
  domain.RadiusX = 1.5;
  domain.RadiusY = 1.2;
  return MakeHeightField(
    "bumps",
    [](double x, double y)
    {
      HeightSample h = GaussianBump(x, y, 0.6, -0.4, 0.1, 0.5, 0.6);
      h += GaussianBump(x, y, -0.4, 0.5, -0.3, 0.4, 0.45);
      return h;
    },
    domain);
}

std::unique_ptr<AnalyticSurface> MakeDefaultRoof()
{
  return MakeHeightField("default-roof", DefaultRoofHeight, DefaultRoofDomain());
}

double MeanEdgeLength(const GeneratedMesh& mesh)
{
  double sum = 0;
  std::size_t count = 0;
  for (const Face& t : mesh.Faces)
  {
    for (int i = 0; i < 3; ++i)
    {
      sum += (mesh.Coordinates.col(t[i]) - mesh.Coordinates.col(t[(i + 1) % 3])).norm();
      ++count;
    }
  }
  return count ? sum / static_cast<double>(count) : 0.0; // interior edges count twice: close enough
}

void AddNormalNoise(
  GeneratedMesh& mesh, const AnalyticSurface& surface, double sigma, std::uint64_t seed)
{
  Random random(seed);
  const double scale = sigma * MeanEdgeLength(mesh);
  for (Eigen::Index v = 0; v < mesh.Coordinates.cols(); ++v)
  {
    const Eigen::Vector3d p = mesh.Coordinates.col(v);
    mesh.Coordinates.col(v) = p + scale * random.Normal() * surface.TruthAt(p).Normal;
  }
}

} // namespace testing
} // namespace pqmesh
