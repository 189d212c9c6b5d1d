// A reader for Wavefront OBJ meshes (the geometry: v and f statements).
#pragma once

#include "Mesh/PolygonMesh.h"

#include <istream>
#include <string>

namespace pqmesh
{

/// Reads the vertices ("v x y z [w]") and faces ("f" with any of the index forms v, v/vt,
/// v/vt/vn, v//vn, and negative relative indices) of an OBJ file. Faces refer to the vertex
/// table itself, so a file that gives every corner its own normal or texture index (like
/// spot.obj) keeps its connectivity. Texture coordinates, normals, groups, materials, lines and
/// points are ignored; so are '#' comments, and '\' continues a line.
///
/// Throws FileError naming the file, the line and the defect (too few coordinates, a number that
/// is not one, an index of 0, a face with fewer than three vertices) and MeshDefectError
/// (IndexOutOfRange) for a face that refers to a vertex the file does not have. "nan" and "inf"
/// coordinates are read as such, for validation to report.
PolygonMesh ReadObj(const std::string& path);

/// The same from a stream; `name` is used in messages.
PolygonMesh ReadObj(std::istream& in, const std::string& name);

} // namespace pqmesh
