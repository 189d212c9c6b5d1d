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

std::vector<double> ParseNumbers(const std::string& text, const std::string& what)
{
  std::vector<double> numbers;
  std::stringstream in(text);
  std::string item;
  if (!text.empty() && text.back() == ',')
  {
    throw CommandError(kUsage, what + ": a number is missing after the last comma");
  }
  while (std::getline(in, item, ','))
  {
    std::size_t used = 0;
    double value = 0;
    try
    {
      value = std::stod(item, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used == 0 || used != item.size())
    {
      throw CommandError(kUsage, what + ": '" + item + "' is not a number");
    }
    numbers.push_back(value);
  }
  return numbers;
}

bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

} // namespace

void RelativeSphereOptionsForCli::Register(CLI::App* sub, bool positional)
{
  const char* help = "The relative sphere R: sphere[:R] | ellipsoid:A,B,C | "
                     "superellipsoid:A,B,C,L | mesh:FILE (closed convex triangle mesh) | "
                     "sh:FILE.json (spherical-harmonic coefficients)";
  if (positional)
  {
    sub->add_option("SPEC", Spec, help);
  }
  else
  {
    sub->add_option("--sphere", Spec, help)->capture_default_str();
  }
  sub
    ->add_option("--sphere-lmax,--lmax", FitDegree,
      "Replace R by its spherical-harmonic fit of this degree (0: R as given)")
    ->capture_default_str()
    ->check(CLI::Range(0, SphericalHarmonicCoefficients::kMaxDegree));
  sub
    ->add_option(
      "--sphere-rotate", Rotation, "Rotate R about x, then y, then z (degrees): RX,RY,RZ")
    ->capture_default_str();
}

vtkSmartPointer<vtkPQRelativeSphere> RelativeSphereOptionsForCli::Build(const GlobalOptions&) const
{
  auto sphere = vtkSmartPointer<vtkPQRelativeSphere>::New();
  switch (sphere->SetFromSpec(Spec))
  {
    case vtkPQRelativeSphere::SUCCESS:
      break;
    case vtkPQRelativeSphere::MALFORMED_SPEC:
      throw CommandError(kUsage, "--sphere " + sphere->GetErrorMessage());
    default: // a file: its message names it
      throw CommandError(kBadInput, sphere->GetErrorMessage());
  }
  sphere->SetFitDegree(FitDegree);
  if (!Rotation.empty())
  {
    const std::vector<double> angles = ParseNumbers(Rotation, "--sphere-rotate");
    if (angles.size() != 3)
    {
      throw CommandError(kUsage, "--sphere-rotate takes three angles RX,RY,RZ");
    }
    sphere->SetRotationAngles(angles[0], angles[1], angles[2]);
  }
  return sphere;
}

std::unique_ptr<RelativeSphere> RelativeSphereOptionsForCli::BuildCore(
  vtkPQRelativeSphere* sphere) const
{
  try
  {
    return sphere->Build();
  }
  catch (const NumericalError& error)
  {
    throw CommandError(kNumerical, "--sphere " + Spec + ": " + error.what());
  }
  catch (const InputError& error)
  {
    throw CommandError(kBadInput, "--sphere " + Spec + ": " + error.what());
  }
}

vtkSmartPointer<vtkPQRelativeSphere> RelativeSphereOptionsForCli::BuildIfGiven(
  const GlobalOptions& global) const
{
  if (Spec.empty())
  {
    if (!Rotation.empty() || FitDegree > 0)
    {
      throw CommandError(kUsage, "--sphere-rotate and --sphere-lmax need --sphere SPEC");
    }
    return nullptr;
  }
  vtkSmartPointer<vtkPQRelativeSphere> sphere = Build(global);
  RequireConvex(*BuildCore(sphere), Spec);
  return sphere;
}

vtkSmartPointer<vtkPolyData> WithRelativeCurvature(vtkPolyData* surface,
  vtkPQRelativeSphere* sphere, const std::string& subject, const GlobalOptions& global)
{
  auto relative = vtkSmartPointer<vtkPQRelativeCurvature>::New();
  relative->SetInputData(surface);
  relative->SetRelativeSphere(sphere);
  AttachProgressBar(relative, "relative curvature", global);
  UpdateOrThrow(relative, subject, global);
  vtkSmartPointer<vtkPolyData> result = relative->GetOutput();
  return result;
}

RelativeSphereSurvey RequireConvex(const RelativeSphere& sphere, const std::string& spec)
{
  const RelativeSphereSurvey survey = SurveyRelativeSphere(sphere, 20000);
  if (!(survey.MinimumRadius > 0))
  {
    const Eigen::Vector3d& n = survey.MinimumRadiusNormal;
    std::ostringstream message;
    message << "--sphere " << spec << ": R (" << sphere.Describe()
            << ") is not strictly convex: principal radius " << survey.MinimumRadius
            << " at the normal (" << n.x() << ", " << n.y() << ", " << n.z()
            << "); for a spherical-harmonic fit raise --sphere-lmax";
    throw CommandError(kNumerical, message.str());
  }
  return survey;
}

std::string RelativeSummary(vtkPolyData* surface)
{
  vtkFieldData* fd = surface->GetFieldData();
  vtkDataArray* k = surface->GetPointData()->GetArray(names::RelativeCurvatures);
  double range[4] = { 0, 0, 0, 0 };
  if (k && k->GetNumberOfTuples() > 0)
  {
    k->GetRange(range, 0);
    k->GetRange(range + 2, 1);
  }
  std::ostringstream out;
  out << std::setprecision(4) << "k1R in [" << range[0] << ", " << range[1] << "], k2R in ["
      << range[2] << ", " << range[3] << "], smallest angle "
      << fd->GetArray(names::SmallestRelativeAngle)->GetTuple1(0) << "° (bound "
      << fd->GetArray(names::MinimumAngleBound)->GetTuple1(0) << "°), "
      << static_cast<long long>(fd->GetArray(names::NumberOfNonConvexNormals)->GetTuple1(0))
      << " non-convex normals";
  return out.str();
}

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
              << (estimated ? ", curvature " + options.Curvature.Method : std::string())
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

PrescribedSphere PrescribeSphere(vtkPolyData* surface, vtkPolyData* points,
  const std::string& subject, int degree, const GlobalOptions& global)
{
  const int used = degree > 0 ? degree : UmbilicPrescriptionOptions().Degree;
  if (used < 2 || used > kMaxPrescribedDegree)
  {
    throw CommandError(
      kUsage, subject + ": --sphere-lmax must be 2 to " + std::to_string(kMaxPrescribedDegree));
  }
  PrescribedSphere prescribed;
  prescribed.Sphere = vtkSmartPointer<vtkPQRelativeSphere>::New();
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  messages->Watch(prescribed.Sphere);
  const int code = prescribed.Sphere->PrescribeUmbilics(surface, points, used);
  if (!global.Quiet)
  {
    for (int i = 0; i < messages->GetNumberOfWarnings(); ++i)
    {
      std::cerr << "pqmesh: warning: " << subject << ": " << messages->GetWarning(i) << "\n";
    }
  }
  if (code != vtkPQRelativeSphere::SUCCESS)
  {
    throw CommandError(code == vtkPQRelativeSphere::NOT_CONVEX ? kNumerical : kBadInput,
      subject + ": " + prescribed.Sphere->GetErrorMessage() + " (--sphere-lmax)");
  }
  prescribed.Summary = prescribed.Sphere->GetPrescriptionSummary();
  return prescribed;
}

namespace
{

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

/// Whether `mesh` (read from `path`) carries stage 1's tensor; arrays of those names with the
/// wrong shape are bad input.
bool HasCurvatureTensor(vtkPolyData* mesh, const std::string& path)
{
  vtkPointData* pd = mesh->GetPointData();
  const std::pair<const char*, int> arrays[] = { { names::Normals, 3 },
    { names::PrincipalCurvatures, 2 }, { names::PrincipalDirection1, 3 },
    { names::PrincipalDirection2, 3 } };
  int found = 0;
  for (const auto& [name, components] : arrays)
  {
    vtkDataArray* array = pd->GetArray(name);
    if (!array)
    {
      continue;
    }
    if (array->GetNumberOfComponents() != components ||
        array->GetNumberOfTuples() != mesh->GetNumberOfPoints())
    {
      throw CommandError(kBadInput,
        path + ": point array " + name + " has " + std::to_string(array->GetNumberOfComponents()) +
          " components and " + std::to_string(array->GetNumberOfTuples()) + " tuples; expected " +
          std::to_string(components) + " components per point");
    }
    ++found;
  }
  return found == 4;
}

vtkSmartPointer<vtkPolyData> SurfaceWithTensor(const std::string& path,
  const CurvatureOptionsForCli& curvatureOptions, const GlobalOptions& global, bool* estimated)
{
  const ReadResult read = ReadMesh(path, global);
  auto validator = vtkSmartPointer<vtkPQMeshValidator>::New();
  validator->SetInputData(read.Mesh);
  UpdateOrThrow(validator, path, global);
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  const bool has = HasCurvatureTensor(read.Mesh, path);
  if (estimated)
  {
    *estimated = !has;
  }
  if (has)
  {
    surface->ShallowCopy(validator->GetOutput());
    return surface;
  }
  auto curvature = vtkSmartPointer<vtkPQCurvatureTensor>::New();
  curvature->SetInputConnection(validator->GetOutputPort());
  curvatureOptions.Apply(curvature);
  AttachProgressBar(curvature, "curvature", global);
  UpdateOrThrow(curvature, path, global);
  surface->ShallowCopy(curvature->GetOutput());
  return surface;
}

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
