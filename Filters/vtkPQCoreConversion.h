// Conversions between vtkPolyData and pqmesh's core types, for the vtkPQ* wrappers.
// A private header: it includes Eigen, which must stay out of wrapped headers.
#ifndef vtkPQCoreConversion_h
#define vtkPQCoreConversion_h

#include "vtkPQErrorCode.h"

#include "Curvature/CurvatureField.h"
#include "Lines/CurvatureLineTracing.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/PolygonQuality.h"
#include "Mesh/TriangleMesh.h"
#include "Support/Error.h"
#include "Support/Progress.h"
#include "Umbilics/UmbilicDetection.h"

#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkCellArray;
class vtkDataArray;
class vtkDoubleArray;
class vtkFieldData;
class vtkIntArray;
class vtkPoints;
class vtkPointSet;
class vtkPolyData;

namespace pqmesh
{
namespace convert
{

/// Coordinates of `points` as a 3×N matrix of doubles.
Points ToPoints(vtkPoints* points);

/// Double-precision vtkPoints holding `points`.
vtkSmartPointer<vtkPoints> ToVTKPoints(const Points& points);

/// The cells of `cells` as compressed rows of point ids.
CompressedRows ToRows(vtkCellArray* cells);

/// The triangles of `cells`. Throws InputError for a cell that is not a triangle.
std::vector<Face> ToFaces(vtkCellArray* cells);

vtkSmartPointer<vtkCellArray> ToVTKCells(const std::vector<Face>& faces);
vtkSmartPointer<vtkCellArray> ToVTKCells(const CompressedRows& polygons);

/// A named double array with one tuple per column of `values` (any number of rows).
vtkSmartPointer<vtkDataArray> ToVTKArray(const Eigen::MatrixXd& values, const char* name);

/// The tuples of `array` as the columns of a matrix (the inverse of ToVTKArray).
Eigen::MatrixXd ToMatrix(vtkDataArray* array);

/// A named int array of `values`.
vtkSmartPointer<vtkDataArray> ToVTKIntArray(
  const std::vector<std::uint8_t>& values, const char* name);

/// The TriangleMesh of a polydata whose polygons are all triangles (e.g. vtkPQMeshValidator's
/// output). Throws MeshDefectError for an invalid mesh.
TriangleMesh ToTriangleMesh(vtkPolyData* surface, const MeshOptions& options = {});

/// The TriangleMesh of `surface` (ToTriangleMesh with default options), built once for its
/// points and polygons and shared while both live unmodified: the stages of a pipeline pass the
/// same points and polygons down, so the mesh and its adjacency are built once, not per stage
/// (a few meshes are kept; thread-safe).
std::shared_ptr<const TriangleMesh> SharedTriangleMesh(vtkPolyData* surface);
/// Makes `mesh` the one SharedTriangleMesh gives for `surface`'s points and polygons (the
/// validator's, built with its own options, for its output).
void ShareTriangleMesh(vtkPolyData* surface, std::shared_ptr<const TriangleMesh> mesh);

/// The point array `name` of `data` if it has `components` components and one tuple per point,
/// else null.
vtkDataArray* FindPointArray(vtkPolyData* data, const char* name, int components);

/// The tensor arrays a stage after stage 1 reads, as the indices of its input arrays to process
/// (vtkAlgorithm::SetInputArrayToProcess); SetFieldArrayDefaults selects the DESIGN names.
enum FieldArray : int
{
  kNormalsArray,            ///< Normals
  kCurvaturesArray,         ///< PrincipalCurvatures
  kDirection1Array,         ///< PrincipalDirection1
  kDirection2Array,         ///< PrincipalDirection2
  kRelativeCurvaturesArray, ///< RelativeCurvatures
  kRelativeDirection1Array, ///< RelativeDirection1
  kRelativeDirection2Array, ///< RelativeDirection2
  kNumberOfFieldArrays
};
/// The arrays a filter fetched with GetInputArrayToProcess(kNormalsArray ...), null where its
/// input has none.
using FieldArrays = std::array<vtkDataArray*, kNumberOfFieldArrays>;
/// The arrays of `surface` that have the DESIGN names (what the defaults select).
FieldArrays DefaultFieldArrays(vtkPolyData* surface);
/// Selects the DESIGN names as `filter`'s input arrays 0 .. `count` - 1 (point data of port 0).
void SetFieldArrayDefaults(vtkAlgorithm* filter, int count = kNumberOfFieldArrays);

/// Stage 1's curvature tensor from `arrays` (normals, curvatures, directions) and, if present,
/// the point array `CurvatureValid` of `surface`; vertices with non-finite values are invalid.
/// False with `message` naming the array when one is missing or does not have the right number
/// of components and one tuple per point.
bool ToCurvatureField(
  vtkPolyData* surface, const FieldArrays& arrays, CurvatureField& field, std::string& message);

/// The fields of a stage after stage 2 (StageFields): `choice` Automatic takes the relative
/// field when `arrays` has relative curvatures, Relative requires it. The relative field is
/// paired with the classical one (PairRelativeField, with `RelativeValid` if present) and its
/// unit is RelativeCurvatureUnit of `RelativeGaussImage` (1 without it). False with `message`
/// naming the filter to run first when an array that is needed is missing or has the wrong
/// shape.
bool ToStageFields(vtkPolyData* surface, const FieldArrays& arrays, FieldChoice choice,
  StageFields& fields, std::string& message);

/// The point array ConformalCoordinates (2 components, one per point, finite) of `surface` as a
/// map (one column per point); none without it.
std::optional<Eigen::Matrix2Xd> ToConformalMap(vtkPolyData* surface);

/// The user's seeds (input points with an optional int point array Family: 1, 2 or 0 for both).
std::vector<UserSeed> ToUserSeeds(vtkPointSet* seeds);

/// Stage 4's polylines (vtkPQCurvatureLineTracer's output 0: cell data Family and optionally
/// Termination, StartTermination, Closed, SeedType; point data FaceId and optionally
/// ConformalCoordinates) as traced lines; throws InputError naming the defect.
std::vector<TracedLine> ToTracedLines(vtkPolyData* lines);
/// `lines` as stage 4's polylines in `output` (the inverse of ToTracedLines, with cell data
/// Level and Length too; a closed line repeats its first point id at the end).
void ToVTKLines(const std::vector<TracedLine>& lines, vtkPolyData* output);

/// vtkPQUmbilicDetector's output 0 (points with FaceId, Separatrices, SeparatrixDirections and
/// optionally UmbilicType, Manual) as umbilics on `mesh`, each moved onto its face; throws
/// InputError naming the defect when they do not fit.
std::vector<Umbilic> ToUmbilics(vtkPointSet* points, const TriangleMesh& mesh);
/// `umbilics` as vtkPQUmbilicDetector's output 0 in `output`: a vertex per umbilic with point
/// data `UmbilicType`, `UmbilicIndex`, `FaceId`, `Separatrices`, `SeparatrixDirections` (3 × 3),
/// `Barycentric`, `Manual`, `RelativeDelta`, `Residual`.
void ToUmbilicPoints(const std::vector<Umbilic>& umbilics, vtkPolyData* output);
/// A named int array of `values` values (0: to be filled with InsertNextValue).
vtkSmartPointer<vtkIntArray> NewIntArray(const char* name, vtkIdType values = 0);
/// A named double array of `tuples` tuples of `components`.
vtkSmartPointer<vtkDoubleArray> NewDoubleArray(const char* name, int components, vtkIdType tuples);
/// Adds a one-value double / int array `name` to `data` (a stage's summary figures).
void AddFieldValue(vtkFieldData* data, const char* name, double value);
void AddFieldCount(vtkFieldData* data, const char* name, long long value);
/// Adds a one-value string array `name` to `data` (which field, method or domain a stage used).
void AddFieldString(vtkFieldData* data, const char* name, const std::string& value);
/// The first value of `data`'s array `name` as a string; "" when there is none.
std::string FieldString(vtkFieldData* data, const char* name);
/// The core's progress callback for `filter`: reports offset + scale × fraction through
/// UpdateProgress, from the calling thread only (the core calls it from its workers, VTK
/// observers expect the thread that runs the filter), and stops the core when the filter's
/// AbortExecute is set.
ProgressCallback ToProgressCallback(vtkAlgorithm* filter, double offset = 0, double scale = 1);

/// The per-face `Planarity` and `AngleDefect` of `quality` as cell arrays of `mesh` (whose
/// cells are the measured polygons).
void AddPolygonQualityArrays(vtkPolyData* mesh, const PolygonMeshQuality& quality);

/// `input` checked and triangulated by a vtkPQMeshValidator, whose warnings become `filter`'s
/// warnings. Null when it fails: its errors are then reported as `filter`'s and `errorCode`
/// says why (for the filter to set).
vtkSmartPointer<vtkPolyData> ValidateSurface(
  vtkAlgorithm* filter, vtkPolyData* input, unsigned long& errorCode);

/// Runs a stage's core computation `work` and maps the core's typed errors to the filter's
/// error code: 0 when it succeeds, vtkPQErrorCode::CancelledError when the progress callback
/// stopped it, vtkPQErrorCode::BadInputError with `message` set for an InputError,
/// vtkPQErrorCode::NumericalError with `message` set for a NumericalError. Other exceptions
/// propagate.
template<class Work>
unsigned long RunCore(Work&& work, std::string& message)
{
  try
  {
    work();
    return 0;
  }
  catch (const CancelledError&)
  {
    return vtkPQErrorCode::CancelledError;
  }
  catch (const InputError& error)
  {
    message = error.what();
    return vtkPQErrorCode::BadInputError;
  }
  catch (const NumericalError& error)
  {
    message = error.what();
    return vtkPQErrorCode::NumericalError;
  }
}

} // namespace convert
} // namespace pqmesh

#endif
