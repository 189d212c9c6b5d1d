// vtkPQUmbilicDetector: the arrays of Documentation/conventions.md, the classical and the relative field, manual
// umbilics on the second port, the regions output, errors and cancellation.
#include "AnalyticSurfaces.h"

#include "FilterTestSupport.h"
#include "VTKFixtures.h"
#include "vtkPQArrayNames.h"

#include "vtkPQCurvatureTensor.h"
#include "vtkPQErrorCode.h"
#include "vtkPQMessageCollector.h"
#include "vtkPQRelativeCurvature.h"
#include "vtkPQRelativeSphere.h"
#include "vtkPQUmbilicDetector.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

namespace pqmesh
{
namespace
{

using testing::FieldValue;

TEST(vtkPQUmbilicDetector, EllipsoidArraysAndManualUmbilics)
{
  const auto surface = testing::MakeEllipsoid(3, 2, 1);
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(surface->Mesh(8000, 3)));
  vtkNew<vtkPolyData> manual;
  vtkNew<vtkPoints> picked;
  picked->InsertNextPoint(0, 0, 1.01);
  manual->SetPoints(picked);
  vtkNew<vtkPQUmbilicDetector> detector;
  detector->SetInputConnection(curvature->GetOutputPort());
  detector->SetManualUmbilicsData(manual);
  detector->Update();
  ASSERT_EQ(detector->GetErrorCode(), 0u);
  vtkPolyData* out = detector->GetOutput(0);
  ASSERT_EQ(out->GetNumberOfPoints(), 5);
  EXPECT_EQ(out->GetNumberOfVerts(), 5);
  vtkPointData* pd = out->GetPointData();
  for (const auto& [name, components] : std::vector<std::pair<const char*, int>>{
         { names::UmbilicType, 1 }, { names::UmbilicIndex, 1 }, { names::FaceId, 1 },
         { names::Separatrices, 1 }, { names::SeparatrixDirections, 9 }, { names::Barycentric, 3 },
         { names::Manual, 1 }, { names::RelativeDelta, 1 }, { names::Residual, 1 } })
  {
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
    EXPECT_EQ(pd->GetArray(name)->GetNumberOfComponents(), components) << name;
    EXPECT_EQ(pd->GetArray(name)->GetNumberOfTuples(), 5) << name;
  }
  for (vtkIdType i = 0; i < 4; ++i)
  {
    EXPECT_EQ(pd->GetArray(names::UmbilicType)->GetComponent(i, 0), 1);
    EXPECT_EQ(pd->GetArray(names::UmbilicIndex)->GetComponent(i, 0), 0.5);
    EXPECT_EQ(pd->GetArray(names::Separatrices)->GetComponent(i, 0), 1);
    EXPECT_EQ(pd->GetArray(names::Manual)->GetComponent(i, 0), 0);
  }
  EXPECT_EQ(pd->GetArray(names::Manual)->GetComponent(4, 0), 1);
  EXPECT_NEAR(out->GetPoint(4)[2], 1.0, 0.01);
  EXPECT_EQ(FieldValue(out, names::NumberOfWedges), 4);
  EXPECT_EQ(FieldValue(out, names::IndexSum), 2);
  EXPECT_EQ(FieldValue(out, names::NumberOfRegions), 0);
  EXPECT_EQ(detector->GetOutput(1)->GetNumberOfPolys(), 0);
  auto* field =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray(names::UmbilicField));
  ASSERT_NE(field, nullptr);
  EXPECT_EQ(field->GetValue(0), "classical");

  // The thesis' method finds the same four.
  detector->SetDetection(vtkPQUmbilicDetector::BARYCENTRIC_SOLVE);
  detector->SetManualUmbilicsData(nullptr);
  detector->Update();
  EXPECT_EQ(detector->GetOutput(0)->GetNumberOfPoints(), 4);
}

TEST(vtkPQUmbilicDetector, RelativeFieldAndRegions)
{
  const double s = 1.5;
  const auto surface = testing::MakeEllipsoid(3 * s, 2 * s, s);
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(surface->Mesh(6000, 4)));
  vtkNew<vtkPQRelativeSphere> sphere;
  sphere->SetRepresentationToEllipsoid();
  sphere->SetAxes(3, 2, 1);
  vtkNew<vtkPQRelativeCurvature> relative;
  relative->SetInputConnection(curvature->GetOutputPort());
  relative->SetRelativeSphere(sphere);
  vtkNew<vtkPQUmbilicDetector> detector;
  detector->SetInputConnection(relative->GetOutputPort());
  // The jet fit's anisotropy error at the ellipsoid's sharp ends reaches 3% on this coarse
  // mesh (h k = 0.25 there): above the default threshold 0.02, which covers 96% of S.
  detector->SetRegionThreshold(0.05);
  detector->Update();
  ASSERT_EQ(detector->GetErrorCode(), 0u);
  // S = s R: one region over all of S, no isolated points.
  vtkPolyData* out = detector->GetOutput(0);
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
  EXPECT_EQ(FieldValue(out, names::NumberOfRegions), 1);
  EXPECT_EQ(FieldValue(out, names::IndexSum), 2);
  vtkPolyData* regions = detector->GetOutput(1);
  EXPECT_EQ(regions->GetNumberOfPolys(), curvature->GetOutput()->GetNumberOfPolys());
  ASSERT_NE(regions->GetCellData()->GetArray(names::RegionId), nullptr);
  ASSERT_NE(regions->GetCellData()->GetArray(names::FaceId), nullptr);

  // The classical field of the same input: four wedges.
  detector->SetRegionThreshold(0.02);
  detector->SetField(vtkPQUmbilicDetector::CLASSICAL);
  detector->Update();
  EXPECT_EQ(detector->GetOutput(0)->GetNumberOfPoints(), 4);

  // Rotating R re-runs only the relative and umbilic filters, and moves the umbilics.
  int curvatureRuns = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&curvatureRuns);
  counter->SetCallback(
    [](vtkObject*, unsigned long, void* runs, void*) { ++*static_cast<int*>(runs); });
  curvature->AddObserver(vtkCommand::EndEvent, counter);
  detector->SetField(vtkPQUmbilicDetector::AUTOMATIC);
  sphere->SetAxes(1.1, 1, 0.95);
  detector->Update();
  EXPECT_EQ(curvatureRuns, 0);
  EXPECT_EQ(FieldValue(detector->GetOutput(0), names::NumberOfWedges), 4);
}

TEST(vtkPQUmbilicDetector, ErrorsAndCancellation)
{
  vtkNew<vtkPQMessageCollector> messages;
  vtkNew<vtkPQUmbilicDetector> detector;
  detector->AddObserver(vtkCommand::ErrorEvent, messages);
  detector->SetInputData(testing::ToPolyData(testing::MakeSphere(1)->Mesh(500, 1)));
  detector->Update();
  EXPECT_EQ(detector->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(messages->GetErrorText().find("vtkPQCurvatureTensor"), std::string::npos);

  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(testing::MakeEllipsoid(3, 2, 1)->Mesh(4000, 2)));
  detector->SetInputConnection(curvature->GetOutputPort());
  detector->SetField(vtkPQUmbilicDetector::RELATIVE);
  detector->Update();
  EXPECT_EQ(detector->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(messages->GetErrorText().find("vtkPQRelativeCurvature"), std::string::npos);

  // Arrays without one tuple per point, and polygons that are not triangles, are bad input.
  vtkNew<vtkPolyData> broken;
  broken->DeepCopy(curvature->GetOutput());
  vtkDataArray* k = broken->GetPointData()->GetArray(names::PrincipalCurvatures);
  k->SetNumberOfTuples(k->GetNumberOfTuples() - 1);
  detector->SetInputData(broken);
  detector->SetField(vtkPQUmbilicDetector::CLASSICAL);
  detector->Update();
  EXPECT_EQ(detector->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  vtkNew<vtkPolyData> quads;
  quads->ShallowCopy(testing::MakeQuadGrid(6));
  vtkNew<vtkPolyData> withTensor;
  {
    vtkNew<vtkPQCurvatureTensor> tensor; // triangulates: put the quads back afterwards
    tensor->SetInputData(quads);
    tensor->Update();
    withTensor->DeepCopy(tensor->GetOutput());
    withTensor->SetPoints(quads->GetPoints());
    withTensor->SetPolys(quads->GetPolys());
  }
  detector->SetInputData(withTensor);
  detector->Update();
  EXPECT_EQ(detector->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(messages->GetErrorText().find("not 3"), std::string::npos) << messages->GetErrorText();

  detector->SetInputConnection(curvature->GetOutputPort());
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
  detector->AddObserver(vtkCommand::ProgressEvent, abort);
  detector->Update();
  EXPECT_EQ(detector->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::CancelledError));
  EXPECT_EQ(detector->GetOutput(0)->GetNumberOfPoints(), 0);
}

} // namespace
} // namespace pqmesh
