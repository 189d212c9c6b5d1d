// Conversions between vtkPolyData and pqmesh's core types, for the vtkPQ* wrappers.
// A private header: it includes Eigen, which must stay out of wrapped headers.
#ifndef vtkPQCoreConversion_h
#define vtkPQCoreConversion_h

#include "PolygonMesh.h"
#include "TriangleMesh.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkCellArray;
class vtkDataArray;
class vtkPoints;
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

/// The triangles of `cells` (every cell must have three points).
std::vector<Face> ToFaces(vtkCellArray* cells);

vtkSmartPointer<vtkCellArray> ToVTKCells(const std::vector<Face>& faces);
vtkSmartPointer<vtkCellArray> ToVTKCells(const CompressedRows& polygons);

/// A named 3-component double array of the columns of `vectors`.
vtkSmartPointer<vtkDataArray> ToVTKArray(const Points& vectors, const char* name);

} // namespace convert
} // namespace pqmesh

#endif
