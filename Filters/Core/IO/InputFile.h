// What the file readers of the core share: opening a file with clear errors, and the final
// check of face indices.
#pragma once

#include "Support/Types.h"

#include <fstream>
#include <string>
#include <vector>

namespace pqmesh
{

/// Opens `path` for reading (binary mode). Throws FileError: no such file, a directory, or a
/// file that cannot be opened.
std::ifstream OpenInputFile(const std::string& path);

/// Throws MeshDefectError (IndexOutOfRange) when a polygon refers to a vertex that does not
/// exist. `lines`, if given, holds each polygon's line in the file, for the message.
void CheckPolygonIndices(std::size_t numPoints, const CompressedRows& polygons,
  const std::vector<std::size_t>& lines = {});

} // namespace pqmesh
