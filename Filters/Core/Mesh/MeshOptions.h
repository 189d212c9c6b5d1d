// The options of mesh validation (the TriangleMesh constructor) and of vertex normals, with
// their defaults (no Eigen: the VTK filters and the command line take them from here).
#pragma once

namespace pqmesh
{

/// Options of validation and of the TriangleMesh constructor.
struct MeshOptions
{
  /// Flip faces so that neighbours agree when the mesh is orientable but not consistently
  /// oriented (keeping the orientation of the majority of faces in each component). Off: such
  /// a mesh is an error (Documentation/conventions.md: inconsistent orientation is bad input).
  bool RepairOrientation = false;
  /// Reverse closed components whose faces point inwards, so normals of closed parts point
  /// outward (the convention of Documentation/conventions.md). Not a defect: reported in ValidationReport::Repairs.
  bool OrientClosedOutward = true;
  /// A face is degenerate when twice its area is at most this times its longest edge squared
  /// (the sine of its largest angle, roughly): zero up to rounding.
  double DegenerateAreaTolerance = 1e-12;
};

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

} // namespace pqmesh
