#include "Curvature/JetFitCurvature.h"

#include "Support/Parallel.h"

#include <Eigen/QR>
#include <tbb/enumerable_thread_specific.h>

#include <cmath>

namespace pqmesh
{

namespace
{

// Columns of the design matrix for (u, v) scaled to about 1: 1, u, v, u^2, uv, v^2, u^3, ...
void Monomials(double u, double v, int degree, double* row)
{
  row[0] = 1;
  row[1] = u;
  row[2] = v;
  row[3] = u * u;
  row[4] = u * v;
  row[5] = v * v;
  if (degree >= 3)
  {
    row[6] = u * u * u;
    row[7] = u * u * v;
    row[8] = u * v * v;
    row[9] = v * v * v;
  }
}

int NumCoefficients(int degree)
{
  return degree >= 3 ? 10 : 6;
}

} // namespace

bool FitJetAtVertex(const TriangleMesh& mesh, Index v, const Eigen::Vector3d& normal,
  const std::vector<Index>& neighbors, int degree, double maxCondition, JetFitScratch& s,
  CurvatureField& field)
{
  const int columns = NumCoefficients(degree);
  if (neighbors.size() < static_cast<std::size_t>(columns) + 2)
  {
    return false;
  }
  Eigen::Vector3d t1, t2;
  TangentFrame(normal, t1, t2);
  const Eigen::Vector3d p = mesh.Point(v);
  double scale = 0;
  for (Index w : neighbors)
  {
    scale = std::max(scale, (mesh.Point(w) - p).norm());
  }
  if (!(scale > 0))
  {
    return false;
  }
  const auto rows = static_cast<Eigen::Index>(neighbors.size());
  s.Design.resize(rows, columns);
  s.Heights.resize(rows);
  double row[10];
  for (Eigen::Index i = 0; i < rows; ++i)
  {
    const Eigen::Vector3d d = (mesh.Point(neighbors[i]) - p) / scale;
    Monomials(d.dot(t1), d.dot(t2), degree, row);
    for (int c = 0; c < columns; ++c)
    {
      s.Design(i, c) = row[c];
    }
    s.Heights(i) = d.dot(normal);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(s.Design);
  const double largest = std::abs(qr.matrixR()(0, 0));
  const double smallest = std::abs(qr.matrixR()(columns - 1, columns - 1));
  const double condition = smallest > 0 ? largest / smallest : INFINITY;
  if (!(condition <= maxCondition))
  {
    return false;
  }
  const Eigen::VectorXd c = qr.solve(s.Heights);
  // Derivatives of h(u, v) at the vertex in model units (the fit is in units of `scale`).
  SetFromGraphDerivatives(
    field, v, t1, t2, normal, c(1), c(2), 2 * c(3) / scale, c(4) / scale, 2 * c(5) / scale);
  field.Diagnostic[v] = condition;
  return field.Valid[v] != 0;
}

void SetFromGraphDerivatives(CurvatureField& field, Index v, const Eigen::Vector3d& t1,
  const Eigen::Vector3d& t2, const Eigen::Vector3d& normal, double hu, double hv, double huu,
  double huv, double hvv)
{
  // The graph (u, v, h): tangents B = [(1, 0, hu), (0, 1, hv)], first form I = B^T B, second
  // form II = Hess h / w. The shape operator with the graph's upward normal is
  // -B I^-1 II I^-1 B^T (symmetric; a sphere with outward normals gives +1/r).
  const double w = std::sqrt(1 + hu * hu + hv * hv);
  Eigen::Matrix<double, 3, 2> B;
  B << 1, 0, 0, 1, hu, hv;
  const Eigen::Matrix2d first = B.transpose() * B;
  Eigen::Matrix2d second;
  second << huu, huv, huv, hvv;
  second /= w;
  const Eigen::Matrix2d firstInverse = first.inverse();
  const Eigen::Matrix3d local = -B * firstInverse * second * firstInverse * B.transpose();
  Eigen::Matrix3d frame;
  frame << t1, t2, normal;
  const Eigen::Vector3d fittedNormal = frame * Eigen::Vector3d(-hu, -hv, 1) / w;
  field.SetFromShapeOperator(v, fittedNormal, frame * local * frame.transpose());
}

CurvatureField EstimateCurvatureByJetFit(
  const TriangleMesh& mesh, const Points& vertexNormals, const JetFitOptions& options)
{
  const Index n = mesh.NumVertices();
  CurvatureField field(n);
  struct Scratch
  {
    std::vector<Index> Neighbors;
    std::vector<std::uint8_t> Marks;
    JetFitScratch Fit;
  };
  tbb::enumerable_thread_specific<Scratch> scratch(
    [n]
    {
      Scratch s;
      s.Marks.assign(n, 0);
      return s;
    });
  ParallelProgress progress(options.Progress, static_cast<std::size_t>(n));
  const int maxDegree = options.Degree >= 3 ? 3 : 2;

  ParallelFor(n,
    [&](Index begin, Index end)
    {
      Scratch& s = scratch.local();
      for (Index v = begin; v < end && !progress.Cancelled(); ++v)
      {
        const Eigen::Vector3d normal = vertexNormals.col(v);
        if (!mesh.IsReferenced(v) || !(normal.squaredNorm() > 0.5))
        {
          field.SetInvalid(v, normal);
          continue;
        }
        // Widen the rings until there are enough points for the fit.
        int rings = std::max(1, options.Rings);
        CollectRings(mesh, v, rings, s.Neighbors, s.Marks);
        while (s.Neighbors.size() < static_cast<std::size_t>(NumCoefficients(maxDegree)) + 6 &&
               rings < 4)
        {
          CollectRings(mesh, v, ++rings, s.Neighbors, s.Marks);
        }
        const int degree =
          s.Neighbors.size() >= static_cast<std::size_t>(NumCoefficients(3)) + 5 ? maxDegree : 2;
        if (!FitJetAtVertex(
              mesh, v, normal, s.Neighbors, degree, options.MaxCondition, s.Fit, field))
        {
          field.SetInvalid(v, normal);
        }
        bool oneSided = mesh.IsBoundaryVertex(v);
        for (std::size_t i = 0; i < s.Neighbors.size() && !oneSided; ++i)
        {
          oneSided = mesh.IsBoundaryVertex(s.Neighbors[i]);
        }
        field.Flags[v] = static_cast<std::uint8_t>(
          (mesh.IsBoundaryVertex(v) ? kBoundaryVertex : 0) | (oneSided ? kNearBoundary : 0));
      }
      progress.Advance(static_cast<std::size_t>(end - begin));
    });
  progress.Finish();
  return field;
}

} // namespace pqmesh
