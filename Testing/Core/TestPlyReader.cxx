// The PLY reader: ASCII and both binary byte orders, extra properties and elements, and a clear
// error for every defect (VTK 9.1's reader crashes on some of them).
#include "IO/PlyReader.h"
#include "Mesh/MeshValidation.h"

#include "ReaderTestSupport.h"

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

namespace pqmesh
{
namespace
{

const auto kReader = [](std::istream& in, const std::string& n, std::size_t size)
{ return ReadPly(in, n, size); };

PolygonMesh Read(const std::string& bytes)
{
  return testing::ReadText(kReader, bytes, "test.ply");
}

std::string ErrorOf(const std::string& bytes)
{
  return testing::FileErrorOf(kReader, bytes, "test.ply");
}

const char* kAsciiHeader =
  "ply\nformat ascii 1.0\ncomment made by hand\n"
  "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
  "property uchar red\n"
  "element face 2\nproperty list uchar int vertex_indices\n"
  "property float quality\n"
  "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
  "end_header\n";

TEST(PlyReader, Ascii)
{
  const PolygonMesh mesh =
    Read(std::string(kAsciiHeader) +
         "0 0 0 255\n1 0 0 0\n1 1 0.5 0\n0 1 0 7\n3 0 1 2 0.5\n3 0 2 3 0.25\n0 1\n");
  EXPECT_EQ(mesh.NumPoints(), 4);
  EXPECT_EQ(mesh.NumPolygons(), 2);
  EXPECT_EQ(mesh.Coordinates.col(2), Eigen::Vector3d(1, 1, 0.5));
  EXPECT_EQ(mesh.Polygons.Values, (std::vector<Index>{ 0, 1, 2, 0, 2, 3 }));
}

// A binary file: float x y z plus a double property, faces as uchar-counted int lists.
std::string Binary(bool little, int faceCount, bool truncate = false, int badIndex = -1)
{
  std::string bytes =
    std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
    " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "property double confidence\nelement face " +
    std::to_string(faceCount) + "\nproperty list uchar int vertex_index\nend_header\n";
  auto append = [&](const void* data, std::size_t size)
  {
    const char* p = static_cast<const char*>(data);
    std::string word(p, p + size);
    if (!little)
    {
      std::reverse(word.begin(), word.end());
    }
    bytes += word;
  };
  const float points[3][3] = { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 3, 0.25f } };
  for (const auto& p : points)
  {
    for (float c : p)
    {
      append(&c, sizeof(c));
    }
    const double confidence = 0.5;
    append(&confidence, sizeof(confidence));
  }
  for (int f = 0; f < faceCount; ++f)
  {
    bytes += static_cast<char>(3);
    const int ids[3] = { 0, 1, badIndex >= 0 && f == faceCount - 1 ? badIndex : 2 };
    for (int id : ids)
    {
      append(&id, sizeof(id));
    }
  }
  if (truncate)
  {
    bytes.resize(bytes.size() - 5);
  }
  return bytes;
}

TEST(PlyReader, BinaryBothByteOrders)
{
  for (bool little : { true, false })
  {
    const PolygonMesh mesh = Read(Binary(little, 1));
    EXPECT_EQ(mesh.NumPoints(), 3);
    EXPECT_EQ(mesh.NumPolygons(), 1);
    EXPECT_EQ(mesh.Coordinates.col(2), Eigen::Vector3d(0, 3, 0.25));
    EXPECT_EQ(mesh.Polygons.Values, (std::vector<Index>{ 0, 1, 2 }));
  }
}

std::string Announcing(std::string bytes, const std::string& from, const std::string& to)
{
  return bytes.replace(bytes.find(from), from.size(), to);
}

TEST(PlyReader, NamesTheDefect)
{
  struct Case
  {
    std::string Bytes;
    std::string Expected;
  };
  const std::vector<Case> cases = {
    { "", "the file is empty" },
    { "OFF\n3 1 0\n", "line 1: not a PLY file" },
    { "ply\nelement vertex 1\nproperty float x\nend_header\n", "no 'format' line" },
    { "ply\nformat binary_middle_endian 1.0\n", "unknown PLY format" },
    { "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\n",
      "unknown property type 'quad'" },
    { "ply\nformat ascii 1.0\nproperty float x\n", "a property before any element" },
    { "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "ends before 'end_header'" },
    { "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 "
      "2\n",
      "no 'vertex' element with properties x, y and z" },
    { "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float "
      "z\n"
      "end_header\n0 0 0\n1 1\n",
      "the file ends in 'vertex' 1" },
    { "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float "
      "z\n"
      "end_header\n0 zero 0\n",
      "line 8: 'vertex' 0: 'zero' is not a number" },
    { Binary(true, 1, true), "the file ends in 'face' 0" },
    { Binary(false, 2, true), "the file ends in 'face' 1" },
    { Announcing(Binary(true, 1), "element face 1\n", "element face 100000\n"),
      "more than the file can hold" },

  };
  for (const Case& c : cases)
  {
    const std::string message = ErrorOf(c.Bytes);
    EXPECT_NE(message.find(c.Expected), std::string::npos)
      << "expected: " << c.Expected << "\nmessage: " << message;
    EXPECT_EQ(message.rfind("test.ply: ", 0), 0u) << message;
  }
  // Faces with fewer than three vertices.
  std::string two =
    std::string(kAsciiHeader) + "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n2 0 1 0\n3 0 1 2 0\n0 1\n";
  EXPECT_NE(ErrorOf(two).find("face 0 has 2 vertices"), std::string::npos) << ErrorOf(two);
}

TEST(PlyReader, ElementsWithoutPropertiesCostNothing)
{
  // Half a billion elements of no bytes each: read past at once (this used to loop for minutes).
  const PolygonMesh mesh =
    Read(Announcing(Binary(true, 1), "end_header", "element junk 500000000\nend_header"));
  EXPECT_EQ(mesh.NumPolygons(), 1);
}

TEST(PlyReader, OutOfRangeIndicesAreAMeshDefect)
{
  try
  {
    Read(Binary(true, 2, false, 9));
    FAIL();
  }
  catch (const MeshDefectError& error)
  {
    EXPECT_EQ(error.GetDefect(), MeshDefect::IndexOutOfRange);
    EXPECT_EQ(error.GetIssue().Elements, std::vector<Index>{ 1 });
  }
}

} // namespace
} // namespace pqmesh
