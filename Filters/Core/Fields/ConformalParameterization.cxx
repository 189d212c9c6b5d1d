#include "Fields/ConformalParameterization.h"

#include "Fields/SpectralSolvers.h"
#include "Support/Error.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pqmesh
{

namespace
{

using Triplets = std::vector<Eigen::Triplet<double>>;

/// Why `mesh` is not a disc, or empty.
std::string NotADisc(const TriangleMesh& mesh)
{
  if (mesh.NumFaces() == 0)
  {
    return "it has no faces";
  }
  if (mesh.NumComponents() != 1)
  {
    return "it has " + std::to_string(mesh.NumComponents()) + " components";
  }
  const std::size_t loops = mesh.BoundaryLoops().size();
  if (loops == 0)
  {
    return "it is closed (no boundary)";
  }
  if (loops != 1)
  {
    return "it has " + std::to_string(loops) + " boundary loops";
  }
  if (mesh.EulerCharacteristic() != 1)
  {
    return "it has genus " + std::to_string(mesh.Component(0).Genus());
  }
  return {};
}

} // namespace

ConformalParameterizationResult ComputeConformalParameterization(
  const TriangleMesh& mesh, const ConformalParameterizationOptions& options)
{
  if (options.KrylovDimension < 4 || options.MaximumIterations < 1 || !(options.Tolerance > 0))
  {
    throw InputError(
      "conformal parameterization: Krylov dimension >= 4, iterations >= 1, tolerance > 0");
  }
  const std::string defect = NotADisc(mesh);
  if (!defect.empty())
  {
    throw InputError("conformal parameterization needs a disc (one component, one boundary "
                     "loop, no handles); " +
                     defect);
  }
  const Index n = mesh.NumVertices();
  if (n > std::numeric_limits<int>::max() / 32)
  {
    throw InputError("conformal parameterization: too many vertices for 32-bit sparse indices");
  }
  std::vector<Index> unknown(static_cast<std::size_t>(n), kInvalidIndex);
  Index m = 0;
  for (Index v = 0; v < n; ++v)
  {
    if (mesh.IsReferenced(v))
    {
      unknown[static_cast<std::size_t>(v)] = m++;
    }
  }
  const auto x = [&](Index v) { return 2 * unknown[static_cast<std::size_t>(v)]; };

  // L_C = L ⊗ I − Σ_boundary S_ij: the Dirichlet form minus the signed area's.
  Triplets entries;
  entries.reserve(8 * static_cast<std::size_t>(mesh.NumEdges()));
  for (Index e = 0; e < mesh.NumEdges(); ++e)
  {
    const EdgeRecord& edge = mesh.GetEdge(e);
    const double w = EdgeCotangentWeight(mesh, e);
    const Index i = x(edge.Vertices[0]);
    const Index j = x(edge.Vertices[1]);
    for (int c = 0; c < 2; ++c)
    {
      entries.emplace_back(i + c, i + c, w);
      entries.emplace_back(j + c, j + c, w);
      entries.emplace_back(i + c, j + c, -w);
      entries.emplace_back(j + c, i + c, -w);
    }
  }
  const std::vector<Index>& loop = mesh.BoundaryLoops().front();
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(2 * m);
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    const Index a = loop[k];
    const Index b = loop[(k + 1) % loop.size()];
    const Index i = x(a);
    const Index j = x(b);
    // x_i y_j − x_j y_i, symmetrised.
    entries.emplace_back(i, j + 1, -0.5);
    entries.emplace_back(j + 1, i, -0.5);
    entries.emplace_back(j, i + 1, 0.5);
    entries.emplace_back(i + 1, j, 0.5);
    const double half = 0.5 * (mesh.Point(b) - mesh.Point(a)).norm();
    for (int c = 0; c < 2; ++c)
    {
      mass(i + c) += half;
      mass(j + c) += half;
    }
  }
  SparseMatrix L(2 * m, 2 * m);
  L.setFromTriplets(entries.begin(), entries.end());

  // B: the boundary lengths, plus 1e-6 of the (rescaled) vertex areas to make it definite.
  Eigen::VectorXd area = Eigen::VectorXd::Zero(2 * m);
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    for (const Index v : mesh.GetFace(f))
    {
      area(x(v)) += mesh.FaceArea(f) / 3;
      area(x(v) + 1) += mesh.FaceArea(f) / 3;
    }
  }
  if (!(mass.sum() > 0) || !(area.sum() > 0))
  {
    throw InputError("conformal parameterization: the mesh has no area or no boundary length");
  }
  const Eigen::VectorXd b = mass + (1e-6 * mass.sum() / area.sum()) * area;
  SparseMatrix B(2 * m, 2 * m);
  {
    Triplets diagonal;
    for (Index k = 0; k < 2 * m; ++k)
    {
      diagonal.emplace_back(k, k, b(k));
    }
    B.setFromTriplets(diagonal.begin(), diagonal.end());
  }
  const double totalB = 0.5 * b.sum(); // per coordinate
  const auto removeConstants = [&b, totalB, m](double* values)
  {
    for (int c = 0; c < 2; ++c)
    {
      double mean = 0;
      for (Index k = 0; k < m; ++k)
      {
        mean += b(2 * k + c) * values[2 * k + c];
      }
      mean /= totalB;
      for (Index k = 0; k < m; ++k)
      {
        values[2 * k + c] -= mean;
      }
    }
  };

  // A start in the span of the answer for a nearly planar mesh: the points in their best plane.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (Index v = 0; v < n; ++v)
  {
    if (unknown[static_cast<std::size_t>(v)] != kInvalidIndex)
    {
      centre += mesh.Point(v);
    }
  }
  centre /= static_cast<double>(m);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (Index v = 0; v < n; ++v)
  {
    if (unknown[static_cast<std::size_t>(v)] != kInvalidIndex)
    {
      scatter += (mesh.Point(v) - centre) * (mesh.Point(v) - centre).transpose();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> plane(scatter);
  Eigen::VectorXd start(2 * m);
  for (Index v = 0; v < n; ++v)
  {
    if (unknown[static_cast<std::size_t>(v)] != kInvalidIndex)
    {
      const Eigen::Vector3d p = mesh.Point(v) - centre;
      start(x(v)) = p.dot(plane.eigenvectors().col(2));
      start(x(v) + 1) = p.dot(plane.eigenvectors().col(1));
    }
  }
  removeConstants(start.data());

  const double scale = L.diagonal().maxCoeff() / b.maxCoeff();
  ShiftInvertOperator op(L, B, "conformal parameterization", removeConstants);
  Spectra::SparseSymMatProd<double> massProduct(B);
  const int ncv = std::min<int>(options.KrylovDimension, static_cast<int>(2 * m) - 2);
  if (ncv < 4)
  {
    throw InputError("conformal parameterization: the mesh has too few vertices");
  }
  Spectra::SymGEigsShiftSolver<ShiftInvertOperator, Spectra::SparseSymMatProd<double>,
    Spectra::GEigsMode::ShiftInvert>
    solver(op, massProduct, 2, ncv, -1e-6 * scale);
  solver.init(start.data());
  solver.compute(Spectra::SortRule::LargestMagn, options.MaximumIterations, options.Tolerance,
    Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful)
  {
    throw NumericalError("conformal parameterization: the eigen solver did not converge in " +
                         std::to_string(options.MaximumIterations) + " restarts");
  }
  ConformalParameterizationResult result;
  result.Iterations = static_cast<int>(solver.num_iterations());
  result.Eigenvalue = std::max(solver.eigenvalues()(0), 0.0);
  // Two steps of inverse iteration on the factorisation Spectra left: the eigenvector's error
  // goes as the square root of the eigenvalue's tolerance, each step divides it by about
  // (λ3 − σ) / (λ1 − σ) (the pair's quarter turn stays in the pair's span).
  Eigen::VectorXd u = solver.eigenvectors().col(0);
  for (int step = 0; step < 2; ++step)
  {
    const Eigen::VectorXd bu = B * u;
    op.perform_op(bu.data(), u.data());
    u /= std::sqrt(u.dot(B * u));
  }

  // Orientation, centre, scale.
  result.Coordinates = Eigen::Matrix2Xd::Zero(2, n);
  for (Index v = 0; v < n; ++v)
  {
    if (unknown[static_cast<std::size_t>(v)] != kInvalidIndex)
    {
      result.Coordinates.col(v) = Eigen::Vector2d(u(x(v)), u(x(v) + 1));
    }
  }
  const auto signedArea = [&](Index f)
  {
    const Face& face = mesh.GetFace(f);
    const Eigen::Vector2d a = result.Coordinates.col(face[1]) - result.Coordinates.col(face[0]);
    const Eigen::Vector2d c = result.Coordinates.col(face[2]) - result.Coordinates.col(face[0]);
    return 0.5 * (a.x() * c.y() - a.y() * c.x());
  };
  double planeArea = 0;
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    planeArea += signedArea(f);
  }
  if (planeArea < 0)
  {
    result.Coordinates.row(1) *= -1;
    planeArea = -planeArea;
  }
  if (!(planeArea > 0) || !result.Coordinates.allFinite())
  {
    throw NumericalError("conformal parameterization: the map has no area");
  }
  const double surfaceArea = mesh.TotalArea();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (Index v = 0; v < n; ++v)
  {
    const Index k = unknown[static_cast<std::size_t>(v)];
    if (k != kInvalidIndex)
    {
      mean += area(2 * k) * result.Coordinates.col(v);
    }
  }
  mean /= 0.5 * area.sum();
  const double factor = std::sqrt(surfaceArea / planeArea);
  for (Index v = 0; v < n; ++v)
  {
    if (unknown[static_cast<std::size_t>(v)] != kInvalidIndex)
    {
      result.Coordinates.col(v) = factor * (result.Coordinates.col(v) - mean);
    }
  }

  // Distortion: the Jacobian of each face's affine map from its plane to the parameter plane.
  const Index faces = mesh.NumFaces();
  result.AngleDistortion.assign(static_cast<std::size_t>(faces), 1.0);
  result.AreaDistortion.assign(static_cast<std::size_t>(faces), 1.0);
  double weightedAngle = 0, weightedLogArea = 0, total = 0;
  result.MaximumAngleDistortion = 1;
  for (Index f = 0; f < faces; ++f)
  {
    const Face& face = mesh.GetFace(f);
    const Eigen::Vector3d e1 = mesh.Point(face[1]) - mesh.Point(face[0]);
    const Eigen::Vector3d e2 = mesh.Point(face[2]) - mesh.Point(face[0]);
    const double faceArea = mesh.FaceArea(f);
    if (!(faceArea > 0))
    {
      continue;
    }
    const Eigen::Vector3d t1 = e1.normalized();
    const Eigen::Vector3d t2 = e1.cross(e2).cross(e1).normalized();
    Eigen::Matrix2d surface, planar;
    surface << e1.dot(t1), e2.dot(t1), e1.dot(t2), e2.dot(t2);
    planar.col(0) = result.Coordinates.col(face[1]) - result.Coordinates.col(face[0]);
    planar.col(1) = result.Coordinates.col(face[2]) - result.Coordinates.col(face[0]);
    const Eigen::Matrix2d jacobian = planar * surface.inverse();
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(jacobian);
    const double s1 = svd.singularValues()(0);
    const double s2 = svd.singularValues()(1);
    const double angle = s2 > 0 ? s1 / s2 : std::numeric_limits<double>::infinity();
    const double ratio = std::abs(jacobian.determinant());
    result.AngleDistortion[static_cast<std::size_t>(f)] = angle;
    result.AreaDistortion[static_cast<std::size_t>(f)] = ratio;
    result.NumFlippedFaces += jacobian.determinant() < 0;
    result.MaximumAngleDistortion = std::max(result.MaximumAngleDistortion, angle);
    weightedAngle += faceArea * angle;
    weightedLogArea += faceArea * (ratio > 0 ? std::abs(std::log(ratio)) : 0.0);
    total += faceArea;
  }
  result.MeanAngleDistortion = total > 0 ? weightedAngle / total : 1.0;
  result.MeanLogAreaDistortion = total > 0 ? weightedLogArea / total : 0.0;
  return result;
}

const char* ToString(Domain domain)
{
  switch (domain)
  {
    case Domain::Surface:
      return "surface";
    case Domain::Conformal:
      return "conformal";
    case Domain::Automatic:
      break;
  }
  return "auto";
}

bool ParseDomain(const std::string& text, Domain& domain)
{
  for (const Domain d : { Domain::Automatic, Domain::Surface, Domain::Conformal })
  {
    if (text == ToString(d))
    {
      domain = d;
      return true;
    }
  }
  return false;
}

DomainMap ResolveConformalMap(const TriangleMesh& mesh, const Eigen::Matrix2Xd* given,
  const ConformalParameterizationOptions& options)
{
  DomainMap result;
  if (given)
  {
    if (given->cols() != mesh.NumVertices() || !given->allFinite())
    {
      throw InputError("the conformal map does not have one finite (u, v) per vertex (" +
                       std::to_string(given->cols()) + " for " +
                       std::to_string(mesh.NumVertices()) + " vertices)");
    }
    result.Parameters = *given;
    return result;
  }
  try
  {
    ConformalParameterizationResult map = ComputeConformalParameterization(mesh, options);
    if (map.NumFlippedFaces > 0 || !std::isfinite(map.MaximumAngleDistortion))
    {
      result.Fallback =
        map.NumFlippedFaces > 0
          ? "the conformal map folds " + std::to_string(map.NumFlippedFaces) + " faces over others"
          : std::string("the conformal map collapses a face");
      return result;
    }
    result.Parameters = std::move(map.Coordinates);
    result.MeanAngleDistortion = map.MeanAngleDistortion;
    result.Solved = true;
  }
  catch (const InputError& e)
  {
    result.Fallback = e.what();
  }
  catch (const NumericalError& e)
  {
    result.Fallback = e.what();
  }
  return result;
}

} // namespace pqmesh
