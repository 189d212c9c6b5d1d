// Globally smoothest line fields (2-direction fields) on a triangle mesh, after Knöppel, Crane,
// Pinkall and Schröder 2013, "Globally optimal direction fields": the thesis' remedy (4.2.2) for
// tensor fields that are unreliable in and near umbilic regions, as a global solve instead of
// the local Laplacian smoothing of 4.21 (CurvatureSmoothing.h).
//
// A line field is a unit complex number z_i = e^{2iφ_i} per vertex, φ_i its angle in the tangent
// frame of vertex i (TangentFrame): doubling the angle makes φ and φ + π the same line. Edge ij
// carries a direction of i to j keeping its angle to the edge (the discrete Levi-Civita
// connection of the edge's projections onto the two tangent planes), r_ij = e^{2i(β_j − β_i)}
// with β_i, β_j the edge's angles in the two frames. The field's energy is
//     E(z) = Σ_edges w_ij |z_j − r_ij z_i|²,  w_ij the cotangent weights (clamped at 0: a
//     negative one, on an obtuse-angled mesh, would make E indefinite),
// a Hermitian form z^H A z, solved in its real form (2 unknowns per vertex) with the lumped
// vertex areas M as the mass:
//   - smoothest: the eigenvector of A z = λ M z with the smallest λ (Spectra's shift-invert
//     Lanczos on CHOLMOD's Cholesky factorisation of A − σM), λ the discrete minimum of
//     E / |z|²_M;
//   - aligned: the minimiser of E(z) + t Σ_i w_i M_i |z_i − q_i|² for a guide (per vertex a
//     line q_i = e^{2iθ_i} and a weight w_i: the principal directions weighted by their
//     anisotropy, a boundary's tangent with weight 1), (A + tWM) z = tWM q. t is Alignment / h² (h
//     the mean edge length): 1 pulls about as hard as the smoothness across one edge. One
//     factorisation.
// The result's lines are z's angles; |z| is small where the field turns fast (singularities).
// Vertices of no face are left out (direction t1, magnitude 0).
//
// With Symmetry 4 the same solve gives a cross field: z_i = e^{4iφ_i}, r_ij = e^{4i(β_j − β_i)},
// the guide's directions taken up to quarter turns (the field an integer-grid map follows; its
// singularities, ±1/4, are found by Fields/FrameFieldTopology.h, not here).
#pragma once

#include "Curvature/CurvatureField.h"
#include "Fields/LineFieldOptions.h"
#include "Mesh/TriangleMesh.h"

#include <vector>

namespace pqmesh
{

/// The guide of an aligned field: per vertex a tangent direction (any length; projected onto the
/// tangent plane) and a weight ≥ 0 (0: no pull there).
struct LineFieldGuide
{
  Points Directions;
  std::vector<double> Weights;
};

/// The guide of a curvature field: its first principal directions weighted by the anisotropy
/// |k1 − k2| / (|k1| + |k2| + floor) (0 at umbilics and invalid vertices, near 1 where one
/// curvature is 0); `floor` (a curvature, e.g. 1 / diagonal) keeps nearly flat noise light.
LineFieldGuide PrincipalDirectionGuide(const CurvatureField& field, double floor = 0);

struct SmoothLineFieldResult
{
  Points Directions; ///< a unit tangent per vertex: the line's representative
  /// |z_i| before normalisation relative to its root mean square: below 1 where the field turns
  /// fast, near 0 at singularities.
  std::vector<double> Magnitudes;
  /// E(z) / |z|²_M of the field returned (the unnormalised z): λ for the smoothest field.
  double Energy = 0;
  /// The smallest eigenvalue λ of A z = λ M z: the discrete minimum of the energy (computed for
  /// the smoothest field only; 0 otherwise).
  double SmallestEigenvalue = 0;
  int Iterations = 0; ///< Spectra's restarts (smoothest field)
  /// The singularities found by stage 3's line-field index (UmbilicDetection.h): faces and
  /// indices (±1/2, ±1), their sum the Euler characteristic on a closed mesh with no skipped
  /// face.
  std::vector<Index> SingularFaces;
  std::vector<double> SingularIndices;
  double IndexSum = 0;
  /// Faces whose corner normals are too far apart for an index (counted as 0).
  Index NumSkippedFaces = 0;
};

/// The smoothest line field of `mesh` with vertex normals `normals` or, with Alignment > 0, the
/// field pulled towards `guide` (which, if given, has a direction and a weight per vertex).
/// Throws InputError for sizes that do not match, a zero or non-finite normal of a vertex of a
/// face, or options out of range; NumericalError when the eigen solver does not converge or a
/// factorisation fails.
SmoothLineFieldResult ComputeSmoothLineField(const TriangleMesh& mesh, const Points& normals,
  const LineFieldGuide& guide = {}, const SmoothLineFieldOptions& options = {});

/// E(z) / |z|²_M (the Result's Energy) of the unit field z_i = e^{2iφ_i} of `directions` (one
/// tangent direction per vertex, projected onto the tangent plane of `normals`): the measure by
/// which other fields (4.21's smoothing, a curvature estimate) compare with a smooth one.
/// Throws InputError as ComputeSmoothLineField does for sizes and normals.
double LineFieldEnergy(const TriangleMesh& mesh, const Points& normals, const Points& directions);

} // namespace pqmesh
