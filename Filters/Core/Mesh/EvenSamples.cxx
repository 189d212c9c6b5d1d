#include "Mesh/EvenSamples.h"

#include "Mesh/GrowingPointIndex.h"
#include "Support/Error.h"

#include <cmath>

namespace pqmesh
{

std::vector<Index> SampleEvenly(const Points& points, double spacing)
{
  if (!(spacing > 0) || !std::isfinite(spacing))
  {
    throw InputError("the sample spacing must be positive and finite");
  }
  GrowingPointIndex chosen;
  std::vector<Index> samples;
  // Strictly closer than the spacing rejects: samples exactly `spacing` apart are both kept.
  const auto tooClose = [spacing](Index, double distance) { return distance < spacing; };
  for (Index i = 0; i < static_cast<Index>(points.cols()); ++i)
  {
    const Eigen::Vector3d p = points.col(i);
    if (!p.allFinite() || chosen.AnyWithin(p, spacing, tooClose))
    {
      continue;
    }
    chosen.Add(p);
    samples.push_back(i);
  }
  return samples;
}

} // namespace pqmesh
