#include "vtkPQUmbilicDetector.h"

#include "vtkPQArrayNames.h"
#include "vtkPQErrorCode.h"
#include "vtkPQFilterSupport.h"

#include "Umbilics/UmbilicDetection.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

namespace names = pqmesh::names;

vtkStandardNewMacro(vtkPQUmbilicDetector);

static_assert(vtkPQUmbilicDetector::AUTOMATIC == int(pqmesh::FieldChoice::Automatic) &&
                vtkPQUmbilicDetector::RELATIVE == int(pqmesh::FieldChoice::Relative),
  "Field is pqmesh::FieldChoice");
static_assert(
  vtkPQUmbilicDetector::BARYCENTRIC_SOLVE == int(pqmesh::UmbilicDetection::BarycentricSolve),
  "Detection is pqmesh::UmbilicDetection");

vtkPQUmbilicDetector::vtkPQUmbilicDetector()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  pqmesh::convert::SetFieldArrayDefaults(this);
}

int vtkPQUmbilicDetector::FillInputPortInformation(int port, vtkInformation* info)
{
  if (!this->Superclass::FillInputPortInformation(port, info))
  {
    return 0;
  }
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

void vtkPQUmbilicDetector::SetManualUmbilicsConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkPQUmbilicDetector::SetManualUmbilicsData(vtkDataObject* points)
{
  this->SetInputData(1, points);
}

namespace
{

/// The umbilics' barycentric coordinates in `input`'s corner order (TriangleMesh may have
/// reversed an inward-facing closed component).
void ToInputCornerOrder(
  vtkPolyData* input, const pqmesh::TriangleMesh& mesh, std::vector<pqmesh::Umbilic>& umbilics)
{
  // Barycentric coordinates in the input's corner order (TriangleMesh may have reversed
  // an inward-facing closed component).
  vtkCellArray* polys = input->GetPolys();
  for (pqmesh::Umbilic& u : umbilics)
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    polys->GetCellAtId(u.Face, size, ids);
    const pqmesh::Face& corners = mesh.GetFace(u.Face);
    Eigen::Vector3d lambda = u.Barycentric;
    for (int j = 0; j < 3; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (corners[k] == ids[j])
        {
          lambda[j] = u.Barycentric[k];
        }
      }
    }
    u.Barycentric = lambda;
  }
}

/// The umbilics (output 0) with their summary.
void StoreUmbilics(const pqmesh::UmbilicResult& result, bool relative, vtkPolyData* output)
{
  using namespace pqmesh::convert;
  ToUmbilicPoints(result.Umbilics, output);
  int wedges = 0, trisectors = 0, notGeneric = 0, manualCount = 0;
  for (const pqmesh::Umbilic& u : result.Umbilics)
  {
    manualCount += u.Manual;
    wedges += !u.Manual && u.Type == pqmesh::kWedge;
    trisectors += !u.Manual && u.Type == pqmesh::kTrisector;
    notGeneric += !u.Manual && u.Type == pqmesh::kNotGeneric;
  }

  vtkFieldData* fd = output->GetFieldData();
  AddFieldString(fd, names::UmbilicField, relative ? "relative" : "classical");
  AddFieldCount(fd, names::NumberOfWedges, static_cast<std::size_t>(wedges));
  AddFieldCount(fd, names::NumberOfTrisectors, static_cast<std::size_t>(trisectors));
  AddFieldCount(fd, names::NumberOfNotGeneric, static_cast<std::size_t>(notGeneric));
  AddFieldCount(fd, names::NumberOfManual, static_cast<std::size_t>(manualCount));
  AddFieldValue(fd, names::IndexSum, result.IndexSum);
  AddFieldCount(fd, names::NumberOfRegions, result.Regions.size());
  const vtkIdType numRegions = static_cast<vtkIdType>(result.Regions.size());
  auto regionArea = NewDoubleArray(names::RegionArea, 1, numRegions);
  auto regionIndex = NewDoubleArray(names::RegionIndex, 1, numRegions);
  auto regionCentroid = NewDoubleArray(names::RegionCentroid, 3, numRegions);
  for (vtkIdType r = 0; r < numRegions; ++r)
  {
    const pqmesh::UmbilicRegion& region = result.Regions[static_cast<std::size_t>(r)];
    regionArea->SetValue(r, region.Area);
    regionIndex->SetValue(r, region.IndexSum);
    regionCentroid->SetTypedTuple(r, region.Centroid.data());
  }
  fd->AddArray(regionArea);
  fd->AddArray(regionIndex);
  fd->AddArray(regionCentroid);
  AddFieldCount(fd, names::NumberOfCancelledPairs, result.CancelledPairs.size());
  const vtkIdType numPairs = static_cast<vtkIdType>(result.CancelledPairs.size());
  auto pairs = NewDoubleArray(names::CancelledPairs, 6, numPairs);
  for (vtkIdType p = 0; p < numPairs; ++p)
  {
    const pqmesh::CancelledPair& pair = result.CancelledPairs[static_cast<std::size_t>(p)];
    const double tuple[6] = { pair.Wedge.Position.x(), pair.Wedge.Position.y(),
      pair.Wedge.Position.z(), pair.Trisector.Position.x(), pair.Trisector.Position.y(),
      pair.Trisector.Position.z() };
    pairs->SetTypedTuple(p, tuple);
  }
  fd->AddArray(pairs);
  AddFieldCount(fd, names::NumberOfSkippedFaces, static_cast<std::size_t>(result.NumSkippedFaces));
  AddFieldValue(fd, names::CancellationDistance, result.CancellationDistance);
  AddFieldValue(fd, names::MinimumRegionArea, result.MinimumRegionArea);
}

/// The faces of the regions (output 1).
void StoreRegions(
  const pqmesh::UmbilicResult& result, vtkPolyData* input, vtkPolyData* regionsOutput)
{
  using namespace pqmesh::convert;
  regionsOutput->SetPoints(input->GetPoints());
  auto regionCells = vtkSmartPointer<vtkCellArray>::New();
  auto regionId = NewIntArray(names::RegionId, 0);
  auto regionFace = NewIntArray(names::FaceId, 0);
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType numRegions = static_cast<vtkIdType>(result.Regions.size());
  for (vtkIdType r = 0; r < numRegions; ++r)
  {
    for (const pqmesh::Index f : result.Regions[static_cast<std::size_t>(r)].Faces)
    {
      vtkIdType size = 0;
      const vtkIdType* ids = nullptr;
      polys->GetCellAtId(f, size, ids);
      regionCells->InsertNextCell(size, ids);
      regionId->InsertNextValue(static_cast<int>(r));
      regionFace->InsertNextValue(f);
    }
  }
  regionsOutput->SetPolys(regionCells);
  regionsOutput->GetCellData()->AddArray(regionId);
  regionsOutput->GetCellData()->AddArray(regionFace);
}

} // namespace

int vtkPQUmbilicDetector::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPointSet* manualInput = vtkPointSet::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* regionsOutput = vtkPolyData::GetData(outputVector, 1);
  this->SetErrorCode(vtkErrorCode::NoError);
  const pqmesh::convert::FieldArrays arrays = pqmesh::convert::FetchFieldArrays(
    [&](int k) { return this->GetInputArrayToProcess(k, inputVector); });
  pqmesh::StageFields fields;
  std::string message;
  if (!pqmesh::convert::ToStageFields(
        input, arrays, static_cast<pqmesh::FieldChoice>(this->Field), fields, message))
  {
    PQMESH_FAIL(vtkPQErrorCode::BadInputError, message);
  }
  pqmesh::UmbilicOptions options;
  options.Detection = static_cast<pqmesh::UmbilicDetection>(this->Detection);
  options.RegionThreshold = this->RegionThreshold;
  options.MinimumRegionArea = this->MinimumRegionArea;
  options.CancellationDistance = this->CancellationDistance;
  options.GenericTolerance = this->GenericTolerance;
  options.BarycentricTolerance = this->BarycentricTolerance;
  options.ResidualTolerance = this->ResidualTolerance;
  pqmesh::UmbilicResult result;
  if (const unsigned long code = pqmesh::convert::RunCore(
        [&]
        {
          const auto mesh = pqmesh::convert::SharedTriangleMesh(input);
          const pqmesh::CurvatureField& field = fields.Field();
          const pqmesh::PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
            field.Directions2, field.Valid, fields.IsRelative ? fields.Unit : 1.0 };
          const pqmesh::Points manual =
            pqmesh::convert::ToPoints(manualInput ? manualInput->GetPoints() : nullptr);
          std::vector<Eigen::Vector3d> points;
          for (pqmesh::Index i = 0; i < manual.cols(); ++i)
          {
            points.emplace_back(manual.col(i));
          }
          result = pqmesh::DetectUmbilics(
            *mesh, view, options, points, pqmesh::convert::ToProgressCallback(this));
          ToInputCornerOrder(input, *mesh, result.Umbilics);
        },
        message))
  {
    PQMESH_FAIL(code, message);
  }
  StoreUmbilics(result, fields.IsRelative, output);
  StoreRegions(result, input, regionsOutput);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPQUmbilicDetector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* fields[] = { "AUTOMATIC", "CLASSICAL", "RELATIVE" };
  os << indent << "Field: " << fields[this->Field] << "\n";
  os << indent << "Detection: "
     << (this->Detection == BARYCENTRIC_SOLVE ? "BARYCENTRIC_SOLVE" : "LINE_FIELD_INDEX") << "\n";
  os << indent << "RegionThreshold: " << this->RegionThreshold << "\n";
  os << indent << "MinimumRegionArea: " << this->MinimumRegionArea << "\n";
  os << indent << "CancellationDistance: " << this->CancellationDistance << "\n";
  os << indent << "GenericTolerance: " << this->GenericTolerance << "\n";
  os << indent << "BarycentricTolerance: " << this->BarycentricTolerance << "\n";
  os << indent << "ResidualTolerance: " << this->ResidualTolerance << "\n";
}
