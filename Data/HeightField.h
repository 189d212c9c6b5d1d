// Height fields z = f(x, y) with exact first and second derivatives, and their meshes over a
// star-shaped domain.
#pragma once

#include "RingMesher.h"

#include <functional>

namespace pqmesh
{

/// f, its gradient and its Hessian at one point.
struct HeightSample
{
  double Value = 0;
  Eigen::Vector2d Gradient = Eigen::Vector2d::Zero();
  Eigen::Matrix2d Hessian = Eigen::Matrix2d::Zero();

  HeightSample& operator+=(const HeightSample& other)
  {
    Value += other.Value;
    Gradient += other.Gradient;
    Hessian += other.Hessian;
    return *this;
  }
};

using HeightFunction = std::function<HeightSample(double x, double y)>;

/// amplitude * exp(-((x-cx)^2/sx^2 + (y-cy)^2/sy^2) / 2) and its derivatives.
HeightSample GaussianBump(
  double x, double y, double amplitude, double cx, double cy, double sx, double sy);

/// The domain boundary of a height-field mesh: radius as a function of the polar angle
/// (per axis, so an ellipse has constant radii).
struct StarDomain
{
  double RadiusX = 1;
  double RadiusY = 1;
  /// Relative radius as a function of the angle; must stay positive.
  std::function<double(double theta)> Shape = [](double) { return 1.0; };
  Eigen::Vector2d At(double t, double theta) const
  {
    const double r = t * Shape(theta);
    return { r * RadiusX * std::cos(theta), r * RadiusY * std::sin(theta) };
  }
};

/// An irregular mesh of the graph of `height` over `domain` (faces point to +z).
GeneratedMesh MeshHeightField(
  const HeightFunction& height, const StarDomain& domain, const RingMeshOptions& options);

} // namespace pqmesh
