// Laplacian smoothing of a curvature tensor field with confidence coefficients (thesis 4.2.2,
// equations 4.19–4.21, after Marinov & Kobbelt 2004): vertices whose principal directions agree
// with their neighbours' keep their tensor; near umbilics, where directions scatter, the
// neighbours' tensors take over, which carries the directions of anisotropic regions into
// umbilic ones.
#pragma once

#include "Curvature/CurvatureField.h"

namespace pqmesh
{

/// Per face: min over the corner pairs of |cos| of the angle between their first principal
/// directions projected onto the face (4.20); per vertex: the mean over its faces. In [0, 1].
std::vector<double> DirectionConfidence(const TriangleMesh& mesh, const CurvatureField& field);

/// Runs `iterations` steps of T(v) <- λ(v)/2 T0(v) + (1 − λ(v)/2) Σ λ(q) T(q) / Σ λ(q) over the
/// one-ring q of v (4.21), with T the 3×3 embeddings of the shape operators, T0 the input's and
/// λ the confidences of the input; each new tensor is projected onto the vertex's tangent plane.
/// Invalid vertices neither contribute nor change. Deterministic for any number of threads.
void SmoothCurvatureField(const TriangleMesh& mesh, CurvatureField& field, int iterations);

} // namespace pqmesh
