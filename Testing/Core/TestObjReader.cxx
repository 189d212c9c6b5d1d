// The OBJ reader: index forms, negative indices, continuation lines, and clear errors.
#include "IO/ObjReader.h"
#include "Mesh/MeshValidation.h"

#include "ReaderTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace pqmesh
{
namespace
{

const auto kReader = [](std::istream& in, const std::string& n, std::size_t)
{ return ReadObj(in, n); };

PolygonMesh Read(const std::string& text)
{
  return testing::ReadText(kReader, text, "test.obj");
}

std::string ErrorOf(const std::string& text)
{
  return testing::FileErrorOf(kReader, text, "test.obj");
}

TEST(ObjReader, IndexFormsAndIgnoredStatements)
{
  const PolygonMesh mesh =
    Read("mtllib a.mtl\no thing\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0\r\nv 0 1 0\n"
         "vt 0 0\nvn 0 0 1\ns 1\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf 1//1 3//1 4//1\n"
         "f -4 -3 -2\nf 1 \\\n 2 3\nl 1 2\np 1\n");
  EXPECT_EQ(mesh.NumPoints(), 4);
  ASSERT_EQ(mesh.NumPolygons(), 4);
  EXPECT_EQ(mesh.Polygons.Row(0).size(), 4u);
  EXPECT_EQ(mesh.Polygons.Values, (std::vector<Index>{ 0, 1, 2, 3, 0, 2, 3, 0, 1, 2, 0, 1, 2 }));
  EXPECT_EQ(mesh.Coordinates.col(2), Eigen::Vector3d(1, 1, 0));
  const PolygonMesh special = Read("v nan 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_TRUE(std::isnan(special.Coordinates(0, 0)));
  EXPECT_TRUE(std::isinf(special.Coordinates(1, 1)));
}

TEST(ObjReader, CommentsByteOrderMarksAndSigns)
{
  // A comment ending in a backslash (a Windows path) does not swallow the next line.
  const PolygonMesh mesh =
    Read("\xEF\xBB\xBFv 0 0 0\n# exported from C:\\models\\\nv 1 0 0\nv 0 1 0\n"
         "v +1e-320 -0 1e-400\nf +1 2 3\n");
  ASSERT_EQ(mesh.NumPoints(), 4);
  EXPECT_EQ(mesh.Coordinates.col(1), Eigen::Vector3d(1, 0, 0));
  EXPECT_GT(mesh.Coordinates(0, 3), 0.0); // subnormal, not an error
  EXPECT_EQ(mesh.Coordinates(2, 3), 0.0); // underflow reads as 0
  EXPECT_EQ(mesh.Polygons.Values, (std::vector<Index>{ 0, 1, 2 }));
  const PolygonMesh huge = Read("v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_TRUE(std::isinf(huge.Coordinates(0, 0))) << "overflow reads as infinity, for validation";
}

TEST(ObjReader, NamesTheLineAndTheDefect)
{
  const std::pair<std::string, std::string> cases[] = {
    { "", "the file is empty" },
    { "v 0 0\n", "line 1: a vertex needs three coordinates" },
    { "v 0 zero 0\n", "line 1: 'zero' is not a number" },
    { "v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3: a face with 2 vertices" },
    { "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4: vertex index 0" },
    { "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 two 3\n", "line 4: 'two' is not a vertex index" },
  };
  for (const auto& [text, expected] : cases)
  {
    const std::string message = ErrorOf(text);
    EXPECT_NE(message.find(expected), std::string::npos) << text << "\n" << message;
    EXPECT_EQ(message.rfind("test.obj: ", 0), 0u) << message;
  }
}

TEST(ObjReader, OutOfRangeIndicesAreAMeshDefect)
{
  for (const char* text : { "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n",
         "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 -4\n" })
  {
    try
    {
      Read(text);
      FAIL() << text;
    }
    catch (const MeshDefectError& error)
    {
      EXPECT_EQ(error.GetDefect(), MeshDefect::IndexOutOfRange);
      EXPECT_NE(std::string(error.what()).find("line 5"), std::string::npos) << error.what();
    }
  }
}

} // namespace
} // namespace pqmesh
