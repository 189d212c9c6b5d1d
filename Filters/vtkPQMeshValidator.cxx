#include "vtkPQMeshValidator.h"

#include "vtkPQArrayNames.h"
#include "vtkPQCoreConversion.h"
#include "vtkPQErrorCode.h"

#include "Mesh/TriangleMesh.h"
#include "Mesh/VertexNormals.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <sstream>
#include <vector>

namespace names = pqmesh::names;

vtkStandardNewMacro(vtkPQMeshValidator);

struct vtkPQMeshValidator::Issues
{
  struct Entry
  {
    std::string Name;
    bool IsError = false;
    vtkIdType Count = 0;
    std::string Message;
  };
  std::vector<Entry> Entries;
  std::vector<std::string> Repairs;

  void Add(const pqmesh::MeshIssue& issue)
  {
    Entries.push_back({ pqmesh::ToString(issue.Defect), issue.Level == pqmesh::Severity::Error,
      static_cast<vtkIdType>(issue.Count), issue.Message });
  }
  void Warn(const char* name, vtkIdType count, const std::string& message)
  {
    Entries.push_back({ name, false, count, message });
  }
  void Append(const Issues& other)
  {
    Entries.insert(Entries.end(), other.Entries.begin(), other.Entries.end());
  }
};

namespace
{

void AddIntArray(vtkFieldData* fd, const char* name, const std::vector<int>& values)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  fd->AddArray(array);
}

std::string Count(vtkIdType n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The number of points of each triangle strip.
std::vector<pqmesh::Index> StripSizes(vtkPolyData* input)
{
  std::vector<pqmesh::Index> sizes;
  vtkCellArray* strips = input->GetStrips();
  for (vtkIdType c = 0; c < strips->GetNumberOfCells(); ++c)
  {
    sizes.push_back(static_cast<pqmesh::Index>(strips->GetCellSize(c)));
  }
  return sizes;
}

} // namespace

vtkPQMeshValidator::vtkPQMeshValidator()
  : Found(new Issues)
{
}

vtkPQMeshValidator::~vtkPQMeshValidator() = default;

namespace
{

/// `input` with its polygons of more than three points and its strips triangulated, its lines
/// and vertices dropped (vtkTriangleFilter, which handles cell data too; `input` itself when it
/// is triangles only), and what was done as warnings. Null with `issue` set when a polygon could
/// not be triangulated.
struct LayerWarning
{
  const char* Name;
  vtkIdType Count;
  std::string Message;
};

vtkSmartPointer<vtkPolyData> Triangulate(vtkPolyData* input, const pqmesh::PolygonCheck& check,
  std::vector<LayerWarning>& warnings, pqmesh::MeshIssue& issue)
{
  const vtkIdType big = static_cast<vtkIdType>(check.NumLargePolygons);
  const vtkIdType strips = input->GetNumberOfStrips();
  const vtkIdType lines = input->GetNumberOfLines();
  const vtkIdType verts = input->GetNumberOfVerts();
  if (big == 0 && strips == 0 && lines == 0 && verts == 0)
  {
    return input;
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(input);
  auto triangulate = vtkSmartPointer<vtkTriangleFilter>::New();
  triangulate->SetInputData(copy);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkSmartPointer<vtkPolyData> surface = triangulate->GetOutput();
  vtkIdType expected = static_cast<vtkIdType>(check.NumTriangles);
  for (const pqmesh::Index size : StripSizes(input))
  {
    expected += size - 2;
  }
  // vtkTriangleFilter drops polygons it cannot triangulate (self-intersecting ones): a mesh
  // with a hole where a face was is not the input.
  if (surface->GetNumberOfPolys() != expected)
  {
    issue.Defect = pqmesh::MeshDefect::DegenerateFace;
    issue.Count = 1;
    issue.Message = "polygons could not be triangulated (self-intersecting or degenerate): " +
                    std::to_string(expected - surface->GetNumberOfPolys()) + " of " +
                    std::to_string(expected) + " triangles missing";
    return nullptr;
  }
  if (big > 0)
  {
    warnings.push_back(LayerWarning{ "polygons-triangulated", big,
      Count(big, "polygon", "polygons") + " with more than three points triangulated" });
  }
  if (strips > 0)
  {
    warnings.push_back(LayerWarning{ "strips-triangulated", strips,
      Count(strips, "triangle strip", "triangle strips") + " triangulated" });
  }
  if (lines > 0)
  {
    warnings.push_back(
      LayerWarning{ "lines-ignored", lines, Count(lines, "line", "lines") + " ignored" });
  }
  if (verts > 0)
  {
    warnings.push_back(LayerWarning{
      "vertices-ignored", verts, Count(verts, "vertex cell", "vertex cells") + " ignored" });
  }
  return surface;
}

/// The surface's counts and figures as field data (the edges the input's polygons', not the
/// triangulation's, when the input had no strips).
void StoreFigures(const pqmesh::SurfaceFigures& f, vtkFieldData* fd)
{
  AddIntArray(fd, names::NumberOfEdges, { f.NumEdges });
  AddIntArray(fd, names::NumberOfComponents, { f.NumComponents });
  AddIntArray(fd, names::NumberOfBoundaryLoops, { f.NumBoundaryLoops });
  AddIntArray(fd, names::NumberOfBoundaryEdges, { f.NumBoundaryEdges });
  AddIntArray(fd, names::EulerCharacteristic, { f.EulerCharacteristic });
  AddIntArray(fd, names::ComponentGenus, f.Genus);
  AddIntArray(fd, names::ComponentBoundaryLoops, f.BoundaryLoops);
  AddIntArray(fd, names::ComponentEulerCharacteristic, f.ComponentEulerCharacteristic);
  pqmesh::convert::AddFieldValue(fd, names::MeanEdgeLength, f.MeanEdgeLength);
}

} // namespace

int vtkPQMeshValidator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  *this->Found = Issues{};
  this->SetErrorCode(vtkErrorCode::NoError);
  auto reject = [this](const pqmesh::MeshIssue& issue)
  {
    this->Found->Add(issue);
    vtkErrorMacro(<< pqmesh::ToString(issue.Defect) << ": " << issue.Message);
    this->SetErrorCode(vtkPQErrorCode::BadInputError);
    return 0;
  };
  this->UpdateProgress(0.0);
  // Nothing may read a point through a cell before the ids are known to be valid.
  if (static_cast<std::size_t>(input->GetNumberOfPoints()) > pqmesh::kMaxElements ||
      static_cast<std::size_t>(input->GetPolys()->GetNumberOfConnectivityIds() +
                               input->GetStrips()->GetNumberOfConnectivityIds()) >
        pqmesh::kMaxElements)
  {
    vtkErrorMacro(<< "the mesh is too large for pqmesh (at most " << pqmesh::kMaxElements
                  << " points and face indices)");
    this->SetErrorCode(vtkPQErrorCode::BadInputError);
    return 0;
  }
  const pqmesh::Points coordinates = pqmesh::convert::ToPoints(input->GetPoints());
  const pqmesh::CompressedRows polygons = pqmesh::convert::ToRows(input->GetPolys());
  pqmesh::PolygonCheck check = pqmesh::CheckPolygons(coordinates.cols(), polygons,
    { pqmesh::convert::ToRows(input->GetStrips()), pqmesh::convert::ToRows(input->GetLines()),
      pqmesh::convert::ToRows(input->GetVerts()) });
  const bool triangles = check.NumLargePolygons == 0 && input->GetNumberOfStrips() == 0 &&
                         input->GetNumberOfLines() == 0 && input->GetNumberOfVerts() == 0;
  if (check.Issue.Count == 0 && !triangles)
  {
    check.Issue = pqmesh::CheckCoordinates(coordinates); // triangulating NaN points is meaningless
  }
  std::vector<LayerWarning> warnings;
  const vtkSmartPointer<vtkPolyData> surface =
    check.Issue.Count > 0 ? nullptr : Triangulate(input, check, warnings, check.Issue);
  if (!surface)
  {
    return reject(check.Issue);
  }
  Issues layerWarnings; // reported after the core's issues: errors first
  for (const LayerWarning& warning : warnings)
  {
    layerWarnings.Warn(warning.Name, warning.Count, warning.Message);
    vtkWarningMacro(<< warning.Name << ": " << warning.Message);
  }
  this->UpdateProgress(0.2);
  if (this->GetAbortExecute())
  {
    this->SetErrorCode(vtkPQErrorCode::CancelledError);
    return 0;
  }
  pqmesh::MeshOptions options;
  options.RepairOrientation = this->RepairOrientation;
  options.OrientClosedOutward = this->OrientClosedOutward;
  pqmesh::ValidationReport report;
  std::shared_ptr<const pqmesh::TriangleMesh> mesh;
  try
  {
    mesh = std::make_shared<const pqmesh::TriangleMesh>(
      coordinates, pqmesh::convert::ToFaces(surface->GetPolys()), options, &report);
  }
  catch (const pqmesh::MeshDefectError& error)
  {
    for (const pqmesh::MeshIssue& issue : report.Issues)
    {
      this->Found->Add(issue);
    }
    this->Found->Append(layerWarnings);
    vtkErrorMacro(<< error.what());
    this->SetErrorCode(vtkPQErrorCode::BadInputError);
    return 0;
  }
  for (const pqmesh::MeshIssue& issue : report.Issues)
  {
    this->Found->Add(issue);
    vtkWarningMacro(<< pqmesh::ToString(issue.Defect) << ": " << issue.Message);
  }
  this->Found->Append(layerWarnings);
  this->Found->Repairs = report.Repairs;
  this->UpdateProgress(0.6);
  output->SetPoints(pqmesh::convert::ToVTKPoints(mesh->GetPoints()));
  output->SetPolys(pqmesh::convert::ToVTKCells(mesh->GetFaces()));
  output->GetPointData()->PassData(surface->GetPointData());
  output->GetCellData()->PassData(surface->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());
  output->GetPointData()->SetNormals(
    pqmesh::convert::ToVTKArray(pqmesh::ComputeVertexNormals(*mesh,
                                  static_cast<pqmesh::NormalWeighting>(this->NormalWeighting)),
      pqmesh::names::Normals));
  const bool polygonEdges = check.NumLargePolygons > 0 && input->GetNumberOfStrips() == 0;
  StoreFigures(
    pqmesh::MeasureSurface(*mesh, polygonEdges ? &polygons : nullptr), output->GetFieldData());
  pqmesh::convert::ShareTriangleMesh(output, mesh);
  this->UpdateProgress(1.0);
  return 1;
}

int vtkPQMeshValidator::GetNumberOfIssues() const
{
  return static_cast<int>(this->Found->Entries.size());
}

std::string vtkPQMeshValidator::GetIssueName(int i) const
{
  return i >= 0 && i < this->GetNumberOfIssues() ? this->Found->Entries[i].Name : "";
}

bool vtkPQMeshValidator::GetIssueIsError(int i) const
{
  return i >= 0 && i < this->GetNumberOfIssues() && this->Found->Entries[i].IsError;
}

vtkIdType vtkPQMeshValidator::GetIssueCount(int i) const
{
  return i >= 0 && i < this->GetNumberOfIssues() ? this->Found->Entries[i].Count : 0;
}

std::string vtkPQMeshValidator::GetIssueMessage(int i) const
{
  return i >= 0 && i < this->GetNumberOfIssues() ? this->Found->Entries[i].Message : "";
}

int vtkPQMeshValidator::GetNumberOfRepairs() const
{
  return static_cast<int>(this->Found->Repairs.size());
}

std::string vtkPQMeshValidator::GetRepair(int i) const
{
  return i >= 0 && i < this->GetNumberOfRepairs() ? this->Found->Repairs[i] : "";
}

bool vtkPQMeshValidator::HasErrors() const
{
  for (const auto& entry : this->Found->Entries)
  {
    if (entry.IsError)
    {
      return true;
    }
  }
  return false;
}

void vtkPQMeshValidator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RepairOrientation: " << this->RepairOrientation << "\n";
  os << indent << "OrientClosedOutward: " << this->OrientClosedOutward << "\n";
  os << indent << "NormalWeighting: "
     << (this->NormalWeighting == AREA_WEIGHTED ? "AREA_WEIGHTED" : "ANGLE_WEIGHTED") << "\n";
  os << indent << "Issues: " << this->GetNumberOfIssues() << "\n";
}
