#include "vtkPQMeshWriter.h"

#include "vtkPQFilterSupport.h"
#include "vtkPQMessageCollector.h"

#include "Support/AtomicFile.h"
#include "Support/Error.h"

#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkOBJWriter.h>
#include <vtkObjectFactory.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>

vtkStandardNewMacro(vtkPQMeshWriter);

vtkPQMeshWriter::vtkPQMeshWriter() = default;

vtkPQMeshWriter::~vtkPQMeshWriter()
{
  this->SetFileName(nullptr);
}

int vtkPQMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

std::string vtkPQMeshWriter::GetFormatForFileName(const std::string& fileName)
{
  std::string extension = std::filesystem::path(fileName).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* format : { "vtp", "vtk", "obj", "ply" })
  {
    if (extension == std::string(".") + format)
    {
      return format;
    }
  }
  return "";
}

int vtkPQMeshWriter::Write()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  // vtkWriter::Write() returns 0 without an input, and sets no error code then.
  const int written = this->Superclass::Write();
  return written && this->GetErrorCode() == vtkErrorCode::NoError ? 1 : 0;
}

void vtkPQMeshWriter::WriteData()
{
  namespace fs = std::filesystem;
  auto fail = [this](unsigned long code, const std::string& defect)
  {
    vtkErrorMacro(<< (this->FileName ? this->FileName : "") << ": " << defect);
    this->SetErrorCode(code);
  };
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInput());
  if (!input)
  {
    fail(vtkErrorCode::UnknownError, "no polygonal data to write");
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No file name was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  const fs::path target = this->FileName;
  const std::string format = GetFormatForFileName(target.string());
  if (format.empty())
  {
    fail(vtkErrorCode::UnrecognizedFileTypeError, "unknown file type '" +
                                                    target.extension().string() +
                                                    "' (pqmesh writes .vtp .vtk .obj .ply)");
    return;
  }
  std::unique_ptr<pqmesh::AtomicFile> file;
  try
  {
    file = std::make_unique<pqmesh::AtomicFile>(target.string());
  }
  catch (const pqmesh::FileError& error)
  {
    vtkErrorMacro(<< error.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  const char* temporary = file->TemporaryPath().c_str();

  // vtkXMLWriter is not a vtkWriter: keep the algorithm and how to run it.
  vtkSmartPointer<vtkAlgorithm> writer;
  std::function<int()> write;
  if (format == "vtp")
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    xml->SetFileName(temporary);
    xml->SetDataModeToAppended();
    writer = xml;
    write = [xml] { return xml->Write(); };
  }
  else if (format == "vtk")
  {
    auto legacy = vtkSmartPointer<vtkPolyDataWriter>::New();
    legacy->SetFileName(temporary);
    legacy->SetFileTypeToBinary();
    writer = legacy;
    write = [legacy] { return legacy->Write(); };
  }
  else if (format == "obj")
  {
    auto obj = vtkSmartPointer<vtkOBJWriter>::New();
    obj->SetFileName(temporary);
    writer = obj;
    write = [obj] { return obj->Write(); };
    if (input->GetNumberOfPoints() == 0)
    {
      // vtkOBJWriter refuses empty data; an OBJ file with no elements is valid.
      const std::string path = temporary;
      write = [path] { return std::ofstream(path) << "# an empty mesh\n" ? 1 : 0; };
    }
  }
  else
  {
    auto ply = vtkSmartPointer<vtkPLYWriter>::New();
    ply->SetFileName(temporary);
    ply->SetFileTypeToBinary();
    writer = ply;
    write = [ply] { return ply->Write(); };
  }
  writer->SetInputDataObject(input);
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  messages->Watch(writer);
  const int written = write();
  if (!written || writer->GetErrorCode() != vtkErrorCode::NoError ||
      messages->GetNumberOfErrors() > 0)
  {
    const unsigned long code = writer->GetErrorCode() != vtkErrorCode::NoError
                                 ? writer->GetErrorCode()
                                 : static_cast<unsigned long>(vtkErrorCode::CannotOpenFileError);
    fail(code, "cannot write the file" +
                 ((messages->GetNumberOfErrors() == 0) ? "" : ": " + messages->GetErrorText()));
    return; // the AtomicFile removes the temporary file
  }
  this->UpdateProgress(1.0); // observers may abort here (a signal arrived during the write)
  if (this->GetAbortExecute())
  {
    fail(vtkErrorCode::UserError, "interrupted: the file was not written");
    return;
  }
  try
  {
    file->Commit();
  }
  catch (const pqmesh::FileError& error)
  {
    vtkErrorMacro(<< error.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

void vtkPQMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
