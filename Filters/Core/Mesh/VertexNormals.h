// Per-vertex and per-face unit normals of a triangle mesh.
#pragma once

#include "Mesh/MeshOptions.h"
#include "Mesh/TriangleMesh.h"

namespace pqmesh
{

/// Unit normals of the vertices of `mesh`, oriented like its faces (so outward on closed
/// components). An unreferenced vertex gets (0, 0, 0). O(F).
Points ComputeVertexNormals(
  const TriangleMesh& mesh, NormalWeighting weighting = NormalWeighting::Angle);

/// TriangleMesh::FaceNormal of every face, as 3 × F (on all threads). O(F).
Points ComputeFaceNormals(const TriangleMesh& mesh);

} // namespace pqmesh
