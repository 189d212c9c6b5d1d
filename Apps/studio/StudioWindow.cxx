// pqmesh-studio, the window: panels, menus, points, sessions, the status line, R turned by the
// mouse.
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

} // namespace studio
} // namespace pqmesh
