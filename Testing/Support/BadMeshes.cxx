#include "BadMeshes.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace pqmesh
{
namespace testing
{

GeneratedMesh MakeGrid(int n)
{
  GeneratedMesh mesh;
  mesh.Coordinates.resize(3, (n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      mesh.Coordinates.col(j * (n + 1) + i) = Eigen::Vector3d(i, j, 0);
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const Index a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      mesh.Faces.push_back({ a, b, d });
      mesh.Faces.push_back({ a, d, c });
    }
  }
  return mesh;
}

namespace
{
void AddPoint(GeneratedMesh& mesh, const Eigen::Vector3d& p)
{
  mesh.Coordinates.conservativeResize(3, mesh.Coordinates.cols() + 1);
  mesh.Coordinates.col(mesh.Coordinates.cols() - 1) = p;
}

// A Möbius strip: a band of quads whose ends are glued with a half twist.
GeneratedMesh MakeMoebius(int segments)
{
  GeneratedMesh mesh;
  mesh.Coordinates.resize(3, 2 * segments);
  for (int i = 0; i < segments; ++i)
  {
    const double u = 2 * M_PI * i / segments;
    for (int side = 0; side < 2; ++side)
    {
      const double v = side == 0 ? -0.3 : 0.3;
      mesh.Coordinates.col(2 * i + side) = Eigen::Vector3d((1 + v * std::cos(u / 2)) * std::cos(u),
        (1 + v * std::cos(u / 2)) * std::sin(u), v * std::sin(u / 2));
    }
  }
  for (int i = 0; i < segments; ++i)
  {
    const Index a = 2 * i, b = 2 * i + 1;
    Index c = 2 * (i + 1), d = 2 * (i + 1) + 1;
    if (i == segments - 1)
    {
      // The half twist: the last segment joins the first with its sides swapped.
      c = 1;
      d = 0;
    }
    mesh.Faces.push_back({ a, c, d });
    mesh.Faces.push_back({ a, d, b });
  }
  return mesh;
}
} // namespace

std::vector<BadMesh> MakeBadMeshes()
{
  std::vector<BadMesh> fixtures;
  auto add = [&fixtures](const char* name, MeshDefect defect, GeneratedMesh mesh, bool error = true)
  {
    fixtures.push_back({ name, defect, error, std::move(mesh) });
  };
  {
    GeneratedMesh mesh = MakeGrid();
    mesh.Faces.clear();
    add("empty-mesh", MeshDefect::EmptyMesh, mesh);
  }
  {
    GeneratedMesh mesh = MakeGrid();
    mesh.Coordinates(2, 7) = std::numeric_limits<double>::quiet_NaN();
    add("non-finite-coordinate", MeshDefect::NonFiniteCoordinate, mesh);
  }
  {
    GeneratedMesh mesh = MakeGrid();
    mesh.Faces[5][2] = 99;
    add("index-out-of-range", MeshDefect::IndexOutOfRange, mesh);
  }
  {
    GeneratedMesh mesh = MakeGrid();
    mesh.Faces[3] = { mesh.Faces[3][0], mesh.Faces[3][0], mesh.Faces[3][1] };
    add("degenerate-face-repeated-vertex", MeshDefect::DegenerateFace, mesh);
  }
  {
    // The corner vertex 0 moved onto the line through vertices 1 and 6: triangle (0, 1, 6) has
    // zero area.
    GeneratedMesh mesh = MakeGrid();
    mesh.Coordinates.col(0) = Eigen::Vector3d(1.0, 0.5, 0);
    add("degenerate-face-zero-area", MeshDefect::DegenerateFace, mesh);
  }
  {
    GeneratedMesh mesh = MakeGrid();
    mesh.Faces.push_back(mesh.Faces[10]);
    add("duplicate-face", MeshDefect::DuplicateFace, mesh);
  }
  {
    // A fin: a third triangle on an interior edge of the grid.
    GeneratedMesh mesh = MakeGrid();
    AddPoint(mesh, Eigen::Vector3d(1.5, 1.5, 1.0));
    const Face& t = mesh.Faces[10];
    mesh.Faces.push_back({ t[0], t[1], static_cast<Index>(mesh.Coordinates.cols() - 1) });
    add("non-manifold-edge", MeshDefect::NonManifoldEdge, mesh);
  }
  {
    // Two triangles touching at one vertex only (a bow-tie), beside the grid's corner.
    GeneratedMesh mesh = MakeGrid();
    const Index corner = 24; // (4, 4)
    AddPoint(mesh, Eigen::Vector3d(5, 4, 0.5));
    AddPoint(mesh, Eigen::Vector3d(4, 5, 0.5));
    mesh.Faces.push_back({ corner, 25, 26 });
    add("non-manifold-vertex", MeshDefect::NonManifoldVertex, mesh);
  }
  add("non-orientable", MeshDefect::NonOrientable, MakeMoebius(24));
  {
    GeneratedMesh mesh = MakeGrid();
    std::swap(mesh.Faces[12][1], mesh.Faces[12][2]);
    add("inconsistent-orientation", MeshDefect::InconsistentOrientation, mesh);
  }
  {
    GeneratedMesh mesh = MakeGrid();
    AddPoint(mesh, Eigen::Vector3d(9, 9, 9));
    add("unreferenced-vertex", MeshDefect::UnreferencedVertex, mesh, false);
  }
  {
    // 1e-8 across: below the sizes pqmesh works at (a blank picture, no valid curvature).
    GeneratedMesh mesh = MakeGrid();
    mesh.Coordinates *= 1e-8 / 4;
    add("coordinate-scale-tiny", MeshDefect::CoordinateScale, mesh);
  }
  {
    GeneratedMesh mesh = MakeGrid();
    mesh.Coordinates *= 1e80; // curvature was all invalid, the conformal map undefined
    add("coordinate-scale-huge", MeshDefect::CoordinateScale, mesh);
  }
  return fixtures;
}

const BadMesh& FindBadMesh(const std::string& name)
{
  static const std::vector<BadMesh> fixtures = MakeBadMeshes();
  for (const BadMesh& fixture : fixtures)
  {
    if (fixture.Name == name)
    {
      return fixture;
    }
  }
  throw std::out_of_range("no bad-mesh fixture named " + name);
}

namespace
{
void WriteCoordinate(std::ostream& out, double value)
{
  if (std::isfinite(value))
  {
    out << value;
  }
  else
  {
    out << (std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf"));
  }
}
} // namespace

void WriteOff(const std::string& path, const GeneratedMesh& mesh)
{
  std::ostringstream out;
  out << std::setprecision(17) << "OFF\n"
      << mesh.Coordinates.cols() << " " << mesh.Faces.size() << " 0\n";
  for (Eigen::Index v = 0; v < mesh.Coordinates.cols(); ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      WriteCoordinate(out, mesh.Coordinates(k, v));
      out << (k < 2 ? " " : "\n");
    }
  }
  for (const Face& t : mesh.Faces)
  {
    out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  }
  WriteBytes(path, out.str());
}

void WriteObj(const std::string& path, const GeneratedMesh& mesh)
{
  std::ostringstream out;
  out << std::setprecision(17);
  for (Eigen::Index v = 0; v < mesh.Coordinates.cols(); ++v)
  {
    out << "v";
    for (int k = 0; k < 3; ++k)
    {
      out << " ";
      WriteCoordinate(out, mesh.Coordinates(k, v));
    }
    out << "\n";
  }
  for (const Face& t : mesh.Faces)
  {
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  WriteBytes(path, out.str());
}

TemporaryFolder::TemporaryFolder(const std::string& prefix)
{
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!::mkdtemp(pattern.data()))
  {
    throw std::runtime_error("cannot create a temporary folder");
  }
  Folder = pattern;
}

TemporaryFolder::~TemporaryFolder()
{
  std::error_code ignored;
  std::filesystem::remove_all(Folder, ignored);
}

std::string TemporaryFolder::File(const std::string& name) const
{
  return Folder + "/" + name;
}

void WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out)
  {
    throw std::runtime_error("cannot write " + path);
  }
}

std::string ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

} // namespace testing
} // namespace pqmesh
