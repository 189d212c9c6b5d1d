#include "IO/InputFile.h"

#include "Mesh/MeshValidation.h"
#include "Support/Error.h"

#include <filesystem>

namespace pqmesh
{

std::ifstream OpenInputFile(const std::string& path)
{
  std::error_code error;
  if (!std::filesystem::exists(path, error))
  {
    throw FileError(path, "no such file");
  }
  if (std::filesystem::is_directory(path, error))
  {
    throw FileError(path, "is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw FileError(path, "cannot open the file");
  }
  return in;
}

void CheckPolygonIndices(
  std::size_t numPoints, const CompressedRows& polygons, const std::vector<std::size_t>& lines)
{
  MeshIssue range = CheckIndexRange(numPoints, polygons);
  if (range.Count == 0)
  {
    return;
  }
  const auto first = static_cast<std::size_t>(range.Elements.front());
  if (first < lines.size())
  {
    range.Message = "line " + std::to_string(lines[first]) + ": " + range.Message;
  }
  throw MeshDefectError(std::move(range), 0);
}

} // namespace pqmesh
