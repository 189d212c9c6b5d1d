// Matching the normals of a surface S to the vertices of a convex mesh R (thesis 6.1, 6.2):
// for each normal n, the vertex w of R with the largest ⟨n_w, n⟩.
//
// Two ways, with the same answer on a convex R (tested; they can differ only where two
// vertices of R tie):
// - the thesis' walks: algorithm 6.1 climbs from a start vertex to the neighbour with the
//   larger ⟨n_w, n⟩ until none is larger (on a convex R the Gauss map is one to one, so the
//   first local maximum is the global one); algorithm 6.2 matches all of S breadth-first, each
//   walk starting at the match of the vertex it was reached from, so most walks are a step or
//   two;
// - a k-d tree on R's unit normals (the largest ⟨n_w, n⟩ is the smallest |n_w − n|), exact and
//   independent of a start or of S's connectivity, which MeshRelativeSphere uses because it
//   evaluates one normal at a time. Speeds: Documentation/relative.md.
#pragma once

#include "Mesh/PointIndex.h"
#include "Mesh/TriangleMesh.h"

#include <vector>

namespace pqmesh
{

/// Algorithm 6.1: the vertex of `sphere` whose normal (a column of `sphereNormals`, unit) is
/// closest to the unit vector n, by a walk from `start`. `steps`, if given, receives the number
/// of vertices moved.
Index MatchNormalByWalk(const TriangleMesh& sphere, const Points& sphereNormals,
  const Eigen::Vector3d& n, Index start, int* steps = nullptr);

/// Algorithm 6.2: the match of every vertex of `surface` (normals `surfaceNormals`), breadth
/// first over each connected component of `surface`; a component's first walk starts at R's
/// vertex 0.
std::vector<Index> MatchNormalsByWalk(const TriangleMesh& surface, const Points& surfaceNormals,
  const TriangleMesh& sphere, const Points& sphereNormals);

/// The same matches by a k-d tree on R's normals (parallel).
std::vector<Index> MatchNormalsByIndex(
  const Points& surfaceNormals, const PointIndex& sphereNormals);

} // namespace pqmesh
