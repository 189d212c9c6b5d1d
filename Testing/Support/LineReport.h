// Measures of traced curvature line networks for the tests: crossings within a family, distance
// of samples from their faces, spacing between neighbouring lines, deviation from circles.
#pragma once

#include "Curvature/CurvatureField.h"
#include "Lines/CurvatureLineTracing.h"

#include <string>

namespace pqmesh
{
namespace testing
{

/// Traces the classical network of `field` (umbilics detected with the default options, and
/// returned in `umbilics` if given).
LineTracingResult Trace(const TriangleMesh& mesh, const CurvatureField& field,
  const LineTracingOptions& options = {}, const std::vector<UserSeed>& seeds = {},
  std::vector<Umbilic>* umbilics = nullptr);

/// "12 + 14 lines (3 closed), 2 rejected, uncovered 0.1% / 0.3%, terminations ...".
std::string Describe(const LineTracingResult& result);

/// The number of pairs of segments of one family (of different lines, or of one line and not
/// neighbours along it) that cross properly inside a face.
int CountSameFamilyCrossings(const TriangleMesh& mesh, const LineTracingResult& result);

/// The largest distance of a line point from the face its FaceId names.
double LargestDistanceFromFaces(const TriangleMesh& mesh, const LineTracingResult& result);

/// The distance from each point of each line of `family` to the nearest point of another line
/// of that family beside it (at least 60° off the line's tangent, so lines ending ahead do not
/// count), over points with such a neighbour closer than `cutoff`; mean and standard deviation.
void NeighbourSpacing(
  const LineTracingResult& result, int family, double cutoff, double& mean, double& deviation);

} // namespace testing
} // namespace pqmesh
