// pqmesh curvature INPUT -o OUT: per-vertex curvature tensors (stage 1).
#include "Commands.h"

#include "vtkPQArrayNames.h"

#include "vtkPQCurvatureTensor.h"
#include "vtkPQMeshValidator.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <chrono>
#include <iomanip>
#include <iostream>

namespace pqmesh
{
namespace cli
{

namespace
{

struct CurvatureCommandOptions
{
  std::string Input;
  std::string Output;
  bool RepairOrientation = false;
  CurvatureOptionsForCli Curvature;
};

int RunCurvature(const CurvatureCommandOptions& options, const GlobalOptions& global)
{
  const auto start = std::chrono::steady_clock::now();
  const ReadResult read = ReadMesh(options.Input, global);
  auto validator = vtkSmartPointer<vtkPQMeshValidator>::New();
  validator->SetInputData(read.Mesh);
  validator->SetRepairOrientation(options.RepairOrientation);
  UpdateOrThrow(validator, options.Input, global);
  auto curvature = vtkSmartPointer<vtkPQCurvatureTensor>::New();
  curvature->SetInputConnection(validator->GetOutputPort());
  options.Curvature.Apply(curvature);
  AttachProgressBar(curvature, "curvature", global);
  UpdateOrThrow(curvature, options.Input, global);
  WriteMesh(curvature->GetOutput(), options.Output, { options.Input });
  if (!global.Quiet)
  {
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "pqmesh curvature (" << options.Curvature.ChoiceSummary(curvature->GetOutput())
              << "): " << CurvatureSummary(curvature->GetOutput()) << "; " << std::fixed
              << std::setprecision(2) << seconds << " s; wrote " << options.Output << "\n";
  }
  return kSuccess;
}

} // namespace

Command AddCurvatureCommand(CLI::App& app, const GlobalOptions& global)
{
  auto options = std::make_shared<CurvatureCommandOptions>();
  CLI::App* sub =
    app.add_subcommand("curvature", "Estimate per-vertex normals, principal curvatures and "
                                    "directions (arrays of Documentation/conventions.md)");
  sub->add_option("INPUT", options->Input, "Input surface (.vtp .vtk .obj .ply .stl .off)")
    ->required();
  sub
    ->add_option(
      "-o,--output", options->Output, "Output mesh (.vtp keeps the arrays; .vtk .obj .ply)")
    ->required();
  sub->add_flag("--repair-orientation", options->RepairOrientation,
    "Re-orient faces that disagree with their neighbours instead of rejecting the input");
  options->Curvature.Register(sub);
  return { sub, [options, &global] { return RunCurvature(*options, global); } };
}

} // namespace cli
} // namespace pqmesh
