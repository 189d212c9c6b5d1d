// Error statistics of a curvature field against the exact curvature of an analytic surface, as
// the accuracy bars of Documentation/curvature.md define them.
#pragma once

#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureField.h"
#include "Mesh/TriangleMesh.h"

#include <ostream>

namespace pqmesh
{
namespace testing
{

struct CurvatureErrorStats
{
  std::size_t Count = 0;   ///< vertices measured
  std::size_t Invalid = 0; ///< vertices the estimator marked invalid (not in the statistics)
  double MedianK = 0;      ///< median of e_k = (|k1'-k1| + |k2'-k2|) / (|k1| + |k2|)
  double P95K = 0;
  double MedianAngle = 0; ///< degrees, between e1' and e1 modulo 180, where the exact
  double P95Angle = 0;    ///< |k1 - k2| > 0.2 (|k1| + |k2|) / 2
  std::size_t AngleCount = 0;
};

struct CurvatureErrorReport
{
  CurvatureErrorStats Interior; ///< farther than the band from the boundary
  CurvatureErrorStats Boundary; ///< within it
};

/// Measures `field` on `mesh` against `surface`. Vertices within `band` mean edge lengths of
/// the boundary (by shortest paths along edges) count as boundary vertices.
CurvatureErrorReport MeasureCurvatureErrors(const TriangleMesh& mesh, const CurvatureField& field,
  const AnalyticSurface& surface, double band = 3.0);

/// Shortest-path distance along edges from every vertex to the mesh boundary (infinity on
/// closed components).
std::vector<double> DistanceToBoundary(const TriangleMesh& mesh);

/// The exact curvature field of `surface` at the vertices of `mesh` (every vertex valid).
CurvatureField TruthField(const AnalyticSurface& surface, const TriangleMesh& mesh);

std::ostream& operator<<(std::ostream& out, const CurvatureErrorStats& stats);

} // namespace testing
} // namespace pqmesh
