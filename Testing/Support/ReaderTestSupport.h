// For the tests of the core's file readers: run a reader on text, get its error.
#pragma once

#include "Mesh/PolygonMesh.h"
#include "Support/Error.h"

#include <sstream>
#include <string>

namespace pqmesh
{
namespace testing
{

/// Reads `bytes` with `read(std::istream&, const std::string& name, std::size_t size)`.
template<class Reader>
PolygonMesh ReadText(Reader read, const std::string& bytes, const std::string& name)
{
  std::istringstream in(bytes);
  return read(in, name, bytes.size());
}

/// The FileError message the reader gives for `bytes`, or "" if it reads them.
template<class Reader>
std::string FileErrorOf(Reader read, const std::string& bytes, const std::string& name)
{
  try
  {
    ReadText(read, bytes, name);
  }
  catch (const FileError& error)
  {
    return error.what();
  }
  return "";
}

} // namespace testing
} // namespace pqmesh
