// pqmesh parameterize INPUT -o OUT: the spectral conformal map of a disc-like surface into the
// plane, with its distortion (Documentation/fields.md).
#include "Commands.h"

#include "vtkPQArrayNames.h"

#include "vtkPQConformalParameterization.h"
#include "vtkPQMeshValidator.h"

#include <vtkPolyData.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace pqmesh
{
namespace cli
{
namespace
{

struct ParameterizeCommandOptions
{
  std::string Input;
  std::string Output;
  bool Plane = false;
  bool RepairOrientation = false;
};

int RunParameterize(const ParameterizeCommandOptions& options, const GlobalOptions& global)
{
  const auto start = std::chrono::steady_clock::now();
  CheckOutputPath(options.Output, { options.Input });
  const ReadResult read = ReadMesh(options.Input, global);
  auto validator = vtkSmartPointer<vtkPQMeshValidator>::New();
  validator->SetInputData(read.Mesh);
  validator->SetRepairOrientation(options.RepairOrientation);
  UpdateOrThrow(validator, options.Input, global);
  auto map = vtkSmartPointer<vtkPQConformalParameterization>::New();
  map->SetInputConnection(validator->GetOutputPort());
  map->SetOutputPlane(options.Plane);
  AttachProgressBar(map, "parameterize", global);
  UpdateOrThrow(map, options.Input, global);
  vtkPolyData* out = map->GetOutput();
  WriteMesh(out, options.Output, { options.Input });
  if (!global.Quiet)
  {
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "pqmesh parameterize: angle distortion mean " << std::setprecision(5)
              << FieldValue(out, names::MeanAngleDistortion) << " max "
              << FieldValue(out, names::MaximumAngleDistortion) << ", mean |log area ratio| "
              << std::setprecision(3) << FieldValue(out, names::MeanLogAreaDistortion) << ", "
              << static_cast<long long>(FieldValue(out, names::NumberOfFlippedFaces))
              << " flipped faces; " << std::fixed << std::setprecision(2) << seconds << " s; wrote "
              << options.Output << (options.Plane ? " (the plane)" : "") << "\n";
  }
  return kSuccess;
}

} // namespace

Command AddParameterizeCommand(CLI::App& app, const GlobalOptions& global)
{
  auto options = std::make_shared<ParameterizeCommandOptions>();
  CLI::App* sub = app.add_subcommand("parameterize",
    "The spectral conformal map of a disc-like surface into the plane, with its distortion "
    "(arrays ConformalCoordinates, AngleDistortion, AreaDistortion)");
  sub->add_option("INPUT", options->Input, "Input surface (.vtp .vtk .obj .ply .stl .off)")
    ->required();
  sub
    ->add_option(
      "-o,--output", options->Output, "Output mesh (.vtp keeps the arrays; .vtk .obj .ply)")
    ->required();
  sub->add_flag("--plane", options->Plane,
    "Write the parameter domain (points u, v, 0; the surface's as point data SurfacePoints)");
  sub->add_flag("--repair-orientation", options->RepairOrientation,
    "Re-orient faces that disagree with their neighbours instead of rejecting the input");
  return { sub, [options, &global] { return RunParameterize(*options, global); } };
}

} // namespace cli
} // namespace pqmesh
