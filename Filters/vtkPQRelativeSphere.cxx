#include "vtkPQRelativeSphere.h"

#include "vtkPQArrayNames.h"

#include "Relative/MeshRelativeSphere.h"
#include "Relative/RelativeSphere.h"
#include "Relative/SphericalHarmonics.h"
#include "Support/Error.h"
#include "vtkPQCoreConversion.h"

#include <vtkDoubleArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <sstream>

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
