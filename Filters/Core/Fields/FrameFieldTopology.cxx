#include "Fields/FrameFieldTopology.h"

#include "Mesh/VertexNormals.h"
#include "Support/Error.h"

#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

namespace pqmesh
{

namespace
{

constexpr double kPi = M_PI;

// An angle in (−π, π].
double Wrap(double angle)
{
  angle = std::remainder(angle, 2 * kPi);
  return angle <= -kPi ? angle + 2 * kPi : angle;
}

// The angle of tangent w in the plane of normal n, from the unit edge direction d.
double AngleFromEdge(const Eigen::Vector3d& w, const Eigen::Vector3d& d, const Eigen::Vector3d& n)
{
  return std::atan2(n.dot(d.cross(w)), d.dot(w));
}

// w (in the plane of nFrom) carried across the hinge along d into the plane of nTo: the same
// angle from the edge.
Eigen::Vector3d Carry(const Eigen::Vector3d& w, const Eigen::Vector3d& d,
  const Eigen::Vector3d& nFrom, const Eigen::Vector3d& nTo)
{
  const double angle = AngleFromEdge(w, d, nFrom);
  return std::cos(angle) * d + std::sin(angle) * nTo.cross(d);
}

Eigen::Vector3d EdgeDirection(const TriangleMesh& mesh, Index e)
{
  const EdgeRecord& edge = mesh.GetEdge(e);
  return (mesh.Point(edge.Vertices[1]) - mesh.Point(edge.Vertices[0])).normalized();
}

// The principal matching and mean rotation across interior edge e, from Faces[0] to Faces[1].
void MatchEdge(const TriangleMesh& mesh, const FaceFrameField& frames, const Points& normals,
  Index e, int& matching, double& rotation)
{
  const EdgeRecord& edge = mesh.GetEdge(e);
  const Index f = edge.Faces[0], g = edge.Faces[1];
  const Eigen::Vector3d d = EdgeDirection(mesh, e);
  double a[4], b[4];
  for (int k = 0; k < 4; ++k)
  {
    a[k] = AngleFromEdge(FrameDirection(frames, f, k), d, normals.col(f));
    b[k] = AngleFromEdge(FrameDirection(frames, g, k), d, normals.col(g));
  }
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < 4; ++r)
  {
    double cost = 0, sum = 0;
    for (int k = 0; k < 4; ++k)
    {
      const double delta = Wrap(b[(k + r) % 4] - a[k]);
      cost += delta * delta;
      sum += delta;
    }
    if (cost < best)
    {
      best = cost;
      matching = r;
      rotation = sum / 4;
    }
  }
}

// 2π minus the corner angles at v.
double AngleDefect(const TriangleMesh& mesh, Index v)
{
  double sum = 0;
  for (Index f : mesh.VertexFaces(v))
  {
    const Face& face = mesh.GetFace(f);
    int i = 0;
    while (face[i] != v)
    {
      ++i;
    }
    const Eigen::Vector3d a = mesh.Point(face[(i + 1) % 3]) - mesh.Point(v);
    const Eigen::Vector3d b = mesh.Point(face[(i + 2) % 3]) - mesh.Point(v);
    sum += std::atan2(a.cross(b).norm(), a.dot(b));
  }
  return 2 * kPi - sum;
}

void CheckFrames(const TriangleMesh& mesh, const FaceFrameField& frames, const Points& normals)
{
  if (frames.U.cols() != mesh.NumFaces() || frames.V.cols() != mesh.NumFaces())
  {
    throw InputError("frame field: " + std::to_string(frames.U.cols()) + " and " +
                     std::to_string(frames.V.cols()) + " frames for " +
                     std::to_string(mesh.NumFaces()) + " faces");
  }
  if (!frames.U.allFinite() || !frames.V.allFinite())
  {
    throw InputError("frame field: a frame direction is not finite");
  }
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    const double order = frames.U.col(f).cross(frames.V.col(f)).dot(normals.col(f));
    if (!(order > 1e-6 * frames.U.col(f).norm() * frames.V.col(f).norm()))
    {
      throw InputError("frame field: the frame of face " + std::to_string(f) +
                       " is not positively ordered in its plane (U × V along the normal), or "
                       "its directions are parallel");
    }
  }
}

} // namespace

Eigen::Vector3d FrameDirection(const FaceFrameField& frames, Index f, int k)
{
  switch (((k % 4) + 4) % 4)
  {
    case 0:
      return frames.U.col(f);
    case 1:
      return frames.V.col(f);
    case 2:
      return -frames.U.col(f);
    default:
      return -frames.V.col(f);
  }
}

FaceFrameField FaceFramesFromField(const TriangleMesh& mesh, const CurvatureField& field)
{
  const Index nv = mesh.NumVertices(), nf = mesh.NumFaces();
  if (field.Directions1.cols() != nv || field.Directions2.cols() != nv ||
      static_cast<Index>(field.Valid.size()) != nv)
  {
    throw InputError("frame field: the line field has " + std::to_string(field.Directions1.cols()) +
                     " vertices, the mesh " + std::to_string(nv));
  }
  const Points normals = ComputeFaceNormals(mesh);
  FaceFrameField frames;
  frames.U.setZero(3, nf);
  frames.V.setZero(3, nf);
  std::vector<char> assigned(nf, 0);
  std::deque<Index> queue;
  for (Index f = 0; f < nf; ++f)
  {
    const Eigen::Vector3d n = normals.col(f);
    Eigen::Vector3d s1 = Eigen::Vector3d::Zero(), s2 = Eigen::Vector3d::Zero();
    Eigen::Vector3d r1, r2;
    bool first = true;
    for (Index c : mesh.GetFace(f))
    {
      if (!field.Valid[c])
      {
        continue;
      }
      const Eigen::Vector3d d1 = field.Directions1.col(c), d2 = field.Directions2.col(c);
      if (first)
      {
        r1 = d1;
        r2 = d2;
        first = false;
      }
      s1 += d1.dot(r1) < 0 ? -d1 : d1;
      s2 += d2.dot(r2) < 0 ? -d2 : d2;
    }
    s1 -= n * n.dot(s1);
    s2 -= n * n.dot(s2);
    if (first || !(s1.norm() > 1e-9) || !(s2.norm() > 1e-9))
    {
      continue;
    }
    s1.normalize();
    s2.normalize();
    if (!(s1.cross(s2).norm() > 1e-6))
    {
      continue;
    }
    frames.U.col(f) = s1;
    frames.V.col(f) = s1.cross(s2).dot(n) > 0 ? s2 : Eigen::Vector3d(-s2);
    assigned[f] = 1;
    queue.push_back(f);
  }
  if (queue.empty())
  {
    throw InputError("frame field: no face has a vertex with a valid line pair");
  }
  // Faces without a frame of their own take a neighbour's, carried across the shared edge; a
  // component with none gets its lowest face's edge frame.
  for (Index seed = 0; seed <= nf; ++seed)
  {
    while (!queue.empty())
    {
      const Index f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i)
      {
        const Index g = mesh.FaceNeighbor(f, i);
        if (g == kInvalidIndex || assigned[g])
        {
          continue;
        }
        const Eigen::Vector3d d = EdgeDirection(mesh, mesh.FaceEdges(f)[i]);
        frames.U.col(g) = Carry(frames.U.col(f), d, normals.col(f), normals.col(g));
        frames.V.col(g) = Carry(frames.V.col(f), d, normals.col(f), normals.col(g));
        assigned[g] = 1;
        queue.push_back(g);
      }
    }
    while (seed < nf && assigned[seed])
    {
      ++seed;
    }
    if (seed == nf)
    {
      break;
    }
    const Face& face = mesh.GetFace(seed);
    const Eigen::Vector3d e = (mesh.Point(face[1]) - mesh.Point(face[0])).normalized();
    frames.U.col(seed) = e;
    frames.V.col(seed) = normals.col(seed).cross(e);
    assigned[seed] = 1;
    queue.push_back(seed);
    --seed;
  }
  return frames;
}

FaceFrameField FaceFramesFromCrossField(
  const TriangleMesh& mesh, const Points& normals, const Points& arms)
{
  const Index nv = mesh.NumVertices(), nf = mesh.NumFaces();
  if (normals.cols() != nv || arms.cols() != nv)
  {
    throw InputError("frame field: " + std::to_string(arms.cols()) + " cross arms and " +
                     std::to_string(normals.cols()) + " normals for " + std::to_string(nv) +
                     " vertices");
  }
  const Points faceNormals = ComputeFaceNormals(mesh);
  FaceFrameField frames;
  frames.U.resize(3, nf);
  frames.V.resize(3, nf);
  for (Index f = 0; f < nf; ++f)
  {
    const Face& face = mesh.GetFace(f);
    const Eigen::Vector3d n = faceNormals.col(f);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), reference = Eigen::Vector3d::Zero();
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Vector3d arm = arms.col(face[c]);
      Eigen::Vector3d normal = normals.col(face[c]);
      if (!arm.allFinite() || !normal.allFinite() || !(arm.norm() > 0) || !(normal.norm() > 0))
      {
        throw InputError("frame field: the cross arm or normal of vertex " +
                         std::to_string(face[c]) + " is zero or not finite");
      }
      normal.normalize();
      if (normal.dot(n) < 0)
      {
        normal = -normal; // an inward vertex normal: the transport is along the face's side
      }
      // The corner's four arms, carried into the face's plane.
      const Eigen::Vector3d a = TransportTangent(arm.normalized(), normal, n).normalized();
      const Eigen::Vector3d b = n.cross(a);
      if (c == 0)
      {
        reference = a;
        sum = a;
        continue;
      }
      const Eigen::Vector3d candidates[4] = { a, b, -a, -b };
      const Eigen::Vector3d* best = &candidates[0];
      for (const Eigen::Vector3d& candidate : candidates)
      {
        if (candidate.dot(reference) > best->dot(reference))
        {
          best = &candidate;
        }
      }
      sum += *best;
    }
    sum -= n * n.dot(sum);
    if (!(sum.norm() > 1e-12))
    {
      const Eigen::Vector3d e = mesh.Point(face[1]) - mesh.Point(face[0]);
      sum = e;
    }
    frames.U.col(f) = sum.normalized();
    frames.V.col(f) = n.cross(frames.U.col(f));
  }
  return frames;
}

FrameFieldTopology ComputeFrameFieldTopology(const TriangleMesh& mesh, const FaceFrameField& frames)
{
  const Index nf = mesh.NumFaces(), ne = mesh.NumEdges(), nv = mesh.NumVertices();
  const Points normals = ComputeFaceNormals(mesh);
  CheckFrames(mesh, frames, normals);
  FrameFieldTopology result;
  result.Matchings.assign(ne, 0);
  result.Rotations.assign(ne, 0.0);
  for (Index e = 0; e < ne; ++e)
  {
    if (!mesh.GetEdge(e).IsBoundary())
    {
      MatchEdge(mesh, frames, normals, e, result.Matchings[e], result.Rotations[e]);
    }
  }

  // Combing: shift[g] = shift[f] + r(f → g) along a breadth-first tree, so that the relabelled
  // matching r + shift[f] − shift[g] is 0 across the tree's edges.
  std::vector<int> shift(nf, -1);
  result.TreeEdges.assign(nf, kInvalidIndex);
  result.InTree.assign(ne, 0);
  std::deque<Index> queue;
  for (Index root = 0; root < nf; ++root)
  {
    if (shift[root] >= 0)
    {
      continue;
    }
    shift[root] = 0;
    queue.push_back(root);
    while (!queue.empty())
    {
      const Index f = queue.front();
      queue.pop_front();
      const std::array<Index, 3> edges = mesh.FaceEdges(f);
      for (int i = 0; i < 3; ++i)
      {
        const Index g = mesh.FaceNeighbor(f, i);
        if (g == kInvalidIndex || shift[g] >= 0)
        {
          continue;
        }
        const Index e = edges[i];
        const int r =
          mesh.GetEdge(e).Faces[0] == f ? result.Matchings[e] : (4 - result.Matchings[e]) % 4;
        shift[g] = (shift[f] + r) % 4;
        result.TreeEdges[g] = e;
        result.InTree[e] = 1;
        queue.push_back(g);
      }
    }
  }
  result.Frames.U.resize(3, nf);
  result.Frames.V.resize(3, nf);
  for (Index f = 0; f < nf; ++f)
  {
    result.Frames.U.col(f) = FrameDirection(frames, f, shift[f]);
    result.Frames.V.col(f) = FrameDirection(frames, f, shift[f] + 1);
  }
  for (Index e = 0; e < ne; ++e)
  {
    const EdgeRecord& edge = mesh.GetEdge(e);
    if (!edge.IsBoundary())
    {
      // The rotation is the mean over the four pairs, which the relabelling only permutes.
      result.Matchings[e] =
        ((result.Matchings[e] + shift[edge.Faces[0]] - shift[edge.Faces[1]]) % 4 + 4) % 4;
    }
  }

  // Indices: K_v plus the rotations counter-clockwise around v, over 2π.
  result.QuarterIndices.assign(nv, 0);
  for (Index v = 0; v < nv; ++v)
  {
    if (!mesh.IsReferenced(v) || mesh.IsBoundaryVertex(v))
    {
      continue;
    }
    const Span<Index> fan = mesh.VertexFaces(v);
    const Span<Index> ring = mesh.VertexNeighbors(v);
    const std::size_t n = fan.size();
    double sum = AngleDefect(mesh, v);
    for (std::size_t i = 0; i < n; ++i)
    {
      // Face i and face i + 1 share the edge to neighbour i + 1.
      const Index e = mesh.FindEdge(v, ring[(i + 1) % n]);
      sum += mesh.GetEdge(e).Faces[0] == fan[i] ? result.Rotations[e] : -result.Rotations[e];
    }
    const double quarters = 2 * sum / kPi;
    const double rounded = std::round(quarters);
    if (!(std::abs(quarters - rounded) < 1e-6))
    {
      throw NumericalError("frame field: the index of vertex " + std::to_string(v) + " is " +
                           std::to_string(quarters) +
                           " quarters, not a whole number (parallel frame directions?)");
    }
    result.QuarterIndices[v] = static_cast<int>(rounded);
    result.QuarterIndexSum += result.QuarterIndices[v];
    if (result.QuarterIndices[v] != 0)
    {
      result.Cones.push_back(v);
    }
  }
  return result;
}

} // namespace pqmesh
