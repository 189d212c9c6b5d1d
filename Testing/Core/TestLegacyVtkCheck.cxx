// The legacy .vtk check: files as VTK 9.1's vtkPolyDataWriter writes them pass, and every
// truncated or inconsistent file VTK's reader would crash or hang on is refused by name.
#include "IO/LegacyVtkCheck.h"
#include "Support/Error.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pqmesh
{
namespace
{

/// The FileError message for `bytes` (named test.vtk), or "" if they pass.
std::string ErrorOf(const std::string& bytes)
{
  std::istringstream in(bytes);
  try
  {
    CheckLegacyVtk(in, "test.vtk", bytes.size());
  }
  catch (const FileError& error)
  {
    return error.what();
  }
  return "";
}

/// Expects `bytes` to be refused with a message naming the file and holding each of `parts`.
void ExpectRefused(const std::string& bytes, const std::vector<std::string>& parts)
{
  const std::string message = ErrorOf(bytes);
  EXPECT_EQ(message.rfind("test.vtk: ", 0), 0u) << "passed or unnamed: '" << message << "'";
  for (const std::string& part : parts)
  {
    EXPECT_NE(message.find(part), std::string::npos)
      << "expected: " << part << "\nmessage: " << message;
  }
}

// --- Files as VTK 9.1's vtkPolyDataWriter writes them -------------------------------------
// A square of two triangles with point scalars (INFORMATION metadata), normals, a field array
// with component names, a string array, cell scalars and a dataset field array: written by
// vtkPolyDataWriter (VTK 9.1) with SetFileVersion(42) and the default 5.1.

const std::string kPointData = "POINT_DATA 4\n"
                               "SCALARS height float\n"
                               "LOOKUP_TABLE default\n"
                               "0 0.25 0.5 0.75 \n"
                               "METADATA\n"
                               "INFORMATION 2\n"
                               "NAME UNITS_LABEL LOCATION vtkDataArray\n"
                               "DATA mm\n"
                               "NAME GUI_HIDE LOCATION vtkAbstractArray\n"
                               "DATA 1\n"
                               "\n"
                               "NORMALS Normals double\n"
                               "0 0 1 0 0 1 0 0 1 \n"
                               "0 0 1 \n"
                               "FIELD FieldData 2\n"
                               "principal%20directions 3 4 double\n"
                               "1 0 0 1 0 0.5 1 0 1 \n"
                               "1 0 1.5 \n"
                               "METADATA\n"
                               "COMPONENT_NAMES\n"
                               "x\n"
                               "y\n"
                               "z\n"
                               "\n"
                               "label 1 4 string\n"
                               "a\n"
                               "b%20c\n"
                               "\n"
                               "d\n"
                               "\n";

const std::string kHeader = "vtk output\n"
                            "ASCII\n"
                            "DATASET POLYDATA\n"
                            "FIELD FieldData 1\n"
                            "count 1 1 vtktypeint64\n"
                            "2 \n"
                            "POINTS 4 float\n"
                            "0 0 0 1 0 0 1 1 0 \n"
                            "0 1 0 \n";

const std::string kCellData = "CELL_DATA 2\n"
                              "SCALARS cell%20id int\n"
                              "LOOKUP_TABLE default\n"
                              "0 1 \n";

const std::string kAscii42 = "# vtk DataFile Version 4.2\n" + kHeader +
                             "POLYGONS 2 8\n"
                             "3 0 1 2 \n"
                             "3 0 2 3 \n"
                             "\n" +
                             kCellData + kPointData;

const std::string kAscii51 = "# vtk DataFile Version 5.1\n" + kHeader +
                             "POLYGONS 3 6\n"
                             "OFFSETS vtktypeint64\n"
                             "0 3 6 \n"
                             "CONNECTIVITY vtktypeint64\n"
                             "0 1 2 0 2 3 \n" +
                             kCellData + kPointData;

/// Binary files: text and big-endian values.
class Bytes
{
public:
  Bytes& Text(const std::string& text)
  {
    Data += text;
    return *this;
  }
  template<class T>
  Bytes& Value(T value)
  {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    for (std::size_t i = sizeof(T); i-- > 0;)
    {
      Data += static_cast<char>(raw[i]); // the host is little-endian
    }
    return *this;
  }
  template<class T>
  Bytes& Values(std::initializer_list<T> values)
  {
    for (T value : values)
    {
      Value(value);
    }
    return *this;
  }
  std::string Data;
};

/// The same square, BINARY, laid out as vtkPolyDataWriter writes it (version 4.2 or 5.1).
std::string Binary(bool offsets)
{
  Bytes file;
  file.Text(std::string("# vtk DataFile Version ") + (offsets ? "5.1" : "4.2") + "\n")
    .Text("vtk output\nBINARY\nDATASET POLYDATA\nFIELD FieldData 1\ncount 1 1 vtktypeint64\n")
    .Value<std::int64_t>(2)
    .Text("\nPOINTS 4 float\n")
    .Values<float>({ 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 })
    .Text("\n");
  if (offsets)
  {
    file.Text("POLYGONS 3 6\nOFFSETS vtktypeint64\n")
      .Values<std::int64_t>({ 0, 3, 6 })
      .Text("\nCONNECTIVITY vtktypeint64\n")
      .Values<std::int64_t>({ 0, 1, 2, 0, 2, 3 })
      .Text("\n");
  }
  else
  {
    file.Text("POLYGONS 2 8\n").Values<std::int32_t>({ 3, 0, 1, 2, 3, 0, 2, 3 }).Text("\n");
  }
  file.Text("CELL_DATA 2\nSCALARS cell%20id int\nLOOKUP_TABLE default\n")
    .Values<std::int32_t>({ 0, 1 })
    .Text("\nPOINT_DATA 4\nSCALARS height float\nLOOKUP_TABLE default\n")
    .Values<float>({ 0, 0.25f, 0.5f, 0.75f })
    .Text("\nMETADATA\nINFORMATION 2\nNAME UNITS_LABEL LOCATION vtkDataArray\nDATA mm\n")
    .Text("NAME GUI_HIDE LOCATION vtkAbstractArray\nDATA 1\n\nNORMALS Normals double\n")
    .Values<double>({ 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1 })
    .Text("\nFIELD FieldData 2\nprincipal%20directions 3 4 double\n")
    .Values<double>({ 1, 0, 0, 1, 0, 0.5, 1, 0, 1, 1, 0, 1.5 })
    .Text("\nMETADATA\nCOMPONENT_NAMES\nx\ny\nz\n\nlabel 1 4 string\n")
    .Text("\xC1"
          "a\xC3"
          "b c\xC0\xC1"
          "d\n");
  return file.Data;
}

/// An ASCII 4.2 file: a triangle, then `rest`.
std::string Triangle(const std::string& rest, const std::string& version = "4.2")
{
  return "# vtk DataFile Version " + version +
         "\ntitle\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n" + rest;
}

TEST(LegacyVtkCheck, WriterFilesPass)
{
  EXPECT_EQ(ErrorOf(kAscii42), "");
  EXPECT_EQ(ErrorOf(kAscii51), "");
  EXPECT_EQ(ErrorOf(Binary(false)), "");
  EXPECT_EQ(ErrorOf(Binary(true)), "");
  // CRLF line ends, lower-case keywords, no trailing newline.
  std::string crlf;
  for (char c : kAscii42)
  {
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  }
  EXPECT_EQ(ErrorOf(crlf), "");
  EXPECT_EQ(ErrorOf(Triangle("polygons 1 4\n3 0 1 2")), "");
}

TEST(LegacyVtkCheck, EveryCellKindAndArrayTypePasses)
{
  // Every legacy type name, in ASCII, for point data; vertices, lines and strips.
  std::string ascii = Triangle("VERTICES 1 2\n1 0\nLINES 1 3\n2 0 1\nPOLYGONS 1 4\n3 0 1 2\n"
                               "TRIANGLE_STRIPS 1 4\n3 0 1 2\nFIELD FieldData 2\nempty 2 0 float\n"
                               "variants 1 3 variant\n6 12 6 -3 13 text\nPOINT_DATA 3\n");
  const char* types[] = { "bit", "char", "signed_char", "unsigned_char", "short", "unsigned_short",
    "int", "unsigned_int", "long", "unsigned_long", "vtktypeint64", "vtktypeuint64", "float",
    "double", "vtkIdType" };
  int n = 0;
  for (const char* type : types)
  {
    ascii += "SCALARS s" + std::to_string(n++) + " " + type + "\nLOOKUP_TABLE default\n1 0 1\n";
  }
  ascii += "VECTORS v float\n1 2 3 4 5 6 7 8 9\nNORMALS n double\n0 0 1 0 0 1 0 0 1\n"
           "TEXTURE_COORDINATES t 2 float\n0 0 1 0 0 1\nTENSORS t9 float\n"
           "1 2 3 4 5 6 7 8 9 1 2 3 4 5 6 7 8 9 1 2 3 4 5 6 7 8 9\n"
           "TENSORS6 t6 double\n1 2 3 4 5 6 1 2 3 4 5 6 1 2 3 4 5 6\n"
           "GLOBAL_IDS g vtkIdType\n0 1 2\nPEDIGREE_IDS p string\nx\ny\nz\n"
           "EDGE_FLAGS e unsigned_char\n1 1 0\nCOLOR_SCALARS c 3\n1 0 0.5 0 1 0 0 0 1\n"
           "LOOKUP_TABLE lut 2\n0 0 0 1 1 1 1 1\n"
           "FIELD f 2\nNULL_ARRAY\nwords 1 3 string\nx\n\nz\n"
           "SCALARS big double 2\nLOOKUP_TABLE default\n1e300 -2.5E-3 +4 .5 5. -0\n"
           "CELL_DATA 4\nSCALARS u unsigned_short\nLOOKUP_TABLE default\n65535 0 +7 -0\n";
  EXPECT_EQ(ErrorOf(ascii), "");

  // BINARY: vtkIdType is written as int, long as 8 bytes, bits packed, strings with their length.
  Bytes binary;
  binary.Text("# vtk DataFile Version 4.2\nt\nBINARY\nDATASET POLYDATA\nPOINTS 3 double\n")
    .Values<double>({ 0, 0, 0, 1, 0, 0, 0, 1, 0 })
    .Text("\nLINES 1 3\n")
    .Values<std::int32_t>({ 2, 0, 1 })
    .Text("\nPOINT_DATA 3\nSCALARS b bit\nLOOKUP_TABLE default\n\xA0\n")
    .Text("SCALARS i vtkIdType\nLOOKUP_TABLE default\n")
    .Values<std::int32_t>({ 0, 1, 2 })
    .Text("\nSCALARS l long\nLOOKUP_TABLE default\n")
    .Values<std::int64_t>({ 0, 1, 2 })
    .Text("\nSCALARS s short 2\nLOOKUP_TABLE default\n")
    .Values<std::int16_t>({ 0, 1, 2, 3, 4, 5 })
    .Text("\nCOLOR_SCALARS rgba 4\nabcdefghijkl\nLOOKUP_TABLE lut 1\nrgba\n")
    .Text("FIELD f 2\nwords 1 3 string\n")
    .Value<std::uint8_t>(0xC0 | 2) // a length in 1, 2 and 8 bytes
    .Text("ab")
    .Value<std::uint16_t>(0x8000 | 3)
    .Text("cde")
    .Value<std::uint64_t>(1)
    .Text("f\nv 1 3 variant\n6 7 6 8 13 x%20y\n")
    .Text("CELL_DATA 1\nNORMALS n float\n")
    .Values<float>({ 0, 0, 1 })
    .Text("\n");
  EXPECT_EQ(ErrorOf(binary.Data), "");
}

TEST(LegacyVtkCheck, OtherDatasetsAreLeftToTheCaller)
{
  EXPECT_EQ(ErrorOf("# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n"
                    "DIMENSIONS 1000000000 1000000000 1\n"),
    "");
  EXPECT_EQ(ErrorOf("# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\n\xFF"), "");
}

TEST(LegacyVtkCheck, HeaderDefectsAreRefused)
{
  ExpectRefused("", { "the file is empty" });
  ExpectRefused("ply\nformat ascii 1.0\n", { "line 1: not a legacy VTK file", "'ply'" });
  ExpectRefused("# vtk DataFile Version 3.0\n", { "truncated", "no title line" });
  ExpectRefused("# vtk DataFile Version 3.0\nx\n", { "before 'ASCII' or 'BINARY'" });
  ExpectRefused("# vtk DataFile Version 3.0\nx\nTEXT\n", { "line 3", "found 'TEXT'" });
  ExpectRefused("# vtk DataFile Version 3.0\nx\nASCII\n", { "before 'DATASET POLYDATA'" });
  ExpectRefused("# vtk DataFile Version 3.0\nx\nASCII\nPOINTS 3 float\n",
    { "expected 'DATASET POLYDATA', found 'POINTS'" });
  ExpectRefused("# vtk DataFile Version 3.0\nx\nASCII\nDATASET", { "ends after 'DATASET'" });
}

TEST(LegacyVtkCheck, TruncatedPolygonsAreRefused)
{
  // The file of the bug report: two polygons announced in 8 values, 4 there.
  ExpectRefused(Triangle("POLYGONS 2 8\n3 0 1 2\n", "3.0"),
    { "line 7: truncated: POLYGONS announces 2 cells in 8 values", "9 bytes left" });
  // The same with room for the values: walked to the end of the file.
  ExpectRefused(Triangle("POLYGONS 2 8\n3 0 1 2           \n"),
    { "line 9: truncated: POLYGONS announces 8 values, the file ends after 4" });
  ExpectRefused(Triangle("LINES 2 6\n2 0 1\n2 1"), { "truncated: LINES announces 6 values" });
  // Cut inside the points, inside the header line, before the type.
  ExpectRefused(Triangle("").substr(0, Triangle("").size() - 6),
    { "truncated: POINTS announces 3 tuples of 3 float values" });
  ExpectRefused(Triangle("POLYGONS 1"), { "truncated", "size of POLYGONS" });
  ExpectRefused("# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3",
    { "truncated: the file ends before the type of POINTS" });
}

TEST(LegacyVtkCheck, CellSizesMustAddUp)
{
  ExpectRefused(Triangle("LINES 1 3\n1000000 0 1\n"),
    { "LINES: cell 0 announces 1000000 points, but only 2 of the 3 values are left" });
  ExpectRefused(Triangle("POLYGONS 2 8\n3 0 1 2 1000000 0 1 2\n"), { "POLYGONS: cell 1" });
  ExpectRefused(Triangle("POLYGONS 1 4\n-3 0 1 2\n"), { "cell 0 has a negative point count" });
  ExpectRefused(Triangle("POLYGONS 2 8\n3 0 1 2 2 0 1 0\n"),
    { "POLYGONS announces 2 cells, its 8 values hold 3" });
  ExpectRefused(Triangle("VERTICES 3 2\n1 0\n"), { "announces 3 cells in 2 values" });
  ExpectRefused(Triangle("POLYGONS 1 4\n3 0 1 2.0\n"), { "value 3, '2.0', is not an integer" });
  ExpectRefused(Triangle("POLYGONS 1 4\n3 0 1 99999999999\n"), { "is not an integer of type int" });
  // In a binary file: a cell size of a million, a negative one.
  for (std::int32_t size : { 1000000, -1 })
  {
    Bytes file;
    file.Text("# vtk DataFile Version 4.2\nt\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n")
      .Values<float>({ 0, 0, 0, 1, 0, 0, 0, 1, 0 })
      .Text("\nPOLYGONS 1 4\n")
      .Values<std::int32_t>({ size, 0, 1, 2 })
      .Text("\n");
    const std::size_t after = file.Data.find("POLYGONS 1 4\n") + 13 + 4; // the cell's size read
    ExpectRefused(file.Data, { "byte " + std::to_string(after) + ": POLYGONS: cell 0" });
  }
}

TEST(LegacyVtkCheck, TruncatedBinaryFilesAreRefused)
{
  // Every prefix of a binary file either passes (it ends between sections) or is refused: none
  // crashes. Cut inside the cells, it is refused as truncated.
  for (bool offsets : { false, true })
  {
    const std::string file = Binary(offsets);
    for (std::size_t size = 0; size < file.size(); ++size)
    {
      std::istringstream in(file.substr(0, size));
      try
      {
        CheckLegacyVtk(in, "test.vtk", size);
      }
      catch (const FileError&)
      {
      }
    }
    const std::size_t polygons = file.find("POLYGONS");
    const std::size_t cellData = file.find("CELL_DATA");
    for (std::size_t size = polygons + 10; size < cellData - 1; size += 3)
    {
      ExpectRefused(file.substr(0, size), { "truncated", "POLYGONS" });
    }
  }
  // Cut inside the point scalars: refused at once for the size, or while read when the file
  // shrinks under the check.
  const std::string file = Binary(false);
  const std::string cut = file.substr(0, file.find("MET") - 8);
  ExpectRefused(cut, { "POINT_DATA SCALARS 'height' announces 4 float values, more than the 10" });
  std::istringstream shrunk(cut);
  try
  {
    CheckLegacyVtk(shrunk, "test.vtk", file.size());
    ADD_FAILURE() << "no error";
  }
  catch (const FileError& error)
  {
    EXPECT_NE(
      std::string(error.what()).find("announces 4 float values (16 bytes), the file holds 2"),
      std::string::npos)
      << error.what();
  }
}

TEST(LegacyVtkCheck, TruncatedOffsetCellsAreRefused)
{
  // A version 5.1 file cut inside POLYGONS, ASCII and BINARY.
  const std::size_t cut = kAscii51.find("0 2 3 \nCELL_DATA");
  ExpectRefused(
    kAscii51.substr(0, cut), { "truncated: POLYGONS CONNECTIVITY announces 6 vtktypeint64" });
  ExpectRefused(kAscii51.substr(0, kAscii51.find("CONNECTIVITY")),
    { "truncated", "before the CONNECTIVITY of POLYGONS" });
  const std::string binary = Binary(true);
  ExpectRefused(binary.substr(0, binary.find("CONNECTIVITY") + 40),
    { "truncated: POLYGONS CONNECTIVITY announces 6 vtktypeint64 values" });
  // The version as VTK reads it (sscanf's %d cuts -4294967291 to 5): the cells are offsets.
  ExpectRefused(Triangle("POLYGONS 1 4\n3 0 1 2\n", "-4294967291.2"), { "expected 'OFFSETS'" });
  EXPECT_EQ(ErrorOf(Triangle("POLYGONS 1 4\n3 0 1 2\n", "4294967297.0")), ""); // version 1
  // Legacy cells in a 5.1 file.
  ExpectRefused(
    Triangle("POLYGONS 1 4\n3 0 1 2\n", "5.1"), { "POLYGONS: expected 'OFFSETS'", "found '3'" });
}

TEST(LegacyVtkCheck, OffsetsMustRunFromZeroToTheConnectivitySize)
{
  auto cells = [](const std::string& offsets, const std::string& connectivity,
                 const std::string& counts = "3 6", const std::string& types = "vtktypeint64")
  {
    return Triangle("POLYGONS " + counts + "\nOFFSETS " + types + "\n" + offsets +
                      "\nCONNECTIVITY vtktypeint64\n" + connectivity + "\n",
      "5.1");
  };
  EXPECT_EQ(ErrorOf(cells("0 3 6", "0 1 2 0 2 1")), "");
  ExpectRefused(cells("1 3 6", "0 1 2 0 2 1"), { "POLYGONS OFFSETS: the first offset is 1" });
  ExpectRefused(cells("0 4 3", "0 1 2 0 2 1"), { "offset 2 (3) is smaller" });
  ExpectRefused(cells("0 3 1000000", "0 1 2 0 2 1"), { "offset 2 is 1000000, past the 6" });
  ExpectRefused(cells("0 3 5", "0 1 2 0 2 1"), { "the last offset is 5", "announces 6" });
  ExpectRefused(cells("0 3 6", "0 1 2 0 2 1", "3 6", "int"),
    { "CONNECTIVITY is vtktypeint64 but OFFSETS int" });
  ExpectRefused(cells("0 3 6", "0 1 2 0 2 1", "3 6", "float"), { "OFFSETS: type float" });
  ExpectRefused(cells("0", "", "0 6"), { "announces 0 offsets but 6 connectivity values" });
  ExpectRefused(cells("0 3 6", "0 1 2 0 2 1", "3 -6"), { "expected the connectivity count" });
}

TEST(LegacyVtkCheck, HugeCountsInATinyFileAreRefusedAtOnce)
{
  const auto start = std::chrono::steady_clock::now();
  ExpectRefused(Triangle("POLYGONS 1000000000 1000000000\n3 0 1 2\n"),
    { "truncated: POLYGONS announces 1000000000 cells in 1000000000 values" });
  ExpectRefused(Triangle("POLYGONS 1000000000 4000000000\n", "5.1"),
    { "truncated: POLYGONS announces 1000000000 offsets" });
  ExpectRefused("# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
                "POINTS 9223372036854775807 float\n",
    { "truncated: POINTS announces 9223372036854775807 tuples" });
  ExpectRefused(Triangle("FIELD f 2000000000\n"), { "FIELD 'f' announces 2000000000 arrays" });
  ExpectRefused(Triangle("FIELD f 1\na 2147483647 4611686018427387904 double\n"),
    { "FIELD 'f' array 'a' announces 4611686018427387904 tuples of 2147483647" });
  ExpectRefused(Triangle("POLYGONS 1 4\n3 0 1 2\nPOINT_DATA 3\nLOOKUP_TABLE t 2000000000\n"),
    { "LOOKUP_TABLE 't' announces 2000000000 colours" });
  ExpectRefused(Triangle("FIELD f 1\na 2000000000 0 float\nMETADATA\nCOMPONENT_NAMES\nx\n"),
    { "COMPONENT_NAMES announces 2000000000 names, more than the 2 bytes left" });
  // A binary string of 2^62 bytes.
  Bytes strings;
  strings.Text("# vtk DataFile Version 4.2\nt\nBINARY\nDATASET POLYDATA\nFIELD f 1\ns 1 1 string\n")
    .Value<std::uint64_t>((std::uint64_t(1) << 62) - 1) // the 8-byte form
    .Text("ab\n");
  ExpectRefused(strings.Data, { "string 0 announces 4611686018427387903 bytes, only 3 are left" });
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(LegacyVtkCheck, AttributeCountsMustMatchTheDataset)
{
  const std::string triangle = "POLYGONS 1 4\n3 0 1 2\n";
  ExpectRefused(
    Triangle(triangle + "POINT_DATA 4\nSCALARS s float\nLOOKUP_TABLE default\n0 1 2 3\n"),
    { "POINT_DATA announces 4 points, the dataset has 3" });
  ExpectRefused(Triangle(triangle + "CELL_DATA 2\n"), { "CELL_DATA announces 2 cells" });
  ExpectRefused(Triangle(triangle + "CELL_DATA 1\nPOINT_DATA 2\n"), { "POINT_DATA announces 2" });
  ExpectRefused(Triangle(triangle + "CELL_DATA 1\nFIELD f 1\na 1 2 float\n0 1\n"),
    { "CELL_DATA FIELD 'f' array 'a' has 2 tuples, CELL_DATA has 1" });
  ExpectRefused(Triangle(triangle + "CELL_DATA 1\nPOINT_DATA 3\nCELL_DATA 1\n"),
    { "a second CELL_DATA section" });
  ExpectRefused(Triangle(triangle + "POINT_DATA 3\nPOINT_DATA 3\n"), { "a second POINT_DATA" });
  ExpectRefused(
    Triangle(triangle + "POINT_DATA 3\nTEXTURE_COORDINATES t 4 float\n"), { "dimension 4" });
  ExpectRefused(Triangle(triangle + "POINT_DATA 3\nSCALARS s float 0\n"),
    { "expected the component count or 'LOOKUP_TABLE', found '0'" });
  ExpectRefused(Triangle(triangle + "POINT_DATA 3\nSCALARS s float 1\nTABLE default\n0 1 2\n"),
    { "expected 'LOOKUP_TABLE', found 'TABLE'" });
  ExpectRefused(Triangle(triangle + "POINT_DATA 3\nNORMALS n float\n0 0 1 0 0 1 0 0\n"),
    { "truncated: POINT_DATA NORMALS 'n' announces 9 values, the file ends after 8" });
  ExpectRefused(Triangle(triangle + "CELL_DATA 1\nEDGE_FLAGS e int\n1\n"),
    { "unknown section 'EDGE_FLAGS' in CELL_DATA" });
}

TEST(LegacyVtkCheck, AsciiValuesMustBeNumbersVtkReads)
{
  auto scalars = [](const std::string& type, const std::string& values)
  {
    return Triangle("POINT_DATA 3\nSCALARS s " + type + "\nLOOKUP_TABLE default\n" + values + "\n");
  };
  EXPECT_EQ(ErrorOf(scalars("float", "1e-50 3.4e38 -0.0")), "");
  ExpectRefused(scalars("float", "0 nan 1"), { "value 1, 'nan', is not a number" });
  ExpectRefused(scalars("double", "0 1 inf"), { "'inf'" });
  ExpectRefused(scalars("float", "0 1 1e39"), { "'1e39'" });
  ExpectRefused(scalars("double", "0 1 1e309"), { "'1e309'" });
  ExpectRefused(scalars("double", "0 1 0x10"), { "'0x10'" });
  ExpectRefused(scalars("double", "0 1 1,5"), { "'1,5'" });
  ExpectRefused(scalars("int", "0 1 1.5"), { "'1.5', is not an integer of type int" });
  ExpectRefused(scalars("short", "0 1 40000"), { "'40000', is not an integer of type short" });
  ExpectRefused(scalars("unsigned_int", "0 1 -1"), { "'-1'" });
  ExpectRefused(scalars("vtkIdType", "0 1 3000000000"), { "type vtkIdType" }); // read as int
  ExpectRefused(Triangle("POINTS 3 float\n"), { "truncated: POINTS announces 3 tuples of 3" });
  ExpectRefused(Triangle("POINT_DATA three\n"), { "POINT_DATA: expected the count" });
  // A count of 100 zeros and junk: VTK reads the zeros and the junk as one number.
  ExpectRefused(
    Triangle("FIELD f " + std::string(100, '0') + "7x\n"), { "expected the array count" });
  ExpectRefused(scalars("quaternion", "0 1 2"), { "unknown type 'quaternion'" });
  ExpectRefused(scalars("string", "a\nb\nc"), { "string values are not numbers" });
}

TEST(LegacyVtkCheck, UnknownSectionsAreRefused)
{
  ExpectRefused(Triangle("QUADS 1 5\n"), { "line 7: unknown section 'QUADS'" });
  ExpectRefused(
    Triangle("POINT_DATA 3\nVELOCITY v float\n"), { "unknown section 'VELOCITY' in POINT_DATA" });
  ExpectRefused(Triangle("POLYGONS 1 4\n3 0 1 2 junk\n"), { "unknown section 'junk'" });
}

TEST(LegacyVtkCheck, MessagesQuoteFileTextSafely)
{
  const std::string message = ErrorOf(Triangle(std::string(100, 'Q') + "\x01\xFF\n"));
  EXPECT_NE(message.find("'" + std::string(40, 'Q') + "...'"), std::string::npos) << message;
  const std::string binary = ErrorOf(Triangle("\x01\xFFQ 1\n"));
  EXPECT_NE(binary.find("'\\x01\\xFFQ'"), std::string::npos) << binary;
}

TEST(LegacyVtkCheck, SpacesThatWouldHangVtkAreRefused)
{
  // 256 spaces (or '\r's) after an array's values: vtkDataReader peeks at them for ever.
  ExpectRefused(Triangle(std::string(300, ' ') + "\nPOLYGONS 1 4\n3 0 1 2\n"),
    { "POINTS: 256 spaces after the values" });
  EXPECT_EQ(ErrorOf(Triangle(std::string(255, ' ') + "\nPOLYGONS 1 4\n3 0 1 2\n")), "");
  EXPECT_EQ(ErrorOf(Triangle(std::string(200, ' '))), ""); // fewer to the end: no hang
  ExpectRefused(Triangle(std::string(100, ' ') + std::string(200, '\r')), { "256 spaces" });
}

TEST(LegacyVtkCheck, MetadataIsReadAsVtkReadsIt)
{
  const std::string scalars =
    "POINT_DATA 3\nSCALARS s float 2\nLOOKUP_TABLE default\n0 1 2 3 4 5\n";
  auto with = [&](const std::string& metadata) { return Triangle(scalars + metadata); };
  // Component names may be any line, a blank one too; the block ends at a blank line.
  EXPECT_EQ(ErrorOf(with("METADATA\nCOMPONENT_NAMES\nNORMALS\n\nunknown line\n\n")), "");
  // A string-vector key: "DATA n" and n lines.
  EXPECT_EQ(ErrorOf(with("METADATA\nINFORMATION 2\nNAME K LOCATION L\nDATA 2\nPOINT_DATA\n"
                         "x%20y\nNAME R LOCATION vtkDataArray\nDATA 2 0 1\n\n")),
    "");
  ExpectRefused(with("METADATA\nCOMPONENT_NAMES\nx\n"),
    { "truncated: POINT_DATA SCALARS 's' METADATA: COMPONENT_NAMES announces 2 names" });
  ExpectRefused(with("METADATA\nINFORMATION 3\nNAME K LOCATION L\nDATA 1\n\nPOLYGONS 1 4\n"),
    { "INFORMATION announces 3 keys, the block holds 1" });
  ExpectRefused(with("METADATA\nINFORMATION 1\nNAME K LOCATION L\n\n"),
    { "INFORMATION key 'K LOCATION L': expected 'DATA'" });
  ExpectRefused(with("METADATA\nINFORMATION 1\nNAME K LOCATION L\nDATA 3 0 1\n\n"),
    { "DATA announces 3 values, its line holds 2" });
  ExpectRefused(with("METADATA\nINFORMATION 1\nNAME K LOCATION L\nDATA 2\nx\n\n\n"),
    { "a blank line among its 2 strings" });
  ExpectRefused(with("METADATA\nCOMPONENT_NAMES\nx%\ny\n\n"), { "component name 'x%'" });
  // A key VTK does not know makes it count the keys differently: no line of the block may look
  // like a new METADATA entry.
  ExpectRefused(with("METADATA\nINFORMATION 2\nNAME K LOCATION L\nDATA 1.5\nINFORMATION 9\n\n"),
    { "'INFORMATION 9' among its keys" });
  ExpectRefused(with("METADATA\nINFORMATION 1\nNAME K LOCATION L\nDATA 1\ncomponent_names\n\n"),
    { "'component_names' among its 1 strings" });
  // VTK's string-vector keys are told by name.
  EXPECT_EQ(ErrorOf(with("METADATA\nINFORMATION 1\nNAME SELECTORS LOCATION vtkSelectionNode\n"
                         "DATA 1\nNAME\n\n")),
    "");
  // A number key that holds no number, then another key: VTK's reader loops for ever. A
  // string key may hold anything.
  ExpectRefused(with("METADATA\nINFORMATION 2\nNAME GUI_HIDE LOCATION vtkAbstractArray\n"
                     "DATA \xCC\nNAME K LOCATION L\nDATA 1\n\n"),
    { "DATA '\\xCC' is not a number, and more keys follow" });
  EXPECT_EQ(ErrorOf(with("METADATA\nINFORMATION 2\nNAME UNITS_LABEL LOCATION vtkDataArray\n"
                         "DATA mm\nNAME K LOCATION L\nDATA 1\n\n")),
    "");
  // After a blank line, METADATA is a section VTK does not know.
  ExpectRefused(with("\n  METADATA\n"), { "unknown section 'METADATA'" });
}

TEST(LegacyVtkCheck, StringArrays)
{
  const std::string head = "POLYGONS 1 4\n3 0 1 2\nPOINT_DATA 3\nFIELD f 1\nnames 1 3 string\n";
  EXPECT_EQ(ErrorOf(Triangle(head + "a\n\nc%20d\n")), "");
  ExpectRefused(Triangle(head + "a\nb\n"), { "announces 3 strings, the file ends after 2" });
  // DecodeString reads past a '%' less than two bytes from the end of a short string.
  ExpectRefused(Triangle(head + "a\n%\nc\n"), { "string 1 '%' is too short" });
  ExpectRefused(Triangle("FIELD f 1\n%4 1 1 float\n0\n"), { "array name '%4'" });
  ExpectRefused(Triangle("POINT_DATA 3\nVECTORS % float\n"), { "VECTORS name '%'" });
  // Binary: lengths of 1, 2, 4 and 8 bytes; one past the end of the file.
  Bytes file;
  file.Text("# vtk DataFile Version 4.2\nt\nBINARY\nDATASET POLYDATA\nFIELD f 1\ns 1 2 string\n")
    .Text("\xC1z")
    .Value<std::uint16_t>(0x8000 | 200)
    .Text("xy\n");
  ExpectRefused(file.Data, { "string 1 announces 200 bytes, only 3 are left" });
}

TEST(LegacyVtkCheck, Files)
{
  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() /
    ("pqmesh-legacy-vtk-" +
      std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::filesystem::create_directories(folder);
  const std::string missing = (folder / "missing.vtk").string();
  try
  {
    CheckLegacyVtk(missing);
    ADD_FAILURE() << "no error for a missing file";
  }
  catch (const FileError& error)
  {
    EXPECT_EQ(std::string(error.what()), missing + ": no such file");
  }
  EXPECT_THROW(CheckLegacyVtk(folder.string()), FileError);
  const std::string good = (folder / "good.vtk").string();
  const std::string cut = (folder / "cut.vtk").string();
  std::ofstream(good, std::ios::binary) << Binary(true);
  std::ofstream(cut, std::ios::binary) << Binary(true).substr(0, 300);
  EXPECT_NO_THROW(CheckLegacyVtk(good));
  try
  {
    CheckLegacyVtk(cut);
    ADD_FAILURE() << "no error for a cut file";
  }
  catch (const FileError& error)
  {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(cut + ": byte ", 0), 0u) << message;
    EXPECT_NE(message.find("truncated: POLYGONS CONNECTIVITY"), std::string::npos) << message;
  }
  std::filesystem::remove_all(folder);
}

TEST(LegacyVtkCheck, VtkWriterFilesOnDisk)
{
  // The fuzz corpus' seeds: spheres with point and field arrays that VTK 9.1's
  // vtkPolyDataWriter wrote, ASCII and BINARY, file versions 4.2 and 5.1.
  std::vector<std::string> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(
         std::string(PQMESH_SOURCE_DIR) + "/Testing/Fuzz/corpus/vtk", error))
  {
    files.push_back(entry.path().string());
  }
  ASSERT_EQ(files.size(), 4u);
  for (const std::string& file : files)
  {
    EXPECT_NO_THROW(CheckLegacyVtk(file)) << file;
  }
}

} // namespace
} // namespace pqmesh
