// The pqmesh program: DESIGN.md's command line, exit codes and output layout.
#include "CommandRunner.h"

#include "vtkPQMeshReader.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace pqmesh
{
namespace
{

namespace fs = std::filesystem;
using testing::RunPqmesh;

std::string Quote(const std::string& path)
{
  return "'" + path + "'";
}

TEST(PqmeshCommand, HelpAndUsageErrors)
{
  const auto help = RunPqmesh("--help");
  EXPECT_EQ(help.Code, 0);
  EXPECT_NE(help.Out.find("info"), std::string::npos);
  EXPECT_NE(help.Out.find("run"), std::string::npos);
  EXPECT_NE(help.Out.find("Exit codes"), std::string::npos);
  EXPECT_EQ(RunPqmesh("info --help").Code, 0);
  EXPECT_EQ(RunPqmesh("run --help").Code, 0);
  EXPECT_NE(RunPqmesh("--version").Out.find("pqmesh "), std::string::npos);
  EXPECT_EQ(RunPqmesh("").Code, 2);
  EXPECT_EQ(RunPqmesh("no-such-command").Code, 2);
  EXPECT_EQ(RunPqmesh("info").Code, 2) << "MESH is required";
  EXPECT_EQ(RunPqmesh("info a.off --no-such-option").Code, 2);
  EXPECT_EQ(RunPqmesh("run --image-size 4 4").Code, 2);
}

// Every defect fixture, as OFF and as OBJ: exit code 3, a message naming the file and the defect.
TEST(PqmeshCommand, InfoRejectsEveryBadFixture)
{
  const testing::TemporaryFolder folder;
  for (const testing::BadMesh& bad : testing::MakeBadMeshes())
  {
    for (const char* extension : { "off", "obj" })
    {
      const std::string path = folder.File(bad.Name + "." + extension);
      if (std::string(extension) == "off")
      {
        testing::WriteOff(path, bad.Mesh);
      }
      else
      {
        testing::WriteObj(path, bad.Mesh);
      }
      SCOPED_TRACE(path);
      const auto result = RunPqmesh("info " + Quote(path));
      const std::string defect = ToString(bad.Expected);
      if (bad.IsError)
      {
        EXPECT_EQ(result.Code, 3) << result.Out << result.Err;
        EXPECT_NE(result.Err.find(path), std::string::npos) << result.Err;
        EXPECT_NE(result.Err.find(defect), std::string::npos) << result.Err;
        if (bad.Expected != MeshDefect::IndexOutOfRange && bad.Expected != MeshDefect::EmptyMesh)
        {
          // The report lists the defect too.
          EXPECT_NE(result.Out.find("error   " + defect), std::string::npos) << result.Out;
        }
      }
      else
      {
        EXPECT_EQ(result.Code, 0) << result.Err;
        EXPECT_NE(result.Out.find("warning " + defect), std::string::npos) << result.Out;
      }
    }
  }
}

TEST(PqmeshCommand, InfoOnFilesThatCannotBeRead)
{
  const testing::TemporaryFolder folder;
  const std::string missing = folder.File("missing.off");
  auto result = RunPqmesh("info " + Quote(missing));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find(missing + ": no such file"), std::string::npos) << result.Err;
  for (const char* name : { "empty.vtp", "empty.ply", "garbage.stl", "garbage.off", "garbage.ply" })
  {
    const std::string path = folder.File(name);
    testing::WriteBytes(
      path, std::string(name).rfind("empty", 0) == 0 ? "" : std::string(300, '\x07'));
    result = RunPqmesh("info " + Quote(path));
    EXPECT_EQ(result.Code, 3) << name;
    EXPECT_NE(result.Err.find(path), std::string::npos) << result.Err;
    EXPECT_EQ(result.Err.find("ERROR:"), std::string::npos) << "VTK's raw messages: " << result.Err;
  }
}

TEST(PqmeshCommand, InfoJson)
{
  const testing::TemporaryFolder folder;
  const std::string path = folder.File("grid.off");
  testing::WriteOff(path, testing::MakeGrid(4));
  const auto result = RunPqmesh("info --json " + Quote(path));
  ASSERT_EQ(result.Code, 0) << result.Err;
  const nlohmann::json info = nlohmann::json::parse(result.Out);
  EXPECT_EQ(info["points"], 25);
  EXPECT_EQ(info["faces"], 32);
  EXPECT_EQ(info["edges"], 56);
  EXPECT_EQ(info["boundaryEdges"], 16);
  EXPECT_EQ(info["boundaryLoops"], 1);
  EXPECT_EQ(info["components"], 1);
  EXPECT_EQ(info["eulerCharacteristic"], 1);
  EXPECT_EQ(info["genus"], 0);
  EXPECT_EQ(info["closed"], false);
  EXPECT_EQ(info["valid"], true);
  EXPECT_EQ(info["boundingBox"]["max"][0], 4.0);
  EXPECT_NEAR(info["meanEdgeLength"].get<double>(), (40 + 16 * std::sqrt(2.0)) / 56, 1e-12);
  EXPECT_TRUE(info["issues"].empty());
}

TEST(PqmeshCommand, RunWritesTheOutputFolder)
{
  const testing::TemporaryFolder folder;
  const std::string out = folder.File("out");
  const auto result = RunPqmesh("run --edge-length 0.5 --image-size 400 300 -o " + Quote(out));
  ASSERT_EQ(result.Code, 0) << result.Err;
  for (const char* file : { "surface.vtp", "surface.png", "overview.png", "summary.json" })
  {
    EXPECT_TRUE(fs::is_regular_file(out + "/" + file)) << file;
  }
  const nlohmann::json summary = nlohmann::json::parse(testing::ReadBytes(out + "/summary.json"));
  ASSERT_EQ(summary["stages"].size(), 1u);
  const auto& surface = summary["stages"][0];
  EXPECT_EQ(surface["stage"], "surface");
  vtkNew<vtkPQMeshReader> reader;
  reader->SetFileName((out + "/surface.vtp").c_str());
  reader->Update();
  EXPECT_EQ(surface["triangles"], reader->GetOutput()->GetNumberOfPolys());
  EXPECT_EQ(surface["points"], reader->GetOutput()->GetNumberOfPoints());
  EXPECT_EQ(surface["eulerCharacteristic"], 1);
  EXPECT_GT(surface["seconds"].get<double>(), 0);
  // Nothing but the listed files (no temporaries).
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(out))
  {
    ++files;
    EXPECT_NE(
      std::find(summary["files"].begin(), summary["files"].end(), entry.path().filename().string()),
      summary["files"].end())
      << entry.path();
  }
  EXPECT_EQ(files, summary["files"].size());
}

TEST(PqmeshCommand, RunOnAnInputFileAndItsFailures)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("grid.off");
  testing::WriteOff(input, testing::MakeGrid(6));
  const std::string out = folder.File("out");
  auto result = RunPqmesh("run " + Quote(input) + " --image-size 200 150 -o " + Quote(out));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_TRUE(fs::is_regular_file(out + "/surface.vtp"));

  // The input is never overwritten.
  const std::string inside = out + "/surface.vtp";
  const std::string before = testing::ReadBytes(inside);
  result = RunPqmesh("run " + Quote(inside) + " -o " + Quote(out));
  EXPECT_EQ(result.Code, 2);
  EXPECT_NE(result.Err.find("refusing to overwrite the input"), std::string::npos) << result.Err;
  EXPECT_EQ(testing::ReadBytes(inside), before);

  // An output "folder" that is a file.
  result = RunPqmesh("run -o " + Quote(input));
  EXPECT_EQ(result.Code, 2);

  // Bad input: exit 3 and nothing written.
  const std::string bad = folder.File("bad.off");
  testing::WriteOff(bad, testing::FindBadMesh("non-manifold-edge").Mesh);
  const std::string badOut = folder.File("bad-out");
  result = RunPqmesh("run " + Quote(bad) + " -o " + Quote(badOut));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find(bad), std::string::npos);
  EXPECT_FALSE(fs::exists(badOut));

  // No display: a clear failure (exit 1), and no summary presenting it as done, also where
  // an earlier run left one.
  ASSERT_TRUE(fs::exists(out + "/summary.json"));
  result = RunPqmesh("run " + Quote(input) + " -o " + Quote(out), "env -u DISPLAY");
  EXPECT_EQ(result.Code, 1);
  EXPECT_NE(result.Err.find("xvfb-run"), std::string::npos) << result.Err;
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
}

} // namespace
} // namespace pqmesh
