/**
 * @class   vtkPQMeshReader
 * @brief   reads a surface mesh from any format pqmesh supports, chosen by extension
 *
 * Reads .vtp (VTK XML), .vtk (legacy VTK polydata) and .stl through VTK's readers, and .obj,
 * .off and .ply through pqmesh's own (pqmesh::ReadObj, ReadOff, ReadPly), which check every
 * value: VTK 9.1 has no OFF reader, its PLY reader crashes on truncated binary files, and its
 * OBJ reader reads "nan" as 0 and gives every corner with its own normal index a point of its
 * own. From OBJ, OFF and PLY only the points and faces are read (no colours, normals or texture
 * coordinates). The extension is matched without regard to case.
 *
 * STL stores corners, not shared vertices: with MergeCoincidentPoints on (the default) corners
 * at exactly the same position are merged (by sorting; no tolerance) so that the mesh is
 * connected, and GetNumberOfMergedPoints() says how many were removed. Triangles that collapse
 * are kept, for vtkPQMeshValidator to report (vtkSTLReader's own merging drops them). A binary
 * STL whose size does not match its triangle count is rejected.
 *
 * A VTK reader that warns (truncated binary data, for one) is taken to have failed: what it
 * returns then is not a mesh to trust. Its warnings and errors, also those VTK sends to the
 * output window rather than to an observer, are gathered into this reader's one error.
 *
 * On failure the reader reports an error that names the file and the defect, sets the error
 * code (vtkErrorCode::FileNotFoundError, UnrecognizedFileTypeError, FileFormatError, or
 * vtkPQErrorCode::BadInputError) and produces an empty output. Errors of the underlying VTK
 * readers are gathered into that one message instead of reaching the output window.
 *
 * @sa vtkPQMeshValidator, vtkPQMeshWriter
 */
#ifndef vtkPQMeshReader_h
#define vtkPQMeshReader_h

#include "PQMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For GetFormatForFileName

class PQMESHFILTERS_EXPORT vtkPQMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPQMeshReader* New();
  vtkTypeMacro(vtkPQMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Merge the coincident corners of STL files. Default: on.
  vtkSetMacro(MergeCoincidentPoints, bool);
  vtkGetMacro(MergeCoincidentPoints, bool);
  vtkBooleanMacro(MergeCoincidentPoints, bool);
  ///@}

  /// Points removed by merging in the last read.
  vtkGetMacro(NumberOfMergedPoints, vtkIdType);

  /// The format of the last file read ("vtp", "vtk", "obj", "ply", "stl", "off"), or "".
  const char* GetFormat() const { return this->Format.c_str(); }

  /// The format pqmesh reads a file of this name as ("vtp", ... ), or "" if none.
  static std::string GetFormatForFileName(const std::string& fileName);

protected:
  vtkPQMeshReader();
  ~vtkPQMeshReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  bool MergeCoincidentPoints = true;
  vtkIdType NumberOfMergedPoints = 0;
  std::string Format;

private:
  vtkPQMeshReader(const vtkPQMeshReader&) = delete;
  void operator=(const vtkPQMeshReader&) = delete;
};

#endif
