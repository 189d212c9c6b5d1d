// A conjugate pair of line fields from one smooth family (thesis 4.2.2): the remedy for tensor
// fields that are unreliable in and near umbilic regions. Family 1 is the globally smoothest
// line field pulled towards the first (relative) principal directions, weighted by their
// anisotropy (SmoothLineField.h), so that it keeps them where they are reliable and is filled
// in smoothly where they are not; family 2 is computed from it pointwise as its conjugate
// direction with respect to S's second fundamental form (2.11),
//     II(d1, d2) = −⟨dn(d1), d2⟩ = 0,  so  d2 ∝ n × S d1,
// S the classical shape operator. Classical and relative principal directions are both
// conjugate in this sense (theorem 2.16), so where the guide is followed exactly the pair is
// the principal pair; everywhere the network stays conjugate, which is what makes the quads of
// a PQ mesh planar.
//
// Where S nearly vanishes along d1 the conjugate is not determined: in flat regions every
// direction is conjugate to d1, and near a parabolic point d1 close to the asymptotic principal
// direction is (nearly) conjugate to every direction, while n × S d1 swings onto d1 itself. So
// d2 turns continuously to n × d1 (the principal pair's choice) as |S d1| falls below 2τ,
// τ = max(0.1 |S|, c) (|S| the larger |k|, c the FlatCurvature):
//     d2 ∝ α n × Ŝd1 + (1 − α) n × d1,  α = smoothstep((|S d1| − τ) / τ),
// the sign of the first term taken towards the second. So II(d1, d2) = 0 exactly where
// |S d1| ≥ 2τ, and |II(d1, d2)| ≤ |S d1| < 2τ where the blend acts. Where d1 is nearly asymptotic
// elsewhere (on a saddle, II(d1, d1) ≈ 0 with |S d1| not small) its conjugate is nearly d1
// itself; such a vertex (the exact conjugate within MinimumAngle of d1 wherever it is blended
// in, or a final pair closer than that) is marked invalid: lines stop there, as they must, such
// quads being degenerate. (Where the exact conjugate passes through d1, its sign towards n × d1
// flips; the invalid vertices are where that can happen, so d2 is continuous on the valid ones.)
//
// The pair is returned as a tensor field that stage 3 and 4 read like a curvature field: k1 =
// +1 along d1, k2 = −1 along d2 (T = d1 ⊗ d1* − d2 ⊗ d2*, d1*, d2* the dual basis), so it is
// anisotropic everywhere except where the interpolated field cancels, at the singularities of
// the smooth field. Its umbilics are those singularities.
#pragma once

#include "Curvature/CurvatureField.h"
#include "Fields/LineFieldOptions.h"
#include "Fields/SmoothLineField.h"
#include "Mesh/TriangleMesh.h"

namespace pqmesh
{

/// τ's share of |S|: below 2τ, |S d1| turns the conjugate towards n × d1 (see above).
constexpr double kConjugateBlend = 0.1;

struct ConjugateLineFieldResult
{
  /// The pair as a tensor field: Normals S's, Curvatures (+1, −1), Directions1 the smooth family,
  /// Directions2 its conjugate; Valid 0 at vertices of no face and pairs closer than
  /// MinimumAngle. Flags and Diagnostic are zero.
  CurvatureField Field;
  /// The smooth family's solve: energy, singularities (the Field's umbilics), magnitudes.
  SmoothLineFieldResult Smooth;
  /// The angle (degrees, in [0, 90]) between the two lines at the valid vertices: smallest and
  /// median.
  double MinimumPairAngle = 0;
  double MedianPairAngle = 0;
  /// Vertices marked invalid for a pair closer than MinimumAngle.
  Index NumDegeneratePairs = 0;
};

/// The conjugate line field pair of `field` (S's classical curvature `surface` or the relative
/// field, in CurvatureField layout with S's normals) on `mesh`. Throws InputError for sizes
/// that do not match or options out of range, NumericalError from the smooth solve.
ConjugateLineFieldResult ComputeConjugateLineField(const TriangleMesh& mesh,
  const CurvatureField& field, const CurvatureField& surface,
  const ConjugateLineFieldOptions& options = {});

struct ConjugateDirectionResult
{
  Eigen::Vector3d Direction = Eigen::Vector3d::Zero(); ///< unit
  /// The exact conjugate n × S d1 is within the minimum angle of d1 while it is blended in
  /// (α > 0): nearly self-conjugate. Where it passes through d1 the sign choice flips, so the
  /// direction is continuous only away from such vertices; ComputeConjugateLineField marks
  /// them invalid.
  bool NearlySelfConjugate = false;
};

/// The direction conjugate to tangent `direction` at vertex v of `surface` (see above);
/// `flatCurvature` is c, `minimumAngle` (degrees) the self-conjugacy bound.
ConjugateDirectionResult ConjugateDirection(const CurvatureField& surface, Index v,
  const Eigen::Vector3d& direction, double flatCurvature, double minimumAngle = 5);

} // namespace pqmesh
