#include "IO/ObjReader.h"

#include "Support/Text.h"

#include "IO/InputFile.h"
#include "IO/TokenStream.h"
#include "Mesh/MeshValidation.h"

#include <algorithm>
#include <fstream>
#include <limits>

namespace pqmesh
{

PolygonMesh ReadObj(std::istream& in, const std::string& name)
{
  std::vector<double> xyz;
  PolygonMesh mesh;
  std::vector<std::size_t> faceLines;
  std::string line;
  std::size_t lineNumber = 0;
  auto fail = [&](const std::string& defect)
  { throw FileError(name, "line " + std::to_string(lineNumber) + ": " + defect); };
  while (std::getline(in, line))
  {
    ++lineNumber;
    if (lineNumber == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
    {
      line.erase(0, 3); // a UTF-8 byte order mark
    }
    // Comments end at the line's end: cut them before looking for a continuation, so that a
    // comment ending in '\' (a Windows path) does not swallow the next line.
    auto stripComment = [](std::string& text)
    {
      const std::size_t hash = text.find('#');
      if (hash != std::string::npos)
      {
        text.erase(hash);
      }
      while (!text.empty() && (text.back() == '\r' || text.back() == ' ' || text.back() == '\t'))
      {
        text.pop_back();
      }
    };
    stripComment(line);
    // A trailing backslash joins the next line.
    while (!line.empty() && line.back() == '\\')
    {
      line.pop_back();
      std::string next;
      if (!std::getline(in, next))
      {
        break;
      }
      ++lineNumber;
      stripComment(next);
      line += " " + next;
    }
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword))
    {
      continue;
    }
    if (keyword == "v")
    {
      if (xyz.size() / 3 >= kMaxElements)
      {
        fail("more vertices than pqmesh handles (" + std::to_string(kMaxElements) + ")");
      }
      std::string token;
      for (int k = 0; k < 3; ++k)
      {
        double value = 0;
        if (!(words >> token))
        {
          fail("a vertex needs three coordinates");
        }
        if (!ParseDouble(token, value))
        {
          fail("'" + PrintableText(token) + "' is not a number");
        }
        xyz.push_back(value);
      }
    }
    else if (keyword == "f")
    {
      const long long numVertices = static_cast<long long>(xyz.size() / 3);
      std::size_t corners = 0;
      for (std::string token; words >> token; ++corners)
      {
        // The vertex index is what comes before the first '/'.
        const std::string vertex = token.substr(0, token.find('/'));
        long long id = 0;
        if (!ParseInteger(vertex, id))
        {
          fail("'" + PrintableText(token) + "' is not a vertex index");
        }
        if (id == 0)
        {
          fail("vertex index 0 (OBJ indices start at 1)");
        }
        if (mesh.Polygons.Values.size() >= kMaxElements)
        {
          fail("more face indices than pqmesh handles (" + std::to_string(kMaxElements) + ")");
        }
        // Negative indices count back from the last vertex read so far.
        id = id > 0 ? id - 1 : numVertices + id;
        mesh.Polygons.Values.push_back(
          static_cast<Index>(std::clamp<long long>(id, -1, std::numeric_limits<Index>::max())));
      }
      if (corners < 3)
      {
        fail("a face with " + std::to_string(corners) + " vertices; a face needs at least 3");
      }
      mesh.Polygons.Offsets.push_back(static_cast<Index>(mesh.Polygons.Values.size()));
      faceLines.push_back(lineNumber);
    }
  }
  if (lineNumber == 0)
  {
    throw FileError(name, "the file is empty");
  }
  mesh.Coordinates =
    Eigen::Map<const Points>(xyz.data(), 3, static_cast<Eigen::Index>(xyz.size() / 3));
  CheckPolygonIndices(static_cast<std::size_t>(mesh.Coordinates.cols()), mesh.Polygons, faceLines);
  return mesh;
}

PolygonMesh ReadObj(const std::string& path)
{
  std::ifstream in = OpenInputFile(path);
  return ReadObj(in, path);
}

} // namespace pqmesh
