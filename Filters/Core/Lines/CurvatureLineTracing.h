// Evenly spaced networks of (relative) principal curvature lines on a triangle mesh (thesis
// 4.2.3, 4.2.4): integral lines of both direction fields of a tensor field, traced on the mesh
// itself, spaced by the local curvature (4.23, 4.24) or a target spacing.
//
// Field. Inside a face the corner tensors are carried into the face's plane (FacePlaneTensors.h)
// and interpolated linearly; the line direction at a point is the eigenvector of the
// interpolated tensor for its larger (family 1) or smaller (family 2) eigenvalue. Relative
// tensors are not symmetric and their directions not orthogonal; the eigenvectors are still
// real where the tensor is anisotropic. A line field has no sign: each step takes the sign
// closest to the previous step's direction.
//
// Integration. LineIntegration::FaceSegments is the thesis' method (4.2.3, after [13]): one
// straight segment per face, along the direction at the face's centroid, from the entry point
// to the exit edge. LineIntegration::RungeKutta (default) integrates the interpolated field
// with classical 4th-order Runge–Kutta steps in the face's plane. A step that would leave the
// face is shortened until it ends on the edge (false position on the step length, to 1e-12 in
// barycentric coordinates),
// and the line continues in the neighbour face with its direction unfolded about the shared
// edge. (Up to four false-position iterations, to 1e-12 in barycentric coordinates; where a
// stage point has no real direction, the chord's exit.) Step lengths are StepFactor times the
// face's mean edge length, scaled down with the anisotropy (the deviator norm relative to the
// tensor's size, 4.5 and 4.14) so that they shrink near umbilics, and halved while the four
// Runge–Kutta directions disagree by more than MaximumTurn. Every sample lies on a face of the
// mesh: points on the edges where the line crosses, and step ends inside faces.
//
// Stopping (4.2.3). A line is traced from its seed in both directions until, at each end:
//   kBoundary        it reaches the mesh boundary;
//   kTooClose        it comes closer than StopFactor × d to a line of the same family, d the
//                    optimal spacing at that point (below); near an umbilic (within 2 d) the
//                    distance shrinks linearly to 0 at the umbilic, as lines meet there
//                    anyway (so lines radiating from it keep an angle, not a distance);
//   kSelfClose       the same, to a part of itself more than 4 StopFactor d away along it;
//   kUmbilicFace     it enters a face that contains an umbilic (a separatrix line instead
//                    ends at its umbilic);
//   kIsotropic       the anisotropy falls below IsotropyThreshold, no step length keeps the
//                    direction within MaximumTurn (the field turns faster than the mesh
//                    resolves), or nine steps in a row do not move (neighbouring faces send the
//                    line back across their common edge);
//   kClosedLoop      having been away, it returns to within half an edge of its seed heading
//                    the same way, in the seed's face or a neighbour: the line then ends exactly
//                    at the seed point and is reported Closed (no seam overlap, no backward
//                    part);
//   kMaximumLength   it is longer than MaximumLength (or has taken 64 steps per mean edge of
//                    MaximumLength: a bound on the work);
//   kInvalidField    it enters a face with an invalid corner tensor or with corner normals
//                    that disagree with the face.
// A line shorter than MinimumLengthFactor × d is removed; its seed is tried once more with
// the stopping distance halved (lines squeezed between others), and dropped if still short. A
// short closed line is not retried (it is the same loop at any stopping distance), and seeds
// within d / 2 of it are not traced; nor is a seed where MinimumLengthFactor × d exceeds
// MaximumLength (no line is longer): a minimum no line can reach costs no tracing. Once the
// removed lines add up to ten times the length of a whole network (2 × area / median d), the
// seeding stops (RejectionBudgetExhausted): a minimum longer than the surface's lines are
// costs ten networks' tracing, not one per vertex.
//
// Spacing (4.23, 4.24). The optimal distance between lines of family a at p is
//   d = 2 sqrt(ε (2 / (c + |kn|) − ε)),
// kn the normal curvature of S in the other family's direction (lines of family 1 are spaced
// along e2), ε the largest deviation of a chord from the surface (Epsilon), c the cap in flat
// regions (FlatCurvature); where ε ≥ 1 / (c + |kn|) it is the osculating circle's diameter,
// 2 / (c + |kn|). With Spacing > 0 the distance is that constant instead. Either is at least a
// quarter of the mean edge length (denser lines carry nothing the interpolation does not, and
// the bound keeps the work finite for a spacing given in the wrong units).
//
// Seeding (4.2.4). A priority queue: lower hierarchy level first, then the larger ratio of the
// seed's actual distance to the nearest line of its family to the optimal distance. A seed
// whose ratio has fallen below SeedFactor is dropped. Initial seeds (level 0): the
// separatrices of the umbilics (one line along each, family 1 on the ray returned by the
// umbilic detection, family 2 on the opposite ray) or, with InitialSeeds::Anisotropic or on a
// component without umbilics, both families through the most anisotropic vertex of each
// component; user seeds are level 0 too. A line of level l seeds level l + 1: type 1 seeds of
// the other family along it, spaced by the other family's d; type 2 seeds of its own family
// at distance d on both sides, reached by tracing the other family's line for d. When the
// queue is empty a fill pass visits the vertices (most anisotropic first) and seeds both
// families wherever the nearest line of a family is farther than FillFactor × d, running the
// queue again after each.
//
// Proximity. Every sample is added to a growing k-d forest of its family as it is traced
// (GrowingPointIndex.h), so each step's query costs O(log² N); no all-pairs scans.
//
// Coverage. Afterwards, for each family, the share of the surface's area (vertex areas: a third
// of the adjacent faces') whose distance to the nearest line of that family exceeds 1.5 × d.
//
// Domain. In Domain::Conformal (and Automatic with a map given) the lines are integrated in the
// surface's spectral conformal parameter plane (ConformalParameterization.h: the map given, else
// solved) instead of across its faces: the field carried there and made smooth by a
// moving-least-squares fit, Dormand–Prince RK5(4) steps with the local error held below
// DomainTolerance mean parameter edges (ParameterSpaceTracing.h), each step cut where it crosses
// the parameter triangles' edges so that every piece lies in one face, and mapped back through the
// piecewise linear map: the points lie on the mesh as above and the network is extracted the same
// way (or in the plane: QuadExtraction.h). Seeding, spacing, the stopping rules and coverage are
// those above, measured on the surface; Integration, StepFactor and MaximumTurn do not apply (the
// step is adaptive), and a line closes when a step passes within half a mean parameter edge of its
// seed. A surface that is not a disc (or whose map cannot be computed, or folds faces over others)
// is traced on the mesh, and DomainFallback says why. Lines traced in the plane carry each point's
// (u, v) (TracedLine::Parameters).
//
// Cost: O(total samples × log² samples); the tracing is sequential (a greedy construction;
// each face's tensors are set up when a line enters it), the coverage is parallel; the result
// does not depend on the number of threads.
#pragma once

#include "Curvature/FacePlaneTensors.h"
#include "Fields/ConformalParameterization.h"
#include "Lines/LineTracingOptions.h"
#include "Mesh/TriangleMesh.h"
#include "Support/Progress.h"
#include "Umbilics/UmbilicDetection.h"

#include <cstdint>
#include <string>
#include <vector>

namespace pqmesh
{

/// Why a line's end stopped (the stage's Termination codes; see Stopping above).
enum LineTermination : int
{
  kBoundary = 1,
  kTooClose = 2,
  kSelfClose = 3,
  kUmbilicFace = 4,
  kIsotropic = 5,
  kClosedLoop = 6,
  kMaximumLength = 7,
  kInvalidField = 8,
};

/// Where a line's seed came from.
enum SeedKind : int
{
  kSeedSeparatrix = 0,  ///< an umbilic's separatrix (initial)
  kSeedAnisotropic = 1, ///< the most anisotropic vertex (initial)
  kSeedUser = 2,
  kSeedType1 = 3, ///< along a line of the other family
  kSeedType2 = 4, ///< beside a line of the same family
  kSeedFill = 5   ///< the fill pass
};

/// A seed the user gives: a point near the surface and the families to trace from it.
struct UserSeed
{
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  /// 1 or 2; 0 for both.
  int Family = 0;
};

/// One traced line. Points and Faces have the same length; Faces[i] is the face that holds the
/// segment from point i to point i + 1 (for the last point, the face of the segment ending
/// there), and point i lies on it.
struct TracedLine
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<Index> Faces;
  int Family = 1;
  int Level = 0;
  SeedKind Seed = kSeedUser;
  /// Why the first and the last point ended the line (the first point of a separatrix line is
  /// its umbilic: kUmbilicFace; of a closed line: kClosedLoop).
  LineTermination StartTermination = kBoundary;
  LineTermination EndTermination = kBoundary;
  /// The last point connects back to the first (which is not repeated).
  bool Closed = false;
  double Length = 0;
  /// Traced in the conformal plane: each point's (u, v) in the map (one per point); else empty.
  std::vector<Eigen::Vector2d> Parameters;
};

struct LineTracingResult
{
  std::vector<TracedLine> Lines;
  /// Lines per family (index 0: family 1).
  std::array<Index, 2> NumLines{ 0, 0 };
  /// Lines removed for being too short (their retries included).
  Index NumRejected = 0;
  Index NumSeedsTried = 0;
  /// Seeds not traced because their line could not reach MinimumLengthFactor × d: d that
  /// large exceeds MaximumLength, or the seed lies on a closed line already removed as short.
  Index NumSeedsTooShort = 0;
  /// No line can be long enough anywhere: MinimumLengthFactor × the smallest d exceeds
  /// MaximumLength (then there are no lines, and no time was spent tracing them).
  bool MinimumLengthUnreachable = false;
  /// The removed lines reached ten times the length of a whole network (2 × area / median d)
  /// and the seeding stopped there: MinimumLengthFactor asks for lines longer than the
  /// surface's lines are; the network is what was found until then.
  bool RejectionBudgetExhausted = false;
  /// Per family, the share of the area farther than 1.5 d from that family's lines (see
  /// Coverage above), in [0, 1].
  std::array<double, 2> UncoveredFraction{ 0, 0 };
  /// The values the automatic options resolved to.
  double Epsilon = 0;
  double FlatCurvature = 0;
  double MaximumLength = 0;
  /// The smallest, median and largest optimal distance d over the valid vertices.
  double MinimumSpacing = 0;
  double MedianSpacing = 0;
  double MaximumSpacing = 0;
  /// The domain the lines were integrated in, and why not the one asked for ("" when it was).
  pqmesh::Domain Domain = pqmesh::Domain::Surface;
  std::string DomainFallback;
  /// Traced in the plane: the map (per vertex (u, v)), its area-weighted mean angle distortion
  /// σ1 / σ2 (1 for a map that was given), whether it was solved here (not given), and the
  /// Runge–Kutta steps accepted and rejected over all walks.
  Eigen::Matrix2Xd Parameters;
  double MeanAngleDistortion = 1;
  bool MapSolved = false;
  Index NumSteps = 0;
  Index NumRejectedSteps = 0;
};

/// Traces a network of lines of `field` on `mesh`. `surface` is S's classical curvature (its
/// normal curvature sets the spacing, 4.23); for a classical network pass the same view twice.
/// `umbilics` (stage 3's result for `field`) give the initial seeds and the faces where lines
/// stop. `parameters` (optional): a conformal map of `mesh` (one (u, v) per vertex) for the
/// Conformal and Automatic domains; Conformal solves one without it. Throws InputError when a
/// field's size does not match the mesh, a given map does not, or an option is out of range,
/// CancelledError when `progress` asks to stop.
LineTracingResult TraceCurvatureLines(const TriangleMesh& mesh, const PrincipalFieldView& field,
  const PrincipalFieldView& surface, const std::vector<Umbilic>& umbilics,
  const LineTracingOptions& options = {}, const std::vector<UserSeed>& seeds = {},
  const ProgressCallback& progress = {}, const Eigen::Matrix2Xd* parameters = nullptr);

} // namespace pqmesh
