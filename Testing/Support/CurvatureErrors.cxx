#include "CurvatureErrors.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <queue>

namespace pqmesh
{
namespace testing
{

namespace
{
double Quantile(std::vector<double> values, double q)
{
  if (values.empty())
  {
    return 0;
  }
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(q * values.size()));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

struct Samples
{
  std::vector<double> K;
  std::vector<double> Angle;
  std::size_t Invalid = 0;
  CurvatureErrorStats Stats() const
  {
    CurvatureErrorStats s;
    s.Count = K.size();
    s.Invalid = Invalid;
    s.MedianK = Quantile(K, 0.5);
    s.P95K = Quantile(K, 0.95);
    s.MedianAngle = Quantile(Angle, 0.5);
    s.P95Angle = Quantile(Angle, 0.95);
    s.AngleCount = Angle.size();
    return s;
  }
};
} // namespace

std::vector<double> DistanceToBoundary(const TriangleMesh& mesh)
{
  std::vector<double> distance(mesh.NumVertices(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (const auto& loop : mesh.BoundaryLoops())
  {
    for (Index v : loop)
    {
      distance[v] = 0;
      queue.push({ 0.0, v });
    }
  }
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v])
    {
      continue;
    }
    for (Index w : mesh.VertexNeighbors(v))
    {
      const double dw = d + (mesh.Point(v) - mesh.Point(w)).norm();
      if (dw < distance[w])
      {
        distance[w] = dw;
        queue.push({ dw, w });
      }
    }
  }
  return distance;
}

CurvatureErrorReport MeasureCurvatureErrors(const TriangleMesh& mesh, const CurvatureField& field,
  const AnalyticSurface& surface, double band)
{
  const std::vector<double> boundaryDistance = DistanceToBoundary(mesh);
  const double limit = band * mesh.MeanEdgeLength();
  Samples interior, boundary;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    if (!mesh.IsReferenced(v))
    {
      continue;
    }
    Samples& samples = boundaryDistance[v] > limit ? interior : boundary;
    if (!field.Valid[v])
    {
      ++samples.Invalid;
      continue;
    }
    const SurfaceTruth truth = surface.TruthAt(mesh.Point(v));
    const double k1 = field.Curvatures(0, v), k2 = field.Curvatures(1, v);
    const double scale = std::abs(truth.K1) + std::abs(truth.K2);
    samples.K.push_back(
      (std::abs(k1 - truth.K1) + std::abs(k2 - truth.K2)) / std::max(scale, 1e-300));
    if (std::abs(truth.K1 - truth.K2) > 0.2 * scale / 2)
    {
      const double c = std::min(1.0, std::abs(field.Directions1.col(v).dot(truth.E1)));
      samples.Angle.push_back(std::acos(c) * 180 / M_PI);
    }
  }
  return { interior.Stats(), boundary.Stats() };
}

std::ostream& operator<<(std::ostream& out, const CurvatureErrorStats& s)
{
  const auto flags = out.flags();
  out << std::fixed << std::setprecision(2) << "e_k median " << 100 * s.MedianK << "% p95 "
      << 100 * s.P95K << "%, angle median " << s.MedianAngle << " deg p95 " << s.P95Angle
      << " deg (" << s.Count << " vertices, " << s.Invalid << " invalid)";
  out.flags(flags);
  return out;
}

CurvatureField TruthField(const AnalyticSurface& surface, const TriangleMesh& mesh)
{
  CurvatureField field(mesh.NumVertices());
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const SurfaceTruth truth = surface.TruthAt(mesh.Point(v));
    field.Normals.col(v) = truth.Normal;
    field.Curvatures.col(v) << truth.K1, truth.K2;
    field.Directions1.col(v) = truth.E1;
    field.Directions2.col(v) = truth.Normal.cross(truth.E1);
    field.Valid[v] = 1;
  }
  return field;
}

} // namespace testing
} // namespace pqmesh
