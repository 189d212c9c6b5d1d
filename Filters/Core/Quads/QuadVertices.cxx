// Stage 5, vertices: where the lines cross, end and meet the boundary, and the umbilics.
#include "Quads/QuadNetwork.h"

#include "Mesh/TriangleGeometry.h"
#include "Quads/PolygonCutting.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <tuple>

namespace pqmesh
{
namespace quads
{

void Extractor::CollectUmbilics(const std::vector<Umbilic>& umbilics)
{
  auto add = [this](const Eigen::Vector3d& p, Index face)
  {
    for (Index v : UmbilicVertices)
    {
      if ((Vertices[static_cast<std::size_t>(v)].Position - p).norm() <= MergeDistance)
      {
        return;
      }
    }
    UmbilicVertices.push_back(AddVertex(p, face, kVertexUmbilic));
  };
  for (const Umbilic& u : umbilics)
  {
    if (u.Face >= 0 && u.Face < Mesh.NumFaces() && u.Position.allFinite())
    {
      add(u.Position, u.Face);
    }
  }
  // A separatrix line starts at its umbilic.
  for (const TracedLine& line : Lines)
  {
    if (line.Seed == kSeedSeparatrix && !line.Closed)
    {
      add(line.Points.front(), line.Faces.front());
    }
  }
  if (!UmbilicVertices.empty())
  {
    Points positions(3, static_cast<Eigen::Index>(UmbilicVertices.size()));
    for (std::size_t u = 0; u < UmbilicVertices.size(); ++u)
    {
      positions.col(static_cast<Eigen::Index>(u)) =
        Vertices[static_cast<std::size_t>(UmbilicVertices[u])].Position;
    }
    UmbilicIndex = std::make_unique<PointIndex>(std::move(positions));
  }
}

bool Extractor::AtLineEnd(Index line, const Eigen::Vector3d& p) const
{
  for (Index v : EndVertices[static_cast<std::size_t>(line)])
  {
    if (v >= 0 && (Vertices[static_cast<std::size_t>(v)].Position - p).norm() <= MergeDistance)
    {
      return true;
    }
  }
  return false;
}

Index Extractor::NearestUmbilic(const Eigen::Vector3d& p, double radius) const
{
  if (!UmbilicIndex)
  {
    return kInvalidIndex;
  }
  const Neighbor nearest = UmbilicIndex->Nearest(p);
  return nearest.Id >= 0 && nearest.Distance <= radius
           ? UmbilicVertices[static_cast<std::size_t>(nearest.Id)]
           : kInvalidIndex;
}

std::pair<Index, double> Extractor::BoundaryPosition(Index face, const Eigen::Vector3d& p) const
{
  std::pair<Index, double> best{ kInvalidIndex, 0.0 };
  double bestDistance = std::numeric_limits<double>::infinity();
  // The face's boundary edges, and those of the faces around its boundary corners (a line
  // that starts at a boundary vertex may leave it through a face with no boundary edge).
  std::vector<Index> edges;
  for (Index e : Mesh.FaceEdges(face))
  {
    edges.push_back(e);
  }
  for (Index corner : Mesh.GetFace(face))
  {
    if (Mesh.IsBoundaryVertex(corner))
    {
      for (Index f : Mesh.VertexFaces(corner))
      {
        for (Index e : Mesh.FaceEdges(f))
        {
          edges.push_back(e);
        }
      }
    }
  }
  for (Index e : edges)
  {
    const EdgeRecord& edge = Mesh.GetEdge(e);
    if (!edge.IsBoundary())
    {
      continue;
    }
    // Boundary edges run in their face's direction, which is the loop's.
    const Index a = edge.Vertices[0];
    const Eigen::Vector3d pa = Mesh.Point(a);
    const Eigen::Vector3d ab = Mesh.Point(edge.Vertices[1]) - pa;
    const double t = std::clamp((p - pa).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    const double d = (pa + t * ab - p).norm();
    if (d < bestDistance)
    {
      bestDistance = d;
      const auto [loop, k] = LoopOf[static_cast<std::size_t>(a)];
      // At the edge's end: exactly the next loop vertex (k + t would round to it anyway on
      // long loops, and must not stand for the loop's start).
      const std::size_t size = Mesh.BoundaryLoops()[static_cast<std::size_t>(loop)].size();
      best = { loop, t < 1.0 - 1e-9
                       ? static_cast<double>(k) + t
                       : static_cast<double>((static_cast<std::size_t>(k) + 1) % size) };
    }
  }
  return best;
}

void Extractor::AttachLineEnds()
{
  LoopOf.assign(static_cast<std::size_t>(Mesh.NumVertices()), { kInvalidIndex, 0 });
  LoopStations.resize(Mesh.BoundaryLoops().size());
  for (std::size_t l = 0; l < Mesh.BoundaryLoops().size(); ++l)
  {
    const auto& loop = Mesh.BoundaryLoops()[l];
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      LoopOf[static_cast<std::size_t>(loop[k])] = { static_cast<Index>(l), static_cast<Index>(k) };
    }
  }
  EndVertices.assign(Lines.size(), { kInvalidIndex, kInvalidIndex });
  for (std::size_t i = 0; i < Lines.size(); ++i)
  {
    const TracedLine& line = Lines[i];
    if (line.Closed)
    {
      continue;
    }
    const std::size_t last = line.Points.size() - 1;
    for (int end = 0; end < 2; ++end)
    {
      const Eigen::Vector3d p = line.Points[end == 0 ? 0 : last];
      const LineTermination why = end == 0 ? line.StartTermination : line.EndTermination;
      const double parameter = end == 0 ? 0.0 : static_cast<double>(last);
      // A separatrix starts at its umbilic. Lines that stop in an umbilic's face are not
      // drawn on to it: straight pieces there cross the separatrices (and pinch the faces
      // around the umbilic); they end as T-junctions like other free ends.
      const Index umbilic = NearestUmbilic(p, MergeDistance);
      if (umbilic >= 0)
      {
        Stations[i].push_back({ parameter, umbilic });
        EndVertices[i][static_cast<std::size_t>(end)] = umbilic;
        continue;
      }
      if (why == kBoundary)
      {
        const Index face = line.Faces[end == 0 ? 0 : last - 1];
        const auto [loop, position] = BoundaryPosition(face, p);
        if (loop >= 0)
        {
          // Lines that reach the boundary at one point (both families from a seed there)
          // share the vertex.
          std::vector<Station>& onLoop = LoopStations[static_cast<std::size_t>(loop)];
          Index v = kInvalidIndex;
          for (const Station& other : onLoop)
          {
            if ((Vertices[static_cast<std::size_t>(other.Vertex)].Position - p).norm() <=
                MergeDistance)
            {
              v = other.Vertex;
            }
          }
          if (v < 0)
          {
            v = AddVertex(p, face, kVertexBoundary);
            onLoop.push_back({ position, v });
          }
          Index& slot =
            Vertices[static_cast<std::size_t>(v)].Lines[static_cast<std::size_t>(line.Family - 1)];
          slot = slot < 0 ? static_cast<Index>(i) : slot;
          Stations[i].push_back({ parameter, v });
          EndVertices[i][static_cast<std::size_t>(end)] = v;
        }
      }
    }
  }
}

void Extractor::FindCrossings()
{
  // Segments bucketed by face.
  struct Segment
  {
    Index Face;
    Index Line;
    Index Index_;
    bool operator<(const Segment& o) const
    {
      return Face != o.Face ? Face < o.Face : (Line != o.Line ? Line < o.Line : Index_ < o.Index_);
    }
  };
  std::vector<Segment> segments;
  for (std::size_t i = 0; i < Lines.size(); ++i)
  {
    for (std::size_t k = 0; k < NumSegments(Lines[i]); ++k)
    {
      segments.push_back({ Lines[i].Faces[k], static_cast<Index>(i), static_cast<Index>(k) });
    }
  }
  std::sort(segments.begin(), segments.end());
  struct Crossing
  {
    std::array<Index, 2> Lines;
    std::array<double, 2> Parameters;
    Eigen::Vector3d Position;
    Index Face;
    double Angle;
  };
  std::vector<Crossing> crossings;
  std::vector<const Segment*> family[2];
  for (std::size_t s = 0; s < segments.size();)
  {
    std::size_t e = s;
    family[0].clear();
    family[1].clear();
    while (e < segments.size() && segments[e].Face == segments[s].Face)
    {
      family[Lines[static_cast<std::size_t>(segments[e].Line)].Family - 1].push_back(&segments[e]);
      ++e;
    }
    if (!family[0].empty() && !family[1].empty())
    {
      const Index face = segments[s].Face;
      const auto basis = TangentBasis(Mesh.FaceNormal(face));
      // In coordinates local to the face: far from the origin (site coordinates) the
      // projections of absolute positions would lose the digits the crossings need.
      const Eigen::Vector3d origin = Mesh.Point(Mesh.GetFace(face)[0]);
      auto flat = [&basis, &origin](const Eigen::Vector3d& p)
      { return Eigen::Vector2d((p - origin).dot(basis[0]), (p - origin).dot(basis[1])); };
      for (const Segment* a : family[0])
      {
        const TracedLine& la = Lines[static_cast<std::size_t>(a->Line)];
        const Eigen::Vector3d a0 = LinePoint(la, static_cast<std::size_t>(a->Index_));
        const Eigen::Vector3d a1 = LinePoint(la, static_cast<std::size_t>(a->Index_) + 1);
        for (const Segment* b : family[1])
        {
          const TracedLine& lb = Lines[static_cast<std::size_t>(b->Line)];
          const Eigen::Vector3d b0 = LinePoint(lb, static_cast<std::size_t>(b->Index_));
          const Eigen::Vector3d b1 = LinePoint(lb, static_cast<std::size_t>(b->Index_) + 1);
          const Eigen::Vector2d p = flat(a0), r = flat(a1) - p;
          const Eigen::Vector2d q = flat(b0), u = flat(b1) - q;
          const double denominator = Cross2(r, u);
          if (denominator == 0.0)
          {
            continue;
          }
          double t = Cross2(q - p, u) / denominator;
          double w = Cross2(q - p, r) / denominator;
          // Closed intervals (slightly widened): a crossing at a segment's end, e.g. at the
          // seed of a line started on the other (seed type 1), is found in every face the
          // two segments there share, and the duplicates are merged below.
          constexpr double slack = 1e-9;
          if (t < -slack || t > 1.0 + slack || w < -slack || w > 1.0 + slack)
          {
            continue;
          }
          t = std::clamp(t, 0.0, 1.0);
          w = std::clamp(w, 0.0, 1.0);
          const Eigen::Vector3d position = a0 + t * (a1 - a0);
          if (AtLineEnd(a->Line, position) || AtLineEnd(b->Line, position))
          {
            continue; // the lines meet at a vertex one of them ends at already
          }
          // Lines that leave (or reach) the same umbilic meet there, and may touch again
          // within half an edge where their first steps still disagree: not a crossing. A
          // line that passes the umbilic crosses its separatrices there like anywhere else
          // (skipped, the separatrix ran through that line's edge without a vertex and
          // pinched the faces around: lilium.obj).
          const Index umbilic = NearestUmbilic(position, 0.5 * EdgeLength);
          if (umbilic >= 0 &&
              ((EndsAt(a->Line, umbilic) && EndsAt(b->Line, umbilic)) ||
                (position - Vertices[static_cast<std::size_t>(umbilic)].Position).norm() <=
                  MergeDistance))
          {
            continue;
          }
          const double angle =
            Angle(WidenedChord(la, static_cast<std::size_t>(a->Index_), EdgeLength),
              WidenedChord(lb, static_cast<std::size_t>(b->Index_), EdgeLength));
          crossings.push_back({ { a->Line, b->Line },
            { static_cast<double>(a->Index_) + t, static_cast<double>(b->Index_) + w }, position,
            face, std::min(angle, M_PI - angle) * 180.0 / M_PI });
        }
      }
    }
    s = e;
  }
  // A crossing next to an edge of the surface can be found in both faces beside it (each
  // face's projection rounds differently), and a closed line that returns to its seed on a
  // line of the other family crosses that line again where it comes back (its closing step
  // can run along it for a fraction of an edge): one vertex per pair of lines where two
  // crossings are within half an edge of each other in space and along both lines (so that
  // lines wrapping a wall thinner than that keep both crossings). Lines crossing twice that
  // close otherwise turn by twice their crossing angle within half an edge: tracing noise.
  std::sort(crossings.begin(), crossings.end(),
    [](const Crossing& x, const Crossing& y)
    {
      return std::tie(x.Lines[0], x.Lines[1], x.Parameters[0]) <
             std::tie(y.Lines[0], y.Lines[1], y.Parameters[0]);
    });
  const double duplicate = 0.5 * EdgeLength;
  std::size_t groupStart = 0; // the first crossing of the current pair of lines
  std::vector<const Crossing*> kept;
  const auto close = [&](const Crossing& a, const Crossing& b)
  {
    return (a.Position - b.Position).norm() <= duplicate &&
           ArcGap(a.Lines[0], a.Parameters[0], b.Parameters[0]) <= duplicate &&
           ArcGap(a.Lines[1], a.Parameters[1], b.Parameters[1]) <= duplicate;
  };
  for (std::size_t c = 0; c < crossings.size(); ++c)
  {
    const Crossing& x = crossings[c];
    if (c == 0 || x.Lines != crossings[groupStart].Lines)
    {
      groupStart = c;
      kept.clear();
    }
    // Pairs cross a few times at most: compare with each vertex of the pair made so far
    // (a closed line's crossing at its seed has parameters at both ends).
    if (std::any_of(kept.begin(), kept.end(), [&](const Crossing* k) { return close(*k, x); }))
    {
      continue;
    }
    kept.push_back(&x);
    const Index v = AddVertex(x.Position, x.Face, kVertexCrossing);
    Vertices[static_cast<std::size_t>(v)].Lines = x.Lines;
    CrossingAngles[static_cast<std::size_t>(v)] = x.Angle;
    for (int k = 0; k < 2; ++k)
    {
      Stations[static_cast<std::size_t>(x.Lines[k])].push_back({ x.Parameters[k], v });
    }
  }
}

} // namespace quads
} // namespace pqmesh
