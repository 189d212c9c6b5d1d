#include "vtkPQMeshReader.h"

#include "vtkPQErrorCode.h"
#include "vtkPQFilterSupport.h"
#include "vtkPQMessageCollector.h"

#include "IO/LegacyVtkCheck.h"
#include "IO/ObjReader.h"
#include "IO/OffReader.h"
#include "IO/PlyReader.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <vector>

vtkStandardNewMacro(vtkPQMeshReader);

namespace
{

// The cells of `cells` with every point id replaced by map[id].
vtkSmartPointer<vtkCellArray> RemapCells(vtkCellArray* cells, const std::vector<vtkIdType>& map)
{
  auto out = vtkSmartPointer<vtkCellArray>::New();
  out->AllocateExact(cells->GetNumberOfCells(), cells->GetNumberOfConnectivityIds());
  std::vector<vtkIdType> mapped;
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(size, ids);
    mapped.resize(size);
    for (vtkIdType k = 0; k < size; ++k)
    {
      // Out-of-range ids are kept as they are, for the validator to report.
      mapped[k] = ids[k] >= 0 && ids[k] < static_cast<vtkIdType>(map.size()) ? map[ids[k]] : ids[k];
    }
    out->InsertNextCell(size, mapped.data());
  }
  return out;
}

// Merges points at exactly the same position, keeping the first of each (and its point data).
// Sorting makes it O(N log N) and independent of any spatial tolerance.
vtkSmartPointer<vtkPolyData> MergeExactlyCoincident(vtkPolyData* input, vtkIdType& merged)
{
  merged = 0;
  const vtkIdType n = input->GetNumberOfPoints();
  const pqmesh::Points p = pqmesh::convert::ToPoints(input->GetPoints());
  if (n == 0 || !p.allFinite())
  {
    return input;
  }
  std::vector<vtkIdType> order(n);
  std::iota(order.begin(), order.end(), vtkIdType(0));
  auto less = [&](vtkIdType a, vtkIdType b)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (p(k, a) != p(k, b))
      {
        return p(k, a) < p(k, b);
      }
    }
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  // The representative of each point: the smallest index at its position.
  std::vector<vtkIdType> representative(n);
  for (vtkIdType i = 0; i < n;)
  {
    vtkIdType j = i + 1;
    while (j < n && p.col(order[j]) == p.col(order[i]))
    {
      ++j;
    }
    for (vtkIdType k = i; k < j; ++k)
    {
      representative[order[k]] = order[i];
    }
    i = j;
  }
  std::vector<vtkIdType> map(n, -1);
  vtkIdType kept = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (representative[i] == i)
    {
      map[i] = kept++;
    }
  }
  merged = n - kept;
  if (merged == 0)
  {
    return input;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    map[i] = map[representative[i]];
  }

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(kept);
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->GetPointData()->CopyAllocate(input->GetPointData(), kept);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (representative[i] == i)
    {
      points->SetPoint(map[i], input->GetPoint(i));
      output->GetPointData()->CopyData(input->GetPointData(), i, map[i]);
    }
  }
  output->SetPoints(points);
  output->SetVerts(RemapCells(input->GetVerts(), map));
  output->SetLines(RemapCells(input->GetLines(), map));
  output->SetPolys(RemapCells(input->GetPolys(), map));
  output->SetStrips(RemapCells(input->GetStrips(), map));
  output->GetCellData()->ShallowCopy(input->GetCellData());
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  return output;
}

// vtkSTLReader reads a truncated binary STL as far as it goes without complaint. A binary STL
// is an 80-byte header, a triangle count N and 50 bytes per triangle: check the size. An ASCII
// STL starts with "solid" and has "facet" soon after, in text; binary files may start with
// "solid" too (many exporters write it into the header), so the header alone does not decide.
std::string CheckBinaryStlSize(const std::string& name)
{
  std::ifstream in(name, std::ios::binary);
  char start[512] = {};
  in.read(start, sizeof(start));
  const std::size_t read = static_cast<std::size_t>(in.gcount());
  const std::string head(start, read);
  const bool text =
    head.compare(0, 5, "solid") == 0 &&
    (head.find("facet") != std::string::npos || head.find("endsolid") != std::string::npos) &&
    std::all_of(head.begin(), head.end(),
      [](char c) { return c == '\n' || c == '\r' || c == '\t' || (c >= 32 && c < 127); });
  if (text)
  {
    return "";
  }
  const std::uintmax_t size = std::filesystem::file_size(name);
  if (read < 84)
  {
    return "too short for a binary STL file (" + std::to_string(size) + " bytes)";
  }
  std::uint32_t count = 0;
  for (int i = 3; i >= 0; --i)
  {
    count = (count << 8) | static_cast<unsigned char>(start[80 + i]); // little endian
  }
  const std::uintmax_t expected = 84 + 50 * static_cast<std::uintmax_t>(count);
  if (size == expected)
  {
    return "";
  }
  return "binary STL file of the wrong size: its header announces " + std::to_string(count) +
         " triangles (" + std::to_string(expected) + " bytes), the file has " +
         std::to_string(size) + " bytes" + (size < expected ? " (truncated?)" : "");
}

// VTK's legacy reader reports a truncated file with vtkGenericWarningMacro, which no observer
// sees: while it reads, the output window itself is redirected into the collector.
class CollectingOutputWindow : public vtkOutputWindow
{
public:
  static CollectingOutputWindow* New();
  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override { Forward(vtkCommand::WarningEvent, text); }
  void DisplayErrorText(const char* text) override { Forward(vtkCommand::ErrorEvent, text); }
  void DisplayWarningText(const char* text) override { Forward(vtkCommand::WarningEvent, text); }
  void DisplayGenericWarningText(const char* text) override
  {
    Forward(vtkCommand::WarningEvent, text);
  }
  void DisplayDebugText(const char*) override {}
  vtkPQMessageCollector* Collector = nullptr;

private:
  void Forward(unsigned long event, const char* text)
  {
    Collector->Execute(nullptr, event, const_cast<char*>(text));
  }
};
vtkStandardNewMacro(CollectingOutputWindow);

class ScopedOutputCapture
{
public:
  explicit ScopedOutputCapture(vtkPQMessageCollector* collector)
    : Previous(vtkOutputWindow::GetInstance())
  {
    auto window = vtkSmartPointer<CollectingOutputWindow>::New();
    window->Collector = collector;
    vtkOutputWindow::SetInstance(window);
  }
  ~ScopedOutputCapture() { vtkOutputWindow::SetInstance(Previous); }
  ScopedOutputCapture(const ScopedOutputCapture&) = delete;
  ScopedOutputCapture& operator=(const ScopedOutputCapture&) = delete;

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
};

} // namespace

vtkPQMeshReader::vtkPQMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPQMeshReader::~vtkPQMeshReader()
{
  this->SetFileName(nullptr);
}

std::string vtkPQMeshReader::GetFormatForFileName(const std::string& fileName)
{
  std::string extension = std::filesystem::path(fileName).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* format : { "vtp", "vtk", "obj", "ply", "stl", "off" })
  {
    if (extension == std::string(".") + format)
    {
      return format;
    }
  }
  return "";
}

namespace
{

/// Why a file could not be read: a vtkErrorCode (or vtkPQErrorCode) and the defect, without the
/// file's name unless `NamesFile`.
struct ReadFailure
{
  unsigned long Code = vtkErrorCode::NoError;
  std::string Defect;
  bool NamesFile = false;
};

/// The checks any file gets before a reader opens it, and its format (GetFormatForFileName).
ReadFailure CheckFile(const std::string& name, std::string& format)
{
  std::error_code error;
  if (!std::filesystem::exists(name, error))
  {
    return { vtkErrorCode::FileNotFoundError, "no such file" };
  }
  if (std::filesystem::is_directory(name, error))
  {
    return { vtkErrorCode::CannotOpenFileError, "is a directory, not a file" };
  }
  if (!std::ifstream(name, std::ios::binary))
  {
    return { vtkErrorCode::CannotOpenFileError, "cannot open the file (permissions?)" };
  }
  if (std::filesystem::file_size(name, error) == 0)
  {
    return { vtkErrorCode::PrematureEndOfFileError, "the file is empty" };
  }
  format = vtkPQMeshReader::GetFormatForFileName(name);
  if (format.empty())
  {
    return { vtkErrorCode::UnrecognizedFileTypeError,
      "unknown file type '" + std::filesystem::path(name).extension().string() +
        "' (pqmesh reads .vtp .vtk .obj .ply .stl .off)" };
  }
  return {};
}

/// OFF (VTK 9.1 has no reader), PLY (vtkPLYReader crashes on truncated binary files) and OBJ
/// (vtkOBJReader reads "nan" as 0 and splits corners with their own normals), read by pqmesh's
/// own readers, which check everything.
ReadFailure ReadWithCore(const std::string& name, const std::string& format, vtkPolyData* output)
{
  try
  {
    const pqmesh::PolygonMesh mesh =
      format == "off" ? pqmesh::ReadOff(name)
                      : (format == "ply" ? pqmesh::ReadPly(name) : pqmesh::ReadObj(name));
    auto read = vtkSmartPointer<vtkPolyData>::New();
    read->SetPoints(pqmesh::convert::ToVTKPoints(mesh.Coordinates));
    read->SetPolys(pqmesh::convert::ToVTKCells(mesh.Polygons));
    output->ShallowCopy(read);
  }
  catch (const pqmesh::MeshDefectError& error)
  {
    return { vtkPQErrorCode::BadInputError, error.what() };
  }
  catch (const pqmesh::FileError& error)
  {
    return { vtkErrorCode::FileFormatError, error.what(), true }; // names the file
  }
  catch (const std::bad_alloc&)
  {
    return { vtkErrorCode::UnknownError, "not enough memory to read the file" };
  }
  return {};
}

/// VTP, legacy VTK and STL, read by VTK's readers with their messages caught: a warning about
/// truncated or corrupt data is a failure too (they return what they read, not a mesh anyone
/// should trust). STL points are merged where they coincide exactly (`merged` counts them).
ReadFailure ReadWithVTK(const std::string& name, const std::string& format, bool merge,
  vtkIdType& merged, vtkPolyData* output)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  if (format == "vtp")
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    if (!xml->CanReadFile(name.c_str()))
    {
      return { vtkErrorCode::FileFormatError, "not a VTK XML PolyData (.vtp) file" };
    }
    xml->SetFileName(name.c_str());
    reader = xml;
  }
  else if (format == "vtk")
  {
    // VTK 9.1's legacy reader crashes on truncated or inconsistent sections: check them first.
    try
    {
      pqmesh::CheckLegacyVtk(name);
    }
    catch (const pqmesh::FileError& error)
    {
      return { vtkErrorCode::FileFormatError, error.what(), true }; // names the file
    }
    auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
    legacy->SetFileName(name.c_str());
    messages->Watch(legacy); // IsFilePolyData reports garbage headers as errors
    if (!legacy->IsFilePolyData())
    {
      return { vtkErrorCode::FileFormatError,
        "not a legacy VTK file of POLYDATA (pqmesh reads surface meshes)" };
    }
    reader = legacy;
  }
  else // stl
  {
    const std::string defect = CheckBinaryStlSize(name);
    if (!defect.empty())
    {
      return { vtkErrorCode::PrematureEndOfFileError, defect };
    }
    auto stl = vtkSmartPointer<vtkSTLReader>::New();
    stl->SetFileName(name.c_str());
    stl->SetMerging(false); // vtkSTLReader's merging drops triangles that collapse: merge below
    reader = stl;
  }
  messages->Watch(reader);
  try
  {
    const ScopedOutputCapture capture(messages);
    reader->Update();
  }
  catch (const std::bad_alloc&)
  {
    return { vtkErrorCode::UnknownError,
      "not enough memory to read the file (it announces more data than it can hold: corrupt?)" };
  }
  if (messages->GetNumberOfErrors() > 0 || reader->GetErrorCode() != vtkErrorCode::NoError)
  {
    return { reader->GetErrorCode() != vtkErrorCode::NoError
               ? reader->GetErrorCode()
               : static_cast<unsigned long>(vtkErrorCode::FileFormatError),
      messages->GetNumberOfErrors() == 0 ? "the file could not be read"
                                         : messages->GetErrorText() };
  }
  if (messages->GetNumberOfWarnings() > 0)
  {
    return { vtkErrorCode::FileFormatError,
      "the file is truncated or corrupt (" + messages->GetWarning(0) + ")" };
  }
  vtkPolyData* read = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!read)
  {
    return { vtkErrorCode::FileFormatError, "the file holds no polygonal data" };
  }
  output->ShallowCopy(format == "stl" && merge ? MergeExactlyCoincident(read, merged)
                                               : vtkSmartPointer<vtkPolyData>(read));
  return {};
}

} // namespace

int vtkPQMeshReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  this->NumberOfMergedPoints = 0;
  this->Format.clear();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< (this->FileName ? "the file name is empty" : "No file name was set."));
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  const std::string name = this->FileName;
  std::string format;
  ReadFailure failure = CheckFile(name, format);
  if (failure.Code == vtkErrorCode::NoError)
  {
    failure = format == "off" || format == "ply" || format == "obj"
                ? ReadWithCore(name, format, output)
                : ReadWithVTK(name, format, this->MergeCoincidentPoints != 0,
                    this->NumberOfMergedPoints, output);
  }
  if (failure.Code != vtkErrorCode::NoError)
  {
    output->Initialize();
    PQMESH_FAIL(failure.Code, failure.NamesFile ? failure.Defect : name + ": " + failure.Defect);
  }
  this->Format = format;
  return 1;
}

void vtkPQMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MergeCoincidentPoints: " << this->MergeCoincidentPoints << "\n";
  os << indent << "NumberOfMergedPoints: " << this->NumberOfMergedPoints << "\n";
}
