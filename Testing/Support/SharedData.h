// The meshes of ../shared/data and what ../shared/data/SOURCES.md says about each.
#pragma once

#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace pqmesh
{
namespace testing
{

struct SharedDataFile
{
  std::string Name;
  long long Points = 0; ///< after merging the coincident corners of STL files
  long long Faces = 0;
  int FaceSize = 3; ///< every face has this many points
  int BoundaryLoops = 0;
  int Genus = 0;
  int EulerCharacteristic() const { return 2 - 2 * Genus - BoundaryLoops; }
};

inline void PrintTo(const SharedDataFile& file, std::ostream* out)
{
  *out << file.Name;
}

/// Whether ../shared/data is there (its SOURCES.md). The tests on it are always registered and
/// skip themselves without it (PQMESH_SKIP_WITHOUT_SHARED_DATA), so that a missing folder shows
/// as skipped tests, not as fewer tests.
inline bool SharedDataAvailable()
{
  std::ifstream sources(std::string(PQMESH_SHARED_DIR) + "/data/SOURCES.md");
  return sources.good();
}

#define PQMESH_SKIP_WITHOUT_SHARED_DATA()                                                          \
  if (!::pqmesh::testing::SharedDataAvailable())                                                   \
  GTEST_SKIP() << "no shared data at " PQMESH_SHARED_DIR "/data"

/// The full path of a shared data file.
inline std::string SharedDataPath(const std::string& name)
{
  return std::string(PQMESH_SHARED_DIR) + "/data/" + name;
}

/// The table of SOURCES.md: name, points, faces, face size, boundary loops, genus.
inline std::vector<SharedDataFile> SharedDataFiles()
{
  return {
    { "Concerthall.off", 6897, 13535, 3, 1, 0 },
    { "aqua-center.off", 5000, 9669, 3, 3, 0 },
    { "dome.off", 5000, 9635, 3, 1, 0 },
    { "inspired_mesh.obj", 2244, 4288, 3, 1, 0 },
    { "lilium.obj", 3389, 6590, 3, 1, 0 },
    { "bumpytorus.stl", 15279, 30558, 3, 0, 1 },
    { "spot.obj", 11533, 23062, 3, 0, 0 },
    { "torus.obj", 2304, 4608, 3, 0, 1 },
    { "inspired_mesh_quads_Conjugate.off", 1749, 1633, 4, 1, 0 },
    { "M2_eq_quad2.obj", 920, 871, 4, 1, 0 },
    { "botanic-garden-bubble-0.obj", 1121, 1076, 4, 1, 0 },
  };
}

} // namespace testing
} // namespace pqmesh
