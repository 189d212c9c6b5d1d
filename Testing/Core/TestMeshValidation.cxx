// Every defect fixture gets its own typed error, naming where the defect is.
#include "BadMeshes.h"
#include "Mesh/MeshValidation.h"
#include "Mesh/TriangleMesh.h"

#include <gtest/gtest.h>

#include <limits>
#include <set>

namespace pqmesh
{
namespace
{

class BadMeshTest : public ::testing::TestWithParam<testing::BadMesh>
{
};

TEST_P(BadMeshTest, ReportsItsDefectFirst)
{
  const testing::BadMesh& bad = GetParam();
  const ValidationReport report = ValidateMesh(bad.Mesh.Coordinates, bad.Mesh.Faces);
  if (bad.IsError)
  {
    ASSERT_TRUE(report.HasErrors());
    EXPECT_EQ(report.FirstError()->Defect, bad.Expected) << report.FirstError()->Message;
    EXPECT_GT(report.FirstError()->Count, 0u);
    EXPECT_FALSE(report.FirstError()->Message.empty());
    try
    {
      TriangleMesh mesh(bad.Mesh.Coordinates, bad.Mesh.Faces);
      FAIL() << "no exception for " << bad.Name;
    }
    catch (const MeshDefectError& error)
    {
      EXPECT_EQ(error.GetDefect(), bad.Expected);
      // The message starts with the defect's name, then says what and where.
      EXPECT_EQ(std::string(error.what()).rfind(ToString(bad.Expected), 0), 0u) << error.what();
    }
  }
  else
  {
    EXPECT_FALSE(report.HasErrors());
    const MeshIssue* issue = report.Find(bad.Expected);
    ASSERT_NE(issue, nullptr);
    EXPECT_EQ(issue->Level, Severity::Warning);
    EXPECT_NO_THROW(TriangleMesh(bad.Mesh.Coordinates, bad.Mesh.Faces));
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, BadMeshTest, ::testing::ValuesIn(testing::MakeBadMeshes()),
  [](const auto& info)
  {
    std::string name = info.param.Name;
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
  });

const testing::BadMesh& Fixture(const std::string& name)
{
  return testing::FindBadMesh(name);
}

MeshIssue FirstError(const std::string& fixture)
{
  const auto& bad = Fixture(fixture);
  const ValidationReport report = ValidateMesh(bad.Mesh.Coordinates, bad.Mesh.Faces);
  return report.HasErrors() ? *report.FirstError() : MeshIssue{};
}

TEST(MeshValidation, NamesTheElements)
{
  EXPECT_EQ(FirstError("non-finite-coordinate").Elements, std::vector<Index>{ 7 });
  EXPECT_NE(FirstError("non-finite-coordinate").Message.find("vertex 7"), std::string::npos);
  EXPECT_EQ(FirstError("index-out-of-range").Elements, std::vector<Index>{ 5 });
  EXPECT_NE(FirstError("index-out-of-range").Message.find("vertex 99"), std::string::npos);
  EXPECT_EQ(FirstError("degenerate-face-repeated-vertex").Elements, std::vector<Index>{ 3 });
  EXPECT_EQ(FirstError("degenerate-face-zero-area").Elements, std::vector<Index>{ 0 });
  EXPECT_EQ(FirstError("duplicate-face").Elements, std::vector<Index>{ 32 });
  const GeneratedMesh& grid = Fixture("non-manifold-edge").Mesh;
  std::vector<Index> fin{ std::min(grid.Faces[10][0], grid.Faces[10][1]),
    std::max(grid.Faces[10][0], grid.Faces[10][1]) };
  EXPECT_EQ(FirstError("non-manifold-edge").Elements, fin);
  EXPECT_EQ(FirstError("non-manifold-vertex").Elements, std::vector<Index>{ 24 });
  EXPECT_EQ(FirstError("non-orientable").Count, 1u);
  // Face 12 was flipped: every edge it shares with a neighbour now runs the same way in both
  // faces, so each listed edge belongs to face 12.
  const MeshIssue inconsistent = FirstError("inconsistent-orientation");
  ASSERT_GE(inconsistent.Count, 2u);
  const Face& flipped = Fixture("inconsistent-orientation").Mesh.Faces[12];
  const std::set<Index> corners(flipped.begin(), flipped.end());
  for (Index v : inconsistent.Elements)
  {
    EXPECT_TRUE(corners.count(v)) << "vertex " << v << " is not on face 12";
  }
}

TEST(MeshValidation, ReportsEveryKindOfDefect)
{
  GeneratedMesh mesh = testing::MakeGrid(4);
  mesh.Coordinates(0, 3) = std::numeric_limits<double>::infinity();
  mesh.Faces.push_back(mesh.Faces[0]);
  const ValidationReport report = ValidateMesh(mesh.Coordinates, mesh.Faces);
  ASSERT_NE(report.Find(MeshDefect::NonFiniteCoordinate), nullptr);
  ASSERT_NE(report.Find(MeshDefect::DuplicateFace), nullptr);
  EXPECT_EQ(report.FirstError()->Defect, MeshDefect::NonFiniteCoordinate);
  try
  {
    TriangleMesh built(mesh.Coordinates, mesh.Faces);
    FAIL();
  }
  catch (const MeshDefectError& error)
  {
    EXPECT_NE(std::string(error.what()).find("and 1 other kind of defect"), std::string::npos)
      << error.what();
  }
}

TEST(MeshValidation, ABadEdgeDoesNotHideABowTieElsewhere)
{
  // The fin of one fixture and the bow-tie of another, in one mesh.
  GeneratedMesh mesh = Fixture("non-manifold-edge").Mesh;
  const Index base = static_cast<Index>(mesh.Coordinates.cols());
  const GeneratedMesh& bowTie = Fixture("non-manifold-vertex").Mesh;
  mesh.Coordinates.conservativeResize(3, base + bowTie.Coordinates.cols());
  mesh.Coordinates.rightCols(bowTie.Coordinates.cols()) =
    bowTie.Coordinates.colwise() + Eigen::Vector3d(20, 0, 0);
  for (const Face& t : bowTie.Faces)
  {
    mesh.Faces.push_back({ t[0] + base, t[1] + base, t[2] + base });
  }
  const ValidationReport report = ValidateMesh(mesh.Coordinates, mesh.Faces);
  ASSERT_NE(report.Find(MeshDefect::NonManifoldEdge), nullptr);
  const MeshIssue* vertex = report.Find(MeshDefect::NonManifoldVertex);
  ASSERT_NE(vertex, nullptr);
  EXPECT_EQ(vertex->Elements, std::vector<Index>{ base + 24 });
}

TEST(MeshValidation, ListsAtMostSixteenElements)
{
  GeneratedMesh mesh = testing::MakeGrid(8);
  for (Eigen::Index v = 0; v < 40; ++v)
  {
    mesh.Coordinates(1, v) = std::numeric_limits<double>::quiet_NaN();
  }
  const MeshIssue issue = *ValidateMesh(mesh.Coordinates, mesh.Faces).FirstError();
  EXPECT_EQ(issue.Count, 40u);
  EXPECT_EQ(issue.Elements.size(), MeshIssue::kMaxListedElements);
  EXPECT_NE(issue.Message.find("40 points"), std::string::npos);
  EXPECT_NE(issue.Message.find(", ..."), std::string::npos);
}

TEST(MeshValidation, NegativeIndicesAreOutOfRange)
{
  CompressedRows polygons;
  polygons.Values = { 0, 1, 2, 0, -1, 2 };
  polygons.Offsets = { 0, 3, 6 };
  const MeshIssue issue = CheckIndexRange(3, polygons);
  EXPECT_EQ(issue.Count, 1u);
  EXPECT_EQ(issue.Elements, std::vector<Index>{ 1 });
  EXPECT_EQ(CheckIndexRange(3, CompressedRows{}).Count, 0u);
}

TEST(MeshValidation, NamesAreDistinct)
{
  std::set<std::string> names;
  for (int d = 0; d <= static_cast<int>(MeshDefect::CoordinateScale); ++d)
  {
    EXPECT_TRUE(names.insert(ToString(static_cast<MeshDefect>(d))).second);
  }
}

TEST(MeshValidation, ValidMeshHasNoIssues)
{
  const GeneratedMesh grid = testing::MakeGrid(4);
  const ValidationReport report = ValidateMesh(grid.Coordinates, grid.Faces);
  EXPECT_TRUE(report.Issues.empty());
  EXPECT_TRUE(report.Repairs.empty());
}

} // namespace
} // namespace pqmesh
