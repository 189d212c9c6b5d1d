/**
 * @class   vtkPQCurvatureLineTracer
 * @brief   evenly spaced networks of (relative) principal curvature lines (pqmesh stage 4)
 *
 * Input 0: a triangle surface with stage 1's tensor (`Normals`, `PrincipalCurvatures`,
 * `PrincipalDirection1`, `PrincipalDirection2`, optionally `CurvatureValid`) and, for relative
 * lines, stage 2's (`RelativeCurvatures`, `RelativeDirection1`, `RelativeDirection2`,
 * `RelativeValid`, `RelativeGaussImage`). The seven tensor arrays are the input arrays to
 * process 0-6 in that order (SetInputArrayToProcess; those names by default). Field chooses
 * which tensor (default AUTOMATIC: relative when present). S's classical tensor always sets
 * the spacing (thesis 4.23: the normal curvature). A point array `ConformalCoordinates`
 * (vtkPQConformalParameterization's) is the map the CONFORMAL and AUTOMATIC_DOMAIN domains use.
 * Input 1 (optional): seed points; an int point array `Family` (1, 2, or 0 for both) says
 * which families to start there (default both).
 * Input 2 (optional): the umbilics of that field (vtkPQUmbilicDetector's output 0: points with
 * `FaceId`, `Separatrices`, `SeparatrixDirections`); without it the tracer detects them itself
 * with vtkPQUmbilicDetector's defaults.
 *
 * The tracing (Filters/Core/Lines/CurvatureLineTracing.h, Documentation/lines.md): 4th-order
 * Runge–Kutta steps inside faces on the linearly interpolated field with exact edge crossings
 * (RUNGE_KUTTA, the default) or the thesis' one straight segment per face (FACE_SEGMENTS);
 * lines stop at the boundary, near lines of their family (StopFactor × d), in umbilic faces,
 * where the field is isotropic, on closing, or at MaximumLength; a priority queue of seeds
 * (separatrices or the most anisotropic vertex first, then type 1 and type 2 seeds by
 * hierarchy level) and a fill pass. The spacing d comes from Epsilon and FlatCurvature (4.23,
 * 4.24) or is the constant Spacing.
 *
 * Output: polylines (a closed line repeats its first point id at the end) with cell data
 * `Family` (1, 2), `Level` (seed hierarchy), `Termination` (why the last point ended the line),
 * `StartTermination` (why the first did), `Closed`, `SeedType` and `Length`, and point data
 * `FaceId` (the input triangle the point is on: the one holding the segment to the next point);
 * field data `NumberOfFamily1Lines`, `NumberOfFamily2Lines`, `NumberOfRejectedLines`,
 * `UncoveredFraction1`, `UncoveredFraction2` (share of the area farther than 1.5 d from the
 * family's lines), `LineField` ("classical" / "relative") and the resolved `Epsilon`,
 * `FlatCurvature`, `MaximumLength`, `MedianSpacing`.
 *
 * DirectionField chooses the lines' directions. TENSOR (default): the field's own principal
 * directions. SMOOTH (thesis 4.2.2; Filters/Core/Fields/ConjugateLineField.h,
 * Documentation/fields.md): family 1 is the globally smoothest line field pulled towards the
 * field's first directions with weight FieldAlignment (weighted by their anisotropy, so umbilic
 * regions are filled in smoothly), family 2 its conjugate direction w.r.t. S (2.11). Its
 * singularities are then the umbilics (input 2 is not used), and the field data adds
 * `DirectionField` ("smooth"), `FieldEnergy` (E / |z|² of the smooth family),
 * `NumberOfFieldSingularities`, `FieldIndexSum` (χ on a closed surface), `MinimumPairAngle`,
 * `MedianPairAngle` (degrees between the two lines) and `NumberOfDegeneratePairs` (vertices where
 * they are closer than 5°: lines stop there). Output 1 is then the input surface with point data
 * `LineDirection1`, `LineDirection2` (3 components), `LineFieldMagnitude` (|z| over its RMS: small
 * near singularities) and `LineFieldValid`, and output 2 the singularities the lines started from,
 * as vtkPQUmbilicDetector's output 0; with TENSOR both are empty.
 * Domain chooses where lines are integrated. SURFACE (default): across the mesh's faces, as
 * above. CONFORMAL (Documentation/fields.md): in the spectral conformal parameter plane of a
 * disc (the input's `ConformalCoordinates`, else solved as vtkPQConformalParameterization
 * does); AUTOMATIC_DOMAIN: in the plane when the input carries a map, else on the surface. In the
 * plane the walk takes Dormand–Prince RK5(4) steps of
 * local error DomainTolerance on a smooth fit of the field there, mapped back onto the mesh
 * (Integration and StepFactor do not apply); the point data adds `ConformalCoordinates` (2
 * components: each point's (u, v)) and the field data `MeanAngleDistortion` of the map and
 * `NumberOfSteps`, `NumberOfRejectedSteps`. A surface that is not a disc is traced on the mesh
 * with a warning that says why. The field data `Domain` ("surface" / "conformal") is the
 * domain used.
 * Termination codes: 1 boundary, 2 too close to a line of the same family, 3 too close to
 * itself, 4 entered a face with an umbilic, 5 isotropic, 6 closed loop, 7 maximum length,
 * 8 invalid field.
 *
 * Sequential (a greedy construction) except the per-face setup and the coverage; the result
 * does not depend on the number of threads.
 */
#ifndef vtkPQCurvatureLineTracer_h
#define vtkPQCurvatureLineTracer_h

#include "Fields/LineFieldOptions.h"  // For the defaults and ranges
#include "Lines/LineTracingOptions.h" // For the defaults and ranges
#include "PQMeshFiltersModule.h"      // For export macro
#include "vtkPolyDataAlgorithm.h"

class PQMESHFILTERS_EXPORT vtkPQCurvatureLineTracer : public vtkPolyDataAlgorithm
{
public:
  static vtkPQCurvatureLineTracer* New();
  vtkTypeMacro(vtkPQCurvatureLineTracer, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Fields
  {
    AUTOMATIC = 0,
    CLASSICAL = 1,
    RELATIVE = 2,
  };
  enum DirectionFields
  {
    TENSOR = 0,
    SMOOTH = 1,
  };
  enum Integrations
  {
    RUNGE_KUTTA = 0,
    FACE_SEGMENTS = 1,
  };
  /// pqmesh::Domain's values (one encoding for stages 4 and 5).
  enum Domains
  {
    AUTOMATIC_DOMAIN = 0,
    SURFACE = 1,
    CONFORMAL = 2,
  };
  enum InitialSeedings
  {
    SEPARATRICES = 0,
    ANISOTROPIC = 1,
  };

  ///@{
  /// Which tensor field's lines to trace. Default: AUTOMATIC (RELATIVE when the input has
  /// `RelativeCurvatures`, else CLASSICAL).
  vtkSetClampMacro(Field, int, AUTOMATIC, RELATIVE);
  vtkGetMacro(Field, int);
  ///@}

  ///@{
  /// The lines' directions: the field's own principal directions (TENSOR) or a smooth
  /// conjugate pair guided by them (SMOOTH). Default: TENSOR.
  vtkSetClampMacro(DirectionField, int, TENSOR, SMOOTH);
  vtkGetMacro(DirectionField, int);
  ///@}

  ///@{
  /// SMOOTH: the pull towards the field's directions, in units of 1 / (mean edge length)²
  /// (SmoothLineFieldOptions::Alignment); small values smooth more. Default: 0.1.
  vtkSetClampMacro(FieldAlignment, double, pqmesh::ConjugateLineFieldOptions::AlignmentRange.Min,
    pqmesh::ConjugateLineFieldOptions::AlignmentRange.Max);
  vtkGetMacro(FieldAlignment, double);
  ///@}

  ///@{
  /// SMOOTH: also pull the smooth family towards the boundary's tangent. Default: off.
  vtkSetMacro(FieldBoundaryAlignment, vtkTypeBool);
  vtkGetMacro(FieldBoundaryAlignment, vtkTypeBool);
  vtkBooleanMacro(FieldBoundaryAlignment, vtkTypeBool);
  ///@}

  ///@{
  /// The integration inside faces. Default: RUNGE_KUTTA.
  vtkSetClampMacro(Integration, int, RUNGE_KUTTA, FACE_SEGMENTS);
  vtkGetMacro(Integration, int);
  ///@}

  ///@{
  /// Where lines are integrated: across the faces (SURFACE), in the conformal parameter plane
  /// of a disc (CONFORMAL; other surfaces fall back to SURFACE with a warning), or in the plane
  /// of the input's map if it carries one (AUTOMATIC_DOMAIN). Default: SURFACE.
  vtkSetClampMacro(Domain, int, AUTOMATIC_DOMAIN, CONFORMAL);
  vtkGetMacro(Domain, int);
  ///@}

  ///@{
  /// CONFORMAL: the local error per Runge–Kutta step, in mean parameter edge lengths.
  /// Default: 1e-4.
  vtkSetClampMacro(DomainTolerance, double, pqmesh::LineTracingOptions::DomainToleranceRange.Min,
    pqmesh::LineTracingOptions::DomainToleranceRange.Max);
  vtkGetMacro(DomainTolerance, double);
  ///@}

  ///@{
  /// Where the first lines start: the umbilics' separatrices (components without umbilics: the
  /// most anisotropic vertex) or the most anisotropic vertex of each component. Default:
  /// SEPARATRICES.
  vtkSetClampMacro(InitialSeeds, int, SEPARATRICES, ANISOTROPIC);
  vtkGetMacro(InitialSeeds, int);
  ///@}

  ///@{
  /// ε of 4.23, the largest deviation of a chord from the surface; 0: 1e-3 of the bounding-box
  /// diagonal. Default: 0.
  vtkSetClampMacro(Epsilon, double, pqmesh::LineTracingOptions::EpsilonRange.Min,
    pqmesh::LineTracingOptions::EpsilonRange.Max);
  vtkGetMacro(Epsilon, double);
  ///@}

  ///@{
  /// c of 4.24, which caps the spacing in flat regions; 0: 20 / bounding-box diagonal.
  /// Default: 0.
  vtkSetClampMacro(FlatCurvature, double, pqmesh::LineTracingOptions::FlatCurvatureRange.Min,
    pqmesh::LineTracingOptions::FlatCurvatureRange.Max);
  vtkGetMacro(FlatCurvature, double);
  ///@}

  ///@{
  /// > 0: a constant spacing in model units instead of 4.23 / 4.24. Default: 0.
  vtkSetClampMacro(Spacing, double, pqmesh::LineTracingOptions::SpacingRange.Min,
    pqmesh::LineTracingOptions::SpacingRange.Max);
  vtkGetMacro(Spacing, double);
  ///@}

  ///@{
  /// Lines stop closer than this times d to a line of their family. Default: 0.5.
  vtkSetClampMacro(StopFactor, double, pqmesh::LineTracingOptions::StopFactorRange.Min,
    pqmesh::LineTracingOptions::StopFactorRange.Max);
  vtkGetMacro(StopFactor, double);
  ///@}

  ///@{
  /// The fill pass seeds where a family's nearest line is farther than this times d; 0: no
  /// fill pass. Default: 1.2.
  vtkSetClampMacro(FillFactor, double, pqmesh::LineTracingOptions::FillFactorRange.Min,
    pqmesh::LineTracingOptions::FillFactorRange.Max);
  vtkGetMacro(FillFactor, double);
  ///@}

  ///@{
  /// Lines shorter than this times d are removed (and their seed retried once). Default: 2.
  vtkSetClampMacro(MinimumLengthFactor, double,
    pqmesh::LineTracingOptions::MinimumLengthFactorRange.Min,
    pqmesh::LineTracingOptions::MinimumLengthFactorRange.Max);
  vtkGetMacro(MinimumLengthFactor, double);
  ///@}

  ///@{
  /// The longest line; 0: 10 bounding-box diagonals. Default: 0.
  vtkSetClampMacro(MaximumLength, double, pqmesh::LineTracingOptions::MaximumLengthRange.Min,
    pqmesh::LineTracingOptions::MaximumLengthRange.Max);
  vtkGetMacro(MaximumLength, double);
  ///@}

  ///@{
  /// Lines stop where the anisotropy (k1 − k2) / (|k1| + |k2| + κ0) is below this. Default:
  /// 0.01.
  vtkSetClampMacro(IsotropyThreshold, double,
    pqmesh::LineTracingOptions::IsotropyThresholdRange.Min,
    pqmesh::LineTracingOptions::IsotropyThresholdRange.Max);
  vtkGetMacro(IsotropyThreshold, double);
  ///@}

  ///@{
  /// RUNGE_KUTTA: step length in mean edge lengths of the face. Default: 0.25.
  vtkSetClampMacro(StepFactor, double, pqmesh::LineTracingOptions::StepFactorRange.Min,
    pqmesh::LineTracingOptions::StepFactorRange.Max);
  vtkGetMacro(StepFactor, double);
  ///@}

  ///@{
  /// Which families to trace: 1, 2, or 0 for both. Default: 0.
  vtkSetClampMacro(Families, int, pqmesh::LineTracingOptions::FamiliesRange.Min,
    pqmesh::LineTracingOptions::FamiliesRange.Max);
  vtkGetMacro(Families, int);
  ///@}

  ///@{
  /// At most this many lines; 0: no limit. Default: 0.
  vtkSetClampMacro(MaximumLines, int, pqmesh::LineTracingOptions::MaximumLinesRange.Min,
    pqmesh::LineTracingOptions::MaximumLinesRange.Max);
  vtkGetMacro(MaximumLines, int);
  ///@}

  /// The optional seeds (input 1) and umbilics (input 2).
  void SetUmbilicsConnection(vtkAlgorithmOutput* output);
  void SetUmbilicsData(vtkDataObject* umbilics);
  void SetSeedsConnection(vtkAlgorithmOutput* output);
  void SetSeedsData(vtkDataObject* seeds);

protected:
  vtkPQCurvatureLineTracer();
  ~vtkPQCurvatureLineTracer() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Field = AUTOMATIC;
  int DirectionField = TENSOR;
  double FieldAlignment = pqmesh::ConjugateLineFieldOptions().Smooth.Alignment;
  vtkTypeBool FieldBoundaryAlignment = pqmesh::ConjugateLineFieldOptions().Smooth.AlignToBoundary;
  int Integration = int(pqmesh::LineTracingOptions().Integration);
  int Domain = int(pqmesh::LineTracingOptions().Domain);
  double DomainTolerance = pqmesh::LineTracingOptions().DomainTolerance;
  int InitialSeeds = int(pqmesh::LineTracingOptions().Initial);
  double Epsilon = pqmesh::LineTracingOptions().Epsilon;
  double FlatCurvature = pqmesh::LineTracingOptions().FlatCurvature;
  double Spacing = pqmesh::LineTracingOptions().Spacing;
  double StopFactor = pqmesh::LineTracingOptions().StopFactor;
  double FillFactor = pqmesh::LineTracingOptions().FillFactor;
  double MinimumLengthFactor = pqmesh::LineTracingOptions().MinimumLengthFactor;
  double MaximumLength = pqmesh::LineTracingOptions().MaximumLength;
  double IsotropyThreshold = pqmesh::LineTracingOptions().IsotropyThreshold;
  double StepFactor = pqmesh::LineTracingOptions().StepFactor;
  int Families = pqmesh::LineTracingOptions().Families;
  int MaximumLines = pqmesh::LineTracingOptions().MaximumLines;

private:
  vtkPQCurvatureLineTracer(const vtkPQCurvatureLineTracer&) = delete;
  void operator=(const vtkPQCurvatureLineTracer&) = delete;
};

#endif
