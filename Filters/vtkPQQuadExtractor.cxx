#include "vtkPQQuadExtractor.h"

#include "vtkPQCoreConversion.h"
#include "vtkPQErrorCode.h"

#include "Fields/ConformalParameterization.h"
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

/// Stage 4's polylines as traced lines; throws InputError naming the defect.
std::vector<pqmesh::TracedLine> ToTracedLines(vtkPolyData* lines)
{
  vtkCellData* cd = lines->GetCellData();
  vtkDataArray* family = cd->GetArray("Family");
  vtkDataArray* end = cd->GetArray("Termination");
  vtkDataArray* start = cd->GetArray("StartTermination");
  vtkDataArray* closed = cd->GetArray("Closed");
  vtkDataArray* seed = cd->GetArray("SeedType");
  vtkDataArray* face = lines->GetPointData()->GetArray("FaceId");
  const vtkIdType n = lines->GetNumberOfLines();
  if (lines->GetNumberOfPolys() + lines->GetNumberOfStrips() + lines->GetNumberOfVerts() > 0)
  {
    throw pqmesh::InputError("the lines (input 1) have cells that are not polylines");
  }
  if (!family || family->GetNumberOfTuples() != n || !face ||
      face->GetNumberOfTuples() != lines->GetNumberOfPoints())
  {
    throw pqmesh::InputError("the lines (input 1) need cell data Family and point data FaceId "
                             "(vtkPQCurvatureLineTracer's output)");
  }
  for (vtkDataArray* optional : { end, start, closed, seed })
  {
    if (optional && optional->GetNumberOfTuples() != n)
    {
      throw pqmesh::InputError(std::string("the lines' cell array ") + optional->GetName() +
                               " does not have one value per line");
    }
  }
  std::vector<pqmesh::TracedLine> result;
  result.reserve(static_cast<std::size_t>(n));
  auto it = vtk::TakeSmartPointer(lines->GetLines()->NewIterator());
  vtkIdType i = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++i)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(count, ids);
    pqmesh::TracedLine line;
    const double familyValue = family->GetComponent(i, 0);
    if (familyValue != 1 && familyValue != 2)
    {
      throw pqmesh::InputError(
        "line " + std::to_string(i) + " has Family " + std::to_string(familyValue) + " (1 or 2)");
    }
    line.Family = static_cast<int>(familyValue);
    auto termination = [](vtkDataArray* array, vtkIdType cell)
    {
      const double value = array ? array->GetComponent(cell, 0) : 1.0;
      return value >= 1 && value <= 8 ? static_cast<pqmesh::LineTermination>(value)
                                      : pqmesh::kBoundary;
    };
    line.StartTermination = termination(start, i);
    line.EndTermination = termination(end, i);
    const bool repeats = count > 2 && ids[0] == ids[count - 1];
    line.Closed = closed ? closed->GetComponent(i, 0) != 0 : repeats;
    if (seed)
    {
      const double kind = seed->GetComponent(i, 0);
      line.Seed = kind >= 0 && kind <= 5 ? static_cast<pqmesh::SeedKind>(kind) : pqmesh::kSeedUser;
    }
    // A closed line repeats its first point: the core takes it once.
    const vtkIdType used = line.Closed && repeats ? count - 1 : count;
    for (vtkIdType k = 0; k < used; ++k)
    {
      if (ids[k] < 0 || ids[k] >= lines->GetNumberOfPoints())
      {
        throw pqmesh::InputError("line " + std::to_string(i) + " has point id " +
                                 std::to_string(ids[k]) + " of " +
                                 std::to_string(lines->GetNumberOfPoints()) + " points");
      }
      double p[3];
      lines->GetPoint(ids[k], p);
      line.Points.emplace_back(p[0], p[1], p[2]);
      const double f = face->GetComponent(ids[k], 0);
      if (!(f >= 0 && f < 2e9 && f == std::floor(f)))
      {
        throw pqmesh::InputError("line " + std::to_string(i) + " has FaceId " + std::to_string(f) +
                                 " (a face index of the surface)");
      }
      line.Faces.push_back(static_cast<pqmesh::Index>(f));
    }
    result.push_back(std::move(line));
  }
  return result;
}

void AddCounts(vtkFieldData* fd, const char* name, const std::vector<pqmesh::Index>& counts)
{
  auto array = pqmesh::convert::NewIntArray(name, static_cast<vtkIdType>(counts.size()));
  for (std::size_t k = 0; k < counts.size(); ++k)
  {
    array->SetValue(static_cast<vtkIdType>(k), static_cast<int>(counts[k]));
  }
  fd->AddArray(array);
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
  pqmesh::QuadExtractionResult result;
  std::string message, fallback;
  bool inPlane = false;
  const bool plane =
    this->Domain == CONFORMAL ||
    (this->Domain == AUTOMATIC &&
      pqmesh::convert::FieldString(lineInput->GetFieldData(), "Domain") == "conformal");
  if (const unsigned long code = pqmesh::convert::RunCore(
        [&]
        {
          const pqmesh::TriangleMesh mesh = pqmesh::convert::ToTriangleMesh(input);
          std::vector<pqmesh::Umbilic> umbilics;
          if (umbilicInput)
          {
            std::string defect;
            umbilics = pqmesh::convert::ToUmbilics(umbilicInput, mesh, defect);
            if (!defect.empty())
            {
              throw pqmesh::InputError(defect);
            }
          }
          if (plane)
          {
            // The tracer's map: the solve is deterministic.
            pqmesh::ConformalParameterizationResult map;
            try
            {
              map = pqmesh::ComputeConformalParameterization(mesh);
            }
            catch (const pqmesh::InputError& e)
            {
              fallback = e.what();
            }
            catch (const pqmesh::NumericalError& e)
            {
              fallback = e.what();
            }
            if (fallback.empty())
            {
              try
              {
                result =
                  pqmesh::ExtractQuadMeshInPlane(mesh, map.Coordinates, ToTracedLines(lineInput),
                    umbilics, options, pqmesh::convert::ToProgressCallback(this));
                inPlane = true;
                return;
              }
              catch (const pqmesh::PlaneDomainError& e)
              {
                fallback = e.what(); // a folded map: on the surface instead
              }
            }
          }
          result = pqmesh::ExtractQuadMesh(mesh, ToTracedLines(lineInput), umbilics, options,
            pqmesh::convert::ToProgressCallback(this));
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

  output->SetPoints(pqmesh::convert::ToVTKPoints(result.Mesh.Coordinates));
  output->SetPolys(pqmesh::convert::ToVTKCells(result.Mesh.Polygons));
  const vtkIdType nv = result.Mesh.NumPoints();
  auto kind = pqmesh::convert::NewIntArray("VertexKind", nv);
  auto faceId = pqmesh::convert::NewIntArray("FaceId", nv);
  auto lineIds = vtkSmartPointer<vtkIntArray>::New();
  lineIds->SetName("LineIds");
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
  pqmesh::convert::AddPolygonQualityArrays(output, q);

  // The surface's summary (passed down the pipeline) does not describe the quad mesh.
  vtkFieldData* fd = output->GetFieldData();
  fd->Initialize();
  pqmesh::convert::AddFieldValue(fd, "QuadFraction", q.QuadFraction);
  AddCounts(fd, "FaceSizeCounts", q.FaceSizeCounts);
  AddCounts(fd, "ValenceCounts", q.ValenceCounts);
  pqmesh::convert::AddFieldValue(fd, "MaxPlanarity", q.MaxPlanarity);
  pqmesh::convert::AddFieldValue(fd, "MeanPlanarity", q.MeanPlanarity);
  pqmesh::convert::AddFieldValue(fd, "MaxAbsAngleDefect", q.MaxAbsAngleDefect);
  pqmesh::convert::AddFieldValue(fd, "MinimumCrossingAngle", result.MinimumCrossingAngle);
  pqmesh::convert::AddFieldValue(fd, "MedianCrossingAngle", result.MedianCrossingAngle);
  pqmesh::convert::AddFieldValue(fd, "AreaRatio", result.AreaRatio());
  pqmesh::convert::AddFieldCount(fd, "EulerCharacteristic", q.EulerCharacteristic);
  pqmesh::convert::AddFieldCount(
    fd, "SurfaceEulerCharacteristic", result.SurfaceEulerCharacteristic);
  pqmesh::convert::AddFieldCount(fd, "NumberOfBoundaryLoops", q.NumBoundaryLoops);
  pqmesh::convert::AddFieldCount(fd, "TopologyMatches", result.TopologyMatches() ? 1 : 0);
  pqmesh::convert::AddFieldCount(fd, "NumberOfHoles", result.NumHoles);
  pqmesh::convert::AddFieldCount(fd, "NumberOfTrimmedEnds", result.NumTrimmedEnds);
  pqmesh::convert::AddFieldCount(fd, "NumberOfUmbilicsJoined", result.NumUmbilicsJoined);
  pqmesh::convert::AddFieldCount(fd, "NumberOfUmbilicsDropped", result.NumUmbilicsDropped);
  pqmesh::convert::AddFieldCount(fd, "NumberOfPolygonsSplit", result.NumPolygonsSplit);
  pqmesh::convert::AddFieldCount(fd, "NumberOfTJunctionsJoined", result.NumTJunctionsJoined);
  pqmesh::convert::AddFieldCount(fd, "NumberOfBoundaryEndsSnapped", result.NumBoundaryEndsSnapped);
  pqmesh::convert::AddFieldString(fd, "Domain", inPlane ? "conformal" : "surface");
  if (!fallback.empty())
  {
    vtkWarningMacro(<< "Domain CONFORMAL: " << fallback << "; the mesh is built on the surface");
  }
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
