/**
 * @class   vtkPQQuadExtractor
 * @brief   the quad-dominant polygon mesh of a curvature line network (pqmesh stage 5)
 *
 * Input 0: the triangle surface the lines were traced on. Input 1: stage 4's lines
 * (vtkPQCurvatureLineTracer's output: polylines with cell data `Family`, and optionally
 * `Termination`, `StartTermination`, `Closed`, `SeedType`; point data `FaceId`). Input 2
 * (optional): the umbilics (vtkPQUmbilicDetector's output 0); separatrix lines give theirs
 * without it.
 *
 * The construction (Filters/Core/Quads/QuadExtraction.h, Documentation/quads.md): vertices where
 * family-1 lines cross family-2 lines (per face of the surface), where lines reach the
 * boundary, at the boundary's corners and at the umbilics; edges along the lines and the
 * boundary; faces from the half-edge loops of 4.2.5 (each vertex's edges in angular order in
 * its tangent plane), with free line ends trimmed to T-junctions and umbilics inside a face
 * joined to its corners. Convex n-gons are kept, or cut into convex quads and triangles with
 * SplitPolygons; faces with a corner reflex by more than 1° are cut either way.
 *
 * Output: polygons, counter-clockwise seen from the surface's normals; point data
 * `VertexKind` (1 crossing, 2 line end on the boundary, 3 boundary corner, 4 umbilic,
 * 5 T-junction, 6 split point), `LineIds` (2 components: the input line of family 1 and of
 * family 2 through the vertex, −1 for none) and `FaceId` (the surface triangle it lies on);
 * cell data `Planarity` (distance between the diagonals over their mean length; n-gons: the
 * largest over consecutive 4-tuples) and `AngleDefect` ((n − 2)π − Σ angles); field data
 * `QuadFraction`, `FaceSizeCounts` and `ValenceCounts` (index: size or valence),
 * `MaxPlanarity`, `MeanPlanarity`, `MaxAbsAngleDefect`, `MinimumCrossingAngle`,
 * `MedianCrossingAngle` (degrees), `AreaRatio` (over the surface's), `EulerCharacteristic`,
 * `SurfaceEulerCharacteristic`, `NumberOfBoundaryLoops`, `TopologyMatches`,
 * `NumberOfHoles`, `NumberOfTrimmedEnds`, `NumberOfUmbilicsJoined`, `NumberOfUmbilicsDropped`,
 * `NumberOfPolygonsSplit`.
 *
 * Domain CONFORMAL builds the mesh in the surface's conformal parameter plane: the map of
 * input 0's point array `ConformalCoordinates` (vtkPQCurvatureLineTracer's output 1 carries the
 * one its lines were traced in; vtkPQConformalParameterization's output too), else the spectral
 * conformal map solved here (Filters/Core/Fields/ConformalParameterization.h). There crossings
 * and the edges' order around a vertex are those of flat triangles; its vertices are carried
 * back onto the surface, and the quality, area and topology are measured on the surface. A
 * surface that is not a disc, or a map that folds, is extracted on the surface with a warning.
 * AUTOMATIC (the default) builds in the plane when input 0 carries a map or the lines were
 * traced in one (they carry point data `ConformalCoordinates`), else on the surface. Field data
 * `Domain` ("surface" / "conformal") is the domain used. The stage's Core entry is
 * ExtractQuadMesh (Filters/Core/Quads/QuadExtraction.h), which makes that choice.
 *
 * Sequential; a few milliseconds for a network of a few hundred lines.
 */
#ifndef vtkPQQuadExtractor_h
#define vtkPQQuadExtractor_h

#include "PQMeshFiltersModule.h"         // For export macro
#include "Quads/QuadExtractionOptions.h" // For the defaults and ranges
#include "vtkPolyDataAlgorithm.h"

class PQMESHFILTERS_EXPORT vtkPQQuadExtractor : public vtkPolyDataAlgorithm
{
public:
  static vtkPQQuadExtractor* New();
  vtkTypeMacro(vtkPQQuadExtractor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Boundary vertices where the boundary turns by more than this (degrees) become corners.
  /// Default: 30.
  vtkSetClampMacro(CornerAngle, double, pqmesh::QuadExtractionOptions::CornerAngleRange.Min,
    pqmesh::QuadExtractionOptions::CornerAngleRange.Max);
  vtkGetMacro(CornerAngle, double);
  ///@}

  ///@{
  /// The largest distance of a boundary edge from the surface's boundary, as a fraction of the
  /// network's median edge length. Default: 0.1.
  vtkSetClampMacro(BoundaryTolerance, double,
    pqmesh::QuadExtractionOptions::BoundaryToleranceRange.Min,
    pqmesh::QuadExtractionOptions::BoundaryToleranceRange.Max);
  vtkGetMacro(BoundaryTolerance, double);
  ///@}

  ///@{
  /// Two lines of different families that reach the boundary closer than this fraction of the
  /// median edge length end together in the middle of their boundary edge, and a line that
  /// reaches it that close to a corner ends at the corner, where that turns pentagons into
  /// quads (0: never). Default: 0.3.
  vtkSetClampMacro(BoundarySnap, double, pqmesh::QuadExtractionOptions::BoundarySnapRange.Min,
    pqmesh::QuadExtractionOptions::BoundarySnapRange.Max);
  vtkGetMacro(BoundarySnap, double);
  ///@}

  enum Domains
  {
    AUTOMATIC = 0,
    SURFACE = 1,
    CONFORMAL = 2,
  };

  ///@{
  /// Where the mesh is built: on the surface or in its conformal parameter plane (discs only;
  /// others fall back to SURFACE with a warning); AUTOMATIC: in the plane of input 0's map, or
  /// of the lines' (they were traced in a plane), else on the surface. pqmesh::Domain's values.
  /// Default: AUTOMATIC.
  vtkSetClampMacro(Domain, int, AUTOMATIC, CONFORMAL);
  vtkGetMacro(Domain, int);
  ///@}

  ///@{
  /// Cut every n-gon (n > 4) and concave quad into convex quads and triangles; without it
  /// only faces with a reflex corner are cut. Default: off.
  vtkSetMacro(SplitPolygons, bool);
  vtkGetMacro(SplitPolygons, bool);
  vtkBooleanMacro(SplitPolygons, bool);
  ///@}

  /// The lines (input 1) and the umbilics (input 2).
  void SetLinesConnection(vtkAlgorithmOutput* output);
  void SetLinesData(vtkDataObject* lines);
  void SetUmbilicsConnection(vtkAlgorithmOutput* output);
  void SetUmbilicsData(vtkDataObject* umbilics);

protected:
  vtkPQQuadExtractor();
  ~vtkPQQuadExtractor() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double CornerAngle = pqmesh::QuadExtractionOptions().CornerAngle;
  double BoundaryTolerance = pqmesh::QuadExtractionOptions().BoundaryTolerance;
  double BoundarySnap = pqmesh::QuadExtractionOptions().BoundarySnap;
  bool SplitPolygons = pqmesh::QuadExtractionOptions().SplitPolygons;
  int Domain = int(pqmesh::QuadExtractionOptions().Domain);

private:
  vtkPQQuadExtractor(const vtkPQQuadExtractor&) = delete;
  void operator=(const vtkPQQuadExtractor&) = delete;
};

#endif
