// Analytic surfaces with exact ground truth, and seeded irregular meshes of them.
//
// Every surface gives, at any point on it, the unit normal and the principal curvatures and
// directions in the convention of Documentation/conventions.md (eigenvalues of the differential of the Gauss map with
// the surface's normals: a sphere of radius r with outward normals has k1 = k2 = +1/r; k1 >= k2),
// and where known its umbilics. Truth comes from an implicit form F(x) = 0 with exact gradient
// and Hessian: n = grad F / |grad F|, dn = P Hess F P / |grad F| on the tangent plane P.
//
// Meshes are irregular (ring meshes with jitter and Delaunay flips, see RingMesher.h), oriented
// like the truth normals, deterministic for a seed.
#pragma once

#include "HeightField.h"
#include "RingMesher.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace pqmesh
{
namespace testing
{

/// Exact differential geometry at one point.
struct SurfaceTruth
{
  Eigen::Vector3d Normal = Eigen::Vector3d::UnitZ();
  double K1 = 0; ///< the larger principal curvature (signed)
  double K2 = 0;
  Eigen::Vector3d E1 = Eigen::Vector3d::UnitX(); ///< unit direction of K1 (undefined at umbilics)
  Eigen::Vector3d E2 = Eigen::Vector3d::UnitY();
  double Mean() const { return 0.5 * (K1 + K2); }
  double Gauss() const { return K1 * K2; }
};

/// A known umbilic point and the index of the curvature line field around it.
struct KnownUmbilic
{
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  double Index = 0.5; ///< +1/2 wedge (lemon/monstar), -1/2 trisector (star)
};

class AnalyticSurface
{
public:
  virtual ~AnalyticSurface() = default;
  virtual std::string Name() const = 0;
  /// Truth at `p`, which should lie on the surface (points off it are evaluated on the level
  /// set through them).
  SurfaceTruth TruthAt(const Eigen::Vector3d& p) const;
  /// The implicit form: F, its gradient and Hessian at `p`; F < 0 on the side opposite to the
  /// normals, so that grad F points along them.
  virtual void Implicit(const Eigen::Vector3d& p, double& value, Eigen::Vector3d& gradient,
    Eigen::Matrix3d& hessian) const = 0;
  /// Isolated umbilics (empty if none or if the surface is umbilic everywhere).
  virtual std::vector<KnownUmbilic> Umbilics() const { return {}; }
  /// Whether the surface has boundary.
  virtual bool IsOpen() const = 0;
  /// The surface in ring coordinates, for meshing.
  virtual RingSurface Rings() const = 0;
  /// An irregular mesh with about `vertices` vertices (within a few per cent), faces oriented
  /// like the truth normals.
  GeneratedMesh Mesh(int vertices, std::uint64_t seed = 1) const;
  /// The mesh for a given target edge length.
  GeneratedMesh MeshWithEdgeLength(double edgeLength, std::uint64_t seed = 1) const;
};

std::unique_ptr<AnalyticSurface> MakeSphere(double radius);
/// Semi-axes along x, y, z. With three different axes it has exactly four umbilics.
std::unique_ptr<AnalyticSurface> MakeEllipsoid(double a, double b, double c);
/// Major radius R, minor radius r, around the axis `axis` through the origin.
std::unique_ptr<AnalyticSurface> MakeTorus(
  double majorRadius, double minorRadius, const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ());
/// Open cylinder of radius r around the z axis, from z = -length/2 to length/2.
std::unique_ptr<AnalyticSurface> MakeCylinder(double radius, double length);
/// A cylinder of radius r around the z axis from z = −length to 0, closed at z = 0 by a
/// hemisphere (the surface of the thesis' figure 4.7): umbilic everywhere on the cap, k1 = 1/r
/// along the circles and k2 = 0 along the axis on the cylinder; normals outward, one boundary
/// circle (a disc).
std::unique_ptr<AnalyticSurface> MakeCapsule(double radius, double length);
/// z = f(x, y) over a star-shaped domain, normals up.
std::unique_ptr<AnalyticSurface> MakeHeightField(
  std::string name, HeightFunction height, StarDomain domain);
/// z = (x^2 - y^2) / (2 R) over a disk of radius `extent`: k = -+1/R at the origin.
std::unique_ptr<AnalyticSurface> MakeSaddle(double radius, double extent);
/// z = a (x^3 - 3 x y^2) over a disk: a flat umbilic (trisector, index -1/2) at the origin.
std::unique_ptr<AnalyticSurface> MakeMonkeySaddle(double a, double extent);
/// The default surface of `pqmesh run` (Data/DefaultSurface.h).
std::unique_ptr<AnalyticSurface> MakeDefaultRoof();
/// Two Gaussian bumps, one up, one down, over an elliptic domain (radii 1.5, 1.2): the smooth
/// height field of the curvature accuracy tests.
std::unique_ptr<AnalyticSurface> MakeTwoBumps();

/// Moves each vertex along the truth normal by a Gaussian distance of standard deviation
/// `sigma` mean edge lengths (seeded).
void AddNormalNoise(
  GeneratedMesh& mesh, const AnalyticSurface& surface, double sigma, std::uint64_t seed);

/// Mean edge length of a generated mesh.
double MeanEdgeLength(const GeneratedMesh& mesh);

} // namespace testing
} // namespace pqmesh
