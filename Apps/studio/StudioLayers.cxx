// pqmesh-studio, the views: the layers of the 3D view (vtkPQRepresentation each), R's view, the
// point markers, and the pictures written from them.
#include "StudioWindow.h"

#include "StudioSupport.h"

#include "vtkPQArrayNames.h"

#include "OptionPanel.h"
#include "RunConfig.h"
#include "SphereEditor.h"

#include "Support/AtomicFile.h"
#include "Support/Error.h"

#include "Relative/RelativeSphere.h"
#include "vtkPQMessageCollector.h"
#include "vtkPQRelativeSphere.h"
#include "vtkPQRepresentation.h"
#include "vtkPQScene.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QEventLoop>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QScrollArea>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <QtConcurrent/QtConcurrent>

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkFieldData.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGlyph3D.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProp3D.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace pqmesh
{
namespace studio
{

using cli::Pipeline;

bool StudioWindow::RebuildPointMarkers()
{
  // Made again only for other points or another surface (not at every drag of R).
  vtkPolyData* surface = Outcome.Outputs[Pipeline::kSurface];
  nlohmann::json items = nlohmann::json::array();
  for (const char* key : kPointKeys)
  {
    items.push_back(Points(key));
  }
  if (surface == MarkersBuiltFor.first && items == MarkersBuiltFor.second)
  {
    return false;
  }
  MarkersBuiltFor = { surface, items };
  for (vtkProp* prop : PointMarkers)
  {
    ViewRenderer->RemoveViewProp(prop);
  }
  PointMarkers.clear();
  if (!surface)
  {
    return true;
  }
  // Seeds green, umbilics added by hand magenta, prescribed umbilics gold: a little larger
  // than the umbilics' markers, so that they show around a detected one.
  const double colours[3][3] = { { 0.1, 0.7, 0.2 }, { 0.85, 0.1, 0.75 }, { 0.95, 0.7, 0.05 } };
  const double radius = 1.3 * vtkPQRepresentation::DefaultUmbilicRadius(surface);
  for (int k = 0; k < 3; ++k)
  {
    vtkSmartPointer<vtkPolyData> points;
    try
    {
      const std::vector<std::string> items = Points(kPointKeys[k]);
      points = items.empty() ? nullptr : cli::ReadPointList(items, kPointKeys[k], k == 0, Global);
    }
    catch (const cli::CommandError&)
    {
      continue; // shown when the update reads them
    }
    if (!points || points->GetNumberOfPoints() == 0)
    {
      continue;
    }
    auto ball = vtkSmartPointer<vtkSphereSource>::New();
    ball->SetRadius(radius);
    ball->SetThetaResolution(16);
    ball->SetPhiResolution(12);
    auto glyphs = vtkSmartPointer<vtkGlyph3D>::New();
    glyphs->SetInputData(points);
    glyphs->SetSourceConnection(ball->GetOutputPort());
    glyphs->SetScaleModeToDataScalingOff();
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(glyphs->GetOutputPort());
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colours[k][0], colours[k][1], colours[k][2]);
    actor->PickableOff();
    ViewRenderer->AddViewProp(actor);
    PointMarkers.emplace_back(actor);
  }
  return true;
}

void StudioWindow::ShowOutcome()
{
  const double start = Now();
  RebuildPointMarkers(); // their size follows the surface's
  RebuildLayers();       // and renders
  RebuildSphereView();
  DisplaySeconds = Now() - start;
  UpdateStatus();
}

void StudioWindow::RebuildLayers()
{
  vtkPolyData* surface = Outcome.Outputs[Pipeline::kSurface];
  const auto shows = [this](Pipeline::Stage stage)
  {
    const Layer& layer = Layers[static_cast<std::size_t>(stage)];
    return layer.Visible && Outcome.Outputs[static_cast<std::size_t>(stage)];
  };
  // The surface-like layers lie on one another and would z-fight: the PQ mesh hides the quad
  // mesh, a mesh hides the curvature colours, and those hide the plain surface.
  const bool pq = shows(Pipeline::kPQ);
  const bool quads = shows(Pipeline::kQuads) && !pq;
  const bool coloured = shows(Pipeline::kCurvature) && !pq && !quads;
  for (Layer& layer : Layers)
  {
    vtkPolyData* data = Outcome.Outputs[static_cast<std::size_t>(layer.Stage)];
    const bool covered = (layer.Stage == Pipeline::kSurface && (coloured || quads || pq)) ||
                         (layer.Stage == Pipeline::kCurvature && (quads || pq)) ||
                         (layer.Stage == Pipeline::kQuads && pq);
    const bool shown = data && surface && layer.Visible && !covered;
    // A layer is drawn again only for new data (an update copies only what changed: dragging R
    // remakes the glyphs and umbilics, not the surface).
    if (shown && layer.BuiltFrom != data)
    {
      if (layer.Representation)
      {
        layer.Representation->RemoveFromRenderer(ViewRenderer);
      }
      auto representation = vtkSmartPointer<vtkPQRepresentation>::New();
      switch (layer.Stage)
      {
        case Pipeline::kSurface:
          representation->AddSurface(data, nullptr, false);
          break;
        case Pipeline::kCurvature:
          representation->SetColorRangeQuantile(0.01);
          representation->AddSurface(data, names::PrincipalCurvatures, false, 0);
          break;
        case Pipeline::kRelative:
          representation->AddDirectionGlyphs(
            data, "Relative", vtkPQRepresentation::DefaultGlyphSpacing(data));
          break;
        case Pipeline::kUmbilics:
          representation->AddUmbilics(
            data, Outcome.UmbilicRegions, vtkPQRepresentation::DefaultUmbilicRadius(surface));
          break;
        case Pipeline::kLines:
          representation->LineTubesOff(); // 3 to 4 times faster: the camera turns at once
          representation->AddCurvatureLines(
            data, vtkPQRepresentation::DefaultLineTubeRadius(surface));
          break;
        default:
          representation->SetColorRangeQuantile(0.01); // a few skew n-gons take the range
          representation->AddSurface(data, names::Planarity, true);
      }
      representation->AddToRenderer(ViewRenderer);
      layer.Representation = representation;
      layer.BuiltFrom = data;
    }
    if (layer.Representation)
    {
      layer.Representation->SetVisibility(shown && layer.BuiltFrom == data);
    }
  }
  // A new input is fitted once its surface is here (not the surface of an update that was
  // running when the file was opened).
  const std::string input = OutcomeSession.value("input", std::string());
  if (surface && (!CameraFitted || CameraFittedFor != input))
  {
    // As the pictures are, clear of the legend the coloured layers show.
    vtkPQScene::FitCamera(ViewRenderer, surface, vtkPQScene::CAMERA_ISOMETRIC, true);
    CameraFitted = true;
    CameraFittedFor = input;
  }
  ViewRenderer->ResetCameraClippingRange();
  ViewWindow->Render(); // paints the widget too
}

void StudioWindow::RebuildSphereView()
{
  vtkPolyData* surface = Outcome.Outputs[Pipeline::kRelative];
  if (surface == SphereBuiltFrom)
  {
    return; // the same R and Gauss image
  }
  SphereBuiltFrom = surface;
  SphereRenderer->RemoveAllViewProps();
  if (Outcome.SphereShape && surface)
  {
    auto representation = vtkSmartPointer<vtkPQRepresentation>::New();
    if (representation->AddRelativeSphere(Outcome.SphereShape, surface))
    {
      representation->AddToRenderer(SphereRenderer);
    }
    vtkPQScene::FitCamera(SphereRenderer, Outcome.SphereShape, vtkPQScene::CAMERA_ISOMETRIC, true);
  }
  SphereWindow->Render();
}

void StudioWindow::WriteViewPng(const std::string& path, int which)
{
  // QOpenGLWidget::grabFramebuffer renders the view; QWidget::grab composes the window with
  // its GL views.
  const QImage image = which == 0   ? View->grabFramebuffer()
                       : which == 1 ? SphereView->grabFramebuffer()
                                    : grab().toImage();
  if (image.isNull())
  {
    throw cli::CommandError(cli::kFailure, path + ": cannot capture the view");
  }
  try
  {
    AtomicFile file(path);
    if (!image.save(QString::fromStdString(file.TemporaryPath()), "PNG"))
    {
      throw cli::CommandError(cli::kFailure, path + ": cannot write the image");
    }
    file.Commit();
  }
  catch (const FileError& error)
  {
    throw cli::CommandError(cli::kFailure, error.what());
  }
}

void StudioWindow::AddComparisonView(vtkPQScene* scene, const std::string& title) const
{
  // The 3D view's camera; the scene's perspective views have a 30° view angle, so the
  // position moves to keep what the view shows (its zoom narrows the angle).
  vtkCamera* camera = ViewRenderer->GetActiveCamera();
  Eigen::Vector3d position, focal;
  camera->GetPosition(position.data());
  camera->GetFocalPoint(focal.data());
  const double degrees = std::acos(-1.0) / 180;
  position = focal + (position - focal) * std::tan(0.5 * camera->GetViewAngle() * degrees) /
                       std::tan(15 * degrees);
  const int index = scene->AddView(title.c_str());
  scene->SetViewUserCamera(index, position.data(), focal.data(), camera->GetViewUp(),
    camera->GetParallelProjection() ? camera->GetParallelScale() : 0);
}

void StudioWindow::WriteComparisonPng(const std::string& path)
{
  vtkPolyData* surface = Outcome.Outputs[Pipeline::kRelative];
  vtkPolyData* lines = Outcome.Outputs[Pipeline::kLines];
  if (!surface || !lines)
  {
    throw cli::CommandError(cli::kUsage, path + ": no lines to compare yet (apply first)");
  }
  auto scene = vtkSmartPointer<vtkPQScene>::New();
  scene->SetImageSize(1800, 640);
  AddComparisonView(scene, "curvature lines, R " + Outcome.SphereDescription);
  scene->AddSurface(surface, nullptr, false);
  scene->AddCurvatureLines(lines, vtkPQRepresentation::DefaultLineTubeRadius(surface));
  if (vtkPolyData* umbilics = Outcome.LineUmbilics)
  {
    scene->AddUmbilics(umbilics, nullptr, vtkPQRepresentation::DefaultUmbilicRadius(surface));
  }
  scene->SetColorRangeQuantile(0.01);
  if (vtkPolyData* quads = Outcome.Outputs[Pipeline::kQuads])
  {
    AddComparisonView(
      scene, "quad mesh, planarity max " + Scientific(cli::FieldValue(quads, names::MaxPlanarity)));
    scene->AddSurface(quads, names::Planarity, true);
  }
  if (vtkPolyData* pq = Outcome.Outputs[Pipeline::kPQ])
  {
    AddComparisonView(
      scene, "PQ mesh, planarity max " + Scientific(cli::FieldValue(pq, names::MaxPlanarity)));
    scene->AddSurface(pq, names::Planarity, true);
  }
  WriteScene(scene, path);
}

void StudioWindow::WriteClassicalComparisonPng(const std::string& path)
{
  vtkPolyData* surface = Outcome.Outputs[Pipeline::kRelative];
  vtkPolyData* lines = Outcome.Outputs[Pipeline::kLines];
  if (!surface || !lines)
  {
    throw cli::CommandError(cli::kUsage, path + ": no lines to compare yet (apply first)");
  }
  // The options of the result shown but R: the unit sphere (a prescribed R and R's rotation
  // go with it).
  nlohmann::json session = OutcomeSession;
  for (const char* key : { "sphere", "sphere-rotate", "sphere-lmax", "prescribe" })
  {
    session.erase(key);
  }
  cli::RunOptions options;
  CLI::App parser;
  cli::RegisterRunOptions(&parser, options);
  cli::ApplyRunConfig(&parser, session, "the latest update's options");
  if (!Classical)
  {
    Classical = std::make_unique<Pipeline>();
    auto abort = vtkSmartPointer<vtkCallbackCommand>::New();
    abort->SetClientData(&ClassicalCancel);
    abort->SetCallback(
      [](vtkObject* caller, unsigned long, void* clientData, void*)
      {
        if (*static_cast<std::atomic<bool>*>(clientData))
        {
          static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
        }
      });
    for (int s = 0; s <= Pipeline::kLines; ++s)
    {
      Classical->Filter(static_cast<Pipeline::Stage>(s))
        ->AddObserver(vtkCommand::ProgressEvent, abort);
    }
  }
  // Traced off the GUI thread: the window stays drawn, and the dialog's Cancel stops it.
  ClassicalCancel = false;
  QProgressDialog dialog("Tracing the classical curvature lines...", "Cancel", 0, 0, this);
  dialog.setWindowModality(Qt::WindowModal);
  dialog.setMinimumDuration(300);
  connect(&dialog, &QProgressDialog::canceled, this, [this] { ClassicalCancel = true; });
  QFutureWatcher<std::pair<int, std::string>> watcher;
  QEventLoop wait;
  connect(
    &watcher, &QFutureWatcher<std::pair<int, std::string>>::finished, &wait, &QEventLoop::quit);
  Pipeline* engine = Classical.get();
  const cli::GlobalOptions global = Global;
  watcher.setFuture(QtConcurrent::run(
    [engine, options, global]() -> std::pair<int, std::string>
    {
      try
      {
        engine->Configure(options, global);
        engine->Update(Pipeline::kLines, global);
        return { cli::kSuccess, "" };
      }
      catch (const cli::CommandError& error)
      {
        return { error.Code, error.what() };
      }
      catch (const std::exception& error)
      {
        return { cli::kFailure, std::string("internal error: ") + error.what() };
      }
    }));
  wait.exec();
  dialog.reset();
  for (int s = 0; s <= Pipeline::kLines; ++s)
  {
    Classical->Filter(static_cast<Pipeline::Stage>(s))->SetAbortExecute(0);
  }
  const auto [code, message] = watcher.result();
  if (ClassicalCancel)
  {
    throw cli::CommandError(cli::kFailure, path + ": cancelled; nothing was written");
  }
  if (code != cli::kSuccess)
  {
    throw cli::CommandError(code, path + ": the classical lines: " + message);
  }
  vtkPolyData* classical = Classical->Lines();
  auto scene = vtkSmartPointer<vtkPQScene>::New();
  scene->SetImageSize(1400, 640);
  AddComparisonView(scene, "classical principal curvature lines: " +
                             std::to_string(classical->GetNumberOfLines()) + " lines");
  scene->AddSurface(Classical->Surface(), nullptr, false);
  scene->AddCurvatureLines(classical, vtkPQRepresentation::DefaultLineTubeRadius(surface));
  scene->AddUmbilics(
    Classical->LineUmbilics(), nullptr, vtkPQRepresentation::DefaultUmbilicRadius(surface));
  AddComparisonView(scene, "relative lines, R " + Outcome.SphereDescription + ": " +
                             std::to_string(lines->GetNumberOfLines()) + " lines");
  scene->AddSurface(surface, nullptr, false);
  scene->AddCurvatureLines(lines, vtkPQRepresentation::DefaultLineTubeRadius(surface));
  if (vtkPolyData* umbilics = Outcome.LineUmbilics)
  {
    scene->AddUmbilics(umbilics, nullptr, vtkPQRepresentation::DefaultUmbilicRadius(surface));
  }
  WriteScene(scene, path);
}

} // namespace studio
} // namespace pqmesh
