#include "CommandLine.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace pqmesh
{
namespace cli
{

std::vector<Command> BuildCommandLine(CLI::App& app, ProgramOptions& options)
{
  app.add_flag("-q,--quiet", options.Global.Quiet, "Print nothing but errors");
  app
    .add_option(
      "--threads", options.Threads, "Threads to use (0: all); results do not depend on it")
    ->check(CLI::Range(0, 4096));
  app.set_version_flag("--version", std::string("pqmesh ") + PQMESH_VERSION);
  app.require_subcommand(1, 1);
  app.footer("Exit codes: 0 success, 2 usage error, 3 bad input (the message names the file and\n"
             "the defect), 4 numerical failure, 1 other failures (e.g. no display to render).\n"
             "Per-command help: pqmesh COMMAND --help. Manual: Documentation/cli.md");
  // The commands (Documentation/cli.md), each registered here once it is implemented.
  GlobalOptions& global = options.Global;
  std::vector<Command> commands{
    AddInfoCommand(app, global),
    AddCurvatureCommand(app, global),
    AddRelativeCommand(app, global),
    AddSphereCommand(app, global),
    AddUmbilicsCommand(app, global),
    AddTraceCommand(app, global),
    AddExtractCommand(app, global),
    AddPlanarizeCommand(app, global),
    AddParameterizeCommand(app, global),
    AddRenderCommand(app, global),
    AddRunCommand(app, global),
  };
  RequireFiniteNumbers(&app);
  return commands;
}

} // namespace cli
} // namespace pqmesh
