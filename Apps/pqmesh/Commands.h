// The pqmesh commands. Each registers itself with the command line parser and returns what runs
// it; a command is registered only when it is implemented.
#pragma once

#include "StageOptions.h"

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

/// pqmesh parameterize INPUT -o OUT [--plane]
Command AddParameterizeCommand(CLI::App& app, const GlobalOptions& global);

/// pqmesh info MESH [--json]
Command AddInfoCommand(CLI::App& app, const GlobalOptions& global);

/// pqmesh curvature INPUT -o OUT [--method jet|face|ii] ...
Command AddCurvatureCommand(CLI::App& app, const GlobalOptions& global);

/// pqmesh relative INPUT -o OUT --sphere SPEC ...
Command AddRelativeCommand(CLI::App& app, const GlobalOptions& global);
/// pqmesh sphere SPEC -o R.vtp|R.json
Command AddSphereCommand(CLI::App& app, const GlobalOptions& global);
/// pqmesh umbilics INPUT -o OUT [--sphere SPEC] ...
Command AddUmbilicsCommand(CLI::App& app, const GlobalOptions& global);
/// pqmesh trace INPUT -o LINES [--sphere SPEC] ...
Command AddTraceCommand(CLI::App& app, const GlobalOptions& global);
/// pqmesh extract INPUT LINES -o QUADS [--split-ngons] ...
Command AddExtractCommand(CLI::App& app, const GlobalOptions& global);
/// pqmesh planarize QUADS --reference INPUT -o OUT [--solver sqp|penalty] ...
Command AddPlanarizeCommand(CLI::App& app, const GlobalOptions& global);

/// pqmesh render VIEW [VIEW ...] -o IMAGE.png [--glyphs principal|relative] ...
Command AddRenderCommand(CLI::App& app, const GlobalOptions& global);

/// pqmesh run [INPUT] [-o DIR]
Command AddRunCommand(CLI::App& app, const GlobalOptions& global);

} // namespace cli
} // namespace pqmesh
