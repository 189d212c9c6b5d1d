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

/// The POINTS options and what a pick adds to each.
struct PointKind
{
  StudioWindow::PickMode Mode;
  const char* Key;   ///< run's option, as a config key
  int Family;        ///< the seed's family (-1: not a seed)
  const char* Title; ///< in the Points panel's choice
  const char* Name;  ///< in scripts ("pick")
};
const PointKind kPointKinds[] = {
  { StudioWindow::PickMode::None, "", -1, "Click: turn the camera only", "none" },
  { StudioWindow::PickMode::Seed, "seeds", 0, "Click: add a seed (both families)", "seed" },
  { StudioWindow::PickMode::Seed1, "seeds", 1, "Click: add a seed of family 1", "seed-1" },
  { StudioWindow::PickMode::Seed2, "seeds", 2, "Click: add a seed of family 2", "seed-2" },
  { StudioWindow::PickMode::ManualUmbilic, "manual-umbilics", -1, "Click: add an umbilic by hand",
    "umbilic" },
  { StudioWindow::PickMode::Prescribe, "prescribe", -1,
    "Click: prescribe a relative umbilic (R is made for them)", "prescribe" },
};
const char* const kPointKeys[] = { "seeds", "manual-umbilics", "prescribe" };

const PointKind& KindOf(StudioWindow::PickMode mode)
{
  for (const PointKind& kind : kPointKinds)
  {
    if (kind.Mode == mode)
    {
      return kind;
    }
  }
  return kPointKinds[0];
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

  // A left click (no drag) on the surface in the 3D view adds a point when the Points panel
  // asks for one; a drag turns the camera as ever (the observer lets the events through).
  auto pick = vtkSmartPointer<vtkCallbackCommand>::New();
  pick->SetClientData(this);
  pick->SetCallback(
    [](vtkObject* caller, unsigned long event, void* clientData, void*)
    {
      auto* window = static_cast<StudioWindow*>(clientData);
      const int* position = static_cast<vtkRenderWindowInteractor*>(caller)->GetEventPosition();
      if (event == vtkCommand::LeftButtonPressEvent)
      {
        window->PressPosition[0] = position[0];
        window->PressPosition[1] = position[1];
        return;
      }
      const auto mode = static_cast<PickMode>(window->PickChoice->currentIndex());
      if (mode != PickMode::None && std::abs(position[0] - window->PressPosition[0]) <= 3 &&
          std::abs(position[1] - window->PressPosition[1]) <= 3 &&
          !window->PickAt(position[0], position[1], mode))
      {
        window->Status->setText("no surface under the click");
      }
    });
  SurfacePick = pick;
  for (unsigned long event :
    { vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent })
  {
    View->interactor()->AddObserver(event, pick, 1.0);
  }

  BuildPanels();
  BuildPointPanel();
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

void StudioWindow::BuildPointPanel()
{
  auto* panel = new QWidget(this);
  auto* layout = new QVBoxLayout(panel);
  PickChoice = new QComboBox(panel);
  for (const PointKind& kind : kPointKinds)
  {
    PickChoice->addItem(kind.Title);
  }
  PickChoice->setToolTip("What a click on the surface in the 3D view adds (a drag still turns "
                         "the camera). The points are pqmesh run's --seeds, --manual-umbilics "
                         "and --prescribe: a saved session keeps them.");
  layout->addWidget(PickChoice);
  PointList = new QListWidget(panel);
  PointList->setSelectionMode(QAbstractItemView::ExtendedSelection);
  layout->addWidget(PointList, 1);
  auto* buttons = new QHBoxLayout();
  auto* remove = new QPushButton("Remove", panel);
  auto* clear = new QPushButton("Clear all", panel);
  buttons->addStretch(1);
  buttons->addWidget(remove);
  buttons->addWidget(clear);
  layout->addLayout(buttons);
  connect(remove, &QPushButton::clicked, this,
    [this]
    {
      // Highest index first, so that the others keep theirs.
      std::vector<std::pair<std::string, int>> chosen;
      for (const QListWidgetItem* item : PointList->selectedItems())
      {
        chosen.emplace_back(
          item->data(Qt::UserRole).toString().toStdString(), item->data(Qt::UserRole + 1).toInt());
      }
      if (chosen.empty())
      {
        return;
      }
      std::sort(chosen.rbegin(), chosen.rend());
      for (const auto& [key, index] : chosen)
      {
        std::vector<std::string> items = Points(key);
        items.erase(items.begin() + index);
        if (items.empty())
        {
          HiddenSession.erase(key);
        }
        else
        {
          HiddenSession[key] = items;
        }
      }
      PointsChanged();
      Apply();
    });
  connect(clear, &QPushButton::clicked, this, [this] { ClearPoints(""); });
  auto* dock = new QDockWidget("Points", this);
  dock->setObjectName("points");
  dock->setWidget(panel);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
}

std::vector<std::string> StudioWindow::Points(const std::string& key) const
{
  const auto found = HiddenSession.find(key);
  std::vector<std::string> items;
  if (found == HiddenSession.end())
  {
    return items;
  }
  // One item, or an array of them; an array of numbers is one point.
  if (!found->is_array() || (!found->empty() && (*found)[0].is_number()))
  {
    items.push_back(cli::RunConfigSpelling(*found, "the points"));
    return items;
  }
  for (const nlohmann::json& item : *found)
  {
    items.push_back(cli::RunConfigSpelling(item, "the points"));
  }
  return items;
}

bool StudioWindow::PickAt(int x, int y, PickMode mode)
{
  const PointKind& kind = KindOf(mode);
  if (mode == PickMode::None)
  {
    return false;
  }
  // The surface as shown (plain or coloured by k1), not the lines or markers on it.
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.0005);
  picker->PickFromListOn();
  // The surface layers, shown for the pick (a mesh layer may cover them; nothing is drawn).
  std::vector<std::pair<vtkProp*, int>> pickable;
  for (const Layer& layer : Layers)
  {
    if ((layer.Stage == Pipeline::kSurface || layer.Stage == Pipeline::kCurvature) &&
        layer.Representation && layer.BuiltFrom == Outcome.Outputs[layer.Stage])
    {
      vtkPropCollection* props = layer.Representation->GetProps();
      props->InitTraversal();
      while (vtkProp* prop = props->GetNextProp())
      {
        pickable.emplace_back(prop, prop->GetVisibility());
        prop->VisibilityOn();
        picker->AddPickList(prop);
      }
    }
  }
  const bool picked = !pickable.empty() && picker->Pick(x, y, 0, ViewRenderer);
  for (const auto& [prop, visible] : pickable)
  {
    prop->SetVisibility(visible);
  }
  if (!picked)
  {
    return false;
  }
  double point[3];
  picker->GetPickPosition(point);
  std::vector<std::string> items = Points(kind.Key);
  items.push_back(cli::SpellPoint(point, kind.Family));
  HiddenSession[kind.Key] = items;
  if (mode == PickMode::Prescribe)
  {
    // R is made for the points: the form's R and its rotation give way (run refuses both).
    for (OptionPanel* panel : Panels)
    {
      if (panel->Has("sphere"))
      {
        panel->SetValues({ { "sphere", "sphere" }, { "sphere-rotate", "" } }, false);
      }
    }
    RelativeSphereEditor->SetSpec("sphere");
  }
  PointsChanged();
  Apply();
  return true;
}

void StudioWindow::ClearPoints(const std::string& key)
{
  for (const char* each : kPointKeys)
  {
    if (key.empty() || key == each)
    {
      HiddenSession.erase(each);
    }
  }
  PointsChanged();
  Apply();
}

void StudioWindow::PointsChanged()
{
  PointList->clear();
  for (const char* key : kPointKeys)
  {
    const std::vector<std::string> items = Points(key);
    for (std::size_t i = 0; i < items.size(); ++i)
    {
      const std::string title = std::string(key == std::string("seeds")       ? "seed"
                                            : key == std::string("prescribe") ? "prescribed umbilic"
                                                                              : "manual umbilic") +
                                " " + items[i];
      auto* item = new QListWidgetItem(QString::fromStdString(title), PointList);
      item->setData(Qt::UserRole, QString(key));
      item->setData(Qt::UserRole + 1, static_cast<int>(i));
    }
  }
  const bool prescribed = !Points("prescribe").empty();
  RelativeSphereEditor->setEnabled(!prescribed);
  RelativeSphereEditor->setToolTip(prescribed ? "R is prescribed by points (the Points panel): "
                                                "clear them to design R by hand"
                                              : "");
  if (RebuildPointMarkers())
  {
    ViewWindow->Render();
  }
}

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

void StudioWindow::BuildMenus()
{
  QMenu* file = menuBar()->addMenu("&File");
  auto guarded = [this](const std::function<void()>& action)
  {
    try
    {
      action();
    }
    catch (const std::exception& error) // CommandErrors, and what no action may let escape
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
  file->addAction("Export c&lassical vs relative lines as PNG...", this,
    [this, guarded]
    {
      const QString path = QFileDialog::getSaveFileName(this,
        "Export the classical and the relative curvature lines side by side", "classical.png",
        "PNG (*.png)");
      if (!path.isEmpty())
      {
        guarded([this, path] { WriteClassicalComparisonPng(path.toStdString()); });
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
  const bool pointsGiven = std::any_of(std::begin(kPointKeys), std::end(kPointKeys),
    [&named](const char* key) { return named.contains(key); });
  if (PointList && (replace || pointsGiven)) // not while the panels are built
  {
    PointsChanged();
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
    StartedSession = Session();
    cli::ApplyRunConfig(&parser, StartedSession, "the properties");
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
    OutcomeSession = StartedSession;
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
  if (!Outcome.Prescription.empty())
  {
    figures["prescribed"] = Outcome.Prescription;
  }
  if (vtkPolyData* umbilics = Outcome.Outputs[Pipeline::kUmbilics])
  {
    figures["umbilics"] = umbilics->GetNumberOfPoints();
    figures["manualUmbilics"] = static_cast<int>(cli::FieldValue(umbilics, names::NumberOfManual));
  }
  if (vtkPolyData* lines = Outcome.Outputs[Pipeline::kLines])
  {
    figures["lines"] = lines->GetNumberOfLines();
    figures["userSeededLines"] = cli::UserSeededLines(lines);
  }
  nlohmann::json points = nlohmann::json::object();
  for (const char* key : kPointKeys)
  {
    points[key] = Points(key);
  }
  figures["points"] = points;
  if (vtkPolyData* quads = Outcome.Outputs[Pipeline::kQuads])
  {
    figures["faces"] = quads->GetNumberOfPolys();
    figures["quadFraction"] = cli::FieldValue(quads, names::QuadFraction);
    figures["maxPlanarity"] = cli::FieldValue(quads, names::MaxPlanarity);
  }
  if (vtkPolyData* pq = Outcome.Outputs[Pipeline::kPQ])
  {
    figures["pqMaxPlanarity"] = cli::FieldValue(pq, names::MaxPlanarity);
    figures["pqConverged"] = cli::FieldValue(pq, names::Converged) == 1;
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
    // The time of the stage's last computation; "(kept)" where this update did not run it.
    const std::size_t k = static_cast<std::size_t>(s);
    text += (s ? " · " : "") + std::string(Pipeline::StageName(static_cast<Pipeline::Stage>(s))) +
            " " + Fixed(Outcome.ComputeSeconds[k], 2) + " s" +
            (Outcome.Recomputed[k] ? "" : " (kept)");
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
  if (!Points("prescribe").empty())
  {
    Status->setText("R is prescribed by points: clear them (Points) to turn R by hand");
    return;
  }
  Dragging = true;
}

bool StudioWindow::RotateRBy(double dx, double dy)
{
  if ((dx == 0 && dy == 0) || !Dragging)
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

namespace
{

void WriteScene(vtkPQScene* scene, const std::string& path)
{
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  scene->AddObserver(vtkCommand::ErrorEvent, messages);
  if (!scene->WritePNG(path.c_str()))
  {
    throw cli::CommandError(cli::kFailure, messages->GetErrorText());
  }
}

} // namespace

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
        BeginRotateR();
        if (!Dragging)
        {
          throw cli::CommandError(cli::kUsage, "R is prescribed by points: it cannot be turned");
        }
        ScriptWaiting = true; // before the update starts: its errors end the script
        ScriptAfterDrag = true;
        RotateRBy(value[0].get<double>(), value[1].get<double>());
        return; // Finished() prints the live figures and releases
      }
      else if (action == "pick")
      {
        // A click in the 3D view: at the pixel "at" [X, Y], or where "point" [X, Y, Z] shows.
        const auto numbers = [&value](const char* key, std::size_t size)
        {
          const auto found = value.find(key);
          return found != value.end() && found->is_array() && found->size() == size &&
                 std::all_of(
                   found->begin(), found->end(), [](const auto& v) { return v.is_number(); });
        };
        const PointKind* kind = nullptr;
        for (const PointKind& each : kPointKinds)
        {
          kind = value.is_object() && value.contains("mode") && value["mode"].is_string() &&
                     value["mode"] == each.Name
                   ? &each
                   : kind;
        }
        if (!kind || kind->Mode == PickMode::None || (numbers("at", 2) == numbers("point", 3)))
        {
          throw cli::CommandError(cli::kUsage,
            "\"pick\" takes {\"mode\": seed | seed-1 | seed-2 | umbilic | prescribe, and "
            "\"at\": [X, Y] (pixels) or \"point\": [X, Y, Z]}");
        }
        double pixel[2] = { 0, 0 };
        if (numbers("at", 2))
        {
          pixel[0] = value["at"][0].get<double>();
          pixel[1] = value["at"][1].get<double>();
        }
        else
        {
          ViewRenderer->SetWorldPoint(value["point"][0].get<double>(),
            value["point"][1].get<double>(), value["point"][2].get<double>(), 1.0);
          ViewRenderer->WorldToDisplay();
          const double* display = ViewRenderer->GetDisplayPoint();
          pixel[0] = display[0];
          pixel[1] = display[1];
        }
        PickChoice->setCurrentIndex(static_cast<int>(kind->Mode));
        ScriptWaiting = true; // before the update starts: its errors end the script
        if (!PickAt(static_cast<int>(std::lround(pixel[0])),
              static_cast<int>(std::lround(pixel[1])), kind->Mode))
        {
          ScriptWaiting = false;
          throw cli::CommandError(cli::kFailure, "no surface at pixel (" + Fixed(pixel[0], 1) +
                                                   ", " + Fixed(pixel[1], 1) + ") of the 3D view");
        }
        return; // Finished() continues
      }
      else if (action == "clear-points")
      {
        const std::string key = text();
        if (key != "all" &&
            std::find(std::begin(kPointKeys), std::end(kPointKeys), key) == std::end(kPointKeys))
        {
          throw cli::CommandError(cli::kUsage,
            "\"clear-points\" takes \"seeds\", \"manual-umbilics\", \"prescribe\" or \"all\"");
        }
        ScriptWaiting = true;
        ClearPoints(key == "all" ? "" : key);
        return;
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
      else if (action == "classical-comparison-screenshot")
      {
        WriteClassicalComparisonPng(text());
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
        throw cli::CommandError(
          cli::kUsage, "no step \"" + action +
                         "\" (open, session, set, show, hide, apply, "
                         "rotate-r, drag-r, pick, clear-points, cancel, screenshot, "
                         "sphere-screenshot, window-screenshot, "
                         "comparison-screenshot, classical-comparison-screenshot, "
                         "save-session, print)");
      }
    }
    catch (const cli::CommandError& error)
    {
      ScriptFailed(error.Code, where + ": " + error.what());
      return;
    }
    catch (const std::exception& error) // a JSON value of the wrong type, for one
    {
      ScriptFailed(cli::kFailure, where + ": " + error.what());
      return;
    }
  }
  Script = nlohmann::json();
  QApplication::exit(cli::kSuccess);
}

} // namespace studio
} // namespace pqmesh
