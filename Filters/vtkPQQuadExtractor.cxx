#include "vtkPQQuadExtractor.h"

#include "vtkPQArrayNames.h"
#include "vtkPQErrorCode.h"
#include "vtkPQFilterSupport.h"

#include "Quads/QuadExtraction.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPolyData.h>

#include <cmath>
#include <string>

namespace names = pqmesh::names;

vtkStandardNewMacro(vtkPQQuadExtractor);

vtkPQQuadExtractor::vtkPQQuadExtractor()
{
  this->SetNumberOfInputPorts(3);
}

int vtkPQQuadExtractor::FillInputPortInformation(int port, vtkInformation* info)
{
  if (!this->Superclass::FillInputPortInformation(port, info))
  {
    return 0;
  }
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

void vtkPQQuadExtractor::SetLinesConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkPQQuadExtractor::SetLinesData(vtkDataObject* lines)
{
  this->SetInputData(1, lines);
}

void vtkPQQuadExtractor::SetUmbilicsConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(2, output);
}

void vtkPQQuadExtractor::SetUmbilicsData(vtkDataObject* umbilics)
{
  this->SetInputData(2, umbilics);
}

namespace
{

void AddCounts(vtkFieldData* fd, const char* name, const std::vector<pqmesh::Index>& counts)
{
  auto array = pqmesh::convert::NewIntArray(name, static_cast<vtkIdType>(counts.size()));
  for (std::size_t k = 0; k < counts.size(); ++k)
  {
    array->SetValue(static_cast<vtkIdType>(k), static_cast<int>(counts[k]));
  }
  fd->AddArray(array);
}

/// The quad mesh with its arrays and its summary (the surface's, passed down the pipeline, does
/// not describe it).
void StoreQuadMesh(const pqmesh::QuadExtractionResult& result, vtkPolyData* output)
{
  using namespace pqmesh::convert;
  output->SetPoints(ToVTKPoints(result.Mesh.Coordinates));
  output->SetPolys(ToVTKCells(result.Mesh.Polygons));
  const vtkIdType nv = result.Mesh.NumPoints();
  auto kind = NewIntArray(names::VertexKind, nv);
  auto faceId = NewIntArray(names::FaceId, nv);
  auto lineIds = vtkSmartPointer<vtkIntArray>::New();
  lineIds->SetName(names::LineIds);
  lineIds->SetNumberOfComponents(2);
  lineIds->SetNumberOfTuples(nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    const std::size_t i = static_cast<std::size_t>(v);
    kind->SetValue(v, result.Kinds[i]);
    faceId->SetValue(v, static_cast<int>(result.SurfaceFaces[i]));
    lineIds->SetTypedComponent(v, 0, static_cast<int>(result.Lines[i][0]));
    lineIds->SetTypedComponent(v, 1, static_cast<int>(result.Lines[i][1]));
  }
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(kind);
  pd->AddArray(lineIds);
  pd->AddArray(faceId);
  const pqmesh::PolygonMeshQuality& q = result.Quality;
  AddPolygonQualityArrays(output, q);
  vtkFieldData* fd = output->GetFieldData();
  fd->Initialize();
  AddFieldValue(fd, names::QuadFraction, q.QuadFraction);
  AddCounts(fd, names::FaceSizeCounts, q.FaceSizeCounts);
  AddCounts(fd, names::ValenceCounts, q.ValenceCounts);
  AddFieldValue(fd, names::MaxPlanarity, q.MaxPlanarity);
  AddFieldValue(fd, names::MeanPlanarity, q.MeanPlanarity);
  AddFieldValue(fd, names::MaxAbsAngleDefect, q.MaxAbsAngleDefect);
  AddFabricationFigures(fd, q);
  AddFieldValue(fd, names::MinimumCrossingAngle, result.MinimumCrossingAngle);
  AddFieldValue(fd, names::MedianCrossingAngle, result.MedianCrossingAngle);
  AddFieldValue(fd, names::AreaRatio, result.AreaRatio());
  AddFieldCount(fd, names::EulerCharacteristic, q.EulerCharacteristic);
  AddFieldCount(fd, names::SurfaceEulerCharacteristic, result.SurfaceEulerCharacteristic);
  AddFieldCount(fd, names::NumberOfBoundaryLoops, q.NumBoundaryLoops);
  AddFieldCount(fd, names::TopologyMatches, result.TopologyMatches() ? 1 : 0);
  AddFieldCount(fd, names::NumberOfHoles, result.NumHoles);
  AddFieldCount(fd, names::NumberOfTrimmedEnds, result.NumTrimmedEnds);
  AddFieldCount(fd, names::NumberOfUmbilicsJoined, result.NumUmbilicsJoined);
  AddFieldCount(fd, names::NumberOfUmbilicsDropped, result.NumUmbilicsDropped);
  AddFieldCount(fd, names::NumberOfPolygonsSplit, result.NumPolygonsSplit);
  AddFieldCount(fd, names::NumberOfTJunctionsJoined, result.NumTJunctionsJoined);
  AddFieldCount(fd, names::NumberOfBoundaryEndsSnapped, result.NumBoundaryEndsSnapped);
  AddFieldString(fd, names::Domain, pqmesh::ToString(result.Domain));
}

} // namespace

int vtkPQQuadExtractor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* lineInput = vtkPolyData::GetData(inputVector[1]);
  vtkPointSet* umbilicInput = vtkPointSet::GetData(inputVector[2]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!lineInput)
  {
    vtkErrorMacro(<< "no lines (input 1): connect vtkPQCurvatureLineTracer's output");
    this->SetErrorCode(vtkPQErrorCode::BadInputError);
    return 0;
  }
  pqmesh::QuadExtractionOptions options;
  options.CornerAngle = this->CornerAngle;
  options.BoundaryTolerance = this->BoundaryTolerance;
  options.BoundarySnap = this->BoundarySnap;
  options.SplitPolygons = this->SplitPolygons;
  options.Domain = static_cast<pqmesh::Domain>(this->Domain);
  pqmesh::QuadExtractionResult result;
  std::string message;
  if (const unsigned long code = pqmesh::convert::RunCore(
        [&]
        {
          const auto mesh = pqmesh::convert::SharedTriangleMesh(input);
          const std::optional<Eigen::Matrix2Xd> map = pqmesh::convert::ToConformalMap(input);
          result = pqmesh::ExtractQuadMesh(*mesh, pqmesh::convert::ToTracedLines(lineInput),
            pqmesh::convert::ToUmbilics(umbilicInput, *mesh), options,
            pqmesh::convert::ToProgressCallback(this), map ? &*map : nullptr);
        },
        message))
  {
    PQMESH_FAIL(code, message);
  }
  if (!result.DomainFallback.empty())
  {
    vtkWarningMacro(<< "Domain CONFORMAL: " << result.DomainFallback
                    << "; the mesh is built on the surface");
  }
  StoreQuadMesh(result, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPQQuadExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CornerAngle: " << this->CornerAngle << "\n";
  os << indent << "BoundaryTolerance: " << this->BoundaryTolerance << "\n";
  os << indent << "BoundarySnap: " << this->BoundarySnap << "\n";
  os << indent << "SplitPolygons: " << (this->SplitPolygons ? "On" : "Off") << "\n";
  const char* domains[] = { "AUTOMATIC", "SURFACE", "CONFORMAL" };
  os << indent << "Domain: " << domains[this->Domain] << "\n";
}
