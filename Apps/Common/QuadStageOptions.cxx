// Stage 5's options as pqmesh and pqmesh-studio register and apply them, and its summary.
#include "StageOptions.h"

#include "vtkPQArrayNames.h"

#include "vtkPQQuadExtractor.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <chrono>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace pqmesh
{
namespace cli
{

void ExtractOptionsForCli::Register(CLI::App* sub)
{
  if (SplitPolygons)
  {
    // `pqmesh run`: split unless asked not to (fewer n-gons for panels; stage 6 meets its
    // bars on both, planarization.md).
    sub->add_flag_function(
      "--keep-ngons", [this](std::int64_t) { SplitPolygons = false; },
      "Keep convex n-gons (n > 4) instead of cutting them into convex quads and triangles "
      "(faces with a reflex corner are cut either way)");
  }
  else
  {
    sub->add_flag("--split-ngons", SplitPolygons,
      "Cut every n-gon (n > 4) and concave quad into convex quads and triangles (faces with a "
      "reflex corner are cut either way)");
  }
  sub
    ->add_option("--corner-angle", CornerAngle,
      "Boundary vertices turning by more than this (degrees) become corners of the quad mesh")
    ->capture_default_str()
    ->check(InRange(QuadExtractionOptions::CornerAngleRange));
  sub
    ->add_option("--boundary-tolerance", BoundaryTolerance,
      "Largest distance of a boundary edge from the surface's boundary, in median edge "
      "lengths of the network")
    ->capture_default_str()
    ->check(InRange(QuadExtractionOptions::BoundaryToleranceRange));
  sub
    ->add_option("--boundary-snap", BoundarySnap,
      "Lines of the two families reaching the boundary closer than this (in median edge "
      "lengths) end together, a line that close to a corner ends at it, where that turns "
      "pentagons into quads (0: never)")
    ->capture_default_str()
    ->check(InRange(QuadExtractionOptions::BoundarySnapRange));
  sub
    ->add_option("--quad-domain", Domain,
      "Where the mesh is built: auto (where the lines were traced) | surface | conformal (in "
      "the surface's conformal parameter plane, carried back; discs only, other surfaces fall "
      "back to surface with a warning)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "auto", "surface", "conformal" }));
}

void ExtractOptionsForCli::Apply(vtkPQQuadExtractor* filter) const
{
  filter->SetSplitPolygons(SplitPolygons);
  filter->SetCornerAngle(CornerAngle);
  filter->SetBoundaryTolerance(BoundaryTolerance);
  filter->SetBoundarySnap(BoundarySnap);
  filter->SetDomain(Domain == "surface"     ? vtkPQQuadExtractor::SURFACE
                    : Domain == "conformal" ? vtkPQQuadExtractor::CONFORMAL
                                            : vtkPQQuadExtractor::AUTOMATIC);
}

std::string QuadSummary(vtkPolyData* quads)
{
  std::ostringstream out;
  out << quads->GetNumberOfPolys() << " faces, " << std::fixed << std::setprecision(1)
      << 100 * FieldValue(quads, names::QuadFraction) << "% quads";
  if (vtkDataArray* sizes = quads->GetFieldData()->GetArray(names::FaceSizeCounts))
  {
    std::string others;
    for (vtkIdType n = 3; n < sizes->GetNumberOfTuples(); ++n)
    {
      const long long count = static_cast<long long>(sizes->GetComponent(n, 0));
      if (n != 4 && count > 0)
      {
        others += (others.empty() ? "" : ", ") + std::to_string(count) + "×" + std::to_string(n);
      }
    }
    if (!others.empty())
    {
      out << " (" << others << ")";
    }
  }
  out << std::setprecision(4) << ", planarity max " << FieldValue(quads, names::MaxPlanarity)
      << " mean " << FieldValue(quads, names::MeanPlanarity) << ", area ratio "
      << FieldValue(quads, names::AreaRatio) << ", Euler characteristic "
      << static_cast<int>(FieldValue(quads, names::EulerCharacteristic))
      << (FieldValue(quads, names::TopologyMatches) == 1 ? " (as the surface)"
                                                         : " (NOT as the surface)")
      << FabricationSummary(quads);
  return out.str();
}

} // namespace cli
} // namespace pqmesh
