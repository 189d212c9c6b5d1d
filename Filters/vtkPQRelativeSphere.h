/**
 * @class   vtkPQRelativeSphere
 * @brief   the relative sphere R of pqmesh's relative curvature (thesis chapter 5)
 *
 * A strictly convex surface that replaces the unit sphere as the image of the Gauss map; the
 * relative principal curvature lines of a surface depend on it (vtkPQRelativeCurvature). Its
 * representations:
 *
 * - SPHERE of radius Radius (default 1: the classical curvature lines);
 * - ELLIPSOID with semi-axes Axes (a, b, c);
 * - SUPERELLIPSOID |x/a|^l + |y/b|^l + |z/c|^l = 1 with Axes and Exponent l (> 1; for l > 2 a
 *   rounded box, flat where its normal lies in a coordinate plane).
 *
 * RotationAngles (degrees) rotate R about the world's x, then y, then z axis. Any change
 * modifies the object, so a vtkPQRelativeCurvature using it updates (and only it: the surface's
 * curvature tensor is not recomputed).
 */
#ifndef vtkPQRelativeSphere_h
#define vtkPQRelativeSphere_h

#include "PQMeshFiltersModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

namespace pqmesh
{
class RelativeSphere;
}

class PQMESHFILTERS_EXPORT vtkPQRelativeSphere : public vtkObject
{
public:
  static vtkPQRelativeSphere* New();
  vtkTypeMacro(vtkPQRelativeSphere, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Representations
  {
    SPHERE = 0,
    ELLIPSOID = 1,
    SUPERELLIPSOID = 2,
  };

  ///@{
  /// The representation. Default: SPHERE.
  vtkSetClampMacro(Representation, int, SPHERE, SUPERELLIPSOID);
  vtkGetMacro(Representation, int);
  void SetRepresentationToSphere() { this->SetRepresentation(SPHERE); }
  void SetRepresentationToEllipsoid() { this->SetRepresentation(ELLIPSOID); }
  void SetRepresentationToSuperellipsoid() { this->SetRepresentation(SUPERELLIPSOID); }
  ///@}

  ///@{
  /// The sphere's radius. Default: 1.
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /// The (super)ellipsoid's semi-axes along x, y, z. Default: 1, 1, 1.
  vtkSetVector3Macro(Axes, double);
  vtkGetVector3Macro(Axes, double);
  ///@}

  ///@{
  /// The superellipsoid's exponent l > 1. Default: 2.5 (the thesis' architectural example).
  vtkSetMacro(Exponent, double);
  vtkGetMacro(Exponent, double);
  ///@}

  ///@{
  /// Rotation about x, then y, then z, in degrees. Default: 0, 0, 0.
  vtkSetVector3Macro(RotationAngles, double);
  vtkGetVector3Macro(RotationAngles, double);
  ///@}

  /// "ellipsoid 2, 1, 1 rotated 0, 0, 30", for messages and field data.
  std::string Describe() const;

#ifndef __VTK_WRAP__
  /// The core object for the current parameters. Throws pqmesh::InputError for impossible
  /// parameters (a non-positive axis, an exponent not above 1).
  std::unique_ptr<pqmesh::RelativeSphere> Build() const;
#endif

protected:
  vtkPQRelativeSphere() = default;
  ~vtkPQRelativeSphere() override = default;

  int Representation = SPHERE;
  double Radius = 1.0;
  double Axes[3] = { 1.0, 1.0, 1.0 };
  double Exponent = 2.5;
  double RotationAngles[3] = { 0.0, 0.0, 0.0 };

private:
  vtkPQRelativeSphere(const vtkPQRelativeSphere&) = delete;
  void operator=(const vtkPQRelativeSphere&) = delete;
};

#endif
