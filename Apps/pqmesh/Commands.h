// The pqmesh commands. Each registers itself with the command line parser and returns what runs
// it; a command is registered only when it is implemented.
#pragma once

#include "CommandSupport.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

class vtkPQCurvatureTensor;
class vtkPolyData;

namespace pqmesh
{
namespace cli
{

/// The curvature stage's options, shared by `pqmesh curvature` and `pqmesh run`.
struct CurvatureOptionsForCli
{
  std::string Method = "jet";
  double Radius = 0;
  double RadiusFactor = 3;
  std::string Domain = "patch";
  int PatchDegree = 3;
  int Scales = 1;
  double ScaleRatio = 1.4142135623730951;
  double Confidence = 2;
  int Degree = 3;
  int Rings = 2;
  int Smooth = 0;

  void Register(CLI::App* sub);
  void Apply(vtkPQCurvatureTensor* filter) const;
};

/// "k1 in [.., ..], k2 in [.., ..], N of M vertices invalid" from vtkPQCurvatureTensor's output.
std::string CurvatureSummary(vtkPolyData* surface);

struct Command
{
  CLI::App* Parser = nullptr;
  std::function<int()> Run;
};

/// pqmesh info MESH [--json]
Command AddInfoCommand(CLI::App& app, const GlobalOptions& global);

/// pqmesh curvature INPUT -o OUT [--method jet|face|ii] ...
Command AddCurvatureCommand(CLI::App& app, const GlobalOptions& global);

/// pqmesh run [INPUT] [-o DIR]
Command AddRunCommand(CLI::App& app, const GlobalOptions& global);

} // namespace cli
} // namespace pqmesh
