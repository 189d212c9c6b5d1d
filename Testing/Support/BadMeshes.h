// Meshes with exactly one defect each (MeshValidation.h), and files made from them.
#pragma once

#include "Mesh/MeshValidation.h"
#include "RingMesher.h"

#include <ostream>
#include <string>
#include <vector>

namespace pqmesh
{
namespace testing
{

struct BadMesh
{
  /// A file-name friendly name, e.g. "non-manifold-edge".
  std::string Name;
  /// The defect validation must report first.
  MeshDefect Expected = MeshDefect::EmptyMesh;
  /// Whether the defect is an error (the mesh is rejected) rather than a warning.
  bool IsError = true;
  GeneratedMesh Mesh;
};

/// For GoogleTest's messages.
inline void PrintTo(const BadMesh& mesh, std::ostream* out)
{
  *out << mesh.Name;
}

/// One fixture per defect of MeshDefect (two for degenerate faces: a repeated vertex and zero
/// area), each otherwise a small valid open mesh.
std::vector<BadMesh> MakeBadMeshes();

/// The fixture of that name (throws std::out_of_range if there is none).
const BadMesh& FindBadMesh(const std::string& name);

/// A small valid mesh: a 4 x 4 grid of quads split into triangles, in the plane z = 0.
GeneratedMesh MakeGrid(int n = 4);

/// Writes `mesh` as ASCII OFF or OBJ ("nan" for non-finite coordinates, indices as they are).
void WriteOff(const std::string& path, const GeneratedMesh& mesh);
void WriteObj(const std::string& path, const GeneratedMesh& mesh);

/// A fresh empty folder under the system's temporary folder, removed with the object.
class TemporaryFolder
{
public:
  explicit TemporaryFolder(const std::string& prefix = "pqmesh-test");
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& Path() const { return Folder; }
  /// Path() + "/" + name.
  std::string File(const std::string& name) const;

private:
  std::string Folder;
};

/// Writes raw bytes to a file.
void WriteBytes(const std::string& path, const std::string& bytes);
/// Reads a whole file (empty if missing).
std::string ReadBytes(const std::string& path);

} // namespace testing
} // namespace pqmesh
