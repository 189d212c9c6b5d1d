#include "Mesh/PolygonMesh.h"

#include <algorithm>

namespace pqmesh
{

std::vector<std::array<Index, 2>> UniqueEdges(const CompressedRows& polygons)
{
  std::vector<std::array<Index, 2>> edges;
  edges.reserve(polygons.Values.size());
  for (std::size_t p = 0; p < polygons.NumRows(); ++p)
  {
    const Span<Index> polygon = polygons.Row(static_cast<Index>(p));
    for (std::size_t i = 0; i < polygon.size(); ++i)
    {
      const Index a = polygon[i];
      const Index b = polygon[(i + 1) % polygon.size()];
      if (a != b)
      {
        edges.push_back({ std::min(a, b), std::max(a, b) });
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

double MeanEdgeLength(const Points& points, const std::vector<std::array<Index, 2>>& edges)
{
  double sum = 0.0;
  for (const auto& e : edges)
  {
    sum += (points.col(e[0]) - points.col(e[1])).norm();
  }
  return edges.empty() ? 0.0 : sum / static_cast<double>(edges.size());
}

} // namespace pqmesh
