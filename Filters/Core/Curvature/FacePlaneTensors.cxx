#include "Curvature/FacePlaneTensors.h"

#include "Curvature/CurvatureField.h"

namespace pqmesh
{

Eigen::Matrix2d TensorInBasis(
  const PrincipalFieldView& field, Index v, const Eigen::Vector3d& w1, const Eigen::Vector3d& w2)
{
  const Eigen::Vector3d n = field.Normals.col(v);
  const Eigen::Vector3d e1 = field.Directions1.col(v);
  const Eigen::Vector3d e2 = field.Directions2.col(v);
  // Dual basis in the tangent plane: e1*·e1 = 1, e1*·e2 = 0, e1*·n = 0.
  const Eigen::Vector3d d1 = e2.cross(n) / e1.dot(e2.cross(n));
  const Eigen::Vector3d d2 = n.cross(e1) / e2.dot(n.cross(e1));
  const double k1 = field.Curvatures(0, v);
  const double k2 = field.Curvatures(1, v);
  const Eigen::Vector3d Tw1 = k1 * e1 * d1.dot(w1) + k2 * e2 * d2.dot(w1);
  const Eigen::Vector3d Tw2 = k1 * e1 * d1.dot(w2) + k2 * e2 * d2.dot(w2);
  Eigen::Matrix2d m;
  m << w1.dot(Tw1), w1.dot(Tw2), w2.dot(Tw1), w2.dot(Tw2);
  return m;
}

bool CornersAgreeWithFace(const TriangleMesh& mesh, const PrincipalFieldView& field, Index f)
{
  const Eigen::Vector3d normal = mesh.FaceNormal(f);
  if (!normal.allFinite() || !(normal.squaredNorm() > 0.5))
  {
    return false;
  }
  for (const Index v : mesh.GetFace(f))
  {
    if (!(field.Normals.col(v).dot(normal) > kLargestNormalTurnCosine))
    {
      return false;
    }
  }
  return true;
}

FacePlaneTensors ComputeFacePlaneTensors(
  const TriangleMesh& mesh, const PrincipalFieldView& field, Index f)
{
  FacePlaneTensors ft;
  const Face& face = mesh.GetFace(f);
  const Eigen::Vector3d p0 = mesh.Point(face[0]);
  const Eigen::Vector3d normal = (mesh.Point(face[1]) - p0).cross(mesh.Point(face[2]) - p0);
  ft.Origin = p0;
  if (!(normal.norm() > 0) || !CornersAgreeWithFace(mesh, field, f))
  {
    return ft;
  }
  ft.Normal = normal.normalized();
  TangentFrame(ft.Normal, ft.T1, ft.T2);
  for (int i = 0; i < 3; ++i)
  {
    const Index v = face[i];
    const Eigen::Vector3d n = field.Normals.col(v);
    // The face frame carried into v's tangent plane: T rotated into the face's plane.
    const Eigen::Vector3d w1 = TransportTangent(ft.T1, ft.Normal, n);
    const Eigen::Vector3d w2 = TransportTangent(ft.T2, ft.Normal, n);
    ft.Tensors[i] = TensorInBasis(field, v, w1, w2);
    const Eigen::Vector3d q = mesh.Point(v) - p0;
    ft.Corners[i] = { q.dot(ft.T1), q.dot(ft.T2) };
  }
  ft.Usable = true;
  return ft;
}

} // namespace pqmesh
