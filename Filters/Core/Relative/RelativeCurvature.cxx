#include "Relative/RelativeCurvature.h"

#include "Support/Error.h"
#include "Support/Parallel.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace pqmesh
{

RelativeCurvatureField::RelativeCurvatureField(Index numVertices)
  : Curvatures(Eigen::Matrix2Xd::Zero(2, numVertices))
  , Directions1(Points::Zero(3, numVertices))
  , Directions2(Points::Zero(3, numVertices))
  , GaussImage(Points::Zero(3, numVertices))
  , Angles(static_cast<std::size_t>(numVertices), 0.0)
  , Valid(static_cast<std::size_t>(numVertices), 0)
  , NonConvex(static_cast<std::size_t>(numVertices), 0)
{
}

RelativeCurvatureField ComputeRelativeCurvature(
  const CurvatureField& surface, const RelativeSphere& sphere, const ProgressCallback& progress)
{
  const Index n = surface.NumVertices();
  RelativeCurvatureField field(n);
  ParallelProgress report(progress, static_cast<std::size_t>(n));
  const double toDegrees = 180 / std::acos(-1.0);
  ParallelFor(
    n,
    [&](Index begin, Index end)
    {
      for (Index v = begin; v < end && !report.Cancelled(); ++v)
      {
        const Eigen::Vector3d normal = surface.Normals.col(v);
        const Eigen::Vector3d t1 = surface.Directions1.col(v);
        const Eigen::Vector3d t2 = surface.Directions2.col(v);
        field.Directions1.col(v) = t1;
        field.Directions2.col(v) = t2;
        if (!surface.Valid[v])
        {
          continue;
        }
        const SupportSample sample = sphere.Evaluate(normal);
        // dν⁻¹ in S's principal frame.
        Eigen::Matrix<double, 3, 2> frame;
        frame << t1, t2;
        const Eigen::Matrix2d y = frame.transpose() * sample.InverseWeingarten * frame;
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> radii(y);
        const double largest = radii.eigenvalues()(1);
        if (!sample.Point.allFinite() || !y.allFinite() || !(largest > 0) ||
            !(radii.eigenvalues()(0) > 1e-12 * largest))
        {
          field.NonConvex[v] = 1;
          continue;
        }
        field.GaussImage.col(v) = sample.Point;
        const Eigen::Matrix2d root = radii.eigenvectors() *
                                     radii.eigenvalues().cwiseSqrt().asDiagonal() *
                                     radii.eigenvectors().transpose();
        const Eigen::Matrix2d shape = surface.Curvatures.col(v).asDiagonal();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> relative(root * shape * root);
        // Ascending eigenvalues: column 1 is k1R.
        Eigen::Vector3d e1 = frame * (root * relative.eigenvectors().col(1));
        Eigen::Vector3d e2 = frame * (root * relative.eigenvectors().col(0));
        e1.normalize();
        e2.normalize();
        if (e1.cross(e2).dot(normal) < 0)
        {
          e2 = -e2;
        }
        field.Curvatures(0, v) = relative.eigenvalues()(1);
        field.Curvatures(1, v) = relative.eigenvalues()(0);
        field.Directions1.col(v) = e1;
        field.Directions2.col(v) = e2;
        field.Angles[v] = std::acos(std::min(1.0, std::abs(e1.dot(e2)))) * toDegrees;
        field.Valid[v] = 1;
      }
      report.Advance(static_cast<std::size_t>(end - begin));
    },
    256);
  report.Finish();
  for (std::uint8_t flag : field.NonConvex)
  {
    field.NumNonConvex += flag;
  }
  return field;
}

CurvatureField PairRelativeField(const CurvatureField& classical, Eigen::Matrix2Xd curvatures,
  Points directions1, Points directions2, const std::vector<std::uint8_t>* valid)
{
  const Index n = classical.NumVertices();
  if (curvatures.cols() != n || directions1.cols() != n || directions2.cols() != n ||
      (valid && static_cast<Index>(valid->size()) != n))
  {
    throw InputError("the relative field does not have one value per vertex of the surface");
  }
  CurvatureField relative = classical;
  relative.Curvatures = std::move(curvatures);
  relative.Directions1 = std::move(directions1);
  relative.Directions2 = std::move(directions2);
  for (Index v = 0; v < n; ++v)
  {
    const bool finite =
      relative.Curvatures.col(v).allFinite() && relative.Directions1.col(v).allFinite() &&
      relative.Directions2.col(v).allFinite() &&
      std::abs(relative.Directions1.col(v).cross(relative.Directions2.col(v)).norm()) > 1e-9;
    relative.Valid[v] = classical.Valid[v] && finite && (!valid || (*valid)[v] != 0);
  }
  return relative;
}

double RelativeCurvatureUnit(const Points& gaussImage, const std::vector<std::uint8_t>& valid)
{
  std::vector<double> radii;
  for (Index v = 0; v < gaussImage.cols() && v < static_cast<Index>(valid.size()); ++v)
  {
    const double r = gaussImage.col(v).norm();
    if (valid[v] && std::isfinite(r) && r > 0)
    {
      radii.push_back(r);
    }
  }
  if (radii.empty())
  {
    return 1;
  }
  std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
  return radii[radii.size() / 2];
}

} // namespace pqmesh
