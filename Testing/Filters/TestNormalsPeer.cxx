// Vertex normals beside VTK's vtkPolyDataNormals on the same irregular meshes: the peer a VTK user
// would otherwise reach for. Figures in Documentation/mesh-core.md.
#include "AnalyticSurfaces.h"
#include "VTKFixtures.h"

#include "vtkPQMeshValidator.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>

#include <gtest/gtest.h>

#include <iostream>

namespace pqmesh
{
namespace
{

double RmsError(const testing::AnalyticSurface& surface, vtkPolyData* mesh, vtkDataArray* normals)
{
  double sum = 0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    const Eigen::Vector3d p(mesh->GetPoint(i));
    const Eigen::Vector3d n = Eigen::Vector3d(normals->GetTuple3(i)).normalized();
    const Eigen::Vector3d exact = surface.TruthAt(p).Normal;
    const double angle = std::atan2(n.cross(exact).norm(), n.dot(exact));
    sum += angle * angle;
  }
  return std::sqrt(sum / mesh->GetNumberOfPoints());
}

TEST(NormalsPeer, AtLeastAsAccurateAsVtkPolyDataNormals)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  const auto torus = testing::MakeTorus(2.0, 0.7);
  for (const testing::AnalyticSurface* surface : { ellipsoid.get(), torus.get() })
  {
    for (int vertices : { 4000, 16000 })
    {
      const vtkSmartPointer<vtkPolyData> mesh = testing::ToPolyData(surface->Mesh(vertices, 21));
      vtkNew<vtkPQMeshValidator> ours;
      ours->SetInputData(mesh);
      ours->Update();
      vtkNew<vtkPolyDataNormals> vtk;
      vtk->SetInputData(mesh);
      vtk->SplittingOff();
      vtk->ConsistencyOn();
      vtk->ComputePointNormalsOn();
      vtk->Update();
      const double oursError =
        RmsError(*surface, ours->GetOutput(), ours->GetOutput()->GetPointData()->GetNormals());
      const double vtkError =
        RmsError(*surface, vtk->GetOutput(), vtk->GetOutput()->GetPointData()->GetNormals());
      std::cout << surface->Name() << " " << vertices << " vertices: RMS normal error pqmesh "
                << oursError * 180 / M_PI << " deg, vtkPolyDataNormals " << vtkError * 180 / M_PI
                << " deg\n";
      EXPECT_LT(oursError, vtkError) << surface->Name();
    }
  }
}

} // namespace
} // namespace pqmesh
