// pqmesh-studio in its scripted mode (under Xvfb, as every rendering test): it starts, runs
// the pipeline on the default surface, applies a rotation of R, cancels an update, writes
// screenshots and a session, and the session reloads to the same result, in the studio and
// in `pqmesh run --config`.
#include "CommandRunner.h"

#include "vtkPQArrayNames.h"
#include "vtkPQCurvatureTensor.h"
#include "vtkPQDefaultSurfaceSource.h"

#include <vtkDataArray.h>
#include <vtkPolyData.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace pqmesh
{
namespace
{

namespace fs = std::filesystem;
using testing::Quote;

/// The studio with a time limit: a script that waits forever fails instead of hanging.
// Under AddressSanitizer the studio runs without strict_string_checks (the asan test preset
// sets it for everything else): libxkbcommon-x11, as Qt connects to the X server
// (xkb_x11_keymap_new_from_device), strndup()s a keymap name that is not NUL-terminated, a read
// bounded by its length that the strict check reports as a heap overflow in the library.
#if defined(__SANITIZE_ADDRESS__)
const char* const kStudioSanitizerOptions =
  "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=0 ";
#else
const char* const kStudioSanitizerOptions = "";
#endif

testing::CommandResult RunStudio(const std::string& arguments, const std::string& environment = "")
{
  return testing::RunProgram(
    PQMESH_STUDIO_EXECUTABLE, arguments, kStudioSanitizerOptions + environment + " timeout 300");
}

std::string WriteText(
  const testing::TemporaryFolder& folder, const std::string& name, const std::string& text)
{
  const std::string path = folder.File(name);
  std::ofstream(path) << text;
  return path;
}

/// The JSON lines a script's "print" steps wrote.
std::vector<nlohmann::json> Printed(const std::string& out)
{
  std::vector<nlohmann::json> lines;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line))
  {
    if (!line.empty() && line.front() == '{')
    {
      lines.push_back(nlohmann::json::parse(line));
    }
  }
  return lines;
}

/// The number of distinct colours of a PNG (a blank or failed capture has one or two).
std::size_t DistinctColours(const std::string& path, int* width = nullptr)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (width)
  {
    *width = image->GetDimensions()[0];
  }
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  std::set<long> colours;
  for (vtkIdType i = 0; pixels && i < pixels->GetNumberOfTuples(); ++i)
  {
    long key = 0;
    for (int c = 0; c < std::min(3, pixels->GetNumberOfComponents()); ++c)
    {
      key = key * 256 + pixels->GetValue(i * pixels->GetNumberOfComponents() + c);
    }
    colours.insert(key);
  }
  return colours.size();
}

/// The figures a session reproduces (not the seconds, nor whether the update was cancelled).
nlohmann::json Result(nlohmann::json figures)
{
  for (const char* timing : { "seconds", "updateSeconds", "workerSeconds", "displaySeconds" })
  {
    figures.erase(timing);
  }
  figures.erase("cancelled");
  return figures;
}

TEST(Studio, ScriptRunsThePipelineRotatesRAndItsSessionReloads)
{
  const testing::TemporaryFolder folder;
  const std::string view = folder.File("view.png");
  const std::string sphereView = folder.File("sphere.png");
  const std::string comparison = folder.File("comparison.png");
  const std::string session = folder.File("session.json");
  // Coarse (0.5 m edges) to be quick; quads and PQ mesh shown, so every stage runs. R has
  // three different axes, so that turning it about x changes it.
  const std::string script = WriteText(folder, "script.json",
    "[{\"set\": {\"edge-length\": 0.5}}, {\"show\": [\"quads\", \"pq\"]}, {\"apply\": true},"
    " {\"print\": true}, {\"set\": {\"sphere\": \"ellipsoid:1,0.8,0.6\"}},"
    " {\"rotate-r\": [20, 0, 0]}, {\"print\": true},"
    " {\"set\": {\"sphere-rotate\": \"40,0,0\"}}, {\"cancel\": true}, {\"print\": true},"
    " {\"set\": {\"sphere-rotate\": \"30,0,0\"}}, {\"apply\": true}, {\"print\": true},"
    " {\"screenshot\": \"" +
      view + "\"}, {\"sphere-screenshot\": \"" + sphereView +
      "\"}, {\"comparison-screenshot\": \"" + comparison + "\"}, {\"save-session\": \"" + session +
      "\"}]");
  auto result = RunStudio("--script " + Quote(script));
  ASSERT_EQ(result.Code, 0) << result.Err;
  const std::vector<nlohmann::json> printed = Printed(result.Out);
  ASSERT_EQ(printed.size(), 4u) << result.Out;
  const nlohmann::json& classical = printed[0];
  const nlohmann::json& rotated = printed[1];
  const nlohmann::json& final = printed[3];
  EXPECT_EQ(classical["lastStage"], "pq");
  EXPECT_EQ(classical["sphere"], "sphere 1");
  EXPECT_GT(classical["faces"].get<int>(), 500);
  EXPECT_GT(classical["quadFraction"].get<double>(), 0.85);
  EXPECT_LE(classical["pqMaxPlanarity"].get<double>(), 1e-3);
  EXPECT_EQ(rotated["sphere"], "ellipsoid 1, 0.8, 0.6 rotated 20, 0, 0");
  EXPECT_NE(rotated["lines"], classical["lines"]); // another R, other lines
  EXPECT_LE(rotated["pqMaxPlanarity"].get<double>(), 1e-3);
  // Cancelled at once: the views keep the result before. The next update is complete, for
  // the R it names (R's view too: its bounds are those of R turned by 30°, not 20° or 40°).
  EXPECT_TRUE(printed[2]["cancelled"].get<bool>());
  EXPECT_EQ(Result(printed[2]), Result(rotated));
  EXPECT_FALSE(final["cancelled"].get<bool>());
  EXPECT_EQ(final["sphere"], "ellipsoid 1, 0.8, 0.6 rotated 30, 0, 0");
  EXPECT_NE(final["sphereBounds"], rotated["sphereBounds"]);
  EXPECT_LE(final["pqMaxPlanarity"].get<double>(), 1e-3);
  int width = 0;
  EXPECT_GT(DistinctColours(view, &width), 50u) << view; // shaded surface, lines, umbilics
  EXPECT_GT(width, 300);
  EXPECT_GT(DistinctColours(sphereView), 50u) << sphereView;
  EXPECT_GT(DistinctColours(comparison, &width), 50u) << comparison;
  EXPECT_EQ(width, 1800); // lines | quad mesh | PQ mesh

  // The session names what differs from run's defaults, and reloads to the same result.
  const nlohmann::json saved = nlohmann::json::parse(testing::ReadBytes(session));
  EXPECT_EQ(
    saved, nlohmann::json::parse("{\"edge-length\": 0.5, \"sphere\": "
                                 "\"ellipsoid:1,0.8,0.6\", \"sphere-rotate\": \"30,0,0\"}"));
  const std::string reload = WriteText(folder, "reload.json",
    "[{\"session\": \"" + session +
      "\"}, {\"show\": [\"quads\", \"pq\"]}, {\"apply\": true}, {\"print\": true},"
      " {\"drag-r\": [20, 0]}, {\"print\": true}]");
  result = RunStudio("--script " + Quote(reload));
  ASSERT_EQ(result.Code, 0) << result.Err;
  const std::vector<nlohmann::json> reloaded = Printed(result.Out);
  ASSERT_EQ(reloaded.size(), 3u) << result.Out;
  EXPECT_EQ(Result(reloaded[0]), Result(final)); // a fresh process: R's view included
  // Dragging R: the live update stops after the umbilics (the lines follow on release) and
  // turns R about the view's up axis.
  const nlohmann::json& live = reloaded[1];
  EXPECT_EQ(live["lastStage"], "umbilics");
  EXPECT_FALSE(live.contains("lines"));
  EXPECT_NE(live["sphere"], final["sphere"]);
  EXPECT_NE(live["sphereBounds"], final["sphereBounds"]);
  EXPECT_EQ(reloaded[2]["lastStage"], "pq");
  EXPECT_EQ(reloaded[2]["sphere"], live["sphere"]);
  EXPECT_LE(reloaded[2]["pqMaxPlanarity"].get<double>(), 1e-3);

  // `pqmesh run --config` reproduces it.
  const std::string out = folder.File("run");
  result = testing::RunPqmesh(
    "-q run --config " + Quote(session) + " --image-size 64 48 -o " + Quote(out));
  ASSERT_EQ(result.Code, 0) << result.Err;
  const nlohmann::json summary = nlohmann::json::parse(testing::ReadBytes(out + "/summary.json"));
  int compared = 0;
  for (const auto& stage : summary["stages"])
  {
    if (stage["stage"] == "quads")
    {
      EXPECT_EQ(stage["faces"], final["faces"]);
      EXPECT_EQ(stage["quadFraction"], final["quadFraction"]);
      ++compared;
    }
    if (stage["stage"] == "pq")
    {
      EXPECT_EQ(stage["maxPlanarity"], final["pqMaxPlanarity"]);
      ++compared;
    }
    if (stage["stage"] == "relative")
    {
      EXPECT_EQ(stage["sphere"], final["sphere"]);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 3);
}

// Points placed by clicking on the surface: a seed, an umbilic added by hand, two prescribed
// umbilics. Each changes what it should, the markers show, the session keeps the points, and
// `pqmesh run --config` reproduces the result.
TEST(Studio, ClicksOnTheSurfacePlaceSeedsUmbilicsAndPrescribedUmbilics)
{
  // The studio's surface (the default one at 0.5 m edges) with its curvature, to choose
  // points that face the view's camera (1, -1, 1): elliptic ones for the prescription (a
  // saddle can never be a relative umbilic of a convex R).
  vtkNew<vtkPQDefaultSurfaceSource> source;
  source->SetEdgeLength(0.5);
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputConnection(source->GetOutputPort());
  curvature->Update();
  vtkPolyData* surface = curvature->GetOutput();
  vtkDataArray* k = surface->GetPointData()->GetArray(names::PrincipalCurvatures);
  vtkDataArray* normals = surface->GetPointData()->GetArray(names::Normals);
  ASSERT_NE(k, nullptr);
  ASSERT_NE(normals, nullptr);
  const Eigen::Vector3d toCamera = Eigen::Vector3d(1, -1, 1).normalized();
  std::vector<Eigen::Vector3d> elliptic, facing;
  double bounds[6];
  surface->GetBounds(bounds);
  const Eigen::Vector3d centre(
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
  for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
  {
    const Eigen::Vector3d p(surface->GetPoint(v));
    Eigen::Vector3d n;
    normals->GetTuple(v, n.data());
    // Inner points that face the camera well, nearest the centre first (nothing in front).
    if (std::abs(n.dot(toCamera)) > 0.8 && (p - centre).head<2>().norm() < 4)
    {
      facing.push_back(p);
      if (k->GetComponent(v, 0) * k->GetComponent(v, 1) > 1e-4)
      {
        elliptic.push_back(p);
      }
    }
  }
  ASSERT_GE(facing.size(), 2u);
  ASSERT_GE(elliptic.size(), 2u) << "the default surface has elliptic parts";
  // Two prescribed points about 5 m apart. (On this roof, whose normals are all near the
  // vertical, no convex R of degree 3 has two such umbilics; one of degree 4 does.)
  std::size_t far = 1;
  for (std::size_t i = 1; i < elliptic.size(); ++i)
  {
    const auto offFive = [&elliptic](std::size_t j)
    { return std::abs((elliptic[j] - elliptic[0]).norm() - 5); };
    far = offFive(i) < offFive(far) ? i : far;
  }
  const auto json = [](const Eigen::Vector3d& p) { return nlohmann::json{ p.x(), p.y(), p.z() }; };
  const auto pick = [&json](const char* mode, const Eigen::Vector3d& p) {
    return nlohmann::json{ { "pick", { { "mode", mode }, { "point", json(p) } } } };
  };

  const testing::TemporaryFolder folder;
  const std::string view = folder.File("points.png");
  const std::string classical = folder.File("classical.png");
  const std::string session = folder.File("session.json");
  nlohmann::json steps = nlohmann::json::array();
  steps.push_back({ { "set", { { "edge-length", 0.5 } } } });
  steps.push_back({ { "apply", true } });
  steps.push_back({ { "print", true } });
  steps.push_back(pick("seed-1", facing[0]));
  steps.push_back({ { "print", true } });
  steps.push_back(pick("umbilic", facing[1]));
  steps.push_back({ { "print", true } });
  steps.push_back({ { "set", { { "sphere-lmax", 4 } } } });
  steps.push_back(pick("prescribe", elliptic[0]));
  steps.push_back(pick("prescribe", elliptic[far]));
  steps.push_back({ { "print", true } });
  steps.push_back({ { "screenshot", view } });
  steps.push_back({ { "classical-comparison-screenshot", classical } });
  steps.push_back({ { "save-session", session } });
  steps.push_back({ { "set", { { "sphere-lmax", 0 } } } });
  steps.push_back({ { "clear-points", "all" } });
  steps.push_back({ { "print", true } });
  const std::string script = WriteText(folder, "script.json", steps.dump());
  const auto result = RunStudio("--script " + Quote(script));
  ASSERT_EQ(result.Code, 0) << result.Err;
  const std::vector<nlohmann::json> printed = Printed(result.Out);
  ASSERT_EQ(printed.size(), 5u) << result.Out;
  const auto point = [](const nlohmann::json& item)
  {
    std::vector<double> numbers;
    std::stringstream in(item.get<std::string>());
    std::string word;
    while (std::getline(in, word, ','))
    {
      numbers.push_back(std::stod(word));
    }
    return numbers;
  };
  const auto near = [&point](const nlohmann::json& item, const Eigen::Vector3d& p)
  {
    const std::vector<double> q = point(item);
    return q.size() >= 3 && (Eigen::Vector3d(q[0], q[1], q[2]) - p).norm() < 0.05;
  };

  const nlohmann::json& before = printed[0];
  EXPECT_EQ(before["userSeededLines"], 0);
  EXPECT_EQ(before["manualUmbilics"], 0);
  // A seed of family 1 where the click was: a line starts there.
  const nlohmann::json& seeded = printed[1];
  ASSERT_EQ(seeded["points"]["seeds"].size(), 1u) << seeded;
  EXPECT_TRUE(near(seeded["points"]["seeds"][0], facing[0])) << seeded["points"];
  EXPECT_EQ(point(seeded["points"]["seeds"][0]).back(), 1.0) << "family 1";
  EXPECT_GE(seeded["userSeededLines"].get<int>(), 1);
  // An umbilic added by hand.
  const nlohmann::json& manual = printed[2];
  ASSERT_EQ(manual["points"]["manual-umbilics"].size(), 1u);
  EXPECT_TRUE(near(manual["points"]["manual-umbilics"][0], facing[1]));
  EXPECT_EQ(manual["manualUmbilics"], 1);
  EXPECT_EQ(manual["umbilics"].get<int>(), before["umbilics"].get<int>() + 1);
  // Two prescribed umbilics: R is made for them.
  const nlohmann::json& prescribed = printed[3];
  ASSERT_EQ(prescribed["points"]["prescribe"].size(), 2u);
  EXPECT_TRUE(near(prescribed["points"]["prescribe"][0], elliptic[0]));
  EXPECT_TRUE(near(prescribed["points"]["prescribe"][1], elliptic[far]));
  EXPECT_NE(
    prescribed.value("prescribed", "").find("2 prescribed umbilics at degree 4"), std::string::npos)
    << prescribed;
  EXPECT_EQ(prescribed["sphere"].get<std::string>().rfind("spherical harmonics", 0), 0u)
    << prescribed["sphere"];
  EXPECT_NE(prescribed["lines"], manual["lines"]);
  EXPECT_GT(DistinctColours(view), 50u) << view;
  int width = 0;
  EXPECT_GT(DistinctColours(classical, &width), 50u) << classical;
  EXPECT_EQ(width, 1400); // classical | relative
  // Cleared: back to the unit sphere and no manual umbilic or user seed.
  const nlohmann::json& cleared = printed[4];
  EXPECT_EQ(cleared["sphere"], "sphere 1");
  EXPECT_EQ(cleared["manualUmbilics"], 0);
  EXPECT_EQ(cleared["userSeededLines"], 0);
  EXPECT_EQ(cleared["lines"], before["lines"]);

  // The session keeps the points; pqmesh run reproduces the network.
  const nlohmann::json saved = nlohmann::json::parse(testing::ReadBytes(session));
  EXPECT_EQ(saved["seeds"], prescribed["points"]["seeds"]);
  EXPECT_EQ(saved["manual-umbilics"], prescribed["points"]["manual-umbilics"]);
  EXPECT_EQ(saved["prescribe"], prescribed["points"]["prescribe"]);
  const std::string out = folder.File("run");
  const auto run = testing::RunPqmesh(
    "-q run --config " + Quote(session) + " --image-size 64 48 -o " + Quote(out));
  ASSERT_EQ(run.Code, 0) << run.Err;
  const nlohmann::json summary = nlohmann::json::parse(testing::ReadBytes(out + "/summary.json"));
  int compared = 0;
  for (const auto& stage : summary["stages"])
  {
    if (stage["stage"] == "lines")
    {
      EXPECT_EQ(stage["family1"].get<int>() + stage["family2"].get<int>(), prescribed["lines"]);
      EXPECT_EQ(stage["userSeeded"], prescribed["userSeededLines"]);
      ++compared;
    }
    if (stage["stage"] == "umbilics")
    {
      EXPECT_EQ(stage["umbilics"], prescribed["umbilics"]);
      EXPECT_EQ(stage["manual"], 1);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 2);
}

// A session keeps what pqmesh run reads from it: aliases under the panels' names, and run's
// picture options that no panel shows.
TEST(Studio, SessionKeepsEveryOptionItWasGiven)
{
  const testing::TemporaryFolder folder;
  const std::string given = WriteText(folder, "given.json",
    "{\"lmax\": 2, \"image-size\": [800, 600], \"dark\": true, \"keep-ngons\": true}");
  const std::string saved = folder.File("saved.json");
  const std::string script = WriteText(folder, "script.json",
    "[{\"session\": \"" + given + "\"}, {\"save-session\": \"" + saved + "\"}]");
  const auto result = RunStudio("--script " + Quote(script));
  ASSERT_EQ(result.Code, 0) << result.Err;
  EXPECT_EQ(nlohmann::json::parse(testing::ReadBytes(saved)),
    nlohmann::json::parse(
      "{\"sphere-lmax\": 2, \"image-size\": [800, 600], \"dark\": true, \"keep-ngons\": true}"));
}

TEST(Studio, BadScriptsSessionsAndNoDisplayAreClearErrors)
{
  const testing::TemporaryFolder folder;
  const std::string missing = folder.File("missing.json");
  auto result = RunStudio("--script " + Quote(missing));
  EXPECT_EQ(result.Code, 3);
  EXPECT_NE(result.Err.find(missing), std::string::npos) << result.Err;

  for (const auto& [text, code, words] : std::vector<std::tuple<std::string, int, std::string>>{
         { "{\"apply\": true}", 3, "a script is a JSON array" },
         { "[{\"fly\": true}]", 2, "step 1: no step \"fly\"" },
         { "[{\"set\": {\"spacing\": -2}}]", 2, "step 1: \"spacing\"" },
         { "[{\"set\": {\"bogus\": 1}}]", 2, "\"bogus\": no such option" },
         { "[{\"show\": [\"clouds\"]}]", 2, "no layer \"clouds\"" },
         { "[{\"rotate-r\": [1, 2]}]", 2, "takes [RX, RY, RZ]" },
         { "[{\"drag-r\": [0, 0]}]", 2, "takes a move other than [0, 0]" },
         { "[{\"pick\": {\"mode\": \"seed\", \"at\": [5, 5]}}]", 1,
           "step 1: no surface at pixel (5.0, 5.0)" },
         { "[{\"pick\": {\"mode\": \"tree\", \"at\": [5, 5]}}]", 2, "\"pick\" takes" },
         { "[{\"pick\": {\"mode\": \"seed\"}}]", 2, "\"pick\" takes" },
         { "[{\"pick\": {\"mode\": 5, \"at\": [5, 5]}}]", 2, "\"pick\" takes" },
         { "[{\"set\": {\"edge-length\": 1}}, {\"apply\": true},"
           " {\"pick\": {\"mode\": \"seed\", \"at\": [2, 2]}}]",
           1, "step 3: no surface at pixel (2.0, 2.0)" },
         { "[{\"clear-points\": \"trees\"}]", 2, "\"clear-points\" takes" },
         { "[{\"apply\": true}, {\"cancel\": true}]", 1, "step 2: the update ended before" },
         { "[{\"set\": {\"sphere\": \"ellipsoid:1,1,-1\"}}, {\"apply\": true}]", 3,
           "step 2: --sphere ellipsoid:1,1,-1: the relative ellipsoid's axes must be positive" } })
  {
    const std::string script = WriteText(folder, "bad.json", text);
    result = RunStudio("--script " + Quote(script));
    EXPECT_EQ(result.Code, code) << text << ": " << result.Err;
    EXPECT_NE(result.Err.find(words), std::string::npos) << text << ": " << result.Err;
  }

  // A session with a key pqmesh run does not know.
  const std::string session = WriteText(folder, "session.json", "{\"colour\": \"red\"}");
  result = RunStudio("--config " + Quote(session) + " --script " + Quote(missing));
  EXPECT_EQ(result.Code, 2);
  EXPECT_NE(result.Err.find("\"colour\": no such option"), std::string::npos) << result.Err;

  result = RunStudio("--script " + Quote(missing), "env -u DISPLAY -u QT_QPA_PLATFORM");
  EXPECT_EQ(result.Code, 1);
  EXPECT_NE(result.Err.find("no X display"), std::string::npos) << result.Err;
}

} // namespace
} // namespace pqmesh
