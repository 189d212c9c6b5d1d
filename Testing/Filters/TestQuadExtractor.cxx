// vtkPQQuadExtractor: the arrays of Documentation/conventions.md, the field data summary, the
// umbilics port, the line conversion (closed polylines repeat their first id) and errors.
#include "AnalyticSurfaces.h"

#include "FilterTestSupport.h"
#include "VTKFixtures.h"
#include "vtkPQArrayNames.h"

#include "vtkPQCurvatureLineTracer.h"
#include "vtkPQCurvatureTensor.h"
#include "vtkPQErrorCode.h"
#include "vtkPQMessageCollector.h"
#include "vtkPQQuadExtractor.h"
#include "vtkPQUmbilicDetector.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <sstream>

namespace pqmesh
{
namespace
{

using testing::FieldValue;

TEST(vtkPQQuadExtractor, TorusArraysAndSummary)
{
  const auto surface = testing::MakeTorus(4, 1);
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(surface->Mesh(12000, 3)));
  vtkNew<vtkPQCurvatureLineTracer> tracer;
  tracer->SetInputConnection(curvature->GetOutputPort());
  vtkNew<vtkPQQuadExtractor> extractor;
  extractor->SetInputConnection(curvature->GetOutputPort());
  extractor->SetLinesConnection(tracer->GetOutputPort());
  extractor->Update();
  ASSERT_EQ(extractor->GetErrorCode(), 0u);
  vtkPolyData* out = extractor->GetOutput();
  const vtkIdType faces = out->GetNumberOfPolys();
  ASSERT_GT(faces, 100);
  // Meridians and parallels: quads only, valence 4, the torus' Euler characteristic.
  EXPECT_EQ(FieldValue(out, names::QuadFraction), 1.0);
  EXPECT_EQ(FieldValue(out, names::EulerCharacteristic), 0);
  EXPECT_EQ(FieldValue(out, names::TopologyMatches), 1);
  EXPECT_NEAR(FieldValue(out, names::AreaRatio), 1.0, 0.02);
  vtkDataArray* valences = out->GetFieldData()->GetArray(names::ValenceCounts);
  ASSERT_NE(valences, nullptr);
  EXPECT_EQ(valences->GetNumberOfTuples(), 5);
  EXPECT_EQ(valences->GetComponent(4, 0), out->GetNumberOfPoints());
  for (const char* name : { names::Planarity, names::AngleDefect, names::MinimumCornerAngle })
  {
    vtkDataArray* array = out->GetCellData()->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), faces);
  }
  // The faces' smallest corners (degrees), whose minimum is the field value.
  EXPECT_DOUBLE_EQ(out->GetCellData()->GetArray(names::MinimumCornerAngle)->GetRange()[0],
    FieldValue(out, names::MinCornerAngle));
  EXPECT_LT(out->GetCellData()->GetArray(names::Planarity)->GetRange()[1], 0.01);
  vtkDataArray* kind = out->GetPointData()->GetArray(names::VertexKind);
  vtkDataArray* lines = out->GetPointData()->GetArray(names::LineIds);
  ASSERT_NE(kind, nullptr);
  ASSERT_NE(lines, nullptr);
  ASSERT_NE(out->GetPointData()->GetArray(names::FaceId), nullptr);
  EXPECT_EQ(lines->GetNumberOfComponents(), 2);
  vtkDataArray* family = tracer->GetOutput()->GetCellData()->GetArray(names::Family);
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    ASSERT_EQ(kind->GetComponent(v, 0), 1) << v; // all crossings
    // The pair of lines through a crossing: one of each family.
    EXPECT_EQ(family->GetComponent(static_cast<vtkIdType>(lines->GetComponent(v, 0)), 0), 1);
    EXPECT_EQ(family->GetComponent(static_cast<vtkIdType>(lines->GetComponent(v, 1)), 0), 2);
  }
  std::ostringstream print;
  extractor->Print(print);
  EXPECT_NE(print.str().find("SplitPolygons: Off"), std::string::npos);
}

TEST(vtkPQQuadExtractor, EllipsoidUmbilicsPortAndSplitting)
{
  const auto surface = testing::MakeEllipsoid(3, 2, 1);
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(testing::ToPolyData(surface->Mesh(12000, 3)));
  vtkNew<vtkPQUmbilicDetector> umbilics;
  umbilics->SetInputConnection(curvature->GetOutputPort());
  vtkNew<vtkPQCurvatureLineTracer> tracer;
  tracer->SetInputConnection(curvature->GetOutputPort());
  tracer->SetUmbilicsConnection(umbilics->GetOutputPort(0));
  vtkNew<vtkPQQuadExtractor> extractor;
  extractor->SetInputConnection(curvature->GetOutputPort());
  extractor->SetLinesConnection(tracer->GetOutputPort());
  extractor->SetUmbilicsConnection(umbilics->GetOutputPort(0));
  extractor->SplitPolygonsOn();
  extractor->Update();
  ASSERT_EQ(extractor->GetErrorCode(), 0u);
  vtkPolyData* out = extractor->GetOutput();
  EXPECT_EQ(FieldValue(out, names::TopologyMatches), 1);
  EXPECT_GT(FieldValue(out, names::QuadFraction), 0.95);
  vtkDataArray* sizes = out->GetFieldData()->GetArray(names::FaceSizeCounts);
  ASSERT_NE(sizes, nullptr);
  EXPECT_LE(sizes->GetNumberOfTuples(), 5); // triangles and quads only
  int umbilicVertices = 0;
  vtkDataArray* kind = out->GetPointData()->GetArray(names::VertexKind);
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    umbilicVertices += kind->GetComponent(v, 0) == 4 ? 1 : 0;
  }
  EXPECT_EQ(umbilicVertices, 4);
}

TEST(vtkPQQuadExtractor, MissingOrWrongLinesAreBadInput)
{
  const auto surface = testing::MakeTorus(4, 1);
  vtkSmartPointer<vtkPolyData> mesh = testing::ToPolyData(surface->Mesh(2000, 3));
  vtkNew<vtkPQMessageCollector> messages;
  vtkNew<vtkPQQuadExtractor> extractor;
  extractor->AddObserver(vtkCommand::ErrorEvent, messages);
  extractor->SetInputData(mesh);
  extractor->SetLinesData(mesh); // triangles, not polylines
  extractor->Update();
  EXPECT_EQ(extractor->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
  EXPECT_NE(messages->GetErrorText().find("polylines"), std::string::npos)
    << messages->GetErrorText();

  // A Family other than 1 or 2, a FaceId that is not a face index.
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(mesh);
  vtkNew<vtkPQCurvatureLineTracer> tracer;
  tracer->SetInputConnection(curvature->GetOutputPort());
  tracer->Update();
  ASSERT_GT(tracer->GetOutput()->GetNumberOfLines(), 0);
  for (const char* defect : { names::Family, names::FaceId })
  {
    vtkNew<vtkPolyData> lines;
    lines->DeepCopy(tracer->GetOutput());
    if (std::string(defect) == names::Family)
    {
      lines->GetCellData()->GetArray(names::Family)->SetComponent(0, 0, 7);
    }
    else
    {
      lines->GetPointData()->GetArray(names::FaceId)->SetComponent(0, 0, -3);
    }
    extractor->SetInputConnection(curvature->GetOutputPort());
    extractor->SetLinesData(lines);
    extractor->Update();
    EXPECT_EQ(extractor->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
    EXPECT_NE(messages->GetErrorText().find(std::string("has ") + defect), std::string::npos)
      << messages->GetErrorText();
  }
}

} // namespace
} // namespace pqmesh
