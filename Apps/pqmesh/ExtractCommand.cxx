// pqmesh extract INPUT LINES -o QUADS [--umbilics FILE] [--split-ngons]: the quad-dominant mesh
// of a curvature line network (stage 5).
#include "Commands.h"

#include "vtkPQArrayNames.h"

#include "vtkPQQuadExtractor.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <chrono>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace pqmesh
{
namespace cli
{

namespace
{

struct ExtractCommandOptions
{
  std::string Input;
  std::string Lines;
  std::string Umbilics;
  std::string Output;
  ExtractOptionsForCli Extract;
};

int RunExtract(const ExtractCommandOptions& options, const GlobalOptions& global)
{
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> inputs = { options.Input, options.Lines };
  if (!options.Umbilics.empty())
  {
    inputs.push_back(options.Umbilics);
  }
  CheckOutputPath(options.Output, inputs);
  const ReadResult surface = ReadMesh(options.Input, global);
  const ReadResult lines = ReadMesh(options.Lines, global);
  if (lines.Mesh->GetNumberOfLines() == 0)
  {
    throw CommandError(kBadInput, options.Lines + ": has no polylines (pqmesh trace's output)");
  }
  auto extractor = vtkSmartPointer<vtkPQQuadExtractor>::New();
  extractor->SetInputData(surface.Mesh);
  extractor->SetLinesData(lines.Mesh);
  if (!options.Umbilics.empty())
  {
    extractor->SetUmbilicsData(ReadMesh(options.Umbilics, global).Mesh);
  }
  options.Extract.Apply(extractor);
  AttachProgressBar(extractor, "quads", global);
  UpdateOrThrow(extractor, options.Input + " with " + options.Lines, global);
  WriteMesh(extractor->GetOutput(), options.Output, inputs);
  if (!global.Quiet)
  {
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "pqmesh extract: " << QuadSummary(extractor->GetOutput()) << "; " << std::fixed
              << std::setprecision(2) << seconds << " s; wrote " << options.Output << "\n";
  }
  return kSuccess;
}

} // namespace

Command AddExtractCommand(CLI::App& app, const GlobalOptions& global)
{
  auto options = std::make_shared<ExtractCommandOptions>();
  CLI::App* sub = app.add_subcommand(
    "extract", "The quad-dominant polygon mesh of a curvature line network (stage 5)");
  sub->add_option("INPUT", options->Input, "The surface the lines were traced on")->required();
  sub->add_option("LINES", options->Lines, "pqmesh trace's output (.vtp)")->required();
  sub->add_option("-o,--output", options->Output, "Output quad mesh (.vtp keeps the arrays)")
    ->required();
  sub->add_option("--umbilics", options->Umbilics,
    "pqmesh umbilics' output (.vtp), for umbilics no separatrix line starts at");
  options->Extract.Register(sub);
  return { sub, [options, &global] { return RunExtract(*options, global); } };
}

} // namespace cli
} // namespace pqmesh
