// Stage 5, faces: the half-edge loops of thesis 4.2.5, inner outlines dropped, umbilic tips
// joined.
#include "Quads/QuadNetwork.h"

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

void Extractor::BuildFaces()
{
  // Half-edge 2e runs From → To, 2e + 1 To → From (absent for boundary edges).
  const std::size_t nh = 2 * Edges.size();
  struct Entry
  {
    double Angle;
    Index Out, In;
  };
  std::vector<std::vector<Entry>> around(Vertices.size());
  for (std::size_t e = 0; e < Edges.size(); ++e)
  {
    const GraphEdge& edge = Edges[e];
    for (int side = 0; side < 2; ++side)
    {
      const Index v = side == 0 ? edge.From : edge.To;
      const GraphVertex& vertex = Vertices[static_cast<std::size_t>(v)];
      std::vector<PathPoint> path = edge.Path;
      if (side == 1)
      {
        std::reverse(path.begin(), path.end());
      }
      const Eigen::Vector3d n = Mesh.FaceNormal(vertex.Face);
      const auto basis = TangentBasis(n);
      const Eigen::Vector3d d = PointAlong(path, 0.2).Position - vertex.Position;
      const double angle = std::atan2(d.dot(basis[1]), d.dot(basis[0]));
      const Index forward = static_cast<Index>(2 * e);
      const Index backward = edge.Boundary ? kInvalidIndex : static_cast<Index>(2 * e + 1);
      around[static_cast<std::size_t>(v)].push_back(
        side == 0 ? Entry{ angle, forward, backward } : Entry{ angle, backward, forward });
    }
  }
  std::vector<Index> next(nh, kInvalidIndex);
  std::vector<Index> origin(nh, kInvalidIndex);
  for (std::size_t v = 0; v < Vertices.size(); ++v)
  {
    std::vector<Entry>& entries = around[v];
    std::sort(entries.begin(), entries.end(),
      [](const Entry& a, const Entry& b) { return a.Angle < b.Angle; });
    const std::size_t m = entries.size();
    for (std::size_t i = 0; i < m; ++i)
    {
      if (entries[i].Out >= 0)
      {
        origin[static_cast<std::size_t>(entries[i].Out)] = static_cast<Index>(v);
      }
      if (entries[i].In < 0)
      {
        continue;
      }
      // The face lies left of the incoming half-edge: continue along the next edge clockwise.
      for (std::size_t step = 1; step <= m; ++step)
      {
        const Entry& candidate = entries[(i + m - step % m) % m];
        if (candidate.Out >= 0)
        {
          next[static_cast<std::size_t>(entries[i].In)] = candidate.Out;
          break;
        }
      }
    }
  }
  std::vector<char> used(nh, 0);
  std::vector<Index> walk;
  std::vector<std::vector<Index>> walks;
  for (std::size_t h = 0; h < nh; ++h)
  {
    if (used[h] || origin[h] < 0 || (h % 2 == 1 && Edges[h / 2].Boundary))
    {
      continue;
    }
    walk.clear();
    std::size_t current = h;
    bool closed = false;
    while (!used[current])
    {
      used[current] = 1;
      walk.push_back(origin[current]);
      const Index following = next[current];
      if (following < 0)
      {
        break;
      }
      current = static_cast<std::size_t>(following);
      if (current == h)
      {
        closed = true;
        break;
      }
    }
    if (!closed)
    {
      ++NumHoles;
      continue;
    }
    walks.push_back(walk);
  }
  DropInnerOutlines(walks);
  for (std::vector<Index>& loop : walks)
  {
    if (!loop.empty())
    {
      AddLoop(std::move(loop));
    }
  }
  // Umbilics no line reached lie inside some face.
  std::vector<char> reached(Vertices.size(), 0);
  for (const GraphEdge& e : Edges)
  {
    reached[static_cast<std::size_t>(e.From)] = reached[static_cast<std::size_t>(e.To)] = 1;
  }
  for (Index u : UmbilicVertices)
  {
    if (!reached[static_cast<std::size_t>(u)])
    {
      PendingTips.push_back({ u, kInvalidIndex });
    }
  }
  JoinTips();
}

double Extractor::Turning(const std::vector<Index>& walk) const
{
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (Index v : walk)
  {
    centroid += Vertices[static_cast<std::size_t>(v)].Position;
  }
  centroid /= static_cast<double>(walk.size());
  double turning = 0.0;
  for (std::size_t i = 0; i < walk.size(); ++i)
  {
    const GraphVertex& a = Vertices[static_cast<std::size_t>(walk[i])];
    const GraphVertex& b = Vertices[static_cast<std::size_t>(walk[(i + 1) % walk.size()])];
    turning += Mesh.FaceNormal(a.Face).dot((a.Position - centroid).cross(b.Position - centroid));
  }
  return turning;
}

void Extractor::DropInnerOutlines(std::vector<std::vector<Index>>& walks)
{
  std::vector<Index> parent(Vertices.size());
  for (std::size_t v = 0; v < parent.size(); ++v)
  {
    parent[v] = static_cast<Index>(v);
  }
  auto find = [&parent](Index v)
  {
    while (parent[static_cast<std::size_t>(v)] != v)
    {
      parent[static_cast<std::size_t>(v)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
      v = parent[static_cast<std::size_t>(v)];
    }
    return v;
  };
  for (const GraphEdge& e : Edges)
  {
    const Index a = find(e.From);
    const Index b = find(e.To);
    if (a != b)
    {
      parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  }
  std::vector<Index> edgeCount(Vertices.size(), 0);
  for (const GraphEdge& e : Edges)
  {
    ++edgeCount[static_cast<std::size_t>(find(e.From))];
  }
  // The part with the most edges (the lowest root on ties) per surface component.
  std::vector<Index> main(static_cast<std::size_t>(Mesh.NumComponents()), kInvalidIndex);
  for (std::size_t v = 0; v < Vertices.size(); ++v)
  {
    const Index root = find(static_cast<Index>(v));
    if (root != static_cast<Index>(v) || edgeCount[v] == 0)
    {
      continue;
    }
    Index& best = main[static_cast<std::size_t>(Mesh.FaceComponent(Vertices[v].Face))];
    if (best < 0 || edgeCount[v] > edgeCount[static_cast<std::size_t>(best)])
    {
      best = root;
    }
  }
  std::vector<std::size_t> worst(Vertices.size(), walks.size());
  std::vector<double> worstTurning(Vertices.size(), 0.0);
  for (std::size_t w = 0; w < walks.size(); ++w)
  {
    const Index root = find(walks[w].front());
    const Index surface = Mesh.FaceComponent(Vertices[static_cast<std::size_t>(root)].Face);
    if (main[static_cast<std::size_t>(surface)] == root)
    {
      continue;
    }
    const double turning = Turning(walks[w]);
    if (turning < worstTurning[static_cast<std::size_t>(root)])
    {
      worstTurning[static_cast<std::size_t>(root)] = turning;
      worst[static_cast<std::size_t>(root)] = w;
    }
  }
  for (const std::size_t w : worst)
  {
    if (w < walks.size())
    {
      walks[w].clear();
      ++NumHoles;
    }
  }
}

void Extractor::AddLoop(std::vector<Index> loop)
{
  bool changed = true;
  while (changed && loop.size() >= 3)
  {
    changed = false;
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      if (loop[(i + n - 1) % n] == loop[(i + 1) % n])
      {
        const Index tip = loop[i];
        const Index anchor = loop[(i + n - 1) % n];
        // Tips that hung from this one hang from its anchor now (a chain of spikes).
        for (Tip& pending : PendingTips)
        {
          pending.Anchor = pending.Anchor == tip ? anchor : pending.Anchor;
        }
        if (Vertices[static_cast<std::size_t>(tip)].Kind == kVertexUmbilic)
        {
          PendingTips.push_back({ tip, anchor });
        }
        // Remove the tip and the repeated anchor after it.
        const std::size_t j = (i + 1) % n;
        if (j > i)
        {
          loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(i),
            loop.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        }
        else
        {
          loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(i));
          loop.erase(loop.begin());
        }
        changed = true;
        break;
      }
    }
  }
  if (loop.size() == 2 && loop[0] != loop[1])
  {
    // An edge on its own (a dangling chain): its umbilic ends are tips of the face around.
    for (Index v : loop)
    {
      if (Vertices[static_cast<std::size_t>(v)].Kind == kVertexUmbilic)
      {
        PendingTips.push_back({ v, kInvalidIndex });
      }
    }
    return;
  }
  if (loop.size() < 3)
  {
    return;
  }
  // A loop through a vertex twice is two loops.
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    for (std::size_t j = i + 1; j < loop.size(); ++j)
    {
      if (loop[i] == loop[j])
      {
        std::vector<Index> inner(loop.begin() + static_cast<std::ptrdiff_t>(i),
          loop.begin() + static_cast<std::ptrdiff_t>(j));
        std::vector<Index> outer(loop.begin() + static_cast<std::ptrdiff_t>(j), loop.end());
        outer.insert(outer.end(), loop.begin(), loop.begin() + static_cast<std::ptrdiff_t>(i));
        AddLoop(std::move(inner));
        AddLoop(std::move(outer));
        return;
      }
    }
  }
  Polygons.push_back(std::move(loop));
}

void Extractor::JoinTips()
{
  if (PendingTips.empty())
  {
    return;
  }
  // Candidate faces: those of the anchor, or of the vertices nearest to the tip.
  std::vector<std::vector<std::size_t>> polygonsOf(Vertices.size());
  auto index = [&polygonsOf, this](std::size_t p)
  {
    for (Index v : Polygons[p])
    {
      polygonsOf[static_cast<std::size_t>(v)].push_back(p);
    }
  };
  for (std::size_t p = 0; p < Polygons.size(); ++p)
  {
    index(p);
  }
  // The corners of faces (not unreached umbilics, not corners of dropped walks).
  std::vector<Index> cornerIds;
  for (std::size_t v = 0; v < Vertices.size(); ++v)
  {
    if (!polygonsOf[v].empty())
    {
      cornerIds.push_back(static_cast<Index>(v));
    }
  }
  Points positions(3, static_cast<Eigen::Index>(cornerIds.size()));
  for (std::size_t c = 0; c < cornerIds.size(); ++c)
  {
    positions.col(static_cast<Eigen::Index>(c)) =
      Vertices[static_cast<std::size_t>(cornerIds[c])].Position;
  }
  const PointIndex vertexIndex(std::move(positions));
  std::vector<std::size_t> candidates;
  for (const Tip& tip : PendingTips)
  {
    const GraphVertex& t = Vertices[static_cast<std::size_t>(tip.Vertex)];
    const Eigen::Vector3d n = Mesh.FaceNormal(t.Face);
    candidates.clear();
    if (tip.Anchor >= 0)
    {
      candidates = polygonsOf[static_cast<std::size_t>(tip.Anchor)];
    }
    else
    {
      for (const Neighbor& near : vertexIndex.Nearest(t.Position, 12))
      {
        const auto& of =
          polygonsOf[static_cast<std::size_t>(cornerIds[static_cast<std::size_t>(near.Id)])];
        candidates.insert(candidates.end(), of.begin(), of.end());
      }
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    // The face containing the tip in its tangent plane (with its anchor), nearest centroid
    // first; every face if none of the candidates does (a face with long sides).
    std::size_t chosen = Polygons.size();
    double nearest = std::numeric_limits<double>::infinity();
    for (int pass = 0; pass < 2 && chosen == Polygons.size(); ++pass)
    {
      if (pass == 1)
      {
        candidates.resize(Polygons.size());
        for (std::size_t p = 0; p < Polygons.size(); ++p)
        {
          candidates[p] = p;
        }
      }
      for (const std::size_t p : candidates)
      {
        const std::vector<Eigen::Vector3d> corners = CornerPositions(Polygons[p]);
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3d& c : corners)
        {
          centroid += c;
        }
        centroid /= static_cast<double>(corners.size());
        const double d = (centroid - t.Position).norm();
        const bool hasAnchor = tip.Anchor >= 0 && std::find(Polygons[p].begin(), Polygons[p].end(),
                                                    tip.Anchor) != Polygons[p].end();
        if (d < nearest && (hasAnchor || tip.Anchor < 0) && PolygonNormal(corners).dot(n) > 0 &&
            ContainsProjected(corners, t.Position, n))
        {
          nearest = d;
          chosen = p;
        }
      }
    }
    if (chosen == Polygons.size())
    {
      ++NumDropped;
      continue;
    }
    std::vector<Index> polygon = Polygons[chosen];
    if (std::find(polygon.begin(), polygon.end(), tip.Vertex) != polygon.end())
    {
      ++NumJoined; // the walks made it a corner of the face around it already
      continue;
    }
    const std::size_t m = polygon.size();
    std::size_t start = 0;
    if (tip.Anchor >= 0)
    {
      start = static_cast<std::size_t>(
        std::find(polygon.begin(), polygon.end(), tip.Anchor) - polygon.begin());
    }
    else
    {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < m; ++i)
      {
        const double d =
          (Vertices[static_cast<std::size_t>(polygon[i])].Position - t.Position).norm();
        if (d < best)
        {
          best = d;
          start = i;
        }
      }
    }
    std::vector<std::vector<Index>> pieces;
    std::size_t j = 0;
    for (; j + 2 <= m; j += 2)
    {
      pieces.push_back({ tip.Vertex, polygon[(start + j) % m], polygon[(start + j + 1) % m],
        polygon[(start + j + 2) % m] });
    }
    if (m % 2 == 1)
    {
      pieces.push_back({ tip.Vertex, polygon[(start + m - 1) % m], polygon[start] });
    }
    Polygons[chosen] = pieces[0];
    index(chosen);
    for (std::size_t k = 1; k < pieces.size(); ++k)
    {
      Polygons.push_back(pieces[k]);
      index(Polygons.size() - 1);
    }
    ++NumJoined;
  }
  PendingTips.clear();
}

} // namespace quads
} // namespace pqmesh
