// vtkPQCurvatureTensor: the arrays of Documentation/conventions.md with the core's values, the
// tensor's packing, field data, errors for bad input, orientation, polygons, threads and progress.
#include "AnalyticSurfaces.h"

#include "BadMeshes.h"
#include "VTKFixtures.h"
#include "vtkPQArrayNames.h"

#include "vtkPQCurvatureTensor.h"
#include "vtkPQErrorCode.h"
#include "vtkPQMessageCollector.h"

#include "Support/Parallel.h"

#include <vtkCallbackCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkReverseSense.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <sstream>

namespace pqmesh
{
namespace
{

vtkSmartPointer<vtkPolyData> Estimate(
  vtkPolyData* input, int method = vtkPQCurvatureTensor::JET_FIT)
{
  vtkNew<vtkPQCurvatureTensor> filter;
  filter->SetInputData(input);
  filter->SetMethod(method);
  filter->SetRadiusFactor(3);
  filter->Update();
  EXPECT_EQ(filter->GetErrorCode(), 0u);
  return filter->GetOutput();
}

Eigen::Vector3d Tuple3(vtkDataArray* array, vtkIdType i)
{
  double t[3];
  array->GetTuple(i, t);
  return { t[0], t[1], t[2] };
}

TEST(vtkPQCurvatureTensor, EllipsoidArraysAgreeWithTheTruth)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  const vtkSmartPointer<vtkPolyData> input = testing::ToPolyData(ellipsoid->Mesh(6000));
  for (int method : { vtkPQCurvatureTensor::JET_FIT, vtkPQCurvatureTensor::FACE_TENSORS,
         vtkPQCurvatureTensor::INTEGRAL_INVARIANTS })
  {
    SCOPED_TRACE(method);
    const vtkSmartPointer<vtkPolyData> out = Estimate(input, method);
    ASSERT_EQ(out->GetNumberOfPoints(), input->GetNumberOfPoints());
    vtkPointData* pd = out->GetPointData();
    const struct
    {
      const char* Name;
      int Components;
    } arrays[] = { { names::Normals, 3 }, { names::PrincipalCurvatures, 2 },
      { names::PrincipalDirection1, 3 }, { names::PrincipalDirection2, 3 },
      { names::CurvatureTensor, 6 }, { names::CurvatureValid, 1 }, { names::CurvatureFlags, 1 },
      { names::CurvatureDiagnostic, 1 } };
    for (const auto& expected : arrays)
    {
      vtkDataArray* array = pd->GetArray(expected.Name);
      ASSERT_NE(array, nullptr) << expected.Name;
      EXPECT_EQ(array->GetNumberOfComponents(), expected.Components) << expected.Name;
      EXPECT_EQ(array->GetNumberOfTuples(), out->GetNumberOfPoints()) << expected.Name;
    }
    EXPECT_EQ(pd->GetNormals(), pd->GetArray(names::Normals));
    vtkDataArray* k = pd->GetArray(names::PrincipalCurvatures);
    vtkDataArray* e1 = pd->GetArray(names::PrincipalDirection1);
    vtkDataArray* e2 = pd->GetArray(names::PrincipalDirection2);
    vtkDataArray* normals = pd->GetArray(names::Normals);
    vtkDataArray* tensor = pd->GetArray(names::CurvatureTensor);
    double worst = 0;
    for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
    {
      double p[3];
      out->GetPoint(v, p);
      const testing::SurfaceTruth truth = ellipsoid->TruthAt({ p[0], p[1], p[2] });
      const double k1 = k->GetComponent(v, 0), k2 = k->GetComponent(v, 1);
      ASSERT_GE(k1, k2);
      worst = std::max(worst, (std::abs(k1 - truth.K1) + std::abs(k2 - truth.K2)) /
                                (std::abs(truth.K1) + std::abs(truth.K2)));
      const Eigen::Vector3d n = Tuple3(normals, v);
      EXPECT_GT(n.dot(truth.Normal), 0.99);
      // The packed tensor is k1 e1 e1^T + k2 e2 e2^T.
      const Eigen::Vector3d d1 = Tuple3(e1, v), d2 = Tuple3(e2, v);
      const Eigen::Matrix3d t = k1 * d1 * d1.transpose() + k2 * d2 * d2.transpose();
      const double packed[6] = { t(0, 0), t(1, 1), t(2, 2), t(0, 1), t(1, 2), t(0, 2) };
      for (int c = 0; c < 6; ++c)
      {
        ASSERT_NEAR(tensor->GetComponent(v, c), packed[c], 1e-12) << "vertex " << v;
      }
    }
    // Loose: the accuracy bars are in the core's accuracy tests; here the wiring is checked.
    EXPECT_LT(worst, 0.5);

    vtkFieldData* fd = out->GetFieldData();
    auto* methodName = vtkStringArray::SafeDownCast(fd->GetAbstractArray(names::CurvatureMethod));
    ASSERT_NE(methodName, nullptr);
    EXPECT_EQ(methodName->GetValue(0), method == vtkPQCurvatureTensor::JET_FIT        ? "jet"
                                       : method == vtkPQCurvatureTensor::FACE_TENSORS ? "face"
                                                                                      : "ii");
    vtkDataArray* range = fd->GetArray(names::CurvatureRange);
    ASSERT_NE(range, nullptr);
    ASSERT_EQ(range->GetNumberOfTuples(), 4);
    double k1Range[2], k2Range[2];
    k->GetRange(k1Range, 0);
    k->GetRange(k2Range, 1);
    EXPECT_EQ(range->GetComponent(0, 0), k1Range[0]);
    EXPECT_EQ(range->GetComponent(1, 0), k1Range[1]);
    EXPECT_EQ(range->GetComponent(2, 0), k2Range[0]);
    EXPECT_EQ(range->GetComponent(3, 0), k2Range[1]);
    EXPECT_EQ(fd->GetArray(names::NumberOfInvalidCurvatures)->GetTuple1(0), 0);
  }
}

TEST(vtkPQCurvatureTensor, OrientationSetsTheSigns)
{
  // A closed component faces outward whatever its faces say: the sphere stays positive.
  const auto sphere = testing::MakeSphere(2);
  const vtkSmartPointer<vtkPolyData> input = testing::ToPolyData(sphere->Mesh(3000));
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(input);
  reverse->ReverseCellsOn();
  reverse->Update();
  const vtkSmartPointer<vtkPolyData> outward = Estimate(reverse->GetOutput());
  vtkDataArray* k = outward->GetPointData()->GetArray(names::PrincipalCurvatures);
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    EXPECT_NEAR(k->GetComponent(v, 0), 0.5, 0.02);
    EXPECT_NEAR(k->GetComponent(v, 1), 0.5, 0.02);
  }

  // An open one keeps its faces' orientation: reversing them negates and swaps k1, k2.
  const auto saddle = testing::MakeSaddle(1.0, 0.8);
  const vtkSmartPointer<vtkPolyData> open = testing::ToPolyData(saddle->Mesh(3000));
  reverse->SetInputData(open);
  reverse->Update();
  const vtkSmartPointer<vtkPolyData> up = Estimate(open);
  const vtkSmartPointer<vtkPolyData> down = Estimate(reverse->GetOutput());
  vtkDataArray* kUp = up->GetPointData()->GetArray(names::PrincipalCurvatures);
  vtkDataArray* kDown = down->GetPointData()->GetArray(names::PrincipalCurvatures);
  for (vtkIdType v = 0; v < open->GetNumberOfPoints(); ++v)
  {
    ASSERT_NEAR(kDown->GetComponent(v, 0), -kUp->GetComponent(v, 1), 1e-9) << v;
    ASSERT_NEAR(kDown->GetComponent(v, 1), -kUp->GetComponent(v, 0), 1e-9) << v;
  }
}

TEST(vtkPQCurvatureTensor, QuadsAreTriangulated)
{
  // MakeQuadGrid is the hyperbolic paraboloid z = c x y; the cubic jet recovers a quadric.
  const int n = 8;
  const double c = 0.1 / n;
  vtkNew<vtkPQCurvatureTensor> filter;
  vtkNew<vtkPQMessageCollector> messages;
  messages->Watch(filter);
  filter->SetInputData(testing::MakeQuadGrid(n));
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  EXPECT_EQ(out->GetNumberOfPolys(), 2 * n * n);
  // The validator's warning is passed on.
  ASSERT_EQ(messages->GetNumberOfWarnings(), 1);
  EXPECT_NE(messages->GetWarning(0).find("polygons-triangulated"), std::string::npos);
  vtkDataArray* k = out->GetPointData()->GetArray(names::PrincipalCurvatures);
  vtkDataArray* flags = out->GetPointData()->GetArray(names::CurvatureFlags);
  int boundary = 0;
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    double p[3];
    out->GetPoint(v, p);
    // Faces run counter-clockwise seen from +z, so the normals point up: H = c^3 x y / W^3,
    // K = -c^2 / W^4 with W^2 = 1 + c^2 (x^2 + y^2).
    const double w2 = 1 + c * c * (p[0] * p[0] + p[1] * p[1]);
    const double mean = c * c * c * p[0] * p[1] / std::pow(w2, 1.5);
    const double gauss = -c * c / (w2 * w2);
    const double root = std::sqrt(mean * mean - gauss);
    EXPECT_NEAR(k->GetComponent(v, 0), mean + root, 1e-3 * c) << v;
    EXPECT_NEAR(k->GetComponent(v, 1), mean - root, 1e-3 * c) << v;
    boundary += static_cast<int>(flags->GetTuple1(v)) & 1;
  }
  EXPECT_EQ(boundary, 4 * n);
}

TEST(vtkPQCurvatureTensor, ResultDoesNotDependOnTheThreads)
{
  const auto torus = testing::MakeTorus(2, 0.75);
  const vtkSmartPointer<vtkPolyData> input = testing::ToPolyData(torus->Mesh(4000));
  for (int method : { vtkPQCurvatureTensor::JET_FIT, vtkPQCurvatureTensor::FACE_TENSORS,
         vtkPQCurvatureTensor::INTEGRAL_INVARIANTS })
  {
    SetThreadCount(1);
    const vtkSmartPointer<vtkPolyData> one = Estimate(input, method);
    SetThreadCount(0);
    const vtkSmartPointer<vtkPolyData> all = Estimate(input, method);
    for (const char* name :
      { names::PrincipalCurvatures, names::PrincipalDirection1, names::CurvatureTensor })
    {
      vtkDataArray* a = one->GetPointData()->GetArray(name);
      vtkDataArray* b = all->GetPointData()->GetArray(name);
      for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
      {
        ASSERT_EQ(a->GetComponent(i / a->GetNumberOfComponents(), i % a->GetNumberOfComponents()),
          b->GetComponent(i / b->GetNumberOfComponents(), i % b->GetNumberOfComponents()))
          << name << " method " << method;
      }
    }
  }
}

TEST(vtkPQCurvatureTensor, ProgressRunsFromZeroToOne)
{
  const auto sphere = testing::MakeSphere(1);
  vtkNew<vtkPQCurvatureTensor> filter;
  filter->SetInputData(testing::ToPolyData(sphere->Mesh(20000)));
  std::vector<double> seen;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&seen);
  progress->SetCallback(
    [](vtkObject* caller, unsigned long, void* data, void*)
    {
      static_cast<std::vector<double>*>(data)->push_back(
        static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  filter->Update();
  ASSERT_GE(seen.size(), 3u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
}

TEST(vtkPQCurvatureTensor, AbortIsACancelledErrorWithoutOutput)
{
  vtkNew<vtkPQCurvatureTensor> filter;
  filter->SetInputData(testing::ToPolyData(testing::MakeTorus(2, 0.75)->Mesh(20000, 2)));
  filter->SetMethodToIntegralInvariants();
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  filter->Update();
  EXPECT_EQ(filter->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::CancelledError));
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(vtkPQCurvatureTensor, PrintSelfListsTheOptions)
{
  vtkNew<vtkPQCurvatureTensor> filter;
  EXPECT_EQ(filter->GetMethod(), vtkPQCurvatureTensor::AUTOMATIC) << "the default";
  filter->SetMethodToIntegralInvariants();
  filter->SetIntegralInvariantDomainToBall();
  filter->SetRadius(0.25);
  std::ostringstream out;
  filter->Print(out);
  for (const char* text : { "Method: INTEGRAL_INVARIANTS", "JetDegree: 3", "JetRings: 2",
         "Radius: 0.25", "RadiusFactor: 3", "IntegralInvariantDomain: BALL", "PatchDegree: 3",
         "FrameDegree: 0", "Scales: 1", "ScaleConfidence: 2", "SmoothingIterations: 0" })
  {
    EXPECT_NE(out.str().find(text), std::string::npos) << text;
  }
  // Clamped setters.
  filter->SetJetDegree(7);
  EXPECT_EQ(filter->GetJetDegree(), 3);
  filter->SetMethod(42);
  EXPECT_EQ(filter->GetMethod(), vtkPQCurvatureTensor::AUTOMATIC);
  filter->SetFrameDegree(7);
  EXPECT_EQ(filter->GetFrameDegree(), 4);
  filter->SetPatchDegree(9);
  EXPECT_EQ(filter->GetPatchDegree(), 4);
}

} // namespace
} // namespace pqmesh
