// Irregular triangle meshes of smooth surfaces given in "ring coordinates".
//
// Used to make the embedded default surface and the analytic test surfaces. The points lie on
// rings t = const, spaced evenly in arc length along and across the rings with random jitter;
// neighbouring rings are zipped into triangles and the result is made Delaunay by edge flips.
// The connectivity is irregular (valences vary), which keeps estimators honest: regular grids
// let errors cancel.
#pragma once

#include "Mesh/TriangleMesh.h"

#include <cstdint>
#include <functional>

namespace pqmesh
{

/// A smooth surface parameterised by t in [0, 1] across the rings and theta in [0, 2 pi) along
/// each ring (periodic).
struct RingSurface
{
  std::function<Eigen::Vector3d(double t, double theta)> Point;
  /// t = 0 is a single point (a pole or a centre), not a ring.
  bool StartsAtPoint = false;
  /// t = 1 is a single point.
  bool EndsAtPoint = false;
  /// t = 0 and t = 1 are the same ring (a torus); then neither end is a point.
  bool PeriodicInT = false;
};

struct RingMeshOptions
{
  /// Target edge length in model units.
  double EdgeLength = 0.1;
  std::uint64_t Seed = 1;
  /// Random displacement of each point, as a fraction of the spacing (peak to peak), along and
  /// across its ring. Below 1, rings never cross.
  double Jitter = 0.4;
  /// Flip edges until every interior edge is (3D) Delaunay: no obtuse slivers from the zipper.
  bool DelaunayFlips = true;
};

/// Points and faces before validation. Faces are counter-clockwise around the direction
/// d/dt × d/dtheta (so a disk parameterised by polar coordinates faces +z).
struct GeneratedMesh
{
  Points Coordinates = Points(3, 0);
  std::vector<Face> Faces;
};

GeneratedMesh MeshRingSurface(const RingSurface& surface, const RingMeshOptions& options);

/// Flips interior edges whose opposite angles sum to more than pi, where the flip keeps both
/// triangles within 60 degrees of the old pair's normal and creates no existing edge. Returns
/// the number of flips. O(F) per pass; a few passes in practice.
std::size_t FlipToDelaunay(const Points& points, std::vector<Face>& faces);

} // namespace pqmesh
