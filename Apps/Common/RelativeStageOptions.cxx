// Stage 2's options (R: its SPEC, fit, rotation and prescription) as pqmesh and pqmesh-studio
// register and apply them, and its summary.
#include "StageOptions.h"

#include "Support/Text.h"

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
  std::string problem;
  if (!ParseNumberList(text, numbers, problem))
  {
    throw CommandError(kUsage, what + ": " + problem);
  }
  return numbers;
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

} // namespace cli
} // namespace pqmesh
