// vtkPQConformalParameterization: the arrays and field data, the plane output, errors for
// surfaces that are not discs (named), the input left unchanged.
#include "AnalyticSurfaces.h"

#include "FilterTestSupport.h"
#include "VTKFixtures.h"
#include "vtkPQArrayNames.h"

#include "vtkPQConformalParameterization.h"
#include "vtkPQErrorCode.h"
#include "vtkPQMessageCollector.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

namespace pqmesh
{
namespace
{

using testing::FieldValue;

TEST(vtkPQConformalParameterization, ArraysPlaneAndErrors)
{
  vtkSmartPointer<vtkPolyData> roof =
    testing::ToPolyData(testing::MakeDefaultRoof()->Mesh(3000, 2));
  const double before = roof->GetPoint(7)[2];
  vtkNew<vtkPQConformalParameterization> map;
  map->SetInputData(roof);
  map->Update();
  ASSERT_EQ(map->GetErrorCode(), 0u);
  vtkPolyData* out = map->GetOutput();
  vtkDataArray* uv = out->GetPointData()->GetArray(names::ConformalCoordinates);
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(uv->GetNumberOfComponents(), 2);
  EXPECT_EQ(uv->GetNumberOfTuples(), roof->GetNumberOfPoints());
  for (const char* name : { names::AngleDistortion, names::AreaDistortion })
  {
    vtkDataArray* array = out->GetCellData()->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), roof->GetNumberOfPolys()) << name;
  }
  EXPECT_GE(FieldValue(out, names::MeanAngleDistortion), 1.0);
  EXPECT_LT(FieldValue(out, names::MeanAngleDistortion), 1.02);
  EXPECT_GE(
    FieldValue(out, names::MaximumAngleDistortion), FieldValue(out, names::MeanAngleDistortion));
  EXPECT_EQ(FieldValue(out, names::NumberOfFlippedFaces), 0);
  EXPECT_GT(FieldValue(out, names::ConformalIterations), 0);
  EXPECT_EQ(out->GetPoint(7)[2], before) << "the surface's points are kept";
  EXPECT_EQ(roof->GetPointData()->GetArray(names::ConformalCoordinates), nullptr)
    << "input unchanged";

  // The plane: points (u, v, 0), the surface's points as point data.
  map->OutputPlaneOn();
  map->Update();
  out = map->GetOutput();
  uv = out->GetPointData()->GetArray(names::ConformalCoordinates);
  vtkDataArray* surface = out->GetPointData()->GetArray(names::SurfacePoints);
  ASSERT_NE(surface, nullptr);
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); v += 97)
  {
    EXPECT_EQ(out->GetPoint(v)[0], uv->GetComponent(v, 0));
    EXPECT_EQ(out->GetPoint(v)[1], uv->GetComponent(v, 1));
    EXPECT_EQ(out->GetPoint(v)[2], 0.0);
    EXPECT_EQ(surface->GetComponent(v, 2), roof->GetPoint(v)[2]);
  }
  EXPECT_EQ(roof->GetPoint(7)[2], before);

  // Not a disc: an error that names what it is.
  vtkNew<vtkPQMessageCollector> messages;
  map->AddObserver(vtkCommand::ErrorEvent, messages);
  map->SetInputData(testing::ToPolyData(testing::MakeSphere(1)->Mesh(500, 1)));
  map->Update();
  EXPECT_EQ(map->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(messages->GetErrorText().find("closed"), std::string::npos) << messages->GetErrorText();
  map->SetInputData(testing::ToPolyData(testing::MakeCylinder(1, 2)->Mesh(500, 1)));
  map->Update();
  EXPECT_NE(messages->GetErrorText().find("2 boundary loops"), std::string::npos)
    << messages->GetErrorText();
}

} // namespace
} // namespace pqmesh
