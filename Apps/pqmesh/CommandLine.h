// The whole pqmesh command line: the program's options and every command, registered on one
// CLI11 app. main() parses and runs; the command-line fuzzer (Testing/Fuzz) parses only.
#pragma once

#include "Commands.h"

#include <vector>

namespace pqmesh
{
namespace cli
{

/// The options of the program itself (the global ones, `--threads`, `--version`).
struct ProgramOptions
{
  GlobalOptions Global;
  int Threads = 0;
};

/// Sets up `app` as `pqmesh` (options, footer, one required command) and registers every
/// implemented command; `options` must outlive `app` and the returned commands.
std::vector<Command> BuildCommandLine(CLI::App& app, ProgramOptions& options);

} // namespace cli
} // namespace pqmesh
