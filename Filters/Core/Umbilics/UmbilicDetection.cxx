#include "Umbilics/UmbilicDetection.h"

#include "Curvature/CurvatureField.h"
#include "Mesh/PointIndex.h"
#include "Mesh/SurfaceLocator.h"
#include "Mesh/TriangleGeometry.h"
#include "Support/Parallel.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace pqmesh
{
namespace
{

constexpr double kPi = 3.14159265358979323846;
/// The deviator of a corner tensor in a face's frame, as (√2 α, β, γ): its Euclidean norm is
/// the Frobenius norm of D = [[α, γ], [β, −α]].
using DeviatorVector = Eigen::Vector3d;

/// The face's plane, its corners' deviators in it and their linear interpolation (4.6, 4.15).
struct FaceDeviator
{
  Eigen::Vector3d Normal, T1, T2;
  std::array<DeviatorVector, 3> Corner;
  /// ∂/∂x and ∂/∂y of α, β, γ in the frame (T1, T2): a b / c d / e f of 4.15.
  double A = 0, B = 0, C = 0, D = 0, E = 0, F = 0;
  bool Regular = false; ///< the face has an area and a frame
};

FaceDeviator ComputeFaceDeviator(const TriangleMesh& mesh, const PrincipalFieldView& field, Index f)
{
  FaceDeviator fd;
  const FacePlaneTensors ft = ComputeFacePlaneTensors(mesh, field, f);
  if (!ft.Usable)
  {
    return fd;
  }
  fd.Normal = ft.Normal;
  fd.T1 = ft.T1;
  fd.T2 = ft.T2;
  const std::array<Eigen::Vector2d, 3>& x = ft.Corners;
  for (int i = 0; i < 3; ++i)
  {
    const Eigen::Matrix2d& m = ft.Tensors[i];
    fd.Corner[i] = { std::sqrt(2.0) * 0.5 * (m(0, 0) - m(1, 1)), m(1, 0), m(0, 1) };
  }
  Eigen::Matrix2d edges;
  edges << x[1] - x[0], x[2] - x[0];
  const double det = edges.determinant();
  if (!(std::abs(det) > 0))
  {
    return fd;
  }
  // Gradient g of a linear function with corner values v: g^T edges = (v1 − v0, v2 − v0).
  const Eigen::Matrix2d inverseT = edges.inverse().transpose();
  const auto gradient = [&](int component)
  {
    const double scale = component == 0 ? 1 / std::sqrt(2.0) : 1.0;
    const Eigen::Vector2d dv(scale * (fd.Corner[1][component] - fd.Corner[0][component]),
      scale * (fd.Corner[2][component] - fd.Corner[0][component]));
    return Eigen::Vector2d(inverseT * dv);
  };
  const Eigen::Vector2d ga = gradient(0), gb = gradient(1), gc = gradient(2);
  fd.A = ga.x();
  fd.B = ga.y();
  fd.C = gb.x();
  fd.D = gb.y();
  fd.E = gc.x();
  fd.F = gc.y();
  fd.Regular = std::isfinite(fd.A + fd.B + fd.C + fd.D + fd.E + fd.F);
  return fd;
}

/// Σ λi Di = 0 with Σ λi = 1 (6.4; the thesis prints the right-hand side without its minus
/// sign): least squares in (λ0, λ1), λ2 = 1 − λ0 − λ1. False when the system is singular.
bool SolveBarycentric(const FaceDeviator& fd, Eigen::Vector3d& lambda, double& residual)
{
  Eigen::Matrix<double, 3, 2> a;
  a << fd.Corner[0] - fd.Corner[2], fd.Corner[1] - fd.Corner[2];
  const Eigen::Vector3d rhs = -fd.Corner[2];
  const Eigen::Matrix2d normal = a.transpose() * a;
  const double scale = normal.trace();
  const double det = normal.determinant();
  if (!(scale > 0) || !(std::abs(det) > 1e-14 * scale * scale))
  {
    return false;
  }
  const Eigen::Vector2d l = normal.ldlt().solve(a.transpose() * rhs);
  lambda = { l[0], l[1], 1 - l[0] - l[1] };
  const double largest =
    std::max({ fd.Corner[0].norm(), fd.Corner[1].norm(), fd.Corner[2].norm() });
  residual = largest > 0 ? (a * l - rhs).norm() / largest : 0;
  return lambda.allFinite();
}

/// Real roots of c3 t³ + c2 t² + c1 t + c0 (|c3| the largest leading coefficient of the two
/// forms, so the roots are moderate), polished by Newton steps.
std::vector<double> RealCubicRoots(double c3, double c2, double c1, double c0)
{
  std::vector<double> roots;
  Eigen::Matrix3d companion = Eigen::Matrix3d::Zero();
  companion(0, 0) = -c2 / c3;
  companion(0, 1) = -c1 / c3;
  companion(0, 2) = -c0 / c3;
  companion(1, 0) = 1;
  companion(2, 1) = 1;
  const Eigen::EigenSolver<Eigen::Matrix3d> eigen(companion, false);
  if (eigen.info() != Eigen::Success)
  {
    return roots;
  }
  for (int i = 0; i < 3; ++i)
  {
    const std::complex<double> z = eigen.eigenvalues()[i];
    if (std::abs(z.imag()) > 1e-7 * (1 + std::abs(z.real())))
    {
      continue;
    }
    double t = z.real();
    for (int step = 0; step < 3; ++step)
    {
      const double value = ((c3 * t + c2) * t + c1) * t + c0;
      const double slope = (3 * c3 * t + 2 * c2) * t + c1;
      if (!(std::abs(slope) > 0))
      {
        break;
      }
      t -= value / slope;
    }
    roots.push_back(t);
  }
  return roots;
}

/// Angles θ in [0, π) of the separatrix lines: zeros of P(cos θ, sin θ) with
/// P(x, y) = f y³ + (e + 2b) x y² + (2a − d) x² y − c x³ (the determinant det(D(x) x, x)).
std::vector<double> SeparatrixAngles(const FaceDeviator& fd)
{
  const double p3 = fd.F, p2 = fd.E + 2 * fd.B, p1 = 2 * fd.A - fd.D, p0 = -fd.C;
  const double scale = std::abs(p3) + std::abs(p2) + std::abs(p1) + std::abs(p0);
  std::vector<double> angles;
  if (!(scale > 0))
  {
    return angles;
  }
  if (std::max(std::abs(p3), std::abs(p0)) > 1e-12 * scale)
  {
    if (std::abs(p3) >= std::abs(p0))
    {
      for (const double u : RealCubicRoots(p3, p2, p1, p0)) // u = tan θ (4.16)
      {
        angles.push_back(std::atan(u));
      }
    }
    else
    {
      // P / sin³ θ = f + (e + 2b) v + (2a − d) v² − c v³, v = cot θ (4.17 negated).
      for (const double v : RealCubicRoots(p0, p1, p2, p3))
      {
        angles.push_back(std::atan2(1.0, v));
      }
    }
  }
  else
  {
    // c = f = 0: P = x y ((e + 2b) y + (2a − d) x).
    angles = { 0.0, kPi / 2 };
    if (std::abs(p2) + std::abs(p1) > 1e-12 * scale)
    {
      angles.push_back(std::atan2(-p1, p2));
    }
  }
  for (double& angle : angles)
  {
    angle = std::fmod(angle + 2 * kPi, kPi);
  }
  std::sort(angles.begin(), angles.end());
  std::vector<double> distinct;
  for (const double angle : angles)
  {
    if (distinct.empty() || angle - distinct.back() > 1e-6)
    {
      distinct.push_back(angle);
    }
  }
  if (distinct.size() > 1 && distinct.front() + kPi - distinct.back() <= 1e-6)
  {
    distinct.pop_back();
  }
  return distinct;
}

/// Type, δ and separatrices of an umbilic in the face from its linear deviator.
void Classify(const FaceDeviator& fd, const UmbilicOptions& options, Umbilic& u)
{
  const double cs = 0.5 * (fd.C + fd.E), ds = 0.5 * (fd.D + fd.F);
  u.Delta = fd.A * ds - fd.B * cs;
  const double largest = 0.5 * (fd.A * fd.A + fd.B * fd.B + cs * cs + ds * ds);
  u.RelativeDelta = largest > 0 ? u.Delta / largest : 0;
  u.Type = std::abs(u.RelativeDelta) < options.GenericTolerance ? kNotGeneric
           : u.Delta > 0                                        ? kWedge
                                                                : kTrisector;
  u.NumSeparatrices = 0;
  for (const double theta : SeparatrixAngles(fd))
  {
    if (u.NumSeparatrices == 3)
    {
      break;
    }
    double x = std::cos(theta), y = std::sin(theta);
    // Family 1's ray: e1 (the deviator's positive eigenvalue) is radial, x^T D(x) x > 0.
    const double alpha = fd.A * x + fd.B * y, beta = fd.C * x + fd.D * y,
                 gamma = fd.E * x + fd.F * y;
    if (alpha * (x * x - y * y) + (beta + gamma) * x * y < 0)
    {
      x = -x;
      y = -y;
    }
    u.Separatrices[u.NumSeparatrices++] = (x * fd.T1 + y * fd.T2).normalized();
  }
}

/// The turn of the line field e1 along every edge (Vertices[0] to Vertices[1]), in (−π/2, π/2];
/// NaN where an end is invalid or the normals are too far apart.
std::vector<double> EdgeTurns(const TriangleMesh& mesh, const PrincipalFieldView& field)
{
  std::vector<double> turns(static_cast<std::size_t>(mesh.NumEdges()));
  ParallelFor(
    mesh.NumEdges(),
    [&](Index begin, Index end)
    {
      for (Index e = begin; e < end; ++e)
      {
        const auto& [u, v] = mesh.GetEdge(e).Vertices;
        const Eigen::Vector3d nu = field.Normals.col(u), nv = field.Normals.col(v);
        if (!field.Valid[u] || !field.Valid[v] || !(nu.dot(nv) > kLargestNormalTurnCosine))
        {
          turns[e] = std::numeric_limits<double>::quiet_NaN();
          continue;
        }
        const Eigen::Vector3d a = TransportTangent(field.Directions1.col(u), nu, nv);
        const Eigen::Vector3d b = field.Directions1.col(v);
        const double c = a.dot(b), s = a.cross(b).dot(nv);
        turns[e] = 0.5 * std::atan2(2 * s * c, c * c - s * s); // a line: the angle mod π
      }
    },
    1024);
  return turns;
}

/// Line-field index of every face (see the header); NaN for skipped faces.
std::vector<double> FaceIndices(
  const TriangleMesh& mesh, const PrincipalFieldView& field, const std::vector<double>& turns)
{
  std::vector<double> indices(static_cast<std::size_t>(mesh.NumFaces()));
  ParallelFor(
    mesh.NumFaces(),
    [&](Index begin, Index end)
    {
      for (Index f = begin; f < end; ++f)
      {
        const Face& face = mesh.GetFace(f);
        if (!CornersAgreeWithFace(mesh, field, f))
        {
          indices[f] = std::numeric_limits<double>::quiet_NaN();
          continue;
        }
        const std::array<Index, 3> edges = mesh.FaceEdges(f);
        double sum = 0;
        for (int i = 0; i < 3; ++i)
        {
          const double turn = turns[edges[i]];
          sum += mesh.GetEdge(edges[i]).Vertices[0] == face[i] ? turn : -turn;
        }
        const Eigen::Vector3d n0 = field.Normals.col(face[0]), n1 = field.Normals.col(face[1]),
                              n2 = field.Normals.col(face[2]);
        // Signed area of the spherical triangle of the normals (Van Oosterom & Strackee): the
        // holonomy of the transport around the face.
        const double area =
          2 * std::atan2(n0.dot(n1.cross(n2)), 1 + n0.dot(n1) + n1.dot(n2) + n2.dot(n0));
        const double raw = (sum + area) / kPi;
        const double rounded = std::round(raw);
        indices[f] =
          std::abs(raw - rounded) < 0.25 ? 0.5 * rounded : std::numeric_limits<double>::quiet_NaN();
      }
    },
    1024);
  return indices;
}

double BoundingDiagonal(const TriangleMesh& mesh)
{
  const Eigen::AlignedBox3d box = mesh.BoundingBox();
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

/// Holes in regions smaller than `minimumArea` (a few vertices where the estimate's error
/// exceeds the threshold) join the region around them: connected sets of other faces that touch
/// one region only and not the mesh boundary. Region centroids are area-weighted sums here.
void AbsorbIslands(const TriangleMesh& mesh, double minimumArea,
  std::vector<UmbilicRegion>& regions, std::vector<Index>& inRegion)
{
  if (regions.empty())
  {
    return;
  }
  const Index nf = mesh.NumFaces();
  std::vector<std::uint8_t> visited(static_cast<std::size_t>(nf), 0);
  std::vector<Index> stack, island;
  for (Index seed = 0; seed < nf; ++seed)
  {
    if (inRegion[seed] >= 0 || visited[seed])
    {
      continue;
    }
    island.clear();
    visited[seed] = 1;
    stack.assign(1, seed);
    double area = 0;
    Index neighbour = kInvalidIndex;
    bool enclosed = true;
    while (!stack.empty())
    {
      const Index f = stack.back();
      stack.pop_back();
      island.push_back(f);
      area += mesh.FaceArea(f);
      for (int i = 0; i < 3; ++i)
      {
        const Index g = mesh.FaceNeighbor(f, i);
        if (g == kInvalidIndex)
        {
          enclosed = false;
        }
        else if (inRegion[g] >= 0)
        {
          enclosed = enclosed && (neighbour == kInvalidIndex || neighbour == inRegion[g]);
          neighbour = inRegion[g];
        }
        else if (!visited[g])
        {
          visited[g] = 1;
          stack.push_back(g);
        }
      }
    }
    if (!enclosed || neighbour == kInvalidIndex || !(area < minimumArea))
    {
      continue;
    }
    UmbilicRegion& region = regions[neighbour];
    for (const Index f : island)
    {
      inRegion[f] = neighbour;
      region.Faces.push_back(f);
      const Face& face = mesh.GetFace(f);
      const double a = mesh.FaceArea(f);
      region.Area += a;
      region.Centroid += a / 3 * (mesh.Point(face[0]) + mesh.Point(face[1]) + mesh.Point(face[2]));
    }
  }
  for (UmbilicRegion& region : regions)
  {
    std::sort(region.Faces.begin(), region.Faces.end());
  }
}

/// Faces whose three corners are isotropic, grouped by edge connectivity; components of at
/// least `minimumArea` become regions. `inRegion` receives each face's region or −1.
std::vector<UmbilicRegion> FindRegions(const TriangleMesh& mesh, const PrincipalFieldView& field,
  double threshold, double kappa0, double minimumArea, std::vector<Index>& inRegion)
{
  const Index nf = mesh.NumFaces();
  inRegion.assign(static_cast<std::size_t>(nf), -1);
  std::vector<UmbilicRegion> regions;
  if (!(threshold > 0))
  {
    return regions;
  }
  // Anisotropy per vertex; 2 (above any threshold) where the tensor is invalid.
  std::vector<double> anisotropy(static_cast<std::size_t>(mesh.NumVertices()), 2.0);
  ParallelFor(mesh.NumVertices(),
    [&](Index begin, Index end)
    {
      for (Index v = begin; v < end; ++v)
      {
        const double k1 = field.Curvatures(0, v), k2 = field.Curvatures(1, v);
        const double denominator = std::abs(k1) + std::abs(k2) + kappa0;
        if (field.Valid[v] && denominator > 0)
        {
          anisotropy[v] = (k1 - k2) / denominator;
        }
        else if (field.Valid[v] && k1 == k2)
        {
          anisotropy[v] = 0; // a plane with κ0 = 0 (a mesh of one point)
        }
      }
    });
  const auto isotropic = [&](Index v) { return anisotropy[v] <= threshold; };
  std::vector<std::uint8_t> candidate(static_cast<std::size_t>(nf), 0);
  for (Index f = 0; f < nf; ++f)
  {
    const Face& face = mesh.GetFace(f);
    candidate[f] = isotropic(face[0]) && isotropic(face[1]) && isotropic(face[2]);
  }
  std::vector<std::uint8_t> visited(static_cast<std::size_t>(nf), 0);
  std::vector<std::uint8_t> counted(static_cast<std::size_t>(mesh.NumVertices()), 0);
  std::vector<Index> stack;
  for (Index seed = 0; seed < nf; ++seed)
  {
    if (!candidate[seed] || visited[seed])
    {
      continue;
    }
    UmbilicRegion region;
    visited[seed] = 1;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const Index f = stack.back();
      stack.pop_back();
      region.Faces.push_back(f);
      for (int i = 0; i < 3; ++i)
      {
        const Index g = mesh.FaceNeighbor(f, i);
        if (g != kInvalidIndex && candidate[g] && !visited[g])
        {
          visited[g] = 1;
          stack.push_back(g);
        }
      }
    }
    std::sort(region.Faces.begin(), region.Faces.end());
    for (const Index f : region.Faces)
    {
      const double area = mesh.FaceArea(f);
      const Face& face = mesh.GetFace(f);
      region.Area += area;
      region.Centroid +=
        area / 3 * (mesh.Point(face[0]) + mesh.Point(face[1]) + mesh.Point(face[2]));
    }
    // The isotropic disc around an isolated umbilic, where the anisotropy grows linearly from
    // 0 to the threshold, has half its vertices above threshold / √2; an umbilic region has
    // the estimate's noise level almost everywhere. So at least half of a region's vertices
    // must be below half the threshold.
    std::size_t vertices = 0, quiet = 0;
    for (const Index f : region.Faces)
    {
      for (const Index v : mesh.GetFace(f))
      {
        if (!counted[v])
        {
          counted[v] = 1;
          ++vertices;
          quiet += anisotropy[v] <= 0.5 * threshold;
        }
      }
    }
    for (const Index f : region.Faces)
    {
      for (const Index v : mesh.GetFace(f))
      {
        counted[v] = 0;
      }
    }
    if (region.Area >= minimumArea && region.Area > 0 && 2 * quiet >= vertices)
    {
      for (const Index f : region.Faces)
      {
        inRegion[f] = static_cast<Index>(regions.size());
      }
      regions.push_back(std::move(region));
    }
  }
  AbsorbIslands(mesh, minimumArea, regions, inRegion);
  for (UmbilicRegion& region : regions)
  {
    region.Centroid /= region.Area;
  }
  return regions;
}

/// Pairs wedges with trisectors closer than `distance`, closest first (ties by position in
/// the list); removes them from `umbilics` into the result.
std::vector<CancelledPair> CancelPairs(std::vector<Umbilic>& umbilics, double distance)
{
  std::vector<CancelledPair> pairs;
  if (!(distance > 0) || umbilics.size() < 2)
  {
    return pairs;
  }
  Points positions(3, static_cast<Index>(umbilics.size()));
  for (std::size_t i = 0; i < umbilics.size(); ++i)
  {
    positions.col(static_cast<Index>(i)) = umbilics[i].Position;
  }
  const PointIndex index(positions);
  struct Candidate
  {
    double Distance;
    Index Wedge, Trisector;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < umbilics.size(); ++i)
  {
    if (umbilics[i].IndexValue != 0.5 || umbilics[i].Manual)
    {
      continue;
    }
    for (const Neighbor& n : index.WithinRadius(umbilics[i].Position, distance))
    {
      const Umbilic& other = umbilics[static_cast<std::size_t>(n.Id)];
      if (other.IndexValue == -0.5 && !other.Manual && n.Distance < distance)
      {
        candidates.push_back({ n.Distance, static_cast<Index>(i), n.Id });
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(),
    [](const Candidate& x, const Candidate& y)
    {
      return std::tie(x.Distance, x.Wedge, x.Trisector) <
             std::tie(y.Distance, y.Wedge, y.Trisector);
    });
  std::vector<std::uint8_t> used(umbilics.size(), 0);
  for (const Candidate& c : candidates)
  {
    if (used[c.Wedge] || used[c.Trisector])
    {
      continue;
    }
    used[c.Wedge] = used[c.Trisector] = 1;
    pairs.push_back({ umbilics[c.Wedge], umbilics[c.Trisector], c.Distance });
  }
  std::vector<Umbilic> kept;
  for (std::size_t i = 0; i < umbilics.size(); ++i)
  {
    if (!used[i])
    {
      kept.push_back(umbilics[i]);
    }
  }
  umbilics = std::move(kept);
  return pairs;
}

void CheckInput(
  const TriangleMesh& mesh, const PrincipalFieldView& field, const UmbilicOptions& options)
{
  const Index n = mesh.NumVertices();
  if (field.Normals.cols() != n || field.Curvatures.cols() != n || field.Directions1.cols() != n ||
      field.Directions2.cols() != n || static_cast<Index>(field.Valid.size()) != n)
  {
    throw InputError("umbilic detection: the tensor field has " +
                     std::to_string(field.Normals.cols()) + " vertices, the mesh " +
                     std::to_string(n));
  }
  const auto require = [](bool ok, const char* what)
  {
    if (!ok)
    {
      throw InputError(std::string("umbilic detection: ") + what);
    }
  };
  require(std::isfinite(options.RegionThreshold) && options.RegionThreshold >= 0 &&
            options.RegionThreshold < 1,
    "RegionThreshold must be in [0, 1)");
  require(std::isfinite(options.MinimumRegionArea) && options.MinimumRegionArea >= 0,
    "MinimumRegionArea must be >= 0");
  require(std::isfinite(options.CancellationDistance), "CancellationDistance must be finite");
  require(std::isfinite(options.GenericTolerance) && options.GenericTolerance >= 0 &&
            options.GenericTolerance < 1,
    "GenericTolerance must be in [0, 1)");
  require(std::isfinite(options.BarycentricTolerance) && options.BarycentricTolerance >= 0,
    "BarycentricTolerance must be >= 0");
  require(std::isfinite(options.ResidualTolerance) && options.ResidualTolerance >= 0,
    "ResidualTolerance must be >= 0");
  require(std::isfinite(options.IsotropyScale) && options.IsotropyScale >= 0,
    "IsotropyScale must be >= 0");
  require(std::isfinite(field.CurvatureUnit) && field.CurvatureUnit > 0,
    "CurvatureUnit must be positive");
}

bool FaceUsable(const PrincipalFieldView& field, const Face& face)
{
  return field.Valid[face[0]] && field.Valid[face[1]] && field.Valid[face[2]];
}

/// The umbilic of a face at barycentric coordinates `lambda`.
Umbilic MakeUmbilic(const TriangleMesh& mesh, const FaceDeviator& fd, Index f,
  const Eigen::Vector3d& lambda, const UmbilicOptions& options)
{
  const Face& face = mesh.GetFace(f);
  Umbilic u;
  u.Face = f;
  u.Barycentric = lambda;
  u.Position = lambda[0] * mesh.Point(face[0]) + lambda[1] * mesh.Point(face[1]) +
               lambda[2] * mesh.Point(face[2]);
  if (fd.Regular)
  {
    Classify(fd, options, u);
  }
  return u;
}

} // namespace

std::vector<double> FaceLineFieldIndices(const TriangleMesh& mesh, const PrincipalFieldView& field)
{
  CheckInput(mesh, field, {});
  std::vector<double> indices = FaceIndices(mesh, field, EdgeTurns(mesh, field));
  for (double& index : indices)
  {
    index = std::isnan(index) ? 0.0 : index;
  }
  return indices;
}

Umbilic ClassifyInFace(const TriangleMesh& mesh, const PrincipalFieldView& field, Index face,
  const Eigen::Vector3d& barycentric, const UmbilicOptions& options)
{
  CheckInput(mesh, field, options);
  if (face < 0 || face >= mesh.NumFaces())
  {
    throw InputError("umbilic detection: face " + std::to_string(face) + " is not in the mesh");
  }
  Umbilic u = MakeUmbilic(mesh, ComputeFaceDeviator(mesh, field, face), face, barycentric, options);
  u.IndexValue = u.Type == kWedge ? 0.5 : u.Type == kTrisector ? -0.5 : 0.0;
  return u;
}

UmbilicResult DetectUmbilics(const TriangleMesh& mesh, const PrincipalFieldView& field,
  const UmbilicOptions& options, const std::vector<Eigen::Vector3d>& manual,
  const ProgressCallback& progress)
{
  CheckInput(mesh, field, options);
  for (const Eigen::Vector3d& p : manual)
  {
    if (!p.allFinite())
    {
      throw InputError("umbilic detection: a manual umbilic has a non-finite coordinate");
    }
  }
  UmbilicResult result;
  const Index nf = mesh.NumFaces();
  const double h = mesh.NumEdges() > 0 ? mesh.MeanEdgeLength() : 0.0;
  const double diagonal = BoundingDiagonal(mesh);
  result.IsotropyScale = options.IsotropyScale > 0 ? options.IsotropyScale
                         : diagonal > 0            ? field.CurvatureUnit / diagonal
                                                   : 0.0;
  result.MinimumRegionArea =
    options.MinimumRegionArea > 0 ? options.MinimumRegionArea : kPi * 4 * h * h;
  result.CancellationDistance =
    options.CancellationDistance < 0 ? 3 * h : options.CancellationDistance;
  ReportProgress(progress, 0.0);

  std::vector<Index> inRegion;
  result.Regions = FindRegions(
    mesh, field, options.RegionThreshold, result.IsotropyScale, result.MinimumRegionArea, inRegion);
  ReportProgress(progress, 0.2);

  std::vector<Umbilic> found;
  if (options.Detection == UmbilicDetection::LineFieldIndex)
  {
    const std::vector<double> indices = FaceIndices(mesh, field, EdgeTurns(mesh, field));
    ReportProgress(progress, 0.7);
    for (Index f = 0; f < nf; ++f)
    {
      const double index = indices[f];
      if (std::isnan(index) || !FaceUsable(field, mesh.GetFace(f)))
      {
        ++result.NumSkippedFaces;
        continue;
      }
      if (index == 0)
      {
        continue;
      }
      if (inRegion[f] >= 0)
      {
        result.Regions[inRegion[f]].IndexSum += index;
        continue;
      }
      const FaceDeviator fd = ComputeFaceDeviator(mesh, field, f);
      const Face& face = mesh.GetFace(f);
      Eigen::Vector3d lambda = Eigen::Vector3d::Constant(1.0 / 3);
      double residual = 0;
      if (fd.Regular && SolveBarycentric(fd, lambda, residual))
      {
        // The field says the umbilic is in this face; the linear solve may put it just
        // outside (the neighbours' planes differ): take the closest point of the face.
        const Eigen::Vector3d p = lambda[0] * mesh.Point(face[0]) +
                                  lambda[1] * mesh.Point(face[1]) + lambda[2] * mesh.Point(face[2]);
        lambda =
          ClosestPointBarycentric(p, mesh.Point(face[0]), mesh.Point(face[1]), mesh.Point(face[2]));
      }
      else
      {
        lambda = Eigen::Vector3d::Constant(1.0 / 3);
        residual = 1;
      }
      Umbilic u = MakeUmbilic(mesh, fd, f, lambda, options);
      u.Residual = residual;
      u.IndexValue = index;
      const bool agrees =
        (u.Type == kWedge && index == 0.5) || (u.Type == kTrisector && index == -0.5);
      if (!agrees)
      {
        u.Type = kNotGeneric;
      }
      found.push_back(u);
    }
  }
  else
  {
    // Per face: 0 no zero, 1 a zero (λ and residual kept), 2 skipped.
    struct Solve
    {
      Eigen::Vector3d Lambda;
      double Residual;
      std::uint8_t State;
    };
    std::vector<Solve> solves(static_cast<std::size_t>(nf));
    ParallelFor(
      nf,
      [&](Index begin, Index end)
      {
        for (Index f = begin; f < end; ++f)
        {
          Solve& solve = solves[f];
          solve.State = 0;
          if (!FaceUsable(field, mesh.GetFace(f)))
          {
            solve.State = 2;
            continue;
          }
          const FaceDeviator fd = ComputeFaceDeviator(mesh, field, f);
          if (!fd.Regular)
          {
            solve.State = 2;
            continue;
          }
          const double tol = options.BarycentricTolerance;
          if (!SolveBarycentric(fd, solve.Lambda, solve.Residual) ||
              solve.Lambda.minCoeff() < -tol || solve.Lambda.maxCoeff() > 1 + tol ||
              solve.Residual > options.ResidualTolerance)
          {
            continue;
          }
          solve.Lambda = solve.Lambda.cwiseMax(0.0);
          solve.Lambda /= solve.Lambda.sum();
          solve.State = 1;
        }
      },
      1024);
    ReportProgress(progress, 0.7);
    // Merge: a zero on or near a shared edge or vertex is found by the faces around it (each
    // in its own plane, so at slightly different points): of faces sharing a vertex and
    // finding umbilics of the same index, the lowest face id's is kept. One slot per vertex
    // and index value (−1/2, 0, +1/2).
    std::array<std::vector<std::uint8_t>, 3> taken;
    for (auto& slot : taken)
    {
      slot.assign(static_cast<std::size_t>(mesh.NumVertices()), 0);
    }
    for (Index f = 0; f < nf; ++f)
    {
      const Solve& solve = solves[f];
      result.NumSkippedFaces += solve.State == 2;
      if (solve.State != 1)
      {
        continue;
      }
      Umbilic u = MakeUmbilic(mesh, ComputeFaceDeviator(mesh, field, f), f, solve.Lambda, options);
      u.Residual = solve.Residual;
      u.IndexValue = u.Type == kWedge ? 0.5 : u.Type == kTrisector ? -0.5 : 0.0;
      std::vector<std::uint8_t>& slot = taken[static_cast<std::size_t>(2 * u.IndexValue + 1)];
      const Face& face = mesh.GetFace(f);
      if (slot[face[0]] || slot[face[1]] || slot[face[2]])
      {
        continue;
      }
      slot[face[0]] = slot[face[1]] = slot[face[2]] = 1;
      if (inRegion[f] >= 0)
      {
        result.Regions[inRegion[f]].IndexSum += u.IndexValue;
        continue;
      }
      found.push_back(u);
    }
  }

  result.CancelledPairs = CancelPairs(found, result.CancellationDistance);
  ReportProgress(progress, 0.9);

  if (!manual.empty() && nf > 0)
  {
    const SurfaceLocator locator(mesh);
    for (const Eigen::Vector3d& p : manual)
    {
      const SurfacePoint where = locator.Locate(p);
      const Index bestFace = where.Face;
      const Eigen::Vector3d bestLambda = where.Barycentric;
      Umbilic u = ClassifyInFace(mesh, field, bestFace, bestLambda, options);
      if (!FaceUsable(field, mesh.GetFace(bestFace)))
      {
        u = MakeUmbilic(mesh, FaceDeviator(), bestFace, bestLambda, options); // no field there
      }
      u.Manual = true;
      found.push_back(u);
    }
  }

  result.Umbilics = std::move(found);
  for (const Umbilic& u : result.Umbilics)
  {
    if (!u.Manual)
    {
      result.IndexSum += u.IndexValue;
    }
  }
  for (const UmbilicRegion& region : result.Regions)
  {
    result.IndexSum += region.IndexSum;
  }
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace pqmesh
