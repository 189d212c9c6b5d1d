/**
 * @class   vtkPQOFFReader
 * @brief   reads Object File Format (.off) meshes
 *
 * VTK 9.1 has no OFF reader. This one reads ASCII OFF (and its COFF, NOFF, STOFF variants:
 * extra per-vertex values are ignored) into polygons, with CRLF or LF line ends and comments.
 * On a defect it reports an error naming the file, the line and the defect, sets the error
 * code (vtkErrorCode::FileNotFoundError for a missing file, vtkErrorCode::FileFormatError for a
 * malformed one, vtkPQErrorCode::BadInputError for a face index out of range) and produces an
 * empty output.
 *
 * @sa vtkPQMeshReader, which picks this reader for .off files.
 */
#ifndef vtkPQOFFReader_h
#define vtkPQOFFReader_h

#include "PQMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class PQMESHFILTERS_EXPORT vtkPQOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPQOFFReader* New();
  vtkTypeMacro(vtkPQOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkPQOFFReader();
  ~vtkPQOFFReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkPQOFFReader(const vtkPQOFFReader&) = delete;
  void operator=(const vtkPQOFFReader&) = delete;
};

#endif
