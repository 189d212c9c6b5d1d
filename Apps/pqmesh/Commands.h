// The pqmesh commands. Each registers itself with the command line parser and returns what runs
// it; a command is registered only when it is implemented.
#pragma once

#include "CommandSupport.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace pqmesh
{
namespace cli
{

struct Command
{
  CLI::App* Parser = nullptr;
  std::function<int()> Run;
};

/// pqmesh info MESH [--json]
Command AddInfoCommand(CLI::App& app, const GlobalOptions& global);

/// pqmesh run [INPUT] [-o DIR]
Command AddRunCommand(CLI::App& app, const GlobalOptions& global);

} // namespace cli
} // namespace pqmesh
