// Stage 6's options with their defaults and ranges (no Eigen: the VTK filter and the command
// line take them from here).
#pragma once

#include "Support/OptionRange.h"

#include <vector>

namespace pqmesh
{

enum class PlanarizationSolver
{
  SQP,
  Penalty,
};

enum class PlanarityConstraint
{
  DiagonalDistance,
  AngleSum,
};

enum class FixedVertices
{
  None,
  /// Boundary vertices where the boundary turns by more than CornerAngle.
  Corners,
  Boundary,
};

struct PlanarizationOptions
{
  PlanarizationSolver Solver = PlanarizationSolver::SQP;
  PlanarityConstraint Constraint = PlanarityConstraint::DiagonalDistance;
  /// wclose and wfair of 4.29 (relative to the mean edge length, see above).
  double CloseWeight = 1.0;
  static constexpr OptionRange<double> CloseWeightRange{ 0, kNoUpperBound };
  double FairWeight = 0.1;
  static constexpr OptionRange<double> FairWeightRange{ 0, kNoUpperBound };
  /// Weight of ‖v − v_input‖² / L²: closeness and fairness leave vertices free to slide along
  /// the surface, and a vertex that slides past its neighbour folds its faces.
  double AnchorWeight = 0.1;
  static constexpr OptionRange<double> AnchorWeightRange{ 0, kNoUpperBound };
  /// Stop when the largest Planarity is at most this ...
  double Tolerance = 1e-3;
  static constexpr OptionRange<double> ToleranceRange{ 1e-15, kNoUpperBound };
  /// ... and the largest |AngleDefect| at most this (the thesis' 5e-4), over the faces of four
  /// or more corners none of which the input has reflex (those are left as they come); with
  /// AngleSum, the largest |c_f| too.
  double ConstraintTolerance = 5e-4;
  static constexpr OptionRange<double> ConstraintToleranceRange{ 1e-15, kNoUpperBound };
  int MaxIterations = 100;
  static constexpr OptionRange<int> MaxIterationsRange{ 0, kNoIntUpperBound };
  FixedVertices Fix = FixedVertices::None;
  /// With Fix = Corners.
  double CornerAngle = 30.0;
  static constexpr OptionRange<double> CornerAngleRange{ 0, 180 };
  /// Corners of faces with four or more corners that are convex or straight (within 1°) in
  /// the input are kept from turning reflex by the penalty ½ w · min(0, sin turn)²: planarity
  /// alone lets the straight corners of T-junctions fold into their faces. w starts at this
  /// and is raised a hundredfold (up to 1e12) for a corner still reflex at a planar iterate;
  /// the same weight keeps those faces' edges above a quarter of their length. 0 turns both
  /// off, and the stop is then on planarity alone.
  double ConvexityWeight = 1e4;
  static constexpr OptionRange<double> ConvexityWeightRange{ 0, kNoUpperBound };
  /// Planarity must not be bought with slivers: the corners of every face (triangles too) are
  /// kept from closing below this angle (degrees) by the penalty ½ w · max(0, cos θ − cos θ_min)²,
  /// w the ConvexityWeight; a corner the input has sharper is kept from closing further. 0
  /// turns it off.
  double MinimumCornerAngle = 25.0;
  static constexpr OptionRange<double> MinimumCornerAngleRange{ 0, 89 };
  /// Optional, one entry per vertex: non-zero keeps that vertex fixed (on top of Fix).
  std::vector<char> FixedMask;
};

} // namespace pqmesh
