// Per-vertex curvature tensors: the result every curvature estimator produces.
#pragma once

#include "Mesh/TriangleMesh.h"

#include <cstdint>
#include <vector>

namespace pqmesh
{

/// Bits of CurvatureField::Flags.
enum CurvatureFlag : std::uint8_t
{
  /// The vertex is on the boundary.
  kBoundaryVertex = 1,
  /// The vertex's neighbourhood reaches the boundary: the estimate is one-sided (less accurate).
  kNearBoundary = 2,
  /// The requested method could not be used here and a fallback gave the estimate (for the
  /// integral invariants: the ball is not closed off by the surface, see
  /// IntegralInvariantCurvature.h).
  kFallback = 4,
  /// The neighbourhood is larger than the local radius of curvature (integral invariants:
  /// r max(|k1|, |k2|) > 1): the estimate is an average over a region that bends too much to
  /// be a local quantity; use a smaller radius or a finer mesh.
  kScaleTooLarge = 8,
};

/// Normals, principal curvatures and directions of every vertex, in the convention of Documentation/conventions.md:
/// eigenvalues of the differential of the Gauss map with the normals given (a sphere of radius r
/// with outward normals has k1 = k2 = +1/r), k1 >= k2 signed, e1, e2, normal orthonormal.
///
/// A vertex whose estimate cannot be trusted (isolated, degenerate neighbourhood, ill-conditioned
/// fit) has Valid = 0, curvatures 0 and some orthonormal frame: never NaN.
struct CurvatureField
{
  Points Normals;
  Eigen::Matrix2Xd Curvatures; ///< row 0: k1, row 1: k2
  Points Directions1;
  Points Directions2;
  std::vector<std::uint8_t> Valid;
  /// Bits of CurvatureFlag: where the estimate comes from and how far to trust it.
  std::vector<std::uint8_t> Flags;
  /// Method-specific confidence diagnostic: the jet fit's condition number, the number of faces
  /// in an integral-invariant patch, ... (see each estimator); 0 where invalid.
  std::vector<double> Diagnostic;

  explicit CurvatureField(Index numVertices = 0);
  Index NumVertices() const { return static_cast<Index>(Normals.cols()); }
  std::size_t NumValid() const;

  /// Sets vertex v from a symmetric 3×3 shape operator L acting on the tangent plane of `normal`
  /// (L n = 0; the normal component of L is ignored): eigen-decomposition, k1 >= k2, e1 x e2 = n.
  void SetFromShapeOperator(Index v, const Eigen::Vector3d& normal, const Eigen::Matrix3d& L);
  /// Marks vertex v invalid: zero curvatures, `normal` (if usable) with a tangent frame.
  void SetInvalid(Index v, const Eigen::Vector3d& normal);

  /// The 3×3 embedding sum_i k_i e_i e_i^T of vertex v's shape operator.
  Eigen::Matrix3d Tensor(Index v) const;
};

/// Which tensor field a stage after stage 2 works on.
enum class FieldChoice
{
  Automatic, ///< the relative field when the input has one, else the classical one
  Classical,
  Relative
};

/// The tensor fields a stage after stage 2 works on: S's classical field (stage 1's), and, for
/// a relative network, stage 2's relative field with S's normals and its curvature unit (R's
/// typical radius: RelativeCurvatureUnit).
struct StageFields
{
  CurvatureField Classical;
  CurvatureField Relative; ///< empty unless IsRelative
  double Unit = 1;
  bool IsRelative = false;
  /// The field to work on.
  const CurvatureField& Field() const { return IsRelative ? Relative : Classical; }
};

/// An orthonormal tangent frame (t1, t2) of a unit normal with t1 x t2 = normal.
void TangentFrame(const Eigen::Vector3d& normal, Eigen::Vector3d& t1, Eigen::Vector3d& t2);

/// `tangent` (a vector in the tangent plane of unit normal `from`) carried to the tangent plane of
/// unit normal `to` by the minimal rotation taking `from` to `to`: the parallel transport of the
/// Gauss sphere along the great arc. Undefined for opposite normals (from · to = −1).
inline Eigen::Vector3d TransportTangent(
  const Eigen::Vector3d& tangent, const Eigen::Vector3d& from, const Eigen::Vector3d& to)
{
  const Eigen::Vector3d axis = from.cross(to); // sin θ times the unit axis
  const double c = from.dot(to);
  return c * tangent + axis.cross(tangent) + axis * (axis.dot(tangent) / (1 + c));
}

} // namespace pqmesh
