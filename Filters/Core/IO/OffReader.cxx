#include "IO/OffReader.h"

#include "Support/Text.h"

#include "IO/InputFile.h"
#include "IO/TokenStream.h"
#include "Mesh/MeshValidation.h"

#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace pqmesh
{

PolygonMesh ReadOff(std::istream& in, const std::string& name)
{
  TokenStream tokens(in, name);
  std::string keyword;
  if (!tokens.Next(keyword))
  {
    throw FileError(name, "the file is empty");
  }

  // Header keyword: [ST][C][N][4][n]OFF, optionally followed by the counts.
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
  {
    tokens.Fail("not an OFF file (it must start with the keyword OFF, found '" +
                PrintableText(keyword) + "')");
  }
  const std::string prefix = keyword.substr(0, keyword.size() - 3);
  if (prefix.find('4') != std::string::npos || prefix.find('n') != std::string::npos)
  {
    tokens.Fail("only three-dimensional OFF is supported (header '" + keyword + "')");
  }
  if (prefix.find_first_not_of("STCN") != std::string::npos)
  {
    tokens.Fail("unknown OFF header keyword '" + keyword + "'");
  }
  std::string token;
  if (tokens.MoreOnLine())
  {
    tokens.Next(token);
    if (token == "BINARY")
    {
      tokens.Fail("binary OFF is not supported; convert the file to ASCII OFF");
    }
  }
  else if (!tokens.Next(token))
  {
    tokens.Fail("the file ends before the vertex and face counts");
  }
  long long numVertices = -1;
  long long numFaces = -1;
  std::string second;
  if (!ParseInteger(token, numVertices) || !tokens.Next(second) ||
      !ParseInteger(second, numFaces) || numVertices < 0 || numFaces < 0)
  {
    tokens.Fail("expected the counts 'vertices faces [edges]'");
  }
  tokens.SkipRestOfLine(); // the edge count, unused
  if (numVertices > static_cast<long long>(kMaxElements) ||
      numFaces > static_cast<long long>(kMaxElements))
  {
    tokens.Fail(
      "the counts are too large for pqmesh (at most " + std::to_string(kMaxElements) + ")");
  }

  PolygonMesh mesh;
  // Do not trust the counts for memory: a corrupt header must not allocate gigabytes up front.
  constexpr long long kReserveLimit = 1 << 20;
  std::vector<double> coordinates;
  coordinates.reserve(3 * static_cast<std::size_t>(std::min(numVertices, kReserveLimit)));
  for (long long v = 0; v < numVertices; ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!tokens.Next(token))
      {
        tokens.Fail("the file ends after " + std::to_string(v) + " of " +
                    std::to_string(numVertices) + " vertices");
      }
      double value = 0;
      if (!ParseDouble(token, value))
      {
        tokens.Fail(
          "vertex " + std::to_string(v) + ": '" + PrintableText(token) + "' is not a number");
      }
      coordinates.push_back(value);
    }
    tokens.SkipRestOfLine(); // colours, normals, texture coordinates
  }
  mesh.Coordinates =
    Eigen::Map<const Points>(coordinates.data(), 3, static_cast<Eigen::Index>(numVertices));

  CompressedRows& polygons = mesh.Polygons;
  polygons.Offsets.reserve(static_cast<std::size_t>(std::min(numFaces, kReserveLimit)) + 1);
  std::vector<std::size_t> faceLines;
  for (long long f = 0; f < numFaces; ++f)
  {
    if (!tokens.Next(token))
    {
      tokens.Fail(
        "the file ends after " + std::to_string(f) + " of " + std::to_string(numFaces) + " faces");
    }
    faceLines.push_back(tokens.Line());
    long long size = 0;
    if (!ParseInteger(token, size))
    {
      tokens.Fail(
        "face " + std::to_string(f) + ": '" + PrintableText(token) + "' is not a vertex count");
    }
    if (size < 3)
    {
      tokens.Fail("face " + std::to_string(f) + " has " + std::to_string(size) +
                  " vertices; a face needs at least 3");
    }
    for (long long k = 0; k < size; ++k)
    {
      if (!tokens.Next(token))
      {
        tokens.Fail("the file ends inside face " + std::to_string(f));
      }
      long long id = 0;
      if (!ParseInteger(token, id))
      {
        tokens.Fail(
          "face " + std::to_string(f) + ": '" + PrintableText(token) + "' is not a vertex index");
      }
      if (polygons.Values.size() >= kMaxElements)
      {
        tokens.Fail("more face indices than pqmesh handles (" + std::to_string(kMaxElements) + ")");
      }
      // Out-of-range values are kept (clamped to Index) and reported below as a mesh defect.
      polygons.Values.push_back(static_cast<Index>(
        std::max<long long>(-1, std::min<long long>(id, std::numeric_limits<Index>::max()))));
    }
    polygons.Offsets.push_back(static_cast<Index>(polygons.Values.size()));
    tokens.SkipRestOfLine(); // an optional colour
  }
  // More than the header announces: a file whose counts were not updated (or two meshes in
  // one), which reading only the announced part would silently cut.
  if (tokens.Next(token))
  {
    tokens.Fail("data after the " + std::to_string(numFaces) + " faces the header announces ('" +
                PrintableText(token) + "'): the counts do not match the file");
  }

  CheckPolygonIndices(static_cast<std::size_t>(numVertices), polygons, faceLines);
  return mesh;
}

PolygonMesh ReadOff(const std::string& path)
{
  std::ifstream in = OpenInputFile(path);
  return ReadOff(in, path);
}

} // namespace pqmesh
