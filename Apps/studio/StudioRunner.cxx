// pqmesh-studio, the pipeline runner: updates in a worker thread, progress, cancel, what runs next.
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
  const bool startCancelled = StartCancelled;
  StartCancelled = false;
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
  CancelRequested = startCancelled;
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

} // namespace studio
} // namespace pqmesh
