#include "vtkPQUmbilicDetector.h"

#include "vtkPQCoreConversion.h"
#include "vtkPQErrorCode.h"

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

vtkStandardNewMacro(vtkPQUmbilicDetector);

vtkPQUmbilicDetector::vtkPQUmbilicDetector()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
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

int vtkPQUmbilicDetector::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPointSet* manualInput = vtkPointSet::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* regionsOutput = vtkPolyData::GetData(outputVector, 1);
  this->SetErrorCode(vtkErrorCode::NoError);

  pqmesh::convert::StageFields fields;
  std::string defect;
  if (!pqmesh::convert::ToStageFields(input, this->Field, fields, defect))
  {
    vtkErrorMacro(<< defect);
    this->SetErrorCode(vtkPQErrorCode::BadInputError);
    return 0;
  }
  const bool relative = fields.IsRelative;
  const double unit = fields.Unit;
  const pqmesh::CurvatureField& field = fields.Field();

  std::vector<Eigen::Vector3d> manual;
  if (manualInput && manualInput->GetPoints())
  {
    for (vtkIdType i = 0; i < manualInput->GetNumberOfPoints(); ++i)
    {
      double p[3];
      manualInput->GetPoint(i, p);
      manual.emplace_back(p[0], p[1], p[2]);
    }
  }

  pqmesh::UmbilicOptions options;
  options.Detection = this->Detection == BARYCENTRIC_SOLVE
                        ? pqmesh::UmbilicDetection::BarycentricSolve
                        : pqmesh::UmbilicDetection::LineFieldIndex;
  options.RegionThreshold = this->RegionThreshold;
  options.MinimumRegionArea = this->MinimumRegionArea;
  options.CancellationDistance = this->CancellationDistance;
  options.GenericTolerance = this->GenericTolerance;
  options.BarycentricTolerance = this->BarycentricTolerance;
  options.ResidualTolerance = this->ResidualTolerance;

  pqmesh::UmbilicResult result;
  std::string message;
  if (const unsigned long code = pqmesh::convert::RunCore(
        [&]
        {
          const pqmesh::TriangleMesh mesh = pqmesh::convert::ToTriangleMesh(input);
          const pqmesh::PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
            field.Directions2, field.Valid, unit };
          result = pqmesh::DetectUmbilics(
            mesh, view, options, manual, pqmesh::convert::ToProgressCallback(this));
          // Barycentric coordinates in the input's corner order (TriangleMesh may have reversed
          // an inward-facing closed component).
          vtkCellArray* polys = input->GetPolys();
          for (pqmesh::Umbilic& u : result.Umbilics)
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
        },
        message))
  {
    if (!message.empty())
    {
      vtkErrorMacro(<< message);
    }
    this->SetErrorCode(code);
    return 0;
  }

  // Output 0: the umbilics.
  pqmesh::convert::ToUmbilicPoints(result.Umbilics, output);
  int wedges = 0, trisectors = 0, notGeneric = 0, manualCount = 0;
  for (const pqmesh::Umbilic& u : result.Umbilics)
  {
    manualCount += u.Manual;
    wedges += !u.Manual && u.Type == pqmesh::kWedge;
    trisectors += !u.Manual && u.Type == pqmesh::kTrisector;
    notGeneric += !u.Manual && u.Type == pqmesh::kNotGeneric;
  }

  vtkFieldData* fd = output->GetFieldData();
  pqmesh::convert::AddFieldString(fd, "UmbilicField", relative ? "relative" : "classical");
  pqmesh::convert::AddFieldCount(fd, "NumberOfWedges", static_cast<std::size_t>(wedges));
  pqmesh::convert::AddFieldCount(fd, "NumberOfTrisectors", static_cast<std::size_t>(trisectors));
  pqmesh::convert::AddFieldCount(fd, "NumberOfNotGeneric", static_cast<std::size_t>(notGeneric));
  pqmesh::convert::AddFieldCount(fd, "NumberOfManual", static_cast<std::size_t>(manualCount));
  pqmesh::convert::AddFieldValue(fd, "IndexSum", result.IndexSum);
  pqmesh::convert::AddFieldCount(fd, "NumberOfRegions", result.Regions.size());
  const vtkIdType numRegions = static_cast<vtkIdType>(result.Regions.size());
  auto regionArea = pqmesh::convert::NewDoubleArray("RegionArea", 1, numRegions);
  auto regionIndex = pqmesh::convert::NewDoubleArray("RegionIndex", 1, numRegions);
  auto regionCentroid = pqmesh::convert::NewDoubleArray("RegionCentroid", 3, numRegions);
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
  pqmesh::convert::AddFieldCount(fd, "NumberOfCancelledPairs", result.CancelledPairs.size());
  const vtkIdType numPairs = static_cast<vtkIdType>(result.CancelledPairs.size());
  auto pairs = pqmesh::convert::NewDoubleArray("CancelledPairs", 6, numPairs);
  for (vtkIdType p = 0; p < numPairs; ++p)
  {
    const pqmesh::CancelledPair& pair = result.CancelledPairs[static_cast<std::size_t>(p)];
    const double tuple[6] = { pair.Wedge.Position.x(), pair.Wedge.Position.y(),
      pair.Wedge.Position.z(), pair.Trisector.Position.x(), pair.Trisector.Position.y(),
      pair.Trisector.Position.z() };
    pairs->SetTypedTuple(p, tuple);
  }
  fd->AddArray(pairs);
  pqmesh::convert::AddFieldCount(
    fd, "NumberOfSkippedFaces", static_cast<std::size_t>(result.NumSkippedFaces));
  pqmesh::convert::AddFieldValue(fd, "CancellationDistance", result.CancellationDistance);
  pqmesh::convert::AddFieldValue(fd, "MinimumRegionArea", result.MinimumRegionArea);

  // Output 1: the faces of the regions.
  regionsOutput->SetPoints(input->GetPoints());
  auto regionCells = vtkSmartPointer<vtkCellArray>::New();
  auto regionId = pqmesh::convert::NewIntArray("RegionId", 0);
  auto regionFace = pqmesh::convert::NewIntArray("FaceId", 0);
  vtkCellArray* polys = input->GetPolys();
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
