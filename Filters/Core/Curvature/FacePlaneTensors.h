// A (relative) curvature tensor field given at the vertices, and its restriction to the plane
// of one face: what every stage that works inside faces (umbilic detection, line tracing)
// interpolates.
#pragma once

#include "Mesh/TriangleMesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace pqmesh
{

/// A tensor field given by its eigen-decomposition at every vertex: the classical curvature
/// (CurvatureField) or the relative one (RelativeCurvatureField with S's normals). The tensor is
/// T = k1 e1 ⊗ e1* + k2 e2 ⊗ e2* (e1*, e2* the dual basis of e1, e2 in the tangent plane), so
/// non-orthogonal relative directions are represented exactly.
struct PrincipalFieldView
{
  const Points& Normals;
  const Eigen::Matrix2Xd& Curvatures; ///< row 0: k1, row 1: k2 (k1 >= k2)
  const Points& Directions1;
  const Points& Directions2;
  const std::vector<std::uint8_t>& Valid;
  /// The unit of the curvatures: 1 for classical curvature (1/length), for relative curvature
  /// R's typical radius (relative curvature is S's curvature times R's radius).
  double CurvatureUnit = 1;
};

/// Corner normals further apart than 150° (from each other or from the face normal) have no
/// usable transport between them: a fold, or normals inconsistent with the faces.
constexpr double kLargestNormalTurnCosine = -0.8660254037844386;

/// Vertex v's tensor restricted to the plane spanned by (w1, w2), an orthonormal basis of v's
/// tangent plane, as the 2×2 matrix of T in that basis (column j: T w_j).
Eigen::Matrix2d TensorInBasis(
  const PrincipalFieldView& field, Index v, const Eigen::Vector3d& w1, const Eigen::Vector3d& w2);

/// Whether the corner normals of face f are within 150° of its normal (the transport into the
/// face's plane is defined); false for a face without area.
bool CornersAgreeWithFace(const TriangleMesh& mesh, const PrincipalFieldView& field, Index f);

/// Face f's plane with an orthonormal frame, its corners in that frame and the corner tensors
/// carried into it: each corner's tensor is rotated by the minimal rotation from the vertex
/// normal to the face normal (the parallel transport of the Gauss sphere), then written in the
/// frame (T1, T2). Interpolating the corner matrices linearly gives the field inside the face.
struct FacePlaneTensors
{
  Eigen::Vector3d Normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d T1 = Eigen::Vector3d::UnitX();
  Eigen::Vector3d T2 = Eigen::Vector3d::UnitY();
  /// Corner 0 of the face: the frame's origin.
  Eigen::Vector3d Origin = Eigen::Vector3d::Zero();
  /// The corners in the frame (corner 0 at the origin).
  std::array<Eigen::Vector2d, 3> Corners{ Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
    Eigen::Vector2d::Zero() };
  std::array<Eigen::Matrix2d, 3> Tensors{ Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Zero(),
    Eigen::Matrix2d::Zero() };
  /// False for a face without area or whose corner normals disagree with it (Corners and
  /// Tensors are then zero); the corners' validity is not checked here.
  bool Usable = false;
};

FacePlaneTensors ComputeFacePlaneTensors(
  const TriangleMesh& mesh, const PrincipalFieldView& field, Index f);

} // namespace pqmesh
