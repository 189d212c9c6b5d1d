/**
 * @class   vtkPQMeshWriter
 * @brief   writes a polygonal mesh in the format its file name says, atomically
 *
 * Writes .vtp (VTK XML, binary appended and compressed, with every array), .vtk (legacy VTK,
 * binary), .obj (points, polygons, lines, normals) or .ply (binary). The data goes to a
 * temporary file in the destination folder which is renamed over FileName only when writing
 * succeeded: a failure leaves no partial file and never touches an existing one.
 *
 * On failure Write() returns 0, an error names the file and the defect, and the error code is
 * vtkErrorCode's (NoFileNameError, UnrecognizedFileTypeError, CannotOpenFileError,
 * OutOfDiskSpaceError, ...).
 *
 * @sa vtkPQMeshReader
 */
#ifndef vtkPQMeshWriter_h
#define vtkPQMeshWriter_h

#include "PQMeshFiltersModule.h" // For export macro
#include "vtkWriter.h"

#include <string> // For GetFormatForFileName

class vtkPolyData;

class PQMESHFILTERS_EXPORT vtkPQMeshWriter : public vtkWriter
{
public:
  static vtkPQMeshWriter* New();
  vtkTypeMacro(vtkPQMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write; its extension chooses the format. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// The format a file of this name is written in ("vtp", "vtk", "obj", "ply"), or "" if none.
  static std::string GetFormatForFileName(const std::string& fileName);

  /// Writes the input; 1 on success, 0 on failure (nothing is left behind).
  int Write() override;

protected:
  vtkPQMeshWriter();
  ~vtkPQMeshWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;

private:
  vtkPQMeshWriter(const vtkPQMeshWriter&) = delete;
  void operator=(const vtkPQMeshWriter&) = delete;
};

#endif
