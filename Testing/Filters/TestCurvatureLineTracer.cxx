// vtkPQCurvatureLineTracer: DESIGN.md's arrays, closed lines, the umbilics and seeds ports, the
// relative field, errors and cancellation.
#include "AnalyticSurfaces.h"
#include "FilterTestSupport.h"
#include "VTKFixtures.h"

#include "vtkPQCurvatureLineTracer.h"
#include "vtkPQCurvatureTensor.h"
#include "vtkPQErrorCode.h"
#include "vtkPQMessageCollector.h"
#include "vtkPQQuadExtractor.h"
#include "vtkPQRelativeCurvature.h"
#include "vtkPQRelativeSphere.h"
#include "vtkPQUmbilicDetector.h"

#include <vtkCallbackCommand.h>
#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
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

TEST(vtkPQCurvatureLineTracer, TorusArraysAndClosedLines)
{
  const auto surface = testing::MakeTorus(4, 1);
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(surface->Mesh(12000, 3)));
  vtkNew<vtkPQCurvatureLineTracer> tracer;
  tracer->SetInputConnection(curvature->GetOutputPort());
  tracer->Update();
  ASSERT_EQ(tracer->GetErrorCode(), 0u);
  vtkPolyData* out = tracer->GetOutput();
  const vtkIdType lines = out->GetNumberOfLines();
  ASSERT_GT(lines, 20);
  EXPECT_EQ(
    FieldValue(out, "NumberOfFamily1Lines") + FieldValue(out, "NumberOfFamily2Lines"), lines);
  vtkCellData* cd = out->GetCellData();
  for (const char* name :
    { "Family", "Level", "Termination", "StartTermination", "Closed", "SeedType", "Length" })
  {
    ASSERT_NE(cd->GetArray(name), nullptr) << name;
    EXPECT_EQ(cd->GetArray(name)->GetNumberOfTuples(), lines) << name;
  }
  vtkDataArray* face = out->GetPointData()->GetArray("FaceId");
  ASSERT_NE(face, nullptr);
  EXPECT_EQ(face->GetNumberOfTuples(), out->GetNumberOfPoints());
  double range[2];
  face->GetRange(range);
  EXPECT_GE(range[0], 0);
  EXPECT_LT(range[1], curvature->GetOutput()->GetNumberOfPolys());
  // Every line on a torus closes: it repeats its first point id, no point twice otherwise.
  vtkCellArray* cells = out->GetLines();
  for (vtkIdType c = 0; c < lines; ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    cells->GetCellAtId(c, n, ids);
    EXPECT_EQ(cd->GetArray("Closed")->GetComponent(c, 0), 1);
    EXPECT_EQ(cd->GetArray("Termination")->GetComponent(c, 0), 6);
    ASSERT_GT(n, 3);
    EXPECT_EQ(ids[0], ids[n - 1]);
  }
  EXPECT_LT(FieldValue(out, "UncoveredFraction1"), 0.02);
  EXPECT_LT(FieldValue(out, "UncoveredFraction2"), 0.02);
  auto* field = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("LineField"));
  ASSERT_NE(field, nullptr);
  EXPECT_EQ(field->GetValue(0), "classical");

  // One family only, and a cap on the lines.
  tracer->SetFamilies(2);
  tracer->SetMaximumLines(3);
  tracer->Update();
  EXPECT_EQ(tracer->GetOutput()->GetNumberOfLines(), 3);
  EXPECT_EQ(FieldValue(tracer->GetOutput(), "NumberOfFamily1Lines"), 0);
}

TEST(vtkPQCurvatureLineTracer, RelativeLinesFromTheDetectorsUmbilicsAndUserSeeds)
{
  const auto surface = testing::MakeEllipsoid(3, 2, 1);
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(surface->Mesh(8000, 3)));
  vtkNew<vtkPQRelativeSphere> sphere;
  sphere->SetRepresentationToEllipsoid();
  sphere->SetAxes(1, 1.4, 0.8);
  vtkNew<vtkPQRelativeCurvature> relative;
  relative->SetInputConnection(curvature->GetOutputPort());
  relative->SetRelativeSphere(sphere);
  vtkNew<vtkPQUmbilicDetector> detector;
  detector->SetInputConnection(relative->GetOutputPort());
  vtkNew<vtkPQCurvatureLineTracer> tracer;
  tracer->SetInputConnection(relative->GetOutputPort());
  tracer->SetUmbilicsConnection(detector->GetOutputPort(0));
  tracer->Update();
  ASSERT_EQ(tracer->GetErrorCode(), 0u);
  vtkPolyData* out = tracer->GetOutput();
  auto* field = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("LineField"));
  ASSERT_NE(field, nullptr);
  EXPECT_EQ(field->GetValue(0), "relative");
  EXPECT_GT(FieldValue(out, "NumberOfFamily1Lines"), 5);
  EXPECT_GT(FieldValue(out, "NumberOfFamily2Lines"), 5);
  // Lines start on the separatrices of the detector's umbilics.
  vtkDataArray* seedType = out->GetCellData()->GetArray("SeedType");
  int separatrices = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfLines(); ++c)
  {
    separatrices += seedType->GetComponent(c, 0) == 0;
  }
  EXPECT_GE(separatrices, 2);

  // A user seed for family 1 only, with one line allowed: it passes through the seed.
  vtkNew<vtkPolyData> seeds;
  vtkNew<vtkPoints> where;
  where->InsertNextPoint(0.3, 1.2, 0.8);
  seeds->SetPoints(where);
  vtkNew<vtkIntArray> family;
  family->SetName("Family");
  family->InsertNextValue(1);
  seeds->GetPointData()->AddArray(family);
  tracer->SetSeedsData(seeds);
  tracer->SetInitialSeeds(vtkPQCurvatureLineTracer::ANISOTROPIC);
  tracer->SetMaximumLines(1);
  tracer->Update();
  ASSERT_EQ(tracer->GetOutput()->GetNumberOfLines(), 1);
  EXPECT_EQ(tracer->GetOutput()->GetCellData()->GetArray("Family")->GetComponent(0, 0), 1);
  EXPECT_EQ(tracer->GetOutput()->GetCellData()->GetArray("SeedType")->GetComponent(0, 0), 2);
}

// DirectionField SMOOTH on the thesis' figure 4.7 (a cylinder closed by a hemisphere): the
// smooth conjugate pair's lines, its singularities (output 2) and the field on the surface
// (output 1); the tensor field's lines beside it.
TEST(vtkPQCurvatureLineTracer, SmoothFieldCarriesTheCylindersLinesIntoTheCap)
{
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(testing::MakeCapsule(1, 3)->Mesh(6000, 5)));
  vtkNew<vtkPQCurvatureLineTracer> tracer;
  tracer->SetInputConnection(curvature->GetOutputPort());
  tracer->SetSpacing(0.25);
  tracer->Update();
  ASSERT_EQ(tracer->GetErrorCode(), 0u);
  EXPECT_EQ(tracer->GetOutput(1)->GetNumberOfPoints(), 0) << "TENSOR: no field output";
  EXPECT_EQ(tracer->GetOutput(2)->GetNumberOfPoints(), 0);
  const auto coverage = [](vtkPolyData* lines)
  { return FieldValue(lines, "UncoveredFraction1") + FieldValue(lines, "UncoveredFraction2"); };
  const auto capLines = [](vtkPolyData* lines)
  {
    int crossing = 0; // lines of family 1 that are circles in the cap: closed, above z = 0.3
    vtkDataArray* family = lines->GetCellData()->GetArray("Family");
    vtkDataArray* closed = lines->GetCellData()->GetArray("Closed");
    for (vtkIdType c = 0; c < lines->GetNumberOfLines(); ++c)
    {
      double p[3];
      lines->GetPoint(lines->GetCell(c)->GetPointId(0), p);
      crossing += family->GetComponent(c, 0) == 1 && closed->GetComponent(c, 0) == 1 && p[2] > 0.3;
    }
    return crossing;
  };
  vtkSmartPointer<vtkPolyData> tensorLines = vtkSmartPointer<vtkPolyData>::New();
  tensorLines->DeepCopy(tracer->GetOutput());

  tracer->SetDirectionField(vtkPQCurvatureLineTracer::SMOOTH);
  tracer->Update();
  ASSERT_EQ(tracer->GetErrorCode(), 0u);
  vtkPolyData* out = tracer->GetOutput();
  EXPECT_EQ(out->GetFieldData()->GetAbstractArray("DirectionField")->GetVariantValue(0).ToString(),
    "smooth");
  EXPECT_EQ(FieldValue(out, "FieldIndexSum"), 1.0);
  EXPECT_LE(FieldValue(out, "NumberOfFieldSingularities"), 2);
  EXPECT_GT(FieldValue(out, "FieldEnergy"), 0);
  EXPECT_GT(FieldValue(out, "MedianPairAngle"), 89);
  EXPECT_EQ(FieldValue(out, "NumberOfDegeneratePairs"), 0);
  vtkPolyData* field = tracer->GetOutput(1);
  const vtkIdType n = curvature->GetOutput()->GetNumberOfPoints();
  for (const char* name : { "LineDirection1", "LineDirection2", "LineFieldMagnitude",
         "LineFieldValid", "PrincipalCurvatures" })
  {
    vtkDataArray* array = field->GetPointData()->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), n) << name;
  }
  vtkPolyData* singularities = tracer->GetOutput(2);
  ASSERT_GE(singularities->GetNumberOfPoints(), 1);
  ASSERT_LE(singularities->GetNumberOfPoints(), 2);
  for (vtkIdType i = 0; i < singularities->GetNumberOfPoints(); ++i)
  {
    EXPECT_GT(singularities->GetPoint(i)[2], 0.8) << "near the pole";
  }
  EXPECT_NE(singularities->GetPointData()->GetArray("SeparatrixDirections"), nullptr);
  // The circles go on into the cap; the tensor field's noise there breaks them up.
  EXPECT_GT(capLines(out), capLines(tensorLines) + 3)
    << capLines(out) << " vs " << capLines(tensorLines);
  EXPECT_LT(coverage(out), 0.02) << "the smooth field covers the cap";
  EXPECT_GT(coverage(tensorLines), 0.1) << "the tensor field's lines stop in the cap";
  RecordProperty("SmoothCapCircles", capLines(out));
  RecordProperty("TensorCapCircles", capLines(tensorLines));
  RecordProperty("SmoothUncovered", std::to_string(coverage(out)));
  RecordProperty("TensorUncovered", std::to_string(coverage(tensorLines)));
  // The curvature's own arrays are not changed (output 1 is a copy with the field added).
  EXPECT_EQ(curvature->GetOutput()->GetPointData()->GetArray("LineDirection1"), nullptr);
}

// Domain CONFORMAL: the disc's lines traced in its conformal plane, with their (u, v); the quad
// extractor follows them into the plane by default; a closed surface falls back with a warning.
TEST(vtkPQCurvatureLineTracer, ConformalDomainAndTheExtractorFollowingIt)
{
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(testing::MakeSaddle(2, 1)->Mesh(3000, 4)));
  vtkNew<vtkPQCurvatureLineTracer> tracer;
  tracer->SetInputConnection(curvature->GetOutputPort());
  EXPECT_EQ(tracer->GetDomain(), vtkPQCurvatureLineTracer::SURFACE);
  tracer->SetDomain(vtkPQCurvatureLineTracer::CONFORMAL);
  tracer->Update();
  ASSERT_EQ(tracer->GetErrorCode(), 0u);
  vtkPolyData* lines = tracer->GetOutput();
  EXPECT_EQ(
    lines->GetFieldData()->GetAbstractArray("Domain")->GetVariantValue(0).ToString(), "conformal");
  ASSERT_GT(lines->GetNumberOfLines(), 10);
  vtkDataArray* uv = lines->GetPointData()->GetArray("ConformalCoordinates");
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(uv->GetNumberOfComponents(), 2);
  EXPECT_EQ(uv->GetNumberOfTuples(), lines->GetNumberOfPoints());
  EXPECT_LT(FieldValue(lines, "MeanAngleDistortion"), 1.05);
  EXPECT_GT(FieldValue(lines, "NumberOfSteps"), 100);

  vtkNew<vtkPQQuadExtractor> extractor;
  extractor->SetInputConnection(curvature->GetOutputPort());
  extractor->SetLinesConnection(tracer->GetOutputPort());
  EXPECT_EQ(extractor->GetDomain(), vtkPQQuadExtractor::AUTOMATIC);
  const auto domainOf = [](vtkPolyData* quads)
  { return quads->GetFieldData()->GetAbstractArray("Domain")->GetVariantValue(0).ToString(); };
  extractor->Update();
  ASSERT_EQ(extractor->GetErrorCode(), 0u);
  EXPECT_EQ(domainOf(extractor->GetOutput()), "conformal");
  EXPECT_EQ(FieldValue(extractor->GetOutput(), "TopologyMatches"), 1);
  const vtkIdType inPlane = extractor->GetOutput()->GetNumberOfPolys();
  extractor->SetDomain(vtkPQQuadExtractor::SURFACE);
  extractor->Update();
  EXPECT_EQ(domainOf(extractor->GetOutput()), "surface");
  EXPECT_NEAR(static_cast<double>(extractor->GetOutput()->GetNumberOfPolys()),
    static_cast<double>(inPlane), 0.05 * static_cast<double>(inPlane));

  // Not a disc: on the mesh, with a warning naming why.
  vtkNew<vtkPQMessageCollector> messages;
  messages->Watch(tracer);
  curvature->SetInputData(testing::ToPolyData(testing::MakeEllipsoid(1, 0.8, 0.6)->Mesh(2000, 1)));
  tracer->Update();
  ASSERT_EQ(tracer->GetErrorCode(), 0u);
  EXPECT_EQ(
    tracer->GetOutput()->GetFieldData()->GetAbstractArray("Domain")->GetVariantValue(0).ToString(),
    "surface");
  EXPECT_EQ(tracer->GetOutput()->GetPointData()->GetArray("ConformalCoordinates"), nullptr);
  ASSERT_EQ(messages->GetNumberOfWarnings(), 1);
  EXPECT_NE(messages->GetWarning(0).find("closed"), std::string::npos) << messages->GetWarning(0);
  // The extractor asked for the plane falls back the same way.
  messages->Watch(extractor);
  extractor->SetDomain(vtkPQQuadExtractor::CONFORMAL);
  extractor->Update();
  ASSERT_EQ(extractor->GetErrorCode(), 0u);
  EXPECT_EQ(domainOf(extractor->GetOutput()), "surface");
  EXPECT_EQ(messages->GetNumberOfWarnings(), 2);
}

TEST(vtkPQCurvatureLineTracer, ErrorsAndCancellation)
{
  vtkNew<vtkPQMessageCollector> messages;
  vtkNew<vtkPQCurvatureLineTracer> tracer;
  tracer->AddObserver(vtkCommand::ErrorEvent, messages);
  tracer->SetInputData(testing::ToPolyData(testing::MakeSphere(1)->Mesh(500, 1)));
  tracer->Update();
  EXPECT_EQ(tracer->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(messages->GetErrorText().find("vtkPQCurvatureTensor"), std::string::npos);

  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(testing::MakeEllipsoid(3, 2, 1)->Mesh(4000, 2)));
  tracer->SetInputConnection(curvature->GetOutputPort());
  tracer->SetField(vtkPQCurvatureLineTracer::RELATIVE);
  tracer->Update();
  EXPECT_EQ(tracer->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(messages->GetErrorText().find("vtkPQRelativeCurvature"), std::string::npos);

  // Umbilics that do not belong to this surface.
  tracer->SetField(vtkPQCurvatureLineTracer::AUTOMATIC);
  vtkNew<vtkPolyData> umbilics;
  vtkNew<vtkPoints> where;
  where->InsertNextPoint(0, 0, 1);
  umbilics->SetPoints(where);
  for (const auto& [name, components, value] : std::vector<std::tuple<const char*, int, double>>{
         { "FaceId", 1, 1e7 }, { "Separatrices", 1, 1 }, { "SeparatrixDirections", 9, 0 } })
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(1);
    array->Fill(value);
    umbilics->GetPointData()->AddArray(array);
  }
  tracer->SetUmbilicsData(umbilics);
  tracer->Update();
  EXPECT_EQ(tracer->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(messages->GetErrorText().find("FaceId"), std::string::npos) << messages->GetErrorText();
  tracer->SetUmbilicsData(nullptr);

  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
  tracer->AddObserver(vtkCommand::ProgressEvent, abort);
  tracer->Update();
  EXPECT_EQ(tracer->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::CancelledError));
  EXPECT_EQ(tracer->GetOutput()->GetNumberOfLines(), 0);
  tracer->SetDirectionField(vtkPQCurvatureLineTracer::SMOOTH);
  tracer->Update();
  EXPECT_EQ(tracer->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::CancelledError));
  EXPECT_EQ(tracer->GetOutput()->GetNumberOfLines(), 0);
  EXPECT_EQ(tracer->GetOutput(1)->GetNumberOfPoints(), 0);
}

} // namespace
} // namespace pqmesh
