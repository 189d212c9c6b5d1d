// A structural check of legacy .vtk POLYDATA files, run before VTK reads them: VTK 9.1's
// vtkPolyDataReader crashes (SIGSEGV, bad_alloc) or hangs on truncated and inconsistent files.
#pragma once

#include <cstdint>
#include <istream>
#include <string>

namespace pqmesh
{

/// Walks a legacy VTK file (versions 1.0 to 5.1, ASCII or BINARY) section by section, the way
/// VTK 9.1's vtkPolyDataReader and vtkDataReader read it, without keeping its data: linear in
/// the file's size, constant memory. Returns if VTK can read every section; returns at once,
/// checking nothing more, when the dataset is not POLYDATA (the caller refuses those).
///
/// Checked: the header (the "# vtk DataFile Version" line, the title, ASCII/BINARY, DATASET);
/// POINTS; VERTICES, LINES, POLYGONS and TRIANGLE_STRIPS in the legacy layout ("ncells size",
/// each cell "npts id..." and the sizes adding up) and in the 5.x layout (OFFSETS from 0, not
/// decreasing, ending at the CONNECTIVITY count); FIELD (top level and in the attributes);
/// POINT_DATA and CELL_DATA (their count is the dataset's) with SCALARS, LOOKUP_TABLE,
/// COLOR_SCALARS, VECTORS, NORMALS, TEXTURE_COORDINATES, TENSORS, TENSORS6, GLOBAL_IDS,
/// PEDIGREE_IDS and EDGE_FLAGS; every array type of the legacy format (string and variant
/// arrays included) and the METADATA blocks (COMPONENT_NAMES, INFORMATION) after an array.
/// ASCII values must be numbers VTK's reader accepts (integers for integer types, within the
/// type's range; no nan or inf). Point ids are not range-checked here (mesh validation
/// reports them).
///
/// Throws FileError naming the file, the line (ASCII) or byte offset (BINARY), the section and
/// the defect: "truncated: POLYGONS announces 8 values, the file ends after 4", a count that
/// cannot fit in the file (refused before reading), a cell that runs past its data, an unknown
/// section, a value that is not a number. Quoted file text is cut to 40 characters and its
/// non-printable bytes shown as \xNN.
void CheckLegacyVtk(const std::string& path);

/// The same from a stream; `name` is used in messages; `size` is the number of bytes `in`
/// holds (the file's size), which bounds the counts a section may announce.
void CheckLegacyVtk(std::istream& in, const std::string& name, std::uintmax_t size);

} // namespace pqmesh
