/**
 * @class   vtkPQUmbilicDetector
 * @brief   umbilic points, their type, index and separatrices, and umbilic regions (pqmesh stage 3)
 *
 * Input 0: a triangle surface with a tensor field: stage 1's point arrays (`Normals`,
 * `PrincipalCurvatures`, `PrincipalDirection1`, `PrincipalDirection2`, optionally
 * `CurvatureValid`; the classical field) and, for the relative field, stage 2's
 * (`RelativeCurvatures`, `RelativeDirection1`, `RelativeDirection2`, `RelativeValid`,
 * `RelativeGaussImage`); the seven tensor arrays are the input arrays to process 0-6 in that
 * order (SetInputArrayToProcess, those names by default). Field chooses which (default
 * AUTOMATIC: relative when present).
 * Input 1 (optional): points the user adds as umbilics (thesis remark 6.4: linear interpolation
 * can miss some); each is put on the nearest face, classified there and marked `Manual`.
 *
 * The search (Filters/Core/Umbilics/UmbilicDetection.h, Documentation/umbilics.md): per face, the
 * index of the direction field (LINE_FIELD_INDEX, the default: the indices of a closed surface add
 * up to its Euler characteristic) or the thesis' barycentric solve (BARYCENTRIC_SOLVE, 6.4); the
 * position from the linear solve of the interpolated deviator, the type from δ (4.12) and the
 * separatrices from the cubic 4.10/4.16. Wedge–trisector pairs closer than
 * CancellationDistance are cancelled (noise makes them); connected isotropic faces (anisotropy
 * below RegionThreshold) of at least MinimumRegionArea form umbilic regions.
 *
 * Output 0: one vertex per umbilic, with point data `UmbilicType` (1 wedge, 2 trisector, 0 not
 * generic), `UmbilicIndex` (+0.5 / −0.5), `FaceId` (the index among the input's polygons,
 * which must all be triangles), `Separatrices` (their number, 0 to 3), `SeparatrixDirections`
 * (9 components: up to three unit vectors in the face's plane along which family 1 runs into
 * the umbilic; family 2's are their negatives; zeros pad), `Barycentric` (3, in the corner
 * order of the input's triangle), `Manual` (1 for input 1's points), `RelativeDelta` (δ over
 * its largest value, [−1, 1]) and `Residual` (of the linear solve, relative to the largest
 * corner deviator); field data `UmbilicField` ("classical" / "relative"), `NumberOfWedges`,
 * `NumberOfTrisectors`, `NumberOfNotGeneric` (of the detected umbilics), `NumberOfManual`,
 * `IndexSum` (detected umbilics and regions), `NumberOfRegions`, `RegionArea`, `RegionIndex`,
 * `RegionCentroid` (one tuple per region), `NumberOfCancelledPairs`, `CancelledPairs` (6
 * components: wedge x y z, trisector x y z), `NumberOfSkippedFaces`, and the resolved
 * `CancellationDistance` and `MinimumRegionArea`.
 * Output 1: the umbilic regions: the input's points and the faces in regions, with cell data
 * `RegionId` and `FaceId` (the face in the input).
 *
 * Linear in the faces and parallel; the result does not depend on the number of threads.
 */
#ifndef vtkPQUmbilicDetector_h
#define vtkPQUmbilicDetector_h

#include "PQMeshFiltersModule.h"     // For export macro
#include "Umbilics/UmbilicOptions.h" // For the defaults and ranges
#include "vtkPolyDataAlgorithm.h"

class PQMESHFILTERS_EXPORT vtkPQUmbilicDetector : public vtkPolyDataAlgorithm
{
public:
  static vtkPQUmbilicDetector* New();
  vtkTypeMacro(vtkPQUmbilicDetector, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Fields
  {
    AUTOMATIC = 0,
    CLASSICAL = 1,
    RELATIVE = 2,
  };
  enum Detections
  {
    LINE_FIELD_INDEX = 0,
    BARYCENTRIC_SOLVE = 1,
  };

  ///@{
  /// Which tensor field to search. Default: AUTOMATIC (RELATIVE when the input has
  /// `RelativeCurvatures`, else CLASSICAL).
  vtkSetClampMacro(Field, int, AUTOMATIC, RELATIVE);
  vtkGetMacro(Field, int);
  ///@}

  ///@{
  /// How faces with an umbilic are found. Default: LINE_FIELD_INDEX.
  vtkSetClampMacro(Detection, int, LINE_FIELD_INDEX, BARYCENTRIC_SOLVE);
  vtkGetMacro(Detection, int);
  ///@}

  ///@{
  /// Largest anisotropy (k1 − k2) / (|k1| + |k2| + κ0) of an isotropic vertex; 0 disables
  /// regions. Default: 0.02.
  vtkSetClampMacro(RegionThreshold, double, pqmesh::UmbilicOptions::RegionThresholdRange.Min,
    pqmesh::UmbilicOptions::RegionThresholdRange.Max);
  vtkGetMacro(RegionThreshold, double);
  ///@}

  ///@{
  /// Smallest area of an umbilic region; 0: π (2h)², h the mean edge length. Default: 0.
  vtkSetClampMacro(MinimumRegionArea, double, pqmesh::UmbilicOptions::MinimumRegionAreaRange.Min,
    pqmesh::UmbilicOptions::MinimumRegionAreaRange.Max);
  vtkGetMacro(MinimumRegionArea, double);
  ///@}

  ///@{
  /// Wedge–trisector pairs closer than this are cancelled; negative: 3 mean edge lengths; 0: no
  /// cancellation. Default: −1.
  vtkSetClampMacro(CancellationDistance, double,
    pqmesh::UmbilicOptions::CancellationDistanceRange.Min,
    pqmesh::UmbilicOptions::CancellationDistanceRange.Max);
  vtkGetMacro(CancellationDistance, double);
  ///@}

  ///@{
  /// |δ| below this fraction of its largest value: not generic. Default: 0.001.
  vtkSetClampMacro(GenericTolerance, double, pqmesh::UmbilicOptions::GenericToleranceRange.Min,
    pqmesh::UmbilicOptions::GenericToleranceRange.Max);
  vtkGetMacro(GenericTolerance, double);
  ///@}

  ///@{
  /// BARYCENTRIC_SOLVE: how far outside [0, 1] a barycentric coordinate may be. Default: 1e-6.
  vtkSetClampMacro(BarycentricTolerance, double,
    pqmesh::UmbilicOptions::BarycentricToleranceRange.Min,
    pqmesh::UmbilicOptions::BarycentricToleranceRange.Max);
  vtkGetMacro(BarycentricTolerance, double);
  ///@}

  ///@{
  /// BARYCENTRIC_SOLVE: largest relative residual of the 3×2 solve. Default: 0.05.
  vtkSetClampMacro(ResidualTolerance, double, pqmesh::UmbilicOptions::ResidualToleranceRange.Min,
    pqmesh::UmbilicOptions::ResidualToleranceRange.Max);
  vtkGetMacro(ResidualTolerance, double);
  ///@}

  /// The optional manual umbilics (input 1).
  void SetManualUmbilicsConnection(vtkAlgorithmOutput* output);
  void SetManualUmbilicsData(vtkDataObject* points);

protected:
  vtkPQUmbilicDetector();
  ~vtkPQUmbilicDetector() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Field = AUTOMATIC;
  int Detection = int(pqmesh::UmbilicOptions().Detection);
  double RegionThreshold = pqmesh::UmbilicOptions().RegionThreshold;
  double MinimumRegionArea = pqmesh::UmbilicOptions().MinimumRegionArea;
  double CancellationDistance = pqmesh::UmbilicOptions().CancellationDistance;
  double GenericTolerance = pqmesh::UmbilicOptions().GenericTolerance;
  double BarycentricTolerance = pqmesh::UmbilicOptions().BarycentricTolerance;
  double ResidualTolerance = pqmesh::UmbilicOptions().ResidualTolerance;

private:
  vtkPQUmbilicDetector(const vtkPQUmbilicDetector&) = delete;
  void operator=(const vtkPQUmbilicDetector&) = delete;
};

#endif
