// Stage 5, edges: along the lines between their vertices, and along the boundary loops.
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

double Extractor::ArcGap(Index l, double p, double q) const
{
  const std::vector<double>& arc = Arc[static_cast<std::size_t>(l)];
  const auto at = [&arc](double t)
  {
    const std::size_t k = std::min(static_cast<std::size_t>(t), arc.size() - 2);
    return arc[k] + (t - static_cast<double>(k)) * (arc[k + 1] - arc[k]);
  };
  const double gap = std::abs(at(p) - at(q));
  return Lines[static_cast<std::size_t>(l)].Closed ? std::min(gap, arc.back() - gap) : gap;
}

std::vector<PathPoint> Extractor::LinePath(
  const TracedLine& line, const Station& a, const Station& b, bool wrap) const
{
  std::vector<PathPoint> path;
  const std::size_t n = line.Points.size();
  path.push_back({ PointAt(line, a.Parameter), FaceAt(line, a.Parameter) });
  double end = b.Parameter;
  if (wrap)
  {
    end += static_cast<double>(n);
  }
  for (std::size_t j = static_cast<std::size_t>(std::floor(a.Parameter)) + 1;
       static_cast<double>(j) < end; ++j)
  {
    path.push_back({ line.Points[j % n], line.Faces[j % n] });
  }
  path.push_back({ PointAt(line, b.Parameter), FaceAt(line, b.Parameter) });
  return path;
}

void Extractor::BuildLineEdges()
{
  for (std::size_t i = 0; i < Lines.size(); ++i)
  {
    const TracedLine& line = Lines[i];
    std::vector<Station>& stations = Stations[i];
    std::sort(stations.begin(), stations.end());
    stations.erase(std::unique(stations.begin(), stations.end(),
                     [](const Station& a, const Station& b) { return a.Vertex == b.Vertex; }),
      stations.end());
    if (stations.empty())
    {
      continue;
    }
    const std::size_t count = stations.size();
    const std::size_t edges = line.Closed ? count : count - 1;
    for (std::size_t s = 0; s < edges; ++s)
    {
      const Station& a = stations[s];
      const Station& b = stations[(s + 1) % count];
      Edges.push_back(
        { a.Vertex, b.Vertex, LinePath(line, a, b, s + 1 == count), false, static_cast<Index>(i) });
    }
    if (!line.Closed)
    {
      // A free end is trimmed to the last vertex: a T-junction on the line crossed there.
      const double last = static_cast<double>(line.Points.size() - 1);
      const bool freeStart = stations.front().Parameter > 0.0;
      const bool freeEnd = stations.back().Parameter < last;
      for (const auto& [isFree, vertex] : { std::pair{ freeStart, stations.front().Vertex },
             std::pair{ freeEnd, stations.back().Vertex } })
      {
        if (isFree)
        {
          ++NumTrimmed;
          int& kind = Vertices[static_cast<std::size_t>(vertex)].Kind;
          kind = kind == kVertexCrossing ? kVertexEnd : kind;
        }
      }
    }
  }
}

void Extractor::BuildBoundaryEdges()
{
  // The network's median edge length sets the boundary tolerance.
  std::vector<double> lengths;
  for (const GraphEdge& e : Edges)
  {
    lengths.push_back((Vertices[static_cast<std::size_t>(e.From)].Position -
                       Vertices[static_cast<std::size_t>(e.To)].Position)
                        .norm());
  }
  double scale = 0.05 * Diagonal;
  if (!lengths.empty())
  {
    std::nth_element(lengths.begin(),
      lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
    // A sparse network's edges are long: the boundary still follows within 0.5% of the size.
    scale = std::min(scale, lengths[lengths.size() / 2]);
  }
  const double tolerance = Options.BoundaryTolerance * scale;
  const double cornerAngle = Options.CornerAngle * M_PI / 180.0;

  for (std::size_t l = 0; l < Mesh.BoundaryLoops().size(); ++l)
  {
    const std::vector<Index>& loop = Mesh.BoundaryLoops()[l];
    const std::size_t n = loop.size();
    std::vector<Station>& stations = LoopStations[l];
    auto point = [&](std::size_t k) { return Mesh.Point(loop[k % n]); };
    auto corner = [&](std::size_t k)
    {
      for (const Station& s : stations)
      {
        const double gap = std::abs(s.Parameter - static_cast<double>(k % n));
        if (std::min(gap, static_cast<double>(n) - gap) < 1e-3)
        {
          return; // a line ends there already
        }
      }
      const Index v = AddVertex(point(k), Mesh.VertexFaces(loop[k % n])[0], kVertexCorner);
      stations.push_back({ static_cast<double>(k % n), v });
    };
    for (std::size_t k = 0; k < n; ++k)
    {
      if (Angle(point(k) - point(k + n - 1), point(k + 1) - point(k)) > cornerAngle)
      {
        corner(k);
      }
    }
    // At least three vertices per loop.
    while (stations.size() < 3)
    {
      std::sort(stations.begin(), stations.end());
      double gapStart = 0.0;
      double gapLength = static_cast<double>(n);
      for (std::size_t s = 0; s < stations.size(); ++s)
      {
        const double a = stations[s].Parameter;
        const double b = stations[(s + 1) % stations.size()].Parameter +
                         (s + 1 == stations.size() ? static_cast<double>(n) : 0.0);
        if (s == 0 || b - a > gapLength)
        {
          gapStart = a;
          gapLength = b - a;
        }
      }
      const std::size_t middle =
        static_cast<std::size_t>(std::lround(gapStart + 0.5 * gapLength)) % n;
      bool taken = false;
      for (const Station& s : stations)
      {
        taken = taken || std::abs(s.Parameter - static_cast<double>(middle)) < 0.5;
      }
      if (taken)
      {
        break; // a loop of fewer than three edges' worth of room: leave it
      }
      corner(middle);
    }
    std::sort(stations.begin(), stations.end());
    // Edges between consecutive stations; a stretch farther than the tolerance from its
    // chord gets its farthest loop vertex as another corner (Douglas–Peucker).
    bool refined = true;
    while (refined)
    {
      refined = false;
      std::vector<Station> next;
      for (std::size_t s = 0; s < stations.size(); ++s)
      {
        const Station& a = stations[s];
        const Station& b = stations[(s + 1) % stations.size()];
        next.push_back(a);
        // Only the last station wraps around to the first (stations may share a parameter).
        const double end = b.Parameter + (s + 1 == stations.size() ? static_cast<double>(n) : 0.0);
        const Eigen::Vector3d pa = Vertices[static_cast<std::size_t>(a.Vertex)].Position;
        const Eigen::Vector3d pb = Vertices[static_cast<std::size_t>(b.Vertex)].Position;
        const Eigen::Vector3d chord = pb - pa;
        double farthest = tolerance;
        std::size_t at = n;
        for (std::size_t k = static_cast<std::size_t>(std::floor(a.Parameter)) + 1;
             static_cast<double>(k) < end; ++k)
        {
          const Eigen::Vector3d d = point(k) - pa;
          const double t =
            std::clamp(d.dot(chord) / std::max(chord.squaredNorm(), 1e-300), 0.0, 1.0);
          const double distance = (d - t * chord).norm();
          if (distance > farthest)
          {
            farthest = distance;
            at = k % n;
          }
        }
        if (at < n)
        {
          const Index v = AddVertex(point(at), Mesh.VertexFaces(loop[at])[0], kVertexCorner);
          next.push_back({ static_cast<double>(at), v });
          refined = true;
        }
      }
      stations = next;
      std::sort(stations.begin(), stations.end());
    }
    for (std::size_t s = 0; s < stations.size(); ++s)
    {
      const Station& a = stations[s];
      const Station& b = stations[(s + 1) % stations.size()];
      std::vector<PathPoint> path;
      const std::size_t ka = static_cast<std::size_t>(std::floor(a.Parameter));
      auto faceOf = [&](std::size_t k)
      {
        const Index e = Mesh.FindEdge(loop[k % n], loop[(k + 1) % n]);
        return Mesh.GetEdge(e).Faces[0];
      };
      path.push_back({ Vertices[static_cast<std::size_t>(a.Vertex)].Position, faceOf(ka) });
      const double end = b.Parameter + (s + 1 == stations.size() ? static_cast<double>(n) : 0.0);
      for (std::size_t k = ka + 1; static_cast<double>(k) < end; ++k)
      {
        path.push_back({ point(k), faceOf(k) });
      }
      path.push_back({ Vertices[static_cast<std::size_t>(b.Vertex)].Position,
        faceOf(static_cast<std::size_t>(std::floor(end)) % n) });
      Edges.push_back({ a.Vertex, b.Vertex, std::move(path), true });
    }
  }
}

void Extractor::SplitRepeatedEdges()
{
  std::vector<std::pair<std::array<Index, 2>, std::size_t>> keys;
  for (std::size_t e = 0; e < Edges.size(); ++e)
  {
    keys.push_back({ { std::min(Edges[e].From, Edges[e].To), std::max(Edges[e].From, Edges[e].To) },
      Edges[e].Boundary ? 0 : e + 1 });
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<std::size_t, int>> splits; // edge, number of split points
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    const std::size_t e = keys[k].second == 0 ? Edges.size() : keys[k].second - 1;
    const bool loop = keys[k].first[0] == keys[k].first[1];
    const bool repeated = k > 0 && keys[k].first == keys[k - 1].first;
    if (e < Edges.size() && (loop || repeated))
    {
      splits.push_back({ e, loop ? 2 : 1 });
    }
  }
  for (const auto& [e, count] : splits)
  {
    GraphEdge edge = Edges[e];
    std::vector<std::vector<PathPoint>> parts;
    if (count == 1)
    {
      auto halves = SplitPath(edge.Path, 0.5);
      parts = { halves[0], halves[1] };
    }
    else
    {
      auto first = SplitPath(edge.Path, 1.0 / 3.0);
      auto rest = SplitPath(first[1], 0.5);
      parts = { first[0], rest[0], rest[1] };
    }
    // The split vertices are on the edge's line.
    std::array<Index, 2> lines{ kInvalidIndex, kInvalidIndex };
    if (edge.Line >= 0)
    {
      lines[static_cast<std::size_t>(Lines[static_cast<std::size_t>(edge.Line)].Family - 1)] =
        edge.Line;
    }
    Index previous = edge.From;
    for (std::size_t p = 0; p < parts.size(); ++p)
    {
      Index next = edge.To;
      if (p + 1 < parts.size())
      {
        next = AddVertex(parts[p].back().Position, parts[p].back().Face, kVertexSplit);
        Vertices[static_cast<std::size_t>(next)].Lines = lines;
      }
      GraphEdge piece{ previous, next, parts[p], false, edge.Line };
      if (p == 0)
      {
        Edges[e] = std::move(piece);
      }
      else
      {
        Edges.push_back(std::move(piece));
      }
      previous = next;
    }
  }
}

} // namespace quads
} // namespace pqmesh
