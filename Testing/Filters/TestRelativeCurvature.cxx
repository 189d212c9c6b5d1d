// vtkPQRelativeSphere and vtkPQRelativeCurvature: the arrays of Documentation/conventions.md, S = s·R through the
// whole pipeline, the unit sphere giving back stage 1, updates that do not recompute stage 1,
// and errors for input without a curvature tensor or an impossible sphere.
#include "AnalyticSurfaces.h"

#include "VTKFixtures.h"
#include "vtkPQArrayNames.h"

#include "Relative/RelativeSphere.h"
#include "Relative/SphericalHarmonics.h"
#include "vtkPQCurvatureTensor.h"
#include "vtkPQErrorCode.h"
#include "vtkPQMessageCollector.h"
#include "vtkPQRelativeCurvature.h"
#include "vtkPQRelativeSphere.h"

#include <vtkCallbackCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace pqmesh
{
namespace
{

double Median(std::vector<double> values)
{
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

TEST(vtkPQRelativeCurvature, ScaledSphereIsRelativelyUmbilicAndOnlyThisFilterUpdates)
{
  const double s = 2.0;
  const auto surface = testing::MakeEllipsoid(3 * s, 2 * s, s);
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(surface->Mesh(6000, 3)));
  int curvatureRuns = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&curvatureRuns);
  counter->SetCallback(
    [](vtkObject*, unsigned long, void* runs, void*) { ++*static_cast<int*>(runs); });
  curvature->AddObserver(vtkCommand::EndEvent, counter);

  vtkNew<vtkPQRelativeSphere> sphere;
  sphere->SetRepresentationToEllipsoid();
  sphere->SetAxes(3, 2, 1);
  vtkNew<vtkPQRelativeCurvature> relative;
  relative->SetInputConnection(curvature->GetOutputPort());
  relative->SetRelativeSphere(sphere);
  relative->Update();
  ASSERT_EQ(relative->GetErrorCode(), 0u);
  vtkPolyData* output = relative->GetOutput();
  vtkPointData* pd = output->GetPointData();
  for (const auto& [name, components] :
    std::vector<std::pair<const char*, int>>{ { names::RelativeCurvatures, 2 },
      { names::RelativeDirection1, 3 }, { names::RelativeDirection2, 3 },
      { names::RelativeGaussImage, 3 }, { names::RelativeAngle, 1 }, { names::RelativeValid, 1 } })
  {
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
    EXPECT_EQ(pd->GetArray(name)->GetNumberOfComponents(), components) << name;
    EXPECT_EQ(pd->GetArray(name)->GetNumberOfTuples(), output->GetNumberOfPoints()) << name;
  }
  EXPECT_NE(pd->GetArray(names::PrincipalCurvatures), nullptr) << "stage 1's arrays are kept";
  vtkDataArray* k = pd->GetArray(names::RelativeCurvatures);
  std::vector<double> errors;
  for (vtkIdType i = 0; i < k->GetNumberOfTuples(); ++i)
  {
    errors.push_back(std::abs(k->GetComponent(i, 0) * s - 1));
    errors.push_back(std::abs(k->GetComponent(i, 1) * s - 1));
  }
  EXPECT_LT(Median(errors), 0.01);
  vtkFieldData* fd = output->GetFieldData();
  EXPECT_EQ(vtkStringArray::SafeDownCast(fd->GetAbstractArray(names::RelativeSphere))->GetValue(0),
    "ellipsoid 3, 2, 1");
  EXPECT_EQ(fd->GetArray(names::NumberOfNonConvexNormals)->GetTuple1(0), 0);
  EXPECT_LT(fd->GetArray(names::SmallestRelativeAngle)->GetTuple1(0), 90);
  EXPECT_GT(fd->GetArray(names::MaximumRadiusRatio)->GetTuple1(0), 8.8); // 9 at (0, ±2, 0)
  EXPECT_GE(fd->GetArray(names::SmallestRelativeAngle)->GetTuple1(0),
    fd->GetArray(names::MinimumAngleBound)->GetTuple1(0) - 0.5);
  EXPECT_EQ(curvatureRuns, 1);

  // Changing R updates the relative tensor, not stage 1.
  const double before = k->GetComponent(0, 0);
  sphere->SetRotationAngles(0, 0, 40);
  relative->Update();
  EXPECT_EQ(curvatureRuns, 1);
  EXPECT_NE(
    relative->GetOutput()->GetPointData()->GetArray(names::RelativeCurvatures)->GetComponent(0, 0),
    before);
  EXPECT_NE(vtkStringArray::SafeDownCast(
              relative->GetOutput()->GetFieldData()->GetAbstractArray(names::RelativeSphere))
              ->GetValue(0)
              .find("rotated 0, 0, 40"),
    std::string::npos);
}

TEST(vtkPQRelativeCurvature, WithoutASphereItIsTheClassicalTensor)
{
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(testing::MakeTorus(2, 0.75)->Mesh(3000, 4)));
  vtkNew<vtkPQRelativeCurvature> relative;
  relative->SetInputConnection(curvature->GetOutputPort());
  relative->Update();
  ASSERT_EQ(relative->GetErrorCode(), 0u);
  vtkPointData* pd = relative->GetOutput()->GetPointData();
  vtkDataArray* classical = pd->GetArray(names::PrincipalCurvatures);
  vtkDataArray* k = pd->GetArray(names::RelativeCurvatures);
  for (vtkIdType i = 0; i < k->GetNumberOfTuples(); ++i)
  {
    EXPECT_NEAR(k->GetComponent(i, 0), classical->GetComponent(i, 0), 1e-12);
    EXPECT_NEAR(k->GetComponent(i, 1), classical->GetComponent(i, 1), 1e-12);
    EXPECT_NEAR(pd->GetArray(names::RelativeAngle)->GetTuple1(i), 90, 1e-6);
  }
}

TEST(vtkPQRelativeCurvature, MissingTensorAndImpossibleSphereAreErrors)
{
  vtkNew<vtkPQRelativeCurvature> relative;
  vtkNew<vtkPQMessageCollector> messages;
  messages->Watch(relative);
  relative->SetInputData(testing::ToPolyData(testing::MakeSphere(1)->Mesh(500, 1)));
  relative->Update();
  EXPECT_EQ(relative->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(messages->GetErrorText().find("run vtkPQCurvatureTensor first"), std::string::npos)
    << messages->GetErrorText();

  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(testing::MakeSphere(1)->Mesh(500, 1)));
  vtkNew<vtkPQRelativeSphere> sphere;
  sphere->SetRepresentationToSuperellipsoid();
  sphere->SetExponent(0.5);
  vtkNew<vtkPQRelativeCurvature> bad;
  vtkNew<vtkPQMessageCollector> badMessages;
  badMessages->Watch(bad);
  bad->SetInputConnection(curvature->GetOutputPort());
  bad->SetRelativeSphere(sphere);
  bad->Update();
  EXPECT_EQ(bad->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(badMessages->GetErrorText().find("exponent"), std::string::npos)
    << badMessages->GetErrorText();
}

TEST(vtkPQRelativeSphere, PrintSelfAndDescribe)
{
  vtkNew<vtkPQRelativeSphere> sphere;
  EXPECT_EQ(sphere->Describe(), "sphere 1");
  sphere->SetRepresentationToSuperellipsoid();
  sphere->SetAxes(2, 0.7, 1.4);
  EXPECT_EQ(sphere->Describe(), "superellipsoid 2, 0.7, 1.4, 2.5");
  std::ostringstream out;
  sphere->Print(out);
  for (const char* text : { "Representation: SUPERELLIPSOID", "Axes: 2, 0.7, 1.4", "Exponent: 2.5",
         "RotationAngles: 0, 0, 0" })
  {
    EXPECT_NE(out.str().find(text), std::string::npos) << text;
  }
  sphere->SetRepresentation(9);
  EXPECT_EQ(sphere->GetRepresentation(), vtkPQRelativeSphere::MESH);
}

TEST(vtkPQRelativeSphere, SphericalHarmonicsAndMeshRepresentations)
{
  // S = 2 E for E the ellipsoid (2, 1.5, 1): R as coefficients (E fitted at degree 20), as E's
  // mesh, and as the analytic E fitted on the fly (FitDegree) all give k1R, k2R near 1/2.
  const auto ellipsoid = testing::MakeEllipsoid(2, 1.5, 1);
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(testing::MakeEllipsoid(4, 3, 2)->Mesh(3000, 2)));
  vtkNew<vtkPQRelativeSphere> sphere;
  vtkNew<vtkPQRelativeCurvature> relative;
  relative->SetInputConnection(curvature->GetOutputPort());
  relative->SetRelativeSphere(sphere);
  auto medianK = [&]
  {
    relative->Update();
    EXPECT_EQ(relative->GetErrorCode(), 0u) << sphere->Describe();
    vtkDataArray* k = relative->GetOutput()->GetPointData()->GetArray(names::RelativeCurvatures);
    std::vector<double> values;
    for (vtkIdType v = 0; v < k->GetNumberOfTuples(); ++v)
    {
      values.push_back(k->GetComponent(v, 0));
      values.push_back(k->GetComponent(v, 1));
    }
    return Median(values);
  };
  const SphericalHarmonicCoefficients fitted =
    FitSphericalHarmonics(*RelativeSphere::Ellipsoid(2, 1.5, 1), 20);
  vtkNew<vtkDoubleArray> coefficients;
  for (Eigen::Index i = 0; i < fitted.Values.size(); ++i)
  {
    coefficients->InsertNextValue(fitted.Values(i));
  }
  sphere->SetRepresentationToSphericalHarmonics();
  sphere->SetCoefficients(coefficients);
  EXPECT_NEAR(medianK(), 0.5, 0.005);
  EXPECT_EQ(sphere->Describe(), "spherical harmonics (441 coefficients)");
  coefficients->SetValue(0, 2 * coefficients->GetValue(0)); // a bigger R
  coefficients->Modified();                                 // (VTK arrays need it)
  EXPECT_GT(medianK(), 0.8) << "R bigger: relative curvatures bigger";

  sphere->SetRepresentationToMesh();
  vtkSmartPointer<vtkPolyData> mesh = testing::ToPolyData(ellipsoid->Mesh(4000, 3));
  sphere->SetMesh(mesh);
  EXPECT_NEAR(medianK(), 0.5, 0.01);
  sphere->SetRotationAngles(0, 0, 90); // rotated: the cached mesh R is reused
  EXPECT_GT(std::abs(medianK() - 0.5), 0.02);

  sphere->SetRepresentationToEllipsoid();
  sphere->SetAxes(2, 1.5, 1);
  sphere->SetRotationAngles(0, 0, 0);
  sphere->SetFitDegree(20);
  EXPECT_NEAR(medianK(), 0.5, 0.005);
  EXPECT_EQ(sphere->Describe(), "ellipsoid 2, 1.5, 1 fitted at degree 20");

  // Wrong coefficient counts and a non-convex mesh are errors with their code.
  vtkNew<vtkPQMessageCollector> messages;
  messages->Watch(relative);
  coefficients->SetNumberOfValues(5);
  sphere->SetRepresentationToSphericalHarmonics();
  relative->Update();
  EXPECT_EQ(relative->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  sphere->SetRepresentationToMesh();
  sphere->SetMesh(testing::ToPolyData(testing::MakeTorus(2, 0.75)->Mesh(1500, 3)));
  relative->Update();
  EXPECT_EQ(relative->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::NumericalError));
  EXPECT_NE(messages->GetErrorText().find("not strictly convex"), std::string::npos)
    << messages->GetErrorText();
}

} // namespace
} // namespace pqmesh
