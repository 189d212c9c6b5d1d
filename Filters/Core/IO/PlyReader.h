// A reader for Stanford PLY meshes (ASCII and binary), strict about truncated and malformed
// files: VTK 9.1's vtkPLYReader crashes on a truncated binary file.
#pragma once

#include "Mesh/PolygonMesh.h"

#include <istream>
#include <string>

namespace pqmesh
{

/// Reads the x, y, z properties of the "vertex" element and the vertex-index list ("vertex_indices"
/// or "vertex_index") of the "face" element; every other element and property is read past and
/// ignored. Formats: ascii, binary_little_endian and binary_big_endian 1.0, with every PLY scalar
/// type (char ... double, int8 ... float64) for any property.
///
/// Throws FileError naming the file and the defect (no PLY header, unknown format or type, no
/// vertex element or x/y/z, a file that ends before its elements do, a face with fewer than three
/// vertices, a count that cannot be right) and MeshDefectError (IndexOutOfRange) for a face that
/// refers to a vertex the file does not have.
PolygonMesh ReadPly(const std::string& path);

/// The same from a stream; `name` is used in messages; `size` (bytes, if known) bounds the
/// counts a binary header may announce.
PolygonMesh ReadPly(std::istream& in, const std::string& name, std::size_t size = 0);

} // namespace pqmesh
