// Stage 6's closeness term: the closest points of the reference surface, with its normals.
#pragma once

#include "Mesh/SurfaceLocator.h"
#include "Mesh/TriangleMesh.h"
#include "Mesh/VertexNormals.h"
#include "Planarization/PlanarityConstraints.h"

#include <memory>
#include <mutex>
#include <vector>

namespace pqmesh
{
namespace planarization
{

/// Closest points on the reference with its interpolated normals; one locator per worker.
class ReferenceProjector
{
public:
  explicit ReferenceProjector(const TriangleMesh& reference)
    : Reference(reference)
    , Normals(ComputeVertexNormals(reference))
  {
  }

  struct Foot
  {
    Vector3 Point;
    Vector3 Normal;
    double Distance = 0;
  };

  void Project(const Points& x, const std::vector<Index>& vertices, std::vector<Foot>& feet);

private:
  std::unique_ptr<SurfaceLocator> Acquire();
  void Release(std::unique_ptr<SurfaceLocator> locator)
  {
    std::lock_guard<std::mutex> lock(PoolMutex);
    Pool.push_back(std::move(locator));
  }

  const TriangleMesh& Reference;
  Points Normals;
  std::mutex PoolMutex;
  std::vector<std::unique_ptr<SurfaceLocator>> Pool;
};

} // namespace planarization
} // namespace pqmesh
