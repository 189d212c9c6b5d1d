#include "Fields/ConjugateLineField.h"

#include "Support/Error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pqmesh
{

ConjugateDirectionResult ConjugateDirection(const CurvatureField& surface, Index v,
  const Eigen::Vector3d& direction, double flatCurvature, double minimumAngle)
{
  ConjugateDirectionResult result;
  const Eigen::Vector3d n = surface.Normals.col(v);
  const Eigen::Vector3d d = (direction - direction.dot(n) * n).normalized();
  const Eigen::Vector3d orthogonal = n.cross(d);
  Eigen::Vector3d shape = surface.Tensor(v) * d; // dn(d1), tangent
  shape -= shape.dot(n) * n;
  const double size2 = shape.squaredNorm();
  result.Direction = orthogonal;
  if (!(size2 > 0) || !std::isfinite(size2))
  {
    return result;
  }
  Eigen::Vector3d conjugate = n.cross(shape) / std::sqrt(size2);
  const double towards = conjugate.dot(orthogonal); // the sine of the angle to d1
  if (towards < 0)
  {
    conjugate = -conjugate;
  }
  // |S| (the larger |k|) sets the scale: d1 near a direction S takes to nearly 0 (a parabolic
  // point's asymptotic direction) is conjugate to every direction alike.
  const double largest =
    std::max(std::abs(surface.Curvatures(0, v)), std::abs(surface.Curvatures(1, v)));
  const double threshold = std::max(kConjugateBlend * largest, flatCurvature);
  const double x = std::clamp((std::sqrt(size2) - threshold) / threshold, 0.0, 1.0);
  const double alpha = x * x * (3 - 2 * x);
  result.NearlySelfConjugate = alpha > 0 && std::abs(towards) < std::sin(minimumAngle * M_PI / 180);
  result.Direction = (alpha * conjugate + (1 - alpha) * orthogonal).normalized();
  return result;
}

ConjugateLineFieldResult ComputeConjugateLineField(const TriangleMesh& mesh,
  const CurvatureField& field, const CurvatureField& surface,
  const ConjugateLineFieldOptions& options)
{
  const Index n = mesh.NumVertices();
  if (field.NumVertices() != n || surface.NumVertices() != n)
  {
    throw InputError(
      "conjugate line field: the fields have " + std::to_string(field.NumVertices()) + " and " +
      std::to_string(surface.NumVertices()) + " vertices, the mesh " + std::to_string(n));
  }
  if (!(options.Smooth.Alignment > 0) || !std::isfinite(options.Smooth.Alignment))
  {
    throw InputError("conjugate line field: the alignment must be a number > 0");
  }
  if (!(options.FlatCurvature >= 0) || !std::isfinite(options.FlatCurvature))
  {
    throw InputError("conjugate line field: the flat curvature must be a number >= 0");
  }
  if (!(options.MinimumAngle >= 0 && options.MinimumAngle < 90))
  {
    throw InputError("conjugate line field: the minimum angle must be in [0, 90) degrees");
  }
  if (!(options.CurvatureUnit > 0) || !std::isfinite(options.CurvatureUnit))
  {
    throw InputError("conjugate line field: the curvature unit must be a number > 0");
  }
  const double diagonal = std::max(mesh.BoundingBox().diagonal().norm(), 1e-300);
  const LineFieldGuide guide = PrincipalDirectionGuide(field, options.CurvatureUnit / diagonal);
  SmoothLineFieldOptions smooth = options.Smooth;
  const bool anyWeight = std::any_of(
    guide.Weights.begin(), guide.Weights.end(), [](double weight) { return weight > 0; });
  if (!anyWeight && !smooth.AlignToBoundary)
  {
    smooth.Alignment = 0; // nothing to follow: the smoothest field
  }
  ConjugateLineFieldResult result;
  result.Smooth = ComputeSmoothLineField(
    mesh, surface.Normals, smooth.Alignment > 0 ? guide : LineFieldGuide{}, smooth);
  const double flat = options.FlatCurvature > 0 ? options.FlatCurvature : 0.01 / diagonal;
  const double minimumSine = std::sin(options.MinimumAngle * M_PI / 180);

  CurvatureField& pair = result.Field;
  pair = CurvatureField(n);
  pair.Normals = surface.Normals;
  pair.Curvatures.row(0).setOnes();
  pair.Curvatures.row(1).setConstant(-1);
  std::vector<double> angles;
  angles.reserve(static_cast<std::size_t>(n));
  for (Index v = 0; v < n; ++v)
  {
    const Eigen::Vector3d d1 = result.Smooth.Directions.col(v);
    const ConjugateDirectionResult conjugate =
      ConjugateDirection(surface, v, d1, flat, options.MinimumAngle);
    const Eigen::Vector3d d2 = conjugate.Direction;
    pair.Directions1.col(v) = d1;
    pair.Directions2.col(v) = d2;
    const double sine = d1.cross(d2).norm();
    std::uint8_t valid = mesh.IsReferenced(v) ? 1 : 0;
    if (valid && (sine < minimumSine || conjugate.NearlySelfConjugate))
    {
      valid = 0;
      ++result.NumDegeneratePairs;
    }
    pair.Valid[static_cast<std::size_t>(v)] = valid;
    if (valid)
    {
      angles.push_back(std::asin(std::min(sine, 1.0)) * 180 / M_PI);
    }
  }
  if (!angles.empty())
  {
    result.MinimumPairAngle = *std::min_element(angles.begin(), angles.end());
    auto middle = angles.begin() + static_cast<std::ptrdiff_t>(angles.size() / 2);
    std::nth_element(angles.begin(), middle, angles.end());
    result.MedianPairAngle = *middle;
  }
  return result;
}

} // namespace pqmesh
