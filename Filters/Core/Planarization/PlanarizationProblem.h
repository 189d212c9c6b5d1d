// Stage 6's problem: the input checked, the constraints, corners, fairness triples and fixed
// vertices of a polygon mesh.
#pragma once

#include "Planarization/PlanarityConstraints.h"
#include "Planarization/Planarization.h"

#include <algorithm>
#include <array>
#include <vector>

namespace pqmesh
{
namespace planarization
{

/// Directed boundary edges of a polygon mesh: those whose reverse no face has.
std::vector<std::array<Index, 2>> BoundaryEdges(const PolygonMesh& mesh);

template<std::size_t N>
bool Distinct(std::array<Index, N> vertices)
{
  std::sort(vertices.begin(), vertices.end());
  return std::adjacent_find(vertices.begin(), vertices.end()) == vertices.end();
}

struct Problem
{
  std::vector<std::array<Index, 3>> Triples; ///< (v⁻, v, v⁺) of the fairness term
  std::vector<Constraint> Constraints;
  std::vector<FaceCorner> Corners;
  std::vector<char> Fixed;
};

void CheckInput(const PolygonMesh& mesh, const TriangleMesh& reference,
  const std::vector<std::array<Index, 2>>& lineIds, const PlanarizationOptions& options);

Problem SetUp(const PolygonMesh& mesh, const std::vector<std::array<Index, 2>>& lineIds,
  const PlanarizationOptions& options);

} // namespace planarization
} // namespace pqmesh
