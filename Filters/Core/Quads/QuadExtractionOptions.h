// Stage 5's options with their defaults and ranges (no Eigen: the VTK filter and the command
// line take them from here).
#pragma once

#include "Fields/DomainOptions.h"
#include "Support/OptionRange.h"

namespace pqmesh
{

struct QuadExtractionOptions
{
  /// Boundary vertices turning by more than this (degrees) are corners.
  double CornerAngle = 30;
  static constexpr OptionRange<double> CornerAngleRange{ 0, 180 };
  /// The largest distance of a boundary edge from the surface's boundary, as a fraction of
  /// the network's median edge length, or of 5% of the bounding-box diagonal if that is less
  /// (more vertices are put on the boundary until it holds).
  double BoundaryTolerance = 0.1;
  static constexpr OptionRange<double> BoundaryToleranceRange{ 1e-6, kNoUpperBound };
  /// Two lines of different families that reach the boundary closer than this fraction of
  /// the median edge length end together in the middle of their boundary edge, and a line
  /// that reaches it that close to a corner ends at the corner, where that turns pentagons
  /// into quads (0: never).
  double BoundarySnap = 0.3;
  static constexpr OptionRange<double> BoundarySnapRange{ 0, 0.5 };
  /// Cut every n-gon (n > 4) into convex quads and triangles, not only the faces that are
  /// not convex (those are always cut).
  bool SplitPolygons = false;
  /// Where the mesh is built (ExtractQuadMesh): Automatic builds in the plane of the map given,
  /// or of a solved one when the lines were traced in the plane (they carry Parameters), else
  /// on the surface; Conformal in the plane of the map given or solved; Surface on the surface.
  /// A surface that is not a disc, or a map that folds, falls back to the surface.
  pqmesh::Domain Domain = pqmesh::Domain::Automatic;
};

} // namespace pqmesh
