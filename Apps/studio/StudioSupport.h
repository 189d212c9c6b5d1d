// What pqmesh-studio's parts share (internal to Apps/studio): the window (StudioWindow.cxx), the
// pipeline runner (StudioRunner.cxx), the views (StudioLayers.cxx) and the scripted mode
// (StudioScript.cxx).
#pragma once

#include "StudioWindow.h"

#include <Eigen/Core>

#include <string>
#include <vector>

class QVTKOpenGLNativeWidget;
class QWidget;
class vtkGenericOpenGLRenderWindow;
class vtkPQScene;
class vtkRenderer;

namespace CLI
{
class App;
class Option;
}

namespace pqmesh
{
namespace studio
{

/// The options of `parser` in the group `group` (run's stage groups, Pipeline.h), or for an
/// empty `group` those in none of them (but those that only concern `pqmesh run`'s files).
std::vector<CLI::Option*> OptionsOf(CLI::App& parser, const std::string& group);

/// Seconds on a steady clock.
double Now();

/// Runs in a worker thread: the only place the pipeline's filters execute. Copies only the
/// outputs that changed into `cache`, and keeps each stage's last computation time.
PipelineOutcome UpdatePipeline(cli::Pipeline& engine, const cli::RunOptions& options,
  cli::Pipeline::Stage last, cli::GlobalOptions global, const std::atomic<bool>& cancel,
  OutputCache& cache);

/// A VTK view widget with a window and a white renderer of its own.
QVTKOpenGLNativeWidget* NewView(QWidget* parent,
  vtkSmartPointer<vtkGenericOpenGLRenderWindow>& window, vtkSmartPointer<vtkRenderer>& renderer);

/// R's rotation as the --sphere-rotate text "RX,RY,RZ" gives it (identity when empty).
Eigen::Matrix3d RotationOf(const std::string& text);

/// The POINTS options and what a pick adds to each.
struct PointKind
{
  StudioWindow::PickMode Mode;
  const char* Key;   ///< run's option, as a config key
  int Family;        ///< the seed's family (-1: not a seed)
  const char* Title; ///< in the Points panel's choice
  const char* Name;  ///< in scripts ("pick")
};
inline const PointKind kPointKinds[] = {
  { StudioWindow::PickMode::None, "", -1, "Click: turn the camera only", "none" },
  { StudioWindow::PickMode::Seed, "seeds", 0, "Click: add a seed (both families)", "seed" },
  { StudioWindow::PickMode::Seed1, "seeds", 1, "Click: add a seed of family 1", "seed-1" },
  { StudioWindow::PickMode::Seed2, "seeds", 2, "Click: add a seed of family 2", "seed-2" },
  { StudioWindow::PickMode::ManualUmbilic, "manual-umbilics", -1, "Click: add an umbilic by hand",
    "umbilic" },
  { StudioWindow::PickMode::Prescribe, "prescribe", -1,
    "Click: prescribe a relative umbilic (R is made for them)", "prescribe" },
};
inline const char* const kPointKeys[] = { "seeds", "manual-umbilics", "prescribe" };

inline const PointKind& KindOf(StudioWindow::PickMode mode)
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

/// `value` with `digits` decimals, and in scientific notation with one.
std::string Fixed(double value, int digits);
std::string Scientific(double value);

/// Writes `scene` to `path`; its errors are a CommandError.
void WriteScene(vtkPQScene* scene, const std::string& path);

} // namespace studio
} // namespace pqmesh
