// Stage 6's options as pqmesh and pqmesh-studio register and apply them, and its summary.
#include "StageOptions.h"

#include "vtkPQArrayNames.h"

#include "Support/ProcessMemory.h"

#include "vtkPQPlanarizer.h"

#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace pqmesh
{
namespace cli
{

void PlanarizeOptionsForCli::Register(CLI::App* sub)
{
  sub
    ->add_option(
      "--solver", Solver, "SQP (Newton–KKT, thesis 4.29–4.33) or the penalty method (4.34)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "sqp", "penalty" }));
  sub
    ->add_option("--constraint", Constraint,
      "Planarity constraint: the distance between the diagonals, or the thesis' angle sum")
    ->capture_default_str()
    ->check(CLI::IsMember({ "diagonal", "angle-sum" }));
  sub
    ->add_option("--tolerance", Tolerance,
      "Stop when every face's Planarity is at most this (and every |AngleDefect| at most 5e-4)")
    ->capture_default_str()
    ->check(InRange(PlanarizationOptions::ToleranceRange));
  sub
    ->add_option("--fix", Fix,
      "Vertices that stay: none, the boundary's corners (it turns by more than 30°) or the "
      "whole boundary")
    ->capture_default_str()
    ->check(CLI::IsMember({ "none", "corners", "boundary" }));
  sub->add_option("--w-close", CloseWeight, "Weight of closeness to the surface (4.25)")
    ->capture_default_str()
    ->check(InRange(PlanarizationOptions::CloseWeightRange));
  sub->add_option("--w-fair", FairWeight, "Weight of fairness along the lines (4.26)")
    ->capture_default_str()
    ->check(InRange(PlanarizationOptions::FairWeightRange));
  sub
    ->add_option("--w-anchor", AnchorWeight,
      "Weight of the anchor that keeps vertices from sliding along the surface")
    ->capture_default_str()
    ->check(InRange(PlanarizationOptions::AnchorWeightRange));
  sub
    ->add_option("--w-convex", ConvexityWeight,
      "Starting weight of the penalty on corners turning reflex (T-junctions folding into their "
      "faces) and of the guard on edges collapsing; 0: off, stop on planarity alone")
    ->capture_default_str()
    ->check(InRange(PlanarizationOptions::ConvexityWeightRange));
  sub
    ->add_option("--min-corner-angle", MinimumCornerAngle,
      "Keep face corners from closing below this angle (degrees; a corner sharper in the input "
      "from closing further): planarity is not bought with slivers; 0: off")
    ->capture_default_str()
    ->check(InRange(PlanarizationOptions::MinimumCornerAngleRange));
  sub->add_option("--max-iterations", MaxIterations, "Stop after this many iterations")
    ->capture_default_str()
    ->check(InRange(PlanarizationOptions::MaxIterationsRange));
}

void PlanarizeOptionsForCli::Apply(vtkPQPlanarizer* filter) const
{
  filter->SetSolver(Solver == "penalty" ? vtkPQPlanarizer::PENALTY : vtkPQPlanarizer::SQP);
  filter->SetConstraint(
    Constraint == "angle-sum" ? vtkPQPlanarizer::ANGLE_SUM : vtkPQPlanarizer::DIAGONAL_DISTANCE);
  filter->SetTolerance(Tolerance);
  const std::map<std::string, int> fix = { { "none", vtkPQPlanarizer::FIX_NONE },
    { "corners", vtkPQPlanarizer::FIX_CORNERS }, { "boundary", vtkPQPlanarizer::FIX_BOUNDARY } };
  filter->SetFixedVertices(fix.at(Fix));
  filter->SetCloseWeight(CloseWeight);
  filter->SetFairWeight(FairWeight);
  filter->SetAnchorWeight(AnchorWeight);
  filter->SetConvexityWeight(ConvexityWeight);
  filter->SetMinimumCornerAngle(MinimumCornerAngle);
  filter->SetMaxIterations(MaxIterations);
}

std::string PlanarizeSummary(vtkPolyData* pq)
{
  std::ostringstream out;
  const double diagonal = FieldValue(pq, names::ReferenceDiagonal);
  out << (FieldValue(pq, names::Converged) == 1 ? "converged" : "NOT converged") << " in "
      << static_cast<int>(FieldValue(pq, names::Iterations)) << " iterations; planarity max "
      << std::setprecision(3) << FieldValue(pq, names::MaxPlanarity) << " mean "
      << FieldValue(pq, names::MeanPlanarity) << ", |angle defect| max "
      << FieldValue(pq, names::MaxAbsAngleDefect) << ", closeness mean " << std::fixed
      << std::setprecision(3) << 100 * FieldValue(pq, names::MeanCloseness) / diagonal << "% max "
      << 100 * FieldValue(pq, names::MaxCloseness) / diagonal << "% of the diagonal"
      << FabricationSummary(pq);
  return out.str();
}

} // namespace cli
} // namespace pqmesh
