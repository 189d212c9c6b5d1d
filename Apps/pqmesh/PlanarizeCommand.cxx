// pqmesh planarize QUADS --reference INPUT -o OUT [--tolerance T] [--fix none|corners|boundary]
// [--solver sqp|penalty] [--w-close W] [--w-fair W]: PQ perturbation (stage 6).
#include "Commands.h"

#include "vtkPQArrayNames.h"

#include "Support/ProcessMemory.h"

#include "vtkPQPlanarizer.h"

#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace pqmesh
{
namespace cli
{

namespace
{

struct PlanarizeCommandOptions
{
  std::string Quads;
  std::string Reference;
  std::string Output;
  PlanarizeOptionsForCli Planarize;
};

int RunPlanarize(const PlanarizeCommandOptions& options, const GlobalOptions& global)
{
  const auto start = std::chrono::steady_clock::now();
  // Stage 6's factorisations reuse freed memory instead of mapping it afresh
  // (planarization.md: a sixth of the time at 100k quads).
  pqmesh::RetainFreedMemory();
  const std::vector<std::string> inputs = { options.Quads, options.Reference };
  CheckOutputPath(options.Output, inputs);
  const ReadResult quads = ReadMesh(options.Quads, global);
  const ReadResult reference = ReadMesh(options.Reference, global);
  if (quads.Mesh->GetNumberOfPolys() == 0)
  {
    throw CommandError(kBadInput, options.Quads + ": has no polygons to planarize");
  }
  auto planarizer = vtkSmartPointer<vtkPQPlanarizer>::New();
  planarizer->SetInputData(quads.Mesh);
  planarizer->SetReferenceData(reference.Mesh);
  options.Planarize.Apply(planarizer);
  AttachProgressBar(planarizer, "pq", global);
  UpdateOrThrow(planarizer, options.Quads + " near " + options.Reference, global);
  WriteMesh(planarizer->GetOutput(), options.Output, inputs);
  if (!global.Quiet)
  {
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "pqmesh planarize: " << PlanarizeSummary(planarizer->GetOutput()) << "; "
              << std::fixed << std::setprecision(2) << seconds << " s; wrote " << options.Output
              << "\n";
  }
  return kSuccess;
}

} // namespace

Command AddPlanarizeCommand(CLI::App& app, const GlobalOptions& global)
{
  auto options = std::make_shared<PlanarizeCommandOptions>();
  CLI::App* sub = app.add_subcommand(
    "planarize", "Move a quad-dominant mesh's vertices until its faces are planar (stage 6)");
  sub->add_option("QUADS", options->Quads, "The polygon mesh (pqmesh extract's output)")
    ->required();
  sub->add_option("--reference", options->Reference, "The surface to stay close to")->required();
  sub->add_option("-o,--output", options->Output, "Output PQ mesh (.vtp keeps the arrays)")
    ->required();
  options->Planarize.Register(sub);
  return { sub, [options, &global] { return RunPlanarize(*options, global); } };
}

} // namespace cli
} // namespace pqmesh
