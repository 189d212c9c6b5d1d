// libFuzzer target: pqmesh's whole command line (every command's options, their validators and
// callbacks) on arbitrary arguments. It must parse them or throw CLI::ParseError (a usage
// error, exit code 2), nothing else and never crash. Parsed commands are not run.
#include "CommandLine.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  // Arguments are separated by NUL bytes; at most 32 of 256 bytes each (longer is no different
  // to the parser, and keeps the runs fast).
  std::vector<std::string> arguments(1);
  for (std::size_t i = 0; i < size; ++i)
  {
    if (data[i] == 0)
    {
      if (arguments.size() == 32)
      {
        break;
      }
      arguments.emplace_back();
    }
    else if (arguments.back().size() < 256)
    {
      arguments.back().push_back(static_cast<char>(data[i]));
    }
  }
  CLI::App app("pqmesh: planar quad meshes from relative principal curvature lines", "pqmesh");
  pqmesh::cli::ProgramOptions options;
  const std::vector<pqmesh::cli::Command> commands = pqmesh::cli::BuildCommandLine(app, options);
  std::reverse(arguments.begin(), arguments.end()); // CLI11 takes the last argument first
  try
  {
    app.parse(arguments);
  }
  catch (const CLI::ParseError&)
  {
    // A usage error (or --help, --version): what the program reports with exit code 2 (0).
  }
  return 0;
}
