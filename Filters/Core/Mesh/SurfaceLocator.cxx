#include "Mesh/SurfaceLocator.h"

#include "Mesh/TriangleGeometry.h"

namespace pqmesh
{

namespace
{
// Only vertices with faces: an isolated vertex nearest to the point has no face to offer.
std::vector<Index> ReferencedVertices(const TriangleMesh& mesh)
{
  std::vector<Index> referenced;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    if (mesh.IsReferenced(v))
    {
      referenced.push_back(v);
    }
  }
  return referenced;
}

Points Coordinates(const TriangleMesh& mesh, const std::vector<Index>& vertices)
{
  Points where(3, static_cast<Index>(vertices.size()));
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    where.col(static_cast<Index>(i)) = mesh.Point(vertices[i]);
  }
  return where;
}
} // namespace

SurfaceLocator::SurfaceLocator(const TriangleMesh& mesh)
  : Mesh(mesh)
  , Referenced(ReferencedVertices(mesh))
  , Vertices(Coordinates(mesh, Referenced))
  , Scratch(static_cast<std::size_t>(mesh.NumVertices()), 0)
{
}

SurfacePoint SurfaceLocator::Locate(const Eigen::Vector3d& point) const
{
  SurfacePoint best;
  if (Referenced.empty())
  {
    return best;
  }
  const Index nearest = Referenced[static_cast<std::size_t>(Vertices.Nearest(point).Id)];
  CollectRings(Mesh, nearest, 2, Ring, Scratch);
  double bestSquared = 0;
  for (const Index v : Ring)
  {
    for (const Index f : Mesh.VertexFaces(v))
    {
      const Face& face = Mesh.GetFace(f);
      const Eigen::Vector3d lambda = ClosestPointBarycentric(
        point, Mesh.Point(face[0]), Mesh.Point(face[1]), Mesh.Point(face[2]));
      const Eigen::Vector3d on = lambda[0] * Mesh.Point(face[0]) + lambda[1] * Mesh.Point(face[1]) +
                                 lambda[2] * Mesh.Point(face[2]);
      const double squared = (on - point).squaredNorm();
      if (best.Face == kInvalidIndex || squared < bestSquared ||
          (squared == bestSquared && f < best.Face))
      {
        best.Face = f;
        best.Barycentric = lambda;
        best.Position = on;
        bestSquared = squared;
      }
    }
  }
  best.Distance = std::sqrt(bestSquared);
  return best;
}

} // namespace pqmesh
