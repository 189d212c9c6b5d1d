// The pqmesh program: Documentation/cli.md's command line, exit codes and output layout.
#include "AnalyticSurfaces.h"

#include "CommandRunner.h"
#include "Curvature/CurvatureOptions.h"
#include "vtkPQArrayNames.h"

#include "vtkPQMeshReader.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <tuple>
#include <vector>

namespace pqmesh
{
namespace
{

namespace fs = std::filesystem;
using testing::Quote;
using testing::RunPqmesh;

/// The entry of `pqmesh run`'s summary.json for stage `name` (null when there is none).
nlohmann::json StageOf(const nlohmann::json& summary, const std::string& name)
{
  for (const auto& stage : summary["stages"])
  {
    if (stage["stage"] == name)
    {
      return stage;
    }
  }
  return nlohmann::json();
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
  // Empty arguments are arguments (CLI11 2.1 took one for an option-group subcommand, whose
  // name is empty, and looped forever: the command-line fuzzer's find). Under timeout, so
  // that a hang fails.
  const auto empty = RunPqmesh("run '' '' --fix none", "timeout 60");
  EXPECT_EQ(empty.Code, 2) << empty.Err;
  EXPECT_NE(empty.Err.find("not expected"), std::string::npos) << empty.Err;
  EXPECT_EQ(RunPqmesh("run --stage-6 ''", "timeout 60").Code, 2);
  // --help lists the options under one heading per stage.
  const auto runHelp = RunPqmesh("run --help");
  for (const char* heading :
    { "Stage 1: curvature:", "Stage 2: the relative sphere R:", "Stage 3: umbilics:",
      "Stage 4: curvature lines:", "Stage 5: quad extraction:", "Stage 6: planarization:" })
  {
    EXPECT_NE(runHelp.Out.find(heading), std::string::npos) << heading;
  }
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
  // One line per stage as it finishes (stdout is a pipe here: no progress bars), then the files.
  std::size_t at = 0;
  for (const char* stage :
    { "surface", "curvature", "relative", "umbilics", "lines", "quads", "pq", "wrote" })
  {
    at = result.Out.find(std::string("pqmesh run: ") + stage + " ", at);
    EXPECT_NE(at, std::string::npos) << stage << " in\n" << result.Out;
  }
  for (const char* file : { "surface.vtp", "surface.png", "curvature.png", "relative.png",
         "umbilics.vtp", "umbilic-regions.vtp", "umbilics.png", "lines.vtp", "lines.png",
         "quads.vtp", "quads.png", "pq.vtp", "pq.obj", "pq.png", "overview.png", "summary.json" })
  {
    EXPECT_TRUE(fs::is_regular_file(out + "/" + file)) << file;
  }
  const nlohmann::json summary = nlohmann::json::parse(testing::ReadBytes(out + "/summary.json"));
  ASSERT_EQ(summary["stages"].size(), 7u);
  const auto& pqStage = summary["stages"][6];
  EXPECT_EQ(pqStage["stage"], "pq");
  EXPECT_EQ(pqStage["file"], "pq.vtp");
  EXPECT_EQ(pqStage["converged"], true);
  EXPECT_LE(pqStage["maxPlanarity"].get<double>(), 1e-3);
  EXPECT_LE(pqStage["meanClosenessOfDiagonal"].get<double>(), 1e-3);
  EXPECT_LE(pqStage["maxClosenessOfDiagonal"].get<double>(), 5e-3);
  {
    vtkNew<vtkPQMeshReader> pq;
    pq->SetFileName((out + "/pq.vtp").c_str());
    pq->Update();
    EXPECT_EQ(pqStage["faces"], pq->GetOutput()->GetNumberOfPolys());
    EXPECT_NE(pq->GetOutput()->GetPointData()->GetArray(names::Displacement), nullptr);
    EXPECT_NE(pq->GetOutput()->GetPointData()->GetArray(names::Closeness), nullptr);
    EXPECT_LE(pq->GetOutput()->GetCellData()->GetArray(names::Planarity)->GetRange()[1], 1e-3);
  }
  // What a fabricator sees: the same figures in summary.json as `pqmesh info` measures on the
  // file written (field data of both stages).
  {
    const auto info = testing::RunPqmesh("info --json " + Quote(out + "/pq.vtp"));
    ASSERT_EQ(info.Code, 0) << info.Err;
    const nlohmann::json measured = nlohmann::json::parse(info.Out)["polygonMesh"];
    const nlohmann::json& fabrication = pqStage["fabrication"];
    EXPECT_EQ(fabrication["irregularVertices"], measured["irregularVertices"]);
    EXPECT_GT(fabrication["irregularVertices"].get<int>(), 0); // the line network's T-junctions
    for (const char* key : { "minCornerAngle", "cornerAngleP1", "maxEdgeRatio", "areaSpread" })
    {
      EXPECT_NEAR(fabrication[key].get<double>(), measured[key].get<double>(),
        1e-6 * std::abs(measured[key].get<double>()))
        << key;
    }
    EXPECT_TRUE(summary["stages"][5]["fabrication"].contains("cornerAngleP1"));
  }
  const auto& quadStage = summary["stages"][5];
  EXPECT_EQ(quadStage["stage"], "quads");
  EXPECT_EQ(quadStage["file"], "quads.vtp");
  EXPECT_EQ(quadStage["topologyMatches"], true);
  EXPECT_GT(quadStage["quadFraction"].get<double>(), 0.8);
  EXPECT_NEAR(quadStage["areaRatio"].get<double>(), 1.0, 0.02);
  {
    vtkNew<vtkPQMeshReader> quads;
    quads->SetFileName((out + "/quads.vtp").c_str());
    quads->Update();
    EXPECT_EQ(quadStage["faces"], quads->GetOutput()->GetNumberOfPolys());
    EXPECT_NE(quads->GetOutput()->GetCellData()->GetArray(names::Planarity), nullptr);
  }
  const auto& lineStage = summary["stages"][4];
  EXPECT_EQ(lineStage["stage"], "lines");
  EXPECT_EQ(lineStage["file"], "lines.vtp");
  {
    vtkNew<vtkPQMeshReader> lines;
    lines->SetFileName((out + "/lines.vtp").c_str());
    lines->Update();
    EXPECT_EQ(lineStage["family1"].get<int>() + lineStage["family2"].get<int>(),
      lines->GetOutput()->GetNumberOfLines());
    EXPECT_GT(lineStage["family1"].get<int>(), 10);
    EXPECT_GT(lineStage["family2"].get<int>(), 10);
    EXPECT_LT(lineStage["uncovered1"].get<double>(), 0.02);
    EXPECT_LT(lineStage["uncovered2"].get<double>(), 0.02);
  }
  const auto& umbilics = summary["stages"][3];
  EXPECT_EQ(umbilics["stage"], "umbilics");
  EXPECT_EQ(umbilics["file"], "umbilics.vtp");
  {
    vtkNew<vtkPQMeshReader> points;
    points->SetFileName((out + "/umbilics.vtp").c_str());
    points->Update();
    EXPECT_EQ(umbilics["umbilics"], points->GetOutput()->GetNumberOfPoints());
    EXPECT_EQ(umbilics["wedges"].get<int>() + umbilics["trisectors"].get<int>() +
                umbilics["notGeneric"].get<int>(),
      umbilics["umbilics"].get<int>());
  }
  const auto& surface = summary["stages"][0];
  EXPECT_EQ(surface["stage"], "surface");
  vtkNew<vtkPQMeshReader> reader;
  reader->SetFileName((out + "/surface.vtp").c_str());
  reader->Update();
  vtkPolyData* written = reader->GetOutput();
  EXPECT_EQ(surface["triangles"], written->GetNumberOfPolys());
  EXPECT_EQ(surface["points"], written->GetNumberOfPoints());
  EXPECT_EQ(surface["eulerCharacteristic"], 1);
  EXPECT_GT(surface["seconds"].get<double>(), 0);

  // The curvature stage adds its arrays to surface.vtp and reports their range.
  const auto& curvature = summary["stages"][1];
  EXPECT_EQ(curvature["stage"], "curvature");
  EXPECT_EQ(curvature["method"], "jet");
  EXPECT_EQ(curvature["requestedMethod"], "auto");
  EXPECT_LT(curvature["noiseLevel"].get<double>(), 3 * kCleanNoiseLevel) << "an analytic surface";
  EXPECT_GT(curvature["scale"].get<double>(), 0);
  EXPECT_EQ(curvature["invalid"], 0);
  vtkDataArray* k = written->GetPointData()->GetArray(names::PrincipalCurvatures);
  ASSERT_NE(k, nullptr);
  ASSERT_EQ(k->GetNumberOfComponents(), 2);
  double k1Range[2];
  k->GetRange(k1Range, 0);
  EXPECT_DOUBLE_EQ(curvature["k1"][0].get<double>(), k1Range[0]);
  EXPECT_DOUBLE_EQ(curvature["k1"][1].get<double>(), k1Range[1]);
  for (const char* name : { names::Normals, names::PrincipalDirection1, names::PrincipalDirection2,
         names::CurvatureTensor, names::CurvatureValid })
  {
    EXPECT_NE(written->GetPointData()->GetArray(name), nullptr) << name;
  }
  // The relative stage (R the unit sphere by default: the classical tensor again).
  const auto& relative = summary["stages"][2];
  EXPECT_EQ(relative["stage"], "relative");
  EXPECT_EQ(relative["sphere"], "sphere 1");
  EXPECT_EQ(relative["nonConvexNormals"], 0);
  EXPECT_NEAR(relative["k1R"][1].get<double>(), k1Range[1], 1e-12);
  EXPECT_NEAR(relative["smallestAngle"].get<double>(), 90, 1e-6);
  for (const char* name :
    { names::RelativeCurvatures, names::RelativeDirection1, names::RelativeDirection2,
      names::RelativeGaussImage, names::RelativeAngle, names::RelativeValid })
  {
    EXPECT_NE(written->GetPointData()->GetArray(name), nullptr) << name;
  }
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

// README's figures of the default surface, at the settings it states (run's defaults: edge length
// 0.2, n-gons split; and with --keep-ngons). The run is deterministic (no seed), so the bars
// are the stated figures' rounding.
TEST(PqmeshCommand, ReadmeFiguresOfTheDefaultSurface)
{
  const testing::TemporaryFolder folder;
  for (const bool keep : { false, true })
  {
    SCOPED_TRACE(keep ? "--keep-ngons" : "n-gons split");
    const std::string out = folder.File(keep ? "kept" : "split");
    const auto result = RunPqmesh(std::string("-q run --image-size 64 48") +
                                  (keep ? " --keep-ngons" : "") + " -o " + Quote(out));
    ASSERT_EQ(result.Code, 0) << result.Err;
    std::ifstream in(out + "/summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    const nlohmann::json quads = StageOf(summary, "quads");
    const nlohmann::json pq = StageOf(summary, "pq");
    // "89.5% on pqmesh run's mesh (90.8% with n-gons split, run's default)"
    EXPECT_NEAR(quads["quadFraction"].get<double>(), keep ? 0.895 : 0.908, 0.0005);
    if (!keep)
    {
      // "the default surface's PQ mesh planar to 3.1e-5 within 0.18% of its diagonal"
      EXPECT_TRUE(pq["converged"].get<bool>());
      EXPECT_LT(pq["maxPlanarity"].get<double>(), 3.15e-5);
      EXPECT_GT(pq["maxPlanarity"].get<double>(), 3.05e-5);
      EXPECT_LT(pq["maxClosenessOfDiagonal"].get<double>(), 0.00185);
      EXPECT_GT(pq["maxClosenessOfDiagonal"].get<double>(), 0.00175);
    }
  }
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

// `run --field smooth` (also from a config): on the thesis' figure 4.7 surface the lines
// follow the smooth conjugate field into the cap; summary.json has its figures and the lines'
// picture its singularities.
TEST(PqmeshCommand, RunWithTheSmoothField)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("capsule.off");
  testing::WriteOff(input, testing::MakeCapsule(1, 3)->Mesh(5000, 5));
  const std::string config = folder.File("smooth.json");
  std::ofstream(config) << R"({"field": "smooth", "field-alignment": 0.1})";
  for (const std::string& how : { std::string("--field smooth"), "--config " + Quote(config) })
  {
    SCOPED_TRACE(how);
    const std::string out = folder.File("out");
    const auto result =
      RunPqmesh("run " + Quote(input) + " " + how + " --image-size 300 200 -o " + Quote(out));
    ASSERT_EQ(result.Code, 0) << result.Err;
    EXPECT_NE(result.Out.find("directionField smooth"), std::string::npos) << result.Out;
    std::ifstream in(out + "/summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    const nlohmann::json lines = StageOf(summary, "lines"), quads = StageOf(summary, "quads");
    ASSERT_TRUE(lines.is_object());
    EXPECT_EQ(lines["directionField"], "smooth");
    EXPECT_EQ(lines["fieldIndexSum"], 1.0);
    EXPECT_LE(lines["fieldSingularities"].get<int>(), 2);
    EXPECT_EQ(lines["degeneratePairs"], 0);
    EXPECT_GT(lines["medianPairAngle"].get<double>(), 89.0);
    EXPECT_LT(lines["uncovered1"].get<double>() + lines["uncovered2"].get<double>(), 0.02);
    ASSERT_TRUE(quads.is_object());
    EXPECT_EQ(quads["topologyMatches"], true);
    EXPECT_GT(quads["quadFraction"].get<double>(), 0.85);
  }
  // Manual umbilics would not reach the smooth field's lines: a usage error, nothing written.
  const std::string never = folder.File("never");
  const auto result =
    RunPqmesh("run " + Quote(input) + " --field smooth --manual-umbilics 0,0,1 -o " + Quote(never));
  EXPECT_EQ(result.Code, 2);
  EXPECT_NE(result.Err.find("--manual-umbilics"), std::string::npos) << result.Err;
  EXPECT_FALSE(fs::exists(never));
}

// --line-domain conformal: lines in the disc's conformal plane, and (by default) the quad mesh
// built there; a surface that is not a disc is traced on the mesh with a warning that says why.
TEST(PqmeshCommand, RunInTheConformalDomain)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("saddle.off");
  testing::WriteOff(input, testing::MakeSaddle(2, 1)->Mesh(3000, 4));
  const std::string out = folder.File("out");
  const auto result = RunPqmesh(
    "run " + Quote(input) + " --line-domain conformal --image-size 300 200 -o " + Quote(out));
  ASSERT_EQ(result.Code, 0) << result.Err;
  std::ifstream in(out + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  const nlohmann::json lines = StageOf(summary, "lines"), quads = StageOf(summary, "quads");
  ASSERT_TRUE(lines.is_object());
  EXPECT_EQ(lines["domain"], "conformal");
  EXPECT_GT(lines["steps"].get<long long>(), 100);
  EXPECT_LT(lines["meanAngleDistortion"].get<double>(), 1.05);
  EXPECT_LT(lines["uncovered1"].get<double>() + lines["uncovered2"].get<double>(), 0.02);
  ASSERT_TRUE(quads.is_object());
  EXPECT_EQ(quads["domain"], "conformal");
  EXPECT_EQ(quads["topologyMatches"], true);
  EXPECT_GT(quads["quadFraction"].get<double>(), 0.85);

  // The same lines, extracted on the surface by `extract --quad-domain surface`.
  const std::string onSurface = folder.File("quads.vtp");
  const auto extracted =
    RunPqmesh("extract " + Quote(out + "/surface.vtp") + " " + Quote(out + "/lines.vtp") +
              " --quad-domain surface -o " + Quote(onSurface));
  EXPECT_EQ(extracted.Code, 0) << extracted.Err;
  vtkNew<vtkPQMeshReader> read;
  read->SetFileName(onSurface.c_str());
  read->Update();
  vtkAbstractArray* domain = read->GetOutput()->GetFieldData()->GetAbstractArray(names::Domain);
  ASSERT_NE(domain, nullptr);
  EXPECT_EQ(domain->GetVariantValue(0).ToString(), "surface");
  const auto bogus =
    RunPqmesh("extract " + Quote(out + "/surface.vtp") + " " + Quote(out + "/lines.vtp") +
              " --quad-domain plane -o " + Quote(folder.File("never.vtp")));
  EXPECT_EQ(bogus.Code, 2);
  EXPECT_FALSE(fs::exists(folder.File("never.vtp")));

  // A closed surface: traced on the mesh, with the reason.
  const std::string ellipsoid = folder.File("ellipsoid.off");
  testing::WriteOff(ellipsoid, testing::MakeEllipsoid(1, 0.8, 0.6)->Mesh(2000, 5));
  const auto closed = RunPqmesh(
    "trace " + Quote(ellipsoid) + " --line-domain conformal -o " + Quote(folder.File("e.vtp")));
  ASSERT_EQ(closed.Code, 0) << closed.Err;
  EXPECT_NE(closed.Err.find("closed"), std::string::npos) << closed.Err;
  EXPECT_NE(closed.Err.find("traced on the mesh"), std::string::npos) << closed.Err;
}

// `run --config`: a JSON object of run's options (what pqmesh-studio saves as a session); the
// command line wins over it; a bad file or key is an error naming both, before any output.
TEST(PqmeshCommand, RunReadsItsOptionsFromAConfigFile)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("grid.off");
  testing::WriteOff(input, testing::MakeGrid(6));
  auto write = [&folder](const std::string& name, const std::string& text)
  {
    const std::string path = folder.File(name);
    std::ofstream(path) << text;
    return path;
  };
  const std::string config = write("session.json",
    "{\"input\": \"" + input +
      "\", \"keep-ngons\": true, \"dark\": false, \"image-size\": [64, 48], "
      "\"solver\": \"penalty\", \"sphere\": \"ellipsoid:1,1,0.8\", \"w-fair\": 0.2}");
  const std::string out = folder.File("out");
  auto result = RunPqmesh("-q run --config " + Quote(config) + " -o " + Quote(out));
  ASSERT_EQ(result.Code, 0) << result.Err;
  nlohmann::json summary = nlohmann::json::parse(testing::ReadBytes(out + "/summary.json"));
  EXPECT_EQ(summary["input"], input);
  EXPECT_EQ(StageOf(summary, "pq")["solver"], "penalty");
  EXPECT_EQ(StageOf(summary, "relative")["sphere"], "ellipsoid 1, 1, 0.8");
  vtkNew<vtkPNGReader> png;
  png->SetFileName((out + "/overview.png").c_str());
  png->Update();
  EXPECT_EQ(png->GetOutput()->GetDimensions()[0], 64);
  EXPECT_EQ(png->GetOutput()->GetDimensions()[1], 48);

  // The command line wins.
  result = RunPqmesh("-q run --config " + Quote(config) + " --solver sqp -o " + Quote(out));
  ASSERT_EQ(result.Code, 0) << result.Err;
  summary = nlohmann::json::parse(testing::ReadBytes(out + "/summary.json"));
  EXPECT_EQ(StageOf(summary, "pq")["solver"], "sqp");

  // Bad files and keys: the file and the key named, nothing written.
  const std::string none = folder.File("none");
  for (const auto& [text, code, words] :
    std::vector<std::tuple<std::string, int, std::string>>{
      { "{\"bogus\": 1}", 2, "\"bogus\": no such option" },
      { "{\"config\": \"x.json\"}", 2, "\"config\": no such option" },
      { "{\"spacing\": -1}", 2, "\"spacing\": --spacing" },
      { "{\"solver\": \"newton\"}", 2, "\"solver\"" },
      { "{\"keep-ngons\": 1}", 2, "a flag takes true or false" },
      { "{\"lmax\": 2, \"sphere-lmax\": 3}", 2, "names --sphere-lmax again" },
      { "{\"image-size\": [64]}", 2, "\"image-size\": takes 2 values" },
      { "{\"method\": {\"a\": 1}}", 2, "takes a number, a string or a boolean" },
      { "[1, 2]", 3, "a config is a JSON object" }, { "{\"method\": ", 3, "not a JSON config" } })
  {
    const std::string bad = write("bad.json", text);
    result = RunPqmesh("run --config " + Quote(bad) + " -o " + Quote(none));
    EXPECT_EQ(result.Code, code) << text << ": " << result.Err;
    EXPECT_NE(result.Err.find(bad), std::string::npos) << result.Err;
    EXPECT_NE(result.Err.find(words), std::string::npos) << text << ": " << result.Err;
    EXPECT_FALSE(fs::exists(none)) << text;
  }
  result = RunPqmesh("run --config " + Quote(folder.File("missing.json")) + " -o " + Quote(none));
  EXPECT_EQ(result.Code, 2) << result.Err;
  EXPECT_FALSE(fs::exists(none));
}

TEST(PqmeshCommand, CurvatureWritesTheArraysAndRejectsBadInput)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("ellipsoid.off");
  testing::WriteOff(input, testing::MakeEllipsoid(3, 2, 1)->Mesh(3000));
  const std::string out = folder.File("curvature.vtp");
  auto result = RunPqmesh("curvature " + Quote(input) + " -o " + Quote(out));
  ASSERT_EQ(result.Code, 0) << result.Err;
  // The default estimates the noise, finds the mesh clean and says so.
  EXPECT_NE(result.Out.find("pqmesh curvature (auto: jet, noise "), std::string::npos)
    << result.Out;
  EXPECT_NE(result.Out.find("0 of 3"), std::string::npos) << result.Out;
  vtkNew<vtkPQMeshReader> reader;
  reader->SetFileName(out.c_str());
  reader->Update();
  vtkPointData* pd = reader->GetOutput()->GetPointData();
  vtkFieldData* fd = reader->GetOutput()->GetFieldData();
  ASSERT_NE(fd->GetArray(names::NoiseLevel), nullptr);
  EXPECT_LT(fd->GetArray(names::NoiseLevel)->GetTuple1(0), 0.005);
  ASSERT_NE(fd->GetArray(names::CurvatureScale), nullptr);
  EXPECT_GT(fd->GetArray(names::CurvatureScale)->GetTuple1(0), 0);
  EXPECT_NE(fd->GetAbstractArray(names::CurvatureChoice), nullptr);
  for (const char* name : { names::Normals, names::PrincipalCurvatures, names::PrincipalDirection1,
         names::PrincipalDirection2, names::CurvatureTensor, names::CurvatureValid,
         names::CurvatureFlags })
  {
    EXPECT_NE(pd->GetArray(name), nullptr) << name;
  }
  // The extreme curvature of the ellipsoid is a / c^2 = 3 at (±3, 0, 0).
  double range[2];
  pd->GetArray(names::PrincipalCurvatures)->GetRange(range, 0);
  EXPECT_NEAR(range[1], 3.0, 0.15);

  // One thread or all: the same bytes.
  const std::string single = folder.File("single.vtp");
  result = RunPqmesh("--threads 1 curvature " + Quote(input) + " -o " + Quote(single));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_EQ(testing::ReadBytes(single), testing::ReadBytes(out));

  // The other methods and options, and a chained run on the output.
  for (const std::string options :
    { "--method face", "--method ii --radius 0.3", "--method ii --domain ball --radius-factor 4",
      "--method ii --patch-degree 4 --radius-factor 5", "--method ii --scales 3 --scale-ratio 1.5",
      "--degree 2 --rings 3 --smooth 2" })
  {
    const std::string other = folder.File("other.obj");
    result = RunPqmesh("--quiet curvature " + Quote(out) + " -o " + Quote(other) + " " + options);
    EXPECT_EQ(result.Code, 0) << options << result.Err;
    EXPECT_TRUE(result.Out.empty()) << result.Out;
    EXPECT_TRUE(fs::is_regular_file(other)) << options;
  }

  // Noisy input: the default switches to the integral invariants and says what it chose; an
  // option only one method reads picks that method.
  GeneratedMesh noisy = testing::MakeEllipsoid(3, 2, 1)->Mesh(3000);
  testing::AddNormalNoise(noisy, *testing::MakeEllipsoid(3, 2, 1), 0.2, 7);
  const std::string noisyInput = folder.File("noisy.off");
  testing::WriteOff(noisyInput, noisy);
  const std::string noisyOut = folder.File("noisy.vtp");
  result = RunPqmesh("curvature " + Quote(noisyInput) + " -o " + Quote(noisyOut));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Out.find("pqmesh curvature (auto: ii, noise 0.2"), std::string::npos)
    << result.Out;
  EXPECT_NE(result.Out.find("cubic frame, 2 smoothing steps"), std::string::npos) << result.Out;
  for (const auto& [options, expected] :
    std::vector<std::pair<std::string, std::string>>{ { "--radius-factor 5", "(ii, noise 0.2" },
      { "--rings 3", "(jet, noise 0.2" }, { "--method auto --smooth 4", "4 smoothing steps" },
      { "--method face", "(face, noise 0.2" } })
  {
    result = RunPqmesh("curvature " + Quote(noisyInput) + " -o " + Quote(noisyOut) + " " + options);
    EXPECT_EQ(result.Code, 0) << options << result.Err;
    EXPECT_NE(result.Out.find(expected), std::string::npos) << options << ": " << result.Out;
  }

  // Usage errors: exit 2.
  EXPECT_EQ(RunPqmesh("curvature " + Quote(input)).Code, 2) << "-o is required";
  result = RunPqmesh("curvature " + Quote(input) + " -o x.vtp --patch-degree 3 --frame-degree 4");
  EXPECT_EQ(result.Code, 2);
  EXPECT_NE(result.Err.find("--frame-degree cannot exceed --patch-degree"), std::string::npos)
    << result.Err;
  EXPECT_EQ(RunPqmesh("curvature " + Quote(input) + " -o x.vtp --method foo").Code, 2);
  EXPECT_EQ(RunPqmesh("curvature " + Quote(input) + " -o x.vtp --degree 5").Code, 2);
  EXPECT_EQ(RunPqmesh("curvature " + Quote(input) + " -o x.vtp --patch-degree 5").Code, 2);
  result =
    RunPqmesh("curvature " + Quote(input) + " -o x.vtp --method ii --domain ball --scales 3");
  EXPECT_EQ(result.Code, 2);
  EXPECT_NE(result.Err.find("--scales needs --domain patch"), std::string::npos) << result.Err;
  EXPECT_EQ(RunPqmesh("curvature " + Quote(input) + " -o x.vtp --radius -1").Code, 2);
  const std::string before = testing::ReadBytes(out);
  result = RunPqmesh("curvature " + Quote(out) + " -o " + Quote(out));
  EXPECT_EQ(result.Code, 2);
  EXPECT_NE(result.Err.find("refusing to overwrite the input"), std::string::npos) << result.Err;
  EXPECT_EQ(testing::ReadBytes(out), before);

  // Bad input: exit 3, the file and the defect named, nothing written.
  for (const char* name : { "non-manifold-edge", "inconsistent-orientation", "empty-mesh" })
  {
    const std::string bad = folder.File(std::string(name) + ".off");
    testing::WriteOff(bad, testing::FindBadMesh(name).Mesh);
    const std::string badOut = folder.File(std::string(name) + ".vtp");
    result = RunPqmesh("curvature " + Quote(bad) + " -o " + Quote(badOut));
    EXPECT_EQ(result.Code, 3) << name;
    EXPECT_NE(result.Err.find(bad), std::string::npos) << result.Err;
    EXPECT_NE(result.Err.find(ToString(testing::FindBadMesh(name).Expected)), std::string::npos)
      << result.Err;
    EXPECT_FALSE(fs::exists(badOut)) << name;
  }
  // --repair-orientation turns the orientation defect into a warning.
  const std::string repaired = folder.File("repaired.vtp");
  result = RunPqmesh("curvature " + Quote(folder.File("inconsistent-orientation.off")) +
                     " --repair-orientation -o " + Quote(repaired));
  EXPECT_EQ(result.Code, 0) << result.Err;
  EXPECT_TRUE(fs::is_regular_file(repaired));
}

TEST(PqmeshCommand, RelativeAndSphereCommands)
{
  const testing::TemporaryFolder folder;
  // S = 2.5 R for R the ellipsoid (3, 2, 1): relatively umbilic with k = 0.4, for R analytic,
  // as a spherical-harmonic file and as a mesh file written by `pqmesh sphere`.
  const std::string input = folder.File("surface.off");
  testing::WriteOff(input, testing::MakeEllipsoid(7.5, 5, 2.5)->Mesh(4000));
  const std::string json = folder.File("r.json"), mesh = folder.File("r.vtp");
  auto result = RunPqmesh("sphere ellipsoid:3,2,1 --sphere-lmax 30 -o " + Quote(json));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Out.find("angle bound"), std::string::npos) << result.Out;
  result = RunPqmesh("sphere ellipsoid:3,2,1 --subdivisions 6 -o " + Quote(mesh));
  ASSERT_EQ(result.Code, 0) << result.Err;
  for (const std::string& spec : { std::string("ellipsoid:3,2,1"), "sh:" + json, "mesh:" + mesh })
  {
    const std::string out = folder.File("relative.vtp");
    result =
      RunPqmesh("relative " + Quote(input) + " -o " + Quote(out) + " --sphere " + Quote(spec));
    ASSERT_EQ(result.Code, 0) << spec << result.Err;
    EXPECT_NE(result.Out.find("pqmesh relative ("), std::string::npos) << result.Out;
    vtkNew<vtkPQMeshReader> reader;
    reader->SetFileName(out.c_str());
    reader->Update();
    vtkPointData* pd = reader->GetOutput()->GetPointData();
    for (const char* name : { names::RelativeCurvatures, names::RelativeDirection1,
           names::RelativeDirection2, names::RelativeGaussImage, names::RelativeAngle,
           names::RelativeValid, names::PrincipalCurvatures })
    {
      EXPECT_NE(pd->GetArray(name), nullptr) << name;
    }
    std::vector<double> k;
    vtkDataArray* relative = pd->GetArray(names::RelativeCurvatures);
    for (vtkIdType v = 0; v < relative->GetNumberOfTuples(); ++v)
    {
      k.push_back(relative->GetComponent(v, 0));
      k.push_back(relative->GetComponent(v, 1));
    }
    std::nth_element(k.begin(), k.begin() + k.size() / 2, k.end());
    EXPECT_NEAR(k[k.size() / 2], 0.4, 0.01) << spec;
    // Chained: stage 1's output is used as it is.
    const std::string chained = folder.File("chained.vtp");
    result = RunPqmesh("--quiet relative " + Quote(out) + " -o " + Quote(chained) +
                       " --sphere-rotate 0,0,30 --sphere " + Quote(spec));
    EXPECT_EQ(result.Code, 0) << result.Err;
  }
  // A fit of the superellipsoid of degree 8 is not convex: exit 4, nothing written.
  const std::string notConvex = folder.File("not-convex.json");
  result = RunPqmesh("sphere superellipsoid:2,0.7,1.4,2.5 --sphere-lmax 8 -o " + Quote(notConvex));
  EXPECT_EQ(result.Code, 4);
  EXPECT_NE(result.Err.find("not strictly convex"), std::string::npos) << result.Err;
  EXPECT_FALSE(fs::exists(notConvex));
  result = RunPqmesh("relative " + Quote(input) +
                     " -o x.vtp --sphere superellipsoid:2,0.7,1.4,2.5 "
                     "--sphere-lmax 8");
  EXPECT_EQ(result.Code, 4) << result.Err;
  const std::string runFolder = folder.File("run");
  result = RunPqmesh(
    "run -o " + Quote(runFolder) + " --sphere superellipsoid:2,0.7,1.4,2.5 --sphere-lmax 8");
  EXPECT_EQ(result.Code, 4) << result.Err;
  EXPECT_FALSE(fs::exists(runFolder)) << "the run stops before writing anything";
  // Usage errors 2, bad parameters and files 3, a non-convex mesh 4.
  EXPECT_EQ(RunPqmesh("relative " + Quote(input) + " -o x.vtp --sphere cube:1").Code, 2);
  EXPECT_EQ(RunPqmesh("relative " + Quote(input) + " -o x.vtp --sphere ellipsoid:1,2").Code, 2);
  EXPECT_EQ(RunPqmesh("relative " + Quote(input) + " -o x.vtp --sphere-rotate 1,2").Code, 2);
  EXPECT_EQ(RunPqmesh("sphere ellipsoid:3,2,1 -o " + Quote(folder.File("e.json"))).Code, 2)
    << "--sphere-lmax is needed for coefficients";
  EXPECT_EQ(RunPqmesh("relative " + Quote(input) + " -o x.vtp --sphere ellipsoid:1,-1,1").Code, 3);
  result = RunPqmesh("relative " + Quote(input) + " -o x.vtp --sphere sh:" + Quote(input));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find(input), std::string::npos) << result.Err;
  const std::string torus = folder.File("torus.off");
  testing::WriteOff(torus, testing::MakeTorus(2, 0.75)->Mesh(1500));
  result = RunPqmesh("relative " + Quote(input) + " -o x.vtp --sphere mesh:" + Quote(torus));
  EXPECT_EQ(result.Code, 4);
  EXPECT_NE(result.Err.find("not strictly convex"), std::string::npos) << result.Err;
  EXPECT_FALSE(fs::exists("x.vtp"));
}

TEST(PqmeshCommand, UmbilicsCommand)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("ellipsoid.off");
  testing::WriteOff(input, testing::MakeEllipsoid(3, 2, 1)->Mesh(6000, 2));
  const std::string out = folder.File("u.vtp"), regions = folder.File("regions.vtp");
  auto result = RunPqmesh("umbilics " + Quote(input) + " -o " + Quote(out));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Out.find("4 umbilics (4 wedges, 0 trisectors)"), std::string::npos)
    << result.Out;
  const auto read = [](const std::string& path)
  {
    vtkNew<vtkPQMeshReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
    return mesh;
  };
  vtkSmartPointer<vtkPolyData> points = read(out);
  ASSERT_EQ(points->GetNumberOfPoints(), 4);
  for (const char* name :
    { names::UmbilicType, names::UmbilicIndex, names::FaceId, names::Separatrices })
  {
    EXPECT_NE(points->GetPointData()->GetArray(name), nullptr) << name;
  }

  // Chained from stage 2 with S = R: one region (written with --regions), no points; manual
  // umbilics from a points file are kept.
  const std::string relative = folder.File("relative.vtp");
  ASSERT_EQ(RunPqmesh("--quiet relative " + Quote(input) + " -o " + Quote(relative) +
                      " --sphere ellipsoid:3,2,1")
              .Code,
    0);
  const std::string manual = folder.File("manual.obj");
  std::ofstream(manual) << "v 0 0 1\nv 3 0 0\n";
  result = RunPqmesh("umbilics " + Quote(relative) + " -o " + Quote(out) + " --regions " +
                     Quote(regions) + " --manual " + Quote(manual));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Out.find("1 regions"), std::string::npos) << result.Out;
  points = read(out);
  EXPECT_EQ(points->GetNumberOfPoints(), 2);
  EXPECT_GT(read(regions)->GetNumberOfPolys(), 0);

  // --sphere recomputes the relative field; the thesis' method finds the same four.
  result = RunPqmesh("--quiet umbilics " + Quote(input) + " -o " + Quote(out) +
                     " --sphere ellipsoid:1.2,1,0.9 --detection thesis");
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_EQ(read(out)->GetNumberOfPoints(), 4);

  // Usage errors 2, bad input 3, a non-convex R 4; nothing written.
  const std::string never = folder.File("never.vtp");
  EXPECT_EQ(
    RunPqmesh("umbilics " + Quote(input) + " -o " + Quote(never) + " --detection x").Code, 2);
  EXPECT_EQ(
    RunPqmesh("umbilics " + Quote(input) + " -o " + Quote(never) + " --sphere-rotate 1,2,3").Code,
    2);
  EXPECT_EQ(RunPqmesh("umbilics " + Quote(input) + " -o " + Quote(input)).Code, 2);
  EXPECT_EQ(
    RunPqmesh("umbilics " + Quote(input) + " -o " + Quote(never) + " --regions " + Quote(never))
      .Code,
    2);
  const std::string dotted = fs::path(never).parent_path().string() + "/./never.vtp";
  EXPECT_EQ(
    RunPqmesh("umbilics " + Quote(input) + " -o " + Quote(never) + " --regions " + Quote(dotted))
      .Code,
    2);
  EXPECT_EQ(RunPqmesh("umbilics " + Quote(input) + " -o " + Quote(never) + " --regions " +
                      Quote(folder.File("regions.xyz")))
              .Code,
    2);
  EXPECT_EQ(
    RunPqmesh("umbilics " + Quote(folder.File("missing.off")) + " -o " + Quote(never)).Code, 3);
  const std::string nan = folder.File("nan.obj");
  std::ofstream(nan) << "v nan 0 0\n";
  EXPECT_EQ(
    RunPqmesh("umbilics " + Quote(input) + " -o " + Quote(never) + " --manual " + Quote(nan)).Code,
    3);
  EXPECT_EQ(RunPqmesh("umbilics " + Quote(input) + " -o " + Quote(never) +
                      " --sphere superellipsoid:2,0.7,1.4,2.5 --sphere-lmax 8")
              .Code,
    4);
  EXPECT_FALSE(fs::exists(never));
}

TEST(PqmeshCommand, TraceCommand)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("torus.off");
  testing::WriteOff(input, testing::MakeTorus(4, 1)->Mesh(8000, 2));
  const std::string out = folder.File("lines.vtp");
  const auto read = [](const std::string& path)
  {
    vtkNew<vtkPQMeshReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
    return mesh;
  };
  auto result = RunPqmesh("trace " + Quote(input) + " -o " + Quote(out));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(
    result.Out.find("pqmesh trace (classical, curvature auto: jet, noise "), std::string::npos)
    << result.Out;
  vtkSmartPointer<vtkPolyData> lines = read(out);
  ASSERT_GT(lines->GetNumberOfLines(), 10);
  for (const char* name : { names::Family, names::Level, names::Termination })
  {
    EXPECT_NE(lines->GetCellData()->GetArray(name), nullptr) << name;
  }
  EXPECT_NE(lines->GetPointData()->GetArray(names::FaceId), nullptr);

  // A constant spacing twice as wide gives fewer lines; segments, relative, seeds all run.
  result = RunPqmesh("--quiet trace " + Quote(input) + " -o " + Quote(out) + " --spacing 0.6");
  ASSERT_EQ(result.Code, 0) << result.Err;
  const vtkIdType wide = read(out)->GetNumberOfLines();
  ASSERT_EQ(
    RunPqmesh("--quiet trace " + Quote(input) + " -o " + Quote(out) + " --spacing 0.3").Code, 0);
  EXPECT_LT(wide, read(out)->GetNumberOfLines());
  const std::string seeds = folder.File("seeds.obj");
  std::ofstream(seeds) << "v 5 0 0\n";
  result = RunPqmesh("--quiet trace " + Quote(input) + " -o " + Quote(out) +
                     " --integration segments --sphere ellipsoid:1.2,1,0.9 --seeds " +
                     Quote(seeds) + " --max-lines 1 --initial anisotropic");
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_EQ(read(out)->GetNumberOfLines(), 1);

  // The smooth conjugate field: a torus (χ = 0) has no singularity; the summary says so.
  result = RunPqmesh("trace " + Quote(input) + " -o " + Quote(out) + " --field smooth");
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Out.find("; smooth field: 0 singularities, energy "), std::string::npos)
    << result.Out;
  lines = read(out);
  ASSERT_GT(lines->GetNumberOfLines(), 10);
  EXPECT_EQ(
    lines->GetFieldData()->GetAbstractArray(names::DirectionField)->GetVariantValue(0).ToString(),
    "smooth");
  vtkFieldData* figures = lines->GetFieldData();
  ASSERT_NE(figures->GetArray(names::FieldIndexSum), nullptr);
  EXPECT_EQ(figures->GetArray(names::FieldIndexSum)->GetComponent(0, 0), 0.0);
  EXPECT_GT(figures->GetArray(names::MinimumPairAngle)->GetComponent(0, 0), 80.0);

  // Usage errors 2, bad input 3; nothing written.
  const std::string never = folder.File("never.vtp");
  for (const char* bad :
    { "--field curvature", "--field-alignment 0", "--field-alignment -1", "--field-alignment nan" })
  {
    EXPECT_EQ(RunPqmesh("trace " + Quote(input) + " -o " + Quote(never) + " " + bad).Code, 2)
      << bad;
  }
  EXPECT_EQ(
    RunPqmesh("trace " + Quote(input) + " -o " + Quote(never) + " --integration euler").Code, 2);
  EXPECT_EQ(
    RunPqmesh("trace " + Quote(input) + " -o " + Quote(never) + " --stop-factor 2").Code, 2);
  EXPECT_EQ(RunPqmesh("trace " + Quote(input) + " -o " + Quote(input)).Code, 2);
  EXPECT_EQ(
    RunPqmesh("trace " + Quote(folder.File("missing.off")) + " -o " + Quote(never)).Code, 3);
  const std::string nan = folder.File("nan.obj");
  std::ofstream(nan) << "v nan 0 0\n";
  EXPECT_EQ(
    RunPqmesh("trace " + Quote(input) + " -o " + Quote(never) + " --seeds " + Quote(nan)).Code, 3);
  EXPECT_FALSE(fs::exists(never));
}

// `pqmesh parameterize`: the conformal map's arrays, the plane, and surfaces that are not discs
// (exit 3, the reason named, nothing written).
TEST(PqmeshCommand, ParameterizeCommand)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("saddle.off");
  testing::WriteOff(input, testing::MakeSaddle(1, 1)->Mesh(3000, 2));
  const std::string out = folder.File("map.vtp");
  auto result = RunPqmesh("parameterize " + Quote(input) + " -o " + Quote(out));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Out.find("pqmesh parameterize: angle distortion mean 1.0"), std::string::npos)
    << result.Out;
  EXPECT_NE(result.Out.find(", 0 flipped faces;"), std::string::npos) << result.Out;
  vtkNew<vtkPQMeshReader> reader;
  reader->SetFileName(out.c_str());
  reader->Update();
  EXPECT_NE(reader->GetOutput()->GetPointData()->GetArray(names::ConformalCoordinates), nullptr);
  EXPECT_NE(reader->GetOutput()->GetCellData()->GetArray(names::AngleDistortion), nullptr);
  result = RunPqmesh("--quiet parameterize " + Quote(input) + " -o " + Quote(out) + " --plane");
  ASSERT_EQ(result.Code, 0) << result.Err;
  reader->Modified();
  reader->Update();
  double bounds[6];
  reader->GetOutput()->GetBounds(bounds);
  EXPECT_EQ(bounds[4], 0.0);
  EXPECT_EQ(bounds[5], 0.0);

  const std::string sphere = folder.File("sphere.off");
  testing::WriteOff(sphere, testing::MakeSphere(1)->Mesh(500, 1));
  const std::string never = folder.File("never.vtp");
  result = RunPqmesh("parameterize " + Quote(sphere) + " -o " + Quote(never));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find(sphere), std::string::npos) << result.Err;
  EXPECT_NE(result.Err.find("needs a disc"), std::string::npos) << result.Err;
  EXPECT_NE(result.Err.find("closed"), std::string::npos) << result.Err;
  EXPECT_FALSE(fs::exists(never));
  EXPECT_EQ(RunPqmesh("parameterize " + Quote(input) + " -o " + Quote(input)).Code, 2);
}

TEST(PqmeshCommand, ExtractCommand)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("cylinder.off");
  testing::WriteOff(input, testing::MakeCylinder(1, 4)->Mesh(8000, 2));
  const std::string lines = folder.File("lines.vtp");
  ASSERT_EQ(RunPqmesh("--quiet trace " + Quote(input) + " -o " + Quote(lines)).Code, 0);
  const std::string out = folder.File("quads.vtp");
  auto result = RunPqmesh("extract " + Quote(input) + " " + Quote(lines) + " -o " + Quote(out));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Out.find("pqmesh extract: "), std::string::npos) << result.Out;
  EXPECT_NE(result.Out.find("100.0% quads"), std::string::npos) << result.Out;
  EXPECT_NE(result.Out.find("(as the surface)"), std::string::npos) << result.Out;
  vtkNew<vtkPQMeshReader> reader;
  reader->SetFileName(out.c_str());
  reader->Update();
  vtkPolyData* quads = reader->GetOutput();
  ASSERT_GT(quads->GetNumberOfPolys(), 50);
  EXPECT_NE(quads->GetCellData()->GetArray(names::Planarity), nullptr);
  EXPECT_NE(quads->GetCellData()->GetArray(names::AngleDefect), nullptr);
  EXPECT_NE(quads->GetPointData()->GetArray(names::VertexKind), nullptr);
  EXPECT_NE(quads->GetPointData()->GetArray(names::LineIds), nullptr);
  // info reports the polygon mesh's quality.
  result = RunPqmesh("info --json " + Quote(out));
  const nlohmann::json info = nlohmann::json::parse(result.Out);
  EXPECT_EQ(info["polygonMesh"]["quadFraction"], 1.0);
  EXPECT_EQ(info["polygonMesh"]["eulerCharacteristic"], 0);
  EXPECT_EQ(info["polygonMesh"]["boundaryLoops"], 2);
  // --split-ngons and the umbilics file run; OBJ output.
  const std::string umbilics = folder.File("umbilics.vtp");
  ASSERT_EQ(RunPqmesh("--quiet umbilics " + Quote(input) + " -o " + Quote(umbilics)).Code, 0);
  EXPECT_EQ(RunPqmesh("--quiet extract " + Quote(input) + " " + Quote(lines) + " -o " +
                      Quote(folder.File("q.obj")) + " --split-ngons --umbilics " + Quote(umbilics))
              .Code,
    0);

  // Usage errors 2, bad input 3 (lines that are not polylines, or of another mesh); nothing
  // written.
  const std::string never = folder.File("never.vtp");
  const std::string extract = "extract " + Quote(input) + " ";
  EXPECT_EQ(
    RunPqmesh(extract + Quote(lines) + " -o " + Quote(never) + " --corner-angle 200").Code, 2);
  EXPECT_EQ(
    RunPqmesh(extract + Quote(lines) + " -o " + Quote(never) + " --boundary-snap 0.6").Code, 2);
  EXPECT_EQ(RunPqmesh(extract + Quote(lines) + " -o " + Quote(lines)).Code, 2);
  result = RunPqmesh(extract + Quote(input) + " -o " + Quote(never));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find("no polylines"), std::string::npos) << result.Err;
  const std::string other = folder.File("small.off");
  testing::WriteOff(other, testing::MakeCylinder(1, 4)->Mesh(500, 2));
  result = RunPqmesh("extract " + Quote(other) + " " + Quote(lines) + " -o " + Quote(never));
  EXPECT_EQ(result.Code, 3);
  EXPECT_TRUE(result.Err.find("refers to face") != std::string::npos ||
              result.Err.find("were the lines traced on this surface?") != std::string::npos)
    << result.Err;
  EXPECT_EQ(RunPqmesh(extract + Quote(folder.File("missing.vtp")) + " -o " + Quote(never)).Code, 3);
  EXPECT_FALSE(fs::exists(never));
}

TEST(PqmeshCommand, PlanarizeCommand)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("cylinder.off");
  testing::WriteOff(input, testing::MakeCylinder(1, 4)->Mesh(8000, 2));
  const std::string lines = folder.File("lines.vtp");
  ASSERT_EQ(RunPqmesh("--quiet trace " + Quote(input) + " -o " + Quote(lines)).Code, 0);
  const std::string quads = folder.File("quads.vtp");
  ASSERT_EQ(
    RunPqmesh("--quiet extract " + Quote(input) + " " + Quote(lines) + " -o " + Quote(quads)).Code,
    0);
  const std::string before = testing::ReadBytes(quads);
  const std::string out = folder.File("pq.vtp");
  auto result = RunPqmesh("planarize " + Quote(quads) + " --reference " + Quote(input) + " -o " +
                          Quote(out) + " --solver penalty --w-fair 0.05");
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Out.find("pqmesh planarize: converged"), std::string::npos) << result.Out;
  EXPECT_EQ(testing::ReadBytes(quads), before);
  vtkNew<vtkPQMeshReader> reader;
  reader->SetFileName(out.c_str());
  reader->Update();
  vtkPolyData* pq = reader->GetOutput();
  ASSERT_GT(pq->GetNumberOfPolys(), 50);
  EXPECT_LE(pq->GetCellData()->GetArray(names::Planarity)->GetRange()[1], 1e-3);
  EXPECT_NE(pq->GetPointData()->GetArray(names::Displacement), nullptr);
  EXPECT_NE(pq->GetPointData()->GetArray(names::Closeness), nullptr);
  // OBJ output, the fixed boundary, the thesis' constraint.
  const std::string obj = folder.File("pq.obj");
  EXPECT_EQ(RunPqmesh("--quiet planarize " + Quote(quads) + " --reference " + Quote(input) +
                      " -o " + Quote(obj) + " --fix boundary --constraint angle-sum")
              .Code,
    0);
  EXPECT_TRUE(fs::is_regular_file(obj));

  // Usage errors 2, bad input 3 (no polygons, a missing file); nothing written.
  const std::string never = folder.File("never.vtp");
  const std::string planarize = "planarize " + Quote(quads) + " --reference " + Quote(input);
  EXPECT_EQ(RunPqmesh(planarize + " -o " + Quote(never) + " --solver newton").Code, 2);
  EXPECT_EQ(RunPqmesh(planarize + " -o " + Quote(never) + " --fix all").Code, 2);
  EXPECT_EQ(RunPqmesh(planarize + " -o " + Quote(never) + " --tolerance 0").Code, 2);
  EXPECT_EQ(RunPqmesh(planarize + " -o " + Quote(quads)).Code, 2);
  EXPECT_EQ(RunPqmesh("planarize " + Quote(quads) + " -o " + Quote(never)).Code, 2);
  result =
    RunPqmesh("planarize " + Quote(lines) + " --reference " + Quote(input) + " -o " + Quote(never));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find("no polygons"), std::string::npos) << result.Err;
  EXPECT_EQ(RunPqmesh("planarize " + Quote(quads) + " --reference " +
                      Quote(folder.File("missing.off")) + " -o " + Quote(never))
              .Code,
    3);
  EXPECT_FALSE(fs::exists(never));
}

// pqmesh render: views of any outputs side by side, each file drawn by what it holds; every
// bad input or option fails before anything is written.
TEST(PqmeshCommand, RenderCommand)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("ellipsoid.off");
  testing::WriteOff(input, testing::MakeEllipsoid(3, 2, 1)->Mesh(3000, 2));
  const std::string surface = folder.File("surface.vtp");
  const std::string relative = folder.File("relative.vtp");
  const std::string lines = folder.File("lines.vtp");
  const std::string umbilics = folder.File("umbilics.vtp");
  const std::string sphere = folder.File("R.vtp");
  ASSERT_EQ(RunPqmesh("-q curvature " + Quote(input) + " -o " + Quote(surface)).Code, 0);
  ASSERT_EQ(RunPqmesh("-q relative " + Quote(surface) + " -o " + Quote(relative) +
                      " --sphere ellipsoid:1,1.4,0.8")
              .Code,
    0);
  ASSERT_EQ(RunPqmesh("-q trace " + Quote(surface) + " -o " + Quote(lines)).Code, 0);
  ASSERT_EQ(RunPqmesh("-q umbilics " + Quote(surface) + " -o " + Quote(umbilics)).Code, 0);
  ASSERT_EQ(RunPqmesh("-q sphere ellipsoid:1,1.4,0.8 -o " + Quote(sphere)).Code, 0);
  const auto size = [](const std::string& png)
  {
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(png.c_str());
    reader->Update();
    int dimensions[3] = { 0, 0, 0 };
    reader->GetOutput()->GetDimensions(dimensions);
    return std::pair{ dimensions[0], dimensions[1] };
  };

  const std::string picture = folder.File("views.png");
  auto result = RunPqmesh("render " + Quote(surface + "+" + lines + "+" + umbilics) + " " +
                          Quote(sphere + "+" + relative) + " " + Quote(relative) + " -o " +
                          Quote(picture) + " --glyphs relative --title lines --title R");
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Out.find("lines"), std::string::npos) << result.Out;
  EXPECT_NE(result.Out.find("umbilics"), std::string::npos) << result.Out;
  EXPECT_NE(result.Out.find("Gauss image of"), std::string::npos) << result.Out;
  EXPECT_NE(result.Out.find("relative direction crosses"), std::string::npos) << result.Out;
  EXPECT_EQ(size(picture), std::pair(3 * 800, 650));
  // A user camera, a size, a colour array and range, rows.
  const std::string camera = folder.File("camera.json");
  std::ofstream(camera) << R"({"position": [0, -20, 10], "focalPoint": [0, 0, 0],
    "viewUp": [0, 0, 1], "parallelScale": 4})";
  const std::string second = folder.File("second.png");
  result = RunPqmesh("render " + Quote(surface) + " " + Quote(surface) + " -o " + Quote(second) +
                     " --camera " + Quote(camera) +
                     " --image-size 320 400 --columns 1 --color PrincipalCurvatures:0 "
                     "--color-range -1 1 --dark --annotation 'k1'");
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_EQ(size(second), std::pair(320, 400));
  // A view of lines alone is framed on the lines; a file with '+' in its name is one file; an
  // umbilic regions file without regions draws nothing.
  const std::string plus = folder.File("lines+copy.vtp");
  fs::copy_file(lines, plus);
  const std::string regions = folder.File("regions.vtp");
  ASSERT_EQ(RunPqmesh("-q umbilics " + Quote(surface) + " -o " + Quote(umbilics) + " --regions " +
                      Quote(regions))
              .Code,
    0);
  const std::string third = folder.File("third.png");
  result =
    RunPqmesh("render " + Quote(plus) + " " + Quote(surface + "+" + umbilics + "+" + regions) +
              " -o " + Quote(third) + " --image-size 400 200");
  ASSERT_EQ(result.Code, 0) << result.Err;
  vtkNew<vtkPNGReader> png;
  png->SetFileName(third.c_str());
  png->Update();
  int dark = 0; // pixels of the tubes in the left view
  for (int x = 0; x < 200; ++x)
  {
    for (int y = 40; y < 200; ++y)
    {
      dark += png->GetOutput()->GetScalarComponentAsDouble(x, y, 0, 0) < 200 ? 1 : 0;
    }
  }
  EXPECT_GT(dark, 500);

  // Failures: nothing written.
  const std::string never = folder.File("never.png");
  const std::string render = "render " + Quote(surface) + " -o ";
  EXPECT_EQ(RunPqmesh(render + Quote(folder.File("x.obj"))).Code, 2); // not a .png
  EXPECT_EQ(RunPqmesh("render " + Quote(picture) + " -o " + Quote(picture)).Code, 2);
  EXPECT_EQ(RunPqmesh(render + Quote(never) + " --title a --title b").Code, 2);
  EXPECT_EQ(RunPqmesh(render + Quote(never) + " --color-range 1 0").Code, 2);
  EXPECT_EQ(RunPqmesh(render + Quote(never) + " --glyphs sideways").Code, 2);
  EXPECT_EQ(RunPqmesh(render + Quote(never) + " --image-size 8 8").Code, 2);
  EXPECT_EQ(RunPqmesh(render + Quote(never) + " --color 'PrincipalCurvatures:x'").Code, 2);
  result = RunPqmesh("render " + Quote(folder.File("missing.vtp")) + " -o " + Quote(never));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find("missing.vtp"), std::string::npos) << result.Err;
  result = RunPqmesh(render + Quote(never) + " --color NoSuchArray");
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find("NoSuchArray"), std::string::npos) << result.Err;
  result = RunPqmesh("render " + Quote(input) + " -o " + Quote(never) + " --glyphs principal");
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find(names::PrincipalDirection1), std::string::npos) << result.Err;
  const std::string badCamera = folder.File("bad.json");
  std::ofstream(badCamera) << R"({"position": [0, 0]})";
  result = RunPqmesh(render + Quote(never) + " --camera " + Quote(badCamera));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find("bad.json"), std::string::npos) << result.Err;
  std::ofstream(badCamera)
    << R"({"position": [0, 0, 1], "focalPoint": [0, 0, 1], "viewUp": [0, 1, 0]})";
  result = RunPqmesh(render + Quote(never) + " --camera " + Quote(badCamera));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find("focalPoint"), std::string::npos) << result.Err;
  EXPECT_EQ(RunPqmesh(render + Quote(never) + " --camera " + Quote(folder.Path())).Code, 3);
  EXPECT_EQ(RunPqmesh(render + Quote(never) + " --color Normals:7").Code, 2);
  EXPECT_EQ(RunPqmesh(render + Quote(never) + " --color :0").Code, 2);
  const std::string nan = folder.File("nan.obj");
  std::ofstream(nan) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nf 1 2 3\n";
  result = RunPqmesh("render " + Quote(nan) + " -o " + Quote(never));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find("nan.obj"), std::string::npos) << result.Err;
  // A polygon of two points (VTK's cell map would fail, and the drawing crash).
  const std::string twoPoints = folder.File("two-points.vtk");
  std::ofstream(twoPoints) << "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET POLYDATA\n"
                              "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 2 7\n3 0 1 2\n2 0 1\n";
  result = RunPqmesh("render " + Quote(twoPoints) + " -o " + Quote(never));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find("degenerate-cell"), std::string::npos) << result.Err;
  result = RunPqmesh(render + Quote(never), "env -u DISPLAY");
  EXPECT_EQ(result.Code, 1);
  EXPECT_NE(result.Err.find("xvfb-run"), std::string::npos) << result.Err;
  EXPECT_FALSE(fs::exists(never));
}

// SIGINT during a long stage: the stage stops at its next progress report, nothing is written,
// exit code 130 with one line saying so.
TEST(PqmeshCommand, InterruptStopsPromptlyWithoutOutput)
{
  const testing::TemporaryFolder folder;
  const std::string input = folder.File("ellipsoid.off");
  testing::WriteOff(input, testing::MakeEllipsoid(3, 2, 1)->Mesh(60000, 2));
  const std::string out = folder.File("never.vtp");
  // Integral invariants over 12 mean edge lengths take far longer than the half second the
  // signal comes after the handler is installed (found in /proc, not guessed: on a loaded
  // machine loading VTK's libraries alone can take seconds).
  const auto result = testing::InterruptWhenReady(PQMESH_EXECUTABLE,
    { "curvature", input, "-o", out, "--method", "ii", "--radius-factor", "12" });
  ASSERT_TRUE(result.Ready) << result.Err;
  EXPECT_EQ(result.Code, 130) << result.Err;
  EXPECT_EQ(result.Err, "pqmesh: interrupted: nothing more was written\n");
  EXPECT_FALSE(fs::exists(out));
  // Promptly: at the next progress report and the exit, not the rest of the stage (about 20
  // processor seconds, 3-5 times that with AddressSanitizer, whose leak check at exit also
  // costs seconds: measured 0.07 and 4.4 s after the signal). Measured in processor time the
  // process used after the signal, which a loaded machine does not stretch as it stretches
  // wall time.
#if defined(__SANITIZE_ADDRESS__)
  const double bound = 15.0;
#else
  const double bound = 2.0;
#endif
  std::cout << "after the signal: " << result.CpuSecondsAfterSignal << " processor seconds, "
            << result.SecondsToStop << " s wall time\n";
  EXPECT_LT(result.CpuSecondsAfterSignal, bound)
    << "stops promptly (" << result.SecondsToStop << " s wall time)";
  for (const auto& entry : fs::directory_iterator(folder.File("")))
  {
    EXPECT_EQ(entry.path().filename(), "ellipsoid.off") << "no temporary file left";
  }
}

TEST(PqmeshCommand, SpherePrescribesUmbilics)
{
  const testing::TemporaryFolder folder;
  const std::string surface = folder.File("ellipsoid.off");
  const GeneratedMesh mesh = testing::MakeEllipsoid(3, 2, 1)->Mesh(3000, 4);
  testing::WriteOff(surface, mesh);
  // Two vertices of the surface become relative umbilics.
  const std::string points = folder.File("points.obj");
  {
    std::ofstream out(points);
    out.precision(17);
    for (const Index v : { 10, 1200 })
    {
      out << "v " << mesh.Coordinates(0, v) << " " << mesh.Coordinates(1, v) << " "
          << mesh.Coordinates(2, v) << "\n";
    }
  }
  const std::string json = folder.File("prescribed.json");
  auto result = RunPqmesh("sphere --prescribe " + Quote(points) + " --surface " + Quote(surface) +
                          " --lmax 6 -o " + Quote(json));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Out.find("2 prescribed umbilics at degree 6"), std::string::npos) << result.Out;
  const std::string out = folder.File("relative.vtp");
  result =
    RunPqmesh("relative " + Quote(surface) + " -o " + Quote(out) + " --sphere sh:" + Quote(json));
  ASSERT_EQ(result.Code, 0) << result.Err;
  vtkNew<vtkPQMeshReader> reader;
  reader->SetFileName(out.c_str());
  reader->Update();
  vtkDataArray* k = reader->GetOutput()->GetPointData()->GetArray(names::RelativeCurvatures);
  for (const vtkIdType v : { 10, 1200 })
  {
    EXPECT_NEAR(
      k->GetComponent(v, 0), k->GetComponent(v, 1), 1e-9 * std::abs(k->GetComponent(v, 0)))
      << "vertex " << v;
  }
  EXPECT_GT(std::abs(k->GetComponent(11, 0) - k->GetComponent(11, 1)), 1e-3) << "not elsewhere";
  // Usage: --surface is needed; SPEC and --prescribe exclude each other; neither is an error.
  EXPECT_EQ(RunPqmesh("sphere --prescribe " + Quote(points) + " -o " + Quote(json)).Code, 2);
  EXPECT_EQ(RunPqmesh("sphere sphere --prescribe " + Quote(points) + " --surface " +
                      Quote(surface) + " -o " + Quote(json))
              .Code,
    2);
  EXPECT_EQ(RunPqmesh("sphere -o " + Quote(json)).Code, 2);
  EXPECT_EQ(RunPqmesh("sphere --prescribe " + Quote(points) + " --surface " + Quote(surface) +
                      " --lmax 40 -o " + Quote(json))
              .Code,
    2)
    << "degree above the prescription's limit";
  EXPECT_EQ(
    RunPqmesh("relative " + Quote(surface) + " -o x.vtp --sphere ellipsoid:1,2,3,").Code, 2);
  const std::string nanPoints = folder.File("nan.obj");
  std::ofstream(nanPoints) << "v nan 0 0\n";
  result = RunPqmesh("sphere --prescribe " + Quote(nanPoints) + " --surface " + Quote(surface) +
                     " -o " + Quote(json));
  EXPECT_EQ(result.Code, 3) << result.Err;
  EXPECT_NE(result.Err.find("not a finite number"), std::string::npos) << result.Err;
  // A saddle point can never be a relative umbilic of a convex R: exit 4, nothing written.
  const std::string saddle = folder.File("saddle.off");
  const GeneratedMesh saddleMesh = testing::MakeSaddle(1, 1)->Mesh(1500, 4);
  testing::WriteOff(saddle, saddleMesh);
  const std::string centre = folder.File("centre.obj");
  std::ofstream(centre) << "v 0 0 0\n";
  const std::string none = folder.File("none.json");
  result = RunPqmesh(
    "sphere --prescribe " + Quote(centre) + " --surface " + Quote(saddle) + " -o " + Quote(none));
  EXPECT_EQ(result.Code, 4) << result.Err;
  EXPECT_NE(result.Err.find("no strictly convex relative sphere"), std::string::npos) << result.Err;
  EXPECT_FALSE(fs::exists(none));
}

TEST(PqmeshCommand, RunTakesPrescribedUmbilicsManualUmbilicsAndSeeds)
{
  const testing::TemporaryFolder folder;
  const std::string surface = folder.File("ellipsoid.off");
  const GeneratedMesh mesh = testing::MakeEllipsoid(3, 2, 1)->Mesh(3000, 4);
  testing::WriteOff(surface, mesh);
  const auto at = [&mesh](Index v, int family = -1)
  {
    std::ostringstream point;
    point.precision(17);
    point << mesh.Coordinates(0, v) << "," << mesh.Coordinates(1, v) << ","
          << mesh.Coordinates(2, v);
    if (family >= 0)
    {
      point << "," << family;
    }
    return point.str();
  };
  // R prescribed at vertices 10 (a file) and 1200 (inline), an umbilic added at vertex 500,
  // lines seeded at 700 (family 1) and 900 (both).
  const std::string file = folder.File("prescribed.obj");
  std::ofstream(file) << std::setprecision(17) << "v " << mesh.Coordinates(0, 10) << " "
                      << mesh.Coordinates(1, 10) << " " << mesh.Coordinates(2, 10) << "\n";
  const std::string out = folder.File("out");
  const std::string points = " --prescribe " + Quote(file) + " --prescribe " + at(1200) +
                             " --sphere-lmax 6 --manual-umbilics " + at(500) + " --seeds " +
                             at(700, 1) + " --seeds " + at(900);
  // INPUT after the points: each POINTS option takes one item.
  auto result =
    RunPqmesh("run" + points + " --image-size 64 48 -o " + Quote(out) + " " + Quote(surface));
  ASSERT_EQ(result.Code, 0) << result.Err;
  const nlohmann::json summary = nlohmann::json::parse(testing::ReadBytes(out + "/summary.json"));
  const std::string sphere = StageOf(summary, "relative")["sphere"];
  EXPECT_NE(sphere.find("of 2 prescribed umbilics at degree 6"), std::string::npos) << sphere;
  EXPECT_NE(result.Out.find("2 prescribed umbilics"), std::string::npos) << result.Out;
  EXPECT_EQ(StageOf(summary, "umbilics")["manual"], 1);
  EXPECT_GE(StageOf(summary, "lines")["userSeeded"], 1);

  vtkNew<vtkPQMeshReader> reader;
  reader->SetFileName((out + "/surface.vtp").c_str());
  reader->Update();
  vtkDataArray* k = reader->GetOutput()->GetPointData()->GetArray(names::RelativeCurvatures);
  for (const vtkIdType v : { 10, 1200 })
  {
    EXPECT_NEAR(
      k->GetComponent(v, 0), k->GetComponent(v, 1), 1e-9 * std::abs(k->GetComponent(v, 0)))
      << "vertex " << v << " is a relative umbilic";
  }
  vtkNew<vtkPQMeshReader> umbilics;
  umbilics->SetFileName((out + "/umbilics.vtp").c_str());
  umbilics->Update();
  vtkDataArray* manual = umbilics->GetOutput()->GetPointData()->GetArray(names::Manual);
  ASSERT_NE(manual, nullptr);
  double nearest = 1e300;
  for (vtkIdType i = 0; i < umbilics->GetOutput()->GetNumberOfPoints(); ++i)
  {
    if (manual->GetComponent(i, 0) == 1)
    {
      const Eigen::Vector3d p(umbilics->GetOutput()->GetPoint(i));
      nearest = std::min(nearest, (p - mesh.Coordinates.col(500)).norm());
    }
  }
  EXPECT_LT(nearest, 0.5 * testing::MeanEdgeLength(mesh)) << "the manual umbilic is where given";

  // The same points from a config file (a point as [X, Y, Z(, FAMILY)] or "X,Y,Z"): the same
  // network.
  const auto coordinates = [&mesh](Index v)
  {
    return nlohmann::json{ mesh.Coordinates(0, v), mesh.Coordinates(1, v), mesh.Coordinates(2, v) };
  };
  nlohmann::json config = { { "input", surface }, { "prescribe", { file, at(1200) } },
    { "sphere-lmax", 6 }, { "manual-umbilics", coordinates(500) },
    { "seeds", { at(700, 1), coordinates(900) } }, { "image-size", { 64, 48 } } };
  const std::string configPath = folder.File("points.json");
  std::ofstream(configPath) << config.dump();
  const std::string again = folder.File("again");
  result = RunPqmesh("-q run --config " + Quote(configPath) + " -o " + Quote(again));
  ASSERT_EQ(result.Code, 0) << result.Err;
  const nlohmann::json summary2 =
    nlohmann::json::parse(testing::ReadBytes(again + "/summary.json"));
  for (const char* key : { "family1", "family2", "userSeeded" })
  {
    EXPECT_EQ(StageOf(summary2, "lines")[key], StageOf(summary, "lines")[key]) << key;
  }
  EXPECT_EQ(StageOf(summary2, "umbilics")["umbilics"], StageOf(summary, "umbilics")["umbilics"]);

  // In a config file a bad point names the file and the key; an empty array is no points.
  const std::string badConfig = folder.File("bad-points.json");
  std::ofstream(badConfig) << "{\"seeds\": [\"1,2\"]}";
  result = RunPqmesh("run " + Quote(surface) + " --config " + Quote(badConfig) + " -o " +
                     Quote(folder.File("none")));
  EXPECT_EQ(result.Code, 2) << result.Err;
  EXPECT_NE(result.Err.find(badConfig + ": \"seeds\": --seeds: 1,2: a point is"), std::string::npos)
    << result.Err;
  std::ofstream(badConfig) << "{\"seeds\": [], \"image-size\": [64, 48]}";
  result = RunPqmesh("-q run " + Quote(surface) + " --config " + Quote(badConfig) + " -o " +
                     Quote(folder.File("no-points")));
  EXPECT_EQ(result.Code, 0) << result.Err;

  // Bad points: named, exit 2 or 3, nothing written.
  const std::string none = folder.File("none");
  for (const auto& [arguments, code, words] :
    std::vector<std::tuple<std::string, int, std::string>>{
      { "--seeds 1,2", 2, "--seeds: 1,2: a point is X,Y,Z or X,Y,Z,FAMILY" },
      { "--seeds 1,2,3,7", 2, "FAMILY is 1, 2 or 0" },
      { "--manual-umbilics 1,2,3,1", 2, "--manual-umbilics: 1,2,3,1: a point is X,Y,Z" },
      { "--seeds ''", 2, "--seeds: an empty item" },
      { "--seeds nan,1,2", 2,
        "--seeds: nan,1,2: neither a point X,Y,Z of finite numbers nor a file" },
      { "--sphere-lmax 1 --prescribe " + at(10), 2, "--sphere-lmax must be 2 to 12" },
      { "--seeds 1,,3", 2, "\"\" is not a finite number" },
      { "--seeds 1e999,0,0", 2, "is not a finite number" },
      { "--prescribe " + at(10) + " --sphere ellipsoid:1,1,2", 2, "--prescribe makes R" },
      { "--prescribe " + Quote(folder.File("missing.obj")), 3, "--prescribe: " } })
  {
    result = RunPqmesh("run " + Quote(surface) + " " + arguments + " -o " + Quote(none));
    EXPECT_EQ(result.Code, code) << arguments << ": " << result.Err;
    EXPECT_NE(result.Err.find(words), std::string::npos) << arguments << ": " << result.Err;
    EXPECT_FALSE(fs::exists(none)) << arguments;
  }
}

} // namespace
} // namespace pqmesh
