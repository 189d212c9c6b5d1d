// The mesh zoo: every fixture through every command of the implemented stages. Each
// run either succeeds with complete, finite output or fails with its exit code and a message
// naming the file; never a crash, a hang (each run has a time limit), a partial output file or
// a changed input file.
#include "AnalyticSurfaces.h"

#include "CommandRunner.h"
#include "SharedData.h"
#include "vtkPQArrayNames.h"

#include "vtkPQMeshReader.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <functional>
#include <iostream>

#include <cmath>
#include <filesystem>
#include <random>

namespace pqmesh
{
namespace
{

namespace fs = std::filesystem;

struct ZooEntry
{
  std::string Name;
  /// Writes the fixture to the path given (null for the files of ../shared/data).
  std::function<void(const std::string&)> Write;
  bool Good = true; ///< a mesh every stage must accept (exit 0)
  /// `pqmesh sphere mesh:FIXTURE`: 0 for a closed convex mesh, 4 for a closed one that is not
  /// convex, 3 for one that is not a single closed surface.
  int AsRelativeSphere = 3;
  std::string Extension;  ///< appended to the name for the file written (".off" or none)
  std::string SharedPath; ///< where the shared file is, for those of ../shared/data
};

GeneratedMesh SingleTriangle()
{
  GeneratedMesh mesh;
  mesh.Coordinates.resize(3, 3);
  mesh.Coordinates << 0, 1, 0, 0, 0, 1, 0, 0, 0;
  mesh.Faces = { { 0, 1, 2 } };
  return mesh;
}

/// A fan of `sectors` triangles around one vertex; `rings` more rings make a flat disc.
GeneratedMesh FlatDisc(int rings, int sectors)
{
  GeneratedMesh mesh;
  mesh.Coordinates.resize(3, 1 + rings * sectors);
  mesh.Coordinates.col(0).setZero();
  for (int r = 1; r <= rings; ++r)
  {
    for (int s = 0; s < sectors; ++s)
    {
      const double angle = 2 * M_PI * (s + 0.5 * r) / sectors;
      mesh.Coordinates.col(1 + (r - 1) * sectors + s) << r * std::cos(angle), r * std::sin(angle),
        0;
    }
  }
  auto id = [sectors](int r, int s)
  { return static_cast<Index>(1 + (r - 1) * sectors + (s % sectors)); };
  for (int s = 0; s < sectors; ++s)
  {
    mesh.Faces.push_back({ 0, id(1, s), id(1, s + 1) });
  }
  for (int r = 1; r < rings; ++r)
  {
    for (int s = 0; s < sectors; ++s)
    {
      mesh.Faces.push_back({ id(r, s), id(r + 1, s), id(r + 1, s + 1) });
      mesh.Faces.push_back({ id(r, s), id(r + 1, s + 1), id(r, s + 1) });
    }
  }
  return mesh;
}

/// Two rows of points, 1e-3 apart, 10 long: triangles with angles near 0.
GeneratedMesh SkinnyStrip(int columns)
{
  GeneratedMesh mesh;
  mesh.Coordinates.resize(3, 2 * columns);
  for (int i = 0; i < columns; ++i)
  {
    const double x = 10.0 * i / (columns - 1);
    mesh.Coordinates.col(2 * i) << x, 0, 0.01 * std::sin(x);
    mesh.Coordinates.col(2 * i + 1) << x, 1e-3, 0.01 * std::sin(x);
  }
  for (Index i = 0; i + 1 < columns; ++i)
  {
    mesh.Faces.push_back({ 2 * i, 2 * i + 2, 2 * i + 3 });
    mesh.Faces.push_back({ 2 * i, 2 * i + 3, 2 * i + 1 });
  }
  return mesh;
}

GeneratedMesh Transformed(GeneratedMesh mesh, double scale, double offset)
{
  mesh.Coordinates = (mesh.Coordinates * scale).array() + offset;
  return mesh;
}

GeneratedMesh TwoComponents()
{
  GeneratedMesh a = testing::MakeSphere(1)->Mesh(800, 1);
  const GeneratedMesh b = Transformed(testing::MakeTorus(2, 0.75)->Mesh(1200, 2), 1, 5);
  const Index offset = static_cast<Index>(a.Coordinates.cols());
  Points both(3, a.Coordinates.cols() + b.Coordinates.cols());
  both << a.Coordinates, b.Coordinates;
  a.Coordinates = both;
  for (const Face& f : b.Faces)
  {
    a.Faces.push_back({ f[0] + offset, f[1] + offset, f[2] + offset });
  }
  return a;
}

GeneratedMesh WithHole()
{
  GeneratedMesh mesh = testing::MakeSaddle(2, 1)->Mesh(1500, 3);
  std::vector<Face> kept;
  for (const Face& f : mesh.Faces)
  {
    const Eigen::Vector3d c =
      (mesh.Coordinates.col(f[0]) + mesh.Coordinates.col(f[1]) + mesh.Coordinates.col(f[2])) / 3;
    if (c.head<2>().norm() > 0.3)
    {
      kept.push_back(f);
    }
  }
  mesh.Faces = kept;
  return mesh;
}

GeneratedMesh Noisy()
{
  GeneratedMesh mesh = testing::MakeSphere(1)->Mesh(3000, 4);
  std::mt19937 random(5);
  std::normal_distribution<double> gauss(0, 0.01);
  for (Index v = 0; v < mesh.Coordinates.cols(); ++v)
  {
    mesh.Coordinates.col(v) += Eigen::Vector3d(gauss(random), gauss(random), gauss(random));
  }
  return mesh;
}

/// The zoo's fixtures in a fixed order, each written on demand: the tests are registered one
/// per fixture, so that each has its own time limit and CTest runs them side by side.
std::vector<ZooEntry> MakeZoo()
{
  std::vector<ZooEntry> zoo;
  auto add = [&](const std::string& name, std::function<GeneratedMesh()> make, bool good = true,
               int asRelativeSphere = 3)
  {
    zoo.push_back({ name, [make](const std::string& path) { testing::WriteOff(path, make()); },
      good, asRelativeSphere, ".off", "" });
  };
  add("single-triangle", SingleTriangle);
  add("flat-disc", [] { return FlatDisc(12, 40); });
  add(
    "sphere", [] { return testing::MakeSphere(1)->Mesh(2000, 6); }, true, 0);
  add("cylinder", [] { return testing::MakeCylinder(1, 3)->Mesh(2000, 7); });
  add("skinny-strip", [] { return SkinnyStrip(300); });
  add("fan-valence-200", [] { return FlatDisc(1, 200); });
  add("two-components", TwoComponents);
  add("hole", WithHole);
  add(
    "around-1e6", [] { return Transformed(testing::MakeSphere(1)->Mesh(1500, 8), 1, 1e6); }, true,
    0);
  add(
    "around-1e-6", [] { return Transformed(testing::MakeSphere(1)->Mesh(1500, 9), 1e-6, 0); }, true,
    0);
  add("noisy", Noisy, true, 4); // noise of 1% of the radius dents it
  for (const testing::BadMesh& bad : testing::MakeBadMeshes())
  {
    // Some fixtures are only warnings (an unreferenced vertex): those must be accepted.
    const std::string name = bad.Name;
    add(
      name, [name] { return testing::FindBadMesh(name).Mesh; }, !bad.IsError);
  }
  auto addBytes = [&](const std::string& name, const std::string& bytes)
  {
    zoo.push_back({ name, [bytes](const std::string& path) { testing::WriteBytes(path, bytes); },
      false, 3, "", "" });
  };
  std::mt19937 random(11);
  std::string garbage(4096, '\0');
  for (char& c : garbage)
  {
    c = static_cast<char>(random() & 0xff);
  }
  for (const char* extension : { ".off", ".obj", ".ply", ".stl", ".vtp", ".vtk" })
  {
    addBytes(std::string("garbage") + extension, garbage);
    addBytes(std::string("empty") + extension, "");
  }
  // Binary STL and PLY cut off in the middle of their data.
  std::string stl(80, ' ');
  const std::uint32_t triangles = 100;
  stl.append(reinterpret_cast<const char*>(&triangles), 4);
  stl.append(50 * 40, '\1');
  addBytes("truncated.stl", stl);
  addBytes("truncated.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty "
                            "float x\nproperty float y\nproperty float z\nelement face 10\n"
                            "property list uchar int vertex_indices\nend_header\n" +
                              std::string(300, '\2'));
  // Registered whether or not ../shared/data is there (skipped without it). The closed ones
  // (torus, spot, bumpy torus) are not convex.
  for (const testing::SharedDataFile& file : testing::SharedDataFiles())
  {
    zoo.push_back({ file.Name, nullptr, true, file.BoundaryLoops == 0 ? 4 : 3, "",
      testing::SharedDataPath(file.Name) });
  }
  return zoo;
}

/// The zoo, made once for the registration, the names and the tests.
const std::vector<ZooEntry>& TheZoo()
{
  static const std::vector<ZooEntry> zoo = MakeZoo();
  return zoo;
}

/// Every point and cell array of `path` is complete and finite; the named arrays exist.
void ExpectCompleteAndFinite(const std::string& path, const std::vector<const char*>& required)
{
  vtkNew<vtkPQMeshReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  ASSERT_EQ(reader->GetErrorCode(), 0u) << path;
  vtkPolyData* mesh = reader->GetOutput();
  for (const char* name : required)
  {
    EXPECT_NE(mesh->GetPointData()->GetArray(name), nullptr) << path << ": " << name;
  }
  for (vtkDataSetAttributes* data :
    std::initializer_list<vtkDataSetAttributes*>{ mesh->GetPointData(), mesh->GetCellData() })
  {
    const vtkIdType tuples =
      data == mesh->GetPointData() ? mesh->GetNumberOfPoints() : mesh->GetNumberOfCells();
    for (int a = 0; a < data->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = data->GetArray(a);
      if (!array)
      {
        continue;
      }
      EXPECT_EQ(array->GetNumberOfTuples(), tuples) << path << ": " << array->GetName();
      for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
      {
        if (!std::isfinite(array->GetComponent(i / array->GetNumberOfComponents(),
              static_cast<int>(i % array->GetNumberOfComponents()))))
        {
          ADD_FAILURE() << path << ": " << array->GetName() << " is not finite at " << i;
          break;
        }
      }
    }
  }
}

struct Command
{
  std::string Name;
  std::string Arguments; ///< with INPUT and OUTPUT placeholders
  std::string Output;    ///< file name of the output in the run's folder
  std::vector<const char*> Arrays;
};

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
  {
    text.replace(at, from.size(), to);
  }
  return text;
}

class Zoo : public ::testing::TestWithParam<std::size_t>
{
};

TEST_P(Zoo, EveryCommand)
{
  const ZooEntry& entry = TheZoo().at(GetParam());
  const testing::TemporaryFolder folder;
  std::string path = entry.SharedPath;
  if (entry.Write)
  {
    path = folder.File(entry.Name + entry.Extension);
    entry.Write(path);
  }
  else if (!fs::exists(path))
  {
    GTEST_SKIP() << path << " is absent (../shared/data)";
  }
  const std::vector<const char*> curvatureArrays = { names::Normals, names::PrincipalCurvatures,
    names::PrincipalDirection1, names::PrincipalDirection2, names::CurvatureValid };
  std::vector<const char*> relativeArrays = curvatureArrays;
  for (const char* name :
    { names::RelativeCurvatures, names::RelativeDirection1, names::RelativeDirection2,
      names::RelativeGaussImage, names::RelativeAngle, names::RelativeValid })
  {
    relativeArrays.push_back(name);
  }
  const std::vector<const char*> umbilicArrays = { names::UmbilicType, names::UmbilicIndex,
    names::FaceId, names::Separatrices, names::SeparatrixDirections, names::Barycentric,
    names::Manual, names::RelativeDelta, names::Residual };
  const std::vector<Command> commands = {
    { "info", "info --json INPUT", "", {} },
    { "curvature", "curvature INPUT -o OUTPUT", "out.vtp", curvatureArrays },
    { "curvature-ii", "curvature INPUT -o OUTPUT --method ii", "out.vtp", curvatureArrays },
    { "relative", "relative INPUT -o OUTPUT --sphere ellipsoid:2,1,1 --sphere-rotate 10,20,30",
      "out.vtp", relativeArrays },
    { "relative-sh",
      "relative INPUT -o OUTPUT --sphere superellipsoid:2,0.7,1.4,2.5 --sphere-lmax 35", "out.vtp",
      relativeArrays },
    { "umbilics", "umbilics INPUT -o OUTPUT --regions OUTPUT-regions.vtp", "u.vtp", umbilicArrays },
    { "umbilics-relative",
      "umbilics INPUT -o OUTPUT --sphere ellipsoid:2,1,1 --detection thesis --method ii", "u.vtp",
      umbilicArrays },
    { "trace", "trace INPUT -o OUTPUT", "l.vtp", { names::FaceId } },
    { "trace-relative",
      "trace INPUT -o OUTPUT --sphere ellipsoid:2,1,1 --integration segments --initial anisotropic",
      "l.vtp", { names::FaceId } },
    { "sphere-mesh", "sphere mesh:INPUT --subdivisions 2 -o OUTPUT", "r.vtp",
      { names::Normals, names::PrincipalRadii } },
    // Triangles only are planar already; the polygon meshes reach it through `run`.
    { "planarize", "planarize INPUT --reference INPUT -o OUTPUT", "p.vtp",
      { names::Displacement, names::Closeness } },
    { "run", "run INPUT -o OUTPUT --image-size 160 120", "run", {} },
    // Drawing needs no valid mesh: a defective one is drawn as it is, or refused (3).
    { "render", "render INPUT -o OUTPUT --image-size 160 120", "r.png", {} },
  };
  {
    const std::string before = testing::ReadBytes(path);
    for (const Command& command : commands)
    {
      SCOPED_TRACE(entry.Name + " / " + command.Name);
      const testing::TemporaryFolder work("pqmesh-zoo");
      const std::string output = command.Output.empty() ? "" : work.File(command.Output);
      const std::string arguments = Replace(
        Replace(command.Arguments, "INPUT", "'" + path + "'"), "OUTPUT", "'" + output + "'");
      const auto start = std::chrono::steady_clock::now();
      const testing::CommandResult result =
        testing::RunPqmesh("--quiet " + arguments, "timeout 300");
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (seconds > 3)
      {
        std::cout << entry.Name << " / " << command.Name << ": " << seconds << " s\n";
      }
      ASSERT_NE(result.Code, 124) << "timed out";
      ASSERT_LT(result.Code, 5) << "crashed: " << result.Err;
      const int expected = !entry.Good                     ? 3
                           : command.Name == "sphere-mesh" ? entry.AsRelativeSphere
                                                           : 0;
      if (command.Name == "render" && !entry.Good && result.Code == 0)
      {
        EXPECT_TRUE(fs::is_regular_file(output)); // drawn as it is
      }
      else
      {
        EXPECT_EQ(result.Code, expected) << result.Err;
      }
      if (result.Code == 0)
      {
        if (command.Name == "render")
        {
          EXPECT_GT(fs::file_size(output), 100u);
        }
        else if (command.Name == "run")
        {
          EXPECT_TRUE(fs::is_regular_file(output + "/summary.json"));
          ExpectCompleteAndFinite(output + "/surface.vtp", relativeArrays);
          ExpectCompleteAndFinite(output + "/umbilics.vtp", umbilicArrays);
          ExpectCompleteAndFinite(output + "/lines.vtp", { names::FaceId });
          ExpectCompleteAndFinite(
            output + "/quads.vtp", { names::VertexKind, names::LineIds, names::FaceId });
          ExpectCompleteAndFinite(
            output + "/pq.vtp", { names::VertexKind, names::Displacement, names::Closeness });
          EXPECT_TRUE(fs::is_regular_file(output + "/pq.obj"));
        }
        else if (!output.empty() && command.Name != "render")
        {
          ExpectCompleteAndFinite(output, command.Arrays);
        }
      }
      else
      {
        EXPECT_TRUE(result.Code == 3 || result.Code == 4) << result.Code << ": " << result.Err;
        EXPECT_NE(result.Err.find("pqmesh: "), std::string::npos) << result.Err;
        EXPECT_EQ(result.Err.find('\n'), result.Err.size() - 1) << "one line: " << result.Err;
        if (!output.empty() && command.Name != "run")
        {
          EXPECT_FALSE(fs::exists(output)) << "no partial output";
          EXPECT_FALSE(fs::exists(output + "-regions.vtp")) << "no partial output";
        }
        if (command.Name == "run")
        {
          EXPECT_FALSE(fs::exists(output + "/summary.json"));
        }
      }
    }
    EXPECT_EQ(testing::ReadBytes(path), before) << entry.Name << " was changed";
  }
}

/// The test's name: the fixture's, in the characters GoogleTest allows.
std::string ZooTestName(const ::testing::TestParamInfo<std::size_t>& info)
{
  std::string name = TheZoo().at(info.param).Name;
  for (char& c : name)
  {
    if (!std::isalnum(static_cast<unsigned char>(c)))
    {
      c = '_';
    }
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(
  Fixtures, Zoo, ::testing::Range<std::size_t>(0, TheZoo().size()), ZooTestName);

} // namespace
} // namespace pqmesh
