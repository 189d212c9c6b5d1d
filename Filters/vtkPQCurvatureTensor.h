/**
 * @class   vtkPQCurvatureTensor
 * @brief   per-vertex curvature tensors of a triangle mesh (pqmesh stage 1)
 *
 * Estimates at every vertex the normal, the principal curvatures k1 >= k2 (signed: a sphere
 * with outward normals has +1/r) and the principal directions, by one of three methods, or
 * AUTOMATIC (the default), which estimates the input's noise level (the median residual of
 * small cubic fits, in mean edge lengths) and chooses: JET_FIT on clean input (below 0.001),
 * else INTEGRAL_INVARIANTS with PatchDegree 4, the cubic's frame and a radius that grows with
 * the noise (13 (level / 0.1)^(1/6) mean edge lengths within [6, 16]) and 2 smoothing
 * iterations when SmoothingIterations is 0. The radius shrinks (by 0.85, down to 6) until a
 * quartic over it explains the surface to within 1.25 times the noise; where none does, the
 * small fits' residual is the surface's own detail, not noise, and JET_FIT runs. The other
 * options of the chosen method are this filter's:
 *
 * - JET_FIT: a least-squares polynomial of JetDegree (3) over the vertices within JetRings (2)
 *   edges, in the vertex's tangent frame. The most accurate on clean meshes.
 * - FACE_TENSORS: per-face second fundamental forms from the normals' changes along the edges,
 *   averaged at the vertices (Rusinkiewicz 2004). The fastest; noise in the normals goes
 *   straight into the curvatures.
 * - INTEGRAL_INVARIANTS: integrals over the ball of radius Radius (0: RadiusFactor, default 3,
 *   mean edge lengths) around the vertex, computed exactly for the mesh: over the surface patch
 *   (PATCH domain, the default, an area-weighted least-squares polynomial of PatchDegree, 3) or
 *   the ball neighbourhood behind the surface (BALL, the thesis' principal component analysis).
 *   The method for noisy input: the radius sets how much noise is averaged out (for noise of
 *   0.1 to 0.3 mean edge lengths, RadiusFactor 12 to 16 with PatchDegree 4), or Scales > 1
 *   chooses it per vertex from the data (see Documentation/curvature.md). FrameDegree (0: the
 *   patch degree) takes the normal and directions from a lower-degree fit over the same patch.
 *
 * SmoothingIterations (0) steps of confidence-weighted Laplacian smoothing can follow (thesis
 * 4.21). The input is validated as vtkPQMeshValidator does (polygons are triangulated, defects
 * are errors). The output is the validated mesh with the point arrays `Normals` (the
 * estimator's), `PrincipalCurvatures` (k1, k2), `PrincipalDirection1`, `PrincipalDirection2`,
 * `CurvatureTensor` (XX YY ZZ XY YZ XZ of sum k_i e_i e_i^T), `CurvatureValid` (0 where the
 * neighbourhood is degenerate, too small or the fit ill-conditioned; the other arrays are then 0
 * or an arbitrary frame, never NaN), `CurvatureFlags` (bits: 1 boundary vertex, 2 neighbourhood
 * reaches the boundary, 4 fallback used, 8 integral-invariant radius larger than the radius of
 * curvature) and `CurvatureDiagnostic` (the jet fit's condition
 * number, the patch's triangle count (multi-scale: the selected radius), or the Voronoi area),
 * and the field data
 * `CurvatureMethod` (the method that ran: "jet", "face" or "ii"), `NoiseLevel` (the estimated
 * noise in mean edge lengths, whatever the method), `CurvatureScale` (the radius each estimate
 * depends on, model units), `CurvatureChoice` (why the method ran: "requested", "clean input",
 * "noisy input", or "surface detail, not noise": the small fits' residual, which no radius of
 * 6 mean edge lengths or more explains, is the shape's, and the jet ran),
 * `CurvatureRange` (k1 min, k1 max, k2 min, k2 max over valid vertices) and
 * `NumberOfInvalidCurvatures`.
 *
 * The work runs in parallel (TBB); the result does not depend on the number of threads.
 */
#ifndef vtkPQCurvatureTensor_h
#define vtkPQCurvatureTensor_h

#include "Curvature/CurvatureOptions.h" // For the defaults and ranges
#include "PQMeshFiltersModule.h"        // For export macro
#include "vtkPolyDataAlgorithm.h"

class PQMESHFILTERS_EXPORT vtkPQCurvatureTensor : public vtkPolyDataAlgorithm
{
public:
  static vtkPQCurvatureTensor* New();
  vtkTypeMacro(vtkPQCurvatureTensor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    JET_FIT = 0,
    FACE_TENSORS = 1,
    INTEGRAL_INVARIANTS = 2,
    AUTOMATIC = 3,
  };

  ///@{
  /// The estimator. Default: AUTOMATIC (chosen by the estimated noise, see above).
  vtkSetClampMacro(Method, int, JET_FIT, AUTOMATIC);
  vtkGetMacro(Method, int);
  void SetMethodToAutomatic() { this->SetMethod(AUTOMATIC); }
  void SetMethodToJetFit() { this->SetMethod(JET_FIT); }
  void SetMethodToFaceTensors() { this->SetMethod(FACE_TENSORS); }
  void SetMethodToIntegralInvariants() { this->SetMethod(INTEGRAL_INVARIANTS); }
  ///@}

  ///@{
  /// Degree of the jet (2 or 3). Default: 3.
  vtkSetClampMacro(
    JetDegree, int, pqmesh::JetFitOptions::DegreeRange.Min, pqmesh::JetFitOptions::DegreeRange.Max);
  vtkGetMacro(JetDegree, int);
  ///@}

  ///@{
  /// Rings of neighbours the jet is fitted to. Default: 2.
  vtkSetClampMacro(
    JetRings, int, pqmesh::JetFitOptions::RingsRange.Min, pqmesh::JetFitOptions::RingsRange.Max);
  vtkGetMacro(JetRings, int);
  ///@}

  ///@{
  /// Integral-invariant radius in model units; 0 uses RadiusFactor. Default: 0.
  vtkSetClampMacro(Radius, double, pqmesh::IntegralInvariantOptions::RadiusRange.Min,
    pqmesh::IntegralInvariantOptions::RadiusRange.Max);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /// Integral-invariant radius in mean edge lengths when Radius is 0. Default: 3.
  vtkSetClampMacro(RadiusFactor, double, pqmesh::IntegralInvariantOptions::RadiusFactorRange.Min,
    pqmesh::IntegralInvariantOptions::RadiusFactorRange.Max);
  vtkGetMacro(RadiusFactor, double);
  ///@}

  enum Domains
  {
    PATCH = 0,
    BALL = 1,
  };

  ///@{
  /// The integral invariants' domain. Default: PATCH.
  vtkSetClampMacro(IntegralInvariantDomain, int, PATCH, BALL);
  vtkGetMacro(IntegralInvariantDomain, int);
  void SetIntegralInvariantDomainToPatch() { this->SetIntegralInvariantDomain(PATCH); }
  void SetIntegralInvariantDomainToBall() { this->SetIntegralInvariantDomain(BALL); }
  ///@}

  ///@{
  /// Degree of the PATCH domain's least-squares polynomial, 2 to 4: 4 removes the bias that
  /// grows with the radius, for the large radii noisy input needs. Default: 3.
  vtkSetClampMacro(PatchDegree, int, pqmesh::IntegralInvariantOptions::PatchDegreeRange.Min,
    pqmesh::IntegralInvariantOptions::PatchDegreeRange.Max);
  vtkGetMacro(PatchDegree, int);
  ///@}

  ///@{
  /// Degree of the fit over the same patch that gives the normal and the principal directions
  /// (the curvatures stay PatchDegree's), 2 up to PatchDegree; 0: PatchDegree's. 3 with
  /// PatchDegree 4 halves the direction error on noisy input. Default: 0.
  vtkSetClampMacro(FrameDegree, int, pqmesh::IntegralInvariantOptions::FrameDegreeRange.Min,
    pqmesh::IntegralInvariantOptions::FrameDegreeRange.Max);
  vtkGetMacro(FrameDegree, int);
  ///@}

  ///@{
  /// Multi-scale integral invariants (PATCH domain): Scales radii, the radius times
  /// ScaleRatio^k; each vertex keeps the largest whose estimate agrees with the smaller ones'
  /// within ScaleConfidence standard deviations of their noise (intersection of confidence
  /// intervals), so the scale adapts to noise of unknown level. CurvatureDiagnostic is then the
  /// selected radius. Defaults: 1 (one radius), sqrt(2), 2.
  vtkSetClampMacro(Scales, int, pqmesh::IntegralInvariantOptions::ScalesRange.Min,
    pqmesh::IntegralInvariantOptions::ScalesRange.Max);
  vtkGetMacro(Scales, int);
  vtkSetClampMacro(ScaleRatio, double, pqmesh::IntegralInvariantOptions::ScaleRatioRange.Min,
    pqmesh::IntegralInvariantOptions::ScaleRatioRange.Max);
  vtkGetMacro(ScaleRatio, double);
  vtkSetClampMacro(ScaleConfidence, double,
    pqmesh::IntegralInvariantOptions::ConfidenceFactorRange.Min,
    pqmesh::IntegralInvariantOptions::ConfidenceFactorRange.Max);
  vtkGetMacro(ScaleConfidence, double);
  ///@}

  ///@{
  /// Iterations of confidence-weighted Laplacian smoothing of the tensors. Default: 0.
  vtkSetClampMacro(SmoothingIterations, int, pqmesh::CurvatureOptions::SmoothingIterationsRange.Min,
    pqmesh::CurvatureOptions::SmoothingIterationsRange.Max);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

protected:
  vtkPQCurvatureTensor() = default;
  ~vtkPQCurvatureTensor() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The defaults are Core's (Curvature/CurvatureOptions.h).
  int Method = int(pqmesh::CurvatureOptions().Method);
  int JetDegree = pqmesh::JetFitOptions().Degree;
  int JetRings = pqmesh::JetFitOptions().Rings;
  double Radius = pqmesh::IntegralInvariantOptions().Radius;
  double RadiusFactor = pqmesh::IntegralInvariantOptions().RadiusFactor;
  int IntegralInvariantDomain = int(pqmesh::IntegralInvariantOptions().Domain);
  int PatchDegree = pqmesh::IntegralInvariantOptions().PatchDegree;
  int FrameDegree = pqmesh::IntegralInvariantOptions().FrameDegree;
  int Scales = pqmesh::IntegralInvariantOptions().Scales;
  double ScaleRatio = pqmesh::IntegralInvariantOptions().ScaleRatio;
  double ScaleConfidence = pqmesh::IntegralInvariantOptions().ConfidenceFactor;
  int SmoothingIterations = pqmesh::CurvatureOptions().SmoothingIterations;

private:
  vtkPQCurvatureTensor(const vtkPQCurvatureTensor&) = delete;
  void operator=(const vtkPQCurvatureTensor&) = delete;
};

#endif
