// The embedded default surface of `pqmesh run`: a freeform roof.
//
// A height field over a rounded, irregular outline about 32 m x 23 m: a round hill whose top
// is nearly umbilic, an elongated hill, the saddle between them, a dip near the front edge, and
// a sag towards the curved boundary. Generated deterministically (same points and faces on every
// machine) and irregularly triangulated, about 35,000 triangles at the default edge length.
#pragma once

#include "HeightField.h"

namespace pqmesh
{

struct DefaultSurfaceOptions
{
  /// Target edge length in metres (model units).
  double EdgeLength = 0.2;
  std::uint64_t Seed = 20261214;
};

/// The roof's height and its exact derivatives (for ground truth in tests).
HeightSample DefaultRoofHeight(double x, double y);

/// The roof's outline.
StarDomain DefaultRoofDomain();

GeneratedMesh MakeDefaultSurface(const DefaultSurfaceOptions& options = {});

} // namespace pqmesh
