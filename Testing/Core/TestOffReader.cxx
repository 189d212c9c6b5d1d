// The OFF reader: the variants found in the wild, and a clear error for every defect.
#include "BadMeshes.h"
#include "IO/OffReader.h"

#include "ReaderTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

namespace pqmesh
{
namespace
{

const auto kReader = [](std::istream& in, const std::string& n, std::size_t)
{ return ReadOff(in, n); };

PolygonMesh Read(const std::string& text)
{
  return testing::ReadText(kReader, text, "test.off");
}

std::string ErrorOf(const std::string& text)
{
  return testing::FileErrorOf(kReader, text, "test.off");
}

TEST(OffReader, ReadsTheCommonVariants)
{
  const PolygonMesh plain = Read("OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  EXPECT_EQ(plain.NumPoints(), 4);
  EXPECT_EQ(plain.NumPolygons(), 2);
  EXPECT_EQ(plain.Coordinates.col(2), Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(plain.Polygons.Values, (std::vector<Index>{ 0, 1, 2, 0, 2, 3 }));

  // Counts on the header line, CRLF, comments, blank lines, a quad.
  const PolygonMesh crlf = Read(
    "OFF 4 1 4\r\n# a comment\r\n\r\n0 0 0\r\n1 0 0 # trailing\r\n1 1 0\r\n0 1 0\r\n4 0 1 2 3\r\n");
  EXPECT_EQ(crlf.NumPoints(), 4);
  EXPECT_EQ(crlf.Polygons.Row(0).size(), 4u);

  // COFF: colours after the coordinates and after the faces are ignored.
  const PolygonMesh coloured = Read(
    "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 0.5 0.5 0.5\n");
  EXPECT_EQ(coloured.NumPoints(), 3);
  EXPECT_EQ(coloured.Coordinates.col(1), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(coloured.Polygons.Values, (std::vector<Index>{ 0, 1, 2 }));

  // A face split over several lines (as in libigl's inspired_mesh_quads_Conjugate.off).
  const PolygonMesh split = Read("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 \n1\n2 \n3\n");
  EXPECT_EQ(split.Polygons.Values, (std::vector<Index>{ 0, 1, 2, 3 }));

  // NOFF with normals; scientific notation.
  const PolygonMesh normals =
    Read("NOFF\n3 1 0\n1e0 0 0 0 0 1\n0 1.5E+0 0 0 0 1\n0 0 -2.5e-1 0 0 1\n3 0 1 2\n");
  EXPECT_DOUBLE_EQ(normals.Coordinates(2, 2), -0.25);
  EXPECT_DOUBLE_EQ(normals.Coordinates(1, 1), 1.5);
}

TEST(OffReader, NonFiniteCoordinatesAreReadForValidationToReport)
{
  const PolygonMesh mesh = Read("OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 inf\n3 0 1 2\n");
  EXPECT_TRUE(std::isnan(mesh.Coordinates(0, 0)));
  EXPECT_TRUE(std::isinf(mesh.Coordinates(2, 2)));
}

TEST(OffReader, NamesTheLineAndTheDefect)
{
  struct Case
  {
    std::string Text;
    std::string Expected;
  };
  const std::vector<Case> cases = {
    { "", "the file is empty" },
    { "\n# only a comment\n", "the file is empty" },
    { "ply\nformat ascii 1.0\n", "line 1: not an OFF file" },
    { "OFF BINARY\n", "binary OFF is not supported" },
    { "4OFF\n3 1 0\n", "only three-dimensional OFF" },
    { "nOFF\n3\n3 1 0\n", "only three-dimensional OFF" },
    { "XOFF\n3 1 0\n", "unknown OFF header keyword" },
    { "OFF\n", "the file ends before the vertex and face counts" },
    { "OFF\nthree 1 0\n", "line 2: expected the counts" },
    { "OFF\n-3 1 0\n", "line 2: expected the counts" },
    { "OFF\n3 99999999999 0\n", "too large" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n", "line 4: the file ends after 2 of 3 vertices" },
    { "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "line 4: vertex 1: 'zero' is not a number" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n", "the file ends after 0 of 1 faces" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "line 6: face 0 has 2 vertices" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "the file ends inside face 0" },
    { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 x 2\n", "line 6: face 0: 'x' is not a vertex index" },
  };
  for (const Case& c : cases)
  {
    const std::string message = ErrorOf(c.Text);
    EXPECT_NE(message.find(c.Expected), std::string::npos)
      << "input: " << c.Text << "\nmessage: " << message;
    EXPECT_EQ(message.rfind("test.off: ", 0), 0u) << message;
  }
}

TEST(OffReader, OutOfRangeIndicesAreAMeshDefect)
{
  try
  {
    Read("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 7\n");
    FAIL();
  }
  catch (const MeshDefectError& error)
  {
    EXPECT_EQ(error.GetDefect(), MeshDefect::IndexOutOfRange);
    EXPECT_NE(std::string(error.what()).find("line 7"), std::string::npos) << error.what();
  }
}

TEST(OffReader, Files)
{
  const testing::TemporaryFolder folder;
  EXPECT_THROW(ReadOff(folder.File("missing.off")), FileError);
  try
  {
    ReadOff(folder.Path());
    FAIL();
  }
  catch (const FileError& error)
  {
    EXPECT_NE(std::string(error.what()).find("is a directory"), std::string::npos);
  }
  const std::string path = folder.File("grid.off");
  testing::WriteOff(path, testing::MakeGrid(3));
  const PolygonMesh grid = ReadOff(path);
  EXPECT_EQ(grid.NumPoints(), 16);
  EXPECT_EQ(grid.NumPolygons(), 18);
}

TEST(OffReader, SharedDataFiles)
{
  const std::string data = std::string(PQMESH_SHARED_DIR) + "/data/";
  if (!std::filesystem::exists(data + "dome.off"))
  {
    GTEST_SKIP() << "no shared data at " << data;
  }
  // Counts from SOURCES.md; Concerthall.off has CRLF line ends and a non-zero edge count.
  const PolygonMesh concert = ReadOff(data + "Concerthall.off");
  EXPECT_EQ(concert.NumPoints(), 6897);
  EXPECT_EQ(concert.NumPolygons(), 13535);
  const PolygonMesh dome = ReadOff(data + "dome.off");
  EXPECT_EQ(dome.NumPoints(), 5000);
  EXPECT_EQ(dome.NumPolygons(), 9635);
  const PolygonMesh quads = ReadOff(data + "inspired_mesh_quads_Conjugate.off");
  EXPECT_EQ(quads.NumPoints(), 1749);
  EXPECT_EQ(quads.NumPolygons(), 1633);
  EXPECT_EQ(quads.Polygons.Values.size(), 4u * 1633u);
}

} // namespace
} // namespace pqmesh
