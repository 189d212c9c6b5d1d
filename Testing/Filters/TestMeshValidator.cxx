// vtkPQMeshValidator: each defect fixture gets its own error through the VTK layer; polygons,
// strips, lines and vertices are handled as documented; outputs carry normals and field data.
#include "BadMeshes.h"

#include "FilterTestSupport.h"
#include "VTKFixtures.h"
#include "vtkPQArrayNames.h"

#include "vtkPQErrorCode.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkReverseSense.h>
#include <vtkSphereSource.h>
#include <vtkStripper.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <set>

namespace pqmesh
{
namespace
{

struct Validated
{
  vtkSmartPointer<vtkPQMeshValidator> Validator;
  vtkSmartPointer<vtkPQMessageCollector> Messages;
  vtkPolyData* Output() const { return Validator->GetOutput(); }
};

Validated Validate(vtkPolyData* input, bool repair = false)
{
  Validated v{ vtkSmartPointer<vtkPQMeshValidator>::New(),
    vtkSmartPointer<vtkPQMessageCollector>::New() };
  v.Messages->Watch(v.Validator);
  v.Validator->SetInputData(input);
  v.Validator->SetRepairOrientation(repair);
  v.Validator->Update();
  return v;
}

double Field(vtkPolyData* mesh, const char* name, int i = 0)
{
  vtkDataArray* array = mesh->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(i) : -999;
}

class ValidatorFixtureTest : public ::testing::TestWithParam<testing::BadMesh>
{
};

TEST_P(ValidatorFixtureTest, ReportsTheDefect)
{
  const testing::BadMesh& bad = GetParam();
  const Validated v = Validate(testing::ToPolyData(bad.Mesh));
  const std::string name = ToString(bad.Expected);
  ASSERT_GT(v.Validator->GetNumberOfIssues(), 0);
  EXPECT_EQ(v.Validator->GetIssueName(0), name);
  EXPECT_GT(v.Validator->GetIssueCount(0), 0);
  if (bad.IsError)
  {
    EXPECT_TRUE(v.Validator->HasErrors());
    EXPECT_EQ(
      v.Validator->GetErrorCode(), static_cast<unsigned long>(vtkPQErrorCode::BadInputError));
    ASSERT_EQ(v.Messages->GetNumberOfErrors(), 1) << v.Messages->GetErrorText();
    EXPECT_EQ(v.Messages->GetError(0).rfind(name + ": ", 0), 0u) << v.Messages->GetError(0);
    EXPECT_EQ(v.Output()->GetNumberOfPoints(), 0) << "no output on failure";
  }
  else
  {
    EXPECT_FALSE(v.Validator->HasErrors());
    EXPECT_EQ(v.Messages->GetNumberOfErrors(), 0);
    EXPECT_GE(v.Messages->GetNumberOfWarnings(), 1);
    EXPECT_GT(v.Output()->GetNumberOfPolys(), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, ValidatorFixtureTest,
  ::testing::ValuesIn(testing::MakeBadMeshes()),
  [](const auto& info)
  {
    std::string name = info.param.Name;
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
  });

TEST(MeshValidator, SphereGetsOutwardNormalsAndFieldData)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(2.0);
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(20);
  sphere->Update();
  const Validated v = Validate(sphere->GetOutput());
  ASSERT_FALSE(v.Validator->HasErrors()) << v.Messages->GetErrorText();
  vtkPolyData* out = v.Output();
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  EXPECT_STREQ(normals->GetName(), names::Normals);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const Eigen::Vector3d p(out->GetPoint(i));
    const Eigen::Vector3d n(normals->GetTuple3(i));
    EXPECT_GT(n.dot(p.normalized()), 0.99);
  }
  EXPECT_EQ(Field(out, names::EulerCharacteristic), 2);
  EXPECT_EQ(Field(out, names::NumberOfComponents), 1);
  EXPECT_EQ(Field(out, names::NumberOfBoundaryLoops), 0);
  EXPECT_EQ(Field(out, names::ComponentGenus), 0);
  EXPECT_GT(Field(out, names::MeanEdgeLength), 0);
  EXPECT_EQ(Field(out, names::NumberOfEdges), 3 * out->GetNumberOfPolys() / 2);
}

TEST(MeshValidator, QuadsAreTriangulatedWithAWarning)
{
  vtkSmartPointer<vtkPolyData> quads = testing::MakeQuadGrid(6);
  auto ids = vtkSmartPointer<vtkIntArray>::New();
  ids->SetName("QuadId");
  for (int i = 0; i < 36; ++i)
  {
    ids->InsertNextValue(i);
  }
  quads->GetCellData()->AddArray(ids);
  const Validated v = Validate(quads);
  ASSERT_FALSE(v.Validator->HasErrors());
  EXPECT_EQ(v.Validator->GetIssueName(0), "polygons-triangulated");
  EXPECT_EQ(v.Validator->GetIssueCount(0), 36);
  EXPECT_EQ(v.Output()->GetNumberOfPolys(), 72);
  // The quads' own edges and mean edge length, not those of the triangulation.
  EXPECT_EQ(Field(v.Output(), names::NumberOfEdges), 2 * 6 * 7);
  EXPECT_NEAR(Field(v.Output(), names::MeanEdgeLength), 1.0, 0.01);
  EXPECT_EQ(Field(v.Output(), names::EulerCharacteristic), 1);
  // Cell data follows the triangles.
  vtkDataArray* passed = v.Output()->GetCellData()->GetArray("QuadId");
  ASSERT_NE(passed, nullptr);
  EXPECT_EQ(passed->GetNumberOfTuples(), 72);
}

TEST(MeshValidator, StripsLinesAndVertices)
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(sphere->GetOutputPort());
  stripper->Update();
  vtkNew<vtkPolyData> mixed;
  mixed->DeepCopy(stripper->GetOutput());
  ASSERT_GT(mixed->GetNumberOfStrips(), 0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  mixed->SetLines(lines);
  vtkNew<vtkCellArray> verts;
  const vtkIdType vertex[1] = { 2 };
  verts->InsertNextCell(1, vertex);
  mixed->SetVerts(verts);
  const Validated v = Validate(mixed);
  ASSERT_FALSE(v.Validator->HasErrors()) << v.Messages->GetErrorText();
  std::set<std::string> names;
  for (int i = 0; i < v.Validator->GetNumberOfIssues(); ++i)
  {
    names.insert(v.Validator->GetIssueName(i));
  }
  EXPECT_TRUE(names.count("strips-triangulated"));
  EXPECT_TRUE(names.count("lines-ignored"));
  EXPECT_TRUE(names.count("vertices-ignored"));
  EXPECT_EQ(v.Output()->GetNumberOfLines(), 0);
  EXPECT_EQ(v.Output()->GetNumberOfVerts(), 0);
  EXPECT_EQ(v.Output()->GetNumberOfStrips(), 0);
  EXPECT_EQ(Field(v.Output(), names::EulerCharacteristic), 2);
}

TEST(MeshValidator, PolygonsThatCannotBeTriangulatedAreNeverDropped)
{
  // A quad whose corners are listed out of order crosses itself (a bow-tie); another repeats a
  // corner. vtkTriangleFilter would drop both and leave holes.
  for (const bool bowTie : { true, false })
  {
    vtkSmartPointer<vtkPolyData> quads = testing::MakeQuadGrid(3);
    vtkNew<vtkCellArray> polys;
    for (vtkIdType c = 0; c < quads->GetNumberOfPolys(); ++c)
    {
      vtkIdType size = 0;
      const vtkIdType* ids = nullptr;
      quads->GetPolys()->GetCellAtId(c, size, ids);
      vtkIdType corners[4] = { ids[0], ids[1], ids[2], ids[3] };
      if (c == 4)
      {
        if (bowTie)
        {
          std::swap(corners[2], corners[3]);
        }
        else
        {
          corners[2] = corners[1];
        }
      }
      polys->InsertNextCell(4, corners);
    }
    quads->SetPolys(polys);
    const Validated v = Validate(quads);
    SCOPED_TRACE(bowTie ? "bow-tie" : "repeated corner");
    EXPECT_TRUE(v.Validator->HasErrors());
    EXPECT_EQ(v.Validator->GetIssueName(0), "degenerate-face");
    EXPECT_EQ(v.Output()->GetNumberOfPolys(), 0);
  }
}

TEST(MeshValidator, InwardClosedMeshesAreReversed)
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkReverseSense> inward;
  inward->SetInputConnection(sphere->GetOutputPort());
  inward->ReverseCellsOn();
  inward->Update();
  const Validated v = Validate(inward->GetOutput());
  ASSERT_FALSE(v.Validator->HasErrors());
  ASSERT_EQ(v.Validator->GetNumberOfRepairs(), 1);
  EXPECT_NE(v.Validator->GetRepair(0).find("reversed to face outward"), std::string::npos);
  vtkDataArray* normals = v.Output()->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < v.Output()->GetNumberOfPoints(); ++i)
  {
    EXPECT_GT(
      Eigen::Vector3d(normals->GetTuple3(i)).dot(Eigen::Vector3d(v.Output()->GetPoint(i))), 0);
  }
}

TEST(MeshValidator, ErrorsComeBeforeWarnings)
{
  // Quads (a warning) with a duplicated quad (an error).
  vtkSmartPointer<vtkPolyData> quads = testing::MakeQuadGrid(3);
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  quads->GetPolys()->GetCellAtId(0, size, ids);
  const std::vector<vtkIdType> copy(ids, ids + size);
  quads->GetPolys()->InsertNextCell(size, copy.data());
  const Validated v = Validate(quads);
  ASSERT_TRUE(v.Validator->HasErrors());
  EXPECT_TRUE(v.Validator->GetIssueIsError(0));
  EXPECT_EQ(
    v.Validator->GetIssueName(v.Validator->GetNumberOfIssues() - 1), "polygons-triangulated");
}

TEST(MeshValidator, PolygonsWithFewerThanThreePointsAreDegenerate)
{
  vtkSmartPointer<vtkPolyData> grid = testing::ToPolyData(testing::MakeGrid(2));
  const vtkIdType pair[2] = { 0, 1 };
  grid->GetPolys()->InsertNextCell(2, pair);
  const Validated v = Validate(grid);
  EXPECT_TRUE(v.Validator->HasErrors());
  EXPECT_EQ(v.Validator->GetIssueName(0), "degenerate-face");
}

TEST(MeshValidator, OutOfRangeIdsInAnyCellAreCaughtBeforeUse)
{
  vtkSmartPointer<vtkPolyData> grid = testing::ToPolyData(testing::MakeGrid(2));
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1000 };
  lines->InsertNextCell(2, line);
  grid->SetLines(lines);
  const Validated v = Validate(grid);
  EXPECT_EQ(v.Validator->GetIssueName(0), "index-out-of-range");
}

TEST(MeshValidator, RepairOrientationOnRequest)
{
  GeneratedMesh grid = testing::MakeGrid(4);
  std::swap(grid.Faces[12][1], grid.Faces[12][2]);
  const Validated strict = Validate(testing::ToPolyData(grid));
  EXPECT_EQ(strict.Validator->GetIssueName(0), "inconsistent-orientation");
  const Validated repaired = Validate(testing::ToPolyData(grid), true);
  ASSERT_FALSE(repaired.Validator->HasErrors());
  ASSERT_EQ(repaired.Validator->GetNumberOfRepairs(), 1);
  EXPECT_NE(repaired.Validator->GetRepair(0).find("1 face flipped"), std::string::npos)
    << repaired.Validator->GetRepair(0);
  vtkDataArray* normals = repaired.Output()->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
  {
    EXPECT_NEAR(normals->GetComponent(i, 2), 1.0, 1e-12);
  }
}

} // namespace
} // namespace pqmesh
