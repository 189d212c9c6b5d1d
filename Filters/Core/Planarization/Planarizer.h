// The planarizer's state (internal to Filters/Core/Planarization; Planarization.h is the stage's
// interface): PlanarizerEnergy.cxx sets it up and evaluates the objective (closeness, fairness,
// anchor, convexity guards) and the constraints with their derivatives; PlanarizerSolver.cxx
// iterates (SQP with a merit line search, or the quadratic penalty) and measures each iterate.
#pragma once

#include "Planarization/PlanarizationProblem.h"
#include "Planarization/ReferenceProjector.h"
#include "Planarization/SymmetricSystem.h"
#include "Support/Progress.h"

#include <Eigen/CholmodSupport>

#include <array>
#include <memory>
#include <vector>

namespace pqmesh
{
namespace planarization
{

// Supernodal: the factorisation is the cost of an iteration, and CHOLMOD's is several times
// faster than Eigen's simplicial one on these matrices (planarization.md).
using SparseCholesky = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>;

/// The edges of faces of four or more corners are kept from shrinking below this fraction of
/// their input length (see Shortfall).
constexpr double kShortestEdge = 0.25;
/// Planar iterates without a tenth off the largest angle defect after which the run stops.
constexpr int kStalledSteps = 3;
/// The largest weight a reflex corner's penalty is raised to.
constexpr double kMaxTurnWeight = 1e12;

/// The KKT regularisation δ (constraints are dimensionless, the Hessian is in 1/L²).
constexpr double kDelta = 1e-7;

class Planarizer
{
public:
  Planarizer(const PolygonMesh& mesh, const TriangleMesh& reference, Problem problem,
    const PlanarizationOptions& options);

  PlanarizationResult Run(const ProgressCallback& progress);

private:
  void AddCoupling(std::vector<std::array<Index, 2>>& couplings, Index a, Index b) const;

  /// False for a zero pivot (the caller shifts the Hessian and tries again).
  bool Factorize(SparseCholesky& solver, bool& analysed);

  void Project(const Points& x) { Projector.Project(x, FreeVertices, Feet); }

  std::array<Vector3, 4> CornersOf(const Points& x, std::size_t k) const
  {
    const auto& c = Setup.Constraints[k].Corners;
    return { x.col(c[0]), x.col(c[1]), x.col(c[2]), x.col(c[3]) };
  }

  void FreezeScales(const Points& x)
  {
    for (std::size_t k = 0; k < Setup.Constraints.size(); ++k)
    {
      Scales[k] = DiagonalScale(CornersOf(x, k));
    }
  }

  void EvaluateConstraints(const Points& x);

  /// ½ wclose Σ ⟨v − p, n⟩² / L² and ½ wfair Σ ‖second difference‖² / L².
  std::array<double, 2> Objective(const Points& x) const;

  /// The turn of guarded corner k (see CornerTurn); 0 for an unguarded one or a collapsed edge.
  double Turn(const Points& x, std::size_t k, std::array<Vector3, 3>* gradient) const;

  /// How much shorter than kShortestEdge of its input length the edge (t, b) of corner k is,
  /// relative to that length; non-negative when it is not. Planarity alone is met by
  /// collapsing the short edge of a quad with a straight corner (its diagonals then meet), so
  /// the edges of guarded faces are kept from shrinking to nothing.
  double Shortfall(const Points& x, std::size_t k, std::array<Vector3, 3>* gradient) const;

  /// cos θ − cos θ_min of corner k (θ its angle, θ_min its limit, see MinimumCornerAngle):
  /// positive when the corner is sharper than its limit; −1 for an unguarded corner.
  double AngleExcess(const Points& x, std::size_t k, std::array<Vector3, 3>* gradient) const;

  /// Adds weight · ∇r ∇rᵀ of a guard r over the corner's vertices (Gauss–Newton).
  void AddGuardOuter(std::size_t k, double weight, const std::array<Vector3, 3>& dr);

  Eigen::VectorXd ObjectiveGradient(const Points& x) const;

  void AssembleObjectiveHessian(const Points& x);

  void AddConstraintGradient(Eigen::VectorXd& g, int k, double factor) const;

  /// ρ gᵀg over the constraint's free corners (Gauss–Newton).
  void AddConstraintOuter(std::size_t k, double rho);

  /// λ_k ∇²c_k of a DiagonalDistance constraint.
  void AddConstraintHessian(const Points& x, std::size_t k, double multiplier);

  Points Apply(const Points& x, const Eigen::VectorXd& h, double length) const;

  double ConstraintNorm(const Points& x, bool squared);

  double Penalized(const Points& x, double rho)
  {
    const auto f = Objective(x);
    return f[0] + f[1] + 0.5 * rho * ConstraintNorm(x, true);
  }

  double Merit(const Points& x, double nu)
  {
    const auto f = Objective(x);
    return f[0] + f[1] + nu * ConstraintNorm(x, false);
  }

  /// A quadratic penalty leaves a corner reflex by about force / weight, and a planar face
  /// with a reflex corner keeps an angle defect of twice its turn: at a planar iterate, the
  /// weight of every reflex guarded corner of a face still over the angle-defect tolerance is
  /// raised a hundredfold (up to kMaxTurnWeight), so the penalty tends to the hard constraint
  /// where it is needed and nowhere else. False when nothing was raised.
  bool StiffenReflexCorners(const Points& x);

  /// The same for the corner-angle guard: at a planar iterate, the weight of every corner still
  /// sharper than its limit (by more than 1e-3 in cosine) is raised a hundredfold (up to
  /// kMaxTurnWeight). False when nothing was raised.
  bool StiffenSharpCorners(const Points& x);

  PlanarizationStep Measure(const Points& x);

  const PlanarizationOptions& Options;
  const PolygonMesh& Mesh;
  Problem Setup;
  ReferenceProjector Projector;
  std::vector<Index> FreeVertices;
  std::vector<Index> FreeIndex;
  std::vector<std::array<Index, 4>> ConstraintFree;
  std::vector<char> Movable; ///< per face: has a free corner
  /// Per face: every corner convex or straight in the input (see TurnNormals).
  std::vector<char> ConvexInInput;
  std::unique_ptr<SymmetricSystem> System;
  std::vector<ConstraintValue> Values;
  std::vector<double> Scales;
  std::vector<Vector3> TurnNormals; ///< the guarded corners' frozen face normals (0: unguarded)
  std::vector<double> EdgeFloors;   ///< kShortestEdge of the input length of each corner's edge
  std::vector<double> TurnWeights;  ///< their convexity weights (see StiffenReflexCorners)
  std::vector<double> CosineLimits; ///< cos θ_min per corner (above 1: unguarded)
  std::vector<double> AngleWeights; ///< the corner-angle guard's weights (StiffenSharpCorners)
  std::vector<ReferenceProjector::Foot> Feet;
  double InvLength2 = 1;
  std::vector<double> AnchorScale; ///< 1 / (shortest edge)² per free vertex
};

} // namespace planarization
} // namespace pqmesh
