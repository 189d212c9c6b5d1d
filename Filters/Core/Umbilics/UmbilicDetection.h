// Umbilic points of a (relative) curvature tensor field on a triangle mesh (thesis 2.1.6, 2.2.1,
// 4.2.1, 6.4): where they are, their type and index, their separatrices; umbilic regions; and
// wedge–trisector pairs that noise makes.
//
// Detection. The default (UmbilicDetection::LineFieldIndex) finds the faces around which the
// principal direction field e1 turns: each edge measures the turn of e1 from one end to the
// other after carrying it across by the minimal rotation between the two vertex normals (the
// parallel transport of the Gauss sphere), and a face's index is
//   (sum of its three turns + the signed area of its normals' spherical triangle) / 2π,
// a multiple of 1/2. Each edge is measured once and counted with opposite signs by its two
// faces, and the areas of a closed surface add up to 2πχ, so the indices of a closed mesh add
// up to its Euler characteristic exactly (Poincaré–Hopf), and an umbilic on an edge or vertex
// is found once, never twice or not at all. The position inside a face then comes from the
// thesis' linear solve (6.4) below, projected onto the face if it lands just outside.
// UmbilicDetection::BarycentricSolve is the thesis' own method, kept as the reference: every
// face's linear solve, accepted where 0 <= λi <= 1 within BarycentricTolerance and the
// residual is below ResidualTolerance, duplicates on shared edges and vertices merged.
//
// Per face, in the face's plane: the vertex tensors are rotated into the plane (minimal
// rotation from the vertex normal to the face normal), their deviators D = T − tr(T)/2 I =
// [[α, γ], [β, −α]] (4.5, 4.14) interpolated linearly, and Σ λi Di = 0 with Σ λi = 1 solved for
// the barycentric coordinates: a 2×2 system for symmetric (classical) fields (β = γ), a 3×2
// least-squares system for relative ones (4.13; rows weighted so that the residual is the
// Frobenius norm of the interpolated deviator). The residual is reported relative to the
// largest corner deviator.
//
// Classification (4.6–4.17) from the face's linear deviator α = ax + by, β = cx + dy,
// γ = ex + fy: δ = a (d + f)/2 − b (c + e)/2 (4.12, which it is for symmetric fields; for
// relative ones the determinant of the symmetric part, whose sign is the index's because the
// relative deviator is a positive conjugate of a symmetric one), wedge for δ > 0 (index +1/2),
// trisector for δ < 0 (index −1/2), not generic where |δ| is below GenericTolerance of
// (a² + b² + ((c+e)/2)² + ((d+f)/2)²)/2 (the largest |δ| can be) or where the sign disagrees
// with the detected index. Separatrices are the real roots of f u³ + (e + 2b) u² + (2a − d) u
// − c = 0, u = tan θ (4.16, the thesis' "8e" read as "(e"; 4.10 when e = c, f = d), or of 4.17
// in v = cot θ when that is better conditioned: one or three for a wedge, three for a
// trisector. Each root is a line through the umbilic; its ray along which e1 points at the
// umbilic is family 1's separatrix (returned), the opposite ray is family 2's.
//
// Regions. A vertex is isotropic where its anisotropy (k1 − k2) / (|k1| + |k2| + κ0) is at
// most RegionThreshold; κ0 = CurvatureUnit / L, L the bounding-box diagonal, keeps the
// measure finite on planes and makes it scale-invariant. Faces whose three corners are
// isotropic and that connect through edges into a set of at least MinimumRegionArea, at least
// half of whose vertices have anisotropy below RegionThreshold / 2, form an umbilic region (the
// second condition tells a region from the isotropic disc around an isolated umbilic, where
// the anisotropy grows linearly from 0 and half the vertices are above RegionThreshold / √2)
// (plane, sphere, a spherical cap): reported once with its faces, area and the sum of the indices
// inside it, instead of the points the direction noise makes there. Holes smaller than
// MinimumRegionArea inside one region (vertices where the estimate's error passes the threshold)
// are part of it.
//
// Cancellation. Noise in an estimated field makes wedge–trisector pairs a few edges apart.
// Wedges and trisectors closer than CancellationDistance are paired, closest first, and
// reported as cancelled pairs, not as umbilics; their indices add to zero, so the sum over
// the surface is kept.
//
// Cost: one pass over the edges and one over the faces, parallel, O(V + F); the result does not
// depend on the number of threads.
#pragma once

#include "Curvature/FacePlaneTensors.h"
#include "Mesh/TriangleMesh.h"
#include "Support/Progress.h"
#include "Umbilics/UmbilicOptions.h"

#include <cstdint>
#include <vector>

namespace pqmesh
{

/// The UmbilicType values (Documentation/conventions.md).
enum UmbilicType : int
{
  kNotGeneric = 0,
  kWedge = 1,
  kTrisector = 2,
};

/// One umbilic point.
struct Umbilic
{
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  Index Face = kInvalidIndex;
  /// Barycentric coordinates in Face (corner order of the mesh's face), summing to 1.
  Eigen::Vector3d Barycentric = Eigen::Vector3d::Constant(1.0 / 3);
  UmbilicType Type = kNotGeneric;
  /// +1/2 wedge, −1/2 trisector; a face with two umbilics inside can have ±1 (then not generic).
  double IndexValue = 0;
  /// Family 1's separatrices: unit vectors in the face's plane, NumSeparatrices of them.
  std::array<Eigen::Vector3d, 3> Separatrices{};
  int NumSeparatrices = 0;
  /// δ of 4.12 (face coordinates, tensor units per length squared) and δ over its largest
  /// possible value, in [−1, 1].
  double Delta = 0;
  double RelativeDelta = 0;
  /// Residual of the linear solve relative to the largest corner deviator.
  double Residual = 0;
  /// Added by the user (remark 6.4), not detected.
  bool Manual = false;
};

/// A connected set of isotropic faces (see Regions above).
struct UmbilicRegion
{
  std::vector<Index> Faces; ///< ascending
  double Area = 0;
  /// Area-weighted centroid of the faces (not necessarily on the surface).
  Eigen::Vector3d Centroid = Eigen::Vector3d::Zero();
  /// Sum of the indices of the faces inside it.
  double IndexSum = 0;
};

struct CancelledPair
{
  Umbilic Wedge;
  Umbilic Trisector;
  double Distance = 0;
};

struct UmbilicResult
{
  /// Isolated umbilics, ordered by face (manual ones after the detected ones).
  std::vector<Umbilic> Umbilics;
  std::vector<UmbilicRegion> Regions;
  std::vector<CancelledPair> CancelledPairs;
  /// Faces not examined: a corner's tensor is invalid, or two corner normals, or a corner
  /// normal and the face normal, are more than 150° apart (the transport between them is not
  /// defined: a fold, or normals inconsistent with the faces).
  Index NumSkippedFaces = 0;
  /// Sum of the indices of the umbilics, the regions and the cancelled pairs (0 each): the
  /// Euler characteristic on a closed mesh with no skipped face (LineFieldIndex).
  double IndexSum = 0;
  /// The values the automatic options resolved to.
  double CancellationDistance = 0;
  double MinimumRegionArea = 0;
  double IsotropyScale = 0;
};

/// Finds the umbilics of `field` on `mesh`. `manual` are points the user adds (remark 6.4):
/// each is put on the nearest face (among the faces within two rings of its nearest vertex),
/// classified there, and returned with Manual = true.
/// Throws InputError when the field's size does not match the mesh or an option is out of range,
/// CancelledError when `progress` asks to stop.
UmbilicResult DetectUmbilics(const TriangleMesh& mesh, const PrincipalFieldView& field,
  const UmbilicOptions& options = {}, const std::vector<Eigen::Vector3d>& manual = {},
  const ProgressCallback& progress = {});

/// The classification of a point in face `face` at barycentric coordinates `barycentric`
/// (type, index sign, separatrices, δ) from the face's linear deviator; Position, Face and
/// Barycentric set, Residual 0. Used for manual umbilics; exposed for tests.
Umbilic ClassifyInFace(const TriangleMesh& mesh, const PrincipalFieldView& field, Index face,
  const Eigen::Vector3d& barycentric, const UmbilicOptions& options = {});

/// The line-field index of every face (0 for skipped faces; see LineFieldIndex above).
std::vector<double> FaceLineFieldIndices(const TriangleMesh& mesh, const PrincipalFieldView& field);

} // namespace pqmesh
