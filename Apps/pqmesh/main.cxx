// pqmesh: planar quad meshes from relative principal curvature lines (command line).
#include "CommandLine.h"
#include "CommandSupport.h"

#include "Support/Parallel.h"
#include "Support/Text.h"

#include <iostream>
#include <new>

int main(int argc, char** argv)
{
  using namespace pqmesh::cli;
  CLI::App app("pqmesh: planar quad meshes from relative principal curvature lines", "pqmesh");
  ProgramOptions options;
  const std::vector<Command> commands = BuildCommandLine(app, options);
  const GlobalOptions& global = options.Global;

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
  pqmesh::SetThreadCount(options.Threads);
  try
  {
    for (const Command& command : commands)
    {
      if (command.Parser->parsed())
      {
        RefuseToOverwriteInputs(*command.Parser);
        return command.Run();
      }
    }
    return kUsage;
  }
  catch (const CommandError& error)
  {
    // Messages quote file names and bytes from files: no control character reaches the terminal.
    std::cerr << "pqmesh: " << pqmesh::WithoutControlCharacters(error.what()) << "\n";
    return error.Code;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "pqmesh: out of memory\n";
    return kFailure;
  }
  catch (const std::exception& error)
  {
    std::cerr << "pqmesh: internal error: " << pqmesh::WithoutControlCharacters(error.what())
              << "\n";
    return kFailure;
  }
}
