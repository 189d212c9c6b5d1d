// VTK versions of the test meshes: vtkPolyData built without any checks, bad ones included.
#pragma once

#include "RingMesher.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace pqmesh
{
namespace testing
{

/// Points and triangles of `mesh` as vtkPolyData, ids as they are (even out of range).
vtkSmartPointer<vtkPolyData> ToPolyData(const GeneratedMesh& mesh);

/// An n x n grid of unit quads (polygons with four points) on the hyperbolic paraboloid
/// z = 0.1 x y / n, so that they are not planar.
vtkSmartPointer<vtkPolyData> MakeQuadGrid(int n);

} // namespace testing
} // namespace pqmesh
