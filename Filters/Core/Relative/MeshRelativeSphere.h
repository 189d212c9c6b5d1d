// The relative sphere as a closed, strictly convex triangle mesh (thesis 6.1, "relative sphere
// represented by a triangular mesh"): R's curvature is estimated once by stage 1, and each
// normal n of S is matched to R by its Gauss image.
//
// The thesis matches n to the vertex with the largest ⟨n_w, n⟩ by walking R's connectivity
// (algorithms 6.1/6.2). Here a k-d tree on R's unit vertex normals finds that vertex exactly
// (the largest ⟨n_w, n⟩ is the smallest |n_w − n|) in O(log |V_R|) without a walk's dependence
// on a starting vertex, and the result is refined: among the faces around that vertex, the one
// whose spherical triangle of vertex normals contains n gives barycentric weights (the
// gnomonic projection of n onto the triangle's plane), and y(n) and dν⁻¹ are interpolated, so
// the relative tensor varies continuously with n instead of jumping from vertex to vertex.
// Outside every such triangle (rare: near a vertex whose fan of normals is not star-shaped)
// the nearest vertex's values are used, as in the thesis. dν⁻¹ at a vertex is the inverse of
// R's estimated shape operator, Σ e_i e_iᵀ / k_i, projected onto n's tangent plane.
#pragma once

#include "Curvature/CurvatureEstimation.h"
#include "Mesh/TriangleMesh.h"
#include "Relative/RelativeSphere.h"

#include <memory>

namespace pqmesh
{

/// R from `mesh`. Faces oriented inwards (negative enclosed volume) are turned outwards.
/// Throws InputError unless the mesh is a single closed component; NumericalError, naming
/// where and how many, when R is not strictly convex: a vertex with an invalid or non-positive
/// principal curvature, or a face whose vertex normals fold over in the Gauss image (R's
/// normals are then not unique, so a normal of S has no single match).
std::unique_ptr<RelativeSphere> MakeMeshRelativeSphere(
  const TriangleMesh& mesh, const CurvatureOptions& options = {});

} // namespace pqmesh
