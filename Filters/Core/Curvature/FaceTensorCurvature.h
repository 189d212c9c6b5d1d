// Curvature from per-face tensors (Rusinkiewicz 2004, "Estimating curvatures and their
// derivatives on triangle meshes"): each face's second fundamental form is fitted to the changes
// of the vertex normals along its edges, then the face tensors are rotated into each vertex's
// tangent plane and averaged with Voronoi area weights. Fast and local, for clean meshes: it
// differentiates the normals, so noise in the normals goes straight into the curvatures.
#pragma once

#include "Curvature/CurvatureField.h"
#include "Support/Progress.h"

namespace pqmesh
{

struct FaceTensorOptions
{
  /// Called from the worker threads, one at a time (see ParallelProgress).
  ProgressCallback Progress;
};

/// Estimates the curvature of every referenced vertex from `vertexNormals` (unit, oriented like
/// the faces). Normals: `vertexNormals`. Diagnostic: the vertex's Voronoi area. Boundary vertices
/// average their one-sided fan (flag kBoundaryVertex); unreferenced vertices and vertices whose
/// faces are all degenerate are invalid.
CurvatureField EstimateCurvatureByFaceTensors(
  const TriangleMesh& mesh, const Points& vertexNormals, const FaceTensorOptions& options = {});

/// The mixed Voronoi area of each corner of face f (Meyer, Desbrun, Schröder, Barr 2003): the
/// Voronoi region for non-obtuse triangles, half / quarter of the area otherwise.
std::array<double, 3> CornerAreas(const TriangleMesh& mesh, Index f);

} // namespace pqmesh
