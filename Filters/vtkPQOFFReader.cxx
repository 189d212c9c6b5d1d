#include "vtkPQOFFReader.h"

#include "vtkPQCoreConversion.h"
#include "vtkPQErrorCode.h"

#include "OffReader.h"

#include <vtkCellArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <filesystem>

vtkStandardNewMacro(vtkPQOFFReader);

vtkPQOFFReader::vtkPQOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPQOFFReader::~vtkPQOFFReader()
{
  this->SetFileName(nullptr);
}

int vtkPQOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No file name was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  try
  {
    const pqmesh::PolygonMesh mesh = pqmesh::ReadOff(this->FileName);
    output->SetPoints(pqmesh::convert::ToVTKPoints(mesh.Coordinates));
    output->SetPolys(pqmesh::convert::ToVTKCells(mesh.Polygons));
  }
  catch (const pqmesh::MeshDefectError& error)
  {
    vtkErrorMacro(<< this->FileName << ": " << error.what());
    this->SetErrorCode(vtkPQErrorCode::BadInputError);
    return 0;
  }
  catch (const pqmesh::FileError& error)
  {
    vtkErrorMacro(<< error.what());
    std::error_code ignored;
    this->SetErrorCode(std::filesystem::exists(this->FileName, ignored)
                         ? vtkErrorCode::FileFormatError
                         : vtkErrorCode::FileNotFoundError);
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< this->FileName << ": not enough memory to read the file");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return 0;
  }
  return 1;
}

void vtkPQOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
