#include "Mesh/VertexNormals.h"

#include "Support/Parallel.h"

#include <cmath>

namespace pqmesh
{

Points ComputeVertexNormals(const TriangleMesh& mesh, NormalWeighting weighting)
{
  const Points& p = mesh.GetPoints();
  Points normals = Points::Zero(3, mesh.NumVertices());
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    const Face& t = mesh.GetFace(f);
    const Eigen::Vector3d scaled = (p.col(t[1]) - p.col(t[0])).cross(p.col(t[2]) - p.col(t[0]));
    if (weighting == NormalWeighting::Area)
    {
      for (Index v : t)
      {
        normals.col(v) += scaled;
      }
      continue;
    }
    const Eigen::Vector3d unit = scaled.normalized();
    for (int i = 0; i < 3; ++i)
    {
      const Eigen::Vector3d a = p.col(t[(i + 1) % 3]) - p.col(t[i]);
      const Eigen::Vector3d b = p.col(t[(i + 2) % 3]) - p.col(t[i]);
      // atan2 of |a×b| and a·b is accurate for small and large angles alike.
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
      normals.col(t[i]) += angle * unit;
    }
  }
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const double length = normals.col(v).norm();
    if (length > 0)
    {
      normals.col(v) /= length;
    }
  }
  return normals;
}

Points ComputeFaceNormals(const TriangleMesh& mesh)
{
  Points normals(3, mesh.NumFaces());
  ParallelFor(mesh.NumFaces(),
    [&](Index begin, Index end)
    {
      for (Index f = begin; f < end; ++f)
      {
        normals.col(f) = mesh.FaceNormal(f);
      }
    });
  return normals;
}

} // namespace pqmesh
