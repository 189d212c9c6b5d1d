#include "vtkPQMeshValidator.h"

#include "vtkPQArrayNames.h"
#include "vtkPQErrorCode.h"
#include "vtkPQFilterSupport.h"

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

namespace
{

/// Whether `input` has more points or face indices than pqmesh handles (checked before anything
/// reads a point through a cell).
bool TooLarge(vtkPolyData* input)
{
  return static_cast<std::size_t>(input->GetNumberOfPoints()) > pqmesh::kMaxElements ||
         static_cast<std::size_t>(input->GetPolys()->GetNumberOfConnectivityIds() +
                                  input->GetStrips()->GetNumberOfConnectivityIds()) >
           pqmesh::kMaxElements;
}

/// The cells' checks (CheckPolygons; the coordinates too when the cells need triangulating:
/// triangulating through NaN points is meaningless).
pqmesh::PolygonCheck CheckCells(
  vtkPolyData* input, const pqmesh::Points& coordinates, const pqmesh::CompressedRows& polygons)
{
  using pqmesh::convert::ToRows;
  pqmesh::PolygonCheck check = pqmesh::CheckPolygons(coordinates.cols(), polygons,
    { ToRows(input->GetStrips()), ToRows(input->GetLines()), ToRows(input->GetVerts()) });
  const bool triangles = check.NumLargePolygons == 0 && input->GetNumberOfStrips() == 0 &&
                         input->GetNumberOfLines() == 0 && input->GetNumberOfVerts() == 0;
  if (check.Issue.Count == 0 && !triangles)
  {
    check.Issue = pqmesh::CheckCoordinates(coordinates);
  }
  return check;
}

/// The validated surface: the mesh's points and faces, the input's arrays, normals weighted as
/// asked, the figures (of the input's polygons when it had no strips), and the mesh shared with
/// the stages that read the output.
void StoreSurface(const std::shared_ptr<const pqmesh::TriangleMesh>& mesh, vtkPolyData* surface,
  vtkPolyData* input, int weighting, const pqmesh::CompressedRows* polygons, vtkPolyData* output)
{
  output->SetPoints(pqmesh::convert::ToVTKPoints(mesh->GetPoints()));
  output->SetPolys(pqmesh::convert::ToVTKCells(mesh->GetFaces()));
  output->GetPointData()->PassData(surface->GetPointData());
  output->GetCellData()->PassData(surface->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());
  output->GetPointData()->SetNormals(pqmesh::convert::ToVTKArray(
    pqmesh::ComputeVertexNormals(*mesh, static_cast<pqmesh::NormalWeighting>(weighting)),
    names::Normals));
  StoreFigures(pqmesh::MeasureSurface(*mesh, polygons), output->GetFieldData());
  pqmesh::convert::ShareTriangleMesh(output, mesh);
}

/// The TriangleMesh of the triangulated `surface` with `options`, its issues and then
/// `layerWarnings` added to `found` (the warnings also reported on `validator`); null with
/// `defect` set for a mesh pqmesh cannot use.
std::shared_ptr<const pqmesh::TriangleMesh> BuildMesh(vtkPQMeshValidator* validator,
  const pqmesh::Points& coordinates, vtkPolyData* surface, const pqmesh::MeshOptions& options,
  const vtkPQMeshValidator::Issues& layerWarnings, vtkPQMeshValidator::Issues& found,
  std::string& defect)
{
  pqmesh::ValidationReport report;
  std::shared_ptr<const pqmesh::TriangleMesh> mesh;
  try
  {
    mesh = std::make_shared<const pqmesh::TriangleMesh>(
      coordinates, pqmesh::convert::ToFaces(surface->GetPolys()), options, &report);
  }
  catch (const pqmesh::MeshDefectError& error)
  {
    defect = error.what();
  }
  for (const pqmesh::MeshIssue& issue : report.Issues)
  {
    found.Add(issue);
    if (mesh)
    {
      vtkWarningWithObjectMacro(
        validator, << pqmesh::ToString(issue.Defect) << ": " << issue.Message);
    }
  }
  found.Append(layerWarnings);
  found.Repairs = report.Repairs;
  return mesh;
}

} // namespace

int vtkPQMeshValidator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  *this->Found = Issues{};
  this->SetErrorCode(vtkErrorCode::NoError);
  this->UpdateProgress(0.0);
  if (TooLarge(input))
  {
    PQMESH_FAIL(vtkPQErrorCode::BadInputError, "the mesh is too large for pqmesh (at most " +
                                                 std::to_string(pqmesh::kMaxElements) +
                                                 " points and face indices)");
  }
  const pqmesh::Points coordinates = pqmesh::convert::ToPoints(input->GetPoints());
  const pqmesh::CompressedRows polygons = pqmesh::convert::ToRows(input->GetPolys());
  pqmesh::PolygonCheck check = CheckCells(input, coordinates, polygons);
  std::vector<LayerWarning> warnings;
  const vtkSmartPointer<vtkPolyData> surface =
    check.Issue.Count > 0 ? nullptr : Triangulate(input, check, warnings, check.Issue);
  if (!surface)
  {
    this->Found->Add(check.Issue);
    PQMESH_FAIL(vtkPQErrorCode::BadInputError,
      std::string(pqmesh::ToString(check.Issue.Defect)) + ": " + check.Issue.Message);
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
    PQMESH_FAIL(vtkPQErrorCode::CancelledError, "");
  }
  pqmesh::MeshOptions options;
  options.RepairOrientation = this->RepairOrientation;
  options.OrientClosedOutward = this->OrientClosedOutward;
  std::string defect;
  const std::shared_ptr<const pqmesh::TriangleMesh> mesh =
    BuildMesh(this, coordinates, surface, options, layerWarnings, *this->Found, defect);
  if (!mesh)
  {
    PQMESH_FAIL(vtkPQErrorCode::BadInputError, defect);
  }
  this->UpdateProgress(0.6);
  const bool polygonEdges = check.NumLargePolygons > 0 && input->GetNumberOfStrips() == 0;
  StoreSurface(
    mesh, surface, input, this->NormalWeighting, polygonEdges ? &polygons : nullptr, output);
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
