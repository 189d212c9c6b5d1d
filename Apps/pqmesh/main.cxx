// pqmesh: planar quad meshes from relative principal curvature lines (command line).
#include "Commands.h"

#include "Parallel.h"

#include <iostream>
#include <new>

int main(int argc, char** argv)
{
  using namespace pqmesh::cli;
  CLI::App app("pqmesh: planar quad meshes from relative principal curvature lines", "pqmesh");
  GlobalOptions global;
  app.add_flag("-q,--quiet", global.Quiet, "Print nothing but errors");
  int threads = 0;
  app.add_option("--threads", threads, "Threads to use (0: all); results do not depend on it")
    ->check(CLI::Range(0, 4096));
  app.set_version_flag("--version", std::string("pqmesh ") + PQMESH_VERSION);
  app.require_subcommand(1, 1);
  app.footer("Exit codes: 0 success, 2 usage error, 3 bad input (the message names the file and\n"
             "the defect), 4 numerical failure, 1 other failures (e.g. no display to render).\n"
             "Per-command help: pqmesh COMMAND --help. Manual: Documentation/cli.md");

  // DESIGN.md's commands, each registered here once it is implemented.
  const std::vector<Command> commands = {
    AddInfoCommand(app, global),
    AddCurvatureCommand(app, global),
    AddRelativeCommand(app, global),
    AddSphereCommand(app, global),
    AddUmbilicsCommand(app, global),
    AddTraceCommand(app, global),
    AddExtractCommand(app, global),
    AddPlanarizeCommand(app, global),
    AddRenderCommand(app, global),
    AddRunCommand(app, global),
  };

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& error)
  {
    const int code = app.exit(error);
    return code == 0 ? kSuccess : kUsage;
  }
  InstallMessageHandler(global);
  InstallInterruptHandler();
  pqmesh::SetThreadCount(threads);
  try
  {
    for (const Command& command : commands)
    {
      if (command.Parser->parsed())
      {
        return command.Run();
      }
    }
    return kUsage;
  }
  catch (const CommandError& error)
  {
    std::cerr << "pqmesh: " << error.what() << "\n";
    return error.Code;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "pqmesh: out of memory\n";
    return kFailure;
  }
  catch (const std::exception& error)
  {
    std::cerr << "pqmesh: internal error: " << error.what() << "\n";
    return kFailure;
  }
}
