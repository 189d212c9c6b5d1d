#include "vtkPQRelativeSphere.h"

#include "Support/Text.h"

#include "vtkPQArrayNames.h"

#include "Relative/MeshRelativeSphere.h"
#include "Relative/PrescribedUmbilics.h"
#include "Relative/RelativeSphere.h"
#include "Relative/SphericalHarmonics.h"
#include "Relative/SphericalHarmonicsFile.h"
#include "Support/Error.h"
#include "vtkPQFilterSupport.h"
#include "vtkPQMeshReader.h"
#include "vtkPQMeshValidator.h"
#include "vtkPQMessageCollector.h"

#include <vtkDoubleArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace names = pqmesh::names;

vtkStandardNewMacro(vtkPQRelativeSphere);
vtkCxxSetObjectMacro(vtkPQRelativeSphere, Coefficients, vtkDoubleArray);
vtkCxxSetObjectMacro(vtkPQRelativeSphere, Mesh, vtkPolyData);

/// The mesh R with its estimated curvature, kept while the mesh is unchanged, and the fit of
/// degree FitDegree, kept while R's shape (everything but its rotation) is unchanged.
struct vtkPQRelativeSphere::MeshCache
{
  vtkPolyData* Mesh = nullptr;
  vtkMTimeType Time = 0;
  std::shared_ptr<const pqmesh::RelativeSphere> Sphere;
  std::string FitKey;
  std::shared_ptr<const pqmesh::RelativeSphere> Fitted;
};

vtkPQRelativeSphere::vtkPQRelativeSphere()
  : Cache(std::make_unique<MeshCache>())
{
}

vtkPQRelativeSphere::~vtkPQRelativeSphere()
{
  this->SetCoefficients(nullptr);
  this->SetMesh(nullptr);
}

vtkMTimeType vtkPQRelativeSphere::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Representation == MESH && this->Mesh)
  {
    time = std::max(time, this->Mesh->GetMTime());
  }
  if (this->Representation == SPHERICAL_HARMONICS && this->Coefficients)
  {
    time = std::max(time, this->Coefficients->GetMTime());
  }
  return time;
}

std::unique_ptr<pqmesh::RelativeSphere> vtkPQRelativeSphere::Build()
{
  std::string fitKey;
  if (this->FitDegree > 0)
  {
    std::ostringstream key;
    key.precision(17);
    key << this->Representation << " " << this->Radius << " " << this->Axes[0] << " "
        << this->Axes[1] << " " << this->Axes[2] << " " << this->Exponent << " "
        << (this->Coefficients ? this->Coefficients->GetMTime() : 0) << " "
        << static_cast<const void*>(this->Coefficients) << " "
        << (this->Mesh ? this->Mesh->GetMTime() : 0) << " " << static_cast<const void*>(this->Mesh)
        << " " << this->FitDegree;
    fitKey = key.str();
    if (this->Cache->Fitted && this->Cache->FitKey == fitKey)
    {
      std::unique_ptr<pqmesh::RelativeSphere> sphere =
        pqmesh::RelativeSphere::Sharing(this->Cache->Fitted);
      sphere->SetRotation(pqmesh::RotationFromDegrees(
        this->RotationAngles[0], this->RotationAngles[1], this->RotationAngles[2]));
      return sphere;
    }
  }
  std::unique_ptr<pqmesh::RelativeSphere> sphere;
  switch (this->Representation)
  {
    case ELLIPSOID:
      sphere = pqmesh::RelativeSphere::Ellipsoid(this->Axes[0], this->Axes[1], this->Axes[2]);
      break;
    case SUPERELLIPSOID:
      sphere = pqmesh::RelativeSphere::Superellipsoid(
        this->Axes[0], this->Axes[1], this->Axes[2], this->Exponent);
      break;
    case SPHERICAL_HARMONICS:
    {
      if (this->Coefficients && this->Coefficients->GetNumberOfComponents() != 1)
      {
        throw pqmesh::InputError("the relative sphere's coefficient array must have one component");
      }
      const vtkIdType count = this->Coefficients ? this->Coefficients->GetNumberOfValues() : 0;
      const int degree = static_cast<int>(std::lround(std::sqrt(static_cast<double>(count)))) - 1;
      if (count == 0 || degree < 0 ||
          pqmesh::SphericalHarmonicCoefficients::Count(degree) != static_cast<std::size_t>(count))
      {
        throw pqmesh::InputError("the relative sphere's spherical-harmonic coefficients must be "
                                 "(L + 1)² values (there are " +
                                 std::to_string(count) + ")");
      }
      pqmesh::SphericalHarmonicCoefficients coefficients(degree);
      for (vtkIdType i = 0; i < count; ++i)
      {
        coefficients.Values(static_cast<Eigen::Index>(i)) = this->Coefficients->GetValue(i);
      }
      sphere = pqmesh::RelativeSphere::SphericalHarmonics(coefficients);
      break;
    }
    case MESH:
    {
      if (!this->Mesh)
      {
        throw pqmesh::InputError("the relative sphere's representation is MESH but no mesh is set");
      }
      if (this->Cache->Mesh != this->Mesh || this->Cache->Time != this->Mesh->GetMTime())
      {
        this->Cache->Sphere =
          pqmesh::MakeMeshRelativeSphere(pqmesh::convert::ToTriangleMesh(this->Mesh));
        this->Cache->Mesh = this->Mesh;
        this->Cache->Time = this->Mesh->GetMTime();
      }
      sphere = pqmesh::RelativeSphere::Sharing(this->Cache->Sphere);
      break;
    }
    default:
      sphere = pqmesh::RelativeSphere::Sphere(this->Radius);
  }
  if (this->FitDegree > 0)
  {
    this->Cache->Fitted = pqmesh::RelativeSphere::SphericalHarmonics(
      pqmesh::FitSphericalHarmonics(*sphere, this->FitDegree));
    this->Cache->FitKey = fitKey;
    sphere = pqmesh::RelativeSphere::Sharing(this->Cache->Fitted);
  }
  sphere->SetRotation(pqmesh::RotationFromDegrees(
    this->RotationAngles[0], this->RotationAngles[1], this->RotationAngles[2]));
  return sphere;
}

int vtkPQRelativeSphere::Tessellate(vtkPolyData* output, int subdivisions)
{
  if (!output)
  {
    vtkErrorMacro(<< "Tessellate: no output");
    return 0;
  }
  output->Initialize();
  try
  {
    const std::unique_ptr<pqmesh::RelativeSphere> core = this->Build();
    const pqmesh::RelativeSphereSurface surface =
      pqmesh::TessellateRelativeSphere(*core, subdivisions);
    output->SetPoints(pqmesh::convert::ToVTKPoints(surface.Coordinates));
    output->SetPolys(pqmesh::convert::ToVTKCells(surface.Faces));
    output->GetPointData()->SetNormals(
      pqmesh::convert::ToVTKArray(surface.Normals, names::Normals));
    output->GetPointData()->AddArray(
      pqmesh::convert::ToVTKArray(surface.Radii, names::PrincipalRadii));
  }
  catch (const std::exception& error) // pqmesh::Error, or out of memory
  {
    vtkErrorMacro(<< this->Describe() << ": " << error.what());
    output->Initialize();
    return 0;
  }
  return 1;
}

std::string vtkPQRelativeSphere::Describe() const
{
  std::ostringstream out;
  switch (this->Representation)
  {
    case SPHERE:
      out << "sphere " << this->Radius;
      break;
    case ELLIPSOID:
    case SUPERELLIPSOID:
      out << (this->Representation == ELLIPSOID ? "ellipsoid " : "superellipsoid ") << this->Axes[0]
          << ", " << this->Axes[1] << ", " << this->Axes[2];
      if (this->Representation == SUPERELLIPSOID)
      {
        out << ", " << this->Exponent;
      }
      break;
    case SPHERICAL_HARMONICS:
      out << "spherical harmonics ("
          << (this->Coefficients ? this->Coefficients->GetNumberOfValues() : 0) << " coefficients)";
      break;
    default:
      out << "mesh of " << (this->Mesh ? this->Mesh->GetNumberOfPoints() : 0) << " vertices";
  }
  if (this->FitDegree > 0)
  {
    out << " fitted at degree " << this->FitDegree;
  }
  if (this->RotationAngles[0] != 0 || this->RotationAngles[1] != 0 || this->RotationAngles[2] != 0)
  {
    out << " rotated " << this->RotationAngles[0] << ", " << this->RotationAngles[1] << ", "
        << this->RotationAngles[2];
  }
  return out.str();
}

namespace
{

/// The numbers as a SPEC writes them: shortest round trip.
std::string Spell(std::initializer_list<double> values)
{
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);
  bool first = true;
  for (const double value : values)
  {
    std::ostringstream shortest;
    shortest << value; // 6 significant digits: enough unless it does not read back
    std::string text = shortest.str();
    if (std::stod(text) != value)
    {
      std::ostringstream exact;
      exact.precision(std::numeric_limits<double>::max_digits10);
      exact << value;
      text = exact.str();
    }
    out << (first ? "" : ",") << text;
    first = false;
  }
  return out.str();
}

} // namespace

int vtkPQRelativeSphere::SetFromSpec(const std::string& spec, bool readFiles)
{
  this->ErrorMessage.clear();
  const std::size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string argument = colon == std::string::npos ? "" : spec.substr(colon + 1);
  const auto malformed = [this, &spec](const std::string& why)
  {
    this->ErrorMessage = spec + ": " + why;
    return MALFORMED_SPEC;
  };
  std::vector<double> values;
  if (kind == "sphere")
  {
    std::string problem;
    if (!argument.empty() &&
        (!pqmesh::ParseNumberList(argument, values, problem) || values.size() != 1))
    {
      return malformed("sphere takes one radius" + (problem.empty() ? "" : " (" + problem + ")"));
    }
    this->SetRepresentation(SPHERE);
    this->SetRadius(values.empty() ? 1.0 : values[0]);
    return SUCCESS;
  }
  if (kind == "ellipsoid" || kind == "superellipsoid")
  {
    const std::size_t expected = kind == "ellipsoid" ? 3 : 4;
    std::string problem;
    if (!pqmesh::ParseNumberList(argument, values, problem) || values.size() != expected)
    {
      return malformed(kind + " takes " + std::to_string(expected) +
                       " numbers separated by commas" +
                       (problem.empty() ? "" : " (" + problem + ")"));
    }
    this->SetRepresentation(expected == 3 ? ELLIPSOID : SUPERELLIPSOID);
    this->SetAxes(values[0], values[1], values[2]);
    if (expected == 4)
    {
      this->SetExponent(values[3]);
    }
    return SUCCESS;
  }
  if ((kind != "mesh" && kind != "sh") || argument.empty())
  {
    return malformed("expected sphere[:R], ellipsoid:A,B,C, superellipsoid:A,B,C,L, mesh:FILE or "
                     "sh:FILE.json");
  }
  if (!readFiles)
  {
    this->SetRepresentation(kind == "mesh" ? MESH : SPHERICAL_HARMONICS);
    this->SpecFileName = argument;
    return SUCCESS;
  }
  if (kind == "sh")
  {
    pqmesh::SphericalHarmonicCoefficients coefficients;
    try
    {
      coefficients = pqmesh::ReadSphericalHarmonics(argument);
    }
    catch (const pqmesh::InputError& error)
    {
      this->ErrorMessage = error.what();
      return BAD_INPUT;
    }
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetNumberOfValues(coefficients.Values.size());
    std::copy(coefficients.Values.data(), coefficients.Values.data() + coefficients.Values.size(),
      array->GetPointer(0));
    this->SetCoefficients(array);
    this->SetRepresentation(SPHERICAL_HARMONICS);
    this->SpecFileName = argument;
    return SUCCESS;
  }
  // A mesh, read and checked as any input (its messages name the file).
  auto reader = vtkSmartPointer<vtkPQMeshReader>::New();
  reader->SetFileName(argument.c_str());
  auto validator = vtkSmartPointer<vtkPQMeshValidator>::New();
  validator->SetInputConnection(reader->GetOutputPort());
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  messages->Watch(reader);
  messages->Watch(validator);
  validator->Update();
  if (messages->GetNumberOfErrors() > 0 || reader->GetErrorCode() || validator->GetErrorCode())
  {
    std::string text = messages->GetNumberOfErrors() > 0 ? messages->GetError(0) : "cannot be read";
    if (text.compare(0, argument.size() + 2, argument + ": ") == 0)
    {
      text.erase(0, argument.size() + 2); // the reader names the file itself
    }
    this->ErrorMessage = argument + ": " + text;
    return BAD_INPUT;
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(validator->GetOutput());
  this->SetMesh(mesh);
  this->SetRepresentation(MESH);
  this->SpecFileName = argument;
  return SUCCESS;
}

std::string vtkPQRelativeSphere::GetSpec() const
{
  switch (this->Representation)
  {
    case SPHERE:
      return this->Radius == 1.0 ? "sphere" : "sphere:" + Spell({ this->Radius });
    case ELLIPSOID:
      return "ellipsoid:" + Spell({ this->Axes[0], this->Axes[1], this->Axes[2] });
    case SUPERELLIPSOID:
      return "superellipsoid:" +
             Spell({ this->Axes[0], this->Axes[1], this->Axes[2], this->Exponent });
    case SPHERICAL_HARMONICS:
      return this->SpecFileName.empty() ? "" : "sh:" + this->SpecFileName;
    default:
      return this->SpecFileName.empty() ? "" : "mesh:" + this->SpecFileName;
  }
}

int vtkPQRelativeSphere::PrescribeUmbilics(vtkPolyData* surface, vtkPointSet* points, int degree)
{
  this->ErrorMessage.clear();
  if (!surface || !points || points->GetNumberOfPoints() == 0)
  {
    this->ErrorMessage = "no points to prescribe";
    return BAD_INPUT;
  }
  if (degree < 2 || degree > pqmesh::kMaxPrescribedDegree)
  {
    this->ErrorMessage = "the degree of a prescribed R must be 2 to " +
                         std::to_string(pqmesh::kMaxPrescribedDegree) + " (it is " +
                         std::to_string(degree) + ")";
    return BAD_INPUT;
  }
  pqmesh::CurvatureField field;
  if (!pqmesh::convert::ToCurvatureField(
        surface, pqmesh::convert::DefaultFieldArrays(surface), field, this->ErrorMessage))
  {
    return BAD_INPUT;
  }
  pqmesh::SurfacePrescription prescription;
  try
  {
    const auto mesh = pqmesh::convert::SharedTriangleMesh(surface);
    const pqmesh::Points where = pqmesh::convert::ToPoints(points->GetPoints());
    std::vector<Eigen::Vector3d> targets;
    for (pqmesh::Index i = 0; i < where.cols(); ++i)
    {
      targets.emplace_back(where.col(i));
    }
    pqmesh::UmbilicPrescriptionOptions options;
    options.Degree = degree;
    prescription = pqmesh::PrescribeUmbilicsAt(*mesh, field, targets, options);
    const double size = mesh->BoundingBox().diagonal().norm();
    for (std::size_t i = 0; i < prescription.Distances.size(); ++i)
    {
      if (prescription.Distances[i] > 1e-3 * size)
      {
        vtkWarningMacro(<< "point " << i << " is " << prescription.Distances[i]
                        << " from the surface; its projection is used");
      }
    }
  }
  catch (const pqmesh::NumericalError& error)
  {
    this->ErrorMessage = error.what();
    return NOT_CONVEX;
  }
  catch (const pqmesh::InputError& error)
  {
    this->ErrorMessage = error.what();
    return BAD_INPUT;
  }
  const Eigen::VectorXd& h = prescription.Result.Coefficients.Values;
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetNumberOfValues(h.size());
  std::copy(h.data(), h.data() + h.size(), values->GetPointer(0));
  this->SetCoefficients(values);
  this->SetRepresentation(SPHERICAL_HARMONICS);
  this->SpecFileName.clear();
  this->PrescriptionSummary = prescription.Summary;
  return SUCCESS;
}

void vtkPQRelativeSphere::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* names[] = { "SPHERE", "ELLIPSOID", "SUPERELLIPSOID", "SPHERICAL_HARMONICS",
    "MESH" };
  os << indent << "Representation: " << names[this->Representation] << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Axes: " << this->Axes[0] << ", " << this->Axes[1] << ", " << this->Axes[2]
     << "\n";
  os << indent << "Exponent: " << this->Exponent << "\n";
  os << indent
     << "Coefficients: " << (this->Coefficients ? this->Coefficients->GetNumberOfValues() : 0)
     << " values\n";
  os << indent << "Mesh: "
     << (this->Mesh ? std::to_string(this->Mesh->GetNumberOfPoints()) + " points" : "(none)")
     << "\n";
  os << indent << "FitDegree: " << this->FitDegree << "\n";
  os << indent << "RotationAngles: " << this->RotationAngles[0] << ", " << this->RotationAngles[1]
     << ", " << this->RotationAngles[2] << "\n";
}
