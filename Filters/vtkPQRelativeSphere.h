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
 *   rounded box, flat where its normal lies in a coordinate plane);
 * - SPHERICAL_HARMONICS: the support function Σ h_l^m Y_l^m with Coefficients ((L + 1)²
 *   values, index l(l + 1) + m, Documentation/relative.md), evaluated by stable recurrences;
 * - MESH: a closed, strictly convex triangle Mesh; its curvature is estimated once (stage 1,
 *   default options) and kept until the mesh changes, so rotating it is cheap.
 *
 * FitDegree L > 0 replaces any of them by its spherical-harmonic fit of degree L (thesis 6.2;
 * `--sphere-lmax`); 0 (default) uses R as given.
 *
 * RotationAngles (degrees) rotate R about the world's x, then y, then z axis. Any change
 * modifies the object, so a vtkPQRelativeCurvature using it updates (and only it: the surface's
 * curvature tensor is not recomputed).
 *
 * SetFromSpec reads the command line's SPEC grammar (`pqmesh --sphere`, pqmesh-studio's
 * editor), GetSpec writes it. PrescribeUmbilics makes R the spherical-harmonic R for which
 * given points of a surface are relative umbilics (thesis 5.3; Filters/Core/Relative/
 * PrescribedUmbilics.h).
 */
#ifndef vtkPQRelativeSphere_h
#define vtkPQRelativeSphere_h

#include "PQMeshFiltersModule.h"            // For export macro
#include "Relative/RelativeSphereOptions.h" // For the degree range
#include "vtkObject.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkDoubleArray;
class vtkPointSet;
class vtkPolyData;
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
    SPHERICAL_HARMONICS = 3,
    MESH = 4,
  };

  ///@{
  /// The representation. Default: SPHERE.
  vtkSetClampMacro(Representation, int, SPHERE, MESH);
  vtkGetMacro(Representation, int);
  void SetRepresentationToSphere() { this->SetRepresentation(SPHERE); }
  void SetRepresentationToEllipsoid() { this->SetRepresentation(ELLIPSOID); }
  void SetRepresentationToSuperellipsoid() { this->SetRepresentation(SUPERELLIPSOID); }
  void SetRepresentationToSphericalHarmonics() { this->SetRepresentation(SPHERICAL_HARMONICS); }
  void SetRepresentationToMesh() { this->SetRepresentation(MESH); }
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
  /// SPHERICAL_HARMONICS: the coefficients h_l^m at index l(l + 1) + m, one component,
  /// (L + 1)² values. Default: none. After changing values in place call the array's
  /// Modified(), as for any VTK array, so that the filters using R update.
  virtual void SetCoefficients(vtkDoubleArray* coefficients);
  vtkGetObjectMacro(Coefficients, vtkDoubleArray);
  ///@}

  ///@{
  /// MESH: a closed, strictly convex triangle mesh. Default: none.
  virtual void SetMesh(vtkPolyData* mesh);
  vtkGetObjectMacro(Mesh, vtkPolyData);
  ///@}

  ///@{
  /// The degree of the spherical-harmonic fit that replaces R, 0 … 80. Default: 0 (none).
  vtkSetClampMacro(FitDegree, int, 0, pqmesh::kMaxSphericalHarmonicDegree);
  vtkGetMacro(FitDegree, int);
  ///@}

  ///@{
  /// Rotation about x, then y, then z, in degrees. Default: 0, 0, 0.
  vtkSetVector3Macro(RotationAngles, double);
  vtkGetVector3Macro(RotationAngles, double);
  ///@}

  /// "ellipsoid 2, 1, 1 rotated 0, 0, 30", for messages and field data.
  std::string Describe() const;

  /// What SetFromSpec and PrescribeUmbilics return.
  enum Errors
  {
    SUCCESS = 0,
    MALFORMED_SPEC = 1, ///< not the grammar (a usage error)
    BAD_INPUT = 2,      ///< a file that cannot be read, impossible parameters, no points
    NOT_CONVEX = 3,     ///< no strictly convex R
  };

  ///@{
  /// R from a SPEC: `sphere[:R]` | `ellipsoid:A,B,C` | `superellipsoid:A,B,C,L` | `mesh:FILE`
  /// (a closed convex triangle mesh, read with vtkPQMeshReader and checked with
  /// vtkPQMeshValidator) | `sh:FILE.json` (spherical-harmonic coefficients, Documentation/
  /// relative.md). Sets the representation and its parameters; FitDegree and RotationAngles are
  /// kept. With `readFiles` off, `mesh:` and `sh:` only set the representation and the file name
  /// (GetSpecFileName). Returns SUCCESS, or MALFORMED_SPEC or BAD_INPUT with GetErrorMessage()
  /// saying what (one line, naming the file) and R unchanged.
  int SetFromSpec(const std::string& spec, bool readFiles = true);
  /// The SPEC of R as it is ("ellipsoid:3,2,1"; the file of the last SetFromSpec for a mesh or
  /// coefficients, "" when they were given as data).
  std::string GetSpec() const;
  /// The file of the last `mesh:` or `sh:` SPEC.
  std::string GetSpecFileName() const { return this->SpecFileName; }
  ///@}

  ///@{
  /// Makes R the spherical-harmonic R of degree `degree` (2 … 12) with the largest convexity
  /// margin for which `points` (projected onto `surface`, a surface with stage 1's tensor:
  /// vtkPQCurvatureTensor's output) are relative umbilics (thesis 5.3). Points farther than
  /// 1e-3 of the surface's diagonal from it get a warning. Returns SUCCESS (and
  /// GetPrescriptionSummary() describes R), else BAD_INPUT (no points, no tensor, a degree out
  /// of range) or NOT_CONVEX with GetErrorMessage() saying why, and R unchanged.
  int PrescribeUmbilics(vtkPolyData* surface, vtkPointSet* points, int degree = 3);
  /// "2 prescribed umbilics at degree 3: 5 free directions, smallest principal radius …"
  std::string GetPrescriptionSummary() const { return this->PrescriptionSummary; }
  ///@}

  /// The message of the last SetFromSpec or PrescribeUmbilics that failed ("" after one that
  /// succeeded).
  std::string GetErrorMessage() const { return this->ErrorMessage; }

  /// Fills `output` with a triangle mesh of R for pictures and files: 20 · 4^`subdivisions`
  /// faces (0 … 8), oriented outwards, with the point arrays `Normals` (R's normal) and
  /// `PrincipalRadii` (2 components, ascending). 1 on success; 0 with an error (impossible
  /// parameters, see Build) and `output` emptied.
  int Tessellate(vtkPolyData* output, int subdivisions = 5);

  /// Modified, or the mesh's or the coefficients' MTime for those representations.
  vtkMTimeType GetMTime() override;

#ifndef __VTK_WRAP__
  /// The core object for the current parameters. Throws pqmesh::InputError for impossible
  /// parameters (a non-positive axis, an exponent not above 1, no mesh or coefficients, a
  /// coefficient count that is not a square), pqmesh::NumericalError for a mesh that is not
  /// strictly convex. The mesh R's curvature is cached while the mesh is unchanged.
  std::unique_ptr<pqmesh::RelativeSphere> Build();
#endif

protected:
  vtkPQRelativeSphere();
  ~vtkPQRelativeSphere() override;

  int Representation = SPHERE;
  double Radius = 1.0;
  double Axes[3] = { 1.0, 1.0, 1.0 };
  double Exponent = 2.5;
  double RotationAngles[3] = { 0.0, 0.0, 0.0 };
  vtkDoubleArray* Coefficients = nullptr;
  vtkPolyData* Mesh = nullptr;
  int FitDegree = 0;
  std::string SpecFileName;
  std::string PrescriptionSummary;
  std::string ErrorMessage;

private:
  struct MeshCache;
  std::unique_ptr<MeshCache> Cache;
  vtkPQRelativeSphere(const vtkPQRelativeSphere&) = delete;
  void operator=(const vtkPQRelativeSphere&) = delete;
};

#endif
