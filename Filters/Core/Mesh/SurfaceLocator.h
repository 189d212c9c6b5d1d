// The point of a triangle mesh nearest to a point in space: where user-given points (manual
// umbilics, seeds) go on the surface.
#pragma once

#include "Mesh/PointIndex.h"
#include "Mesh/TriangleMesh.h"

#include <cstdint>
#include <vector>

namespace pqmesh
{

/// A point on a face of the mesh.
struct SurfacePoint
{
  Index Face = kInvalidIndex;
  /// In the corner order of the mesh's face, summing to 1, each in [0, 1].
  Eigen::Vector3d Barycentric = Eigen::Vector3d::Constant(1.0 / 3);
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  /// From the query point.
  double Distance = 0;
};

/// Finds the nearest point among the faces within two rings of the nearest vertex (exact for
/// points near the surface, which is what it is for). Built in O(V log V); Locate is O(log V).
/// Locate uses scratch space: one locator per thread.
class SurfaceLocator
{
public:
  explicit SurfaceLocator(const TriangleMesh& mesh);

  /// Face kInvalidIndex when the mesh has no face. Ties go to the lower face id.
  SurfacePoint Locate(const Eigen::Vector3d& point) const;

private:
  const TriangleMesh& Mesh;
  std::vector<Index> Referenced; ///< the vertices with faces, indexed by Vertices
  PointIndex Vertices;
  mutable std::vector<Index> Ring;
  mutable std::vector<std::uint8_t> Scratch; ///< one per vertex, all 0 between calls
};

} // namespace pqmesh
