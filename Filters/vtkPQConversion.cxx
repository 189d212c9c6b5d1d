#include "vtkPQConversion.h"

#include "Support/Text.h"

#include "Mesh/TriangleGeometry.h"
#include "Relative/RelativeCurvature.h"
#include "vtkPQArrayNames.h"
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
#include <vtkWeakPointer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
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

namespace
{

/// SharedTriangleMesh's meshes: the points and polygons each was built from (weak: an entry
/// whose data is gone is dropped) and their modification times.
struct SharedMesh
{
  vtkWeakPointer<vtkPoints> PointsObject;
  vtkWeakPointer<vtkCellArray> PolysObject;
  vtkMTimeType PointsTime = 0;
  vtkMTimeType PolysTime = 0;
  std::shared_ptr<const TriangleMesh> Mesh;
};

constexpr std::size_t kSharedMeshes = 8;
std::mutex SharedMeshMutex;
std::vector<SharedMesh> SharedMeshes; // most recently used last

bool Matches(const SharedMesh& entry, vtkPolyData* surface)
{
  vtkPoints* points = surface->GetPoints();
  vtkCellArray* polys = surface->GetPolys();
  return entry.PointsObject == points && entry.PolysObject == polys && points && polys &&
         entry.PointsTime == points->GetMTime() && entry.PolysTime == polys->GetMTime();
}

void Remember(vtkPolyData* surface, std::shared_ptr<const TriangleMesh> mesh)
{
  SharedMeshes.erase(
    std::remove_if(SharedMeshes.begin(), SharedMeshes.end(),
      [surface](const SharedMesh& entry)
      { return !entry.PointsObject || !entry.PolysObject || Matches(entry, surface); }),
    SharedMeshes.end());
  if (SharedMeshes.size() >= kSharedMeshes)
  {
    SharedMeshes.erase(SharedMeshes.begin());
  }
  SharedMesh entry;
  entry.PointsObject = surface->GetPoints();
  entry.PolysObject = surface->GetPolys();
  entry.PointsTime = surface->GetPoints()->GetMTime();
  entry.PolysTime = surface->GetPolys()->GetMTime();
  entry.Mesh = std::move(mesh);
  SharedMeshes.push_back(std::move(entry));
}

} // namespace

std::shared_ptr<const TriangleMesh> SharedTriangleMesh(vtkPolyData* surface)
{
  if (surface->GetPoints() && surface->GetPolys())
  {
    std::lock_guard<std::mutex> lock(SharedMeshMutex);
    for (auto it = SharedMeshes.begin(); it != SharedMeshes.end(); ++it)
    {
      if (Matches(*it, surface))
      {
        std::shared_ptr<const TriangleMesh> mesh = it->Mesh;
        std::rotate(it, it + 1, SharedMeshes.end());
        return mesh;
      }
    }
  }
  // Built outside the lock: a large mesh takes a while, and other filters may run meanwhile.
  auto mesh = std::make_shared<const TriangleMesh>(ToTriangleMesh(surface));
  if (surface->GetPoints() && surface->GetPolys())
  {
    std::lock_guard<std::mutex> lock(SharedMeshMutex);
    Remember(surface, mesh);
  }
  return mesh;
}

void ShareTriangleMesh(vtkPolyData* surface, std::shared_ptr<const TriangleMesh> mesh)
{
  if (surface->GetPoints() && surface->GetPolys())
  {
    std::lock_guard<std::mutex> lock(SharedMeshMutex);
    Remember(surface, std::move(mesh));
  }
}

vtkDataArray* FindPointArray(vtkPolyData* data, const char* name, int components)
{
  vtkDataArray* array = data->GetPointData()->GetArray(name);
  return array && array->GetNumberOfComponents() == components &&
             array->GetNumberOfTuples() == data->GetNumberOfPoints()
           ? array
           : nullptr;
}

namespace
{

/// The largest |value| a field array may hold: curvatures of models within the validator's
/// sizes are far below it, and products of such values stay finite.
constexpr double kLargestFieldValue = 1e100;

constexpr std::array<const char*, kNumberOfFieldArrays> kFieldArrayNames{ names::Normals,
  names::PrincipalCurvatures, names::PrincipalDirection1, names::PrincipalDirection2,
  names::RelativeCurvatures, names::RelativeDirection1, names::RelativeDirection2 };
constexpr std::array<int, kNumberOfFieldArrays> kFieldArrayComponents{ 3, 2, 3, 3, 2, 3, 3 };

/// arrays[k] if it fits `surface` (its components, one tuple per point), else null with
/// `problem` naming it.
vtkDataArray* FieldArrayOf(
  vtkPolyData* surface, const FieldArrays& arrays, int k, std::string& problem)
{
  vtkDataArray* array = arrays[static_cast<std::size_t>(k)];
  const int components = kFieldArrayComponents[static_cast<std::size_t>(k)];
  if (array && array->GetNumberOfComponents() == components &&
      array->GetNumberOfTuples() == surface->GetNumberOfPoints())
  {
    // A value no stage writes (pqmesh marks invalid points with the Valid arrays, and keeps
    // their values finite): a defect of the file, not a point to skip.
    const vtkIdType size = array->GetNumberOfValues();
    for (vtkIdType i = 0; i < size; ++i)
    {
      const double value = array->GetComponent(i / components, static_cast<int>(i % components));
      if (!(std::abs(value) <= kLargestFieldValue))
      {
        if (problem.empty())
        {
          problem = "point array " + std::string(array->GetName() ? array->GetName() : "") +
                    " has " + FormatNumber(value) + " at point " + std::to_string(i / components) +
                    (std::isfinite(value)
                        ? " (out of range: |values| up to " + FormatNumber(kLargestFieldValue) + ")"
                        : " (values must be finite)");
        }
        return nullptr;
      }
    }
    return array;
  }
  if (problem.empty())
  {
    const std::string name =
      array && array->GetName() ? array->GetName() : kFieldArrayNames[static_cast<std::size_t>(k)];
    problem = array
                ? "point array " + name + " has " + std::to_string(array->GetNumberOfComponents()) +
                    " components and " + std::to_string(array->GetNumberOfTuples()) + " tuples (" +
                    std::to_string(components) + " and one per point)"
                : "no point array " + name;
  }
  return nullptr;
}

std::vector<std::uint8_t> ToMask(vtkDataArray* array)
{
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(array->GetNumberOfTuples()));
  for (vtkIdType v = 0; v < array->GetNumberOfTuples(); ++v)
  {
    mask[static_cast<std::size_t>(v)] = array->GetComponent(v, 0) != 0;
  }
  return mask;
}

} // namespace

const char* FieldArrayName(FieldArray k)
{
  return k >= 0 && k < kNumberOfFieldArrays ? kFieldArrayNames[static_cast<std::size_t>(k)] : "";
}

FieldArrays DefaultFieldArrays(vtkPolyData* surface)
{
  FieldArrays arrays{};
  for (int k = 0; k < kNumberOfFieldArrays; ++k)
  {
    arrays[static_cast<std::size_t>(k)] =
      surface->GetPointData()->GetArray(kFieldArrayNames[static_cast<std::size_t>(k)]);
  }
  return arrays;
}

bool ToCurvatureField(
  vtkPolyData* surface, const FieldArrays& arrays, CurvatureField& field, std::string& message)
{
  std::string problem;
  vtkDataArray* normals = FieldArrayOf(surface, arrays, kNormalsArray, problem);
  vtkDataArray* curvatures = FieldArrayOf(surface, arrays, kCurvaturesArray, problem);
  vtkDataArray* directions1 = FieldArrayOf(surface, arrays, kDirection1Array, problem);
  vtkDataArray* directions2 = FieldArrayOf(surface, arrays, kDirection2Array, problem);
  if (!normals || !curvatures || !directions1 || !directions2)
  {
    message = "the input has no usable curvature tensor (" + problem +
              "): stage 1 writes the point arrays Normals, PrincipalDirection1, "
              "PrincipalDirection2 (3 components) and PrincipalCurvatures (2); run "
              "vtkPQCurvatureTensor first (pqmesh curvature)";
    return false;
  }
  const Index n = static_cast<Index>(surface->GetNumberOfPoints());
  field = CurvatureField(n);
  field.Normals = ToMatrix(normals);
  field.Curvatures = ToMatrix(curvatures);
  field.Directions1 = ToMatrix(directions1);
  field.Directions2 = ToMatrix(directions2);
  vtkDataArray* valid = FindPointArray(surface, names::CurvatureValid, 1);
  // Every value is finite (FieldArrayOf refuses the arrays otherwise): validity is the mask's.
  for (Index v = 0; v < n; ++v)
  {
    field.Valid[v] = !valid || valid->GetComponent(v, 0) != 0 ? 1 : 0;
  }
  return true;
}

bool ToStageFields(vtkPolyData* surface, const FieldArrays& arrays, FieldChoice choice,
  StageFields& fields, std::string& message)
{
  if (!ToCurvatureField(surface, arrays, fields.Classical, message))
  {
    return false;
  }
  // Automatic: relative when any of the relative arrays is there (then all three must be).
  fields.IsRelative = choice == FieldChoice::Relative ||
                      (choice == FieldChoice::Automatic &&
                        (arrays[kRelativeCurvaturesArray] || arrays[kRelativeDirection1Array] ||
                          arrays[kRelativeDirection2Array]));
  if (!fields.IsRelative)
  {
    return true;
  }
  std::string problem;
  vtkDataArray* curvatures = FieldArrayOf(surface, arrays, kRelativeCurvaturesArray, problem);
  vtkDataArray* d1 = FieldArrayOf(surface, arrays, kRelativeDirection1Array, problem);
  vtkDataArray* d2 = FieldArrayOf(surface, arrays, kRelativeDirection2Array, problem);
  if (!curvatures || !d1 || !d2)
  {
    message = "the input has no whole relative curvature tensor (" + problem +
              "): the relative field takes the point arrays RelativeCurvatures (2 components), "
              "RelativeDirection1 and RelativeDirection2 (3), all of them; run "
              "vtkPQRelativeCurvature first (pqmesh relative), or remove them all for the "
              "classical field";
    return false;
  }
  vtkDataArray* valid = FindPointArray(surface, names::RelativeValid, 1);
  const std::vector<std::uint8_t> mask = valid ? ToMask(valid) : std::vector<std::uint8_t>{};
  fields.Relative = PairRelativeField(
    fields.Classical, ToMatrix(curvatures), ToMatrix(d1), ToMatrix(d2), valid ? &mask : nullptr);
  vtkDataArray* gauss = FindPointArray(surface, names::RelativeGaussImage, 3);
  fields.Unit = gauss ? RelativeCurvatureUnit(ToMatrix(gauss), fields.Relative.Valid) : 1.0;
  return true;
}

std::optional<Eigen::Matrix2Xd> ToConformalMap(vtkPolyData* surface)
{
  vtkDataArray* array = FindPointArray(surface, names::ConformalCoordinates, 2);
  if (!array)
  {
    return std::nullopt;
  }
  Eigen::Matrix2Xd map = ToMatrix(array);
  if (!map.allFinite())
  {
    return std::nullopt;
  }
  return map;
}

std::vector<UserSeed> ToUserSeeds(vtkPointSet* seedInput)
{
  std::vector<UserSeed> seeds;
  if (!seedInput || !seedInput->GetPoints())
  {
    return seeds;
  }
  vtkDataArray* family = seedInput->GetPointData()->GetArray(names::Family);
  for (vtkIdType i = 0; i < seedInput->GetNumberOfPoints(); ++i)
  {
    double p[3];
    seedInput->GetPoint(i, p);
    UserSeed seed;
    seed.Position = Eigen::Vector3d(p[0], p[1], p[2]);
    if (family && family->GetNumberOfTuples() == seedInput->GetNumberOfPoints())
    {
      const double value = family->GetComponent(i, 0);
      seed.Family = value == 1 || value == 2 ? static_cast<int>(value) : 0;
    }
    seeds.push_back(seed);
  }
  return seeds;
}

void ToUmbilicPoints(const std::vector<Umbilic>& umbilics, vtkPolyData* output)
{
  const vtkIdType n = static_cast<vtkIdType>(umbilics.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  auto type = NewIntArray(names::UmbilicType, n);
  auto index = NewDoubleArray(names::UmbilicIndex, 1, n);
  auto face = NewIntArray(names::FaceId, n);
  auto count = NewIntArray(names::Separatrices, n);
  auto directions = NewDoubleArray(names::SeparatrixDirections, 9, n);
  auto barycentric = NewDoubleArray(names::Barycentric, 3, n);
  auto manual = NewIntArray(names::Manual, n);
  auto delta = NewDoubleArray(names::RelativeDelta, 1, n);
  auto residual = NewDoubleArray(names::Residual, 1, n);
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

std::vector<Umbilic> ToUmbilics(vtkPointSet* points, const TriangleMesh& mesh)
{
  std::vector<Umbilic> umbilics;
  if (!points || points->GetNumberOfPoints() == 0)
  {
    return umbilics;
  }
  vtkPointData* pd = points->GetPointData();
  vtkDataArray* face = pd->GetArray(names::FaceId);
  vtkDataArray* count = pd->GetArray(names::Separatrices);
  vtkDataArray* directions = pd->GetArray(names::SeparatrixDirections);
  vtkDataArray* type = pd->GetArray(names::UmbilicType);
  vtkDataArray* manual = pd->GetArray(names::Manual);
  const vtkIdType n = points->GetNumberOfPoints();
  if (!face || face->GetNumberOfTuples() != n || !count || count->GetNumberOfTuples() != n ||
      !directions || directions->GetNumberOfComponents() != 9 ||
      directions->GetNumberOfTuples() != n || (type && type->GetNumberOfTuples() != n))
  {
    throw InputError("the umbilics (input 2) need point arrays FaceId, Separatrices and "
                     "SeparatrixDirections (9 components), one tuple per point (UmbilicType too "
                     "if present): use vtkPQUmbilicDetector's output 0");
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
      throw InputError("umbilic " + std::to_string(i) + " (input 2) has FaceId " +
                       std::to_string(f) + " or a position that does not fit the surface's " +
                       std::to_string(mesh.NumFaces()) + " faces");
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
    u.Manual = manual && manual->GetNumberOfTuples() == n && manual->GetComponent(i, 0) != 0;
    umbilics.push_back(u);
  }
  return umbilics;
}

std::vector<TracedLine> ToTracedLines(vtkPolyData* lines)
{
  vtkCellData* cd = lines->GetCellData();
  vtkDataArray* family = cd->GetArray(names::Family);
  vtkDataArray* end = cd->GetArray(names::Termination);
  vtkDataArray* start = cd->GetArray(names::StartTermination);
  vtkDataArray* closed = cd->GetArray(names::Closed);
  vtkDataArray* seed = cd->GetArray(names::SeedType);
  vtkDataArray* face = lines->GetPointData()->GetArray(names::FaceId);
  vtkDataArray* uv = FindPointArray(lines, names::ConformalCoordinates, 2);
  const vtkIdType n = lines->GetNumberOfLines();
  if (lines->GetNumberOfPolys() + lines->GetNumberOfStrips() + lines->GetNumberOfVerts() > 0)
  {
    throw InputError("the lines (input 1) have cells that are not polylines");
  }
  if (!family || family->GetNumberOfTuples() != n || !face ||
      face->GetNumberOfTuples() != lines->GetNumberOfPoints())
  {
    throw InputError("the lines (input 1) need cell data Family and point data FaceId "
                     "(vtkPQCurvatureLineTracer's output)");
  }
  for (vtkDataArray* optional : { end, start, closed, seed })
  {
    if (optional && optional->GetNumberOfTuples() != n)
    {
      throw InputError(std::string("the lines' cell array ") + optional->GetName() +
                       " does not have one value per line");
    }
  }
  std::vector<TracedLine> result;
  result.reserve(static_cast<std::size_t>(n));
  auto it = vtk::TakeSmartPointer(lines->GetLines()->NewIterator());
  vtkIdType i = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++i)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(count, ids);
    TracedLine line;
    const double familyValue = family->GetComponent(i, 0);
    if (familyValue != 1 && familyValue != 2)
    {
      throw InputError(
        "line " + std::to_string(i) + " has Family " + std::to_string(familyValue) + " (1 or 2)");
    }
    line.Family = static_cast<int>(familyValue);
    auto termination = [](vtkDataArray* array, vtkIdType cell)
    {
      const double value = array ? array->GetComponent(cell, 0) : 1.0;
      return value >= 1 && value <= 8 ? static_cast<LineTermination>(value) : kBoundary;
    };
    line.StartTermination = termination(start, i);
    line.EndTermination = termination(end, i);
    const bool repeats = count > 2 && ids[0] == ids[count - 1];
    line.Closed = closed ? closed->GetComponent(i, 0) != 0 : repeats;
    if (seed)
    {
      const double kind = seed->GetComponent(i, 0);
      line.Seed = kind >= 0 && kind <= 5 ? static_cast<SeedKind>(kind) : kSeedUser;
    }
    // A closed line repeats its first point: the core takes it once.
    const vtkIdType used = line.Closed && repeats ? count - 1 : count;
    for (vtkIdType k = 0; k < used; ++k)
    {
      if (ids[k] < 0 || ids[k] >= lines->GetNumberOfPoints())
      {
        throw InputError("line " + std::to_string(i) + " has point id " + std::to_string(ids[k]) +
                         " of " + std::to_string(lines->GetNumberOfPoints()) + " points");
      }
      double p[3];
      lines->GetPoint(ids[k], p);
      line.Points.emplace_back(p[0], p[1], p[2]);
      const double f = face->GetComponent(ids[k], 0);
      if (!(f >= 0 && f < 2e9 && f == std::floor(f)))
      {
        throw InputError("line " + std::to_string(i) + " has FaceId " + std::to_string(f) +
                         " (a face index of the surface)");
      }
      line.Faces.push_back(static_cast<Index>(f));
      if (uv)
      {
        line.Parameters.emplace_back(uv->GetComponent(ids[k], 0), uv->GetComponent(ids[k], 1));
      }
    }
    result.push_back(std::move(line));
  }
  return result;
}

void ToVTKLines(const std::vector<TracedLine>& lines, vtkPolyData* output)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  auto faceId = NewIntArray(names::FaceId);
  auto family = NewIntArray(names::Family);
  auto level = NewIntArray(names::Level);
  auto termination = NewIntArray(names::Termination);
  auto startTermination = NewIntArray(names::StartTermination);
  auto closed = NewIntArray(names::Closed);
  auto seedType = NewIntArray(names::SeedType);
  auto length = NewDoubleArray(names::Length, 1, 0);
  const bool inPlane = std::any_of(
    lines.begin(), lines.end(), [](const TracedLine& line) { return !line.Parameters.empty(); });
  auto uv = inPlane ? NewDoubleArray(names::ConformalCoordinates, 2, 0) : nullptr;
  std::vector<vtkIdType> ids;
  for (const TracedLine& line : lines)
  {
    ids.clear();
    for (std::size_t i = 0; i < line.Points.size(); ++i)
    {
      ids.push_back(points->InsertNextPoint(line.Points[i].data()));
      faceId->InsertNextValue(static_cast<int>(line.Faces[i]));
      if (uv)
      {
        const Eigen::Vector2d p =
          i < line.Parameters.size() ? line.Parameters[i] : Eigen::Vector2d::Zero();
        uv->InsertNextTuple(p.data());
      }
    }
    if (line.Closed)
    {
      ids.push_back(ids.front());
    }
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    family->InsertNextValue(line.Family);
    level->InsertNextValue(line.Level);
    termination->InsertNextValue(line.EndTermination);
    startTermination->InsertNextValue(line.StartTermination);
    closed->InsertNextValue(line.Closed ? 1 : 0);
    seedType->InsertNextValue(line.Seed);
    length->InsertNextValue(line.Length);
  }
  output->SetPoints(points);
  output->SetLines(cells);
  output->GetPointData()->AddArray(faceId);
  if (uv)
  {
    output->GetPointData()->AddArray(uv);
  }
  for (vtkDataArray* array : std::initializer_list<vtkDataArray*>{
         family, level, termination, startTermination, closed, seedType, length })
  {
    output->GetCellData()->AddArray(array);
  }
}

void AddPolygonQualityArrays(vtkPolyData* mesh, const PolygonMeshQuality& quality)
{
  const vtkIdType faces = static_cast<vtkIdType>(quality.Planarity.size());
  auto planarity = NewDoubleArray(names::Planarity, 1, faces);
  auto defect = NewDoubleArray(names::AngleDefect, 1, faces);
  auto corner = NewDoubleArray(names::MinimumCornerAngle, 1, faces);
  for (vtkIdType f = 0; f < faces; ++f)
  {
    const std::size_t i = static_cast<std::size_t>(f);
    planarity->SetValue(f, quality.Planarity[i]);
    defect->SetValue(f, quality.AngleDefect[i]);
    corner->SetValue(f, quality.MinimumCornerAngle[i] * 180 / M_PI);
  }
  mesh->GetCellData()->AddArray(planarity);
  mesh->GetCellData()->AddArray(defect);
  mesh->GetCellData()->AddArray(corner);
}

void AddFabricationFigures(vtkFieldData* data, const PolygonMeshQuality& quality)
{
  AddFieldValue(data, names::MinCornerAngle, quality.MinCornerAngle * 180 / M_PI);
  AddFieldValue(data, names::CornerAngleP1, quality.CornerAngleP1 * 180 / M_PI);
  AddFieldValue(data, names::MaxEdgeRatio, quality.MaxEdgeRatio);
  AddFieldValue(data, names::AreaSpread, quality.AreaSpread);
  AddFieldCount(data, names::NumberOfIrregularVertices, quality.NumIrregularVertices);
}

} // namespace convert
} // namespace pqmesh
