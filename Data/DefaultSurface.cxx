#include "DefaultSurface.h"

#include <cmath>

namespace pqmesh
{

HeightSample DefaultRoofHeight(double x, double y)
{
  HeightSample z;
  // A gentle sag towards the edges (constant Hessian).
  z.Value = 1.5 - 0.008 * (x * x + 1.5 * y * y);
  z.Gradient = { -0.016 * x, -0.024 * y };
  z.Hessian << -0.016, 0.0, 0.0, -0.024;
  // Round hill: its top is almost umbilic (the sag above makes it only nearly so).
  z += GaussianBump(x, y, 6.0, -6.0, -1.0, 4.2, 4.2);
  // Elongated hill; the saddle lies between the two.
  z += GaussianBump(x, y, 4.5, 6.5, 1.5, 3.6, 2.4);
  // A dip near the front edge.
  z += GaussianBump(x, y, -1.6, 0.5, -6.5, 3.0, 2.2);
  return z;
}

StarDomain DefaultRoofDomain()
{
  StarDomain domain;
  domain.RadiusX = 16.0;
  domain.RadiusY = 11.0;
  domain.Shape = [](double theta)
  { return 1.0 + 0.06 * std::cos(3.0 * theta + 0.5) + 0.04 * std::sin(2.0 * theta - 0.3); };
  return domain;
}

GeneratedMesh MakeDefaultSurface(const DefaultSurfaceOptions& options)
{
  RingMeshOptions ring;
  ring.EdgeLength = options.EdgeLength;
  ring.Seed = options.Seed;
  return MeshHeightField(DefaultRoofHeight, DefaultRoofDomain(), ring);
}

} // namespace pqmesh
