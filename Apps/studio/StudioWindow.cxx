#include "StudioWindow.h"

#include "OptionPanel.h"
#include "RunConfig.h"
#include "SphereEditor.h"

#include "AtomicFile.h"
#include "Error.h"

#include "RelativeSphere.h"
#include "vtkPQMessageCollector.h"
#include "vtkPQRelativeSphere.h"
#include "vtkPQScene.h"

#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <QtConcurrent/QtConcurrent>

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkFieldData.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPolyData.h>
#include <vtkProp3D.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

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

namespace
{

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
    outcome.Outputs[static_cast<std::size_t>(s)] =
      copy(data, cache.Stages[static_cast<std::size_t>(s)]);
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

} // namespace

StudioWindow::StudioWindow()
  : Engine(std::make_unique<Pipeline>())
{
  setWindowTitle("pqmesh-studio");
  cli::RegisterRunOptions(&Parser, ParserOptions);
  Global.Quiet = true;
  Layers = {
    { "surface", "Surface", Pipeline::kSurface, true, nullptr, {}, {} },
    { "curvature", "Curvature k1", Pipeline::kCurvature, false, nullptr, {}, {} },
    { "relative", "Relative sphere R (directions)", Pipeline::kRelative, false, nullptr, {}, {} },
    { "umbilics", "Umbilics", Pipeline::kUmbilics, true, nullptr, {}, {} },
    { "lines", "Curvature lines", Pipeline::kLines, true, nullptr, {}, {} },
    { "quads", "Quad mesh", Pipeline::kQuads, false, nullptr, {}, {} },
    { "pq", "PQ mesh", Pipeline::kPQ, false, nullptr, {}, {} },
  };

  // The 3D view and R's view.
  View = NewView(this, ViewWindow, ViewRenderer);
  View->setMinimumSize(480, 360);
  setCentralWidget(View);
  SphereView = NewView(this, SphereWindow, SphereRenderer);
  SphereView->setMinimumSize(240, 240);
  auto* sphereDock = new QDockWidget("R and the Gauss image of S", this);
  sphereDock->setObjectName("sphere");
  sphereDock->setWidget(SphereView);
  addDockWidget(Qt::RightDockWidgetArea, sphereDock);
  resizeDocks({ sphereDock }, { 360 }, Qt::Horizontal);
  // The left button turns R (not the camera: the observers take the events first).
  auto turn = vtkSmartPointer<vtkCallbackCommand>::New();
  turn->SetClientData(this);
  turn->SetCallback(
    [](vtkObject* caller, unsigned long event, void* clientData, void*)
    {
      auto* window = static_cast<StudioWindow*>(clientData);
      auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
      const int* position = interactor->GetEventPosition();
      const int* last = interactor->GetLastEventPosition();
      if (event == vtkCommand::LeftButtonPressEvent)
      {
        window->BeginRotateR();
      }
      else if (event == vtkCommand::MouseMoveEvent && window->Dragging)
      {
        window->RotateRBy(position[0] - last[0], position[1] - last[1]);
      }
      else if (event == vtkCommand::LeftButtonReleaseEvent && window->Dragging)
      {
        window->EndRotateR();
      }
      else
      {
        return;
      }
      window->SphereTurn->SetAbortFlag(1);
    });
  SphereTurn = turn;
  for (unsigned long event : { vtkCommand::LeftButtonPressEvent, vtkCommand::MouseMoveEvent,
         vtkCommand::LeftButtonReleaseEvent })
  {
    SphereView->interactor()->AddObserver(event, turn, 1.0);
  }

  BuildPanels();
  BuildMenus();

  // The status line: figures, progress, Cancel.
  Status = new QLabel("no result yet", this);
  Status->setTextInteractionFlags(Qt::TextSelectableByMouse);
  Progress = new QProgressBar(this);
  Progress->setRange(0, 1000);
  Progress->setMaximumWidth(200);
  CancelButton = new QPushButton("Cancel", this);
  CancelButton->setEnabled(false);
  connect(CancelButton, &QPushButton::clicked, this, &StudioWindow::Cancel);
  statusBar()->addWidget(Status, 1);
  statusBar()->addPermanentWidget(Progress);
  statusBar()->addPermanentWidget(CancelButton);

  // Progress reports come from the worker thread: queued to this one (Qt drops them if the
  // window is gone; the destructor waits for the worker anyway).
  auto progress = vtkSmartPointer<vtkCallbackCommand>::New();
  progress->SetClientData(this);
  progress->SetCallback(
    [](vtkObject* caller, unsigned long, void* clientData, void* callData)
    {
      auto* window = static_cast<StudioWindow*>(clientData);
      auto* filter = static_cast<vtkAlgorithm*>(caller);
      if (window->CancelRequested)
      {
        filter->SetAbortExecute(1); // the core stops at its next report
      }
      int stage = 0;
      while (stage < Pipeline::kNumberOfStages &&
             window->Engine->Filter(static_cast<Pipeline::Stage>(stage)) != filter)
      {
        ++stage;
      }
      const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
      QMetaObject::invokeMethod(
        window, [window, stage, fraction] { window->ReportProgress(stage, fraction); },
        Qt::QueuedConnection);
    });
  for (int s = 0; s < Pipeline::kNumberOfStages; ++s)
  {
    Engine->Filter(static_cast<Pipeline::Stage>(s))
      ->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  connect(&Watcher, &QFutureWatcher<PipelineOutcome>::finished, this, &StudioWindow::Finished);
  AutoApplyTimer = new QTimer(this);
  AutoApplyTimer->setSingleShot(true);
  AutoApplyTimer->setInterval(300); // typing settles before the pipeline runs
  connect(AutoApplyTimer, &QTimer::timeout, this, &StudioWindow::Apply);
}

StudioWindow::~StudioWindow()
{
  Cancel();
  Watcher.waitForFinished(); // the worker uses the pipeline
}

void StudioWindow::BuildPanels()
{
  Browser = new QTreeWidget(this);
  Browser->setHeaderHidden(true);
  Browser->setRootIsDecorated(false);
  PanelStack = new QStackedWidget(this);
  const std::vector<std::string> groups = { "", cli::kCurvatureGroup, cli::kRelativeGroup,
    cli::kUmbilicGroup, cli::kLineGroup, cli::kQuadGroup, cli::kPlanarizeGroup };
  for (std::size_t i = 0; i < Layers.size(); ++i)
  {
    Layer& layer = Layers[i];
    layer.Item = new QTreeWidgetItem(Browser, { QString::fromStdString(layer.Title) });
    layer.Item->setFlags(layer.Item->flags() | Qt::ItemIsUserCheckable);
    layer.Item->setCheckState(0, layer.Visible ? Qt::Checked : Qt::Unchecked);
    layer.Item->setData(0, Qt::UserRole, static_cast<int>(i));
    auto* panel = new OptionPanel(OptionsOf(Parser, groups[i]), this);
    connect(panel, &OptionPanel::Changed, this,
      [this]
      {
        if (AutoApply->isChecked())
        {
          AutoApplyTimer->start();
        }
      });
    Panels.push_back(panel);
    QWidget* page = panel;
    if (groups[i] == cli::kRelativeGroup)
    {
      // R as a form above its options; the form writes --sphere's SPEC, a SPEC typed by hand
      // shows in the form.
      page = new QWidget(this);
      auto* stack = new QVBoxLayout(page);
      RelativeSphereEditor = new SphereEditor(page);
      stack->addWidget(RelativeSphereEditor);
      stack->addWidget(panel);
      stack->addStretch(1);
      QLineEdit* spec = panel->LineEdit("sphere");
      connect(RelativeSphereEditor, &SphereEditor::Changed, this,
        [this, spec, panel]
        {
          spec->setText(QString::fromStdString(RelativeSphereEditor->Spec()));
          emit panel->Changed();
        });
      connect(spec, &QLineEdit::editingFinished, this,
        [this, spec] { RelativeSphereEditor->SetSpec(spec->text().trimmed().toStdString()); });
    }
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(page);
    scroll->setWidgetResizable(true);
    PanelStack->addWidget(scroll);
  }
  connect(Browser, &QTreeWidget::currentItemChanged, this,
    [this](QTreeWidgetItem* item, QTreeWidgetItem*)
    {
      if (item)
      {
        PanelStack->setCurrentIndex(item->data(0, Qt::UserRole).toInt());
      }
    });
  connect(Browser, &QTreeWidget::itemChanged, this,
    [this](QTreeWidgetItem* item, int)
    {
      Layer& layer = Layers[static_cast<std::size_t>(item->data(0, Qt::UserRole).toInt())];
      const bool visible = item->checkState(0) == Qt::Checked;
      if (visible == layer.Visible)
      {
        return;
      }
      layer.Visible = visible;
      // A layer of a stage not computed yet needs an update; the others only a render.
      if (Outcome.LastStage < layer.Stage && visible)
      {
        Apply();
      }
      else
      {
        RebuildLayers();
      }
    });
  Browser->setCurrentItem(Layers.front().Item);
  if (QLineEdit* input = Panels.front()->LineEdit("input"))
  {
    input->setPlaceholderText("empty: the embedded default surface (File > Open mesh)");
  }

  auto* pipelineDock = new QDockWidget("Pipeline", this);
  pipelineDock->setObjectName("pipeline");
  pipelineDock->setWidget(Browser);
  addDockWidget(Qt::LeftDockWidgetArea, pipelineDock);

  auto* properties = new QWidget(this);
  auto* layout = new QVBoxLayout(properties);
  layout->addWidget(PanelStack, 1);
  auto* buttons = new QHBoxLayout();
  AutoApply = new QCheckBox("Auto apply", properties);
  ApplyButton = new QPushButton("Apply", properties);
  connect(ApplyButton, &QPushButton::clicked, this, &StudioWindow::Apply);
  buttons->addWidget(AutoApply);
  buttons->addStretch(1);
  buttons->addWidget(ApplyButton);
  layout->addLayout(buttons);
  auto* propertiesDock = new QDockWidget("Properties", this);
  propertiesDock->setObjectName("properties");
  propertiesDock->setWidget(properties);
  addDockWidget(Qt::LeftDockWidgetArea, propertiesDock);
}

void StudioWindow::BuildMenus()
{
  QMenu* file = menuBar()->addMenu("&File");
  auto guarded = [this](const std::function<void()>& action)
  {
    try
    {
      action();
    }
    catch (const cli::CommandError& error)
    {
      QMessageBox::warning(this, "pqmesh-studio", QString::fromStdString(error.what()));
    }
  };
  file->addAction("&Open mesh...", this,
    [this]
    {
      const QString path = QFileDialog::getOpenFileName(this, "Open a surface", QString(),
        "Meshes (*.vtp *.vtk *.obj *.ply *.stl *.off);;All files (*)");
      if (!path.isEmpty())
      {
        SetSession({ { "input", path.toStdString() } }, "open", false);
        CameraFitted = false;
        Apply();
      }
    });
  file->addAction("Open &session...", this,
    [this, guarded]
    {
      const QString path = QFileDialog::getOpenFileName(
        this, "Open a session", QString(), "Sessions (*.json);;All files (*)");
      if (!path.isEmpty())
      {
        guarded(
          [this, path]
          {
            LoadSession(path.toStdString());
            CameraFitted = false;
            Apply();
          });
      }
    });
  file->addAction("Save s&ession...", this,
    [this, guarded]
    {
      const QString path =
        QFileDialog::getSaveFileName(this, "Save the session", "session.json", "Sessions (*.json)");
      if (!path.isEmpty())
      {
        guarded([this, path] { SaveSession(path.toStdString()); });
      }
    });
  file->addAction("&Export view as PNG...", this,
    [this, guarded]
    {
      const QString path =
        QFileDialog::getSaveFileName(this, "Export the 3D view", "view.png", "PNG (*.png)");
      if (!path.isEmpty())
      {
        guarded([this, path] { WriteViewPng(path.toStdString(), 0); });
      }
    });
  file->addAction("Export &comparison as PNG...", this,
    [this, guarded]
    {
      const QString path = QFileDialog::getSaveFileName(
        this, "Export lines, quad mesh and PQ mesh side by side", "comparison.png", "PNG (*.png)");
      if (!path.isEmpty())
      {
        guarded([this, path] { WriteComparisonPng(path.toStdString()); });
      }
    });
  file->addAction("Save &outputs...", this,
    [this, guarded]
    {
      const QString folder = QFileDialog::getExistingDirectory(this, "Save every result into");
      if (folder.isEmpty())
      {
        return;
      }
      guarded(
        [this, folder]
        {
          const std::vector<std::string> inputs = { Session().value("input", "") };
          const std::string base = folder.toStdString() + "/";
          const std::pair<int, const char*> files[] = { { Pipeline::kRelative, "surface.vtp" },
            { Pipeline::kUmbilics, "umbilics.vtp" }, { Pipeline::kLines, "lines.vtp" },
            { Pipeline::kQuads, "quads.vtp" }, { Pipeline::kPQ, "pq.vtp" } };
          for (const auto& [stage, name] : files)
          {
            if (vtkPolyData* data = Outcome.Outputs[static_cast<std::size_t>(stage)])
            {
              cli::WriteMesh(data, base + name, inputs);
            }
          }
        });
    });
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close);
}

nlohmann::json StudioWindow::Session() const
{
  nlohmann::json session = HiddenSession;
  for (const OptionPanel* panel : Panels)
  {
    session.update(panel->Values());
  }
  return session;
}

void StudioWindow::SetSession(
  const nlohmann::json& session, const std::string& source, bool replace)
{
  // Checked as pqmesh run would, on a parser of its own: unknown keys and bad values.
  cli::RunOptions options;
  CLI::App parser;
  cli::RegisterRunOptions(&parser, options);
  cli::ApplyRunConfig(&parser, session, source);
  // Keys as the panels name them ("lmax" is "sphere-lmax"); those no panel shows are kept.
  nlohmann::json named = nlohmann::json::object();
  for (const auto& [key, value] : session.items())
  {
    named[cli::RunConfigKey(cli::RunConfigOption(&parser, key))] = value;
  }
  if (replace)
  {
    HiddenSession = nlohmann::json::object();
  }
  for (const auto& [key, value] : named.items())
  {
    const bool shown = std::any_of(
      Panels.begin(), Panels.end(), [&key](const OptionPanel* panel) { return panel->Has(key); });
    if (!shown)
    {
      HiddenSession[key] = value;
    }
  }
  for (OptionPanel* panel : Panels)
  {
    panel->SetValues(named, replace);
  }
  if (QLineEdit* spec = Panels[Pipeline::kRelative]->LineEdit("sphere"))
  {
    RelativeSphereEditor->SetSpec(spec->text().trimmed().toStdString());
  }
}

void StudioWindow::SaveSession(const std::string& path) const
{
  try
  {
    WriteFileAtomically(path, Session().dump(2) + "\n");
  }
  catch (const FileError& error)
  {
    throw cli::CommandError(cli::kFailure, error.what());
  }
}

void StudioWindow::LoadSession(const std::string& path)
{
  SetSession(cli::ReadRunConfig(path), path, true);
}

bool StudioWindow::Busy() const
{
  return Running;
}

Pipeline::Stage StudioWindow::NeededStage() const
{
  int last = Pipeline::kRelative; // R's view shows the Gauss image
  for (const Layer& layer : Layers)
  {
    last = layer.Visible ? std::max(last, layer.Stage) : last;
  }
  return static_cast<Pipeline::Stage>(last);
}

void StudioWindow::Apply()
{
  if (Busy())
  {
    Pending = true;
    return;
  }
  Start(NeededStage());
}

void StudioWindow::Start(Pipeline::Stage last)
{
  cli::RunOptions options;
  CLI::App parser;
  cli::RegisterRunOptions(&parser, options);
  try
  {
    cli::ApplyRunConfig(&parser, Session(), "the properties");
  }
  catch (const cli::CommandError& error)
  {
    // The views keep the last result; the status says why nothing ran.
    Status->setText(QString::fromStdString(error.what()));
    emit UpdateFinished();
    if (ScriptWaiting)
    {
      ScriptWaiting = false;
      ScriptFailed(error.Code, ScriptWhere + ": " + error.what());
    }
    return;
  }
  Progress->setValue(0);
  CancelButton->setEnabled(true);
  ApplyButton->setEnabled(false);
  Status->setText("updating...");
  Pipeline* engine = Engine.get();
  const cli::GlobalOptions global = Global;
  Running = true;
  CancelRequested = false;
  StartedAt = Now();
  LastUpdateStage = last;
  const std::atomic<bool>* cancel = &CancelRequested;
  OutputCache* cache = &Copies; // the worker's until Finished()
  Watcher.setFuture(QtConcurrent::run([engine, options, last, global, cancel, cache]
    { return UpdatePipeline(*engine, options, last, global, *cancel, *cache); }));
}

void StudioWindow::Cancel()
{
  if (!Busy())
  {
    return;
  }
  Pending = false;
  CancelRequested = true;
}

void StudioWindow::ReportProgress(int stage, double fraction)
{
  const int last = std::max(1, static_cast<int>(NeededStage()) + 1);
  const double overall = (stage + std::clamp(fraction, 0.0, 1.0)) / last;
  Progress->setValue(static_cast<int>(std::lround(1000 * std::min(1.0, overall))));
}

void StudioWindow::Finished()
{
  PipelineOutcome result = Watcher.result();
  Running = false;
  CancelButton->setEnabled(false);
  ApplyButton->setEnabled(true);
  LastCancelled = result.Cancelled;
  if (!LastCancelled)
  {
    Outcome = std::move(result);
    Progress->setValue(Outcome.Succeeded ? 1000 : 0);
    ShowOutcome();
  }
  else
  {
    Progress->setValue(0);
    UpdateStatus(); // the views keep the last result
  }
  emit UpdateFinished();
  LastUpdateSeconds = Now() - StartedAt;
  if (Pending)
  {
    Pending = false;
    PendingLive = false;
    Apply();
    return;
  }
  if (PendingLive)
  {
    PendingLive = false;
    Start(Pipeline::kUmbilics);
    return;
  }
  if (ScriptWaiting && ScriptAfterDrag && !LastCancelled && Outcome.Succeeded)
  {
    ScriptAfterDrag = false;
    std::cout << Figures().dump() << std::endl; // the live update's
    EndRotateR();
    return; // waits for the release's update
  }
  if (ScriptWaiting)
  {
    ScriptWaiting = false;
    ScriptAfterDrag = false;
    const bool cancels = ScriptCancels;
    ScriptCancels = false;
    if (cancels && !LastCancelled)
    {
      ScriptFailed(cli::kFailure,
        ScriptWhere + ": the update ended before it was cancelled (nothing to recompute?)");
      return;
    }
    if (!cancels && (LastCancelled || !Outcome.Succeeded))
    {
      ScriptFailed(LastCancelled ? cli::kFailure : Outcome.Code,
        ScriptWhere + ": " + (LastCancelled ? "the update was cancelled" : Outcome.Error));
      return;
    }
    QTimer::singleShot(0, this, &StudioWindow::ScriptStep);
  }
}

void StudioWindow::ShowOutcome()
{
  const double start = Now();
  RebuildLayers();
  RebuildSphereView();
  DisplaySeconds = Now() - start;
  UpdateStatus();
}

void StudioWindow::RebuildLayers()
{
  vtkPolyData* surface = Outcome.Outputs[Pipeline::kSurface];
  const bool coloured = Layers[Pipeline::kCurvature].Visible;
  for (Layer& layer : Layers)
  {
    vtkPolyData* data = Outcome.Outputs[static_cast<std::size_t>(layer.Stage)];
    // The plain surface gives way to the coloured one.
    const bool shown = data && surface && layer.Visible && !(layer.Name == "surface" && coloured);
    // Props are made again only for new data (an update copies only what changed: dragging R
    // remakes the glyphs and umbilics, not the surface).
    if (shown && layer.BuiltFrom != data)
    {
      for (vtkProp* prop : layer.Props)
      {
        ViewRenderer->RemoveViewProp(prop);
      }
      layer.Props.clear();
      layer.BuiltFrom = data;
      auto scene = vtkSmartPointer<vtkPQScene>::New();
      scene->AddView("");
      if (layer.Name == "surface")
      {
        scene->AddSurface(data, nullptr, false);
      }
      else if (layer.Name == "curvature")
      {
        scene->SetColorRangeQuantile(0.01);
        scene->AddSurface(data, "PrincipalCurvatures", false, 0);
      }
      else if (layer.Name == "relative")
      {
        scene->AddDirectionGlyphs(data, "Relative", 0.03 * data->GetLength());
      }
      else if (layer.Name == "umbilics")
      {
        scene->AddUmbilics(data, Outcome.UmbilicRegions, cli::UmbilicMarkerRadius(surface));
      }
      else if (layer.Name == "lines")
      {
        scene->AddCurvatureLines(data, cli::LineTubeRadius(surface));
      }
      else
      {
        scene->SetColorRangeQuantile(0.01); // a few skew n-gons would take the whole range
        scene->AddSurface(data, "Planarity", true);
      }
      vtkPropCollection* props = scene->GetViewRenderer(0)->GetViewProps();
      props->InitTraversal();
      while (vtkProp* prop = props->GetNextProp())
      {
        if (prop->IsA("vtkProp3D")) // not the scene's titles and scalar bars
        {
          layer.Props.emplace_back(prop);
          ViewRenderer->AddViewProp(prop);
        }
      }
    }
    for (vtkProp* prop : layer.Props)
    {
      prop->SetVisibility(shown && layer.BuiltFrom == data);
    }
  }
  if (!CameraFitted && surface)
  {
    vtkCamera* camera = ViewRenderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(1, -1, 1); // the scene's isometric direction
    camera->SetViewUp(0, 0, 1);
    ViewRenderer->ResetCamera(surface->GetBounds());
    camera->Zoom(1.4); // ResetCamera fits the bounding sphere: the surface fills the view so
    CameraFitted = true;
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
    auto scene = vtkSmartPointer<vtkPQScene>::New();
    scene->AddView("");
    if (scene->AddRelativeSphere(Outcome.SphereShape, surface))
    {
      vtkPropCollection* props = scene->GetViewRenderer(0)->GetViewProps();
      props->InitTraversal();
      while (vtkProp* prop = props->GetNextProp())
      {
        if (prop->IsA("vtkProp3D"))
        {
          SphereRenderer->AddViewProp(prop);
        }
      }
    }
    vtkCamera* camera = SphereRenderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(1, -1, 1);
    camera->SetViewUp(0, 0, 1);
    SphereRenderer->ResetCamera(Outcome.SphereShape->GetBounds());
    camera->Zoom(1.3);
  }
  SphereWindow->Render();
}

nlohmann::json StudioWindow::Figures() const
{
  nlohmann::json figures = nlohmann::json::object();
  figures["lastStage"] = Outcome.LastStage >= 0
                           ? Pipeline::StageName(static_cast<Pipeline::Stage>(Outcome.LastStage))
                           : "";
  nlohmann::json seconds = nlohmann::json::object();
  for (int s = 0; s <= Outcome.LastStage; ++s)
  {
    seconds[Pipeline::StageName(static_cast<Pipeline::Stage>(s))] =
      Outcome.Seconds[static_cast<std::size_t>(s)];
  }
  figures["seconds"] = seconds;
  if (vtkPolyData* surface = Outcome.Outputs[Pipeline::kRelative])
  {
    figures["triangles"] = surface->GetNumberOfPolys();
    figures["sphere"] = Outcome.SphereDescription;
  }
  if (Outcome.SphereShape)
  {
    // What R's view shows, in six numbers.
    const double* bounds = Outcome.SphereShape->GetBounds();
    figures["sphereBounds"] = std::vector<double>(bounds, bounds + 6);
  }
  if (vtkPolyData* umbilics = Outcome.Outputs[Pipeline::kUmbilics])
  {
    figures["umbilics"] = umbilics->GetNumberOfPoints();
  }
  if (vtkPolyData* lines = Outcome.Outputs[Pipeline::kLines])
  {
    figures["lines"] = lines->GetNumberOfLines();
  }
  if (vtkPolyData* quads = Outcome.Outputs[Pipeline::kQuads])
  {
    figures["faces"] = quads->GetNumberOfPolys();
    figures["quadFraction"] = cli::FieldValue(quads, "QuadFraction");
    figures["maxPlanarity"] = cli::FieldValue(quads, "MaxPlanarity");
  }
  if (vtkPolyData* pq = Outcome.Outputs[Pipeline::kPQ])
  {
    figures["pqMaxPlanarity"] = cli::FieldValue(pq, "MaxPlanarity");
    figures["pqConverged"] = cli::FieldValue(pq, "Converged") == 1;
  }
  if (!Outcome.Succeeded)
  {
    figures["error"] = Outcome.Error;
  }
  figures["cancelled"] = LastCancelled;
  // From Apply to the views drawn; the pipeline's part (R, stages, copies) in the worker; the
  // views' part (props and rendering) in this thread.
  figures["updateSeconds"] = LastUpdateSeconds;
  figures["workerSeconds"] = Outcome.WorkerSeconds;
  figures["displaySeconds"] = DisplaySeconds;
  return figures;
}

void StudioWindow::UpdateStatus()
{
  std::string text;
  for (int s = 0; s <= Outcome.LastStage; ++s)
  {
    text += (s ? " · " : "") + std::string(Pipeline::StageName(static_cast<Pipeline::Stage>(s))) +
            " " + Fixed(Outcome.Seconds[static_cast<std::size_t>(s)], 2) + " s";
  }
  const nlohmann::json figures = Figures();
  if (figures.contains("umbilics"))
  {
    text += " — " + std::to_string(figures["umbilics"].get<long long>()) + " umbilics";
  }
  if (figures.contains("lines"))
  {
    text += ", " + std::to_string(figures["lines"].get<long long>()) + " lines";
  }
  if (figures.contains("faces"))
  {
    text += ", " + std::to_string(figures["faces"].get<long long>()) + " faces, " +
            Fixed(100 * figures["quadFraction"].get<double>(), 1) + "% quads, planarity " +
            Scientific(figures["maxPlanarity"].get<double>());
  }
  if (figures.contains("pqMaxPlanarity"))
  {
    text += " → " + Scientific(figures["pqMaxPlanarity"].get<double>());
  }
  if (LastCancelled)
  {
    text = "cancelled; showing the result before" + (text.empty() ? "" : ": " + text);
  }
  else if (!Outcome.Succeeded)
  {
    text = Outcome.Error;
  }
  Status->setText(QString::fromStdString(text));
}

void StudioWindow::BeginRotateR()
{
  Dragging = true;
}

bool StudioWindow::RotateRBy(double dx, double dy)
{
  if (dx == 0 && dy == 0)
  {
    return false;
  }
  // About the view's up axis for horizontal moves, its right axis for vertical ones.
  vtkCamera* camera = SphereRenderer->GetActiveCamera();
  Eigen::Vector3d up, position, focal;
  camera->GetViewUp(up.data());
  camera->GetPosition(position.data());
  camera->GetFocalPoint(focal.data());
  const Eigen::Vector3d toward = (focal - position).normalized();
  const Eigen::Vector3d right = toward.cross(up).normalized();
  up = right.cross(toward);
  const double step = 0.5 * std::acos(-1.0) / 180; // half a degree per pixel
  const Eigen::Matrix3d turn =
    (Eigen::AngleAxisd(dx * step, up) * Eigen::AngleAxisd(-dy * step, right)).toRotationMatrix();
  const std::string current = Session().value("sphere-rotate", "");
  const Eigen::Vector3d angles = DegreesFromRotation(turn * RotationOf(current));
  std::ostringstream text;
  text << std::setprecision(6) << angles[0] << "," << angles[1] << "," << angles[2];
  SetSession({ { "sphere-rotate", text.str() } }, "R's view", false);
  if (Busy())
  {
    PendingLive = true; // moves coalesce: one update at a time, the latest rotation
    return true;
  }
  Start(Pipeline::kUmbilics);
  return true;
}

void StudioWindow::EndRotateR()
{
  Dragging = false;
  PendingLive = false;
  Apply();
}

void StudioWindow::SetLayerVisible(const std::string& stage, bool visible)
{
  for (Layer& layer : Layers)
  {
    if (layer.Name == stage)
    {
      layer.Item->setCheckState(0, visible ? Qt::Checked : Qt::Unchecked);
      return;
    }
  }
  throw cli::CommandError(cli::kUsage, "no layer \"" + stage +
                                         "\" (surface, curvature, relative, umbilics, lines, "
                                         "quads, pq)");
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
  // The 3D view's camera; the scene's perspective views have a 30° view angle, so the
  // position moves to keep what the view shows (its zoom narrows the angle).
  vtkCamera* camera = ViewRenderer->GetActiveCamera();
  Eigen::Vector3d position, focal;
  camera->GetPosition(position.data());
  camera->GetFocalPoint(focal.data());
  const double degrees = std::acos(-1.0) / 180;
  position = focal + (position - focal) * std::tan(0.5 * camera->GetViewAngle() * degrees) /
                       std::tan(15 * degrees);
  const auto view = [&scene, camera, &position, &focal](const std::string& title)
  {
    const int index = scene->AddView(title.c_str());
    scene->SetViewUserCamera(index, position.data(), focal.data(), camera->GetViewUp(),
      camera->GetParallelProjection() ? camera->GetParallelScale() : 0);
  };
  view("curvature lines, R " + Outcome.SphereDescription);
  scene->AddSurface(surface, nullptr, false);
  scene->AddCurvatureLines(lines, cli::LineTubeRadius(surface));
  if (vtkPolyData* umbilics = Outcome.Outputs[Pipeline::kUmbilics])
  {
    scene->AddUmbilics(umbilics, nullptr, cli::UmbilicMarkerRadius(surface));
  }
  scene->SetColorRangeQuantile(0.01);
  if (vtkPolyData* quads = Outcome.Outputs[Pipeline::kQuads])
  {
    view("quad mesh, planarity max " + Scientific(cli::FieldValue(quads, "MaxPlanarity")));
    scene->AddSurface(quads, "Planarity", true);
  }
  if (vtkPolyData* pq = Outcome.Outputs[Pipeline::kPQ])
  {
    view("PQ mesh, planarity max " + Scientific(cli::FieldValue(pq, "MaxPlanarity")));
    scene->AddSurface(pq, "Planarity", true);
  }
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  scene->AddObserver(vtkCommand::ErrorEvent, messages);
  if (!scene->WritePNG(path.c_str()))
  {
    throw cli::CommandError(cli::kFailure, messages->GetErrorText());
  }
}

// ---- scripts

void StudioWindow::RunScript(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  try
  {
    if (!in)
    {
      throw cli::CommandError(cli::kBadInput, path + ": cannot open the script");
    }
    try
    {
      Script = nlohmann::json::parse(in);
    }
    catch (const nlohmann::json::exception& error)
    {
      throw cli::CommandError(cli::kBadInput, path + ": not a JSON script: " + error.what());
    }
    if (!Script.is_array())
    {
      throw cli::CommandError(
        cli::kBadInput, path + ": a script is a JSON array of steps (Documentation/studio.md)");
    }
  }
  catch (const cli::CommandError& error)
  {
    ScriptFailed(error.Code, error.what());
    return;
  }
  setProperty("scriptPath", QString::fromStdString(path));
  ScriptNext = 0;
  ScriptStep();
}

void StudioWindow::ScriptFailed(int code, const std::string& message)
{
  std::cerr << "pqmesh-studio: " << message << std::endl;
  Script = nlohmann::json();
  QApplication::exit(code == 0 ? cli::kFailure : code);
}

void StudioWindow::ScriptStep()
{
  const std::string path = property("scriptPath").toString().toStdString();
  while (ScriptNext < Script.size())
  {
    const std::size_t index = ScriptNext++;
    const nlohmann::json& step = Script[index];
    const std::string where = path + ": step " + std::to_string(index + 1);
    ScriptWhere = where;
    try
    {
      if (!step.is_object() || step.size() != 1)
      {
        throw cli::CommandError(cli::kUsage, "a step is an object with one key");
      }
      const std::string action = step.begin().key();
      const nlohmann::json& value = step.begin().value();
      auto text = [&value, &action]
      {
        if (!value.is_string())
        {
          throw cli::CommandError(cli::kUsage, "\"" + action + "\" takes a string");
        }
        return value.get<std::string>();
      };
      if (action == "open")
      {
        SetSession({ { "input", text() } }, where, false);
      }
      else if (action == "session")
      {
        LoadSession(text());
      }
      else if (action == "set")
      {
        SetSession(value, where, false);
      }
      else if (action == "show" || action == "hide")
      {
        if (!value.is_array())
        {
          throw cli::CommandError(cli::kUsage, "\"" + action + "\" takes an array of layers");
        }
        ScriptWaiting = true; // showing a stage not computed yet updates: wait for it
        for (const nlohmann::json& layer : value)
        {
          SetLayerVisible(layer.is_string() ? layer.get<std::string>() : "", action == "show");
        }
        if (Busy() || Script.is_null())
        {
          return; // Finished() continues, or the update failed to start and ended the script
        }
        ScriptWaiting = false;
      }
      else if (action == "apply" || action == "rotate-r")
      {
        if (action == "rotate-r")
        {
          if (!value.is_array() || value.size() != 3 ||
              !std::all_of(value.begin(), value.end(), [](const auto& v) { return v.is_number(); }))
          {
            throw cli::CommandError(cli::kUsage, "\"rotate-r\" takes [RX, RY, RZ] in degrees");
          }
          std::ostringstream angles;
          angles << std::setprecision(17) << value[0].get<double>() << "," << value[1].get<double>()
                 << "," << value[2].get<double>();
          SetSession({ { "sphere-rotate", angles.str() } }, where, false);
        }
        ScriptWaiting = true;
        Apply();
        return; // Finished() continues
      }
      else if (action == "drag-r")
      {
        // A drag in R's view by [DX, DY] pixels, as the mouse makes it: one live update
        // (stages 2 and 3), printed, then the release's full update.
        if (!value.is_array() || value.size() != 2 ||
            !std::all_of(value.begin(), value.end(), [](const auto& v) { return v.is_number(); }))
        {
          throw cli::CommandError(cli::kUsage, "\"drag-r\" takes [DX, DY] in pixels");
        }
        if (value[0].get<double>() == 0 && value[1].get<double>() == 0)
        {
          throw cli::CommandError(cli::kUsage, "\"drag-r\" takes a move other than [0, 0]");
        }
        ScriptWaiting = true; // before the update starts: its errors end the script
        ScriptAfterDrag = true;
        BeginRotateR();
        RotateRBy(value[0].get<double>(), value[1].get<double>());
        return; // Finished() prints the live figures and releases
      }
      else if (action == "cancel")
      {
        // Starts an update and cancels it at once (what the Cancel button does).
        ScriptWaiting = true;
        ScriptCancels = true;
        Apply();
        Cancel();
        return;
      }
      else if (action == "screenshot" || action == "sphere-screenshot" ||
               action == "window-screenshot")
      {
        WriteViewPng(text(), action == "screenshot" ? 0 : action == "sphere-screenshot" ? 1 : 2);
      }
      else if (action == "comparison-screenshot")
      {
        WriteComparisonPng(text());
      }
      else if (action == "save-session")
      {
        SaveSession(text());
      }
      else if (action == "print")
      {
        std::cout << Figures().dump() << std::endl;
      }
      else
      {
        throw cli::CommandError(cli::kUsage, "no step \"" + action +
                                               "\" (open, session, set, show, hide, apply, "
                                               "rotate-r, drag-r, cancel, screenshot, "
                                               "sphere-screenshot, window-screenshot, "
                                               "comparison-screenshot, "
                                               "save-session, print)");
      }
    }
    catch (const cli::CommandError& error)
    {
      ScriptFailed(error.Code, where + ": " + error.what());
      return;
    }
  }
  Script = nlohmann::json();
  QApplication::exit(cli::kSuccess);
}

} // namespace studio
} // namespace pqmesh
