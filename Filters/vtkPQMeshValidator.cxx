#include "vtkPQMeshValidator.h"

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

// The first elements of an issue, listed as the core lists them.
struct ElementList
{
  pqmesh::MeshIssue Issue;
  void Add(pqmesh::Index id)
  {
    if (Issue.Elements.size() < pqmesh::MeshIssue::kMaxListedElements)
    {
      Issue.Elements.push_back(id);
    }
    ++Issue.Count;
  }
  std::string List() const
  {
    std::string text = Issue.Count > 1 ? "faces" : "face";
    for (std::size_t i = 0; i < Issue.Elements.size(); ++i)
    {
      text += (i ? ", " : " ") + std::to_string(Issue.Elements[i]);
    }
    return text + (Issue.Count > Issue.Elements.size() ? ", ..." : "");
  }
};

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
  const vtkIdType numPoints = coordinates.cols();
  vtkIdType bigPolygons = 0;
  vtkIdType expectedTriangles = 0;
  ElementList degenerate;
  degenerate.Issue.Defect = pqmesh::MeshDefect::DegenerateFace;
  const pqmesh::CompressedRows polygons = pqmesh::convert::ToRows(input->GetPolys());
  {
    pqmesh::MeshIssue range = pqmesh::CheckIndexRange(numPoints, polygons);
    for (vtkCellArray* other : { input->GetStrips(), input->GetLines(), input->GetVerts() })
    {
      if (range.Count == 0)
      {
        range = pqmesh::CheckIndexRange(numPoints, pqmesh::convert::ToRows(other));
      }
    }
    if (range.Count > 0)
    {
      return reject(range);
    }
    std::vector<pqmesh::Index> sorted;
    for (std::size_t p = 0; p < polygons.NumRows(); ++p)
    {
      const pqmesh::Span<pqmesh::Index> polygon = polygons.Row(static_cast<pqmesh::Index>(p));
      expectedTriangles += polygon.size() >= 3 ? static_cast<vtkIdType>(polygon.size()) - 2 : 0;
      if (polygon.size() == 3)
      {
        continue; // a triangle that repeats a vertex is the core's to report
      }
      // Fewer than three points, or more than three with one repeated (VTK cannot triangulate
      // those and would drop them).
      bigPolygons += polygon.size() > 3 ? 1 : 0;
      sorted.assign(polygon.begin(), polygon.end());
      std::sort(sorted.begin(), sorted.end());
      if (polygon.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      {
        degenerate.Add(static_cast<pqmesh::Index>(p));
      }
    }
  }
  if (degenerate.Issue.Count > 0)
  {
    degenerate.Issue.Message =
      Count(static_cast<vtkIdType>(degenerate.Issue.Count), "polygon has", "polygons have") +
      " fewer than three distinct points: " + degenerate.List();
    return reject(degenerate.Issue);
  }
  const vtkIdType strips = input->GetNumberOfStrips();
  const vtkIdType lines = input->GetNumberOfLines();
  const vtkIdType verts = input->GetNumberOfVerts();

  // Triangulate polygons and strips, drop lines and vertices. vtkTriangleFilter handles cell
  // data too; it is skipped when the input is already triangles only.
  vtkSmartPointer<vtkPolyData> surface = input;
  Issues layerWarnings; // reported after the core's issues: errors first
  if (bigPolygons > 0 || strips > 0 || lines > 0 || verts > 0)
  {
    const pqmesh::MeshIssue coordinatesIssue = pqmesh::CheckCoordinates(coordinates);
    if (coordinatesIssue.Count > 0)
    {
      return reject(coordinatesIssue); // triangulating through NaN points is meaningless
    }
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(input);
    auto triangulate = vtkSmartPointer<vtkTriangleFilter>::New();
    triangulate->SetInputData(copy);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    surface = triangulate->GetOutput();
    for (const pqmesh::Index size : StripSizes(input))
    {
      expectedTriangles += size - 2;
    }
    // vtkTriangleFilter drops polygons it cannot triangulate (self-intersecting ones): a mesh
    // with a hole where a face was is not the input.
    if (surface->GetNumberOfPolys() != expectedTriangles)
    {
      pqmesh::MeshIssue issue;
      issue.Defect = pqmesh::MeshDefect::DegenerateFace;
      issue.Count = 1;
      issue.Message = "polygons could not be triangulated (self-intersecting or degenerate): " +
                      std::to_string(expectedTriangles - surface->GetNumberOfPolys()) + " of " +
                      std::to_string(expectedTriangles) + " triangles missing";
      return reject(issue);
    }
    if (bigPolygons > 0)
    {
      layerWarnings.Warn("polygons-triangulated", bigPolygons,
        Count(bigPolygons, "polygon", "polygons") + " with more than three points triangulated");
    }
    if (strips > 0)
    {
      layerWarnings.Warn("strips-triangulated", strips,
        Count(strips, "triangle strip", "triangle strips") + " triangulated");
    }
    if (lines > 0)
    {
      layerWarnings.Warn("lines-ignored", lines, Count(lines, "line", "lines") + " ignored");
    }
    if (verts > 0)
    {
      layerWarnings.Warn(
        "vertices-ignored", verts, Count(verts, "vertex cell", "vertex cells") + " ignored");
    }
    for (const auto& entry : layerWarnings.Entries)
    {
      vtkWarningMacro(<< entry.Name << ": " << entry.Message);
    }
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
  std::unique_ptr<pqmesh::TriangleMesh> mesh;
  try
  {
    mesh = std::make_unique<pqmesh::TriangleMesh>(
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

  const pqmesh::Points normals = pqmesh::ComputeVertexNormals(
    *mesh, this->NormalWeighting == AREA_WEIGHTED ? pqmesh::NormalWeighting::Area
                                                  : pqmesh::NormalWeighting::Angle);
  output->GetPointData()->SetNormals(pqmesh::convert::ToVTKArray(normals, "Normals"));

  vtkFieldData* fd = output->GetFieldData();
  int boundaryEdges = 0;
  for (const auto& loop : mesh->BoundaryLoops())
  {
    boundaryEdges += static_cast<int>(loop.size());
  }
  std::vector<int> genus, loops, chi;
  for (pqmesh::Index c = 0; c < mesh->NumComponents(); ++c)
  {
    genus.push_back(mesh->Component(c).Genus());
    loops.push_back(mesh->Component(c).NumBoundaryLoops);
    chi.push_back(mesh->Component(c).EulerCharacteristic);
  }
  // Edges and their mean length are those of the input's polygons, not of the triangulation
  // made for validation (the same when the input is triangles).
  int numEdges = mesh->NumEdges();
  double meanEdge = mesh->MeanEdgeLength();
  if (bigPolygons > 0 && strips == 0)
  {
    const auto edges = pqmesh::UniqueEdges(polygons);
    numEdges = static_cast<int>(edges.size());
    meanEdge = pqmesh::MeanEdgeLength(mesh->GetPoints(), edges);
  }
  AddIntArray(fd, "NumberOfEdges", { numEdges });
  AddIntArray(fd, "NumberOfComponents", { mesh->NumComponents() });
  AddIntArray(fd, "NumberOfBoundaryLoops", { static_cast<int>(mesh->BoundaryLoops().size()) });
  AddIntArray(fd, "NumberOfBoundaryEdges", { boundaryEdges });
  AddIntArray(fd, "EulerCharacteristic", { mesh->EulerCharacteristic() });
  AddIntArray(fd, "ComponentGenus", genus);
  AddIntArray(fd, "ComponentBoundaryLoops", loops);
  AddIntArray(fd, "ComponentEulerCharacteristic", chi);
  auto meanEdgeArray = vtkSmartPointer<vtkDoubleArray>::New();
  meanEdgeArray->SetName("MeanEdgeLength");
  meanEdgeArray->InsertNextValue(meanEdge);
  fd->AddArray(meanEdgeArray);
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
