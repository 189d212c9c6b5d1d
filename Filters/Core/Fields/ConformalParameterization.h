// Spectral conformal parameterization of a disc-like triangle mesh (Mullen, Tong, Alliez and
// Desbrun 2008, "Spectral conformal parameterization"), for the 2D tracing and extraction of
// Documentation/fields.md: most architectural roofs are discs, and lines traced in a parameter domain depend
// less on the triangulation than lines traced across its faces.
//
// A piecewise linear map u = (x, y) of the mesh into the plane has the conformal energy
//     E_C(u) = E_D(u) − A(u) ≥ 0,
// E_D = ½ ∫ |∇x|² + |∇y|² the Dirichlet energy (cotangent weights, not clamped: it is the exact
// integral, positive semi-definite on any mesh) and A the signed area of the image, ½ Σ over the
// boundary loop's edges i → j of x_i y_j − x_j y_i (the loop runs with the surface on its left,
// so an orientation-preserving map has A > 0). E_C = 0 exactly for a conformal map, so for a
// planar mesh the map is its own plane up to a similarity, on any triangulation. With the free
// boundary there is no trivial minimiser besides the constants, which the constraint
//     uᵀ B u = 1,  uᵀ B 1 = 0 (per coordinate)
// removes, B the boundary vertices' lumped boundary lengths (a ½ of each adjacent boundary
// edge: independent of how densely the boundary is sampled). The map is the "Fiedler" vector:
// the eigenvector of L_C u = λ B u with the smallest λ on the B-complement of the constants.
//
// Solved with Spectra's shift-invert Lanczos (σ just below 0, CHOLMOD's Cholesky of L_C − σB),
// the constants deflated by a B-orthogonal projection of every Krylov vector. B is made
// positive definite, as Spectra's mode needs, by adding 1e-6 of the lumped vertex areas
// (scaled to the boundary's mass): the map changes by about that much relative. λ comes as a
// pair (u and its quarter turn); either is the map.
//
// The result is centred (area-weighted), turned to preserve orientation and scaled so that its
// area is the surface's. Per face: the angle distortion σ1 / σ2 ≥ 1 of the map's Jacobian
// (1: conformal; the quasi-conformal ratio) and the area distortion σ1 σ2 (1: area kept; the
// map's scale is global, so this is the local area ratio), and faces the map flips.
#pragma once

#include "Fields/DomainOptions.h"
#include "Mesh/TriangleMesh.h"

#include <string>
#include <vector>

namespace pqmesh
{

struct ConformalParameterizationResult
{
  /// Per vertex (u, v); (0, 0) for vertices of no face.
  Eigen::Matrix2Xd Coordinates;
  /// Per face: σ1 / σ2 of the map's Jacobian (≥ 1; infinite for a face mapped to a segment).
  std::vector<double> AngleDistortion;
  /// Per face: area in the plane over area on the surface.
  std::vector<double> AreaDistortion;
  Index NumFlippedFaces = 0;
  /// Area-weighted means over the faces.
  double MeanAngleDistortion = 1;
  double MeanLogAreaDistortion = 0; ///< of |log(area ratio)|
  double MaximumAngleDistortion = 1;
  /// λ = E_C / uᵀBu of the map (before scaling): 0 for a planar mesh.
  double Eigenvalue = 0;
  int Iterations = 0; ///< Spectra's restarts
};

/// The spectral conformal parameterization of `mesh`. Throws InputError when the mesh is not a
/// disc (one component, one boundary loop, Euler characteristic 1: the message says which it
/// is) or options are out of range, NumericalError when the eigen solver does not converge.
ConformalParameterizationResult ComputeConformalParameterization(
  const TriangleMesh& mesh, const ConformalParameterizationOptions& options = {});

/// A map a stage can work in, or why there is none.
struct DomainMap
{
  /// Per vertex (u, v); empty when there is no usable map (then Fallback says why).
  Eigen::Matrix2Xd Parameters;
  /// Area-weighted mean σ1 / σ2 of the map (1 when it was given, not solved: unknown here).
  double MeanAngleDistortion = 1;
  /// Solved here (not given).
  bool Solved = false;
  /// Why there is no map, e.g. "the conformal map folds 3 faces over others"; "" when there is.
  std::string Fallback;
};

/// The conformal map of `mesh` to work in: `given` when it is not null (it must have one finite
/// column per vertex: InputError otherwise), else solved with `options`. A surface that is not
/// a disc (InputError of the solve), a solve that fails (NumericalError), or a solved map that
/// folds or collapses a face give no map, with Fallback saying why: a point of the plane would
/// lie on two places of the surface, or a face on none.
DomainMap ResolveConformalMap(const TriangleMesh& mesh, const Eigen::Matrix2Xd* given,
  const ConformalParameterizationOptions& options = {});

} // namespace pqmesh
