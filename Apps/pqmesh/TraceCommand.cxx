// pqmesh trace INPUT -o LINES [--sphere SPEC] [--epsilon E] [--spacing S] [--seeds POINTS]: an
// evenly spaced network of (relative) principal curvature lines (stage 4).
#include "Commands.h"

#include "vtkPQArrayNames.h"

#include "vtkPQConversion.h"

#include "Lines/CurvatureLineTracing.h"
#include "Relative/RelativeSphere.h"
#include "vtkPQCurvatureLineTracer.h"
#include "vtkPQRelativeSphere.h"
#include "vtkPQUmbilicDetector.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <sstream>

namespace pqmesh
{
namespace cli
{

namespace
{

struct TraceCommandOptions
{
  std::string Input;
  std::string Output;
  std::vector<std::string> Seeds;
  RelativeSphereOptionsForCli Sphere;
  CurvatureOptionsForCli Curvature;
  UmbilicOptionsForCli Umbilics;
  TraceOptionsForCli Trace;
};

int RunTrace(const TraceCommandOptions& options, const GlobalOptions& global)
{
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> inputs = PointListFiles(options.Seeds);
  inputs.insert(inputs.begin(), options.Input);
  CheckOutputPath(options.Output, inputs);
  const vtkSmartPointer<vtkPQRelativeSphere> sphere = options.Sphere.BuildIfGiven(global);
  vtkSmartPointer<vtkPolyData> seeds;
  if (!options.Seeds.empty())
  {
    seeds = ReadPointList(options.Seeds, "--seeds", true, global);
  }

  bool estimated = false;
  vtkSmartPointer<vtkPolyData> surface =
    SurfaceWithTensor(options.Input, options.Curvature, global, &estimated);
  if (sphere)
  {
    surface = WithRelativeCurvature(surface, sphere, options.Input, global);
  }
  auto tracer = vtkSmartPointer<vtkPQCurvatureLineTracer>::New();
  tracer->SetInputData(surface);
  if (options.Trace.Field != "smooth")
  {
    // The tensor field's umbilics seed the lines (the smooth field's singularities are found by
    // the tracer itself).
    auto detector = vtkSmartPointer<vtkPQUmbilicDetector>::New();
    detector->SetInputData(surface);
    detector->SetField(sphere ? vtkPQUmbilicDetector::RELATIVE : vtkPQUmbilicDetector::AUTOMATIC);
    options.Umbilics.Apply(detector);
    AttachProgressBar(detector, "umbilics", global);
    UpdateOrThrow(detector, options.Input, global);
    tracer->SetUmbilicsData(detector->GetOutput(0));
  }
  if (seeds)
  {
    tracer->SetSeedsData(seeds);
  }
  tracer->SetField(
    sphere ? vtkPQCurvatureLineTracer::RELATIVE : vtkPQCurvatureLineTracer::AUTOMATIC);
  options.Trace.Apply(tracer);
  AttachProgressBar(tracer, "lines", global);
  UpdateOrThrow(tracer, options.Input, global);
  WriteMesh(tracer->GetOutput(), options.Output, inputs);
  if (!global.Quiet)
  {
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    vtkPolyData* out = tracer->GetOutput();
    const std::string field = convert::FieldString(out->GetFieldData(), names::LineField);
    std::cout << "pqmesh trace (" << field << (sphere ? ", " + sphere->Describe() : std::string())
              << (estimated ? ", curvature " + options.Curvature.ChoiceSummary(surface)
                            : std::string())
              << "): " << LineSummary(out) << "; " << std::fixed << std::setprecision(2) << seconds
              << " s; wrote " << options.Output << "\n";
  }
  return kSuccess;
}

} // namespace

Command AddTraceCommand(CLI::App& app, const GlobalOptions& global)
{
  auto options = std::make_shared<TraceCommandOptions>();
  options->Sphere.Spec.clear(); // no --sphere: the input's own field
  CLI::App* sub = app.add_subcommand(
    "trace", "An evenly spaced network of curvature lines or relative curvature lines (stage 4)");
  sub
    ->add_option("INPUT", options->Input,
      "Surface: stage 1 or 2's output, or any mesh (then its curvature is estimated first)")
    ->required();
  sub->add_option("-o,--output", options->Output, "Output polylines (.vtp keeps the arrays)")
    ->required();
  AddPointsOption(sub, "--seeds", options->Seeds,
    "Seed points (repeatable): X,Y,Z or X,Y,Z,FAMILY (1, 2, 0 = both), or any mesh file "
    "whose points are them (a .vtp int point array Family picks the families)",
    true);
  options->Sphere.Register(sub, false);
  options->Trace.Register(sub);
  options->Umbilics.Register(sub);
  options->Curvature.Register(sub);
  return { sub, [options, &global] { return RunTrace(*options, global); } };
}

} // namespace cli
} // namespace pqmesh
