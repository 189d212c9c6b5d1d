// Per-vertex unit normals of a triangle mesh.
#pragma once

#include "Mesh/TriangleMesh.h"

namespace pqmesh
{

/// How the normals of the faces around a vertex are weighted.
enum class NormalWeighting
{
  /// By the face's angle at the vertex (Thürmer & Wüthrich 1998). The default: splitting a face
  /// into several does not change the result, so the normal depends on the surface, not on how
  /// irregularly it is triangulated.
  Angle,
  /// By face area (the sum of the unnormalised face normals): cheaper, but pulled towards large
  /// faces, which biases it on irregular meshes.
  Area,
};

/// Unit normals of the vertices of `mesh`, oriented like its faces (so outward on closed
/// components). An unreferenced vertex gets (0, 0, 0). O(F).
Points ComputeVertexNormals(
  const TriangleMesh& mesh, NormalWeighting weighting = NormalWeighting::Angle);

} // namespace pqmesh
