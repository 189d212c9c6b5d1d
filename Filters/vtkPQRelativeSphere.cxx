#include "vtkPQRelativeSphere.h"

#include "RelativeSphere.h"

#include <vtkObjectFactory.h>

#include <sstream>

vtkStandardNewMacro(vtkPQRelativeSphere);

std::unique_ptr<pqmesh::RelativeSphere> vtkPQRelativeSphere::Build() const
{
  std::unique_ptr<pqmesh::RelativeSphere> sphere =
    this->Representation == ELLIPSOID
      ? pqmesh::RelativeSphere::Ellipsoid(this->Axes[0], this->Axes[1], this->Axes[2])
    : this->Representation == SUPERELLIPSOID ? pqmesh::RelativeSphere::Superellipsoid(this->Axes[0],
                                                 this->Axes[1], this->Axes[2], this->Exponent)
                                             : pqmesh::RelativeSphere::Sphere(this->Radius);
  sphere->SetRotation(pqmesh::RotationFromDegrees(
    this->RotationAngles[0], this->RotationAngles[1], this->RotationAngles[2]));
  return sphere;
}

std::string vtkPQRelativeSphere::Describe() const
{
  std::ostringstream out;
  if (this->Representation == SPHERE)
  {
    out << "sphere " << this->Radius;
  }
  else
  {
    out << (this->Representation == ELLIPSOID ? "ellipsoid " : "superellipsoid ") << this->Axes[0]
        << ", " << this->Axes[1] << ", " << this->Axes[2];
    if (this->Representation == SUPERELLIPSOID)
    {
      out << ", " << this->Exponent;
    }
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
  static const char* names[] = { "SPHERE", "ELLIPSOID", "SUPERELLIPSOID" };
  os << indent << "Representation: " << names[this->Representation] << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Axes: " << this->Axes[0] << ", " << this->Axes[1] << ", " << this->Axes[2]
     << "\n";
  os << indent << "Exponent: " << this->Exponent << "\n";
  os << indent << "RotationAngles: " << this->RotationAngles[0] << ", " << this->RotationAngles[1]
     << ", " << this->RotationAngles[2] << "\n";
}
