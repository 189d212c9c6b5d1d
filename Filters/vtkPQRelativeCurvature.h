/**
 * @class   vtkPQRelativeCurvature
 * @brief   relative principal curvatures and directions of a surface (pqmesh stage 2)
 *
 * Input: a surface with stage 1's point arrays (the output of vtkPQCurvatureTensor: `Normals`,
 * `PrincipalCurvatures`, `PrincipalDirection1`, `PrincipalDirection2`, optionally
 * `CurvatureValid`; the four tensor arrays are the input arrays to process 0-3, those names by
 * default). For each vertex the relative Weingarten map dν⁻¹ ∘ dn (thesis 2.2, 6.1)
 * of the surface with respect to the relative sphere R (vtkPQRelativeSphere; default the unit
 * sphere, which gives back the classical curvature) is diagonalised: the output is the input
 * with the point arrays `RelativeCurvatures` (k1R >= k2R), `RelativeDirection1`,
 * `RelativeDirection2` (unit, conjugate w.r.t. the surface's second fundamental form, in
 * general not orthogonal), `RelativeGaussImage` (the point of R with the vertex's normal),
 * `RelativeAngle` (degrees between the two directions, 0 to 90) and `RelativeValid` (0 where
 * the input's curvature is invalid or R is not strictly convex at the normal), and the field
 * data `RelativeSphere` (its description), `NumberOfNonConvexNormals`,
 * `SmallestRelativeAngle` (degrees, over the surface), `MaximumRadiusRatio` (ã, the largest
 * ratio of R's principal radii over 5000 normals) and `MinimumAngleBound` (acos((ã−1)/(ã+1))
 * in degrees, thesis 2.2.3: no two relative directions on any surface come closer). Vertices where
 * R is not strictly convex are counted and warned about. The stage's Core entry is
 * ComputeRelativeCurvature (Filters/Core/Relative/RelativeCurvature.h).
 *
 * Changing only the relative sphere re-executes only this filter: the surface's curvature
 * tensor upstream is not recomputed, and this filter is a single parallel pass over the
 * vertices (the result does not depend on the number of threads).
 */
#ifndef vtkPQRelativeCurvature_h
#define vtkPQRelativeCurvature_h

#include "PQMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class vtkPQRelativeSphere;

class PQMESHFILTERS_EXPORT vtkPQRelativeCurvature : public vtkPolyDataAlgorithm
{
public:
  static vtkPQRelativeCurvature* New();
  vtkTypeMacro(vtkPQRelativeCurvature, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The relative sphere. Default: none, which means the unit sphere.
  void SetRelativeSphere(vtkPQRelativeSphere* sphere);
  vtkGetObjectMacro(RelativeSphere, vtkPQRelativeSphere);
  ///@}

  /// Includes the relative sphere's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkPQRelativeCurvature();
  ~vtkPQRelativeCurvature() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkPQRelativeSphere* RelativeSphere = nullptr;

private:
  vtkPQRelativeCurvature(const vtkPQRelativeCurvature&) = delete;
  void operator=(const vtkPQRelativeCurvature&) = delete;
};

#endif
