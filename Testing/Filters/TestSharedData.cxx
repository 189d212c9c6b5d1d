// Every mesh in ../shared/data reads, validates and has the counts SOURCES.md lists.
#include "FilterTestSupport.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>

#include <gtest/gtest.h>

namespace pqmesh
{
namespace
{

struct DataFile
{
  std::string Name;
  vtkIdType Points;
  vtkIdType Faces;
  int FaceSize; // 3 or 4: every face has this many points
  int BoundaryLoops;
  int Genus;
};

void PrintTo(const DataFile& file, std::ostream* out)
{
  *out << file.Name;
}

// From ../shared/data/SOURCES.md (V / F after merging coincident STL and OBJ corners).
std::vector<DataFile> DataFiles()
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

class SharedDataTest : public ::testing::TestWithParam<DataFile>
{
};

TEST_P(SharedDataTest, ReadsWithTheListedCounts)
{
  const DataFile& file = GetParam();
  const testing::Outcome outcome =
    testing::ReadAndValidate(std::string(PQMESH_SHARED_DIR) + "/data/" + file.Name);
  ASSERT_TRUE(outcome.Valid) << outcome.Error;
  EXPECT_EQ(outcome.Mesh->GetNumberOfPoints(), file.Points);
  EXPECT_EQ(outcome.Mesh->GetNumberOfPolys(), file.Faces);
  vtkCellArray* polys = outcome.Mesh->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    ASSERT_EQ(polys->GetCellSize(c), file.FaceSize) << "face " << c;
  }
  vtkFieldData* fd = outcome.Surface->GetFieldData();
  EXPECT_EQ(fd->GetArray("NumberOfComponents")->GetTuple1(0), 1);
  EXPECT_EQ(fd->GetArray("NumberOfBoundaryLoops")->GetTuple1(0), file.BoundaryLoops);
  EXPECT_EQ(fd->GetArray("ComponentGenus")->GetTuple1(0), file.Genus);
  // V - E + F = 2 - 2g - b for the polygons themselves.
  const double edges = fd->GetArray("NumberOfEdges")->GetTuple1(0);
  EXPECT_EQ(file.Points - edges + file.Faces, 2 - 2 * file.Genus - file.BoundaryLoops);
  EXPECT_EQ(outcome.Surface->GetNumberOfPolys(), file.Faces * (file.FaceSize - 2));
}

INSTANTIATE_TEST_SUITE_P(Files, SharedDataTest, ::testing::ValuesIn(DataFiles()),
  [](const auto& info) {
    std::string name = info.param.Name;
    for (char& c : name)
    {
      c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    }
    return name;
  });

} // namespace
} // namespace pqmesh
