// PolygonMesh: points and polygons of any size, as read from a file or made by a stage.
#pragma once

#include "Support/Types.h"

#include <array>
#include <vector>

namespace pqmesh
{

/// Points (3×N) and polygons as compressed rows of vertex indices, in file order. Nothing is
/// validated: see MeshValidation.h.
struct PolygonMesh
{
  Points Coordinates = Points(3, 0);
  CompressedRows Polygons;

  Index NumPoints() const { return static_cast<Index>(Coordinates.cols()); }
  Index NumPolygons() const { return static_cast<Index>(Polygons.NumRows()); }
};

/// The undirected edges of `polygons` (consecutive vertices, cyclically), each once, as sorted
/// vertex pairs in increasing order. Indices must be valid.
std::vector<std::array<Index, 2>> UniqueEdges(const CompressedRows& polygons);

/// Mean length of `edges` (e.g. from UniqueEdges); 0 without edges.
double MeanEdgeLength(const Points& points, const std::vector<std::array<Index, 2>>& edges);

} // namespace pqmesh
