// pqmesh-studio, the scripted mode: a JSON array of steps run one after the other.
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
        // Starts an update that is cancelled from its start (what the Cancel button does, without
        // the race against an update that might end before the button is pressed): the worker
        // stops at its first progress report.
        ScriptWaiting = true;
        ScriptCancels = true;
        StartCancelled = true;
        Apply();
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
