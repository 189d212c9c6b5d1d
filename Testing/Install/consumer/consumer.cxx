// Uses the installed VTK module and the core library side by side.
#include <Mesh/TriangleMesh.h>
#include <vtkPQDefaultSurfaceSource.h>
#include <vtkPQMeshValidator.h>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <iostream>

int main()
{
  vtkNew<vtkPQDefaultSurfaceSource> source;
  source->SetEdgeLength(1.0);
  vtkNew<vtkPQMeshValidator> validator;
  validator->SetInputConnection(source->GetOutputPort());
  validator->Update();
  vtkPolyData* surface = validator->GetOutput();

  pqmesh::Points points(3, surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    surface->GetPoint(i, points.col(i).data());
  }
  std::vector<pqmesh::Face> faces;
  auto it = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0;
    it->GetCurrentCell(n, ids);
    faces.push_back({ static_cast<pqmesh::Index>(ids[0]), static_cast<pqmesh::Index>(ids[1]),
      static_cast<pqmesh::Index>(ids[2]) });
  }
  const pqmesh::TriangleMesh mesh(points, faces);
  std::cout << "valid surface with " << mesh.NumFaces() << " triangles, Euler characteristic "
            << mesh.EulerCharacteristic() << "\n";
  return 0;
}
