// EvenSamples: a subset of points no two of which are closer than a spacing, and every point
// within that spacing of one of them (a maximal Poisson-disc subset), e.g. where to draw
// direction glyphs so that they neither crowd nor leave gaps, whatever the triangulation.
#pragma once

#include "Support/Types.h"

#include <vector>

namespace pqmesh
{

/// The indices (increasing) of a maximal subset of `points` whose pairwise distances are at
/// least `spacing`: greedy in index order, so the answer depends only on the points.
/// O(N log² N). Throws InputError unless `spacing` is positive and finite; non-finite points
/// are never chosen.
std::vector<Index> SampleEvenly(const Points& points, double spacing);

} // namespace pqmesh
