#include "Curvature/CurvatureField.h"

#include <Eigen/Eigenvalues>

#include <algorithm>

namespace pqmesh
{

CurvatureField::CurvatureField(Index numVertices)
  : Normals(Points::Zero(3, numVertices))
  , Curvatures(Eigen::Matrix2Xd::Zero(2, numVertices))
  , Directions1(Points::Zero(3, numVertices))
  , Directions2(Points::Zero(3, numVertices))
  , Valid(numVertices, 0)
  , Flags(numVertices, 0)
  , Diagnostic(numVertices, 0.0)
{
}

std::size_t CurvatureField::NumValid() const
{
  return static_cast<std::size_t>(std::count(Valid.begin(), Valid.end(), 1));
}

void TangentFrame(const Eigen::Vector3d& normal, Eigen::Vector3d& t1, Eigen::Vector3d& t2)
{
  t1 = normal.unitOrthogonal();
  t2 = normal.cross(t1);
}

void CurvatureField::SetFromShapeOperator(
  Index v, const Eigen::Vector3d& normal, const Eigen::Matrix3d& L)
{
  Eigen::Vector3d t1, t2;
  TangentFrame(normal, t1, t2);
  Eigen::Matrix<double, 3, 2> T;
  T << t1, t2;
  Eigen::Matrix2d S = T.transpose() * L * T;
  S(0, 1) = S(1, 0) = 0.5 * (S(0, 1) + S(1, 0));
  if (!S.allFinite() || !normal.allFinite())
  {
    SetInvalid(v, normal);
    return;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(S);
  const Eigen::Vector3d e1 = (T * eigen.eigenvectors().col(1)).normalized();
  Normals.col(v) = normal;
  Curvatures(0, v) = eigen.eigenvalues()(1);
  Curvatures(1, v) = eigen.eigenvalues()(0);
  Directions1.col(v) = e1;
  Directions2.col(v) = normal.cross(e1); // e1 x e2 = n
  Valid[v] = 1;
}

void CurvatureField::SetInvalid(Index v, const Eigen::Vector3d& normal)
{
  const bool usable = normal.allFinite() && normal.squaredNorm() > 0.5;
  const Eigen::Vector3d n = usable ? normal : Eigen::Vector3d::UnitZ();
  Eigen::Vector3d t1, t2;
  TangentFrame(n, t1, t2);
  Normals.col(v) = usable ? n : Eigen::Vector3d::Zero();
  Curvatures.col(v).setZero();
  Directions1.col(v) = t1;
  Directions2.col(v) = t2;
  Valid[v] = 0;
  Diagnostic[v] = 0.0;
}

Eigen::Matrix3d CurvatureField::Tensor(Index v) const
{
  const Eigen::Vector3d e1 = Directions1.col(v);
  const Eigen::Vector3d e2 = Directions2.col(v);
  return Curvatures(0, v) * e1 * e1.transpose() + Curvatures(1, v) * e2 * e2.transpose();
}

} // namespace pqmesh
