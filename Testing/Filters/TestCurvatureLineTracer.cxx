// vtkPQCurvatureLineTracer: the arrays of Documentation/conventions.md, closed lines, the umbilics and seeds ports, the
// relative field, errors and cancellation.
#include "AnalyticSurfaces.h"

#include "FilterTestSupport.h"
#include "VTKFixtures.h"
#include "vtkPQArrayNames.h"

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
    FieldValue(out, names::NumberOfFamily1Lines) + FieldValue(out, names::NumberOfFamily2Lines),
    lines);
  vtkCellData* cd = out->GetCellData();
  for (const char* name : { names::Family, names::Level, names::Termination,
         names::StartTermination, names::Closed, names::SeedType, names::Length })
  {
    ASSERT_NE(cd->GetArray(name), nullptr) << name;
    EXPECT_EQ(cd->GetArray(name)->GetNumberOfTuples(), lines) << name;
  }
  vtkDataArray* face = out->GetPointData()->GetArray(names::FaceId);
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
    EXPECT_EQ(cd->GetArray(names::Closed)->GetComponent(c, 0), 1);
    EXPECT_EQ(cd->GetArray(names::Termination)->GetComponent(c, 0), 6);
    ASSERT_GT(n, 3);
    EXPECT_EQ(ids[0], ids[n - 1]);
  }
  EXPECT_LT(FieldValue(out, names::UncoveredFraction1), 0.02);
  EXPECT_LT(FieldValue(out, names::UncoveredFraction2), 0.02);
  auto* field =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray(names::LineField));
  ASSERT_NE(field, nullptr);
  EXPECT_EQ(field->GetValue(0), "classical");

  // One family only, and a cap on the lines.
  tracer->SetFamilies(2);
  tracer->SetMaximumLines(3);
  tracer->Update();
  EXPECT_EQ(tracer->GetOutput()->GetNumberOfLines(), 3);
  EXPECT_EQ(FieldValue(tracer->GetOutput(), names::NumberOfFamily1Lines), 0);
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
  auto* field =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray(names::LineField));
  ASSERT_NE(field, nullptr);
  EXPECT_EQ(field->GetValue(0), "relative");
  EXPECT_GT(FieldValue(out, names::NumberOfFamily1Lines), 5);
  EXPECT_GT(FieldValue(out, names::NumberOfFamily2Lines), 5);
  // Lines start on the separatrices of the detector's umbilics.
  vtkDataArray* seedType = out->GetCellData()->GetArray(names::SeedType);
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
  family->SetName(names::Family);
  family->InsertNextValue(1);
  seeds->GetPointData()->AddArray(family);
  tracer->SetSeedsData(seeds);
  tracer->SetInitialSeeds(vtkPQCurvatureLineTracer::ANISOTROPIC);
  tracer->SetMaximumLines(1);
  tracer->Update();
  ASSERT_EQ(tracer->GetOutput()->GetNumberOfLines(), 1);
  EXPECT_EQ(tracer->GetOutput()->GetCellData()->GetArray(names::Family)->GetComponent(0, 0), 1);
  EXPECT_EQ(tracer->GetOutput()->GetCellData()->GetArray(names::SeedType)->GetComponent(0, 0), 2);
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
  // TENSOR: output 1 is the surface, without a line field.
  EXPECT_EQ(tracer->GetOutput(1)->GetNumberOfPoints(), curvature->GetOutput()->GetNumberOfPoints());
  EXPECT_EQ(tracer->GetOutput(1)->GetPointData()->GetArray(names::LineDirection1), nullptr);
  EXPECT_EQ(tracer->GetOutput(2)->GetNumberOfPoints(), 0);
  const auto coverage = [](vtkPolyData* lines)
  {
    return FieldValue(lines, names::UncoveredFraction1) +
           FieldValue(lines, names::UncoveredFraction2);
  };
  const auto capLines = [](vtkPolyData* lines)
  {
    int crossing = 0; // lines of family 1 that are circles in the cap: closed, above z = 0.3
    vtkDataArray* family = lines->GetCellData()->GetArray(names::Family);
    vtkDataArray* closed = lines->GetCellData()->GetArray(names::Closed);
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
  EXPECT_EQ(
    out->GetFieldData()->GetAbstractArray(names::DirectionField)->GetVariantValue(0).ToString(),
    "smooth");
  EXPECT_EQ(FieldValue(out, names::FieldIndexSum), 1.0);
  EXPECT_LE(FieldValue(out, names::NumberOfFieldSingularities), 2);
  EXPECT_GT(FieldValue(out, names::FieldEnergy), 0);
  EXPECT_GT(FieldValue(out, names::MedianPairAngle), 89);
  EXPECT_EQ(FieldValue(out, names::NumberOfDegeneratePairs), 0);
  vtkPolyData* field = tracer->GetOutput(1);
  const vtkIdType n = curvature->GetOutput()->GetNumberOfPoints();
  for (const char* name : { names::LineDirection1, names::LineDirection2, names::LineFieldMagnitude,
         names::LineFieldValid, names::PrincipalCurvatures })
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
  EXPECT_NE(singularities->GetPointData()->GetArray(names::SeparatrixDirections), nullptr);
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
  EXPECT_EQ(curvature->GetOutput()->GetPointData()->GetArray(names::LineDirection1), nullptr);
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
  EXPECT_EQ(lines->GetFieldData()->GetAbstractArray(names::Domain)->GetVariantValue(0).ToString(),
    "conformal");
  ASSERT_GT(lines->GetNumberOfLines(), 10);
  vtkDataArray* uv = lines->GetPointData()->GetArray(names::ConformalCoordinates);
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(uv->GetNumberOfComponents(), 2);
  EXPECT_EQ(uv->GetNumberOfTuples(), lines->GetNumberOfPoints());
  EXPECT_LT(FieldValue(lines, names::MeanAngleDistortion), 1.05);
  EXPECT_GT(FieldValue(lines, names::NumberOfSteps), 100);

  vtkNew<vtkPQQuadExtractor> extractor;
  extractor->SetInputConnection(curvature->GetOutputPort());
  extractor->SetLinesConnection(tracer->GetOutputPort());
  EXPECT_EQ(extractor->GetDomain(), vtkPQQuadExtractor::AUTOMATIC);
  const auto domainOf = [](vtkPolyData* quads)
  { return quads->GetFieldData()->GetAbstractArray(names::Domain)->GetVariantValue(0).ToString(); };
  extractor->Update();
  ASSERT_EQ(extractor->GetErrorCode(), 0u);
  EXPECT_EQ(domainOf(extractor->GetOutput()), "conformal");
  EXPECT_EQ(FieldValue(extractor->GetOutput(), names::TopologyMatches), 1);
  const vtkIdType inPlane = extractor->GetOutput()->GetNumberOfPolys();
  // Connected to the tracer's output 1, the extractor takes the map the lines were traced in
  // (the surface's ConformalCoordinates) instead of solving it again: the same mesh.
  vtkPolyData* traced = tracer->GetOutput(1);
  vtkDataArray* map = traced->GetPointData()->GetArray(names::ConformalCoordinates);
  ASSERT_NE(map, nullptr);
  EXPECT_EQ(map->GetNumberOfTuples(), curvature->GetOutput()->GetNumberOfPoints());
  vtkNew<vtkPQQuadExtractor> following;
  following->SetInputConnection(tracer->GetOutputPort(1));
  following->SetLinesConnection(tracer->GetOutputPort());
  following->Update();
  ASSERT_EQ(following->GetErrorCode(), 0u);
  EXPECT_EQ(domainOf(following->GetOutput()), "conformal");
  EXPECT_EQ(following->GetOutput()->GetNumberOfPolys(), inPlane);
  EXPECT_EQ(
    following->GetOutput()->GetNumberOfPoints(), extractor->GetOutput()->GetNumberOfPoints());
  // The map a tracer finds on its input is the one it traces in (AUTOMATIC_DOMAIN too).
  vtkNew<vtkPQCurvatureLineTracer> retracer;
  retracer->SetInputConnection(tracer->GetOutputPort(1));
  retracer->SetDomain(vtkPQCurvatureLineTracer::AUTOMATIC_DOMAIN);
  retracer->Update();
  ASSERT_EQ(retracer->GetErrorCode(), 0u);
  EXPECT_EQ(retracer->GetOutput()->GetNumberOfPoints(), lines->GetNumberOfPoints());
  EXPECT_EQ(FieldValue(retracer->GetOutput(), names::NumberOfSteps),
    FieldValue(lines, names::NumberOfSteps));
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
  EXPECT_EQ(tracer->GetOutput()
              ->GetFieldData()
              ->GetAbstractArray(names::Domain)
              ->GetVariantValue(0)
              .ToString(),
    "surface");
  EXPECT_EQ(tracer->GetOutput()->GetPointData()->GetArray(names::ConformalCoordinates), nullptr);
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
  for (const auto& [name, components, value] :
    std::vector<std::tuple<const char*, int, double>>{ { names::FaceId, 1, 1e7 },
      { names::Separatrices, 1, 1 }, { names::SeparatrixDirections, 9, 0 } })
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
  EXPECT_NE(messages->GetErrorText().find(names::FaceId), std::string::npos)
    << messages->GetErrorText();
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
