#include "Curvature/IntegralInvariantCurvature.h"

#include "Curvature/JetFitCurvature.h"
#include "Mesh/VertexNormals.h"
#include "Support/Parallel.h"

#include <Eigen/Eigenvalues>
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>
#include <utility>

namespace pqmesh
{

namespace
{

constexpr double kPi = M_PI;

// Area, first and second moments of a planar region, in the plane's 2D coordinates.
struct PlaneMoments
{
  double Area = 0;
  Eigen::Vector2d First = Eigen::Vector2d::Zero();
  Eigen::Matrix2d Second = Eigen::Matrix2d::Zero();
};

// Signed moments of the triangle (0, a, b).
void AddFanTriangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, PlaneMoments& m)
{
  const double cross = a.x() * b.y() - a.y() * b.x();
  m.Area += cross / 2;
  m.First += cross / 6 * (a + b);
  m.Second +=
    cross / 24 *
    (2 * a * a.transpose() + 2 * b * b.transpose() + a * b.transpose() + b * a.transpose());
}

// Signed moments of the circular sector of radius rho from angle t0 over dt.
void AddSector(double rho, double t0, double dt, PlaneMoments& m)
{
  const double t1 = t0 + dt;
  const double r2 = rho * rho;
  m.Area += r2 * dt / 2;
  m.First +=
    r2 * rho / 3 * Eigen::Vector2d(std::sin(t1) - std::sin(t0), std::cos(t0) - std::cos(t1));
  const double s2 = (std::sin(2 * t1) - std::sin(2 * t0)) / 4;
  const double cs = (std::sin(t1) * std::sin(t1) - std::sin(t0) * std::sin(t0)) / 2;
  Eigen::Matrix2d second;
  second << dt / 2 + s2, cs, cs, dt / 2 - s2;
  m.Second += r2 * r2 / 4 * second;
}

double SignedAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

// Parameters t in (0, 1) where the segment q0 + t (q1 - q0) meets the sphere |x| = r, ascending.
int SphereCrossings(const Eigen::Vector3d& q0, const Eigen::Vector3d& q1, double r, double t[2])
{
  const Eigen::Vector3d d = q1 - q0;
  const double a = d.squaredNorm();
  const double b = 2 * q0.dot(d);
  const double c = q0.squaredNorm() - r * r;
  const double disc = b * b - 4 * a * c;
  if (!(a > 0) || !(disc > 0))
  {
    return 0;
  }
  // Numerically stable roots.
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  double roots[2] = { q / a, c / q };
  if (roots[0] > roots[1])
  {
    std::swap(roots[0], roots[1]);
  }
  int count = 0;
  for (double root : roots)
  {
    if (root > 0 && root < 1)
    {
      t[count++] = root;
    }
  }
  return count;
}

// Squared distance from the origin to the triangle (a, b, c) (Ericson, Real-Time Collision
// Detection, 5.1.5).
double SquaredDistanceToTriangle(
  const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = -a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return a.squaredNorm();
  }
  const Eigen::Vector3d bp = -b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return b.squaredNorm();
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    return (a + d1 / (d1 - d3) * ab).squaredNorm();
  }
  const Eigen::Vector3d cp = -c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return c.squaredNorm();
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    return (a + d2 / (d2 - d6) * ac).squaredNorm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    return (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b)).squaredNorm();
  }
  const double denominator = 1 / (va + vb + vc);
  return (a + ab * (vb * denominator) + ac * (vc * denominator)).squaredNorm();
}

double SquaredDistanceToSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d d = b - a;
  const double t = std::clamp(-a.dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * d).squaredNorm();
}

// Accumulates the cap's boundary integrals (arcs of small circles on the unit sphere, each run
// counter-clockwise around its circle's centre n, with the cap on its right).
struct CapBoundary
{
  double CurvatureTerm = 0;                           // sum of c * dphi
  double Turning = 0;                                 // sum of the forward turning angles
  Eigen::Vector3d Conormal = Eigen::Vector3d::Zero(); // sum of the integrals of nu ds
  Eigen::Matrix3d Mixed = Eigen::Matrix3d::Zero(); // sum of the integrals of (nu w^T + w nu^T) ds

  // The arc of the circle {w : w.n = c} (radius s = sqrt(1 - c^2)), w(phi) = c n + s u(phi),
  // u(phi) = cos(phi) eu + sin(phi) ev, from phi0 over dphi.
  void AddArc(const Eigen::Vector3d& n, const Eigen::Vector3d& eu, const Eigen::Vector3d& ev,
    double c, double s, double phi0, double dphi)
  {
    const double phi1 = phi0 + dphi;
    const Eigen::Vector3d u1 =
      (std::sin(phi1) - std::sin(phi0)) * eu - (std::cos(phi1) - std::cos(phi0)) * ev;
    const double s2 = (std::sin(2 * phi1) - std::sin(2 * phi0)) / 4;
    const double cs = (std::sin(phi1) * std::sin(phi1) - std::sin(phi0) * std::sin(phi0)) / 2;
    const Eigen::Matrix3d u2 = (dphi / 2 + s2) * eu * eu.transpose() +
                               cs * (eu * ev.transpose() + ev * eu.transpose()) +
                               (dphi / 2 - s2) * ev * ev.transpose();
    CurvatureTerm += c * dphi;
    // The cap's outward conormal points to the circle's centre: nu = s n - c u, ds = s dphi.
    Conormal += s * (s * n * dphi - c * u1);
    Mixed += s * (2 * s * c * n * n.transpose() * dphi +
                   (s * s - c * c) * (n * u1.transpose() + u1 * n.transpose()) - 2 * c * s * u2);
  }
};

struct PatchScratch
{
  std::vector<Index> Faces;
  std::vector<std::uint8_t> Visited;
  /// GrowPatch's state: the neighbours of the patch it rejected, the nearest boundary edge.
  std::vector<Index> Rejected, Retest;
  double BoundaryDistance2 = 0;
  /// The patch estimate's faces wholly inside a smaller radius (sized by the caller).
  std::vector<std::uint8_t> Inside;
  std::vector<Index> InsideFaces, NewlyInside;
};

// A face of the patch clipped against the ball: in its plane (foot point d n, in-plane basis
// (eu, ev) with eu x ev = n) the region face ∩ disk is the signed sum of the fan triangles
// (0, a, b) and sectors the boundary walk produces; the crossings of the circle are recorded in
// boundary order.
struct ClippedFace
{
  bool AllInside = false;
  double D = 0;
  double Rho = 0;
  Eigen::Vector3d Normal, Foot, Eu, Ev;
  int NumTriangles = 0;
  Eigen::Vector2d Triangles[9][2];
  int NumSectors = 0;
  double Sectors[9][2]; // start angle, signed angle
  struct Event
  {
    bool Exit; // inside -> outside
    Eigen::Vector2d Point;
    Eigen::Vector3d Point3;
    int Slot; // the face's edge
  };
  int NumEvents = 0;
  Event Events[6];

  Eigen::Vector3d Lift(const Eigen::Vector2d& s) const { return Foot + s.x() * Eu + s.y() * Ev; }
};

// Clips one face (corners relative to the ball centre), with the sectors of the fan if asked
// (the ball moments need them, the patch quadrature does not). Returns false when the crossings are
// inconsistent (a corner on the sphere up to rounding) or the face misses the ball.
bool ClipFace(const Eigen::Vector3d corners[3], bool incident, const Eigen::Vector3d& normal,
  double r, bool sectors, ClippedFace& clip)
{
  bool inside[3];
  for (int i = 0; i < 3; ++i)
  {
    inside[i] = corners[i].squaredNorm() < r * r;
  }
  clip.Normal = normal;
  clip.D = incident ? 0.0 : normal.dot(corners[0]);
  clip.AllInside = inside[0] && inside[1] && inside[2];
  clip.NumTriangles = clip.NumSectors = clip.NumEvents = 0;
  if (clip.AllInside)
  {
    return true;
  }
  const double rho2 = r * r - clip.D * clip.D;
  if (!(rho2 > 0))
  {
    return false;
  }
  clip.Rho = std::sqrt(rho2);
  clip.Foot = clip.D * normal;
  clip.Eu = (corners[1] - corners[0]).normalized();
  clip.Ev = normal.cross(clip.Eu);
  auto planar = [&clip](const Eigen::Vector3d& x)
  { return Eigen::Vector2d((x - clip.Foot).dot(clip.Eu), (x - clip.Foot).dot(clip.Ev)); };
  for (int i = 0; i < 3; ++i)
  {
    const Eigen::Vector3d& q0 = corners[i];
    const Eigen::Vector3d& q1 = corners[(i + 1) % 3];
    double t[2];
    const int count = SphereCrossings(q0, q1, r, t);
    if ((count % 2 == 1) != (inside[i] != inside[(i + 1) % 3]))
    {
      return false;
    }
    double bounds[4] = { 0, 0, 0, 1 };
    int numBounds = 1;
    for (int k = 0; k < count; ++k)
    {
      bounds[numBounds++] = t[k];
    }
    bounds[numBounds++] = 1;
    bool state = inside[i];
    for (int k = 0; k + 1 < numBounds; ++k)
    {
      const Eigen::Vector3d a3 = q0 + bounds[k] * (q1 - q0);
      const Eigen::Vector2d a = planar(a3);
      const Eigen::Vector2d b = planar(q0 + bounds[k + 1] * (q1 - q0));
      if (k > 0)
      {
        clip.Events[clip.NumEvents++] = { state, a, a3, i };
        state = !state;
      }
      if (state)
      {
        clip.Triangles[clip.NumTriangles][0] = a;
        clip.Triangles[clip.NumTriangles++][1] = b;
      }
      else if (sectors)
      {
        clip.Sectors[clip.NumSectors][0] = std::atan2(a.y(), a.x());
        clip.Sectors[clip.NumSectors++][1] = SignedAngle(a, b);
      }
    }
  }
  return clip.NumEvents % 2 == 0;
}

// Adds the face's share of the ball moments (the d-weighted patch integrals of the divergence
// theorem) and its arcs of the cap's boundary.
void AddBallFace(const Eigen::Vector3d corners[3], const ClippedFace& clip,
  const TriangleMesh& mesh, Index f, double r, BallMoments& moments, CapBoundary& cap, bool& closed)
{
  const double d = clip.D;
  if (clip.AllInside)
  {
    if (d != 0)
    {
      const double area = 0.5 * (corners[1] - corners[0]).cross(corners[2] - corners[0]).norm();
      const Eigen::Vector3d sum = corners[0] + corners[1] + corners[2];
      Eigen::Matrix3d second = sum * sum.transpose();
      for (int i = 0; i < 3; ++i)
      {
        second += corners[i] * corners[i].transpose();
      }
      moments.Volume += d / 3 * area;
      moments.First += d / 4 * area / 3 * sum;
      moments.Second += d / 5 * area / 12 * second;
    }
    return;
  }
  if (d != 0)
  {
    PlaneMoments region;
    for (int k = 0; k < clip.NumTriangles; ++k)
    {
      AddFanTriangle(clip.Triangles[k][0], clip.Triangles[k][1], region);
    }
    for (int k = 0; k < clip.NumSectors; ++k)
    {
      AddSector(clip.Rho, clip.Sectors[k][0], clip.Sectors[k][1], region);
    }
    Eigen::Matrix<double, 3, 2> E;
    E << clip.Eu, clip.Ev;
    const Eigen::Vector3d inPlane = E * region.First;
    const Eigen::Vector3d first = region.Area * clip.Foot + inPlane;
    const Eigen::Matrix3d second =
      region.Area * clip.Foot * clip.Foot.transpose() + clip.Foot * inPlane.transpose() +
      inPlane * clip.Foot.transpose() + E * region.Second * E.transpose();
    moments.Volume += d / 3 * region.Area;
    moments.First += d / 4 * first;
    moments.Second += d / 5 * second;
  }

  // The arcs of the region's boundary on the circle: from each exit to the next entry.
  const double c = d / r;
  const double s = clip.Rho / r;
  if (clip.NumEvents == 0)
  {
    // No crossing: the whole circle bounds the region if the disk lies inside the triangle.
    bool disk = true;
    for (int i = 0; i < 3 && disk; ++i)
    {
      const Eigen::Vector3d p0 = corners[i] - clip.Foot;
      const Eigen::Vector3d e = corners[(i + 1) % 3] - corners[i];
      // Distance of the centre from the edge's line, positive inside (counter-clockwise face).
      disk = e.cross(-p0).dot(clip.Normal) / e.norm() >= clip.Rho;
    }
    if (disk)
    {
      cap.AddArc(clip.Normal, clip.Eu, clip.Ev, c, s, 0.0, 2 * kPi);
    }
    return;
  }
  for (int k = 0; k < clip.NumEvents; ++k)
  {
    const ClippedFace::Event& exit = clip.Events[k];
    const ClippedFace::Event& entry = clip.Events[(k + 1) % clip.NumEvents];
    if (!exit.Exit || entry.Exit)
    {
      continue;
    }
    const double phi0 = std::atan2(exit.Point.y(), exit.Point.x());
    double dphi = std::atan2(entry.Point.y(), entry.Point.x()) - phi0;
    while (dphi <= 0)
    {
      dphi += 2 * kPi;
    }
    cap.AddArc(clip.Normal, clip.Eu, clip.Ev, c, s, phi0, dphi);
    // Where the arc ends, the cap's boundary turns into the neighbouring face's circle.
    const Index neighbor = mesh.FaceNeighbor(f, entry.Slot);
    if (neighbor == kInvalidIndex)
    {
      closed = false;
      return;
    }
    const Eigen::Vector3d w = entry.Point3.normalized();
    const Eigen::Vector3d incoming = clip.Normal.cross(w).normalized();
    const Eigen::Vector3d outgoing = mesh.FaceNormal(neighbor).cross(w).normalized();
    cap.Turning += std::atan2(incoming.cross(outgoing).dot(w), incoming.dot(outgoing));
  }
}

// Whether a corner of the patch lies on the sphere up to rounding, where crossings are ill-defined.
bool CornerOnSphere(const TriangleMesh& mesh, Index v, double r, const PatchScratch& scratch)
{
  const Eigen::Vector3d p = mesh.Point(v);
  for (Index f : scratch.Faces)
  {
    for (Index w : mesh.GetFace(f))
    {
      if (std::abs((mesh.Point(w) - p).norm() - r) <= 1e-9 * r)
      {
        return true;
      }
    }
  }
  return false;
}

BallMoments ComputeBallMomentsAt(
  const TriangleMesh& mesh, Index v, double r, PatchScratch& scratch);

// Nudges r when a corner lies on the sphere, then computes the moments.
BallMoments ComputeBallMomentsWith(
  const TriangleMesh& mesh, Index v, double r, PatchScratch& scratch)
{
  BallMoments moments = ComputeBallMomentsAt(mesh, v, r, scratch);
  for (int attempt = 0; attempt < 4 && moments.Closed && CornerOnSphere(mesh, v, r, scratch);
       ++attempt)
  {
    r *= 1 + 1e-6;
    moments = ComputeBallMomentsAt(mesh, v, r, scratch);
  }
  return moments;
}

// Grows scratch.Faces to the patch of radius r: the faces meeting the ball, connected to the
// vertex through faces meeting it. A patch of a smaller radius that scratch still holds (its
// faces marked in Visited) is the start: its faces are in the larger patch too, and only the
// neighbours it rejected are tested again. Returns whether the ball stays clear of the boundary.
bool GrowPatch(const TriangleMesh& mesh, Index v, double r, PatchScratch& scratch)
{
  const Eigen::Vector3d p = mesh.Point(v);
  auto meets = [&mesh, &p, r](Index g)
  {
    const Face& u = mesh.GetFace(g);
    const Eigen::Vector3d a = mesh.Point(u[0]) - p, b = mesh.Point(u[1]) - p,
                          c = mesh.Point(u[2]) - p;
    // Most faces have a corner inside: the exact distance only for the others.
    return a.squaredNorm() < r * r || b.squaredNorm() < r * r || c.squaredNorm() < r * r ||
           SquaredDistanceToTriangle(a, b, c) < r * r;
  };
  // A neighbour not in the patch joins it if it meets the ball, else waits for a larger one.
  auto consider = [&scratch, &meets](Index g)
  {
    if (scratch.Visited[g])
    {
      return;
    }
    if (meets(g))
    {
      scratch.Visited[g] = 1;
      scratch.Faces.push_back(g);
    }
    else
    {
      scratch.Rejected.push_back(g);
    }
  };
  std::size_t head = scratch.Faces.size();
  if (head == 0)
  {
    scratch.Rejected.clear();
    for (Index f : mesh.VertexFaces(v))
    {
      scratch.Faces.push_back(f);
      scratch.Visited[f] = 1;
    }
    scratch.BoundaryDistance2 =
      mesh.IsBoundaryVertex(v) ? 0.0 : std::numeric_limits<double>::infinity();
  }
  else
  {
    std::vector<Index>& rejected = scratch.Retest;
    rejected.swap(scratch.Rejected);
    scratch.Rejected.clear();
    std::sort(rejected.begin(), rejected.end());
    rejected.erase(std::unique(rejected.begin(), rejected.end()), rejected.end());
    for (Index g : rejected)
    {
      consider(g);
    }
  }
  for (; head < scratch.Faces.size(); ++head)
  {
    const Index f = scratch.Faces[head];
    const Face& t = mesh.GetFace(f);
    for (int i = 0; i < 3; ++i)
    {
      const Index g = mesh.FaceNeighbor(f, i);
      if (g == kInvalidIndex)
      {
        scratch.BoundaryDistance2 = std::min(scratch.BoundaryDistance2,
          SquaredDistanceToSegment(mesh.Point(t[i]) - p, mesh.Point(t[(i + 1) % 3]) - p));
        continue;
      }
      consider(g);
    }
  }
  return !(scratch.BoundaryDistance2 < r * r);
}

// Clears the marks of the patch scratch holds (its faces stay listed).
void ReleasePatch(PatchScratch& scratch)
{
  for (Index f : scratch.Faces)
  {
    scratch.Visited[f] = 0;
  }
}

// Collects the patch of radius r into scratch.Faces; returns whether the ball stays clear of
// the boundary.
bool CollectPatch(const TriangleMesh& mesh, Index v, double r, PatchScratch& scratch)
{
  scratch.Faces.clear();
  const bool closed = GrowPatch(mesh, v, r, scratch);
  ReleasePatch(scratch);
  return closed;
}

BallMoments ComputeBallMomentsAt(const TriangleMesh& mesh, Index v, double r, PatchScratch& scratch)
{
  BallMoments moments;
  const Eigen::Vector3d p = mesh.Point(v);
  bool closed = CollectPatch(mesh, v, r, scratch);
  moments.NumFaces = static_cast<Index>(scratch.Faces.size());
  CapBoundary cap;
  ClippedFace clip;
  for (std::size_t i = 0; i < scratch.Faces.size() && closed; ++i)
  {
    const Index f = scratch.Faces[i];
    const Face& t = mesh.GetFace(f);
    const Eigen::Vector3d corners[3] = { mesh.Point(t[0]) - p, mesh.Point(t[1]) - p,
      mesh.Point(t[2]) - p };
    const bool incident = t[0] == v || t[1] == v || t[2] == v;
    if (!ClipFace(corners, incident, mesh.FaceNormal(f), r, true, clip))
    {
      closed = false;
      break;
    }
    AddBallFace(corners, clip, mesh, f, r, moments, cap, closed);
  }
  moments.Closed = closed;
  if (!closed)
  {
    return moments;
  }
  // The cap (on the unit sphere): area by Gauss–Bonnet, moments from its boundary (Stokes).
  const double area = 2 * kPi + cap.CurvatureTerm + cap.Turning;
  const Eigen::Vector3d first = -0.5 * cap.Conormal;
  const Eigen::Matrix3d second = area / 3 * Eigen::Matrix3d::Identity() - cap.Mixed / 6;
  const double r3 = r * r * r;
  moments.Volume += r3 / 3 * area;
  moments.First += r3 * r / 4 * first;
  moments.Second += r3 * r * r / 5 * second;
  return moments;
}

// Gauss–Legendre nodes and weights on [-1, 1].
constexpr double kGauss3[3][2] = { { -0.7745966692414834, 0.5555555555555556 },
  { 0.0, 0.8888888888888888 }, { 0.7745966692414834, 0.5555555555555556 } };

// The quadrature points of the patch in a frame (t1, t2, n) at the vertex, in units of r, with
// their (signed) weights: what an area-weighted least-squares polynomial h = q(u, v) over the
// patch needs.
struct PatchQuadrature
{
  Eigen::Vector3d T1, T2, N;
  double Scale = 1;
  std::vector<double> U, V, H, W;

  void Clear()
  {
    U.clear();
    V.clear();
    H.clear();
    W.clear();
  }

  /// Frame coordinates (u, v, h) / r of a point relative to the vertex.
  Eigen::Vector3d Local(const Eigen::Vector3d& x) const
  {
    return Scale * Eigen::Vector3d(x.dot(T1), x.dot(T2), x.dot(N));
  }

  void Add(const Eigen::Vector3d& local, double weight)
  {
    U.push_back(local.x());
    V.push_back(local.y());
    H.push_back(local.z());
    W.push_back(weight);
  }

  // Dunavant's 12-point rule, exact to degree 6, over the triangle of local corners (a, b, c)
  // and signed area `area`.
  void AddTriangle(
    const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double area)
  {
    static const double kSymmetric[2][2] = { { 0.249286745170910, 0.116786275726379 },
      { 0.063089014491502, 0.050844906370207 } };
    for (const auto& rule : kSymmetric)
    {
      const double x = rule[0], y = 1 - 2 * rule[0];
      Add(x * a + x * b + y * c, rule[1] * area);
      Add(x * a + y * b + x * c, rule[1] * area);
      Add(y * a + x * b + x * c, rule[1] * area);
    }
    const double x = 0.053145049844817, y = 0.310352451033784, z = 1 - x - y;
    const double w = 0.082851075618374 * area;
    Add(x * a + y * b + z * c, w);
    Add(x * a + z * b + y * c, w);
    Add(y * a + x * b + z * c, w);
    Add(y * a + z * b + x * c, w);
    Add(z * a + x * b + y * c, w);
    Add(z * a + y * b + x * c, w);
  }

  // Dunavant's 6-point rule, exact to degree 4, for faces and clipped pieces of faces: they are
  // small against the ball, and against the 12-point rule it changes the curvatures by less
  // than 5e-4 relative (measured on the test surfaces at r = 3h), far below the discretisation
  // error, with half the points.
  void AddSmallTriangle(
    const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double area)
  {
    static const double kSymmetric[2][2] = { { 0.445948490915965, 0.223381589678011 },
      { 0.091576213509771, 0.109951743655322 } };
    for (const auto& rule : kSymmetric)
    {
      const double x = rule[0], y = 1 - 2 * rule[0];
      Add(x * a + x * b + y * c, rule[1] * area);
      Add(x * a + y * b + x * c, rule[1] * area);
      Add(y * a + x * b + x * c, rule[1] * area);
    }
  }
  // The sector of radius rho (model units) around the local `centre` in the plane of the local
  // unit vectors (eu, ev), from angle t0 over dt > 0: Gauss–Legendre, 6 points in angle per
  // piece of at most pi/8 (the integrand is a trigonometric polynomial of degree 6), 4 in radius
  // (exact: degree 7 in s).
  void AddSector(const Eigen::Vector3d& centre, const Eigen::Vector3d& eu,
    const Eigen::Vector3d& ev, double rho, double t0, double dt)
  {
    static const double kAngle[6][2] = { { -0.9324695142031521, 0.1713244923791704 },
      { -0.6612093864662645, 0.3607615730481386 }, { -0.2386191860831969, 0.4679139345726910 },
      { 0.2386191860831969, 0.4679139345726910 }, { 0.6612093864662645, 0.3607615730481386 },
      { 0.9324695142031521, 0.1713244923791704 } };
    static const double kRadius[4][2] = { { -0.8611363115940526, 0.3478548451374538 },
      { -0.3399810435848563, 0.6521451548625461 }, { 0.3399810435848563, 0.6521451548625461 },
      { 0.8611363115940526, 0.3478548451374538 } };
    const int pieces = std::max(1, static_cast<int>(std::ceil(dt / (kPi / 8))));
    const double step = dt / pieces;
    for (int piece = 0; piece < pieces; ++piece)
    {
      for (const auto& angle : kAngle)
      {
        const double theta = t0 + step * (piece + 0.5 * (angle[0] + 1));
        const Eigen::Vector3d direction = std::cos(theta) * eu + std::sin(theta) * ev;
        for (const auto& radius : kRadius)
        {
          const double s = 0.5 * rho * (radius[0] + 1);
          Add(centre + (s * Scale) * direction, 0.5 * step * angle[1] * 0.5 * rho * radius[1] * s);
        }
      }
    }
  }

  // The circular segment between the arc of radius rho running counter-clockwise from the
  // crossing `a` to the crossing `b` (plane coordinates along (eu, ev) from the circle's centre,
  // less than pi apart) and its chord, in polar coordinates about the arc's middle direction m:
  // along the ray at angle t from m the region runs from the chord, at distance delta / cos t,
  // to the arc. Gauss–Legendre, 3 points in angle per piece of at most pi/8, and the midpoint
  // along the ray: the segment is thin (a chord of about an edge length, a sagitta of a few
  // percent of it) and of small area: with AddSmallTriangle, the curvatures differ by less than
  // 5e-4 relative from 12-point rules everywhere (measured). The ray directions come from the
  // chord's geometry and rotations, with two sincos per segment (this runs for every face the
  // sphere cuts).
  void AddSegment(const Eigen::Vector3d& centre, const Eigen::Vector3d& eu,
    const Eigen::Vector3d& ev, double rho, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
  {
    const Eigen::Vector2d mid = a + b;
    const double delta = 0.5 * mid.norm();
    const double halfChord = 0.5 * (b - a).norm();
    const double alpha = std::atan2(halfChord, delta); // half the arc's angle
    const Eigen::Vector2d m = mid / (2 * delta);
    const Eigen::Vector3d along = m.x() * eu + m.y() * ev;  // t = 0
    const Eigen::Vector3d across = m.x() * ev - m.y() * eu; // t = pi / 2
    const int pieces = std::max(1, static_cast<int>(std::ceil(2 * alpha / (kPi / 8))));
    const double half = alpha / pieces; // half a piece's angle
    const double sinHalf = std::sin(half), cosHalf = std::cos(half);
    const double sinNode = std::sin(half * kGauss3[2][0]), cosNode = std::cos(half * kGauss3[2][0]);
    const double cosStep = cosHalf * cosHalf - sinHalf * sinHalf; // rotation by 2 half
    const double sinStep = 2 * sinHalf * cosHalf;
    // The first piece's middle, at t = half - alpha (cos alpha = delta / rho).
    double c = (delta * cosHalf + halfChord * sinHalf) / rho;
    double sn = (delta * sinHalf - halfChord * cosHalf) / rho;
    for (int piece = 0; piece < pieces; ++piece)
    {
      // The piece's Gauss nodes: its middle rotated by -+ the outer node's angle.
      const double cosines[3] = { c * cosNode + sn * sinNode, c, c * cosNode - sn * sinNode };
      const double sines[3] = { sn * cosNode - c * sinNode, sn, sn * cosNode + c * sinNode };
      for (int k = 0; k < 3; ++k)
      {
        const double chord = delta / cosines[k];
        const Eigen::Vector3d direction = cosines[k] * along + sines[k] * across;
        const double radial = 0.5 * (rho - chord);
        const double s = chord + radial; // the midpoint, weight 2 radial
        Add(centre + (s * Scale) * direction, 2 * half * kGauss3[k][1] * radial * s);
      }
      const double next = c * cosStep - sn * sinStep;
      sn = sn * cosStep + c * sinStep;
      c = next;
    }
  }
};

// Adds the quadrature of face ∩ ball: the polygon of its inside corners and circle crossings
// (triangulated), plus a circular segment on each chord from an exit to the next entry.
void AddPatchFace(
  const Eigen::Vector3d corners[3], const ClippedFace& clip, PatchQuadrature& quadrature)
{
  if (clip.AllInside)
  {
    quadrature.AddSmallTriangle(quadrature.Local(corners[0]), quadrature.Local(corners[1]),
      quadrature.Local(corners[2]),
      0.5 * (corners[1] - corners[0]).cross(corners[2] - corners[0]).norm());
    return;
  }
  const double r2 = clip.D * clip.D + clip.Rho * clip.Rho;
  auto signedArea = [&clip](
                      const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
  { return 0.5 * (b - a).cross(c - a).dot(clip.Normal); };
  const Eigen::Vector3d foot = quadrature.Local(clip.Foot);
  const Eigen::Vector3d eu = quadrature.Local(clip.Eu) / quadrature.Scale;
  const Eigen::Vector3d ev = quadrature.Local(clip.Ev) / quadrature.Scale;
  if (clip.NumEvents == 0)
  {
    // No crossing: the disk is inside the face (all corners outside and the region nonempty).
    bool disk = true;
    for (int i = 0; i < 3 && disk; ++i)
    {
      const Eigen::Vector3d e = corners[(i + 1) % 3] - corners[i];
      disk = e.cross(clip.Foot - corners[i]).dot(clip.Normal) / e.norm() >= clip.Rho;
    }
    if (disk)
    {
      quadrature.AddSector(foot, eu, ev, clip.Rho, 0.0, 2 * kPi);
    }
    return;
  }
  // The polygon: inside corners and crossings in boundary order.
  Eigen::Vector3d polygon[6];
  int size = 0;
  int event = 0;
  for (int i = 0; i < 3; ++i)
  {
    if (corners[i].squaredNorm() < r2)
    {
      polygon[size++] = corners[i];
    }
    while (event < clip.NumEvents && clip.Events[event].Slot == i)
    {
      polygon[size++] = clip.Events[event++].Point3;
    }
  }
  // The 6-point rule is not exact for the fit's integrands, so the estimate depends a little on
  // how the polygon is cut into triangles: the cut must not depend on the face's corner order
  // (reversed or permuted meshes), nor on the frame (rotated meshes). A fan from the corner
  // nearest the ball's centre is both (ties, non-generic, by coordinates); a polygon of crossings
  // only, whose corners are all on the sphere, gets a fan from its centroid.
  int start = -1;
  for (int k = 0; k < size; ++k)
  {
    if (!(polygon[k].squaredNorm() < r2))
    {
      continue;
    }
    if (start < 0)
    {
      start = k;
      continue;
    }
    const Eigen::Vector3d& a = polygon[k];
    const Eigen::Vector3d& b = polygon[start];
    if (std::make_tuple(a.squaredNorm(), a.x(), a.y(), a.z()) <
        std::make_tuple(b.squaredNorm(), b.x(), b.y(), b.z()))
    {
      start = k;
    }
  }
  if (start >= 0)
  {
    const Eigen::Vector3d& apex = polygon[start];
    const Eigen::Vector3d first = quadrature.Local(apex);
    for (int k = 1; k + 1 < size; ++k)
    {
      const Eigen::Vector3d& b = polygon[(start + k) % size];
      const Eigen::Vector3d& c = polygon[(start + k + 1) % size];
      quadrature.AddSmallTriangle(
        first, quadrature.Local(b), quadrature.Local(c), signedArea(apex, b, c));
    }
  }
  else if (size >= 3)
  {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < size; ++k)
    {
      centroid += polygon[k];
    }
    centroid /= size;
    const Eigen::Vector3d apex = quadrature.Local(centroid);
    for (int k = 0; k < size; ++k)
    {
      const Eigen::Vector3d& b = polygon[k];
      const Eigen::Vector3d& c = polygon[(k + 1) % size];
      quadrature.AddSmallTriangle(
        apex, quadrature.Local(b), quadrature.Local(c), signedArea(centroid, b, c));
    }
  }
  for (int k = 0; k < clip.NumEvents; ++k)
  {
    const ClippedFace::Event& exit = clip.Events[k];
    const ClippedFace::Event& entry = clip.Events[(k + 1) % clip.NumEvents];
    if (!exit.Exit || entry.Exit)
    {
      continue;
    }
    // The arc runs counter-clockwise from the exit to the entry; under 0.9 pi (the chord's
    // distance from the centre above rho cos(0.45 pi)) it is a thin segment.
    const Eigen::Vector2d& a = exit.Point;
    const Eigen::Vector2d& b = entry.Point;
    const bool lessThanPi = a.x() * b.y() - a.y() * b.x() > 0;
    if (lessThanPi && 0.5 * (a + b).norm() > std::cos(0.45 * kPi) * clip.Rho)
    {
      quadrature.AddSegment(foot, eu, ev, clip.Rho, a, b);
    }
    else
    {
      const double phi0 = std::atan2(a.y(), a.x());
      double dphi = std::atan2(b.y(), b.x()) - phi0;
      while (dphi <= 0)
      {
        dphi += 2 * kPi;
      }
      // A segment near or past a half disk: sector minus the triangle (centre, exit, entry).
      quadrature.AddSector(foot, eu, ev, clip.Rho, phi0, dphi);
      quadrature.AddTriangle(foot, quadrature.Local(exit.Point3), quadrature.Local(entry.Point3),
        -signedArea(clip.Foot, exit.Point3, entry.Point3));
    }
  }
}

// A patch fit: the derivatives at the vertex of the graph h(u, v) over the frame (T1, T2, N) of
// the vertex normal, and the standard deviations noise gives the second derivatives.
struct PatchFit
{
  double Hu = 0, Hv = 0, Huu = 0, Huv = 0, Hvv = 0;
  Eigen::Vector3d Deviation = Eigen::Vector3d::Zero(); // of (Huu, Huv, Hvv)
  /// The same derivatives from the fit of the frame's degree (FrameDegree; equal to the above
  /// when it is the patch's degree).
  double FrameHu = 0, FrameHv = 0, FrameHuu = 0, FrameHuv = 0, FrameHvv = 0;
};

// Runtime dispatch of the moment sums to AVX2 where the CPU has it (Debian builds for baseline
// x86-64). Both paths run the same lane-wise arithmetic on GCC vector types of four doubles (split
// into SSE2 halves without AVX2, and never contracted to FMA under -std=c++17), so results are
// bit-identical on every CPU.
#if defined(__GNUC__) && defined(__x86_64__)
#define PQMESH_MOMENTS_DISPATCH 1
#define PQMESH_TARGET_AVX2 __attribute__((target("avx2")))
#define PQMESH_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define PQMESH_MOMENTS_DISPATCH 0
#define PQMESH_ALWAYS_INLINE inline
#endif

bool CpuHasAvx2()
{
#if PQMESH_MOMENTS_DISPATCH
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

// The moment sums of one block of at most kBlock quadrature points, the L1-resident working set
// of PatchMoments::Add: powers w u^i and v^j, then the moments row by row, register-blocked (per
// packet of four points: one load of w u^I, one of each v^j, shared by the height moments; the
// accumulators of a row stay in registers), rather than a pass per moment.
template<int D>
struct MomentBlock
{
  static constexpr int kPowers = 2 * D + 1;
  static constexpr int kBlock = 128;
  using Lanes = double __attribute__((vector_size(4 * sizeof(double))));

  alignas(32) double WeightedU[kPowers][kBlock]; // w u^i
  alignas(32) double PowersV[kPowers][kBlock];   // v^j
  alignas(32) double U[kBlock], H[kBlock];
  int Padded = 0; // the points, padded with zero weights to whole packets

  // The block's sums, in a fixed order of addition.
  double Plane[kPowers][kPowers];
  double Height[D + 1][kPowers];
  double Squares;

  /// Sums the block with AVX2 if the CPU has it (same results either way).
  void Sum()
  {
#if PQMESH_MOMENTS_DISPATCH
    if (CpuHasAvx2())
    {
      SumAvx2();
      return;
    }
#endif
    SumBody();
  }

private:
#if PQMESH_MOMENTS_DISPATCH
  PQMESH_TARGET_AVX2 void SumAvx2()
  {
    SumBody();
  }
#endif

  // (Vectors pass by reference: by value their ABI would differ between the two targets.)
  static PQMESH_ALWAYS_INLINE void Load(const double* x, Lanes& l)
  {
    std::memcpy(&l, x, sizeof(Lanes));
  }
  static PQMESH_ALWAYS_INLINE void Store(double* x, const Lanes& l)
  {
    std::memcpy(x, &l, sizeof(Lanes));
  }
  static PQMESH_ALWAYS_INLINE double Total(const Lanes& l)
  {
    return (l[0] + l[1]) + (l[2] + l[3]);
  }

  PQMESH_ALWAYS_INLINE void SumBody()
  {
    Lanes squares = {};
    for (int k = 0; k < Padded; k += 4)
    {
      Lanes h, u, v, wu;
      Load(H + k, h);
      Load(U + k, u);
      Load(PowersV[1] + k, v);
      Load(WeightedU[0] + k, wu);
      squares += wu * h * h;
      Lanes vj = v;
      const Lanes ones = { 1, 1, 1, 1 };
      Store(PowersV[0] + k, ones);
      for (int i = 1; i < kPowers; ++i)
      {
        wu *= u;
        Store(WeightedU[i] + k, wu);
        if (i > 1)
        {
          vj *= v;
          Store(PowersV[i] + k, vj);
        }
      }
    }
    Squares = Total(squares);
    SumRows(std::make_integer_sequence<int, kPowers>());
  }

  template<int I>
  PQMESH_ALWAYS_INLINE void SumRow()
  {
    constexpr int kPlane = kPowers - I;             // j < kPlane
    constexpr int kHeight = I <= D ? D - I + 1 : 0; // j < kHeight
    Lanes plane[kPlane] = {}, height[kHeight > 0 ? kHeight : 1] = {};
    for (int k = 0; k < Padded; k += 4)
    {
      Lanes u, h;
      Load(WeightedU[I] + k, u);
      Load(H + k, h);
      const Lanes uh = u * h;
      for (int j = 0; j < kPlane; ++j)
      {
        Lanes v;
        Load(PowersV[j] + k, v);
        plane[j] += u * v;
        if (j < kHeight)
        {
          height[j] += uh * v;
        }
      }
    }
    for (int j = 0; j < kPlane; ++j)
    {
      Plane[I][j] = Total(plane[j]);
    }
    if constexpr (I <= D)
    {
      for (int j = 0; j < kHeight; ++j)
      {
        Height[I][j] = Total(height[j]);
      }
    }
  }

  template<int... I>
  PQMESH_ALWAYS_INLINE void SumRows(std::integer_sequence<int, I...>)
  {
    (SumRow<I>(), ...);
  }
};

// The moments of a patch's quadrature points that the least-squares polynomial of degree D
// needs: its normal equations have Hankel structure, their entries are the moments
// sum w u^i v^j (i + j <= 2D) and sum w h u^i v^j (i + j <= D). Accumulated over blocks of
// points that stay in the L1 cache (MomentBlock; no allocation); moments of points in other
// units follow by scaling (Scaled), so that the faces wholly inside a radius are summed once for
// all the larger radii of the multi-scale estimate. (Eigen's matrix product over the blocks,
// which fills the unused entries too, measured twice as slow.)
template<int D>
struct PatchMoments
{
  static constexpr int kPowers = 2 * D + 1;
  Eigen::Matrix<double, kPowers, kPowers> Plane = Eigen::Matrix<double, kPowers, kPowers>::Zero();
  Eigen::Matrix<double, D + 1, kPowers> Height = Eigen::Matrix<double, D + 1, kPowers>::Zero();
  double Squares = 0; // sum w h^2

  void Add(const PatchQuadrature& quadrature)
  {
    using Block = MomentBlock<D>;
    Block block;
    const int count = static_cast<int>(quadrature.W.size());
    for (int start = 0; start < count; start += Block::kBlock)
    {
      const int m = std::min(Block::kBlock, count - start);
      std::copy_n(quadrature.W.data() + start, m, block.WeightedU[0]);
      std::copy_n(quadrature.V.data() + start, m, block.PowersV[1]);
      std::copy_n(quadrature.U.data() + start, m, block.U);
      std::copy_n(quadrature.H.data() + start, m, block.H);
      block.Padded = (m + 3) / 4 * 4;
      for (int k = m; k < block.Padded; ++k)
      {
        block.WeightedU[0][k] = block.PowersV[1][k] = block.U[k] = block.H[k] = 0;
      }
      block.Sum();
      for (int i = 0; i < kPowers; ++i)
      {
        for (int j = 0; i + j < kPowers; ++j)
        {
          Plane(i, j) += block.Plane[i][j];
          if (i <= D && i + j <= D)
          {
            Height(i, j) += block.Height[i][j];
          }
        }
      }
      Squares += block.Squares;
    }
  }

  /// The moments of the same points with all three coordinates multiplied by `factor`.
  PatchMoments Scaled(double factor) const
  {
    double powers[kPowers + 1];
    powers[0] = 1;
    for (int k = 1; k <= kPowers; ++k)
    {
      powers[k] = powers[k - 1] * factor;
    }
    PatchMoments scaled;
    for (int i = 0; i < kPowers; ++i)
    {
      for (int j = 0; i + j < kPowers; ++j)
      {
        scaled.Plane(i, j) = Plane(i, j) * powers[i + j];
        if (i <= D && i + j <= D)
        {
          scaled.Height(i, j) = Height(i, j) * powers[i + j + 1];
        }
      }
    }
    scaled.Squares = Squares * powers[2];
    return scaled;
  }
};

// The least-squares polynomial of degree D from the patch's moments (sizes fixed at compile
// time: the normal equations stay on the stack).
template<int D>
bool SolvePatchFit(const PatchMoments<D>& moments, double r, double vertexArea, bool deviations,
  int frameDegree, PatchFit& fit)
{
  constexpr int kTerms = (D + 1) * (D + 2) / 2;
  // The monomials u^i v^j by degree, as exponents (i, j).
  static const int kExponents[15][2] = { { 0, 0 }, { 1, 0 }, { 0, 1 }, { 2, 0 }, { 1, 1 }, { 0, 2 },
    { 3, 0 }, { 2, 1 }, { 1, 2 }, { 0, 3 }, { 4, 0 }, { 3, 1 }, { 2, 2 }, { 1, 3 }, { 0, 4 } };
  Eigen::Matrix<double, kTerms, kTerms> gram;
  Eigen::Matrix<double, kTerms, 1> rhs;
  for (int a = 0; a < kTerms; ++a)
  {
    for (int b = 0; b < kTerms; ++b)
    {
      gram(a, b) =
        moments.Plane(kExponents[a][0] + kExponents[b][0], kExponents[a][1] + kExponents[b][1]);
    }
    rhs(a) = moments.Height(kExponents[a][0], kExponents[a][1]);
  }
  // Too few points or points on a curve (a sliver patch): the fit is not determined. The
  // pivots of the diagonally pivoted factorization show it (their spread bounds the matrix's
  // conditioning from below) at no extra cost.
  const Eigen::LDLT<Eigen::Matrix<double, kTerms, kTerms>> factorization(gram);
  const Eigen::Matrix<double, kTerms, 1> pivots = factorization.vectorD().cwiseAbs();
  if (factorization.info() != Eigen::Success || !(pivots.minCoeff() > 1e-12 * pivots.maxCoeff()))
  {
    return false;
  }
  const Eigen::Matrix<double, kTerms, 1> c = factorization.solve(rhs);
  fit.Hu = c(1);
  fit.Hv = c(2);
  fit.Huu = 2 * c(3) / r;
  fit.Huv = c(4) / r;
  fit.Hvv = 2 * c(5) / r;
  fit.FrameHu = fit.Hu;
  fit.FrameHv = fit.Hv;
  fit.FrameHuu = fit.Huu;
  fit.FrameHuv = fit.Huv;
  fit.FrameHvv = fit.Hvv;
  if (frameDegree >= 2 && frameDegree < D)
  {
    // The lower degree's normal equations are the leading block of these (the monomials are
    // ordered by degree): its fit costs one small solve.
    const int terms = (frameDegree + 1) * (frameDegree + 2) / 2;
    const Eigen::MatrixXd lower = gram.topLeftCorner(terms, terms);
    const Eigen::LDLT<Eigen::MatrixXd> lowerFactorization(lower);
    const Eigen::VectorXd d = lowerFactorization.solve(rhs.head(terms));
    if (lowerFactorization.info() != Eigen::Success || !d.allFinite())
    {
      return false;
    }
    fit.FrameHu = d(1);
    fit.FrameHv = d(2);
    fit.FrameHuu = 2 * d(3) / r;
    fit.FrameHuv = d(4) / r;
    fit.FrameHvv = 2 * d(5) / r;
  }
  if (!deviations)
  {
    return std::isfinite(fit.Huu) && std::isfinite(fit.Huv) && std::isfinite(fit.Hvv) &&
           std::isfinite(fit.Hu) && std::isfinite(fit.Hv);
  }
  const double area = moments.Plane(0, 0);
  const double meanSquare = std::max(0.0, moments.Squares - c.dot(rhs)) / area; // in units of r²
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Matrix<double, kTerms, 1> unit = Eigen::Matrix<double, kTerms, 1>::Unit(3 + k);
    const double variance = 2 * meanSquare * vertexArea * factorization.solve(unit)(3 + k);
    fit.Deviation(k) = (k == 1 ? 1.0 : 2.0) * std::sqrt(std::max(0.0, variance)) / r;
  }
  return std::isfinite(fit.Huu) && std::isfinite(fit.Huv) && std::isfinite(fit.Hvv) &&
         std::isfinite(fit.Hu) && std::isfinite(fit.Hv) && fit.Deviation.allFinite();
}

// The quadrature of a vertex's patch in the frame of its normal, in units of the smallest
// radius: the faces found wholly inside the current radius and those the sphere cuts.
struct PatchQuadratures
{
  PatchQuadrature Inside, Cut;

  void SetFrame(const Eigen::Vector3d& normal, double unit)
  {
    for (PatchQuadrature* q : { &Inside, &Cut })
    {
      q->N = normal;
      TangentFrame(normal, q->T1, q->T2);
      q->Scale = 1 / unit;
    }
  }
};

// The largest absolute eigenvalue of the fit's Hessian: the largest |k| up to its slope.
double MaxAbsCurvature(const PatchFit& fit)
{
  return 0.5 * std::abs(fit.Huu + fit.Hvv) + std::hypot(0.5 * (fit.Huu - fit.Hvv), fit.Huv);
}

// The surface-patch estimate at radius r: an area-weighted least-squares polynomial h = q(u, v)
// of degree D over the exactly clipped patch (scratch.Faces), in the frame of the vertex normal
// (the fit's linear terms tilt it to the surface's). Returns false for a degenerate patch.
//
// Radii grow from `unit` (the quadratures' unit): a face wholly inside one radius is inside
// every larger one, so its moments are added once to `inside` (and the face marked in
// scratch.Inside); only the faces the sphere cuts are clipped again at each radius.
//
// The deviations model the residual as vertex noise interpolated over the faces: for i.i.d.
// vertex offsets of variance σ² the fitted coefficients have the covariance σ² ā G⁻¹ (G the
// normal equations' matrix, ā the mean vertex area), and the residual's mean square is σ²/2.
// Computed only when `deviations` is set (three more solves).
template<int D>
bool FitPatch(const TriangleMesh& mesh, const Points& faceNormals, Index v, double unit, double r,
  int frameDegree, double vertexArea, bool deviations, PatchScratch& scratch,
  PatchQuadratures& quadratures, PatchMoments<D>& inside, PatchFit& fit)
{
  const Eigen::Vector3d p = mesh.Point(v);
  quadratures.Inside.Clear();
  quadratures.Cut.Clear();
  scratch.NewlyInside.clear();
  ClippedFace clip;
  for (Index f : scratch.Faces)
  {
    if (scratch.Inside[f])
    {
      continue;
    }
    const Face& t = mesh.GetFace(f);
    const Eigen::Vector3d corners[3] = { mesh.Point(t[0]) - p, mesh.Point(t[1]) - p,
      mesh.Point(t[2]) - p };
    const bool incident = t[0] == v || t[1] == v || t[2] == v;
    if (!ClipFace(corners, incident, faceNormals.col(f), r, false, clip))
    {
      return false;
    }
    if (clip.AllInside)
    {
      AddPatchFace(corners, clip, quadratures.Inside);
      scratch.NewlyInside.push_back(f);
    }
    else
    {
      AddPatchFace(corners, clip, quadratures.Cut);
    }
  }
  for (Index f : scratch.NewlyInside)
  {
    scratch.Inside[f] = 1;
    scratch.InsideFaces.push_back(f);
  }
  inside.Add(quadratures.Inside);
  PatchMoments<D> moments = inside;
  moments.Add(quadratures.Cut);
  return SolvePatchFit<D>(
    r == unit ? moments : moments.Scaled(unit / r), r, vertexArea, deviations, frameDegree, fit);
}

// The patch estimate at one radius, or, with several, at the radius the intersection of
// confidence intervals rule selects (Katkovnik; the adaptive scale of local polynomial
// regression): the radii grow geometrically, each fit's second derivatives get intervals of
// ConfidenceFactor standard deviations, and the largest radius whose interval still meets all
// the smaller radii' intervals (in each of Huu, Huv, Hvv) wins, where noise, not bias, still
// dominates the change between scales. Sets vertex v of `field` (Diagnostic: the number of faces
// of the patch, or with several radii the selected radius) and returns the selected radius, 0 if
// no fit succeeded.
template<int D>
double EstimateFromPatchesOf(const TriangleMesh& mesh, const Points& faceNormals, Index v,
  const Eigen::Vector3d& vertexNormal, double r, const IntegralInvariantOptions& options,
  double vertexArea, PatchScratch& scratch, PatchQuadratures& quadratures, CurvatureField& field,
  bool& closed)
{
  const int scales = std::max(1, options.Scales);
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector3d upper = -lower;
  PatchFit best;
  double bestRadius = 0;
  Index bestFaces = 0;
  bool bestClosed = true;
  double radius = r;
  quadratures.SetFrame(vertexNormal, r);
  PatchMoments<D> inside;
  scratch.Faces.clear(); // each radius's patch grows from the last one's
  for (int k = 0; k < scales; ++k, radius *= options.ScaleRatio)
  {
    if (bestRadius > 0 &&
        radius * (MaxAbsCurvature(best) - options.ConfidenceFactor * best.Deviation.maxCoeff()) > 1)
    {
      // The surface surely turns away from the tangent plane within the radius (its curvature
      // is above 1 / radius by more than the fit's noise): no graph over the disc represents
      // it, and a larger radius only adds bias, and the cost of a patch that wraps around a
      // tube or a tip.
      break;
    }
    const bool patchClosed = GrowPatch(mesh, v, radius, scratch);
    PatchFit fit;
    if (!FitPatch<D>(mesh, faceNormals, v, r, radius, options.FrameDegree, vertexArea, scales > 1,
          scratch, quadratures, inside, fit))
    {
      continue;
    }
    const Eigen::Vector3d value(fit.Huu, fit.Huv, fit.Hvv);
    lower = lower.cwiseMax(value - options.ConfidenceFactor * fit.Deviation);
    upper = upper.cwiseMin(value + options.ConfidenceFactor * fit.Deviation);
    if (bestRadius > 0 && (lower.array() > upper.array()).any())
    {
      break;
    }
    best = fit;
    bestRadius = radius;
    bestFaces = static_cast<Index>(scratch.Faces.size());
    bestClosed = patchClosed;
  }
  ReleasePatch(scratch);
  for (Index f : scratch.InsideFaces)
  {
    scratch.Inside[f] = 0;
  }
  scratch.InsideFaces.clear();
  closed = bestClosed;
  if (bestRadius == 0)
  {
    return 0;
  }
  Eigen::Vector3d t1, t2;
  TangentFrame(vertexNormal, t1, t2);
  SetFromGraphDerivatives(
    field, v, t1, t2, vertexNormal, best.Hu, best.Hv, best.Huu, best.Huv, best.Hvv);
  if (field.Valid[v] && options.FrameDegree >= 2 && options.FrameDegree < options.PatchDegree)
  {
    // The curvatures of the patch's degree in the frame (normal, e1, e2) of the lower degree.
    const double k1 = field.Curvatures(0, v), k2 = field.Curvatures(1, v);
    SetFromGraphDerivatives(field, v, t1, t2, vertexNormal, best.FrameHu, best.FrameHv,
      best.FrameHuu, best.FrameHuv, best.FrameHvv);
    if (field.Valid[v])
    {
      const Eigen::Vector3d e1 = field.Directions1.col(v), e2 = field.Directions2.col(v);
      field.SetFromShapeOperator(
        v, field.Normals.col(v), k1 * e1 * e1.transpose() + k2 * e2 * e2.transpose());
    }
  }
  field.Diagnostic[v] = scales > 1 ? bestRadius : static_cast<double>(bestFaces);
  return field.Valid[v] ? bestRadius : 0;
}

double EstimateFromPatches(const TriangleMesh& mesh, const Points& faceNormals, Index v,
  const Eigen::Vector3d& vertexNormal, double r, const IntegralInvariantOptions& options,
  double vertexArea, PatchScratch& scratch, PatchQuadratures& quadratures, CurvatureField& field,
  bool& closed)
{
  switch (std::clamp(options.PatchDegree, 2, 4))
  {
    case 2:
      return EstimateFromPatchesOf<2>(mesh, faceNormals, v, vertexNormal, r, options, vertexArea,
        scratch, quadratures, field, closed);
    case 3:
      return EstimateFromPatchesOf<3>(mesh, faceNormals, v, vertexNormal, r, options, vertexArea,
        scratch, quadratures, field, closed);
    default:
      return EstimateFromPatchesOf<4>(mesh, faceNormals, v, vertexNormal, r, options, vertexArea,
        scratch, quadratures, field, closed);
  }
}

} // namespace

BallMoments ComputeBallMoments(const TriangleMesh& mesh, Index v, double r)
{
  PatchScratch scratch;
  scratch.Visited.assign(mesh.NumFaces(), 0);
  return ComputeBallMomentsWith(mesh, v, r, scratch);
}

CurvatureField EstimateCurvatureByIntegralInvariants(
  const TriangleMesh& mesh, const Points& vertexNormals, const IntegralInvariantOptions& options)
{
  const double r =
    options.Radius > 0 ? options.Radius : options.RadiusFactor * mesh.MeanEdgeLength();
  if (!(r > 0) || !std::isfinite(r))
  {
    throw InputError("the integral-invariant radius must be positive and finite");
  }
  if (options.Scales < 1 || options.Scales > 32 ||
      (options.Scales > 1 &&
        (!(options.ScaleRatio > 1) || !std::isfinite(options.ScaleRatio) ||
          !(options.ConfidenceFactor > 0) || !std::isfinite(options.ConfidenceFactor))))
  {
    throw InputError("multi-scale integral invariants need 1 to 32 scales, a scale ratio above "
                     "1 and a positive confidence factor");
  }
  if (options.PatchDegree < 2 || options.PatchDegree > 4)
  {
    throw InputError("the integral-invariant patch degree must be 2, 3 or 4");
  }
  if (options.FrameDegree != 0 &&
      (options.FrameDegree < 2 || options.FrameDegree > options.PatchDegree))
  {
    throw InputError("the integral-invariant frame degree must be 0 (the patch degree's) or 2 "
                     "up to the patch degree");
  }
  if (options.Scales > 1 && options.Domain != IntegralInvariantDomain::Patch)
  {
    throw InputError("multi-scale integral invariants need the patch domain");
  }
  const Index n = mesh.NumVertices();
  CurvatureField field(n);
  struct Scratch
  {
    PatchScratch Patch;
    PatchQuadratures Quadratures;
  };
  const Index numFaces = mesh.NumFaces();
  // Every face is clipped for each of the ~(r/h)^2 vertices whose ball it meets.
  const Points faceNormals = ComputeFaceNormals(mesh);
  tbb::enumerable_thread_specific<Scratch> scratch(
    [numFaces]
    {
      Scratch s;
      s.Patch.Visited.assign(numFaces, 0);
      s.Patch.Inside.assign(numFaces, 0);
      return s;
    });
  ParallelProgress progress(options.Progress, static_cast<std::size_t>(n));
  const double radius = r;
  const double vertexArea = mesh.TotalArea() / std::max<Index>(1, mesh.NumVertices());
  std::vector<double> selected(static_cast<std::size_t>(n), r); // the radius used per vertex

  ParallelFor(n,
    [&](Index begin, Index end)
    {
      Scratch& s = scratch.local();
      for (Index v = begin; v < end && !progress.Cancelled(); ++v)
      {
        const Eigen::Vector3d normal = vertexNormals.col(v);
        if (!mesh.IsReferenced(v) || !(normal.squaredNorm() > 0.5))
        {
          field.SetInvalid(v, normal);
          continue;
        }
        const double r = radius;
        const double r6 = std::pow(r, 6);
        const std::uint8_t boundary = mesh.IsBoundaryVertex(v) ? kBoundaryVertex : 0;
        BallMoments moments;
        if (options.Domain == IntegralInvariantDomain::Ball)
        {
          moments = ComputeBallMomentsWith(mesh, v, r, s.Patch);
        }
        if (options.Domain == IntegralInvariantDomain::Patch || !moments.Closed)
        {
          // (The ball domain has one scale: several are rejected above.)
          bool closed = true;
          selected[v] = EstimateFromPatches(mesh, faceNormals, v, normal, r, options, vertexArea,
            s.Patch, s.Quadratures, field, closed);
          if (selected[v] == 0)
          {
            field.SetInvalid(v, normal);
          }
          field.Flags[v] = static_cast<std::uint8_t>(
            boundary | (closed ? 0 : kNearBoundary) |
            (options.Domain == IntegralInvariantDomain::Ball && field.Valid[v] ? kFallback : 0));
          continue;
        }
        field.Flags[v] = boundary;
        if (!(moments.Volume > 0))
        {
          field.SetInvalid(v, normal);
          continue;
        }
        const Eigen::Vector3d centroid = moments.First / moments.Volume;
        const Eigen::Matrix3d covariance =
          moments.Second - moments.Volume * centroid * centroid.transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
        // The normal has the smallest eigenvalue (19π/480 r^5 against 2π/15 r^5).
        Eigen::Vector3d pcaNormal = eigen.eigenvectors().col(0);
        if (pcaNormal.dot(normal) < 0)
        {
          pcaNormal = -pcaNormal;
        }
        if (!(pcaNormal.dot(normal) > 0.5) || !covariance.allFinite())
        {
          field.SetInvalid(v, normal);
          continue;
        }
        const double la = eigen.eigenvalues()(1); // the smaller tangential eigenvalue: along e1
        const double lb = eigen.eigenvalues()(2);
        const double k1 = 6 * (lb - 3 * la) / (kPi * r6) + 8 / (5 * r);
        const double k2 = 6 * (la - 3 * lb) / (kPi * r6) + 8 / (5 * r);
        const Eigen::Vector3d ea = eigen.eigenvectors().col(1);
        const Eigen::Vector3d eb = eigen.eigenvectors().col(2);
        field.SetFromShapeOperator(
          v, pcaNormal, k1 * ea * ea.transpose() + k2 * eb * eb.transpose());
        field.Diagnostic[v] = static_cast<double>(moments.NumFaces);
      }
      progress.Advance(static_cast<std::size_t>(end - begin));
    });
  progress.Finish();
  for (Index v = 0; v < n; ++v)
  {
    if (field.Valid[v] &&
        selected[v] * std::max(std::abs(field.Curvatures(0, v)), std::abs(field.Curvatures(1, v))) >
          1)
    {
      field.Flags[v] |= kScaleTooLarge;
    }
  }
  return field;
}

} // namespace pqmesh
