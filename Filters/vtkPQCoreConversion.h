// Conversions between vtkPolyData and pqmesh's core types, for the vtkPQ* wrappers.
// A private header: it includes Eigen, which must stay out of wrapped headers.
#ifndef vtkPQCoreConversion_h
#define vtkPQCoreConversion_h

#include "vtkPQErrorCode.h"

#include "Curvature/CurvatureField.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/PolygonQuality.h"
#include "Mesh/TriangleMesh.h"
#include "Support/Error.h"
#include "Support/Progress.h"
#include "Umbilics/UmbilicDetection.h"

#include <vtkSmartPointer.h>

#include <cstdint>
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

/// The point array `name` of `data` if it has `components` components and one tuple per point,
/// else null.
vtkDataArray* FindPointArray(vtkPolyData* data, const char* name, int components);

/// Stage 1's curvature tensor from the point arrays `Normals`, `PrincipalCurvatures`,
/// `PrincipalDirection1`, `PrincipalDirection2` and (if present) `CurvatureValid` of
/// `surface`; vertices with non-finite values or normals far from unit length are invalid, the
/// others' normals are normalised. False when an array is missing or does not have the right
/// number of components and one tuple per point.
bool ToCurvatureField(vtkPolyData* surface, CurvatureField& field);

/// Stage 2's relative field from the point arrays `RelativeCurvatures`, `RelativeDirection1`,
/// `RelativeDirection2` and (if present) `RelativeValid`, in a CurvatureField's layout with
/// `classical`'s normals (a vertex is valid where both are and the directions are finite and
/// independent), and its curvature unit: R's median radius from `RelativeGaussImage` (1 without
/// it). False when an array is missing or has the wrong shape.
bool ToRelativeField(
  vtkPolyData* surface, const CurvatureField& classical, CurvatureField& relative, double& unit);
/// The tensor fields a stage after stage 2 works on, read from its input's arrays.
struct StageFields
{
  CurvatureField Classical; ///< stage 1's: S's shape operator
  CurvatureField Relative;  ///< stage 2's, with S's normals (empty unless IsRelative)
  double Unit = 1;          ///< the relative field's curvature unit (ToRelativeField)
  bool IsRelative = false;
  /// The field to work on.
  const CurvatureField& Field() const { return IsRelative ? Relative : Classical; }
};
/// `mode` 0: the relative field when `surface` has `RelativeCurvatures`, else the classical
/// one; 1: classical; 2: relative. False with `message` naming the filter to run first when an
/// array that is needed is missing or has the wrong shape.
bool ToStageFields(vtkPolyData* surface, int mode, StageFields& fields, std::string& message);

/// vtkPQUmbilicDetector's output 0 (points with FaceId, Separatrices, SeparatrixDirections and
/// optionally UmbilicType) as umbilics on `mesh`, each moved onto its face; `message` names
/// the defect when they do not fit (then the result is empty).
std::vector<Umbilic> ToUmbilics(
  vtkPointSet* points, const TriangleMesh& mesh, std::string& message);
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
