// pqmesh-studio: what the window's parts share (StudioSupport.h).
#include "StudioSupport.h"

#include "StudioWindow.h"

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

using cli::Pipeline;

/// The options of `parser` in the group `group` (run's stage groups, Pipeline.h), or for an
/// empty `group` those in none of them (but those that only concern `pqmesh run`'s files).
std::vector<CLI::Option*> OptionsOf(CLI::App& parser, const std::string& group)
{
  const std::vector<std::string> stages = { cli::kCurvatureGroup, cli::kRelativeGroup,
    cli::kUmbilicGroup, cli::kLineGroup, cli::kQuadGroup, cli::kPlanarizeGroup };
  std::vector<CLI::Option*> options;
  for (CLI::Option* option : parser.get_options())
  {
    const std::string key = cli::RunConfigKey(option);
    const bool staged =
      std::find(stages.begin(), stages.end(), option->get_group()) != stages.end();
    // POINTS options (repeatable) are the Points panel's: clicks on the surface.
    if (cli::IsPointsOption(option))
    {
      continue;
    }
    if (group.empty() ? !staged && key != "help" && key != "output" && key != "config" &&
                          key != "image-size" && key != "dark"
                      : option->get_group() == group)
    {
      options.push_back(option);
    }
  }
  return options;
}

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Runs in a worker thread: the only place the pipeline's filters execute.
PipelineOutcome UpdatePipeline(Pipeline& engine, const cli::RunOptions& options,
  Pipeline::Stage last, cli::GlobalOptions global, const std::atomic<bool>& cancel,
  OutputCache& cache)
{
  const double start = Now();
  PipelineOutcome outcome;
  try
  {
    engine.Configure(options, global);
    engine.Update(last, global);
    outcome.Succeeded = true;
  }
  catch (const cli::CommandError& error)
  {
    outcome.Code = error.Code;
    outcome.Error = error.what();
  }
  catch (const std::exception& error)
  {
    outcome.Code = cli::kFailure;
    outcome.Error = std::string("internal error: ") + error.what();
  }
  outcome.Cancelled = !outcome.Succeeded && cancel;
  for (int s = 0; s < Pipeline::kNumberOfStages; ++s)
  {
    engine.Filter(static_cast<Pipeline::Stage>(s))->SetAbortExecute(0);
    outcome.Seconds[static_cast<std::size_t>(s)] = engine.Seconds(static_cast<Pipeline::Stage>(s));
  }
  outcome.LastStage = engine.LastCompleted();
  outcome.Prescription = engine.PrescriptionSummary();
  // Copies of what changed only: the views rebuild the layers whose data is new.
  auto copy = [](vtkPolyData* data, OutputCache::Entry& entry)
  {
    if (!entry.Copy || entry.Time != data->GetMTime())
    {
      entry.Copy = vtkSmartPointer<vtkPolyData>::New();
      entry.Copy->DeepCopy(data);
      entry.Time = data->GetMTime();
    }
    return entry.Copy;
  };
  for (int s = 0; s <= outcome.LastStage; ++s)
  {
    auto* data = vtkPolyData::SafeDownCast(
      engine.Filter(static_cast<Pipeline::Stage>(s))->GetOutputDataObject(0));
    const std::size_t k = static_cast<std::size_t>(s);
    OutputCache::Entry& entry = cache.Stages[k];
    // A stage whose output did not change was not computed again: its last time stands.
    outcome.Recomputed[k] = !entry.Copy || entry.Time != data->GetMTime();
    outcome.Outputs[k] = copy(data, entry);
    if (outcome.Recomputed[k])
    {
      entry.Seconds = outcome.Seconds[k];
    }
    outcome.ComputeSeconds[k] = entry.Seconds;
  }
  if (outcome.LastStage >= Pipeline::kRelative)
  {
    if (!cache.SphereShape || cache.Sphere.Get() != engine.Sphere())
    {
      auto shape = vtkSmartPointer<vtkPolyData>::New();
      cache.SphereShape = engine.Sphere()->Tessellate(shape, 4) ? shape : nullptr;
      cache.Sphere = engine.Sphere();
    }
    outcome.SphereShape = cache.SphereShape;
    outcome.SphereDescription = engine.Sphere()->Describe();
  }
  if (outcome.LastStage >= Pipeline::kUmbilics)
  {
    outcome.UmbilicRegions = copy(engine.UmbilicRegions(), cache.Regions);
  }
  if (outcome.LastStage >= Pipeline::kLines)
  {
    outcome.LineUmbilics = copy(engine.LineUmbilics(), cache.LineUmbilics);
  }
  outcome.WorkerSeconds = Now() - start;
  return outcome;
}

/// A VTK view widget with a window and a white renderer of its own.
QVTKOpenGLNativeWidget* NewView(QWidget* parent,
  vtkSmartPointer<vtkGenericOpenGLRenderWindow>& window, vtkSmartPointer<vtkRenderer>& renderer)
{
  window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1.0, 1.0, 1.0);
  window->AddRenderer(renderer);
  auto* widget = new QVTKOpenGLNativeWidget(parent);
  widget->setRenderWindow(window);
  return widget;
}

/// R's rotation as the --sphere-rotate text "RX,RY,RZ" gives it (identity when empty).
Eigen::Matrix3d RotationOf(const std::string& text)
{
  double angles[3] = { 0, 0, 0 };
  std::stringstream in(text);
  std::string item;
  for (int i = 0; i < 3 && std::getline(in, item, ','); ++i)
  {
    try
    {
      angles[i] = std::stod(item);
    }
    catch (const std::exception&)
    {
      angles[i] = 0; // the panel's value is checked when it is applied
    }
  }
  return RotationFromDegrees(angles[0], angles[1], angles[2]);
}

std::string Fixed(double value, int digits)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

std::string Scientific(double value)
{
  std::ostringstream out;
  out << std::scientific << std::setprecision(1) << value;
  return out.str();
}

void WriteScene(vtkPQScene* scene, const std::string& path)
{
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  scene->AddObserver(vtkCommand::ErrorEvent, messages);
  if (!scene->WritePNG(path.c_str()))
  {
    throw cli::CommandError(cli::kFailure, messages->GetErrorText());
  }
}

} // namespace studio
} // namespace pqmesh
