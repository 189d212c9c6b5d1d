// What a hostile user found (Documentation/reliability.md, "An attack"): each defect with the
// command that showed it, and what pqmesh does now.
#include "AnalyticSurfaces.h"

#include "CommandRunner.h"
#include "vtkPQArrayNames.h"

#include "vtkPQMeshReader.h"
#include "vtkPQMeshWriter.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace pqmesh
{
namespace
{

namespace fs = std::filesystem;
using testing::Quote;
using testing::RunPqmesh;

vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  auto reader = vtkSmartPointer<vtkPQMeshReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->ShallowCopy(reader->GetOutput());
  return data;
}

void Write(vtkPolyData* data, const std::string& path)
{
  auto writer = vtkSmartPointer<vtkPQMeshWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  ASSERT_EQ(writer->Write(), 1) << path;
}

double FieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : std::numeric_limits<double>::quiet_NaN();
}

nlohmann::json StageOf(const std::string& folder, const std::string& name)
{
  std::ifstream in(folder + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  for (const auto& stage : summary["stages"])
  {
    if (stage["stage"] == name)
    {
      return stage;
    }
  }
  return nlohmann::json();
}

// 2. Every file an option names is an input: none is overwritten, whichever option names it,
// and nothing is computed before the check.
TEST(HostileInput, NoOptionOverwritesAFileTheCommandReads)
{
  const testing::TemporaryFolder folder;
  const std::string surface = folder.File("S.off");
  testing::WriteOff(surface, testing::MakeSphere(1)->Mesh(600, 2));
  const std::string sphere = folder.File("R.vtp");
  ASSERT_EQ(RunPqmesh("-q sphere ellipsoid:2,1,1 -o " + Quote(sphere)).Code, 0);
  const std::string coefficients = folder.File("R.json");
  ASSERT_EQ(
    RunPqmesh("-q sphere ellipsoid:2,1,1 --sphere-lmax 4 -o " + Quote(coefficients)).Code, 0);
  const std::string run = folder.File("run");
  ASSERT_EQ(RunPqmesh("-q run " + Quote(surface) + " --image-size 64 48 -o " + Quote(run)).Code, 0)
    << "the earlier run";
  const std::string config = folder.File("run/pq.png"); // a file run writes, named as a config
  testing::WriteBytes(config, "{}");
  const std::vector<std::string> files = { surface, sphere, coefficients, run + "/surface.vtp",
    run + "/pq.obj", run + "/summary.json", config };
  std::vector<std::string> before;
  for (const std::string& file : files)
  {
    before.push_back(testing::ReadBytes(file));
  }
  const std::string r = Quote(sphere), s = Quote(surface), d = Quote(run);
  for (const std::string& command :
    { "relative " + s + " -o " + r + " --sphere mesh:" + r,
      "umbilics " + s + " -o " + r + " --sphere mesh:" + r,
      "trace " + s + " -o " + r + " --sphere mesh:" + r, "sphere mesh:" + r + " -o " + r,
      "sphere sh:" + Quote(coefficients) + " -o " + Quote(coefficients),
      "sphere --prescribe 0,0,1 --surface " + s + " -o " + s,
      "trace " + s + " -o " + r + " --seeds " + r,
      "run --sphere mesh:" + Quote(run + "/surface.vtp") + " -o " + d,
      "run " + Quote(run + "/pq.obj") + " -o " + d, "run --config " + Quote(config) + " -o " + d })
  {
    SCOPED_TRACE(command);
    const auto result = RunPqmesh(command);
    EXPECT_EQ(result.Code, 2) << result.Err;
    EXPECT_NE(result.Err.find("refusing to overwrite the input file"), std::string::npos)
      << result.Err;
  }
  for (std::size_t i = 0; i < files.size(); ++i)
  {
    EXPECT_EQ(testing::ReadBytes(files[i]), before[i]) << files[i] << " is unchanged";
  }
}

// 6. A run that fails leaves no summary.json and none of its own files (it writes into a
// staging folder, moved into place when it succeeds), and no staging folder stays behind.
TEST(HostileInput, AFailedRunLeavesNoSummaryAndNoMixedFiles)
{
  const testing::TemporaryFolder folder;
  const std::string surface = folder.File("S.off");
  testing::WriteOff(surface, testing::MakeSaddle(1, 1)->Mesh(800, 3));
  const std::string run = folder.File("run");
  ASSERT_EQ(RunPqmesh("-q run " + Quote(surface) +
                      " --image-size 64 48 --sphere ellipsoid:2,1,1 "
                      "-o " +
                      Quote(run))
              .Code,
    0);
  const std::string lines = testing::ReadBytes(run + "/lines.vtp");
  // A run that fails (R cannot be the open saddle).
  auto result =
    RunPqmesh("-q run " + Quote(surface) + " --image-size 64 48 --sphere mesh:" + Quote(surface) +
              " -o " + Quote(run));
  EXPECT_NE(result.Code, 0);
  EXPECT_FALSE(fs::exists(run + "/summary.json")) << "a failed run has no summary";
  EXPECT_EQ(testing::ReadBytes(run + "/lines.vtp"), lines) << "and changes no other file";
  for (const auto& entry : fs::directory_iterator(run))
  {
    EXPECT_NE(entry.path().filename().string().rfind(".pqmesh-run-", 0), 0u)
      << entry.path() << " is a staging folder left behind";
  }
}

// 3. A minimum line length no line reaches costs at most ten networks' tracing, not one line per
// vertex (minutes), and says so.
TEST(HostileInput, AnUnreachableMinimumLengthStopsAndSaysSo)
{
  const testing::TemporaryFolder folder;
  const std::string torus = folder.File("torus.off");
  testing::WriteOff(torus, testing::MakeTorus(1, 0.4)->Mesh(3000, 4));
  const std::string out = folder.File("lines.vtp");
  auto result = RunPqmesh("trace " + Quote(torus) + " -o " + Quote(out) + " --min-length 1e300");
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Err.find("no line can be kept"), std::string::npos) << result.Err;
  vtkSmartPointer<vtkPolyData> lines = Read(out);
  EXPECT_EQ(lines->GetNumberOfLines(), 0);
  EXPECT_EQ(FieldValue(lines, names::NumberOfRejectedLines), 0) << "none was even traced";

  result = RunPqmesh("trace " + Quote(torus) + " -o " + Quote(out) + " --min-length 100");
  ASSERT_EQ(result.Code, 0) << result.Err;
  lines = Read(out);
  // The loops around the tube are 2π 0.4 long, far below 100 spacings: each is traced once, and
  // its neighbours are not tried again; the long lines around the axis may survive.
  const double rejected = FieldValue(lines, names::NumberOfRejectedLines);
  EXPECT_LT(rejected, 3000) << "fewer removed lines than vertices";
}

// 4. A model far from the origin (a site in metres): the same quad and PQ mesh as at the origin.
TEST(HostileInput, SiteCoordinatesGiveTheSameMeshes)
{
  const testing::TemporaryFolder folder;
  GeneratedMesh mesh = testing::MakeSaddle(1, 1)->Mesh(1500, 5);
  const double offset = 1e7 * 2.0; // 1e7 model sizes
  for (Eigen::Index v = 0; v < mesh.Coordinates.cols(); ++v)
  {
    // The geometry the offset can represent, so that both files hold the same model.
    mesh.Coordinates.col(v) = (mesh.Coordinates.col(v).array() + offset) - offset;
  }
  const std::string here = folder.File("here.off");
  testing::WriteOff(here, mesh);
  mesh.Coordinates.array() += offset;
  const std::string far = folder.File("far.off");
  testing::WriteOff(far, mesh);
  for (const std::string& input : { here, far })
  {
    const auto result =
      RunPqmesh("-q run " + Quote(input) + " --image-size 64 48 -o " + Quote(input + ".run"));
    ASSERT_EQ(result.Code, 0) << result.Err;
  }
  const nlohmann::json quadsHere = StageOf(here + ".run", "quads");
  const nlohmann::json quadsFar = StageOf(far + ".run", "quads");
  EXPECT_EQ(quadsFar["faces"], quadsHere["faces"]);
  EXPECT_EQ(quadsFar["quadFraction"], quadsHere["quadFraction"]);
  const nlohmann::json pqHere = StageOf(here + ".run", "pq");
  const nlohmann::json pqFar = StageOf(far + ".run", "pq");
  EXPECT_EQ(pqFar["converged"], pqHere["converged"]);
  EXPECT_NEAR(
    pqFar["maxAbsAngleDefect"].get<double>(), pqHere["maxAbsAngleDefect"].get<double>(), 1e-4);
}

// 5. False success: what cannot converge does not say it did; a field array with NaN or 1e308
// is a defect of the file; a written R is one pqmesh accepts; all-invalid curvature is loud.
TEST(HostileInput, NoFalseSuccess)
{
  const testing::TemporaryFolder folder;
  // A skew strip whose every vertex is on the boundary, planarized with the boundary fixed.
  const std::string strip = folder.File("strip.obj");
  {
    std::ofstream out(strip);
    for (int i = 0; i < 6; ++i)
    {
      out << "v " << i << " 0 0\nv " << i << " 1 " << 0.2 * std::sin(i) << "\n";
    }
    for (int i = 0; i < 5; ++i)
    {
      out << "f " << 2 * i + 1 << " " << 2 * i + 3 << " " << 2 * i + 4 << " " << 2 * i + 2 << "\n";
    }
  }
  const std::string pq = folder.File("pq.vtp");
  auto result = RunPqmesh("planarize " + Quote(strip) + " --reference " + Quote(strip) +
                          " --fix boundary -o " + Quote(pq));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Out.find("NOT converged"), std::string::npos) << result.Out;
  EXPECT_NE(result.Err.find("every vertex is fixed"), std::string::npos) << result.Err;
  EXPECT_EQ(FieldValue(Read(pq), names::Converged), 0);
  EXPECT_EQ(FieldValue(Read(pq), names::NumberOfFrozenFaces), 5);

  // Stage-1 and stage-2 arrays with a value no stage writes.
  const std::string surface = folder.File("S.off");
  testing::WriteOff(surface, testing::MakeEllipsoid(3, 2, 1)->Mesh(1500, 6));
  const std::string relative = folder.File("relative.vtp");
  ASSERT_EQ(
    RunPqmesh("-q relative " + Quote(surface) + " --sphere ellipsoid:2,1,1 -o " + Quote(relative))
      .Code,
    0);
  struct Defect
  {
    const char* Array;
    double Value;
    const char* Says;
  };
  for (const Defect& defect :
    { Defect{ names::PrincipalCurvatures, std::numeric_limits<double>::quiet_NaN(), "nan" },
      Defect{ names::PrincipalCurvatures, 1e308, "out of range" },
      Defect{ names::RelativeDirection1, std::numeric_limits<double>::infinity(), "inf" },
      Defect{ names::RelativeDirection2, 0.0, "no point array RelativeDirection2" } })
  {
    SCOPED_TRACE(std::string(defect.Array) + " " + defect.Says);
    const vtkSmartPointer<vtkPolyData> data = Read(relative);
    if (std::string(defect.Says).rfind("no point array", 0) == 0)
    {
      data->GetPointData()->RemoveArray(defect.Array);
    }
    else
    {
      data->GetPointData()->GetArray(defect.Array)->SetComponent(17, 0, defect.Value);
    }
    const std::string broken = folder.File("broken.vtp");
    Write(data, broken);
    for (const char* command : { "umbilics", "trace" })
    {
      result = RunPqmesh(
        std::string(command) + " " + Quote(broken) + " -o " + Quote(folder.File("out.vtp")));
      EXPECT_EQ(result.Code, 3) << command << ": " << result.Err;
      EXPECT_NE(result.Err.find(defect.Says), std::string::npos) << result.Err;
      EXPECT_NE(result.Err.find(defect.Array), std::string::npos) << result.Err;
      EXPECT_FALSE(fs::exists(folder.File("out.vtp")));
    }
  }

  // An exported R is accepted back as --sphere mesh:, or not written at all.
  const std::string a = folder.File("A.vtp"), b = folder.File("B.vtp");
  ASSERT_EQ(RunPqmesh("-q sphere ellipsoid:5,1,1 --subdivisions 1 -o " + Quote(a)).Code, 0);
  result = RunPqmesh("-q sphere mesh:" + Quote(a) + " --subdivisions 1 -o " + Quote(b));
  if (result.Code == 0)
  {
    EXPECT_EQ(RunPqmesh("-q relative " + Quote(surface) + " --sphere mesh:" + Quote(b) + " -o " +
                        Quote(folder.File("out.vtp")))
                .Code,
      0);
  }
  else
  {
    EXPECT_EQ(result.Code, 4) << result.Err;
    EXPECT_NE(result.Err.find("not written"), std::string::npos) << result.Err;
    EXPECT_FALSE(fs::exists(b));
  }

  // Curvature with no valid vertex.
  result = RunPqmesh("curvature " + Quote(surface) + " --method ii --radius-factor 1000 -o " +
                     Quote(folder.File("c.vtp")));
  EXPECT_EQ(result.Code, 0) << result.Err;
  EXPECT_NE(result.Err.find("valid curvature estimate"), std::string::npos) << result.Err;
}

} // namespace
} // namespace pqmesh
