#include "Curvature/NoiseEstimation.h"

#include "Curvature/CurvatureField.h"
#include "Support/Parallel.h"

#include <Eigen/QR>
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pqmesh
{

namespace
{

constexpr int kMaxDegree = 4;

// The vertices within `radius` of vertex v that the ball's vertices connect to v (breadth first
// over edges), v first. `seen` is all zero on entry and on return.
void CollectBall(const TriangleMesh& mesh, Index v, double radius, std::vector<char>& seen,
  std::vector<Index>& visited, std::vector<Index>& inside)
{
  const Eigen::Vector3d p = mesh.Point(v);
  visited.assign(1, v);
  inside.assign(1, v);
  seen[v] = 1;
  for (std::size_t head = 0; head < inside.size(); ++head)
  {
    for (Index w : mesh.VertexNeighbors(inside[head]))
    {
      if (seen[w])
      {
        continue;
      }
      seen[w] = 1;
      visited.push_back(w);
      if ((mesh.Point(w) - p).squaredNorm() < radius * radius)
      {
        inside.push_back(w);
      }
    }
  }
  for (Index w : visited)
  {
    seen[w] = 0;
  }
}

// The number of coefficients of a polynomial of `degree` in two variables.
int Terms(int degree)
{
  return (degree + 1) * (degree + 2) / 2;
}

// The root mean square residual of the least-squares graph of `degree` (3 or 4) over the plane
// of `normal` at v, corrected for the fit's degrees of freedom; negative if the fit is not
// determined.
double FitResidual(const TriangleMesh& mesh, Index v, const Eigen::Vector3d& normal, double radius,
  int degree, const std::vector<Index>& inside)
{
  Eigen::Vector3d t1, t2;
  TangentFrame(normal, t1, t2);
  const Eigen::Vector3d p = mesh.Point(v);
  const Eigen::Index rows = static_cast<Eigen::Index>(inside.size());
  const int terms = Terms(degree);
  Eigen::MatrixXd design(rows, terms);
  Eigen::VectorXd heights(rows);
  for (Eigen::Index i = 0; i < rows; ++i)
  {
    const Eigen::Vector3d x = mesh.Point(inside[static_cast<std::size_t>(i)]) - p;
    const double u = x.dot(t1) / radius, w = x.dot(t2) / radius;
    heights(i) = x.dot(normal);
    double uPowers[kMaxDegree + 1], wPowers[kMaxDegree + 1];
    uPowers[0] = wPowers[0] = 1;
    for (int d = 1; d <= degree; ++d)
    {
      uPowers[d] = uPowers[d - 1] * u;
      wPowers[d] = wPowers[d - 1] * w;
    }
    int column = 0;
    for (int d = 0; d <= degree; ++d)
    {
      for (int j = 0; j <= d; ++j)
      {
        design(i, column++) = uPowers[d - j] * wPowers[j];
      }
    }
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  if (qr.rank() < terms)
  {
    return -1;
  }
  const double squares = (design * qr.solve(heights) - heights).squaredNorm();
  return std::sqrt(squares / static_cast<double>(rows - terms));
}

} // namespace

double MedianFitResidual(const TriangleMesh& mesh, const Points& vertexNormals, double radius,
  int degree, int maxSamples, Index* numSamples)
{
  if (degree < 2 || degree > kMaxDegree)
  {
    throw InputError("the noise fits' degree must be 2, 3 or 4");
  }
  CheckOption(
    "the noise estimate's sample count", maxSamples, NoiseEstimationOptions::MaxSamplesRange);
  if (numSamples)
  {
    *numSamples = 0;
  }
  const Index n = mesh.NumVertices();
  if (!(radius > 0) || !std::isfinite(radius) || n == 0)
  {
    return 0;
  }
  const Index minVertices = 2 * Terms(degree);
  const Index stride = std::max<Index>(1, n / maxSamples);
  const Index samples = (n + stride - 1) / stride;
  std::vector<double> residuals(static_cast<std::size_t>(samples), -1.0);
  struct Scratch
  {
    std::vector<char> Seen;
    std::vector<Index> Visited, Inside;
  };
  tbb::enumerable_thread_specific<Scratch> scratch(
    [n]
    {
      Scratch s;
      s.Seen.assign(static_cast<std::size_t>(n), 0);
      return s;
    });
  ParallelFor(
    samples,
    [&](Index begin, Index end)
    {
      Scratch& local = scratch.local();
      for (Index s = begin; s < end; ++s)
      {
        const Index v = s * stride;
        const Eigen::Vector3d normal = vertexNormals.col(v);
        if (!mesh.IsReferenced(v) || !(normal.squaredNorm() > 0.5))
        {
          continue;
        }
        CollectBall(mesh, v, radius, local.Seen, local.Visited, local.Inside);
        if (static_cast<Index>(local.Inside.size()) >= minVertices)
        {
          residuals[static_cast<std::size_t>(s)] =
            FitResidual(mesh, v, normal, radius, degree, local.Inside);
        }
      }
    },
    16);
  residuals.erase(std::remove_if(residuals.begin(), residuals.end(),
                    [](double r) { return !(r >= 0) || !std::isfinite(r); }),
    residuals.end());
  if (numSamples)
  {
    *numSamples = static_cast<Index>(residuals.size());
  }
  if (residuals.empty())
  {
    return 0;
  }
  const auto middle = residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2);
  std::nth_element(residuals.begin(), middle, residuals.end());
  return *middle;
}

NoiseEstimate EstimateNoise(
  const TriangleMesh& mesh, const Points& vertexNormals, const NoiseEstimationOptions& options)
{
  CheckOption("the noise estimate's radius factor", options.RadiusFactor,
    NoiseEstimationOptions::RadiusFactorRange);
  NoiseEstimate estimate;
  estimate.MeanEdgeLength = mesh.MeanEdgeLength();
  estimate.Sigma = MedianFitResidual(mesh, vertexNormals,
    options.RadiusFactor * estimate.MeanEdgeLength, 3, options.MaxSamples, &estimate.NumSamples);
  estimate.Level = estimate.NumSamples > 0 ? estimate.Sigma / estimate.MeanEdgeLength : 0;
  return estimate;
}

} // namespace pqmesh
