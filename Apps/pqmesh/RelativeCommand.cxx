// pqmesh relative INPUT -o OUT --sphere SPEC: relative curvature tensors (stage 2), and
// pqmesh sphere SPEC -o R.vtp|R.json: the relative sphere itself, as a mesh or as
// spherical-harmonic coefficients.
#include "Commands.h"

#include "vtkPQArrayNames.h"

#include "Mesh/PointIndex.h"
#include "Relative/PrescribedUmbilics.h"
#include "Relative/RelativeSphere.h"
#include "Relative/SphericalHarmonics.h"
#include "Relative/SphericalHarmonicsFile.h"
#include "Support/Error.h"
#include "vtkPQConversion.h"
#include "vtkPQCurvatureTensor.h"
#include "vtkPQMeshValidator.h"
#include "vtkPQMessageCollector.h"
#include "vtkPQRelativeCurvature.h"
#include "vtkPQRelativeSphere.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace pqmesh
{
namespace cli
{

namespace
{

struct RelativeCommandOptions
{
  std::string Input;
  std::string Output;
  RelativeSphereOptionsForCli Sphere;
  CurvatureOptionsForCli Curvature;
};

int RunRelative(const RelativeCommandOptions& options, const GlobalOptions& global)
{
  const auto start = std::chrono::steady_clock::now();
  RefuseToOverwrite(options.Output, { options.Input });
  vtkSmartPointer<vtkPQRelativeSphere> sphere = options.Sphere.Build(global);
  RequireConvex(*options.Sphere.BuildCore(sphere), options.Sphere.Spec);

  bool estimated = false;
  vtkSmartPointer<vtkPolyData> surface =
    SurfaceWithTensor(options.Input, options.Curvature, global, &estimated);
  auto relative = vtkSmartPointer<vtkPQRelativeCurvature>::New();
  relative->SetInputData(surface);
  relative->SetRelativeSphere(sphere);
  AttachProgressBar(relative, "relative curvature", global);
  UpdateOrThrow(relative, options.Input, global);
  WriteMesh(relative->GetOutput(), options.Output, { options.Input });
  if (!global.Quiet)
  {
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "pqmesh relative (" << sphere->Describe()
              << (estimated ? ", curvature " + options.Curvature.ChoiceSummary(surface)
                            : std::string())
              << "): " << RelativeSummary(relative->GetOutput()) << "; " << std::fixed
              << std::setprecision(2) << seconds << " s; wrote " << options.Output << "\n";
  }
  return kSuccess;
}

struct SphereCommandOptions
{
  std::string Output;
  int Subdivisions = 5;
  std::vector<std::string> Prescribe;
  std::string Surface;
  RelativeSphereOptionsForCli Sphere;
  CurvatureOptionsForCli Curvature;
};

} // namespace

namespace
{

bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// `pqmesh sphere --prescribe POINTS --surface S`: the spherical-harmonic R of degree --lmax
/// (default 3) for which the points are relative umbilics, with the largest convexity margin.
vtkSmartPointer<vtkPQRelativeSphere> SphereFromPrescription(
  const SphereCommandOptions& options, const GlobalOptions& global)
{
  if (options.Surface.empty())
  {
    throw CommandError(kUsage, "--prescribe needs --surface S: the surface the points are on");
  }
  if (!options.Sphere.Spec.empty() || !options.Sphere.Rotation.empty())
  {
    throw CommandError(kUsage, "--prescribe makes R: give no SPEC and no --sphere-rotate");
  }
  const vtkSmartPointer<vtkPolyData> points =
    ReadPointList(options.Prescribe, "--prescribe", false, global);
  const vtkSmartPointer<vtkPolyData> surface =
    SurfaceWithTensor(options.Surface, options.Curvature, global);
  const PrescribedSphere prescribed =
    PrescribeSphere(surface, points, "--prescribe", options.Sphere.FitDegree, global);
  if (!global.Quiet)
  {
    std::cout << "pqmesh sphere: " << prescribed.Summary << "\n";
  }
  return prescribed.Sphere;
}

int RunSphere(const SphereCommandOptions& options, const GlobalOptions& global)
{
  if (options.Prescribe.empty() && options.Sphere.Spec.empty())
  {
    throw CommandError(kUsage, "give SPEC (the relative sphere) or --prescribe POINTS");
  }
  vtkSmartPointer<vtkPQRelativeSphere> sphere = options.Prescribe.empty()
                                                  ? options.Sphere.Build(global)
                                                  : SphereFromPrescription(options, global);
  const std::unique_ptr<RelativeSphere> core = options.Sphere.BuildCore(sphere);
  // Nothing is written for a non-convex R.
  const RelativeSphereSurvey survey = RequireConvex(*core, options.Sphere.Spec);
  if (EndsWith(options.Output, ".json"))
  {
    // Coefficients: the fit of R (rotation included), exact when R is band-limited.
    int degree = options.Prescribe.empty() ? options.Sphere.FitDegree : 0;
    if (degree == 0 && sphere->GetRepresentation() == vtkPQRelativeSphere::SPHERICAL_HARMONICS)
    {
      degree = static_cast<int>(std::lround(
                 std::sqrt(static_cast<double>(sphere->GetCoefficients()->GetNumberOfValues())))) -
               1;
    }
    if (degree == 0)
    {
      throw CommandError(
        kUsage, "writing " + options.Output +
                  " needs --sphere-lmax L: the degree of the spherical-harmonic fit");
    }
    WriteSphericalHarmonics(options.Output, FitSphericalHarmonics(*core, degree));
  }
  else
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
    sphere->AddObserver(vtkCommand::ErrorEvent, messages);
    if (!sphere->Tessellate(mesh, options.Subdivisions))
    {
      throw CommandError(kBadInput, messages->GetErrorText());
    }
    // What is written must work as --sphere mesh:FILE: checked as that path checks it.
    auto written = vtkSmartPointer<vtkPQRelativeSphere>::New();
    written->SetRepresentationToMesh();
    written->SetMesh(mesh);
    try
    {
      RequireConvex(*written->Build(), "mesh:" + options.Output);
    }
    catch (const std::exception& error)
    {
      throw CommandError(kNumerical,
        options.Output + ": not written: the tessellation of R (--subdivisions " +
          std::to_string(options.Subdivisions) +
          ") would not be accepted as --sphere mesh:" + options.Output + " (" + error.what() +
          "); try more --subdivisions, or write the coefficients (R.json)");
    }
    WriteMesh(mesh, options.Output, {});
  }
  if (!global.Quiet)
  {
    std::cout << "pqmesh sphere (" << sphere->Describe() << "): principal radii ≥ "
              << std::setprecision(4) << survey.MinimumRadius << ", largest ratio "
              << survey.MaximumRatio << " (angle bound " << survey.MinimumAngleBound << "°); wrote "
              << options.Output << "\n";
  }
  return kSuccess;
}

} // namespace

Command AddRelativeCommand(CLI::App& app, const GlobalOptions& global)
{
  auto options = std::make_shared<RelativeCommandOptions>();
  CLI::App* sub = app.add_subcommand("relative",
    "Relative principal curvatures and directions with respect to a relative sphere R (stage 2)");
  sub
    ->add_option("INPUT", options->Input,
      "Surface: stage 1's output, or any mesh (then its curvature is estimated first)")
    ->required();
  sub->add_option("-o,--output", options->Output, "Output mesh (.vtp keeps the arrays)")
    ->required();
  options->Sphere.Register(sub, false);
  options->Curvature.Register(sub);
  return { sub, [options, &global] { return RunRelative(*options, global); } };
}

Command AddSphereCommand(CLI::App& app, const GlobalOptions& global)
{
  auto options = std::make_shared<SphereCommandOptions>();
  options->Sphere.Spec.clear(); // SPEC or --prescribe
  CLI::App* sub = app.add_subcommand("sphere",
    "Export a relative sphere R: as a mesh (.vtp .vtk .obj .ply, arrays Normals and "
    "PrincipalRadii) or as spherical-harmonic coefficients (.json)");
  options->Sphere.Register(sub, true);
  sub->add_option("-o,--output", options->Output, "R.vtp (a mesh) or R.json (coefficients)")
    ->required();
  sub
    ->add_option("--subdivisions", options->Subdivisions,
      "Mesh output: icosahedron subdivisions of the normals (20·4^S faces)")
    ->capture_default_str()
    ->check(CLI::Range(0, 8));
  AddPointsOption(sub, "--prescribe", options->Prescribe,
    "Make R a spherical-harmonic support function (degree --lmax, default 3) for which these "
    "points are relative umbilics of --surface (thesis 5.3; repeatable): X,Y,Z, or any mesh "
    "file whose points are them");
  sub->add_option("--surface", options->Surface,
    "The surface of --prescribe: stage 1's output or any mesh (its curvature is estimated)");
  options->Curvature.Register(sub);
  return { sub, [options, &global] { return RunSphere(*options, global); } };
}

} // namespace cli
} // namespace pqmesh
