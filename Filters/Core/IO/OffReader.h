// A reader for Object File Format (.off) meshes: VTK 9.1 has none.
#pragma once

#include "Mesh/PolygonMesh.h"

#include <istream>
#include <string>

namespace pqmesh
{

/// Reads an ASCII OFF file: the header keyword (OFF, COFF, NOFF, CNOFF, STOFF, ...) with the
/// counts on the same or the next line, then the vertices (extra values such as colours or
/// normals after x y z are ignored) and the faces ("n i1 ... in", optional colour after).
/// Comments (#) and blank lines may appear anywhere, line ends may be LF or CRLF.
///
/// Throws FileError naming the file, the line and the defect (missing file, no OFF header,
/// binary or 4D OFF, bad counts, too few values, a face with fewer than 3 vertices, a file
/// that ends early), and MeshDefectError (IndexOutOfRange) when a face refers to a vertex the
/// file does not have.
PolygonMesh ReadOff(const std::string& path);

/// The same from a stream; `name` is used in messages.
PolygonMesh ReadOff(std::istream& in, const std::string& name);

} // namespace pqmesh
