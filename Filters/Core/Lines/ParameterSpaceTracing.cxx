#include "Lines/ParameterSpaceTracing.h"

#include "Curvature/CurvatureField.h"
#include "Mesh/PointIndex.h"
#include "Mesh/SurfaceLocator.h"
#include "Support/Error.h"
#include "Support/Parallel.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <unordered_map>

namespace pqmesh
{

namespace
{

/// Dormand–Prince 5(4) coefficients.
constexpr double kA[7][6] = { {}, { 1.0 / 5 }, { 3.0 / 40, 9.0 / 40 },
  { 44.0 / 45, -56.0 / 15, 32.0 / 9 },
  { 19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729 },
  { 9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656 },
  { 35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84 } };
constexpr double kB5[7] = { 35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84,
  0 };
constexpr double kB4[7] = { 5179.0 / 57600, 0, 7571.0 / 16695, 393.0 / 640, -92097.0 / 339200,
  187.0 / 2100, 1.0 / 40 };

/// The points of one line in the plane, hashed in cells of a mean edge length, with their arc
/// length along the line: "does the line come back near itself?" in O(1) per step.
class SelfProximity
{
public:
  explicit SelfProximity(double cell)
    : Cell(cell)
  {
  }
  void Add(const Eigen::Vector2d& p, double arc)
  {
    Cells[Key(Floor(p.x()), Floor(p.y()))].push_back({ p, arc });
  }
  /// Whether a point farther than `gap` along the line lies within `distance` of p.
  bool Near(const Eigen::Vector2d& p, double arc, double distance, double gap) const
  {
    const long long cx = Floor(p.x()), cy = Floor(p.y());
    for (long long dx = -1; dx <= 1; ++dx)
    {
      for (long long dy = -1; dy <= 1; ++dy)
      {
        const auto it = Cells.find(Key(cx + dx, cy + dy));
        if (it == Cells.end())
        {
          continue;
        }
        for (const Entry& e : it->second)
        {
          if (std::abs(e.Arc - arc) > gap && (e.Point - p).squaredNorm() < distance * distance)
          {
            return true;
          }
        }
      }
    }
    return false;
  }

private:
  struct Entry
  {
    Eigen::Vector2d Point;
    double Arc;
  };
  long long Floor(double x) const { return static_cast<long long>(std::floor(x / Cell)); }
  static long long Key(long long x, long long y)
  {
    // Unsigned: wrapping is defined.
    return static_cast<long long>(static_cast<unsigned long long>(x) * 73856093ULL ^
                                  static_cast<unsigned long long>(y) * 19349663ULL);
  }
  double Cell;
  std::unordered_map<long long, std::vector<Entry>> Cells;
};

} // namespace

ConformalPlaneField::ConformalPlaneField(const TriangleMesh& mesh,
  const Eigen::Matrix2Xd& parameters, const PrincipalFieldView& field,
  const ParameterSpaceTracingOptions& options)
  : Mesh(mesh)
  , Uv(parameters)
  , Options(options)
  , VertexIndex(Points(3, 0))
  , FaceIndex(Points(3, 0))
{
  double sum = 0;
  for (Index e = 0; e < mesh.NumEdges(); ++e)
  {
    const EdgeRecord& edge = mesh.GetEdge(e);
    sum += (Uv.col(edge.Vertices[0]) - Uv.col(edge.Vertices[1])).norm();
  }
  EdgeLength = mesh.NumEdges() > 0 ? sum / static_cast<double>(mesh.NumEdges()) : 0.0;
  SurfaceEdgeLength = mesh.MeanEdgeLength();
  Kappa0 = field.CurvatureUnit / std::max(mesh.BoundingBox().diagonal().norm(), 1e-300);

  // T_uv at the vertices: J T J⁻¹, J fitted over the one-ring.
  std::vector<Index> kept;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    if (!mesh.IsReferenced(v) || !field.Valid[static_cast<std::size_t>(v)])
    {
      continue;
    }
    Eigen::Vector3d w1, w2;
    const Eigen::Vector3d n = field.Normals.col(v);
    TangentFrame(n, w1, w2);
    Eigen::Matrix2d aa = Eigen::Matrix2d::Zero(), ba = Eigen::Matrix2d::Zero();
    for (const Index j : mesh.VertexNeighbors(v))
    {
      const Eigen::Vector3d d = mesh.Point(j) - mesh.Point(v);
      const Eigen::Vector2d a(d.dot(w1), d.dot(w2));
      const Eigen::Vector2d b = Uv.col(j) - Uv.col(v);
      aa += a * a.transpose();
      ba += b * a.transpose();
    }
    if (!(std::abs(aa.determinant()) > 1e-12 * aa.squaredNorm()))
    {
      continue;
    }
    const Eigen::Matrix2d jacobian = ba * aa.inverse();
    if (!(std::abs(jacobian.determinant()) > 1e-12 * jacobian.squaredNorm()))
    {
      continue;
    }
    const Eigen::Matrix2d tensor = jacobian * TensorInBasis(field, v, w1, w2) * jacobian.inverse();
    if (!tensor.allFinite())
    {
      continue;
    }
    kept.push_back(v);
    Tensors.push_back(tensor);
  }
  Points where(3, static_cast<Index>(kept.size()));
  VertexPoints.resize(2, static_cast<Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k)
  {
    VertexPoints.col(static_cast<Index>(k)) = Uv.col(kept[k]);
    where.col(static_cast<Index>(k)) << Uv.col(kept[k]), 0;
  }
  VertexIndex = PointIndex(std::move(where));
  Points centres(3, mesh.NumFaces());
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    const Face& face = mesh.GetFace(f);
    centres.col(f) << (Uv.col(face[0]) + Uv.col(face[1]) + Uv.col(face[2])) / 3, 0;
  }
  FaceIndex = PointIndex(std::move(centres));
}

Eigen::Vector3d ConformalPlaneField::Barycentric(Index f, const Eigen::Vector2d& q) const
{
  const Face& face = Mesh.GetFace(f);
  const Eigen::Vector2d a = Uv.col(face[0]), b = Uv.col(face[1]), c = Uv.col(face[2]);
  const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  if (!(std::abs(area) > 0))
  {
    return Eigen::Vector3d::Constant(-1);
  }
  const auto cross = [](const Eigen::Vector2d& p, const Eigen::Vector2d& r)
  { return p.x() * r.y() - p.y() * r.x(); };
  const double l0 = cross(b - q, c - q) / area;
  const double l1 = cross(c - q, a - q) / area;
  return { l0, l1, 1 - l0 - l1 };
}

namespace
{

/// Barycentric coordinates clamped to the face (rounding) and summing to 1.
Eigen::Vector3d Clamped(const Eigen::Vector3d& l)
{
  const Eigen::Vector3d c = l.cwiseMax(0.0);
  const double sum = c.sum();
  return sum > 0 ? Eigen::Vector3d(c / sum) : Eigen::Vector3d::Constant(1.0 / 3);
}

} // namespace

PlaneLocation ConformalPlaneField::Locate(const Eigen::Vector2d& q, Index hint) const
{
  constexpr double slack = -1e-12;
  Index f = hint;
  for (int step = 0; f != kInvalidIndex && step < 64; ++step)
  {
    const Eigen::Vector3d l = Barycentric(f, q);
    int worst = 0;
    l.minCoeff(&worst);
    if (l[worst] >= slack)
    {
      return { f, Clamped(l) };
    }
    const Face& face = Mesh.GetFace(f);
    const Index e = Mesh.FindEdge(face[static_cast<std::size_t>((worst + 1) % 3)],
      face[static_cast<std::size_t>((worst + 2) % 3)]);
    if (e == kInvalidIndex)
    {
      break;
    }
    const EdgeRecord& edge = Mesh.GetEdge(e);
    f = edge.Faces[0] == f ? edge.Faces[1] : edge.Faces[0];
  }
  for (const Neighbor& near : FaceIndex.Nearest(Eigen::Vector3d(q.x(), q.y(), 0), 16))
  {
    const Eigen::Vector3d l = Barycentric(near.Id, q);
    if (l.minCoeff() >= slack)
    {
      return { near.Id, Clamped(l) };
    }
  }
  return {};
}

double ConformalPlaneField::FaceEdgeLength(Index f) const
{
  const Face& face = Mesh.GetFace(f);
  return ((Uv.col(face[1]) - Uv.col(face[0])).norm() + (Uv.col(face[2]) - Uv.col(face[1])).norm() +
           (Uv.col(face[0]) - Uv.col(face[2])).norm()) /
         3;
}

Eigen::Vector2d ConformalPlaneField::ToPlane(const PlaneLocation& where) const
{
  const Face& face = Mesh.GetFace(where.Face);
  return where.Barycentric[0] * Uv.col(face[0]) + where.Barycentric[1] * Uv.col(face[1]) +
         where.Barycentric[2] * Uv.col(face[2]);
}

Eigen::Vector3d ConformalPlaneField::ToSurface(const PlaneLocation& where) const
{
  const Face& face = Mesh.GetFace(where.Face);
  return where.Barycentric[0] * Mesh.Point(face[0]) + where.Barycentric[1] * Mesh.Point(face[1]) +
         where.Barycentric[2] * Mesh.Point(face[2]);
}

Eigen::Vector2d ConformalPlaneField::TangentToPlane(Index f, const Eigen::Vector3d& tangent) const
{
  const Face& face = Mesh.GetFace(f);
  Eigen::Matrix<double, 3, 2> edges;
  edges << Mesh.Point(face[1]) - Mesh.Point(face[0]), Mesh.Point(face[2]) - Mesh.Point(face[0]);
  Eigen::Matrix2d planeEdges;
  planeEdges << Uv.col(face[1]) - Uv.col(face[0]), Uv.col(face[2]) - Uv.col(face[0]);
  // The tangent in the edges' basis (least squares: it may stick out of the face's plane).
  const Eigen::Matrix2d gram = edges.transpose() * edges;
  if (!(std::abs(gram.determinant()) > 0))
  {
    return Eigen::Vector2d::Zero();
  }
  return planeEdges * gram.inverse() * (edges.transpose() * tangent);
}

bool ConformalPlaneField::TensorAt(const Eigen::Vector2d& q, Eigen::Matrix2d& tensor) const
{
  const Eigen::Vector3d query(q.x(), q.y(), 0);
  // The vertices within the radius, or the 12 nearest if those are fewer (on most meshes they
  // are: the 12 nearest are asked first, and the radius query only made when it adds some).
  double radius = Options.FitRadius * EdgeLength;
  std::vector<Neighbor> near = VertexIndex.Nearest(query, 12);
  if (near.size() < 3)
  {
    return false;
  }
  if (near.size() == 12 && near.back().Distance <= radius)
  {
    near = VertexIndex.WithinRadius(query, radius);
  }
  else
  {
    radius = 1.01 * near.back().Distance;
  }
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 3, 4> rhs = Eigen::Matrix<double, 3, 4>::Zero();
  for (const Neighbor& n : near)
  {
    const double t = 1 - (n.Distance * n.Distance) / (radius * radius);
    const double w = t * t * t * t;
    const Eigen::Vector2d d = (VertexPoints.col(n.Id) - q) / radius; // O(1): well conditioned
    const Eigen::Vector3d phi(1, d.x(), d.y());
    const Eigen::Matrix2d& m = Tensors[static_cast<std::size_t>(n.Id)];
    normal += w * phi * phi.transpose();
    rhs += w * phi * Eigen::RowVector4d(m(0, 0), m(0, 1), m(1, 0), m(1, 1));
  }
  const Eigen::LDLT<Eigen::Matrix3d> solve(normal);
  Eigen::RowVector4d value;
  if (solve.info() == Eigen::Success && solve.rcond() > 1e-10)
  {
    value = solve.solve(rhs).row(0);
  }
  else
  {
    value = rhs.row(0) / normal(0, 0); // collinear neighbours: the weighted mean
  }
  tensor << value(0), value(1), value(2), value(3);
  return tensor.allFinite();
}

PlaneSample ConformalPlaneField::At(
  const Eigen::Vector2d& q, int family, const Eigen::Vector2d& heading, Index hint) const
{
  PlaneSample s;
  s.Where = Locate(q, hint);
  if (s.Where.Face == kInvalidIndex)
  {
    return s;
  }
  s.Inside = true;
  Eigen::Matrix2d t;
  if (!TensorAt(q, t))
  {
    s.Invalid = true;
    return s;
  }
  const double half = 0.5 * t.trace();
  const double discriminant = half * half - t.determinant();
  if (!(discriminant > 0))
  {
    return s;
  }
  const double root = std::sqrt(discriminant);
  const double k1 = half + root, k2 = half - root;
  if ((k1 - k2) / (std::abs(k1) + std::abs(k2) + Kappa0) < Options.IsotropyThreshold)
  {
    return s;
  }
  const double lambda = family == 1 ? k1 : k2;
  const Eigen::Vector2d a(t(0, 1), lambda - t(0, 0));
  const Eigen::Vector2d b(lambda - t(1, 1), t(1, 0));
  Eigen::Vector2d d = a.squaredNorm() > b.squaredNorm() ? a : b;
  if (!(d.squaredNorm() > 0))
  {
    return s;
  }
  d.normalize();
  s.Direction = d.dot(heading) < 0 ? -d : d;
  s.Anisotropic = true;
  return s;
}

PlaneStepStatus ConformalPlaneField::Start(
  const PlaneLocation& where, int family, const Eigen::Vector2d& heading, PlaneWalk& walk) const
{
  walk = PlaneWalk();
  if (!(heading.squaredNorm() > 0))
  {
    return PlaneStepStatus::Invalid; // no sense to follow: both halves would go one way
  }
  walk.Point = ToPlane(where);
  walk.Where = where;
  walk.Step = 0.5 * EdgeLength;
  const PlaneSample s = At(walk.Point, family, heading, where.Face);
  if (!s.Inside)
  {
    return PlaneStepStatus::Boundary;
  }
  if (s.Invalid)
  {
    return PlaneStepStatus::Invalid;
  }
  if (!s.Anisotropic)
  {
    return PlaneStepStatus::Isotropic;
  }
  walk.Direction = s.Direction;
  return PlaneStepStatus::Accepted;
}

PlaneStepStatus ConformalPlaneField::Advance(PlaneWalk& walk, int family) const
{
  const double h0 = EdgeLength;
  const double tolerance = Options.Tolerance * h0;
  // At most one mean edge length per step: the points are the line's polyline, sampled about as
  // densely as the on-mesh tracer's edge crossings.
  const double hMin = 1e-3 * h0, hMax = h0;
  double& h = walk.Step;
  for (;;)
  {
    std::array<Eigen::Vector2d, 7> k;
    k[0] = walk.Direction;
    bool outside = false, isotropic = false, invalid = false;
    PlaneLocation last = walk.Where;
    PlaneSample next; // the last stage's: at the 5th-order end point (first same as last)
    for (int i = 1; i < 7 && !outside && !isotropic && !invalid; ++i)
    {
      Eigen::Vector2d q = walk.Point;
      for (int j = 0; j < i; ++j)
      {
        q += h * kA[i][j] * k[static_cast<std::size_t>(j)];
      }
      next = At(q, family, walk.Direction, last.Face);
      outside = !next.Inside;
      invalid = next.Inside && next.Invalid;
      isotropic = next.Inside && !next.Invalid && !next.Anisotropic;
      if (next.Inside)
      {
        last = next.Where;
      }
      k[static_cast<std::size_t>(i)] = next.Direction;
    }
    if (outside || isotropic || invalid)
    {
      if (h > hMin)
      {
        h = std::max(0.5 * h, hMin);
        ++walk.Rejected;
        continue;
      }
      if (!outside)
      {
        return invalid ? PlaneStepStatus::Invalid : PlaneStepStatus::Isotropic;
      }
      // Onto the boundary: bisect the chord along the direction.
      double inside = 0, out = h;
      PlaneLocation found = walk.Where;
      for (int i = 0; i < 40; ++i)
      {
        const double mid = 0.5 * (inside + out);
        const PlaneLocation l = Locate(walk.Point + mid * walk.Direction, found.Face);
        if (l.Face != kInvalidIndex)
        {
          inside = mid;
          found = l;
        }
        else
        {
          out = mid;
        }
      }
      if (inside > 0)
      {
        walk.Point += inside * walk.Direction;
        walk.Where = found;
      }
      return PlaneStepStatus::Boundary;
    }
    Eigen::Vector2d high = walk.Point, low = walk.Point;
    for (int i = 0; i < 7; ++i)
    {
      high += h * kB5[i] * k[static_cast<std::size_t>(i)];
      low += h * kB4[i] * k[static_cast<std::size_t>(i)];
    }
    const double error = (high - low).norm();
    if (error > tolerance && h > hMin)
    {
      h = std::max(hMin, h * std::max(0.2, 0.9 * std::pow(tolerance / error, 0.2)));
      ++walk.Rejected;
      continue;
    }
    ++walk.Steps;
    walk.Point = high;
    walk.Direction = next.Direction;
    walk.Where = next.Where;
    h = std::clamp(
      error > 0 ? h * std::min(5.0, 0.9 * std::pow(tolerance / error, 0.2)) : 5 * h, hMin, hMax);
    return PlaneStepStatus::Accepted;
  }
}

PlaneCrossings ConformalPlaneField::Crossings(
  const PlaneLocation& from, const Eigen::Vector2d& b) const
{
  PlaneCrossings out;
  const Eigen::Vector2d a = ToPlane(from);
  Index f = from.Face;
  int entered = -1; // the corner of f opposite the edge the segment came in by
  double t0 = 0;
  // Each face is entered at a larger or equal t; the bound only guards against rounding loops.
  for (int guard = 0; guard < 100000; ++guard)
  {
    const Eigen::Vector3d lb = Barycentric(f, b);
    if (lb.minCoeff() >= -1e-12)
    {
      out.Pieces.push_back({ f, Clamped(lb) });
      return out;
    }
    const Eigen::Vector3d la = Barycentric(f, a);
    const Eigen::Vector3d dl = lb - la; // l(t) = la + t dl
    double t = std::numeric_limits<double>::infinity();
    int corner = -1;
    for (int i = 0; i < 3; ++i)
    {
      if (i != entered && dl[i] < 0)
      {
        const double ti = -la[i] / dl[i];
        if (ti >= t0 - 1e-12 && ti < t)
        {
          t = ti;
          corner = i;
        }
      }
    }
    if (corner < 0)
    {
      break;
    }
    t = std::clamp(t, t0, 1.0);
    Eigen::Vector3d lambda = la + t * dl;
    lambda[corner] = 0;
    lambda = Clamped(lambda);
    const Face& face = Mesh.GetFace(f);
    const Index va = face[static_cast<std::size_t>((corner + 1) % 3)];
    const Index vb = face[static_cast<std::size_t>((corner + 2) % 3)];
    const Index e = Mesh.FindEdge(va, vb);
    const Index g = e == kInvalidIndex              ? kInvalidIndex
                    : Mesh.GetEdge(e).Faces[0] == f ? Mesh.GetEdge(e).Faces[1]
                                                    : Mesh.GetEdge(e).Faces[0];
    if (g == kInvalidIndex || g == f)
    {
      // Out through the boundary: the piece ends on it.
      out.Pieces.push_back({ f, lambda });
      out.End = PlaneCrossings::Boundary;
      return out;
    }
    const Face& next = Mesh.GetFace(g);
    PlaneLocation crossing{ g, Eigen::Vector3d::Zero() };
    for (int i = 0; i < 3; ++i)
    {
      const Index v = next[static_cast<std::size_t>(i)];
      crossing.Barycentric[i] = v == va   ? lambda[(corner + 1) % 3]
                                : v == vb ? lambda[(corner + 2) % 3]
                                          : 0.0;
      if (v != va && v != vb)
      {
        entered = i;
      }
    }
    out.Pieces.push_back(crossing);
    f = g;
    t0 = t;
  }
  out.End = PlaneCrossings::Lost;
  return out;
}

namespace
{

/// One direction of a line from `start` (a started walk) along its direction: the accepted
/// points after the start, why it stopped, and whether it closed on `seed`.
struct HalfLine
{
  std::vector<Eigen::Vector2d> Parameters;
  std::vector<PlaneLocation> Where;
  LineTermination Termination = kMaximumLength;
  bool Closed = false;
  double Length = 0; ///< on the surface
  Index Steps = 0;
  Index Rejected = 0;
};

HalfLine TraceHalf(const ConformalPlaneField& field, PlaneWalk walk, int family,
  double maximumLength, SelfProximity& proximity, double sign)
{
  HalfLine half;
  const double h0 = field.MeanEdgeLength();
  const Eigen::Vector2d seed = walk.Point, heading = walk.Direction;
  Eigen::Vector3d previous = field.ToSurface(walk.Where);
  double length = 0, planeLength = 0;
  // A bound on the work: 64 steps per mean edge of the longest line.
  const Index maximumSteps =
    static_cast<Index>(64 * (maximumLength / std::max(field.MeanSurfaceEdgeLength(), 1e-300))) +
    1000;
  const auto finish = [&]()
  {
    half.Steps = walk.Steps;
    half.Rejected = walk.Rejected;
    return half;
  };
  while (walk.Steps + walk.Rejected < 4 * maximumSteps)
  {
    const Eigen::Vector2d y = walk.Point;
    const PlaneStepStatus status = field.Advance(walk, family);
    if (status != PlaneStepStatus::Accepted)
    {
      if (status == PlaneStepStatus::Boundary && walk.Point != y)
      {
        half.Parameters.push_back(walk.Point);
        half.Where.push_back(walk.Where);
      }
      half.Termination = status == PlaneStepStatus::Boundary  ? kBoundary
                         : status == PlaneStepStatus::Invalid ? kInvalidField
                                                              : kIsotropic;
      return finish();
    }
    planeLength += (walk.Point - y).norm();
    // The distance from the seed to this step's chord: a step may be longer than the closing
    // distance.
    const Eigen::Vector2d chord = walk.Point - y;
    const double along =
      std::clamp((seed - y).dot(chord) / std::max(chord.squaredNorm(), 1e-300), 0.0, 1.0);
    const double toSeed = (y + along * chord - seed).norm();
    half.Parameters.push_back(walk.Point);
    half.Where.push_back(walk.Where);
    const Eigen::Vector3d point = field.ToSurface(walk.Where);
    length += (point - previous).norm();
    previous = point;
    half.Length = length;
    if (sign > 0 && planeLength > 4 * h0 && toSeed < 0.5 * h0 && walk.Direction.dot(heading) > 0.5)
    {
      // Closed: end exactly at the seed.
      half.Parameters.back() = seed;
      half.Where.pop_back();
      half.Where.push_back(field.Locate(seed, walk.Where.Face));
      half.Closed = true;
      half.Termination = kClosedLoop;
      return finish();
    }
    if (length > maximumLength)
    {
      half.Termination = kMaximumLength;
      return finish();
    }
    // Back near itself (a line winding around an umbilic never closes): within half an edge of
    // a part of itself more than four edges away along it.
    if (proximity.Near(walk.Point, sign * planeLength, 0.5 * h0, 4 * h0))
    {
      half.Termination = kSelfClose;
      return finish();
    }
    proximity.Add(walk.Point, sign * planeLength);
  }
  half.Termination = kMaximumLength;
  return finish();
}

} // namespace

std::vector<ParameterSpaceLine> TraceInParameterSpace(const TriangleMesh& mesh,
  const Eigen::Matrix2Xd& parameters, const PrincipalFieldView& field,
  const std::vector<UserSeed>& seeds, const ParameterSpaceTracingOptions& options)
{
  const Index n = mesh.NumVertices();
  if (parameters.cols() != n || field.Normals.cols() != n || field.Curvatures.cols() != n ||
      field.Directions1.cols() != n || field.Directions2.cols() != n ||
      static_cast<Index>(field.Valid.size()) != n)
  {
    throw InputError("parameter-space tracing: the parameters or the field do not have one "
                     "entry per vertex");
  }
  if (!parameters.allFinite())
  {
    throw InputError("parameter-space tracing: the parameters are not finite");
  }
  if (!(options.Tolerance > 0) || !(options.FitRadius >= 1) || !std::isfinite(options.FitRadius) ||
      !(options.IsotropyThreshold >= 0 && options.IsotropyThreshold < 1) ||
      !(options.MaximumLength >= 0) || !std::isfinite(options.MaximumLength))
  {
    throw InputError("parameter-space tracing: tolerance > 0, fit radius >= 1, isotropy "
                     "threshold in [0, 1), maximum length >= 0");
  }
  for (const UserSeed& seed : seeds)
  {
    if (seed.Family < 0 || seed.Family > 2 || !seed.Position.allFinite())
    {
      throw InputError("parameter-space tracing: a seed's family is 0, 1 or 2 and its position "
                       "finite");
    }
  }
  const ConformalPlaneField plane(mesh, parameters, field, options);
  const SurfaceLocator locator(mesh);
  const double maximumLength =
    options.MaximumLength > 0 ? options.MaximumLength : 10 * mesh.BoundingBox().diagonal().norm();
  // One line per (seed, family): family 1 first for a seed of both.
  std::vector<std::pair<std::size_t, int>> jobs;
  for (std::size_t i = 0; i < seeds.size(); ++i)
  {
    for (int family = 1; family <= 2; ++family)
    {
      if (seeds[i].Family == 0 || seeds[i].Family == family)
      {
        jobs.emplace_back(i, family);
      }
    }
  }
  // Located here, in order: a SurfaceLocator is one thread's (its scratch space is its own).
  std::vector<SurfacePoint> located;
  located.reserve(seeds.size());
  for (const UserSeed& seed : seeds)
  {
    located.push_back(locator.Locate(seed.Position));
  }
  std::vector<ParameterSpaceLine> lines(jobs.size());
  ParallelFor(
    static_cast<Index>(jobs.size()),
    [&](Index begin, Index end)
    {
      for (Index j = begin; j < end; ++j)
      {
        const auto [seedIndex, family] = jobs[static_cast<std::size_t>(j)];
        ParameterSpaceLine& line = lines[static_cast<std::size_t>(j)];
        line.Family = family;
        const SurfacePoint& on = located[seedIndex];
        if (on.Face == kInvalidIndex)
        {
          continue;
        }
        const Face& face = mesh.GetFace(on.Face);
        const Eigen::Vector2d seed = on.Barycentric[0] * parameters.col(face[0]) +
                                     on.Barycentric[1] * parameters.col(face[1]) +
                                     on.Barycentric[2] * parameters.col(face[2]);
        const PlaneLocation where = plane.Locate(seed, on.Face);
        PlaneWalk start;
        const PlaneStepStatus status =
          where.Face == kInvalidIndex ? PlaneStepStatus::Boundary
                                      : plane.Start(where, family, Eigen::Vector2d::UnitX(), start);
        if (status != PlaneStepStatus::Accepted)
        {
          line.StartTermination = line.EndTermination =
            status == PlaneStepStatus::Boundary  ? kBoundary
            : status == PlaneStepStatus::Invalid ? kInvalidField
                                                 : kIsotropic;
          line.Parameters.push_back(seed);
          line.Faces.push_back(on.Face);
          line.Points.push_back(on.Position);
          continue;
        }
        SelfProximity proximity(plane.MeanEdgeLength());
        proximity.Add(seed, 0);
        const HalfLine forward = TraceHalf(plane, start, family, maximumLength, proximity, 1);
        HalfLine backward;
        if (!forward.Closed && forward.Length < maximumLength)
        {
          PlaneWalk back = start;
          back.Direction = -start.Direction;
          backward = TraceHalf(plane, back, family, maximumLength - forward.Length, proximity, -1);
        }
        for (std::size_t i = backward.Parameters.size(); i-- > 0;)
        {
          line.Parameters.push_back(backward.Parameters[i]);
          line.Faces.push_back(backward.Where[i].Face);
          line.Points.push_back(plane.ToSurface(backward.Where[i]));
        }
        line.Parameters.push_back(seed);
        line.Faces.push_back(where.Face);
        line.Points.push_back(plane.ToSurface(where));
        const std::size_t forwardPoints = forward.Parameters.size() - (forward.Closed ? 1 : 0);
        for (std::size_t i = 0; i < forwardPoints; ++i)
        {
          line.Parameters.push_back(forward.Parameters[i]);
          line.Faces.push_back(forward.Where[i].Face);
          line.Points.push_back(plane.ToSurface(forward.Where[i]));
        }
        line.Closed = forward.Closed;
        line.StartTermination = forward.Closed ? kClosedLoop : backward.Termination;
        line.EndTermination = forward.Termination;
        line.NumSteps = forward.Steps + backward.Steps;
        line.NumRejectedSteps = forward.Rejected + backward.Rejected;
        for (std::size_t i = 1; i < line.Points.size(); ++i)
        {
          line.Length += (line.Points[i] - line.Points[i - 1]).norm();
        }
        if (line.Closed)
        {
          line.Length += (line.Points.front() - line.Points.back()).norm();
        }
      }
    },
    1);
  return lines;
}

} // namespace pqmesh
