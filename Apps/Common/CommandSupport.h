// What every pqmesh command shares: exit codes, errors, reading and writing meshes, progress.
#pragma once

#include <vtkSmartPointer.h>

#include <stdexcept>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace CLI
{
class App;
}

namespace pqmesh
{
namespace cli
{

/// The exit codes (Documentation/cli.md).
enum ExitCode : int
{
  kSuccess = 0,
  kFailure = 1, ///< an environment or internal failure (no display to render, disk full)
  kUsage = 2,
  kBadInput = 3,
  kNumerical = 4,
  kInterrupted = 130, ///< SIGINT or SIGTERM (128 + the signal number of SIGINT, as shells do)
};

/// Catches SIGINT and SIGTERM: the running stage is cancelled at its next progress report, no
/// output file is left, and the command exits with kInterrupted. A second signal ends the
/// process at once (the default action is restored by the first).
void InstallInterruptHandler();

/// Throws CommandError(kInterrupted) once a signal has arrived.
void ThrowIfInterrupted();

/// A failure a command reports: a message that names the file and the defect, and the exit code.
class CommandError : public std::runtime_error
{
public:
  CommandError(int code, const std::string& message)
    : std::runtime_error(message)
    , Code(code)
  {
  }
  int Code;
};

/// Options every command has.
struct GlobalOptions
{
  bool Quiet = false;
};

/// Routes VTK's messages that no observer took to stderr as "pqmesh: warning: ..." lines
/// instead of VTK's multi-line reports (nothing when quiet).
void InstallMessageHandler(const GlobalOptions& global);

/// Runs `algorithm->Update()`. Its errors become a CommandError naming `subject` (exit code from
/// the algorithm's error code: bad input 3, numerical failure 4); its warnings are printed.
void UpdateOrThrow(
  vtkAlgorithm* algorithm, const std::string& subject, const GlobalOptions& global);

struct ReadResult
{
  vtkSmartPointer<vtkPolyData> Mesh;
  std::string Format;
  long long MergedPoints = 0;
};

/// Reads a mesh (format by extension); a file that cannot be read is a CommandError(kBadInput).
ReadResult ReadMesh(const std::string& path, const GlobalOptions& global);

/// Throws CommandError(kUsage) if `output` is the same file as one of `inputs`.
void RefuseToOverwrite(const std::string& output, const std::vector<std::string>& inputs);

/// The options that name a command's output files (their values are outputs, not inputs).
bool IsOutputOption(const std::string& longName);

/// The files the values of `command`'s options and arguments name (the outputs' options left
/// out): every value that is an existing file, and the PATH of every KIND:PATH in a value
/// (`mesh:R.vtp`, `sh:R.json`, also inside a sum), each with the option naming it.
std::vector<std::pair<std::string, std::string>> InputFilesOf(const CLI::App& command);

/// Throws CommandError(kUsage) naming the file and the option if a path of `outputs` is a file
/// an option of `command` reads (InputFilesOf): checked before any work starts, so that no
/// command overwrites its input, whichever option names it (Documentation/cli.md). Without
/// `outputs`, the values of the output options are checked.
void RefuseToOverwriteInputs(const CLI::App& command, std::vector<std::string> outputs = {});

/// The first value of the field-data array `name` of `data`; 0 when there is none.
double FieldValue(vtkPolyData* data, const char* name);

/// ", irregular vertices N, corner angles min A° (p1 B°), edge ratio max R, area p95/p5 S":
/// what a fabricator sees of a stage-5 or stage-6 mesh, from its field data.
std::string FabricationSummary(vtkPolyData* mesh);

/// Throws CommandError(kUsage) if `path` is one of `inputs` or has no output format: checked
/// before the work, when a command writes several files.
void CheckOutputPath(const std::string& path, const std::vector<std::string>& inputs);

/// Writes `mesh` to `path` atomically, in the format its extension names.
void WriteMesh(vtkPolyData* mesh, const std::string& path, const std::vector<std::string>& inputs);

/// Shows a progress bar on stderr (when it is a terminal) for work that lasts over a second.
void AttachProgressBar(
  vtkAlgorithm* algorithm, const std::string& label, const GlobalOptions& global);

} // namespace cli
} // namespace pqmesh
