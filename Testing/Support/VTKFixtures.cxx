#include "VTKFixtures.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace pqmesh
{
namespace testing
{

vtkSmartPointer<vtkPolyData> ToPolyData(const GeneratedMesh& mesh)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (Eigen::Index v = 0; v < mesh.Coordinates.cols(); ++v)
  {
    points->InsertNextPoint(mesh.Coordinates.col(v).data());
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (const Face& t : mesh.Faces)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(polys);
  return polyData;
}

vtkSmartPointer<vtkPolyData> MakeQuadGrid(int n)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      points->InsertNextPoint(i, j, 0.1 * i * j / n);
    }
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i;
      const vtkIdType ids[4] = { a, a + 1, a + n + 2, a + n + 1 };
      polys->InsertNextCell(4, ids);
    }
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(polys);
  return polyData;
}

} // namespace testing
} // namespace pqmesh
