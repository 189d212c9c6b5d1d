/**
 * @file   vtkPQConversion.h
 * @brief  conversions between vtkPolyData and pqmesh's Core types, for users who mix VTK and Core
 *
 * What the vtkPQ* filters convert with: points, cells and arrays to Eigen and back, a surface
 * to a TriangleMesh (shared by the stages of a pipeline), the stages' tensor fields, umbilics,
 * line networks and seeds to their Core types and back, and the field data a stage writes its
 * summary in (Documentation/architecture.md). Not wrapped for Python (it uses Eigen): include it
 * from C++ with the Core headers on the include path (PQMesh::Filters puts them there).
 */
#ifndef vtkPQConversion_h
#define vtkPQConversion_h

#include "PQMeshFiltersModule.h"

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
PQMESHFILTERS_EXPORT Points ToPoints(vtkPoints* points);

/// Double-precision vtkPoints holding `points`.
PQMESHFILTERS_EXPORT vtkSmartPointer<vtkPoints> ToVTKPoints(const Points& points);

/// The cells of `cells` as compressed rows of point ids.
PQMESHFILTERS_EXPORT CompressedRows ToRows(vtkCellArray* cells);

/// The triangles of `cells`. Throws InputError for a cell that is not a triangle.
PQMESHFILTERS_EXPORT std::vector<Face> ToFaces(vtkCellArray* cells);

PQMESHFILTERS_EXPORT vtkSmartPointer<vtkCellArray> ToVTKCells(const std::vector<Face>& faces);
PQMESHFILTERS_EXPORT vtkSmartPointer<vtkCellArray> ToVTKCells(const CompressedRows& polygons);

/// A named double array with one tuple per column of `values` (any number of rows).
PQMESHFILTERS_EXPORT vtkSmartPointer<vtkDataArray> ToVTKArray(
  const Eigen::MatrixXd& values, const char* name);

/// The tuples of `array` as the columns of a matrix (the inverse of ToVTKArray).
PQMESHFILTERS_EXPORT Eigen::MatrixXd ToMatrix(vtkDataArray* array);

/// A named int array of `values`.
PQMESHFILTERS_EXPORT vtkSmartPointer<vtkDataArray> ToVTKIntArray(
  const std::vector<std::uint8_t>& values, const char* name);

/// The TriangleMesh of a polydata whose polygons are all triangles (e.g. vtkPQMeshValidator's
/// output). Throws MeshDefectError for an invalid mesh.
PQMESHFILTERS_EXPORT TriangleMesh ToTriangleMesh(
  vtkPolyData* surface, const MeshOptions& options = {});

/// The TriangleMesh of `surface` (ToTriangleMesh with default options), built once for its
/// points and polygons and shared while both live unmodified: the stages of a pipeline pass the
/// same points and polygons down, so the mesh and its adjacency are built once, not per stage
/// (a few meshes are kept; thread-safe).
PQMESHFILTERS_EXPORT std::shared_ptr<const TriangleMesh> SharedTriangleMesh(vtkPolyData* surface);

/// The point array `name` of `data` if it has `components` components and one tuple per point,
/// else null.
PQMESHFILTERS_EXPORT vtkDataArray* FindPointArray(
  vtkPolyData* data, const char* name, int components);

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
/// The DESIGN name of the array `k` ("Normals", "PrincipalCurvatures", ...).
PQMESHFILTERS_EXPORT const char* FieldArrayName(FieldArray k);
/// The arrays of `surface` that have the DESIGN names (what the defaults select).
PQMESHFILTERS_EXPORT FieldArrays DefaultFieldArrays(vtkPolyData* surface);

/// Stage 1's curvature tensor from `arrays` (normals, curvatures, directions) and, if present,
/// the point array `CurvatureValid` of `surface`; vertices with non-finite values are invalid.
/// False with `message` naming the array when one is missing or does not have the right number
/// of components and one tuple per point.
PQMESHFILTERS_EXPORT bool ToCurvatureField(
  vtkPolyData* surface, const FieldArrays& arrays, CurvatureField& field, std::string& message);

/// The fields of a stage after stage 2 (StageFields): `choice` Automatic takes the relative
/// field when `arrays` has relative curvatures, Relative requires it. The relative field is
/// paired with the classical one (PairRelativeField, with `RelativeValid` if present) and its
/// unit is RelativeCurvatureUnit of `RelativeGaussImage` (1 without it). False with `message`
/// naming the filter to run first when an array that is needed is missing or has the wrong
/// shape.
PQMESHFILTERS_EXPORT bool ToStageFields(vtkPolyData* surface, const FieldArrays& arrays,
  FieldChoice choice, StageFields& fields, std::string& message);

/// The point array ConformalCoordinates (2 components, one per point, finite) of `surface` as a
/// map (one column per point); none without it.
PQMESHFILTERS_EXPORT std::optional<Eigen::Matrix2Xd> ToConformalMap(vtkPolyData* surface);

/// The user's seeds (input points with an optional int point array Family: 1, 2 or 0 for both).
PQMESHFILTERS_EXPORT std::vector<UserSeed> ToUserSeeds(vtkPointSet* seeds);

/// Stage 4's polylines (vtkPQCurvatureLineTracer's output 0: cell data Family and optionally
/// Termination, StartTermination, Closed, SeedType; point data FaceId and optionally
/// ConformalCoordinates) as traced lines; throws InputError naming the defect.
PQMESHFILTERS_EXPORT std::vector<TracedLine> ToTracedLines(vtkPolyData* lines);
/// `lines` as stage 4's polylines in `output` (the inverse of ToTracedLines, with cell data
/// Level and Length too; a closed line repeats its first point id at the end).
PQMESHFILTERS_EXPORT void ToVTKLines(const std::vector<TracedLine>& lines, vtkPolyData* output);

/// vtkPQUmbilicDetector's output 0 (points with FaceId, Separatrices, SeparatrixDirections and
/// optionally UmbilicType, Manual) as umbilics on `mesh`, each moved onto its face; throws
/// InputError naming the defect when they do not fit.
PQMESHFILTERS_EXPORT std::vector<Umbilic> ToUmbilics(vtkPointSet* points, const TriangleMesh& mesh);
/// `umbilics` as vtkPQUmbilicDetector's output 0 in `output`: a vertex per umbilic with point
/// data `UmbilicType`, `UmbilicIndex`, `FaceId`, `Separatrices`, `SeparatrixDirections` (3 × 3),
/// `Barycentric`, `Manual`, `RelativeDelta`, `Residual`.
PQMESHFILTERS_EXPORT void ToUmbilicPoints(
  const std::vector<Umbilic>& umbilics, vtkPolyData* output);
/// A named int array of `values` values (0: to be filled with InsertNextValue).
PQMESHFILTERS_EXPORT vtkSmartPointer<vtkIntArray> NewIntArray(
  const char* name, vtkIdType values = 0);
/// A named double array of `tuples` tuples of `components`.
PQMESHFILTERS_EXPORT vtkSmartPointer<vtkDoubleArray> NewDoubleArray(
  const char* name, int components, vtkIdType tuples);
/// Adds a one-value double / int array `name` to `data` (a stage's summary figures).
PQMESHFILTERS_EXPORT void AddFieldValue(vtkFieldData* data, const char* name, double value);
PQMESHFILTERS_EXPORT void AddFieldCount(vtkFieldData* data, const char* name, long long value);
/// Adds a one-value string array `name` to `data` (which field, method or domain a stage used).
PQMESHFILTERS_EXPORT void AddFieldString(
  vtkFieldData* data, const char* name, const std::string& value);
/// The first value of `data`'s array `name` as a string; "" when there is none.
PQMESHFILTERS_EXPORT std::string FieldString(vtkFieldData* data, const char* name);

/// The per-face `Planarity` and `AngleDefect` of `quality` as cell arrays of `mesh` (whose
/// cells are the measured polygons).
PQMESHFILTERS_EXPORT void AddPolygonQualityArrays(
  vtkPolyData* mesh, const PolygonMeshQuality& quality);

/// What a fabricator sees of `quality` as field data: `MinCornerAngle` and `CornerAngleP1`
/// (degrees), `MaxEdgeRatio`, `AreaSpread` and `NumberOfIrregularVertices`.
PQMESHFILTERS_EXPORT void AddFabricationFigures(
  vtkFieldData* data, const PolygonMeshQuality& quality);

} // namespace convert
} // namespace pqmesh

#endif // vtkPQConversion_h
