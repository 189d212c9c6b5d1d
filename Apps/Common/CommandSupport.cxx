#include "CommandSupport.h"

#include "vtkPQArrayNames.h"
#include "vtkPQErrorCode.h"
#include "vtkPQMeshReader.h"
#include "vtkPQMeshWriter.h"
#include "vtkPQMessageCollector.h"

#include "Support/Text.h"

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPolyData.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace pqmesh
{
namespace cli
{

namespace
{

class BriefOutputWindow : public vtkOutputWindow
{
public:
  static BriefOutputWindow* New();
  vtkTypeMacro(BriefOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (!Quiet)
    {
      std::cerr << vtkPQMessageCollector::StripDecoration(text) << "\n";
    }
  }
  void DisplayErrorText(const char* text) override
  {
    std::cerr << "pqmesh: error: " << vtkPQMessageCollector::StripDecoration(text) << "\n";
  }
  void DisplayWarningText(const char* text) override
  {
    if (!Quiet)
    {
      std::cerr << "pqmesh: warning: " << vtkPQMessageCollector::StripDecoration(text) << "\n";
    }
  }
  void DisplayGenericWarningText(const char* text) override { DisplayWarningText(text); }
  void DisplayDebugText(const char*) override {}
  bool Quiet = false;
};
vtkStandardNewMacro(BriefOutputWindow);

class ProgressBar : public vtkCommand
{
public:
  static ProgressBar* New() { return new ProgressBar; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    const auto now = std::chrono::steady_clock::now();
    if (event == vtkCommand::StartEvent)
    {
      Start = now;
      Shown = false;
      return;
    }
    if (event == vtkCommand::EndEvent)
    {
      if (Shown)
      {
        std::fprintf(stderr, "\r%-30s [%s] done\n", Label.c_str(), std::string(30, '#').c_str());
      }
      return;
    }
    if (std::chrono::duration<double>(now - Start).count() < 1.0)
    {
      return;
    }
    const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
    const int filled = static_cast<int>(30 * std::min(1.0, std::max(0.0, fraction)));
    std::fprintf(stderr, "\r%-30s [%s%s] %3d%%", Label.c_str(), std::string(filled, '#').c_str(),
      std::string(30 - filled, ' ').c_str(), static_cast<int>(100 * fraction));
    std::fflush(stderr);
    Shown = true;
  }
  std::string Label;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
  bool Shown = false;
};

} // namespace

namespace
{

volatile std::sig_atomic_t Interrupted = 0;

extern "C" void OnInterrupt(int signal)
{
  Interrupted = 1;
  std::signal(signal, SIG_DFL); // a second one ends the process
}

// Sets AbortExecute on the algorithm it observes once a signal has arrived: the core's progress
// callback (the filters' progress callback, vtkPQFilterSupport.h) then stops the computation.
class AbortOnInterrupt : public vtkCommand
{
public:
  static AbortOnInterrupt* New() { return new AbortOnInterrupt; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    if (Interrupted)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
};

} // namespace

void InstallInterruptHandler()
{
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  std::signal(SIGHUP, OnInterrupt); // a closed terminal: stop as cleanly as for SIGINT
  // A closed pipe on stdout (pqmesh run | head -1) is no reason to leave half a file: writes to
  // it fail instead, and the command goes on.
  std::signal(SIGPIPE, SIG_IGN);
}

void ThrowIfInterrupted()
{
  if (Interrupted)
  {
    throw CommandError(kInterrupted, "interrupted: nothing more was written");
  }
}

void InstallMessageHandler(const GlobalOptions& global)
{
  auto window = vtkSmartPointer<BriefOutputWindow>::New();
  window->Quiet = global.Quiet;
  vtkOutputWindow::SetInstance(window);
  // VTK 9.1 also logs every message through vtkLogger to stderr: once is enough.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

void UpdateOrThrow(vtkAlgorithm* algorithm, const std::string& subject, const GlobalOptions& global)
{
  ThrowIfInterrupted();
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  messages->Watch(algorithm);
  auto abort = vtkSmartPointer<AbortOnInterrupt>::New();
  const unsigned long observer = algorithm->AddObserver(vtkCommand::ProgressEvent, abort);
  algorithm->Update();
  algorithm->RemoveObserver(observer);
  algorithm->RemoveObserver(messages);
  algorithm->GetExecutive()->RemoveObserver(messages);
  ThrowIfInterrupted();
  if (!global.Quiet)
  {
    for (int i = 0; i < messages->GetNumberOfWarnings(); ++i)
    {
      std::cerr << "pqmesh: warning: "
                << WithoutControlCharacters(subject + ": " + messages->GetWarning(i)) << "\n";
    }
  }
  const unsigned long code = algorithm->GetErrorCode();
  if (messages->GetNumberOfErrors() > 0 || code != vtkErrorCode::NoError)
  {
    std::string text = messages->GetNumberOfErrors() > 0 ? messages->GetErrorText() : "failed";
    // Readers name the file themselves.
    if (text.compare(0, subject.size() + 2, subject + ": ") == 0)
    {
      text.erase(0, subject.size() + 2);
    }
    const int exit = code == vtkPQErrorCode::NumericalError
                       ? kNumerical
                       : (code == vtkPQErrorCode::CancelledError ? kFailure : kBadInput);
    throw CommandError(exit, subject + ": " + text);
  }
}

ReadResult ReadMesh(const std::string& path, const GlobalOptions& global)
{
  if (path.empty())
  {
    throw CommandError(kUsage, "an input file name is empty ('')");
  }
  auto reader = vtkSmartPointer<vtkPQMeshReader>::New();
  reader->SetFileName(path.c_str());
  AttachProgressBar(reader, "reading " + std::filesystem::path(path).filename().string(), global);
  UpdateOrThrow(reader, path, global);
  ReadResult result;
  result.Mesh = vtkSmartPointer<vtkPolyData>::New();
  result.Mesh->ShallowCopy(reader->GetOutput());
  result.Format = reader->GetFormat();
  result.MergedPoints = reader->GetNumberOfMergedPoints();
  return result;
}

void RefuseToOverwrite(const std::string& output, const std::vector<std::string>& inputs)
{
  std::error_code error;
  for (const std::string& input : inputs)
  {
    if (!input.empty() && std::filesystem::exists(output, error) &&
        std::filesystem::equivalent(input, output, error))
    {
      throw CommandError(kUsage, output + ": refusing to overwrite the input file");
    }
  }
}

bool IsOutputOption(const std::string& longName)
{
  return longName == "--output" || longName == "--regions";
}

std::vector<std::pair<std::string, std::string>> InputFilesOf(const CLI::App& command)
{
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> files;
  auto add = [&files](const std::string& path, const std::string& option)
  {
    std::error_code error;
    if (!path.empty() && fs::is_regular_file(path, error))
    {
      files.emplace_back(path, option);
    }
  };
  for (const CLI::Option* option : command.get_options())
  {
    const std::string name = option->get_name();
    if (IsOutputOption(option->get_lnames().empty() ? "" : "--" + option->get_lnames()[0]))
    {
      continue;
    }
    for (const std::string& value : option->results())
    {
      add(value, name);
      // KIND:PATH, also as a term of a sum (sum:W1*mesh:A.vtp+W2*sh:B.json).
      for (std::size_t colon = value.find(':'); colon != std::string::npos;
           colon = value.find(':', colon + 1))
      {
        const std::size_t end = value.find_first_of("+,", colon + 1);
        add(value.substr(colon + 1, end == std::string::npos ? std::string::npos : end - colon - 1),
          name);
      }
    }
  }
  return files;
}

void RefuseToOverwriteInputs(const CLI::App& command, std::vector<std::string> outputs)
{
  namespace fs = std::filesystem;
  if (outputs.empty())
  {
    for (const CLI::Option* option : command.get_options())
    {
      if (!option->get_lnames().empty() && IsOutputOption("--" + option->get_lnames()[0]))
      {
        outputs.insert(outputs.end(), option->results().begin(), option->results().end());
      }
    }
  }
  const auto inputs = InputFilesOf(command);
  for (const std::string& output : outputs)
  {
    std::error_code error;
    if (!fs::exists(output, error))
    {
      continue;
    }
    for (const auto& [input, option] : inputs)
    {
      if (fs::equivalent(input, output, error))
      {
        throw CommandError(
          kUsage, output + ": refusing to overwrite the input file that " + option + " names");
      }
    }
  }
}

double FieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetComponent(0, 0) : 0.0;
}

std::string FabricationSummary(vtkPolyData* mesh)
{
  std::ostringstream out;
  out << std::setprecision(3) << ", irregular vertices "
      << static_cast<long long>(FieldValue(mesh, names::NumberOfIrregularVertices))
      << ", corner angles min " << FieldValue(mesh, names::MinCornerAngle) << "° (p1 "
      << FieldValue(mesh, names::CornerAngleP1) << "°), edge ratio max "
      << FieldValue(mesh, names::MaxEdgeRatio) << ", area p95/p5 "
      << FieldValue(mesh, names::AreaSpread);
  return out.str();
}

void CheckOutputPath(const std::string& path, const std::vector<std::string>& inputs)
{
  if (path.empty())
  {
    throw CommandError(kUsage, "the output file name is empty ('')");
  }
  RefuseToOverwrite(path, inputs);
  if (vtkPQMeshWriter::GetFormatForFileName(path).empty())
  {
    throw CommandError(kUsage, path + ": unknown output type (pqmesh writes .vtp .vtk .obj .ply)");
  }
}

void WriteMesh(vtkPolyData* mesh, const std::string& path, const std::vector<std::string>& inputs)
{
  ThrowIfInterrupted();
  CheckOutputPath(path, inputs);
  auto writer = vtkSmartPointer<vtkPQMeshWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetInputData(mesh);
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  messages->Watch(writer);
  // A signal during the write: the writer's last progress report aborts it before the file
  // replaces the target.
  writer->AddObserver(vtkCommand::ProgressEvent, vtkSmartPointer<AbortOnInterrupt>::New());
  const int written = writer->Write();
  ThrowIfInterrupted();
  if (!written)
  {
    std::string text = messages->GetErrorText();
    if (text.compare(0, path.size() + 2, path + ": ") == 0)
    {
      text.erase(0, path.size() + 2);
    }
    throw CommandError(kFailure, path + ": " + (text.empty() ? "cannot write the file" : text));
  }
}

void AttachProgressBar(
  vtkAlgorithm* algorithm, const std::string& label, const GlobalOptions& global)
{
  if (global.Quiet || !::isatty(STDERR_FILENO))
  {
    return;
  }
  auto bar = vtkSmartPointer<ProgressBar>::New();
  bar->Label = label;
  algorithm->AddObserver(vtkCommand::StartEvent, bar);
  algorithm->AddObserver(vtkCommand::ProgressEvent, bar);
  algorithm->AddObserver(vtkCommand::EndEvent, bar);
}

} // namespace cli
} // namespace pqmesh
