// vtkPQScene: the pictures match their baselines; PNG output is atomic; no display, no crash.
#include "BadMeshes.h"
#include "ImageRegression.h"

#include "vtkPQDefaultSurfaceSource.h"
#include "vtkPQMeshValidator.h"
#include "vtkPQMessageCollector.h"
#include "vtkPQScene.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace pqmesh
{
namespace
{

std::string Baseline(const std::string& name)
{
  return std::string(PQMESH_SOURCE_DIR) + "/Testing/Baselines/" + name;
}

std::string NewImages()
{
  return std::string(PQMESH_BINARY_DIR) + "/Testing/Temporary/images";
}

bool HaveDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

vtkSmartPointer<vtkPolyData> CoarseRoof()
{
  vtkNew<vtkPQDefaultSurfaceSource> source;
  source->SetEdgeLength(0.6);
  vtkNew<vtkPQMeshValidator> validator;
  validator->SetInputConnection(source->GetOutputPort());
  validator->Update();
  return validator->GetOutput();
}

vtkSmartPointer<vtkPQScene> TwoViews(vtkPolyData* surface)
{
  auto scene = vtkSmartPointer<vtkPQScene>::New();
  scene->SetImageSize(640, 320);
  scene->AddView("isometric");
  scene->AddSurface(surface, nullptr, true);
  scene->AddView("top");
  scene->SetViewCamera(1, vtkPQScene::CAMERA_TOP);
  scene->AddSurface(surface, nullptr, true);
  return scene;
}

TEST(Scene, MatchesTheBaseline)
{
  ASSERT_TRUE(HaveDisplay()) << "rendering needs an X display: run the tests under xvfb-run";
  const vtkSmartPointer<vtkPolyData> roof = CoarseRoof();
  const vtkSmartPointer<vtkPQScene> scene = TwoViews(roof);
  const testing::ImageComparison result = testing::CompareWithBaseline(
    scene->GetRenderWindow(), Baseline("scene-roof-two-views.png"), NewImages());
  EXPECT_TRUE(result.Passed) << result.Report << "\nnew image: " << result.NewImage
                             << " (review it, then copy it to Testing/Baselines)";
}

TEST(Scene, WritesPNGsAtomically)
{
  ASSERT_TRUE(HaveDisplay()) << "rendering needs an X display: run the tests under xvfb-run";
  const testing::TemporaryFolder folder;
  const vtkSmartPointer<vtkPQScene> scene = TwoViews(CoarseRoof());
  scene->SetBackgroundToDark();
  const std::string path = folder.File("scene.png");
  ASSERT_EQ(scene->WritePNG(path.c_str()), 1);
  vtkNew<vtkPNGReader> png;
  png->SetFileName(path.c_str());
  png->Update();
  int dimensions[3];
  png->GetOutput()->GetDimensions(dimensions);
  EXPECT_EQ(dimensions[0], 640);
  EXPECT_EQ(dimensions[1], 320);
  // A dark background in the corner.
  EXPECT_LT(
    png->GetOutput()->GetScalarComponentAsDouble(dimensions[0] - 2, dimensions[1] - 2, 0, 0), 60);
  // A folder that does not exist: an error naming the file, nothing written.
  vtkNew<vtkPQMessageCollector> messages;
  scene->AddObserver(vtkCommand::ErrorEvent, messages);
  const std::string nowhere = folder.File("no/such/folder/scene.png");
  EXPECT_EQ(scene->WritePNG(nowhere.c_str()), 0);
  ASSERT_EQ(messages->GetNumberOfErrors(), 1);
  EXPECT_NE(messages->GetError(0).find("does not exist"), std::string::npos)
    << messages->GetError(0);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder.Path()),
              std::filesystem::directory_iterator()),
    1);
}

TEST(Scene, NoDisplayIsAnErrorNotACrash)
{
  const std::string saved = HaveDisplay() ? std::getenv("DISPLAY") : "";
  ::unsetenv("DISPLAY");
  const testing::TemporaryFolder folder;
  vtkNew<vtkPQScene> scene;
  vtkNew<vtkPQMessageCollector> messages;
  scene->AddObserver(vtkCommand::ErrorEvent, messages);
  scene->AddSurface(CoarseRoof(), nullptr, false);
  EXPECT_EQ(scene->WritePNG(folder.File("x.png").c_str()), 0);
  ASSERT_EQ(messages->GetNumberOfErrors(), 1);
  EXPECT_NE(messages->GetError(0).find("xvfb-run"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(folder.File("x.png")));

  // A display that is set but does not answer: VTK alone would abort the process.
  ::setenv("DISPLAY", ":4242", 1);
  vtkNew<vtkPQScene> unreachable;
  vtkNew<vtkPQMessageCollector> unreachableMessages;
  unreachable->AddObserver(vtkCommand::ErrorEvent, unreachableMessages);
  unreachable->AddSurface(CoarseRoof(), nullptr, false);
  EXPECT_EQ(unreachable->WritePNG(folder.File("y.png").c_str()), 0);
  ASSERT_EQ(unreachableMessages->GetNumberOfErrors(), 1);
  EXPECT_NE(unreachableMessages->GetError(0).find("cannot connect to the X display :4242"),
    std::string::npos)
    << unreachableMessages->GetError(0);
  EXPECT_FALSE(std::filesystem::exists(folder.File("y.png")));
  ::unsetenv("DISPLAY");
  if (!saved.empty())
  {
    ::setenv("DISPLAY", saved.c_str(), 1);
  }
}

} // namespace
} // namespace pqmesh
