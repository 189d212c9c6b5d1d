// vtkPQScene: the pictures match their baselines; PNG output is atomic; no display, no crash.
#include "BadMeshes.h"
#include "Support/LeakCheckExemption.h"

#include "ImageRegression.h"
#include "vtkPQArrayNames.h"

#include "vtkPQCurvatureLineTracer.h"
#include "vtkPQCurvatureTensor.h"
#include "vtkPQDefaultSurfaceSource.h"
#include "vtkPQMeshValidator.h"
#include "vtkPQMessageCollector.h"
#include "vtkPQQuadExtractor.h"
#include "vtkPQRelativeCurvature.h"
#include "vtkPQRelativeSphere.h"
#include "vtkPQRepresentation.h"
#include "vtkPQScene.h"
#include "vtkPQUmbilicDetector.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCommand.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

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

// AUTOMATIC_COLUMNS: the grid in which the views' content appears largest. The roof is wide
// (its isometric view about 2:1): two columns of three rows in 1200 × 900; a ball is round:
// three columns of two rows. No rendering is needed to choose.
TEST(Scene, AutomaticColumnsShowTheContentLargest)
{
  const vtkSmartPointer<vtkPolyData> roof = CoarseRoof();
  vtkNew<vtkSphereSource> ball;
  ball->Update();
  for (const auto& [data, columns] :
    std::vector<std::pair<vtkPolyData*, int>>{ { roof, 2 }, { ball->GetOutput(), 3 } })
  {
    vtkNew<vtkPQScene> scene;
    scene->SetImageSize(1200, 900);
    for (int v = 0; v < 6; ++v)
    {
      scene->AddView("a view");
      scene->AddSurface(data, nullptr, false);
    }
    EXPECT_EQ(scene->GetGridColumns(), 6) << "0: one row";
    scene->SetColumns(4);
    EXPECT_EQ(scene->GetGridColumns(), 4);
    scene->SetColumns(vtkPQScene::AUTOMATIC_COLUMNS);
    EXPECT_EQ(scene->GetGridColumns(), columns);
  }
}

// A representation's props go into any renderer, show and hide together, and leave it again;
// its sizes follow the surface's mean edge and diagonal.
TEST(Representation, PropsVisibilityAndSizes)
{
  const vtkSmartPointer<vtkPolyData> roof = CoarseRoof();
  vtkNew<vtkPQRepresentation> representation;
  representation->AddSurface(roof, nullptr, true);
  EXPECT_EQ(representation->GetProps()->GetNumberOfItems(), 1);
  EXPECT_EQ(representation->GetOverlays()->GetNumberOfItems(), 0);
  EXPECT_FALSE(representation->HasScalarBar());
  representation->AddSurface(roof, names::Normals, false, 2);
  EXPECT_EQ(representation->GetProps()->GetNumberOfItems(), 2);
  EXPECT_EQ(representation->GetOverlays()->GetNumberOfItems(), 1);
  EXPECT_TRUE(representation->HasScalarBar());
  EXPECT_EQ(representation->GetFitGeometry().size(), 2u);
  vtkNew<vtkRenderer> renderer;
  representation->AddToRenderer(renderer, false);
  EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 2) << "no overlays asked for";
  representation->AddToRenderer(renderer);
  EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 3) << "each prop once";
  representation->SetVisibility(false);
  vtkPropCollection* props = renderer->GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp())
  {
    EXPECT_FALSE(prop->GetVisibility());
  }
  representation->RemoveFromRenderer(renderer);
  EXPECT_EQ(renderer->GetViewProps()->GetNumberOfItems(), 0);
  const double h = roof->GetFieldData()->GetArray(names::MeanEdgeLength)->GetComponent(0, 0);
  EXPECT_DOUBLE_EQ(
    vtkPQRepresentation::DefaultUmbilicRadius(roof), std::max(0.8 * h, 0.006 * roof->GetLength()));
  EXPECT_DOUBLE_EQ(vtkPQRepresentation::DefaultLineTubeRadius(roof),
    std::max(0.15 * h, 0.0012 * roof->GetLength()));
  EXPECT_DOUBLE_EQ(vtkPQRepresentation::DefaultGlyphSpacing(roof), 0.03 * roof->GetLength());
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

/// The coarse roof with its principal and relative curvature (R an ellipsoid 1, 1.4, 0.8).
vtkSmartPointer<vtkPolyData> RoofWithCurvature()
{
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(CoarseRoof());
  vtkNew<vtkPQRelativeSphere> sphere;
  sphere->SetRepresentationToEllipsoid();
  sphere->SetAxes(1, 1.4, 0.8);
  vtkNew<vtkPQRelativeCurvature> relative;
  relative->SetInputConnection(curvature->GetOutputPort());
  relative->SetRelativeSphere(sphere);
  relative->Update();
  return relative->GetOutput();
}

void ExpectMatches(vtkPQScene* scene, const std::string& baseline)
{
  const testing::ImageComparison result =
    testing::CompareWithBaseline(scene->GetRenderWindow(), Baseline(baseline), NewImages());
  EXPECT_TRUE(result.Passed) << result.Report << "\nnew image: " << result.NewImage
                             << " (review it, then copy it to Testing/Baselines)";
}

// Principal directions (orthogonal) coloured by family beside relative ones (conjugate: the
// crosses lean) coloured by the sign of their curvature, scaled by |k|.
TEST(Scene, DirectionGlyphsMatchTheBaseline)
{
  ASSERT_TRUE(HaveDisplay()) << "rendering needs an X display: run the tests under xvfb-run";
  const vtkSmartPointer<vtkPolyData> roof = RoofWithCurvature();
  vtkNew<vtkPQScene> scene;
  scene->SetImageSize(800, 360);
  const double spacing = 0.04 * roof->GetLength();
  scene->AddView("principal directions");
  scene->AddSurface(roof, nullptr, false);
  const int crosses = scene->AddDirectionGlyphs(roof, "Principal", spacing);
  scene->AddView("relative directions, by sign, scaled");
  scene->AddSurface(roof, nullptr, false);
  EXPECT_EQ(scene->AddDirectionGlyphs(
              roof, "Relative", spacing, vtkPQScene::GLYPHS_BY_SIGN, /*scaleByCurvature=*/true),
    crosses);
  // About area / spacing² crosses (a Poisson-disc sample packs at 0.5–0.7 of a square grid).
  EXPECT_GT(crosses, 50);
  EXPECT_LT(crosses, 2000);
  ExpectMatches(scene, "scene-direction-glyphs.png");
}

// R coloured by its radius ratio with the roof's Gauss image on it (the part of R in use).
TEST(Scene, RelativeSphereMatchesTheBaseline)
{
  ASSERT_TRUE(HaveDisplay()) << "rendering needs an X display: run the tests under xvfb-run";
  vtkNew<vtkPQRelativeSphere> sphere;
  sphere->SetRepresentationToEllipsoid();
  sphere->SetAxes(1, 1.4, 0.8);
  vtkNew<vtkPolyData> tessellation;
  ASSERT_EQ(sphere->Tessellate(tessellation, 3), 1);
  EXPECT_EQ(tessellation->GetNumberOfPolys(), 20 * 64);
  vtkNew<vtkPQScene> scene;
  scene->SetImageSize(400, 360);
  scene->AddView("R and the Gauss image of S");
  EXPECT_EQ(scene->AddRelativeSphere(tessellation, RoofWithCurvature()), 1);
  ExpectMatches(scene, "scene-relative-sphere.png");
  // Without the arrays: errors, nothing added.
  vtkNew<vtkPQMessageCollector> messages;
  scene->AddObserver(vtkCommand::ErrorEvent, messages);
  EXPECT_EQ(scene->AddRelativeSphere(CoarseRoof(), nullptr), 0);
  EXPECT_EQ(scene->AddRelativeSphere(tessellation, CoarseRoof()), 0);
  EXPECT_EQ(messages->GetNumberOfErrors(), 2);
  // Impossible parameters: an error, an empty output.
  sphere->SetAxes(1, -1, 1);
  vtkNew<vtkPQMessageCollector> sphereMessages;
  sphere->AddObserver(vtkCommand::ErrorEvent, sphereMessages);
  EXPECT_EQ(sphere->Tessellate(tessellation, 3), 0);
  EXPECT_EQ(tessellation->GetNumberOfPoints(), 0);
  EXPECT_EQ(sphereMessages->GetNumberOfErrors(), 1);
}

TEST(Scene, DirectionGlyphsNeedTheirArrays)
{
  vtkNew<vtkPQScene> scene;
  vtkNew<vtkPQMessageCollector> messages;
  scene->AddObserver(vtkCommand::ErrorEvent, messages);
  const vtkSmartPointer<vtkPolyData> roof = CoarseRoof();
  EXPECT_EQ(scene->AddDirectionGlyphs(roof, "Principal", 0.1), -1);
  ASSERT_EQ(messages->GetNumberOfErrors(), 1);
  EXPECT_NE(messages->GetError(0).find(names::PrincipalDirection1), std::string::npos)
    << messages->GetError(0);
  const vtkSmartPointer<vtkPolyData> curved = RoofWithCurvature();
  EXPECT_EQ(scene->AddDirectionGlyphs(curved, "Principal", 0.0), -1);
  EXPECT_EQ(scene->AddDirectionGlyphs(curved, "Principal", std::nan("")), -1);
  EXPECT_EQ(messages->GetNumberOfErrors(), 3);
  // Invalid vertices get no cross: all invalid, none.
  vtkNew<vtkPolyData> invalid;
  invalid->DeepCopy(curved);
  vtkDataArray* valid = invalid->GetPointData()->GetArray(names::CurvatureValid);
  ASSERT_NE(valid, nullptr);
  valid->Fill(0);
  EXPECT_EQ(scene->AddDirectionGlyphs(invalid, "Principal", 0.1), 0);
}

// Lines, umbilics and a quad-like mesh in a 2 × 2 grid (one cell empty) with one colour range,
// an annotation, a user camera and the dark background.
TEST(Scene, ComparisonGridMatchesTheBaseline)
{
  ASSERT_TRUE(HaveDisplay()) << "rendering needs an X display: run the tests under xvfb-run";
  const vtkSmartPointer<vtkPolyData> roof = RoofWithCurvature();
  vtkNew<vtkPQUmbilicDetector> umbilics;
  umbilics->SetInputData(roof);
  vtkNew<vtkPQCurvatureLineTracer> lines;
  lines->SetInputData(roof);
  lines->SetUmbilicsConnection(umbilics->GetOutputPort(0));
  lines->Update();
  ASSERT_EQ(lines->GetErrorCode(), 0u);
  vtkNew<vtkPQScene> scene;
  scene->SetImageSize(800, 600);
  scene->SetColumns(2);
  scene->SetBackgroundToDark();
  scene->SetColorRange(-0.5, 0.5);
  const double size = roof->GetLength();
  scene->AddView("relative lines and umbilics");
  scene->AddSurface(roof, nullptr, false);
  scene->AddCurvatureLines(lines->GetOutput(), 0.002 * size);
  scene->AddUmbilics(umbilics->GetOutput(0), umbilics->GetOutput(1), 0.01 * size);
  scene->SetViewAnnotation(0, "annotation line 1\nline 2");
  const int second = scene->AddView("k1R, one range for both");
  scene->AddSurface(roof, names::RelativeCurvatures, false, 0);
  const double position[3] = { 0, -3 * size, 2 * size };
  const double focal[3] = { 0, 0, 0 };
  const double up[3] = { 0, 0, 1 };
  scene->SetViewUserCamera(second, position, focal, up, 0.3 * size);
  scene->AddView("k2R");
  scene->AddSurface(roof, names::RelativeCurvatures, false, 1);
  ExpectMatches(scene, "scene-comparison-grid.png");
}

// With LineTubes off the lines stay lines, shaded as tubes by the renderer (interactive views);
// on, the default, they become tube geometry (pictures).
TEST(Scene, LinesAreTubesOrShadedLines)
{
  ASSERT_TRUE(HaveDisplay()) << "rendering needs an X display: run the tests under xvfb-run";
  const vtkSmartPointer<vtkPolyData> roof = RoofWithCurvature();
  vtkNew<vtkPQCurvatureLineTracer> lines;
  lines->SetInputData(roof);
  lines->Update();
  ASSERT_GT(lines->GetOutput()->GetNumberOfLines(), 0);
  for (const bool tubes : { true, false })
  {
    vtkNew<vtkPQScene> scene;
    scene->SetImageSize(200, 150);
    EXPECT_TRUE(scene->GetLineTubes()) << "tubes by default";
    scene->SetLineTubes(tubes);
    scene->AddView("");
    scene->AddCurvatureLines(lines->GetOutput(), 0.002 * roof->GetLength());
    {
      [[maybe_unused]] const IgnoreLeaksInScope driverLeaks; // Mesa's, see LeakCheckExemption.h
      scene->GetRenderWindow()->Render();
    }
    vtkActor* actor = scene->GetViewRenderer(0)->GetActors()->GetLastActor();
    ASSERT_NE(actor, nullptr);
    auto* drawn = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
    ASSERT_NE(drawn, nullptr);
    EXPECT_EQ(drawn->GetNumberOfLines() > 0, !tubes);
    EXPECT_EQ(drawn->GetNumberOfStrips() + drawn->GetNumberOfPolys() > 0, tubes);
    EXPECT_EQ(actor->GetProperty()->GetRenderLinesAsTubes() != 0, !tubes);
    if (!tubes)
    {
      EXPECT_EQ(actor->GetProperty()->GetLineWidth(), 3.0f);
    }
  }
}

// A quad mesh before planarization coloured by Planarity (a cell array, with its scalar bar)
// and with reflection lines: the kinked faces show two shades.
TEST(Scene, ReflectionLinesMatchTheBaseline)
{
  ASSERT_TRUE(HaveDisplay()) << "rendering needs an X display: run the tests under xvfb-run";
  vtkNew<vtkPQCurvatureTensor> curvature;
  curvature->SetInputData(CoarseRoof());
  vtkNew<vtkPQCurvatureLineTracer> lines;
  lines->SetInputConnection(curvature->GetOutputPort());
  vtkNew<vtkPQQuadExtractor> quads;
  quads->SetInputConnection(curvature->GetOutputPort());
  quads->SetLinesConnection(lines->GetOutputPort());
  quads->Update();
  ASSERT_EQ(quads->GetErrorCode(), 0u);
  ASSERT_GT(quads->GetOutput()->GetNumberOfPolys(), 20);
  vtkNew<vtkPQScene> scene;
  scene->SetImageSize(960, 360);
  scene->AddView("Planarity, edges");
  scene->AddSurface(quads->GetOutput(), names::Planarity, true);
  scene->AddView("reflection lines, 4 bars");
  scene->AddReflectionLines(quads->GetOutput(), 4, true);
  scene->AddView("12 bars, no edges");
  scene->AddReflectionLines(quads->GetOutput(), 12, false);
  ExpectMatches(scene, "scene-reflection-lines.png");
}

TEST(Scene, UserCamerasAreChecked)
{
  vtkNew<vtkPQScene> scene;
  vtkNew<vtkPQMessageCollector> messages;
  scene->AddObserver(vtkCommand::ErrorEvent, messages);
  const int view = scene->AddView("v");
  scene->SetViewCamera(view, vtkPQScene::CAMERA_USER); // none given yet
  const double p[3] = { 0, 0, 5 }, f[3] = { 0, 0, 0 }, alongUp[3] = { 0, 0, 1 };
  scene->SetViewUserCamera(view, p, f, alongUp, 1.0); // up along the viewing direction
  scene->SetViewUserCamera(view, f, f, alongUp, 1.0); // position at the focal point
  scene->SetViewUserCamera(3, p, f, alongUp, 1.0);    // no such view
  EXPECT_EQ(messages->GetNumberOfErrors(), 4);
  const double up[3] = { 0, 1, 0 };
  scene->SetViewUserCamera(view, p, f, up, 1.0);
  scene->SetViewCamera(view, vtkPQScene::CAMERA_TOP);
  scene->SetViewCamera(view, vtkPQScene::CAMERA_USER); // now it has one
  EXPECT_EQ(messages->GetNumberOfErrors(), 4);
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
