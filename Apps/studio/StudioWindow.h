// pqmesh-studio's main window: the pipeline browser (one checkable item per stage: its layer in
// the 3D view), the selected stage's options (Apply, or auto-apply), the 3D view, a view of R
// with the Gauss image of the surface, and a status line with the stages' times and figures.
// The pipeline runs off the GUI thread, with a progress bar and Cancel; the views show copies
// of its results.
#pragma once

#include "Pipeline.h"

#include <QFutureWatcher>
#include <QMainWindow>

#include <vtkSmartPointer.h>

#include <nlohmann/json.hpp>

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <utility>
#include <vector>

class QLabel;
class QProgressBar;
class QPushButton;
class QCheckBox;
class QComboBox;
class QListWidget;
class QStackedWidget;
class QTimer;
class QTreeWidget;
class QTreeWidgetItem;
class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;
class vtkPQRepresentation;
class vtkPolyData;
class vtkPQRelativeSphere;
class vtkPQScene;
class vtkProp;
class vtkCommand;
class vtkRenderer;

namespace pqmesh
{
namespace studio
{

class OptionPanel;
class SphereEditor;

/// What one pipeline update produced: copies of the outputs the views need.
struct PipelineOutcome
{
  bool Succeeded = false;
  bool Cancelled = false;
  int Code = 0; ///< the CommandError's exit code on failure
  std::string Error;
  int LastStage = -1; ///< the last stage brought up to date
  /// Each stage's update time in this update (near 0 for a stage that was up to date), and
  /// the time of its last computation (what the status bar shows) with whether it ran now.
  std::array<double, cli::Pipeline::kNumberOfStages> Seconds{};
  std::array<double, cli::Pipeline::kNumberOfStages> ComputeSeconds{};
  std::array<bool, cli::Pipeline::kNumberOfStages> Recomputed{};
  std::array<vtkSmartPointer<vtkPolyData>, cli::Pipeline::kNumberOfStages> Outputs;
  vtkSmartPointer<vtkPolyData> UmbilicRegions;
  /// The umbilics the lines started from (Pipeline::LineUmbilics: stage 3's, or with
  /// `--field smooth` the smooth field's singularities).
  vtkSmartPointer<vtkPolyData> LineUmbilics;
  vtkSmartPointer<vtkPolyData> SphereShape; ///< R tessellated, with PrincipalRadii
  std::string SphereDescription;
  double WorkerSeconds = 0; ///< R, the stages and the copies, in the worker
  std::string Prescription; ///< the prescribed R's summary (Pipeline::PrescriptionSummary)
};

/// The worker's copies of the pipeline's outputs, made again only when an output changed.
struct OutputCache
{
  struct Entry
  {
    unsigned long Time = 0; ///< the output's MTime when copied
    vtkSmartPointer<vtkPolyData> Copy;
    double Seconds = 0; ///< the update that made it (the stage's last computation)
  };
  std::array<Entry, cli::Pipeline::kNumberOfStages> Stages;
  Entry Regions;
  Entry LineUmbilics;
  /// The R SphereShape was tessellated from, held: a new R can never look like the old one
  /// by having its address.
  vtkSmartPointer<vtkPQRelativeSphere> Sphere;
  vtkSmartPointer<vtkPolyData> SphereShape;
};

class StudioWindow : public QMainWindow
{
  Q_OBJECT

public:
  StudioWindow();
  ~StudioWindow() override;

  /// The session: every option of every panel as `pqmesh run --config` reads it.
  nlohmann::json Session() const;
  /// Sets the panels from a session or config object (unknown keys are an error naming
  /// `source`, as in pqmesh run) without applying it; with `replace` the options it does not
  /// name go back to their defaults, else they keep their values.
  void SetSession(const nlohmann::json& session, const std::string& source, bool replace);

  /// Runs the pipeline with the panels' options up to the last stage a visible layer shows
  /// (at least stage 2, for R's view). Asked while an update runs, it runs again after it.
  void Apply();
  void Cancel();
  bool Busy() const;

  void SetLayerVisible(const std::string& stage, bool visible);

  /// What a click on the surface in the 3D view adds (the Points panel's choice): the points
  /// are run's POINTS options (--seeds, --manual-umbilics, --prescribe), so a session keeps them.
  enum class PickMode : int
  {
    None = 0,      ///< the click only turns the camera
    Seed,          ///< a seed of both families
    Seed1,         ///< a seed of family 1
    Seed2,         ///< a seed of family 2
    ManualUmbilic, ///< an umbilic added by hand (remark 6.4)
    Prescribe      ///< a point R is made to have as a relative umbilic (5.3)
  };
  /// Picks the surface shown in the 3D view at pixel (x, y) (VTK's display coordinates, from
  /// the bottom left), adds the point for `mode` and updates. With a prescribed point R's form
  /// goes back to the unit sphere and is disabled until the prescribed points are cleared.
  /// Returns false (and adds nothing) when no surface is under the pixel.
  bool PickAt(int x, int y, PickMode mode);
  /// Removes the points of run's option `key` ("seeds", "manual-umbilics", "prescribe"; empty:
  /// all of them) and updates.
  void ClearPoints(const std::string& key);
  /// The points of run's option `key` (its config items).
  std::vector<std::string> Points(const std::string& key) const;

  /// Turning R with the mouse in R's view (left button): while dragging, each move turns R
  /// about the view's axes (half a degree per pixel) and updates stages 2 and 3 only (relative
  /// tensors, their glyphs, umbilics); the release updates everything shown.
  void BeginRotateR();
  /// Returns whether an update was started or queued (false for no move).
  bool RotateRBy(double dx, double dy);
  void EndRotateR();
  /// Writes the 3D view (`which` 0), R's view (1) or the whole window (2) as a PNG, atomically;
  /// throws
  /// cli::CommandError naming the file.
  void WriteViewPng(const std::string& path, int which);
  /// Writes the lines, the quad mesh and the PQ mesh (those computed) side by side with the 3D
  /// view's camera (vtkPQScene, 1800 × 640); throws cli::CommandError naming the file.
  void WriteComparisonPng(const std::string& path);
  /// Writes the classical principal curvature lines (R the unit sphere, every other option as
  /// the result shown had them) beside the relative ones, with the 3D view's camera (1400 ×
  /// 640). The classical ones are traced by a pipeline of their own in a worker, with a
  /// progress dialog whose Cancel stops it. Throws cli::CommandError naming the file.
  void WriteClassicalComparisonPng(const std::string& path);
  void SaveSession(const std::string& path) const;
  void LoadSession(const std::string& path);

  /// Runs a script (a JSON array of steps, Documentation/studio.md) and quits with its exit
  /// code: 0 when every step succeeded.
  void RunScript(const std::string& path);

  const PipelineOutcome& LastOutcome() const { return Outcome; }

signals:
  void UpdateFinished();

private:
  void BuildPanels();
  void BuildPointPanel();
  void BuildMenus();
  /// After the points changed: the list, the markers, R's form enabled or not.
  void PointsChanged();
  /// The markers of the points placed; false when they are already those (no render: the
  /// caller renders).
  bool RebuildPointMarkers();
  /// Adds a view titled `title` with the 3D view's camera to `scene`.
  void AddComparisonView(vtkPQScene* scene, const std::string& title) const;
  void Start(cli::Pipeline::Stage last);
  void Finished();
  void ShowOutcome();
  void RebuildLayers();
  void RebuildSphereView();
  void UpdateStatus();
  void ReportProgress(int stage, double fraction);
  cli::Pipeline::Stage NeededStage() const;
  void ScriptStep();
  void ScriptFailed(int code, const std::string& message);
  nlohmann::json Figures() const;

  // The parser whose options make the panels (never parsed: it describes run's options).
  CLI::App Parser;
  cli::RunOptions ParserOptions;
  std::vector<OptionPanel*> Panels;
  SphereEditor* RelativeSphereEditor = nullptr; ///< above the relative sphere's panel
  /// Session keys no panel shows (run's picture options): kept, and saved again.
  nlohmann::json HiddenSession = nlohmann::json::object();
  std::unique_ptr<cli::Pipeline> Engine;
  std::unique_ptr<cli::Pipeline> Classical;   ///< the classical comparison's (made when asked)
  std::atomic<bool> ClassicalCancel{ false }; ///< set by its progress dialog's Cancel
  nlohmann::json StartedSession;              ///< the options of the running update
  nlohmann::json OutcomeSession;              ///< the options of Outcome
  cli::GlobalOptions Global;

  struct Layer
  {
    std::string Name;  ///< the stage name as in summary.json ("surface", "lines", ...)
    std::string Title; ///< what the browser shows
    int Stage = 0;
    bool Visible = false;
    QTreeWidgetItem* Item = nullptr;
    vtkSmartPointer<vtkPQRepresentation> Representation; ///< how the layer looks (Rendering's)
    vtkSmartPointer<vtkPolyData> BuiltFrom;              ///< the data Representation shows
  };
  std::vector<Layer> Layers;

  QTreeWidget* Browser = nullptr;
  QStackedWidget* PanelStack = nullptr;
  QCheckBox* AutoApply = nullptr;
  QPushButton* ApplyButton = nullptr;
  QPushButton* CancelButton = nullptr;
  QProgressBar* Progress = nullptr;
  QLabel* Status = nullptr;
  QTimer* AutoApplyTimer = nullptr;
  QVTKOpenGLNativeWidget* View = nullptr;
  QVTKOpenGLNativeWidget* SphereView = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> ViewWindow;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> SphereWindow;
  vtkSmartPointer<vtkRenderer> ViewRenderer;
  vtkSmartPointer<vtkRenderer> SphereRenderer;

  vtkSmartPointer<vtkCommand> SphereTurn;  ///< the mouse observer that turns R
  vtkSmartPointer<vtkCommand> SurfacePick; ///< the 3D view's click observer that adds points
  int PressPosition[2] = { 0, 0 };         ///< where the left button went down in the 3D view
  QComboBox* PickChoice = nullptr;
  QListWidget* PointList = nullptr;
  std::vector<vtkSmartPointer<vtkProp>> PointMarkers;
  /// The surface and points (their config items) PointMarkers show.
  std::pair<vtkSmartPointer<vtkPolyData>, nlohmann::json> MarkersBuiltFor;
  QFutureWatcher<PipelineOutcome> Watcher;
  OutputCache Copies;
  vtkSmartPointer<vtkPolyData> SphereBuiltFrom; ///< the surface whose Gauss image R's view shows
  PipelineOutcome Outcome;
  /// Set by Cancel(); the progress observers (in the worker) then abort the running filter
  /// (VTK clears an algorithm's AbortExecute when it starts executing).
  std::atomic<bool> CancelRequested{ false };
  bool Running = false;
  bool Dragging = false;
  bool PendingLive = false;     ///< a drag moved while an update ran
  double StartedAt = 0;         ///< when the running update started (steady clock, seconds)
  double LastUpdateSeconds = 0; ///< wall time of the latest update, from Apply to the views
  double DisplaySeconds = 0;    ///< of which rebuilding and rendering the views
  int LastUpdateStage = -1;     ///< the stage it was asked to reach ///< from Start() to Finished()
                                ///< (the future may not have started yet)
  bool Pending = false;
  /// The input the 3D view's camera was fitted to: a new input (a file opened, a session or a
  /// script's "open") is fitted when its surface arrives.
  std::string CameraFittedFor;
  bool CameraFitted = false;
  bool LastCancelled = false; ///< the latest update was cancelled (the views keep the one before)

  nlohmann::json Script;
  std::size_t ScriptNext = 0;
  bool ScriptWaiting = false;
  std::string ScriptWhere; ///< "script.json: step 3", for the errors of the update it waits for
  bool ScriptCancels = false;
  /// The next update starts cancelled (the script's "cancel": no race with its end).
  bool StartCancelled = false;
  bool ScriptAfterDrag =
    false; ///< the step waited for is "drag-r": release after the live update ///< the step waited
           ///< for is "cancel": a cancelled update is its aim
};

} // namespace studio
} // namespace pqmesh
