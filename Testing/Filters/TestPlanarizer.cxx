// vtkPQPlanarizer: the stage-5 pipeline planarized (the arrays of Documentation/conventions.md, the
// summary and the history in field data, the user mask of fixed vertices, arrays passed through)
// and errors.
#include "AnalyticSurfaces.h"

#include "FilterTestSupport.h"
#include "VTKFixtures.h"
#include "vtkPQArrayNames.h"

#include "vtkPQCurvatureLineTracer.h"
#include "vtkPQCurvatureTensor.h"
#include "vtkPQErrorCode.h"
#include "vtkPQMessageCollector.h"
#include "vtkPQPlanarizer.h"
#include "vtkPQQuadExtractor.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace pqmesh
{
namespace
{

using testing::FieldValue;

TEST(vtkPQPlanarizer, TorusQuadsBecomePlanarNearTheSurface)
{
  const auto surface = testing::MakeTorus(4, 1);
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(surface->Mesh(12000, 3)));
  vtkNew<vtkPQCurvatureLineTracer> tracer;
  tracer->SetInputConnection(curvature->GetOutputPort());
  vtkNew<vtkPQQuadExtractor> extractor;
  extractor->SetInputConnection(curvature->GetOutputPort());
  extractor->SetLinesConnection(tracer->GetOutputPort());
  for (const int solver : { vtkPQPlanarizer::SQP, vtkPQPlanarizer::PENALTY })
  {
    vtkNew<vtkPQPlanarizer> planarizer;
    planarizer->SetInputConnection(extractor->GetOutputPort());
    planarizer->SetReferenceConnection(curvature->GetOutputPort());
    planarizer->SetSolver(solver);
    planarizer->Update();
    ASSERT_EQ(planarizer->GetErrorCode(), 0u);
    vtkPolyData* quads = extractor->GetOutput();
    vtkPolyData* out = planarizer->GetOutput();
    ASSERT_EQ(out->GetNumberOfPolys(), quads->GetNumberOfPolys());
    ASSERT_EQ(out->GetNumberOfPoints(), quads->GetNumberOfPoints());
    EXPECT_EQ(FieldValue(out, names::Converged), 1);
    EXPECT_LE(FieldValue(out, names::MaxPlanarity), 1e-3);
    EXPECT_LT(FieldValue(out, names::MaxPlanarity), FieldValue(quads, names::MaxPlanarity));
    EXPECT_LE(
      FieldValue(out, names::MaxCloseness), 5e-3 * FieldValue(out, names::ReferenceDiagonal));
    EXPECT_LE(
      FieldValue(out, names::MeanCloseness), 1e-3 * FieldValue(out, names::ReferenceDiagonal));
    EXPECT_EQ(FieldValue(out, names::QuadFraction), 1.0);
    // Per-face and per-vertex arrays, stage 5's labels passed through, FaceId dropped.
    vtkDataArray* planarity = out->GetCellData()->GetArray(names::Planarity);
    ASSERT_NE(planarity, nullptr);
    EXPECT_LE(planarity->GetRange()[1], 1e-3);
    ASSERT_NE(out->GetCellData()->GetArray(names::AngleDefect), nullptr);
    vtkDataArray* corners = out->GetCellData()->GetArray(names::MinimumCornerAngle);
    ASSERT_NE(corners, nullptr);
    EXPECT_DOUBLE_EQ(corners->GetRange()[0], FieldValue(out, names::MinCornerAngle));
    for (const char* name : { names::Displacement, names::Closeness })
    {
      vtkDataArray* array = out->GetPointData()->GetArray(name);
      ASSERT_NE(array, nullptr) << name;
      EXPECT_EQ(array->GetNumberOfTuples(), out->GetNumberOfPoints());
      EXPECT_GE(array->GetRange()[0], 0.0);
    }
    EXPECT_GT(out->GetPointData()->GetArray(names::Displacement)->GetRange()[1], 0.0);
    EXPECT_NE(out->GetPointData()->GetArray(names::VertexKind), nullptr);
    EXPECT_NE(out->GetPointData()->GetArray(names::LineIds), nullptr);
    EXPECT_EQ(out->GetPointData()->GetArray(names::FaceId), nullptr);
    // The history starts at the input and ends at the output.
    vtkDataArray* history = out->GetFieldData()->GetArray(names::HistoryMaxPlanarity);
    ASSERT_NE(history, nullptr);
    EXPECT_EQ(history->GetNumberOfTuples(), FieldValue(out, names::Iterations) + 1);
    EXPECT_DOUBLE_EQ(history->GetComponent(0, 0), FieldValue(quads, names::MaxPlanarity));
    EXPECT_LE(history->GetComponent(history->GetNumberOfTuples() - 1, 0), 1e-3);
    std::ostringstream print;
    planarizer->Print(print);
    EXPECT_NE(print.str().find("Solver: "), std::string::npos);
  }
}

TEST(vtkPQPlanarizer, MaskedVerticesStayAndBadInputIsReported)
{
  const auto surface = testing::MakeTorus(4, 1);
  vtkSmartPointer<vtkPolyData> mesh = testing::ToPolyData(surface->Mesh(4000, 3));
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(mesh);
  vtkNew<vtkPQCurvatureLineTracer> tracer;
  tracer->SetInputConnection(curvature->GetOutputPort());
  vtkNew<vtkPQQuadExtractor> extractor;
  extractor->SetInputConnection(curvature->GetOutputPort());
  extractor->SetLinesConnection(tracer->GetOutputPort());
  extractor->Update();
  vtkNew<vtkPolyData> quads;
  quads->DeepCopy(extractor->GetOutput());
  vtkNew<vtkIntArray> fixed;
  fixed->SetName(names::Fixed);
  fixed->SetNumberOfTuples(quads->GetNumberOfPoints());
  for (vtkIdType v = 0; v < quads->GetNumberOfPoints(); ++v)
  {
    fixed->SetValue(v, v % 7 == 0 ? 1 : 0);
  }
  quads->GetPointData()->AddArray(fixed);
  vtkNew<vtkPQPlanarizer> planarizer;
  planarizer->SetInputData(quads);
  planarizer->SetReferenceData(mesh);
  planarizer->Update();
  ASSERT_EQ(planarizer->GetErrorCode(), 0u);
  vtkPolyData* out = planarizer->GetOutput();
  EXPECT_EQ(FieldValue(out, names::NumberOfFixedVertices), (quads->GetNumberOfPoints() + 6) / 7);
  for (vtkIdType v = 0; v < quads->GetNumberOfPoints(); v += 7)
  {
    double before[3], after[3];
    quads->GetPoint(v, before);
    out->GetPoint(v, after);
    EXPECT_EQ(before[0], after[0]);
    EXPECT_EQ(before[1], after[1]);
    EXPECT_EQ(before[2], after[2]);
  }

  vtkNew<vtkPQMessageCollector> messages;
  planarizer->AddObserver(vtkCommand::ErrorEvent, messages);
  // A mask with the wrong number of values.
  fixed->SetNumberOfTuples(quads->GetNumberOfPoints() - 1);
  planarizer->Modified();
  planarizer->Update();
  EXPECT_EQ(planarizer->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(messages->GetErrorText().find(names::Fixed), std::string::npos)
    << messages->GetErrorText();
  quads->GetPointData()->RemoveArray(names::Fixed);
  // No reference; a reference that is not a triangle mesh; a mesh without polygons.
  vtkNew<vtkPQPlanarizer> alone;
  alone->AddObserver(vtkCommand::ErrorEvent, messages);
  alone->SetInputData(quads);
  alone->Update();
  EXPECT_EQ(alone->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(messages->GetErrorText().find("reference"), std::string::npos);
  // A quad mesh may be its own reference (it is triangulated); a reference with a NaN point
  // may not.
  planarizer->SetReferenceData(quads);
  planarizer->Update();
  EXPECT_EQ(planarizer->GetErrorCode(), 0u) << messages->GetErrorText();
  vtkNew<vtkPolyData> broken;
  broken->DeepCopy(mesh);
  broken->GetPoints()->SetPoint(3, std::nan(""), 0, 0);
  planarizer->SetReferenceData(broken);
  planarizer->Update();
  EXPECT_EQ(planarizer->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  // No polygons: nothing to do, an empty output (stage 5's output on a sphere).
  vtkNew<vtkPolyData> points;
  points->SetPoints(quads->GetPoints());
  planarizer->SetInputData(points);
  planarizer->SetReferenceData(mesh);
  planarizer->Update();
  EXPECT_EQ(planarizer->GetErrorCode(), 0u);
  EXPECT_EQ(planarizer->GetOutput()->GetNumberOfPolys(), 0);
  EXPECT_EQ(FieldValue(planarizer->GetOutput(), names::Converged), 1);
}

} // namespace
} // namespace pqmesh
