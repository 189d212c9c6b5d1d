// Curvature lines traced in a disc's conformal parameter domain (Documentation/fields.md;
// thesis 4.2.2 and chapter 8 name the dependence of on-mesh tracing on the triangulation): the
// (relative) tensor field is carried into the plane of ConformalParameterization.h, made a smooth
// function of the parameters there, and integrated with an adaptive Runge–Kutta scheme of order
// 5(4); the lines are mapped back onto the mesh.
//
// Field in the plane. At each vertex the map's differential J_v (the 2 × 2 least-squares fit of
// the parameter differences to the tangent-plane differences over its one-ring) carries the
// tensor T (in CurvatureField / relative layout, FacePlaneTensors.h's TensorInBasis) to
//     T_uv = J_v T J_v⁻¹,
// whose eigenvectors are J_v e1, J_v e2 (a conformal J_v is a similarity, so angles and the
// non-orthogonality of relative directions are kept). At a point q of the plane the four
// entries of T_uv are a moving-least-squares fit, linear in (u, v) − q, over the vertices within
// a radius of 1.5 mean parameter edge lengths (at least the 12 nearest), with the compact weight
// (1 − d²/r²)⁴: smooth across the faces, exact for a linearly varying tensor. (A radius of 2.5
// made the lines of two triangulations no closer and those of estimated tensors up to 1.6 times
// farther from the exact ones: Documentation/fields.md.) The direction of
// family 1 (2) is the eigenvector of the larger (smaller) eigenvalue, its sign taken towards the
// previous step.
//
// Integration. Dormand–Prince RK5(4) on the unit direction field with the local error per step
// held below Tolerance × the mean parameter edge length (steps between 1e-3 and 1 mean edge
// lengths; the points are sampled so), from the seed in both directions. A line stops where it
// leaves the domain (the last step is bisected onto the boundary), where the anisotropy (k1 − k2) /
// (|k1| + |k2| + κ0) is below IsotropyThreshold, when it closes (back within half an edge of its
// seed, heading the same way, after having left it), when it comes back within half an edge of a
// part of itself more than four edges away along it (kSelfClose: a line winding around an umbilic),
// or at MaximumLength (measured on the surface). Points are mapped back by locating them in the
// parameter domain's triangles (a walk from the previous face, a k-d tree of face centres when it
// fails) and their barycentric coordinates.
//
// Cost: a k-d tree query and a 3 × 3 solve per field evaluation, six evaluations per step (the
// seventh stage is the next step's first); the
// lines are independent, traced in parallel; the result does not depend on the thread count.
#pragma once

#include "Curvature/FacePlaneTensors.h"
#include "Lines/CurvatureLineTracing.h"
#include "Mesh/PointIndex.h"
#include "Mesh/TriangleMesh.h"

#include <vector>

namespace pqmesh
{

struct ParameterSpaceTracingOptions
{
  /// Local error per step, in mean parameter edge lengths.
  double Tolerance = 1e-4;
  /// Lines stop where the anisotropy is below this (κ0 as in LineTracingOptions).
  double IsotropyThreshold = 0.01;
  /// On the surface; 0: 10 bounding-box diagonals.
  double MaximumLength = 0;
  /// The moving-least-squares radius in mean parameter edge lengths.
  double FitRadius = 1.5;
};

/// A point of the parameter domain in one of its faces (barycentric in the face's corner order).
struct PlaneLocation
{
  Index Face = kInvalidIndex;
  Eigen::Vector3d Barycentric = Eigen::Vector3d::Zero();
};

/// The field's direction at a point of the plane.
struct PlaneSample
{
  bool Inside = false;
  bool Anisotropic = false;
  /// No usable tensor here (too few valid vertices near, or complex eigenvalues).
  bool Invalid = false;
  Eigen::Vector2d Direction = Eigen::Vector2d::Zero();
  PlaneLocation Where;
};

/// How an adaptive step ended.
enum class PlaneStepStatus
{
  Accepted,
  Boundary,  ///< the line left the domain; the walk ends on its boundary
  Isotropic, ///< the field has no direction ahead
  Invalid    ///< no usable tensor ahead
};

/// A straight segment of the plane cut at the parameter triangles' edges.
struct PlaneCrossings
{
  enum Ends
  {
    Reached,  ///< the last piece ends at the segment's end
    Boundary, ///< the segment leaves the domain (a reflex boundary between two stage points):
              ///< the last piece ends on the boundary edge it leaves by
    Lost      ///< rounding left the walk without an exit: the pieces stop short
  };
  /// Each piece's end, located in the face the piece lies in (an edge point: in the face entered).
  std::vector<PlaneLocation> Pieces;
  Ends End = Reached;
};

/// The state of one line's integration in the plane.
struct PlaneWalk
{
  Eigen::Vector2d Point = Eigen::Vector2d::Zero();
  Eigen::Vector2d Direction = Eigen::Vector2d::Zero(); ///< unit
  PlaneLocation Where;
  double Step = 0; ///< the next step's length in the plane
  Index Steps = 0; ///< accepted
  Index Rejected = 0;
};

/// The (relative) line field carried into the parameter plane and made smooth there (see the
/// top of this header): the field evaluation, the Dormand–Prince step and the point location
/// that TraceInParameterSpace and the network tracer's conformal domain (CurvatureLineTracing.h)
/// share. Read-only after construction: one object serves all threads.
class ConformalPlaneField
{
public:
  /// `mesh`, `parameters` and `field` must outlive the object.
  ConformalPlaneField(const TriangleMesh& mesh, const Eigen::Matrix2Xd& parameters,
    const PrincipalFieldView& field, const ParameterSpaceTracingOptions& options);

  double MeanEdgeLength() const { return EdgeLength; } ///< in the plane
  /// The mean length of face f's edges in the plane.
  double FaceEdgeLength(Index f) const;
  double MeanSurfaceEdgeLength() const { return SurfaceEdgeLength; } ///< on the surface

  /// Barycentric coordinates of q in face f's parameter triangle.
  Eigen::Vector3d Barycentric(Index f, const Eigen::Vector2d& q) const;
  /// The face holding q: a walk from `hint`, then the faces of the nearest centres (Face
  /// kInvalidIndex outside the domain).
  PlaneLocation Locate(const Eigen::Vector2d& q, Index hint) const;
  Eigen::Vector2d ToPlane(const PlaneLocation& where) const;
  Eigen::Vector3d ToSurface(const PlaneLocation& where) const;
  /// A tangent vector of face f carried into the plane by the face's affine map.
  Eigen::Vector2d TangentToPlane(Index f, const Eigen::Vector3d& tangent) const;

  /// The direction of `family` at q, its sign towards `heading`.
  PlaneSample At(
    const Eigen::Vector2d& q, int family, const Eigen::Vector2d& heading, Index hint) const;
  /// Starts `walk` at `where` along `family`, its sign towards `heading` (a plane direction);
  /// Accepted, or why the line cannot start there (Invalid for a zero heading).
  PlaneStepStatus Start(
    const PlaneLocation& where, int family, const Eigen::Vector2d& heading, PlaneWalk& walk) const;
  /// One accepted step (rejected ones retried with a smaller step). On Boundary the walk has
  /// moved onto the boundary (by bisection) if it could; on Isotropic and Invalid it has not
  /// moved.
  PlaneStepStatus Advance(PlaneWalk& walk, int family) const;
  /// The points where the segment from `from` (its start, in from.Face) to b crosses the edges
  /// of the parameter triangulation, each located in the face the segment enters, then b in the
  /// last face: so that each piece lies in one face (see PlaneCrossings).
  PlaneCrossings Crossings(const PlaneLocation& from, const Eigen::Vector2d& b) const;

private:
  bool TensorAt(const Eigen::Vector2d& q, Eigen::Matrix2d& tensor) const;

  const TriangleMesh& Mesh;
  const Eigen::Matrix2Xd& Uv;
  ParameterSpaceTracingOptions Options;
  double EdgeLength = 0;
  double SurfaceEdgeLength = 0;
  double Kappa0 = 0;
  std::vector<Eigen::Matrix2d> Tensors; ///< per kept vertex
  Eigen::Matrix2Xd VertexPoints;        ///< the kept vertices' parameters
  PointIndex VertexIndex;
  PointIndex FaceIndex;
};

/// One line: its points on the surface and in the plane, and the faces they lie on.
struct ParameterSpaceLine
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<Eigen::Vector2d> Parameters;
  std::vector<Index> Faces;
  int Family = 1;
  LineTermination StartTermination = kBoundary;
  LineTermination EndTermination = kBoundary;
  bool Closed = false;
  double Length = 0;  ///< on the surface
  Index NumSteps = 0; ///< accepted Runge–Kutta steps
  Index NumRejectedSteps = 0;
};

/// Traces the lines of `field` through each seed in the parameter domain `parameters` of `mesh`
/// (one (u, v) per vertex: ConformalParameterizationResult::Coordinates): one line per seed of
/// family 1 or 2, two (family 1 first) for family 0. A seed is moved onto the nearest point of
/// the mesh. A line whose seed is isotropic or has no usable tensor has that seed's point only
/// (StartTermination kIsotropic or kInvalidField). Throws InputError for sizes that do not
/// match, a seed's family outside 0–2 or a non-finite position, or options out of range.
std::vector<ParameterSpaceLine> TraceInParameterSpace(const TriangleMesh& mesh,
  const Eigen::Matrix2Xd& parameters, const PrincipalFieldView& field,
  const std::vector<UserSeed>& seeds, const ParameterSpaceTracingOptions& options = {});

} // namespace pqmesh
