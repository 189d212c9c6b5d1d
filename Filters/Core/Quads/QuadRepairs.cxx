// Stage 5, repairs: facing T-junctions joined, boundary ends snapped, faces cut convex.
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

void Extractor::JoinFacingTJunctions()
{
  const double straight = 150.0 * M_PI / 180.0;
  const std::size_t count = Polygons.size();
  for (std::size_t p = 0; p < count; ++p)
  {
    std::vector<Index>& polygon = Polygons[p];
    if (polygon.size() != 6)
    {
      continue;
    }
    std::array<double, 6> angle{};
    for (std::size_t i = 0; i < 6; ++i)
    {
      const Eigen::Vector3d c = Vertices[static_cast<std::size_t>(polygon[i])].Position;
      angle[i] = Angle(Vertices[static_cast<std::size_t>(polygon[(i + 5) % 6])].Position - c,
        Vertices[static_cast<std::size_t>(polygon[(i + 1) % 6])].Position - c);
    }
    for (std::size_t i = 0; i < 3; ++i)
    {
      const Index a = polygon[i];
      const Index b = polygon[i + 3];
      if (angle[i] > straight && angle[i + 3] > straight &&
          Vertices[static_cast<std::size_t>(a)].Kind == kVertexEnd &&
          Vertices[static_cast<std::size_t>(b)].Kind == kVertexEnd)
      {
        const std::vector<Index> second{ b, polygon[(i + 4) % 6], polygon[(i + 5) % 6], a };
        polygon = { a, polygon[i + 1], polygon[i + 2], b };
        Polygons.push_back(second);
        ++NumFacing;
        break;
      }
    }
  }
}

void Extractor::SnapBoundaryEnds()
{
  std::vector<double> lengths;
  for (const std::vector<Index>& polygon : Polygons)
  {
    for (std::size_t i = 0; i < polygon.size(); ++i)
    {
      lengths.push_back(
        (Vertices[static_cast<std::size_t>(polygon[i])].Position -
          Vertices[static_cast<std::size_t>(polygon[(i + 1) % polygon.size()])].Position)
          .norm());
    }
  }
  if (lengths.empty())
  {
    return;
  }
  std::nth_element(lengths.begin(),
    lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
  const double reach = Options.BoundarySnap * lengths[lengths.size() / 2];

  std::vector<std::vector<std::size_t>> facesOf(Vertices.size());
  for (std::size_t p = 0; p < Polygons.size(); ++p)
  {
    for (const Index v : Polygons[p])
    {
      facesOf[static_cast<std::size_t>(v)].push_back(p);
    }
  }
  auto vertex = [&](Index v) -> GraphVertex& { return Vertices[static_cast<std::size_t>(v)]; };
  auto distance = [&](Index a, Index b)
  { return (vertex(a).Position - vertex(b).Position).norm(); };
  // The one family a boundary vertex's line belongs to (0 or 1), -1 for a corner.
  auto family = [&](Index v)
  {
    const GraphVertex& g = vertex(v);
    if (g.Kind != kVertexBoundary)
    {
      return -1;
    }
    const bool first = g.Lines[0] != kInvalidIndex;
    const bool second = g.Lines[1] != kInvalidIndex;
    return first != second ? (first ? 0 : 1) : -2;
  };
  // The faces other than `except` holding both a and b.
  auto sharedFaces = [&](Index a, Index b, std::size_t except)
  {
    std::vector<std::size_t> shared;
    for (const std::size_t p : facesOf[static_cast<std::size_t>(a)])
    {
      const std::vector<Index>& polygon = Polygons[p];
      if (p != except && std::find(polygon.begin(), polygon.end(), b) != polygon.end())
      {
        shared.push_back(p);
      }
    }
    return shared;
  };
  std::vector<bool> touched(Vertices.size(), false);
  for (const GraphEdge& edge : Edges)
  {
    const Index a = edge.From;
    const Index b = edge.To;
    if (!edge.Boundary || a == b || touched[static_cast<std::size_t>(a)] ||
        touched[static_cast<std::size_t>(b)] || distance(a, b) > reach)
    {
      continue;
    }
    const int fa = family(a);
    const int fb = family(b);
    // Two lines of different families, or a line and a corner (which stays where it is).
    if (fa == -2 || fb == -2 || (fa < 0 && fb < 0) || fa == fb)
    {
      continue;
    }
    const std::vector<std::size_t> holders = sharedFaces(a, b, Polygons.size());
    if (holders.size() != 1)
    {
      continue;
    }
    const std::size_t face = holders[0];
    const std::vector<Index>& polygon = Polygons[face];
    // The boundary edge must be a side of the face (not two corners of it elsewhere).
    const auto ia =
      static_cast<std::size_t>(std::find(polygon.begin(), polygon.end(), a) - polygon.begin());
    if (polygon[(ia + 1) % polygon.size()] != b &&
        polygon[(ia + polygon.size() - 1) % polygon.size()] != b)
    {
      continue;
    }
    std::vector<Index> merged{ a, b };
    if (polygon.size() == 3)
    {
      // The triangle's third corner must be the crossing of the two lines, close by.
      const Index x = polygon[0] != a && polygon[0] != b
                        ? polygon[0]
                        : (polygon[1] != a && polygon[1] != b ? polygon[1] : polygon[2]);
      const GraphVertex& c = vertex(x);
      if (fa < 0 || fb < 0 || c.Kind != kVertexCrossing || touched[static_cast<std::size_t>(x)] ||
          c.Lines[static_cast<std::size_t>(fa)] != vertex(a).Lines[static_cast<std::size_t>(fa)] ||
          c.Lines[static_cast<std::size_t>(fb)] != vertex(b).Lines[static_cast<std::size_t>(fb)] ||
          distance(x, a) > reach || distance(x, b) > reach)
      {
        continue;
      }
      const std::vector<std::size_t> besideA = sharedFaces(x, a, face);
      const std::vector<std::size_t> besideB = sharedFaces(x, b, face);
      if (besideA.size() != 1 || besideB.size() != 1 || Polygons[besideA[0]].size() < 5 ||
          Polygons[besideB[0]].size() < 5)
      {
        continue;
      }
      merged.push_back(x);
    }
    else if (polygon.size() < 5)
    {
      continue;
    }
    // The survivor: the corner if there is one, else a at the middle of the boundary edge.
    const Index keep = fa < 0 ? a : (fb < 0 ? b : a);
    GraphVertex& survivor = vertex(keep);
    std::array<Index, 2> lines{ kInvalidIndex, kInvalidIndex };
    for (const auto& [v, f] : { std::pair{ a, fa }, std::pair{ b, fb } })
    {
      if (f >= 0)
      {
        lines[static_cast<std::size_t>(f)] = vertex(v).Lines[static_cast<std::size_t>(f)];
      }
    }
    survivor.Lines = lines;
    if (fa >= 0 && fb >= 0)
    {
      const PathPoint middle = PointAlong(edge.Path, 0.5);
      survivor.Position = middle.Position;
      survivor.Face = middle.Face;
    }
    for (const Index v : merged)
    {
      touched[static_cast<std::size_t>(v)] = true;
      if (v == keep)
      {
        continue;
      }
      for (const std::size_t p : facesOf[static_cast<std::size_t>(v)])
      {
        std::vector<Index>& loop = Polygons[p];
        std::replace(loop.begin(), loop.end(), v, keep);
        facesOf[static_cast<std::size_t>(keep)].push_back(p);
      }
    }
    for (const std::size_t p : facesOf[static_cast<std::size_t>(keep)])
    {
      // Collapse the repeats the merge left next to each other (cyclically).
      std::vector<Index>& loop = Polygons[p];
      std::vector<Index> collapsed;
      for (std::size_t i = 0; i < loop.size(); ++i)
      {
        if (loop[i] != loop[(i + 1) % loop.size()])
        {
          collapsed.push_back(loop[i]);
        }
      }
      loop = collapsed.size() >= 3 ? collapsed : std::vector<Index>{};
    }
    ++NumSnapped;
  }
  Polygons.erase(std::remove_if(Polygons.begin(), Polygons.end(),
                   [](const std::vector<Index>& polygon) { return polygon.empty(); }),
    Polygons.end());
}

void Extractor::CutPolygons(bool allPolygons)
{
  std::vector<std::vector<Index>> result;
  for (const std::vector<Index>& polygon : Polygons)
  {
    const std::vector<Eigen::Vector3d> corners = CornerPositions(polygon);
    std::vector<Eigen::Vector2d> uv(corners.size());
    const Eigen::Vector3d normal = PolygonNormal(corners);
    const auto basis =
      TangentBasis(normal.norm() > 0 ? normal.normalized() : Eigen::Vector3d::UnitZ());
    for (std::size_t i = 0; i < corners.size(); ++i)
    {
      const Eigen::Vector3d c = corners[i] - corners[0]; // local: site coordinates keep digits
      uv[i] = Eigen::Vector2d(c.dot(basis[0]), c.dot(basis[1]));
    }
    const bool keep =
      allPolygons ? polygon.size() == 4 && ConvexMinimumAngle(uv) > 0.0 : NearlyConvex(uv);
    if (polygon.size() == 3 || keep)
    {
      result.push_back(polygon);
      continue;
    }
    std::vector<Index> local(polygon.size());
    for (std::size_t i = 0; i < polygon.size(); ++i)
    {
      local[i] = static_cast<Index>(i);
    }
    std::vector<std::vector<Index>> pieces;
    CutConvex(uv, local, pieces);
    for (const std::vector<Index>& piece : pieces)
    {
      std::vector<Index> global;
      for (Index i : piece)
      {
        global.push_back(polygon[static_cast<std::size_t>(i)]);
      }
      result.push_back(std::move(global));
    }
    ++NumSplit;
  }
  Polygons = std::move(result);
}

} // namespace quads
} // namespace pqmesh
