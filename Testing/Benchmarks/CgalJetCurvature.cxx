#include "CgalJetCurvature.h"

#include "Mesh/VertexNormals.h"

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <vector>

namespace pqmesh
{
namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using MongeFitting = CGAL::Monge_via_jet_fitting<Kernel>;
} // namespace

/// CGAL's jet fit over the `rings`-ring of every vertex, fitting degree = Monge degree =
/// `degree`, converted to a CurvatureField in our convention. Vertices with fewer than
/// (d+1)(d+2)/2 neighbourhood points, or a non-finite result, are invalid.
CurvatureField CgalJetCurvature(const TriangleMesh& mesh, int rings, int degree)
{
  const Points normals = ComputeVertexNormals(mesh);
  CurvatureField field(mesh.NumVertices());
  std::vector<Index> neighborhood;
  std::vector<std::uint8_t> scratch(static_cast<std::size_t>(mesh.NumVertices()), 0);
  std::vector<Kernel::Point_3> points;
  MongeFitting fitting;
  const std::size_t minPoints = static_cast<std::size_t>((degree + 1) * (degree + 2) / 2);
  const auto d = static_cast<std::size_t>(degree);
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Eigen::Vector3d normal = normals.col(v);
    if (!mesh.IsReferenced(v))
    {
      field.SetInvalid(v, normal);
      continue;
    }
    CollectRings(mesh, v, rings, neighborhood, scratch); // v first: CGAL's origin
    if (neighborhood.size() < minPoints)
    {
      field.SetInvalid(v, normal);
      continue;
    }
    points.clear();
    for (Index w : neighborhood)
    {
      const Eigen::Vector3d p = mesh.Point(w);
      points.emplace_back(p.x(), p.y(), p.z());
    }
    MongeFitting::Monge_form monge = fitting(points.begin(), points.end(), d, d);
    monge.comply_wrt_given_normal(Kernel::Vector_3(normal.x(), normal.y(), normal.z()));

    const Kernel::Vector_3 cn = monge.normal_direction();
    const Kernel::Vector_3 cmin = monge.minimal_principal_direction();
    const Eigen::Vector3d n = Eigen::Vector3d(cn.x(), cn.y(), cn.z()).normalized();
    // Ours = minus CGAL's: our maximal curvature is CGAL's minimal one, negated.
    double k1 = -monge.principal_curvatures(1);
    double k2 = -monge.principal_curvatures(0);
    Eigen::Vector3d e1(cmin.x(), cmin.y(), cmin.z());
    if (k1 < k2) // CGAL sorts k_max >= k_min; keep the field's invariant whatever happens
    {
      std::swap(k1, k2);
      const Kernel::Vector_3 cmax = monge.maximal_principal_direction();
      e1 = Eigen::Vector3d(cmax.x(), cmax.y(), cmax.z());
    }
    e1 = (e1 - e1.dot(n) * n).normalized();
    if (!std::isfinite(k1) || !std::isfinite(k2) || !n.allFinite() || !e1.allFinite())
    {
      field.SetInvalid(v, normal);
      continue;
    }
    field.Normals.col(v) = n;
    field.Curvatures(0, v) = k1;
    field.Curvatures(1, v) = k2;
    field.Directions1.col(v) = e1;
    field.Directions2.col(v) = n.cross(e1); // e1 x e2 = n
    field.Valid[v] = 1;
    field.Diagnostic[v] = fitting.condition_number();
  }
  return field;
}

} // namespace pqmesh
