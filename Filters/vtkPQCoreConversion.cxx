#include "vtkPQCoreConversion.h"

#include "Mesh/TriangleGeometry.h"
#include "vtkPQMeshValidator.h"
#include "vtkPQMessageCollector.h"

#include <vtkAlgorithm.h>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace pqmesh
{
namespace convert
{

Points ToPoints(vtkPoints* points)
{
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  Points out(3, n);
  if (n == 0)
  {
    return out;
  }
  if (auto* doubles = vtkDoubleArray::FastDownCast(points->GetData()))
  {
    std::copy(doubles->GetPointer(0), doubles->GetPointer(0) + 3 * n, out.data());
    return out;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->GetPoint(i, out.col(i).data());
  }
  return out;
}

vtkSmartPointer<vtkPoints> ToVTKPoints(const Points& points)
{
  auto out = vtkSmartPointer<vtkPoints>::New();
  out->SetDataTypeToDouble();
  out->SetNumberOfPoints(points.cols());
  auto* data = vtkDoubleArray::FastDownCast(out->GetData());
  std::copy(points.data(), points.data() + points.size(), data->GetPointer(0));
  return out;
}

CompressedRows ToRows(vtkCellArray* cells)
{
  CompressedRows rows;
  if (!cells)
  {
    return rows;
  }
  rows.Offsets.reserve(cells->GetNumberOfCells() + 1);
  rows.Values.reserve(cells->GetNumberOfConnectivityIds());
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(size, ids);
    for (vtkIdType k = 0; k < size; ++k)
    {
      // Ids beyond the Index range become -1 so that the range check reports them.
      const vtkIdType id = ids[k];
      rows.Values.push_back(
        id < 0 || id > std::numeric_limits<Index>::max() ? kInvalidIndex : static_cast<Index>(id));
    }
    rows.Offsets.push_back(static_cast<Index>(rows.Values.size()));
  }
  return rows;
}

std::vector<Face> ToFaces(vtkCellArray* cells)
{
  std::vector<Face> faces;
  if (!cells)
  {
    return faces;
  }
  faces.reserve(cells->GetNumberOfCells());
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(size, ids);
    if (size != 3)
    {
      throw InputError("polygon " + std::to_string(faces.size()) + " has " + std::to_string(size) +
                       " points, not 3: triangulate the surface first (vtkPQMeshValidator)");
    }
    faces.push_back(
      { static_cast<Index>(ids[0]), static_cast<Index>(ids[1]), static_cast<Index>(ids[2]) });
  }
  return faces;
}

vtkSmartPointer<vtkCellArray> ToVTKCells(const std::vector<Face>& faces)
{
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(faces.size()) + 1);
  connectivity->SetNumberOfValues(3 * static_cast<vtkIdType>(faces.size()));
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* id = connectivity->GetPointer(0);
  for (std::size_t f = 0; f <= faces.size(); ++f)
  {
    offset[f] = 3 * static_cast<vtkIdType>(f);
  }
  for (const Face& face : faces)
  {
    *id++ = face[0];
    *id++ = face[1];
    *id++ = face[2];
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

vtkSmartPointer<vtkCellArray> ToVTKCells(const CompressedRows& polygons)
{
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(polygons.Offsets.size()));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(polygons.Values.size()));
  std::copy(polygons.Offsets.begin(), polygons.Offsets.end(), offsets->GetPointer(0));
  std::copy(polygons.Values.begin(), polygons.Values.end(), connectivity->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

vtkSmartPointer<vtkDataArray> ToVTKArray(const Eigen::MatrixXd& values, const char* name)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(values.rows()));
  array->SetNumberOfTuples(values.cols());
  // Eigen is column-major: each column is one tuple, contiguous.
  std::copy(values.data(), values.data() + values.size(), array->GetPointer(0));
  return array;
}

Eigen::MatrixXd ToMatrix(vtkDataArray* array)
{
  Eigen::MatrixXd values(array->GetNumberOfComponents(), array->GetNumberOfTuples());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      values(c, i) = array->GetComponent(i, c);
    }
  }
  return values;
}

ProgressCallback ToProgressCallback(vtkAlgorithm* filter, double offset, double scale)
{
  const std::thread::id caller = std::this_thread::get_id();
  return [filter, caller, offset, scale](double fraction)
  {
    if (std::this_thread::get_id() == caller)
    {
      filter->UpdateProgress(offset + scale * fraction);
    }
    return !filter->GetAbortExecute();
  };
}

vtkSmartPointer<vtkDataArray> ToVTKIntArray(
  const std::vector<std::uint8_t>& values, const char* name)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  return array;
}

TriangleMesh ToTriangleMesh(vtkPolyData* surface, const MeshOptions& options)
{
  return TriangleMesh(ToPoints(surface->GetPoints()), ToFaces(surface->GetPolys()), options);
}

vtkDataArray* FindPointArray(vtkPolyData* data, const char* name, int components)
{
  vtkDataArray* array = data->GetPointData()->GetArray(name);
  return array && array->GetNumberOfComponents() == components &&
             array->GetNumberOfTuples() == data->GetNumberOfPoints()
           ? array
           : nullptr;
}

bool ToCurvatureField(vtkPolyData* surface, CurvatureField& field)
{
  const auto find = [surface](const char* name, int components)
  { return FindPointArray(surface, name, components); };
  vtkDataArray* normals = find("Normals", 3);
  vtkDataArray* curvatures = find("PrincipalCurvatures", 2);
  vtkDataArray* directions1 = find("PrincipalDirection1", 3);
  vtkDataArray* directions2 = find("PrincipalDirection2", 3);
  if (!normals || !curvatures || !directions1 || !directions2)
  {
    return false;
  }
  const Index n = static_cast<Index>(surface->GetNumberOfPoints());
  field = CurvatureField(n);
  field.Normals = ToMatrix(normals);
  field.Curvatures = ToMatrix(curvatures);
  field.Directions1 = ToMatrix(directions1);
  field.Directions2 = ToMatrix(directions2);
  vtkDataArray* valid = find("CurvatureValid", 1);
  for (Index v = 0; v < n; ++v)
  {
    const bool finite = field.Normals.col(v).allFinite() && field.Curvatures.col(v).allFinite() &&
                        field.Directions1.col(v).allFinite() &&
                        field.Directions2.col(v).allFinite();
    field.Valid[v] = finite && (!valid || valid->GetComponent(v, 0) != 0) ? 1 : 0;
    if (!finite)
    {
      field.SetInvalid(v, Eigen::Vector3d::UnitZ());
    }
  }
  return true;
}

bool ToRelativeField(
  vtkPolyData* surface, const CurvatureField& classical, CurvatureField& relative, double& unit)
{
  vtkDataArray* curvatures = FindPointArray(surface, "RelativeCurvatures", 2);
  vtkDataArray* d1 = FindPointArray(surface, "RelativeDirection1", 3);
  vtkDataArray* d2 = FindPointArray(surface, "RelativeDirection2", 3);
  if (!curvatures || !d1 || !d2)
  {
    return false;
  }
  relative = classical;
  relative.Curvatures = ToMatrix(curvatures);
  relative.Directions1 = ToMatrix(d1);
  relative.Directions2 = ToMatrix(d2);
  vtkDataArray* valid = FindPointArray(surface, "RelativeValid", 1);
  for (Index v = 0; v < relative.NumVertices(); ++v)
  {
    const bool finite =
      relative.Curvatures.col(v).allFinite() && relative.Directions1.col(v).allFinite() &&
      relative.Directions2.col(v).allFinite() &&
      std::abs(relative.Directions1.col(v).cross(relative.Directions2.col(v)).norm()) > 1e-9;
    relative.Valid[v] = classical.Valid[v] && finite && (!valid || valid->GetComponent(v, 0) != 0);
  }
  // Relative curvature is S's curvature times R's radius: R's typical radius is its unit.
  unit = 1;
  if (vtkDataArray* gauss = FindPointArray(surface, "RelativeGaussImage", 3))
  {
    std::vector<double> radii;
    for (vtkIdType v = 0; v < gauss->GetNumberOfTuples(); ++v)
    {
      double y[3];
      gauss->GetTuple(v, y);
      const double r = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
      if (relative.Valid[v] && std::isfinite(r) && r > 0)
      {
        radii.push_back(r);
      }
    }
    if (!radii.empty())
    {
      std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
      unit = radii[radii.size() / 2];
    }
  }
  return true;
}

bool ToStageFields(vtkPolyData* surface, int mode, StageFields& fields, std::string& message)
{
  if (!ToCurvatureField(surface, fields.Classical))
  {
    message = "the input has no curvature tensor (point arrays Normals, PrincipalCurvatures, "
              "PrincipalDirection1, PrincipalDirection2): run vtkPQCurvatureTensor first";
    return false;
  }
  fields.IsRelative =
    mode == 2 || (mode == 0 && FindPointArray(surface, "RelativeCurvatures", 2) != nullptr);
  if (fields.IsRelative &&
      !ToRelativeField(surface, fields.Classical, fields.Relative, fields.Unit))
  {
    message = "the input has no relative curvature tensor (point arrays RelativeCurvatures, "
              "RelativeDirection1, RelativeDirection2): run vtkPQRelativeCurvature first";
    return false;
  }
  return true;
}

void ToUmbilicPoints(const std::vector<Umbilic>& umbilics, vtkPolyData* output)
{
  const vtkIdType n = static_cast<vtkIdType>(umbilics.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  auto type = NewIntArray("UmbilicType", n);
  auto index = NewDoubleArray("UmbilicIndex", 1, n);
  auto face = NewIntArray("FaceId", n);
  auto count = NewIntArray("Separatrices", n);
  auto directions = NewDoubleArray("SeparatrixDirections", 9, n);
  auto barycentric = NewDoubleArray("Barycentric", 3, n);
  auto manual = NewIntArray("Manual", n);
  auto delta = NewDoubleArray("RelativeDelta", 1, n);
  auto residual = NewDoubleArray("Residual", 1, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const Umbilic& u = umbilics[static_cast<std::size_t>(i)];
    points->SetPoint(i, u.Position.data());
    vertices->InsertNextCell(1, &i);
    type->SetValue(i, u.Type);
    index->SetValue(i, u.IndexValue);
    face->SetValue(i, static_cast<int>(u.Face));
    count->SetValue(i, u.NumSeparatrices);
    double d[9] = {};
    for (int s = 0; s < u.NumSeparatrices; ++s)
    {
      std::copy(u.Separatrices[s].data(), u.Separatrices[s].data() + 3, d + 3 * s);
    }
    directions->SetTypedTuple(i, d);
    barycentric->SetTypedTuple(i, u.Barycentric.data());
    manual->SetValue(i, u.Manual ? 1 : 0);
    delta->SetValue(i, u.RelativeDelta);
    residual->SetValue(i, u.Residual);
  }
  output->SetPoints(points);
  output->SetVerts(vertices);
  vtkPointData* out = output->GetPointData();
  for (vtkDataArray* array : std::initializer_list<vtkDataArray*>{
         type, index, face, count, directions, barycentric, manual, delta, residual })
  {
    out->AddArray(array);
  }
}

vtkSmartPointer<vtkIntArray> NewIntArray(const char* name, vtkIdType values)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(values);
  return array;
}

vtkSmartPointer<vtkDoubleArray> NewDoubleArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

void AddFieldValue(vtkFieldData* data, const char* name, double value)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  data->AddArray(array);
}

void AddFieldString(vtkFieldData* data, const char* name, const std::string& value)
{
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  data->AddArray(array);
}

std::string FieldString(vtkFieldData* data, const char* name)
{
  vtkAbstractArray* array = data ? data->GetAbstractArray(name) : nullptr;
  return array && array->GetNumberOfValues() > 0 ? array->GetVariantValue(0).ToString()
                                                 : std::string();
}

void AddFieldCount(vtkFieldData* data, const char* name, long long value)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->InsertNextValue(static_cast<int>(value));
  data->AddArray(array);
}

std::vector<Umbilic> ToUmbilics(vtkPointSet* points, const TriangleMesh& mesh, std::string& message)
{
  std::vector<Umbilic> umbilics;
  if (!points || points->GetNumberOfPoints() == 0)
  {
    return umbilics;
  }
  vtkPointData* pd = points->GetPointData();
  vtkDataArray* face = pd->GetArray("FaceId");
  vtkDataArray* count = pd->GetArray("Separatrices");
  vtkDataArray* directions = pd->GetArray("SeparatrixDirections");
  vtkDataArray* type = pd->GetArray("UmbilicType");
  const vtkIdType n = points->GetNumberOfPoints();
  if (!face || face->GetNumberOfTuples() != n || !count || count->GetNumberOfTuples() != n ||
      !directions || directions->GetNumberOfComponents() != 9 ||
      directions->GetNumberOfTuples() != n || (type && type->GetNumberOfTuples() != n))
  {
    message = "the umbilics (input 2) need point arrays FaceId, Separatrices and "
              "SeparatrixDirections (9 components), one tuple per point (UmbilicType too if "
              "present): use vtkPQUmbilicDetector's output 0";
    return umbilics;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    Umbilic u;
    double p[3];
    points->GetPoint(i, p);
    u.Position = Eigen::Vector3d(p[0], p[1], p[2]);
    const double f = face->GetComponent(i, 0);
    if (!(f >= 0 && f < mesh.NumFaces()) || !u.Position.allFinite())
    {
      message = "umbilic " + std::to_string(i) + " (input 2) has FaceId " + std::to_string(f) +
                " or a position that does not fit the surface's " +
                std::to_string(mesh.NumFaces()) + " faces";
      return {};
    }
    u.Face = static_cast<Index>(f);
    const Face& corners = mesh.GetFace(u.Face);
    u.Barycentric = ClosestPointBarycentric(
      u.Position, mesh.Point(corners[0]), mesh.Point(corners[1]), mesh.Point(corners[2]));
    u.Position = u.Barycentric[0] * mesh.Point(corners[0]) +
                 u.Barycentric[1] * mesh.Point(corners[1]) +
                 u.Barycentric[2] * mesh.Point(corners[2]);
    const double separatrices = count->GetComponent(i, 0);
    u.NumSeparatrices =
      std::isfinite(separatrices) ? static_cast<int>(std::clamp(separatrices, 0.0, 3.0)) : 0;
    for (int s = 0; s < u.NumSeparatrices; ++s)
    {
      u.Separatrices[s] = Eigen::Vector3d(directions->GetComponent(i, 3 * s),
        directions->GetComponent(i, 3 * s + 1), directions->GetComponent(i, 3 * s + 2));
      if (!u.Separatrices[s].allFinite())
      {
        u.NumSeparatrices = 0;
      }
    }
    if (type)
    {
      const double kind = type->GetComponent(i, 0);
      u.Type = kind == 1 ? kWedge : kind == 2 ? kTrisector : kNotGeneric;
    }
    umbilics.push_back(u);
  }
  return umbilics;
}

void AddPolygonQualityArrays(vtkPolyData* mesh, const PolygonMeshQuality& quality)
{
  const vtkIdType faces = static_cast<vtkIdType>(quality.Planarity.size());
  auto planarity = NewDoubleArray("Planarity", 1, faces);
  auto defect = NewDoubleArray("AngleDefect", 1, faces);
  for (vtkIdType f = 0; f < faces; ++f)
  {
    planarity->SetValue(f, quality.Planarity[static_cast<std::size_t>(f)]);
    defect->SetValue(f, quality.AngleDefect[static_cast<std::size_t>(f)]);
  }
  mesh->GetCellData()->AddArray(planarity);
  mesh->GetCellData()->AddArray(defect);
}

vtkSmartPointer<vtkPolyData> ValidateSurface(
  vtkAlgorithm* filter, vtkPolyData* input, unsigned long& errorCode)
{
  errorCode = vtkErrorCode::NoError;
  // The same checks as vtkPQMeshValidator, by running one: its errors become the filter's.
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(input);
  auto validator = vtkSmartPointer<vtkPQMeshValidator>::New();
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  messages->Watch(validator);
  validator->SetInputData(copy);
  validator->Update();
  for (int i = 0; i < messages->GetNumberOfWarnings(); ++i)
  {
    vtkWarningWithObjectMacro(filter, << messages->GetWarning(i));
  }
  if (validator->GetErrorCode() != vtkErrorCode::NoError || messages->GetNumberOfErrors() > 0)
  {
    vtkErrorWithObjectMacro(filter, << messages->GetErrorText());
    errorCode = validator->GetErrorCode() != vtkErrorCode::NoError
                  ? validator->GetErrorCode()
                  : static_cast<unsigned long>(vtkPQErrorCode::BadInputError);
    return nullptr;
  }
  return validator->GetOutput();
}

} // namespace convert
} // namespace pqmesh
