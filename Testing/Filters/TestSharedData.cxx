// Every mesh in ../shared/data reads, validates and has the counts SOURCES.md lists; on the
// closed ones the umbilic indices add up to the Euler characteristic.
#include "FilterTestSupport.h"

#include "SharedData.h"
#include "vtkPQArrayNames.h"

#include "vtkPQCurvatureTensor.h"
#include "vtkPQUmbilicDetector.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>

#include <gtest/gtest.h>

namespace pqmesh
{
namespace
{

class SharedDataTest : public ::testing::TestWithParam<testing::SharedDataFile>
{
};

TEST_P(SharedDataTest, ReadsWithTheListedCounts)
{
  PQMESH_SKIP_WITHOUT_SHARED_DATA();
  const testing::SharedDataFile& file = GetParam();
  const testing::Outcome outcome = testing::ReadAndValidate(testing::SharedDataPath(file.Name));
  ASSERT_TRUE(outcome.Valid) << outcome.Error;
  EXPECT_EQ(outcome.Mesh->GetNumberOfPoints(), file.Points);
  EXPECT_EQ(outcome.Mesh->GetNumberOfPolys(), file.Faces);
  vtkCellArray* polys = outcome.Mesh->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    ASSERT_EQ(polys->GetCellSize(c), file.FaceSize) << "face " << c;
  }
  vtkFieldData* fd = outcome.Surface->GetFieldData();
  EXPECT_EQ(fd->GetArray(names::NumberOfComponents)->GetTuple1(0), 1);
  EXPECT_EQ(fd->GetArray(names::NumberOfBoundaryLoops)->GetTuple1(0), file.BoundaryLoops);
  EXPECT_EQ(fd->GetArray(names::ComponentGenus)->GetTuple1(0), file.Genus);
  // V - E + F = 2 - 2g - b for the polygons themselves.
  const double edges = fd->GetArray(names::NumberOfEdges)->GetTuple1(0);
  EXPECT_EQ(file.Points - edges + file.Faces, file.EulerCharacteristic());
  EXPECT_EQ(outcome.Surface->GetNumberOfPolys(), file.Faces * (file.FaceSize - 2));
}

// Poincaré–Hopf on real meshes (a torus, Crane's spot, a bumpy torus): exact whatever the noise
// of the estimated field.
class ClosedSharedDataTest : public ::testing::TestWithParam<testing::SharedDataFile>
{
};

TEST_P(ClosedSharedDataTest, UmbilicIndicesAddUpToTheEulerCharacteristic)
{
  PQMESH_SKIP_WITHOUT_SHARED_DATA();
  const testing::SharedDataFile& file = GetParam();
  const testing::Outcome outcome = testing::ReadAndValidate(testing::SharedDataPath(file.Name));
  ASSERT_TRUE(outcome.Valid) << outcome.Error;
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(outcome.Surface);
  vtkNew<vtkPQUmbilicDetector> umbilics;
  umbilics->SetInputConnection(curvature->GetOutputPort());
  umbilics->Update();
  ASSERT_EQ(umbilics->GetErrorCode(), 0u);
  vtkFieldData* fd = umbilics->GetOutput()->GetFieldData();
  EXPECT_EQ(fd->GetArray(names::NumberOfSkippedFaces)->GetTuple1(0), 0);
  EXPECT_EQ(fd->GetArray(names::IndexSum)->GetTuple1(0), file.EulerCharacteristic());
}

std::string TestName(const ::testing::TestParamInfo<testing::SharedDataFile>& info)
{
  std::string name = info.param.Name;
  for (char& c : name)
  {
    c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  return name;
}

std::vector<testing::SharedDataFile> ClosedFiles()
{
  std::vector<testing::SharedDataFile> closed;
  for (const testing::SharedDataFile& file : testing::SharedDataFiles())
  {
    if (file.BoundaryLoops == 0) // open: the index sum depends on the field at the boundary
    {
      closed.push_back(file);
    }
  }
  return closed;
}

INSTANTIATE_TEST_SUITE_P(
  Files, SharedDataTest, ::testing::ValuesIn(testing::SharedDataFiles()), TestName);
INSTANTIATE_TEST_SUITE_P(Files, ClosedSharedDataTest, ::testing::ValuesIn(ClosedFiles()), TestName);

} // namespace
} // namespace pqmesh
