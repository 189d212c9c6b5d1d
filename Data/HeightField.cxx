#include "HeightField.h"

#include <cmath>

namespace pqmesh
{

HeightSample GaussianBump(
  double x, double y, double amplitude, double cx, double cy, double sx, double sy)
{
  const double dx = x - cx;
  const double dy = y - cy;
  const double ax = 1.0 / (sx * sx);
  const double ay = 1.0 / (sy * sy);
  const double g = amplitude * std::exp(-0.5 * (dx * dx * ax + dy * dy * ay));
  HeightSample s;
  s.Value = g;
  s.Gradient = { -g * dx * ax, -g * dy * ay };
  s.Hessian(0, 0) = g * (dx * dx * ax * ax - ax);
  s.Hessian(1, 1) = g * (dy * dy * ay * ay - ay);
  s.Hessian(0, 1) = s.Hessian(1, 0) = g * dx * dy * ax * ay;
  return s;
}

GeneratedMesh MeshHeightField(
  const HeightFunction& height, const StarDomain& domain, const RingMeshOptions& options)
{
  RingSurface surface;
  surface.StartsAtPoint = true;
  surface.Point = [&](double t, double theta)
  {
    const Eigen::Vector2d xy = domain.At(t, theta);
    return Eigen::Vector3d(xy.x(), xy.y(), height(xy.x(), xy.y()).Value);
  };
  return MeshRingSurface(surface, options);
}

} // namespace pqmesh
