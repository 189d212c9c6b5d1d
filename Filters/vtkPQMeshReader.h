/**
 * @class   vtkPQMeshReader
 * @brief   reads a surface mesh from any format pqmesh supports, chosen by extension
 *
 * Reads .vtp (VTK XML), .vtk (legacy VTK polydata), .obj and .stl through VTK's readers, and
 * .off and .ply through pqmesh's own (pqmesh::ReadOff, pqmesh::ReadPly: VTK 9.1 has no OFF reader
 * and its PLY reader crashes on truncated binary files). From PLY and OFF only the points and
 * faces are read (no colours or normals). The extension is matched without regard to case.
 *
 * OBJ and STL store corners rather than shared vertices: vtkOBJReader gives every corner with
 * its own normal or texture index a point of its own, and STL has no vertex table at all. With
 * MergeCoincidentPoints on (the default) points at exactly the same position are merged after
 * reading those two formats, so that the mesh is connected; the number merged is
 * GetNumberOfMergedPoints(). Other formats are returned as stored. Merging is skipped when a
 * point has a NaN or infinite coordinate (vtkPQMeshValidator then reports it).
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
  /// Merge exactly coincident points of OBJ and STL files. Default: on.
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
