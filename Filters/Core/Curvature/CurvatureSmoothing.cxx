#include "Curvature/CurvatureSmoothing.h"

#include "Support/Parallel.h"

#include <algorithm>
#include <cmath>

namespace pqmesh
{

std::vector<double> DirectionConfidence(const TriangleMesh& mesh, const CurvatureField& field)
{
  std::vector<double> faceConfidence(mesh.NumFaces(), 0.0);
  ParallelFor(mesh.NumFaces(),
    [&](Index begin, Index end)
    {
      for (Index f = begin; f < end; ++f)
      {
        const Face& t = mesh.GetFace(f);
        if (!field.Valid[t[0]] || !field.Valid[t[1]] || !field.Valid[t[2]])
        {
          continue;
        }
        const Eigen::Vector3d n = mesh.FaceNormal(f);
        Eigen::Vector3d flat[3];
        for (int i = 0; i < 3; ++i)
        {
          const Eigen::Vector3d e = field.Directions1.col(t[i]);
          flat[i] = (e - e.dot(n) * n).normalized();
        }
        double lowest = 1.0;
        for (int i = 0; i < 3; ++i)
        {
          lowest = std::min(lowest, std::abs(flat[i].dot(flat[(i + 1) % 3])));
        }
        faceConfidence[f] = std::isfinite(lowest) ? lowest : 0.0;
      }
    });
  std::vector<double> confidence(mesh.NumVertices(), 0.0);
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Span<Index> faces = mesh.VertexFaces(v);
    double sum = 0;
    for (Index f : faces)
    {
      sum += faceConfidence[f];
    }
    confidence[v] = faces.empty() ? 0.0 : sum / static_cast<double>(faces.size());
  }
  return confidence;
}

void SmoothCurvatureField(const TriangleMesh& mesh, CurvatureField& field, int iterations)
{
  if (iterations <= 0)
  {
    return;
  }
  const Index n = mesh.NumVertices();
  const std::vector<double> lambda = DirectionConfidence(mesh, field);
  std::vector<Eigen::Matrix3d> original(n), current(n), next(n);
  for (Index v = 0; v < n; ++v)
  {
    original[v] = current[v] = field.Tensor(v);
  }
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    ParallelFor(n,
      [&](Index begin, Index end)
      {
        for (Index v = begin; v < end; ++v)
        {
          next[v] = current[v];
          if (!field.Valid[v])
          {
            continue;
          }
          Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
          double weight = 0;
          for (Index q : mesh.VertexNeighbors(v))
          {
            if (field.Valid[q])
            {
              sum += lambda[q] * current[q];
              weight += lambda[q];
            }
          }
          const double keep = lambda[v] / 2;
          next[v] = weight > 0 ? keep * original[v] + (1 - keep) * sum / weight : original[v];
          // Back into the tangent plane: the neighbours' tensors live in theirs.
          const Eigen::Vector3d normal = field.Normals.col(v);
          const Eigen::Matrix3d projector =
            Eigen::Matrix3d::Identity() - normal * normal.transpose();
          next[v] = projector * next[v] * projector;
        }
      });
    std::swap(current, next);
  }
  for (Index v = 0; v < n; ++v)
  {
    if (field.Valid[v])
    {
      const double diagnostic = field.Diagnostic[v];
      const std::uint8_t flags = field.Flags[v];
      field.SetFromShapeOperator(v, field.Normals.col(v), current[v]);
      field.Diagnostic[v] = diagnostic;
      field.Flags[v] = flags;
    }
  }
}

} // namespace pqmesh
