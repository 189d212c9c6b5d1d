// pqmesh umbilics INPUT -o OUT [--sphere SPEC]: umbilic points, their type, index and
// separatrices, and umbilic regions (stage 3).
#include "Commands.h"

#include "vtkPQArrayNames.h"

#include "vtkPQConversion.h"

#include "Relative/RelativeSphere.h"
#include "vtkPQRelativeSphere.h"
#include "vtkPQUmbilicDetector.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace pqmesh
{
namespace cli
{

namespace
{

struct UmbilicsCommandOptions
{
  std::string Input;
  std::string Output;
  std::string Regions;
  std::vector<std::string> Manual;
  RelativeSphereOptionsForCli Sphere;
  CurvatureOptionsForCli Curvature;
  UmbilicOptionsForCli Umbilics;
};

int RunUmbilics(const UmbilicsCommandOptions& options, const GlobalOptions& global)
{
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> inputs = PointListFiles(options.Manual);
  inputs.insert(inputs.begin(), options.Input);
  CheckOutputPath(options.Output, inputs);
  if (!options.Regions.empty())
  {
    CheckOutputPath(options.Regions, inputs);
    std::error_code error;
    const auto canonical = [&error](const std::string& path)
    { return std::filesystem::weakly_canonical(std::filesystem::absolute(path), error); };
    if (canonical(options.Regions) == canonical(options.Output))
    {
      throw CommandError(kUsage, "--regions must name another file than -o");
    }
  }
  // With --sphere, relative umbilics; without, the input's relative field if it has one, else
  // the classical umbilics.
  const vtkSmartPointer<vtkPQRelativeSphere> sphere = options.Sphere.BuildIfGiven(global);
  vtkSmartPointer<vtkPolyData> manual;
  if (!options.Manual.empty())
  {
    manual = ReadPointList(options.Manual, "--manual", false, global);
  }

  bool estimated = false;
  vtkSmartPointer<vtkPolyData> surface =
    SurfaceWithTensor(options.Input, options.Curvature, global, &estimated);
  auto detector = vtkSmartPointer<vtkPQUmbilicDetector>::New();
  if (sphere)
  {
    detector->SetInputData(WithRelativeCurvature(surface, sphere, options.Input, global));
    detector->SetField(vtkPQUmbilicDetector::RELATIVE);
  }
  else
  {
    detector->SetInputData(surface);
  }
  if (manual)
  {
    detector->SetManualUmbilicsData(manual);
  }
  options.Umbilics.Apply(detector);
  AttachProgressBar(detector, "umbilics", global);
  UpdateOrThrow(detector, options.Input, global);
  std::vector<std::string> written = { options.Output };
  WriteMesh(detector->GetOutput(0), options.Output, inputs);
  if (!options.Regions.empty())
  {
    try
    {
      WriteMesh(detector->GetOutput(1), options.Regions, inputs);
    }
    catch (const CommandError&)
    {
      std::error_code error;
      std::filesystem::remove(options.Output, error); // no half of the result
      throw;
    }
    written.push_back(options.Regions);
  }
  if (!global.Quiet)
  {
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    vtkPolyData* out = detector->GetOutput(0);
    const std::string field = convert::FieldString(out->GetFieldData(), names::UmbilicField);
    std::cout << "pqmesh umbilics (" << field
              << (sphere ? ", " + sphere->Describe() : std::string())
              << (estimated ? ", curvature " + options.Curvature.ChoiceSummary(surface)
                            : std::string())
              << "): " << UmbilicSummary(out) << "; " << std::fixed << std::setprecision(2)
              << seconds << " s; wrote";
    for (const std::string& file : written)
    {
      std::cout << " " << file;
    }
    std::cout << "\n";
  }
  return kSuccess;
}

} // namespace

Command AddUmbilicsCommand(CLI::App& app, const GlobalOptions& global)
{
  auto options = std::make_shared<UmbilicsCommandOptions>();
  options->Sphere.Spec.clear(); // no --sphere: the input's own field
  CLI::App* sub = app.add_subcommand("umbilics",
    "Umbilic points (type, index, separatrices) and umbilic regions of the curvature or the "
    "relative curvature (stage 3)");
  sub
    ->add_option("INPUT", options->Input,
      "Surface: stage 1 or 2's output, or any mesh (then its curvature is estimated first)")
    ->required();
  sub->add_option("-o,--output", options->Output, "Output points (.vtp keeps the arrays)")
    ->required();
  sub->add_option("--regions", options->Regions,
    "Also write the umbilic regions (the faces in them, cell data RegionId, FaceId)");
  AddPointsOption(sub, "--manual", options->Manual,
    "Umbilics to add by hand (thesis remark 6.4; repeatable): X,Y,Z, or any mesh file whose "
    "points are them");
  options->Sphere.Register(sub, false);
  options->Umbilics.Register(sub);
  options->Curvature.Register(sub);
  return { sub, [options, &global] { return RunUmbilics(*options, global); } };
}

} // namespace cli
} // namespace pqmesh
