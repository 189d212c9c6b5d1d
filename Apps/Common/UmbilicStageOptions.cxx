// Stage 3's options as pqmesh and pqmesh-studio register and apply them, and its summary.
#include "StageOptions.h"

#include "vtkPQArrayNames.h"

#include "vtkPQConversion.h"

#include "Relative/RelativeSphere.h"
#include "vtkPQRelativeSphere.h"
#include "vtkPQUmbilicDetector.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace pqmesh
{
namespace cli
{

void UmbilicOptionsForCli::Register(CLI::App* sub)
{
  sub
    ->add_option("--detection", Detection,
      "How faces with an umbilic are found: index (the direction field's index per face; "
      "indices add up to the Euler characteristic) | thesis (the thesis' barycentric solve, 6.4)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "index", "thesis" }));
  sub
    ->add_option("--region-threshold", RegionThreshold,
      "Largest anisotropy (k1-k2)/(|k1|+|k2|+k0) of an umbilic region's vertices (0: no regions)")
    ->capture_default_str()
    ->check(InRange(UmbilicOptions::RegionThresholdRange));
  sub
    ->add_option("--region-area", MinimumRegionArea,
      "Smallest area of an umbilic region (0: a disc two mean edge lengths in radius)")
    ->capture_default_str()
    ->check(InRange(UmbilicOptions::MinimumRegionAreaRange));
  sub
    ->add_option("--cancel-distance", CancellationDistance,
      "Wedge-trisector pairs closer than this cancel (negative: 3 mean edge lengths; 0: none)")
    ->capture_default_str()
    ->check(InRange(UmbilicOptions::CancellationDistanceRange));
  sub
    ->add_option("--generic-tolerance", GenericTolerance,
      "|delta| below this fraction of its largest value: not generic (type 0)")
    ->capture_default_str()
    ->check(InRange(UmbilicOptions::GenericToleranceRange));
}

void UmbilicOptionsForCli::Apply(vtkPQUmbilicDetector* filter) const
{
  filter->SetDetection(Detection == "thesis" ? vtkPQUmbilicDetector::BARYCENTRIC_SOLVE
                                             : vtkPQUmbilicDetector::LINE_FIELD_INDEX);
  filter->SetRegionThreshold(RegionThreshold);
  filter->SetMinimumRegionArea(MinimumRegionArea);
  filter->SetCancellationDistance(CancellationDistance);
  filter->SetGenericTolerance(GenericTolerance);
}

std::string UmbilicSummary(vtkPolyData* umbilics)
{
  std::ostringstream out;
  out << umbilics->GetNumberOfPoints() << " umbilics ("
      << FieldValue(umbilics, names::NumberOfWedges) << " wedges, "
      << FieldValue(umbilics, names::NumberOfTrisectors) << " trisectors";
  if (const double other = FieldValue(umbilics, names::NumberOfNotGeneric))
  {
    out << ", " << other << " not generic";
  }
  if (const double manual = FieldValue(umbilics, names::NumberOfManual))
  {
    out << ", " << manual << " manual";
  }
  out << "), " << FieldValue(umbilics, names::NumberOfRegions) << " regions, "
      << FieldValue(umbilics, names::NumberOfCancelledPairs) << " cancelled pairs, index sum "
      << FieldValue(umbilics, names::IndexSum);
  if (const double skipped = FieldValue(umbilics, names::NumberOfSkippedFaces))
  {
    out << ", " << skipped << " faces skipped (invalid tensors)";
  }
  return out.str();
}

} // namespace cli
} // namespace pqmesh
