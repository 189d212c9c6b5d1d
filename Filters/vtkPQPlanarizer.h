/**
 * @class   vtkPQPlanarizer
 * @brief   PQ perturbation: planar faces close to a reference surface (pqmesh stage 6)
 *
 * Input 0: a polygon mesh (stage 5's vtkPQQuadExtractor output, or any quad-dominant mesh).
 * Input 1: the reference surface, a triangle mesh (the surface stage 5 was extracted from).
 *
 * Moves the vertices as little as possible so that every face becomes planar (thesis 4.3;
 * Filters/Core/Planarization/Planarization.h, Documentation/planarization.md): closeness to the
 * reference (the tangent-plane linearisation of the squared distance at the closest point,
 * recomputed every iteration), fairness along the two polyline families (from the point data
 * `LineIds` when present, else from the mesh's rows and columns) and the boundary, planarity
 * constraints per quad and per consecutive 4-tuple of an n-gon, and penalties that keep
 * vertices from sliding onto their neighbours and corners from turning reflex. Solved by SQP
 * (Newton–KKT with a line search) or by the penalty method (Gauss–Newton with
 * Levenberg–Marquardt damping).
 *
 * Output: input 0 with the moved points; its point and cell data are kept except `FaceId` and
 * `Normals` (the vertices left the faces they lay on), cell data `Planarity` and `AngleDefect`
 * recomputed, point data `Displacement` (distance moved) and `Closeness` (distance to the
 * reference); field data `Converged`, `Iterations`, `QuadFraction`, `MaxPlanarity`,
 * `MeanPlanarity`, `MaxAbsAngleDefect`, `MeanCloseness`, `MaxCloseness` (absolute),
 * `ReferenceDiagonal`, `NumberOfFixedVertices`, and the iteration history (one tuple per
 * iteration, the input first): `HistoryMaxPlanarity`, `HistoryMeanPlanarity`,
 * `HistoryMaxAngleDefect` (over the faces the input has convex), `HistoryCloseness`,
 * `HistoryFairness` (closeness, and the rest of the energy: fairness,
 * anchor, convexity, edge length; in units of the mean edge length squared).
 * Not reaching Tolerance within MaxIterations, or an angle defect that stops falling, is not an
 * error: see `Converged`. An input
 * without polygons passes through unchanged (with the arrays and the summary).
 *
 * Threads: closest points and constraints in parallel; results do not depend on their number.
 */
#ifndef vtkPQPlanarizer_h
#define vtkPQPlanarizer_h

#include "PQMeshFiltersModule.h"                // For export macro
#include "Planarization/PlanarizationOptions.h" // For the defaults and ranges
#include "vtkPolyDataAlgorithm.h"

#include <string>

class PQMESHFILTERS_EXPORT vtkPQPlanarizer : public vtkPolyDataAlgorithm
{
public:
  static vtkPQPlanarizer* New();
  vtkTypeMacro(vtkPQPlanarizer, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SolverType
  {
    SQP = 0,
    PENALTY = 1
  };
  enum ConstraintType
  {
    DIAGONAL_DISTANCE = 0,
    ANGLE_SUM = 1
  };
  enum FixedVerticesType
  {
    FIX_NONE = 0,
    FIX_CORNERS = 1,
    FIX_BOUNDARY = 2
  };

  ///@{
  /// SQP (Newton–KKT, 4.29–4.33) or the penalty method (4.34). Default: SQP.
  vtkSetClampMacro(Solver, int, SQP, PENALTY);
  vtkGetMacro(Solver, int);
  void SetSolverToSQP() { this->SetSolver(SQP); }
  void SetSolverToPenalty() { this->SetSolver(PENALTY); }
  ///@}

  ///@{
  /// The planarity constraint: the signed distance between the diagonals over their mean
  /// length, or the thesis' angle sum Σα − 2π (4.28). Default: DIAGONAL_DISTANCE.
  vtkSetClampMacro(Constraint, int, DIAGONAL_DISTANCE, ANGLE_SUM);
  vtkGetMacro(Constraint, int);
  ///@}

  ///@{
  /// Weights of closeness (4.25), fairness (4.26), of the anchor that keeps vertices from
  /// sliding along the surface (relative to each vertex's shortest edge) and of the penalty on
  /// reflex corners (its starting value: raised where a corner stays reflex; it also keeps edges
  /// from collapsing; 0 turns both off). Defaults: 1, 0.1, 0.1, 1e4.
  vtkSetClampMacro(CloseWeight, double, pqmesh::PlanarizationOptions::CloseWeightRange.Min,
    pqmesh::PlanarizationOptions::CloseWeightRange.Max);
  vtkGetMacro(CloseWeight, double);
  vtkSetClampMacro(FairWeight, double, pqmesh::PlanarizationOptions::FairWeightRange.Min,
    pqmesh::PlanarizationOptions::FairWeightRange.Max);
  vtkGetMacro(FairWeight, double);
  vtkSetClampMacro(AnchorWeight, double, pqmesh::PlanarizationOptions::AnchorWeightRange.Min,
    pqmesh::PlanarizationOptions::AnchorWeightRange.Max);
  vtkGetMacro(AnchorWeight, double);
  vtkSetClampMacro(ConvexityWeight, double, pqmesh::PlanarizationOptions::ConvexityWeightRange.Min,
    pqmesh::PlanarizationOptions::ConvexityWeightRange.Max);
  vtkGetMacro(ConvexityWeight, double);
  ///@}

  ///@{
  /// The corners of every face (triangles too) are kept from closing below this angle
  /// (degrees; a corner the input has sharper, from closing further), with the convexity
  /// weight, raised where a planar iterate still has such a corner: planarity is not bought
  /// with slivers. 0 turns it off. Default 25.
  vtkSetClampMacro(MinimumCornerAngle, double,
    pqmesh::PlanarizationOptions::MinimumCornerAngleRange.Min,
    pqmesh::PlanarizationOptions::MinimumCornerAngleRange.Max);
  vtkGetMacro(MinimumCornerAngle, double);
  ///@}

  ///@{
  /// Stop when the largest Planarity is at most Tolerance and the largest |AngleDefect| of
  /// the faces the input has convex at most ConstraintTolerance (for ANGLE_SUM also every
  /// |Σα − 2π|). Defaults: 1e-3, 5e-4.
  vtkSetClampMacro(Tolerance, double, pqmesh::PlanarizationOptions::ToleranceRange.Min,
    pqmesh::PlanarizationOptions::ToleranceRange.Max);
  vtkGetMacro(Tolerance, double);
  vtkSetClampMacro(ConstraintTolerance, double,
    pqmesh::PlanarizationOptions::ConstraintToleranceRange.Min,
    pqmesh::PlanarizationOptions::ConstraintToleranceRange.Max);
  vtkGetMacro(ConstraintTolerance, double);
  ///@}

  ///@{
  /// At most this many iterations. Default: 100.
  vtkSetClampMacro(MaxIterations, int, pqmesh::PlanarizationOptions::MaxIterationsRange.Min,
    pqmesh::PlanarizationOptions::MaxIterationsRange.Max);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /// Which vertices stay: none, the boundary's corners (it turns by more than CornerAngle
  /// degrees there) or the whole boundary (remark 4.3). Defaults: FIX_NONE, 30.
  vtkSetClampMacro(FixedVertices, int, FIX_NONE, FIX_BOUNDARY);
  vtkGetMacro(FixedVertices, int);
  vtkSetClampMacro(CornerAngle, double, pqmesh::PlanarizationOptions::CornerAngleRange.Min,
    pqmesh::PlanarizationOptions::CornerAngleRange.Max);
  vtkGetMacro(CornerAngle, double);
  ///@}

  ///@{
  /// A point-data array of input 0 whose non-zero values mark more fixed vertices (the user
  /// mask of remark 4.3); ignored when the input has no such array. Default: "Fixed".
  vtkSetStdStringFromCharMacro(FixedArrayName);
  vtkGetCharFromStdStringMacro(FixedArrayName);
  ///@}

  ///@{
  /// Take the fairness rows from the point data `LineIds` (stage 5) when present. Default: on.
  vtkSetMacro(UseLineIds, bool);
  vtkGetMacro(UseLineIds, bool);
  vtkBooleanMacro(UseLineIds, bool);
  ///@}

  /// The reference surface (input 1).
  void SetReferenceConnection(vtkAlgorithmOutput* output);
  void SetReferenceData(vtkDataObject* reference);

protected:
  vtkPQPlanarizer();
  ~vtkPQPlanarizer() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Solver = int(pqmesh::PlanarizationOptions().Solver);
  int Constraint = int(pqmesh::PlanarizationOptions().Constraint);
  double CloseWeight = pqmesh::PlanarizationOptions().CloseWeight;
  double FairWeight = pqmesh::PlanarizationOptions().FairWeight;
  double AnchorWeight = pqmesh::PlanarizationOptions().AnchorWeight;
  double ConvexityWeight = pqmesh::PlanarizationOptions().ConvexityWeight;
  double MinimumCornerAngle = pqmesh::PlanarizationOptions().MinimumCornerAngle;
  double Tolerance = pqmesh::PlanarizationOptions().Tolerance;
  double ConstraintTolerance = pqmesh::PlanarizationOptions().ConstraintTolerance;
  int MaxIterations = pqmesh::PlanarizationOptions().MaxIterations;
  int FixedVertices = int(pqmesh::PlanarizationOptions().Fix);
  double CornerAngle = pqmesh::PlanarizationOptions().CornerAngle;
  std::string FixedArrayName = "Fixed";
  bool UseLineIds = true;

private:
  vtkPQPlanarizer(const vtkPQPlanarizer&) = delete;
  void operator=(const vtkPQPlanarizer&) = delete;
};

#endif
