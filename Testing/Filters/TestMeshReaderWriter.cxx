// vtkPQMeshReader and vtkPQMeshWriter: every format both ways, point merging for OBJ and STL,
// and a clear error, never a crash, for missing, empty, garbage and truncated files.
#include "BadMeshes.h"

#include "FilterTestSupport.h"
#include "vtkPQArrayNames.h"

#include "vtkPQDefaultSurfaceSource.h"
#include "vtkPQErrorCode.h"
#include "vtkPQMeshWriter.h"
#include "vtkPQMessageCollector.h"

#include <vtkCallbackCommand.h>

#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <random>

namespace pqmesh
{
namespace
{

namespace fs = std::filesystem;
using testing::ReadAndValidate;

vtkSmartPointer<vtkPolyData> CoarseRoof()
{
  vtkNew<vtkPQDefaultSurfaceSource> source;
  source->SetEdgeLength(1.0);
  vtkNew<vtkPQMeshValidator> validator;
  validator->SetInputConnection(source->GetOutputPort());
  validator->Update();
  return validator->GetOutput();
}

bool Write(vtkPolyData* mesh, const std::string& path, std::string* error = nullptr)
{
  vtkNew<vtkPQMeshWriter> writer;
  vtkNew<vtkPQMessageCollector> messages;
  messages->Watch(writer);
  writer->SetInputData(mesh);
  writer->SetFileName(path.c_str());
  const int ok = writer->Write();
  if (error)
  {
    *error = messages->GetErrorText();
  }
  return ok == 1;
}

std::size_t FilesIn(const std::string& folder)
{
  return static_cast<std::size_t>(
    std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
}

TEST(MeshReaderWriter, RoundTripsEveryFormat)
{
  const testing::TemporaryFolder folder;
  const vtkSmartPointer<vtkPolyData> roof = CoarseRoof();
  ASSERT_GT(roof->GetNumberOfPolys(), 1000);
  for (const char* extension : { "vtp", "vtk", "obj", "ply", "OBJ" })
  {
    SCOPED_TRACE(extension);
    const std::string path = folder.File(std::string("roof.") + extension);
    ASSERT_TRUE(Write(roof, path));
    const testing::Outcome back = ReadAndValidate(path);
    ASSERT_TRUE(back.Valid) << back.Error;
    EXPECT_EQ(back.Surface->GetNumberOfPoints(), roof->GetNumberOfPoints());
    EXPECT_EQ(back.Surface->GetNumberOfPolys(), roof->GetNumberOfPolys());
    double worst = 0;
    for (vtkIdType i = 0; i < roof->GetNumberOfPoints(); ++i)
    {
      worst = std::max(worst,
        (Eigen::Vector3d(roof->GetPoint(i)) - Eigen::Vector3d(back.Surface->GetPoint(i))).norm());
    }
    EXPECT_LT(worst, 1e-5) << "coordinates survive (PLY stores floats)";
  }
  // VTP keeps every array, including field data.
  const testing::Outcome vtp = ReadAndValidate(folder.File("roof.vtp"));
  EXPECT_NE(vtp.Mesh->GetPointData()->GetArray(names::Normals), nullptr);
  EXPECT_NE(vtp.Mesh->GetFieldData()->GetArray(names::EulerCharacteristic), nullptr);
  EXPECT_EQ(FilesIn(folder.Path()), 5u) << "no temporary files left behind";
}

TEST(MeshReaderWriter, ObjCornersWithTheirOwnNormalsKeepTheirVertices)
{
  // A tetrahedron written the way spot.obj is: every corner with the face's own normal index.
  const testing::TemporaryFolder folder;
  const std::string path = folder.File("tetra.obj");
  testing::WriteBytes(path,
    "# comment\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
    "vn 0 0 -1\nvn 0 -1 0\nvn -1 0 0\nvn 1 1 1\nvt 0 0\ng part\nusemtl x\n"
    "f 1//1 3//1 2//1\nf 1/1/2 2/1/2 4/1/2\nf -4 -1 -2\nf 2 3 \\\n 4\nl 1 2\n");
  const testing::Outcome outcome = ReadAndValidate(path);
  ASSERT_TRUE(outcome.Valid) << outcome.Error;
  EXPECT_EQ(outcome.Surface->GetNumberOfPoints(), 4);
  EXPECT_EQ(outcome.Surface->GetNumberOfPolys(), 4);
  EXPECT_EQ(
    outcome.Surface->GetFieldData()->GetArray(names::NumberOfBoundaryLoops)->GetTuple1(0), 0);
  EXPECT_EQ(outcome.Surface->GetFieldData()->GetArray(names::EulerCharacteristic)->GetTuple1(0), 2);
}

TEST(MeshReaderWriter, StlCornersAreMerged)
{
  const testing::TemporaryFolder folder;
  const vtkSmartPointer<vtkPolyData> roof = CoarseRoof();
  vtkNew<vtkSTLWriter> stl;
  stl->SetInputData(roof);
  stl->SetFileName(folder.File("roof.stl").c_str());
  stl->Write();
  vtkNew<vtkPQMeshReader> reader;
  reader->SetFileName(folder.File("roof.stl").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), roof->GetNumberOfPoints());
  EXPECT_EQ(
    reader->GetNumberOfMergedPoints(), 3 * roof->GetNumberOfPolys() - roof->GetNumberOfPoints());
  EXPECT_STREQ(reader->GetFormat(), "stl");
  reader->MergeCoincidentPointsOff();
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 3 * roof->GetNumberOfPolys());
  EXPECT_EQ(reader->GetNumberOfMergedPoints(), 0);
}

// Binary STL written by hand: an 80-byte header (here starting with "solid", as many exporters
// write), a count and 50 bytes per triangle.
std::string BinaryStl(
  const std::vector<std::array<Eigen::Vector3f, 3>>& triangles, std::uint32_t count)
{
  std::string bytes = "solid exported by a CAD tool";
  bytes.resize(80, ' ');
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : triangles)
  {
    const float normal[3] = { 0, 0, 1 };
    bytes.append(reinterpret_cast<const char*>(normal), 12);
    for (const Eigen::Vector3f& p : t)
    {
      bytes.append(reinterpret_cast<const char*>(p.data()), 12);
    }
    bytes.append(2, '\0');
  }
  return bytes;
}

TEST(MeshReaderWriter, BinaryStlWithASolidHeader)
{
  const testing::TemporaryFolder folder;
  const std::vector<std::array<Eigen::Vector3f, 3>> tetra = {
    { { { 0, 0, 0 }, { 0, 1, 0 }, { 1, 0, 0 } } }, { { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 0, 1 } } },
    { { { 0, 0, 0 }, { 0, 0, 1 }, { 0, 1, 0 } } }, { { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } }
  };
  const std::string whole = folder.File("tetra.stl");
  testing::WriteBytes(whole, BinaryStl(tetra, 4));
  const testing::Outcome good = ReadAndValidate(whole);
  ASSERT_TRUE(good.Valid) << good.Error;
  EXPECT_EQ(good.Surface->GetNumberOfPoints(), 4);
  EXPECT_EQ(good.Surface->GetFieldData()->GetArray(names::EulerCharacteristic)->GetTuple1(0), 2);

  // Cut by one triangle: the reader's error, although the header starts with "solid".
  const std::string cut = folder.File("cut.stl");
  testing::WriteBytes(cut, BinaryStl({ tetra[0], tetra[1], tetra[2] }, 4));
  const testing::Outcome truncated = ReadAndValidate(cut);
  EXPECT_FALSE(truncated.Read);
  EXPECT_NE(truncated.Error.find("truncated"), std::string::npos) << truncated.Error;

  // A triangle that collapses when corners merge is reported, not dropped.
  std::vector<std::array<Eigen::Vector3f, 3>> collapsed = tetra;
  collapsed.push_back({ { { 0, 0, 0 }, { 0, 0, 0 }, { 1, 0, 0 } } });
  const std::string degenerate = folder.File("degenerate.stl");
  testing::WriteBytes(degenerate, BinaryStl(collapsed, 5));
  const testing::Outcome bad = ReadAndValidate(degenerate);
  EXPECT_TRUE(bad.Read);
  EXPECT_FALSE(bad.Valid);
  EXPECT_EQ(bad.FirstIssue, "degenerate-face");
}

TEST(MeshReaderWriter, ClearErrorsForFilesThatCannotBeRead)
{
  const testing::TemporaryFolder folder;
  const testing::Outcome missing = ReadAndValidate(folder.File("missing.vtp"));
  EXPECT_FALSE(missing.Read);
  EXPECT_EQ(missing.Code, vtkErrorCode::FileNotFoundError);
  EXPECT_NE(missing.Error.find("missing.vtp: no such file"), std::string::npos) << missing.Error;

  const testing::Outcome directory = ReadAndValidate(folder.Path());
  EXPECT_FALSE(directory.Read);
  EXPECT_NE(directory.Error.find("is a directory"), std::string::npos) << directory.Error;

  testing::WriteBytes(folder.File("mesh.xyz"), "1 2 3\n");
  const testing::Outcome unknown = ReadAndValidate(folder.File("mesh.xyz"));
  EXPECT_EQ(unknown.Code, vtkErrorCode::UnrecognizedFileTypeError);
  EXPECT_NE(unknown.Error.find("unknown file type '.xyz'"), std::string::npos) << unknown.Error;
}

// Empty files, garbage and truncated files of every format: an error naming the file, never a
// crash and never a mesh accepted as valid.
TEST(MeshReaderWriter, EmptyGarbageAndTruncatedFiles)
{
  const testing::TemporaryFolder folder;
  std::vector<std::string> files;
  std::mt19937_64 bytes(7);
  for (const char* extension : { "vtp", "vtk", "obj", "ply", "stl", "off" })
  {
    const std::string empty = folder.File(std::string("empty.") + extension);
    testing::WriteBytes(empty, "");
    const testing::Outcome outcome = ReadAndValidate(empty);
    EXPECT_FALSE(outcome.Read) << empty;
    EXPECT_NE(outcome.Error.find("the file is empty"), std::string::npos) << outcome.Error;

    std::string garbage(4096, '\0');
    for (char& c : garbage)
    {
      c = static_cast<char>(bytes() & 0xff);
    }
    const std::string path = folder.File(std::string("garbage.") + extension);
    testing::WriteBytes(path, garbage);
    files.push_back(path);
  }

  // Truncated binary files: a valid file cut in the middle.
  const vtkSmartPointer<vtkPolyData> roof = CoarseRoof();
  auto truncate = [&](const std::string& path)
  {
    const std::string full = testing::ReadBytes(path);
    ASSERT_GT(full.size(), 1000u);
    const std::string cut =
      path.substr(0, path.size() - 4) + "-truncated" + path.substr(path.size() - 4);
    testing::WriteBytes(cut, full.substr(0, full.size() / 2));
    files.push_back(cut);
  };
  {
    vtkNew<vtkSTLWriter> stl;
    stl->SetInputData(roof);
    stl->SetFileTypeToBinary();
    stl->SetFileName(folder.File("roof.stl").c_str());
    stl->Write();
    truncate(folder.File("roof.stl"));
    stl->SetFileTypeToASCII();
    stl->SetFileName(folder.File("ascii.stl").c_str());
    stl->Write();
    truncate(folder.File("ascii.stl"));
  }
  {
    vtkNew<vtkPLYWriter> ply;
    ply->SetInputData(roof);
    ply->SetFileTypeToBinary();
    ply->SetFileName(folder.File("roof.ply").c_str());
    ply->Write();
    truncate(folder.File("roof.ply"));
  }
  {
    vtkNew<vtkXMLPolyDataWriter> vtp;
    vtp->SetInputData(roof);
    vtp->SetFileName(folder.File("roof.vtp").c_str());
    vtp->Write();
    truncate(folder.File("roof.vtp"));
  }
  {
    vtkNew<vtkPolyDataWriter> legacy;
    legacy->SetInputData(roof);
    legacy->SetFileTypeToBinary();
    legacy->SetFileName(folder.File("roof.vtk").c_str());
    legacy->Write();
    truncate(folder.File("roof.vtk"));
  }
  testing::WriteOff(folder.File("roof.off"), testing::MakeGrid(20));
  truncate(folder.File("roof.off"));

  for (const std::string& path : files)
  {
    SCOPED_TRACE(path);
    const testing::Outcome outcome = ReadAndValidate(path);
    EXPECT_FALSE(outcome.Valid && outcome.Surface->GetNumberOfPolys() > 0)
      << "accepted " << outcome.Surface->GetNumberOfPolys() << " faces";
    EXPECT_NE(outcome.Code, 0u);
    EXPECT_FALSE(outcome.Error.empty());
    if (path.find("-truncated") != std::string::npos)
    {
      EXPECT_FALSE(outcome.Read) << "a truncated file is the reader's error, not a bad mesh";
    }
    if (!outcome.Read)
    {
      EXPECT_NE(outcome.Error.find(path), std::string::npos) << outcome.Error;
    }
  }
}

TEST(MeshReaderWriter, WriterFailsCleanly)
{
  const testing::TemporaryFolder folder;
  const vtkSmartPointer<vtkPolyData> roof = CoarseRoof();
  std::string error;
  EXPECT_FALSE(Write(roof, folder.File("roof.xyz"), &error));
  EXPECT_NE(error.find("unknown file type '.xyz'"), std::string::npos) << error;
  EXPECT_FALSE(Write(roof, folder.File("no/such/folder/roof.vtp"), &error));
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
  EXPECT_FALSE(Write(roof, folder.Path(), &error));
  EXPECT_EQ(FilesIn(folder.Path()), 0u);

  // Without an input: a failure, not a silent success.
  vtkNew<vtkPQMeshWriter> nothing;
  nothing->SetFileName(folder.File("nothing.vtp").c_str());
  EXPECT_EQ(nothing->Write(), 0);
  EXPECT_FALSE(fs::exists(folder.File("nothing.vtp")));

  // A failed write leaves an existing file as it was.
  testing::WriteBytes(folder.File("keep.xyz"), "mine");
  EXPECT_FALSE(Write(roof, folder.File("keep.xyz")));
  EXPECT_EQ(testing::ReadBytes(folder.File("keep.xyz")), "mine");
  fs::remove(folder.File("keep.xyz"));

  // An existing file is replaced only by a complete new one.
  const std::string target = folder.File("keep.vtp");
  testing::WriteBytes(target, "old");
  EXPECT_TRUE(Write(roof, target));
  EXPECT_GT(testing::ReadBytes(target).size(), 1000u);
  EXPECT_EQ(FilesIn(folder.Path()), 1u);

  // Aborted during the write (pqmesh does so when a signal arrives): the old file stays and no
  // temporary file is left, in every format.
  for (const char* format : { "vtp", "vtk", "obj", "ply" })
  {
    const std::string aborted = folder.File(std::string("aborted.") + format);
    testing::WriteBytes(aborted, "old");
    vtkNew<vtkPQMeshWriter> writer;
    writer->SetFileName(aborted.c_str());
    writer->SetInputData(roof);
    vtkNew<vtkCallbackCommand> abort;
    abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
      { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
    writer->AddObserver(vtkCommand::ProgressEvent, abort);
    vtkNew<vtkPQMessageCollector> messages;
    messages->Watch(writer);
    EXPECT_EQ(writer->Write(), 0) << format;
    EXPECT_NE(messages->GetErrorText().find("interrupted"), std::string::npos) << format;
    EXPECT_EQ(testing::ReadBytes(aborted), "old") << format;
    EXPECT_EQ(FilesIn(folder.Path()), 2u) << format;
    fs::remove(aborted);
  }
}

} // namespace
} // namespace pqmesh
