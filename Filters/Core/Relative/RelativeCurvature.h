// Relative curvature (thesis 2.2, 6.1): the principal curvatures and directions of a surface S
// relative to a relative sphere R. The relative Gauss map sends a point of S to the point y(n)
// of R with the same normal; its differential is dν⁻¹ ∘ dn, the inverse Weingarten map of R at
// n composed with S's shape operator. Its eigenvalues are the relative curvatures k1R ≥ k2R and
// its eigenvectors the relative directions e1R, e2R: real because dν⁻¹ is positive definite
// where R is strictly convex (theorem 2.16), in general not orthogonal, always conjugate with
// respect to S's second fundamental form. S = s·R has k1R = k2R = 1/s; R the unit sphere gives
// back the classical curvature.
//
// Computed in the principal frame of S at each vertex, where dn = diag(k1, k2) and dν⁻¹ is the
// 2×2 symmetric positive definite Y: Y L is similar to the symmetric Y^½ L Y^½, whose
// orthonormal eigenvectors w give e_iR ∝ Y^½ w_i, so conjugacy holds to round-off.
#pragma once

#include "Curvature/CurvatureField.h"
#include "Relative/RelativeSphere.h"
#include "Support/Progress.h"

#include <vector>

namespace pqmesh
{

struct RelativeCurvatureField
{
  Eigen::Matrix2Xd Curvatures; ///< row 0: k1R, row 1: k2R (k1R >= k2R)
  Points Directions1;          ///< unit tangent vectors; (e1R × e2R) · n > 0
  Points Directions2;
  Points GaussImage;          ///< y(n): the point of R with the vertex's normal
  std::vector<double> Angles; ///< degrees between the two relative directions, in [0, 90]
  /// 0 where S's curvature is invalid or R is not strictly convex at the normal (the other
  /// arrays are then 0, the directions S's principal ones): never NaN.
  std::vector<std::uint8_t> Valid;
  /// 1 where R is not strictly convex at the vertex's normal (dν⁻¹ not positive definite).
  std::vector<std::uint8_t> NonConvex;
  std::size_t NumNonConvex = 0;

  explicit RelativeCurvatureField(Index numVertices = 0);
  Index NumVertices() const { return static_cast<Index>(Curvatures.cols()); }
};

/// The relative curvature of every vertex of `surface` (stage 1's field) with respect to
/// `sphere`. Parallel; the result does not depend on the number of threads.
RelativeCurvatureField ComputeRelativeCurvature(const CurvatureField& surface,
  const RelativeSphere& sphere, const ProgressCallback& progress = {});

/// Stage 2's relative curvatures and directions as the later stages read them: a
/// CurvatureField with `classical`'s (S's) normals, valid where `classical` is, `valid` (when
/// given, one per vertex) is not 0, and the curvatures and directions are finite with the two
/// directions independent. Throws InputError when the sizes do not match `classical`.
CurvatureField PairRelativeField(const CurvatureField& classical, Eigen::Matrix2Xd curvatures,
  Points directions1, Points directions2, const std::vector<std::uint8_t>* valid = nullptr);

/// The relative field's curvature unit: relative curvature is S's curvature times R's radius, so
/// R's typical radius is its unit, the median |y| of the Gauss image `gaussImage` (the points of
/// R with S's normals, one per vertex) over the vertices `valid` marks; 1 when there is none.
double RelativeCurvatureUnit(const Points& gaussImage, const std::vector<std::uint8_t>& valid);

} // namespace pqmesh
