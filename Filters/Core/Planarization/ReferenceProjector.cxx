#include "Planarization/ReferenceProjector.h"

#include "Support/Parallel.h"

#include <algorithm>

namespace pqmesh
{
namespace planarization
{

void ReferenceProjector::Project(
  const Points& x, const std::vector<Index>& vertices, std::vector<Foot>& feet)
{
  feet.resize(vertices.size());
  ParallelFor(
    static_cast<Index>(vertices.size()),
    [&](Index begin, Index end)
    {
      std::unique_ptr<SurfaceLocator> locator = Acquire();
      for (Index i = begin; i < end; ++i)
      {
        const SurfacePoint p = locator->Locate(x.col(vertices[static_cast<std::size_t>(i)]));
        Foot& foot = feet[static_cast<std::size_t>(i)];
        const Face& face = Reference.GetFace(p.Face);
        Vector3 n = p.Barycentric[0] * Normals.col(face[0]) +
                    p.Barycentric[1] * Normals.col(face[1]) +
                    p.Barycentric[2] * Normals.col(face[2]);
        foot.Normal = n.norm() > 0 ? Vector3(n.normalized()) : Reference.FaceNormal(p.Face);
        foot.Point = p.Position;
        foot.Distance = p.Distance;
      }
      Release(std::move(locator));
    },
    256);
}

std::unique_ptr<SurfaceLocator> ReferenceProjector::Acquire()
{
  {
    std::lock_guard<std::mutex> lock(PoolMutex);
    if (!Pool.empty())
    {
      auto locator = std::move(Pool.back());
      Pool.pop_back();
      return locator;
    }
  }
  return std::make_unique<SurfaceLocator>(Reference);
}

} // namespace planarization
} // namespace pqmesh
