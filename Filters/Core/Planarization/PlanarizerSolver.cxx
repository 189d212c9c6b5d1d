// Stage 6: the iterations (SQP with a merit line search, or the quadratic penalty), each iterate
// measured.
#include "Planarization/Planarizer.h"

#include "Mesh/PolygonQuality.h"
#include "Support/Error.h"
#include "Support/Parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <string>

namespace pqmesh
{
namespace planarization
{

PlanarizationResult Planarizer::Run(const ProgressCallback& progress)
{
  PlanarizationResult result;
  Points x = Mesh.Coordinates;
  const Index numFree = static_cast<Index>(FreeVertices.size());
  const bool penalty = Options.Solver == PlanarizationSolver::Penalty;
  double rho = 10.0; // penalty weight
  double nu = 0.0;   // merit weight
  double mu = 1e-6;  // damping, in units of the closeness Hessian
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(static_cast<Index>(Setup.Constraints.size()));
  SparseCholesky solver;
  solver.cholmod().print = 0; // a failed factorisation is expected and handled: no messages
  // AMD only: as fast as METIS here (planarization.md) and its analysis is cheaper.
  solver.cholmod().nmethods = 1;
  solver.cholmod().method[0].ordering = CHOLMOD_AMD;
  bool analysed = false;
  double lastStep = 0;
  double smallestDefect = std::numeric_limits<double>::infinity(); // over planar iterates
  int stalled = 0; // planar iterates since the angle defect last fell by a tenth
  for (int iteration = 0;; ++iteration)
  {
    ReportProgress(progress, std::min(1.0, iteration / std::max(1.0, 1.0 * Options.MaxIterations)));
    Project(x);
    PlanarizationStep step = Measure(x);
    step.StepLength = lastStep;
    step.Weight = penalty ? rho : nu;
    result.History.push_back(step);
    result.Iterations = iteration;
    // DiagonalDistance constraints are the signed Planarity: Tolerance covers them. The
    // angle defect too: a planar face bent at a straight corner (a T-junction) has a tiny
    // Planarity but a defect of the order of the bend, which more steps remove.
    if (step.MaxPlanarity <= Options.Tolerance &&
        (Options.Constraint != PlanarityConstraint::AngleSum ||
          step.MaxConstraint <= Options.ConstraintTolerance))
    {
      // Without the convexity penalty nothing keeps a T-junction's corner from folding: the
      // stop is on planarity alone then, as the thesis' is.
      // Corners sharper than the guard allows are stiffened first: planarity is not to be
      // bought with slivers.
      const bool sharpened = StiffenSharpCorners(x);
      if (!sharpened &&
          (step.MaxAngleDefect <= Options.ConstraintTolerance || Options.ConvexityWeight == 0))
      {
        result.Converged = true;
        break;
      }
      if (sharpened || StiffenReflexCorners(x))
      {
        stalled = 0;
      }
      else if (step.MaxAngleDefect < 0.9 * smallestDefect)
      {
        smallestDefect = step.MaxAngleDefect;
        stalled = 0;
      }
      else if (++stalled >= kStalledSteps)
      {
        break; // planar, but faces the input's net cannot keep convex (planarization.md)
      }
    }
    if (iteration >= Options.MaxIterations || numFree == 0)
    {
      break;
    }
    // Measure froze the scales and evaluated the constraints at x.
    const bool hessian = !penalty && Options.Constraint == PlanarityConstraint::DiagonalDistance;
    Eigen::VectorXd gradient = ObjectiveGradient(x);
    if (penalty)
    {
      const double before = Penalized(x, rho);
      for (int i = 0; i < static_cast<int>(Values.size()); ++i)
      {
        AddConstraintGradient(gradient, i, rho * Values[static_cast<std::size_t>(i)].Value);
      }
      bool accepted = false;
      for (int attempt = 0; attempt < 30 && !accepted; ++attempt)
      {
        EvaluateConstraints(x); // a rejected trial left its own values behind
        AssembleObjectiveHessian(x);
        for (std::size_t k = 0; k < Values.size(); ++k)
        {
          AddConstraintOuter(k, rho);
        }
        System->AddDiagonal(mu * InvLength2);
        if (!Factorize(solver, analysed))
        {
          mu = std::max(mu * 10.0, 1e-4);
          continue;
        }
        const Eigen::VectorXd h = -solver.solve(gradient);
        if (solver.info() != Eigen::Success)
        {
          throw NumericalError("planarization: the sparse solve failed");
        }
        Points trial = Apply(x, h, 1.0);
        if (h.allFinite() && Penalized(trial, rho) < before)
        {
          x = std::move(trial);
          accepted = true;
          mu = std::max(mu / 3.0, 1e-12);
        }
        else
        {
          mu *= 4.0;
        }
      }
      if (!accepted)
      {
        break; // stagnation: reported by Converged = false and the history
      }
      lastStep = 1.0;
      // Raise ρ when the step did not halve the violation.
      const double previous = step.MaxConstraint;
      EvaluateConstraints(x);
      double now = 0;
      for (const auto& value : Values)
      {
        now = std::max(now, std::abs(value.Value));
      }
      if (now > 0.5 * previous)
      {
        rho = std::min(rho * 10.0, 1e14);
      }
    }
    else
    {
      // Newton–KKT: [H Jᵀ; J −δI] [h; λ⁺] = [−∇f; −c]. With the regularisation δ the second
      // row gives λ⁺ = (J h + c) / δ, and the first becomes the positive definite system
      // (H + JᵀJ / δ) h = −∇f − Jᵀc / δ, which a Cholesky factorisation solves; it fails
      // exactly when the KKT matrix has the wrong inertia, and H is shifted until it does not.
      const Index m = static_cast<Index>(Values.size());
      const double inverseDelta = 1.0 / kDelta;
      Eigen::VectorXd rhs = -gradient;
      for (Index k = 0; k < m; ++k)
      {
        AddConstraintGradient(rhs, k, -inverseDelta * Values[static_cast<std::size_t>(k)].Value);
      }
      bool factorised = false;
      double shift = mu;
      for (int attempt = 0; attempt < 12 && !factorised; ++attempt)
      {
        AssembleObjectiveHessian(x);
        if (hessian)
        {
          for (std::size_t k = 0; k < Values.size(); ++k)
          {
            AddConstraintHessian(x, k, lambda[static_cast<Index>(k)]);
          }
        }
        System->AddDiagonal(shift * InvLength2);
        for (std::size_t k = 0; k < Values.size(); ++k)
        {
          AddConstraintOuter(k, inverseDelta);
        }
        factorised = Factorize(solver, analysed);
        if (!factorised)
        {
          shift = std::max(shift * 10.0, 1e-4);
        }
      }
      if (!factorised)
      {
        throw NumericalError("planarization: no shift of the Hessian makes the KKT system "
                             "factorisable (are some faces degenerate?)");
      }
      const Eigen::VectorXd h = solver.solve(rhs);
      if (solver.info() != Eigen::Success || !h.allFinite())
      {
        throw NumericalError("planarization: the KKT system is singular");
      }
      Eigen::VectorXd multipliers(m);
      for (Index k = 0; k < m; ++k)
      {
        double along = Values[static_cast<std::size_t>(k)].Value;
        for (int a = 0; a < 4; ++a)
        {
          const Index j = ConstraintFree[static_cast<std::size_t>(k)][static_cast<std::size_t>(a)];
          if (j >= 0)
          {
            along += Values[static_cast<std::size_t>(k)].Gradient[a].dot(h.segment<3>(3 * j));
          }
        }
        multipliers[k] = along * inverseDelta;
      }
      nu = std::max(nu, 1.5 * (m > 0 ? multipliers.cwiseAbs().maxCoeff() : 0.0) + 1e-3);
      const double before = Merit(x, nu);
      double length = 1.0;
      bool accepted = false;
      for (int attempt = 0; attempt < 20; ++attempt, length *= 0.5)
      {
        Points trial = Apply(x, h, length);
        if (Merit(trial, nu) < before)
        {
          x = std::move(trial);
          accepted = true;
          break;
        }
      }
      if (!accepted)
      {
        break;
      }
      lastStep = length;
      lambda += length * (multipliers - lambda);
      mu = shift > mu ? shift : std::max(mu / 3.0, 1e-12);
    }
  }
  ReportProgress(progress, 1.0);
  result.Mesh.Coordinates = x;
  result.Mesh.Polygons = Mesh.Polygons;
  result.Quality = MeasurePolygonMesh(result.Mesh);
  const Index nv = Mesh.NumPoints();
  result.Displacement.resize(static_cast<std::size_t>(nv));
  for (Index v = 0; v < nv; ++v)
  {
    result.Displacement[static_cast<std::size_t>(v)] = (x.col(v) - Mesh.Coordinates.col(v)).norm();
  }
  std::vector<Index> all(static_cast<std::size_t>(nv));
  std::iota(all.begin(), all.end(), 0);
  std::vector<ReferenceProjector::Foot> feet;
  Projector.Project(x, all, feet);
  result.Closeness.resize(feet.size());
  for (std::size_t v = 0; v < feet.size(); ++v)
  {
    result.Closeness[v] = feet[v].Distance;
  }
  result.NumFixed = nv - numFree;
  result.NumConstraints = static_cast<Index>(Setup.Constraints.size());
  result.NumFairnessTriples = static_cast<Index>(Setup.Triples.size());
  return result;
}

bool Planarizer::Factorize(SparseCholesky& solver, bool& analysed)
{
  if (!analysed)
  {
    solver.analyzePattern(System->Matrix);
    analysed = true;
  }
  solver.factorize(System->Matrix);
  return solver.info() == Eigen::Success;
}

Points Planarizer::Apply(const Points& x, const Eigen::VectorXd& h, double length) const
{
  Points moved = x;
  for (std::size_t i = 0; i < FreeVertices.size(); ++i)
  {
    moved.col(FreeVertices[i]) += length * h.segment<3>(3 * static_cast<Index>(i));
  }
  return moved;
}

bool Planarizer::StiffenReflexCorners(const Points& x)
{
  bool raised = false;
  std::vector<double> defects(static_cast<std::size_t>(Mesh.NumPolygons()), -1.0);
  for (std::size_t k = 0; k < Setup.Corners.size(); ++k)
  {
    const std::size_t face = static_cast<std::size_t>(Setup.Corners[k].Face);
    if (!(TurnWeights[k] > 0 && TurnWeights[k] < kMaxTurnWeight) || !ConvexInInput[face] ||
        !Movable[face] || !(Turn(x, k, nullptr) < 0))
    {
      continue;
    }
    if (defects[face] < 0)
    {
      defects[face] = std::abs(PolygonAngleDefect(x, Mesh.Polygons.Row(Setup.Corners[k].Face)));
    }
    if (defects[face] > Options.ConstraintTolerance)
    {
      TurnWeights[k] = std::min(100.0 * TurnWeights[k], kMaxTurnWeight);
      raised = true;
    }
  }
  return raised;
}

bool Planarizer::StiffenSharpCorners(const Points& x)
{
  bool raised = false;
  for (std::size_t k = 0; k < Setup.Corners.size(); ++k)
  {
    if (AngleWeights[k] > 0 && AngleWeights[k] < kMaxTurnWeight &&
        AngleExcess(x, k, nullptr) > 1e-3)
    {
      AngleWeights[k] = std::min(100.0 * AngleWeights[k], kMaxTurnWeight);
      raised = true;
    }
  }
  return raised;
}

PlanarizationStep Planarizer::Measure(const Points& x)
{
  PlanarizationStep step;
  FreezeScales(x);
  const auto f = Objective(x);
  step.Closeness = f[0];
  step.Fairness = f[1];
  double sum = 0;
  Index counted = 0;
  for (Index face = 0; face < Mesh.NumPolygons(); ++face)
  {
    const Span<Index> c = Mesh.Polygons.Row(face);
    if (c.size() < 4 || !Movable[static_cast<std::size_t>(face)])
    {
      continue;
    }
    const double p = PolygonPlanarity(x, c);
    step.MaxPlanarity = std::max(step.MaxPlanarity, p);
    sum += p;
    ++counted;
    if (ConvexInInput[static_cast<std::size_t>(face)])
    {
      step.MaxAngleDefect = std::max(step.MaxAngleDefect, std::abs(PolygonAngleDefect(x, c)));
    }
  }
  step.MeanPlanarity = counted > 0 ? sum / counted : 0.0;
  EvaluateConstraints(x); // with the scales frozen at x above: the step starts from these
  for (const auto& v : Values)
  {
    step.MaxConstraint = std::max(step.MaxConstraint, std::abs(v.Value));
  }
  return step;
}

} // namespace planarization
} // namespace pqmesh
