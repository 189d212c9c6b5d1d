// PolygonQuality: how planar, how quad and how well formed a polygon mesh is: the figures of
// stages 5 and 6 and of `pqmesh info`.
//
// Planarity of a quad (a, b, c, d) is the distance between its diagonal lines ac and bd over the
// mean diagonal length (0 for a planar quad, scale-free); an n-gon takes the largest value over
// its n consecutive 4-tuples (the sub-quads stage 6 planarizes), a triangle is 0. AngleDefect is
// (n − 2)π − Σ of the interior angles (angles between consecutive edges, each in [0, π]): 0 for
// a planar convex polygon, 2π − Σ for a quad (thesis 4.27); a skew quad has a positive defect.
#pragma once

#include "Mesh/PolygonMesh.h"
#include "Support/Types.h"

#include <vector>

namespace pqmesh
{

/// A corner that turns against its face by less than this sine of its turning angle (1°) is
/// straight, not reflex: the corner of a T-junction. Stage 5 cuts faces with reflex corners;
/// stage 6 keeps straight ones from turning reflex.
constexpr double kStraightCornerSine = 0.0175;

/// Planarity of the polygon `corners` of `points` (see above); 0 for fewer than 4 corners.
double PolygonPlanarity(const Points& points, Span<Index> corners);

/// (n − 2)π − Σ interior angles, in radians.
double PolygonAngleDefect(const Points& points, Span<Index> corners);

/// Newell's normal of the polygon `corners` of `points`, unnormalised (its length is twice the
/// area projected along it). Summed over edge vectors from the first corner, not over
/// positions: a model far from the origin (site coordinates, 1e7) keeps its digits.
Eigen::Vector3d PolygonNormal(const Points& points, Span<Index> corners);

/// Area of the fan of triangles from the corners' centroid (the area of a planar polygon, a
/// fair value for a skew one).
double PolygonArea(const Points& points, Span<Index> corners);

struct PolygonMeshQuality
{
  Index NumVertices = 0; ///< referenced vertices
  Index NumEdges = 0;
  Index NumFaces = 0;
  /// FaceSizeCounts[n]: faces with n corners (sized to the largest face + 1).
  std::vector<Index> FaceSizeCounts;
  /// Quads over all faces; 0 without faces.
  double QuadFraction = 0;
  /// ValenceCounts[k]: interior vertices (not on the boundary) with k edges.
  std::vector<Index> ValenceCounts;
  /// Over faces with at least 4 corners (0 when there are none).
  double MaxPlanarity = 0;
  double MeanPlanarity = 0;
  double MaxAbsAngleDefect = 0;
  double MeanAbsAngleDefect = 0;
  double Area = 0;
  int EulerCharacteristic = 0; ///< V − E + F over referenced vertices
  Index NumBoundaryLoops = 0;
  /// Edges with more than two faces, or used twice in the same direction (inconsistent
  /// orientation), and vertices whose faces form more than one fan.
  Index NumNonManifoldEdges = 0;
  Index NumMisorientedEdges = 0;
  Index NumNonManifoldVertices = 0;
  /// Per face, as above.
  std::vector<double> Planarity;
  std::vector<double> AngleDefect;

  /// What a fabricator sees. Corner angles are the angles between a corner's two edges (radians,
  /// in [0, π]) over every corner of every face; a corner with an edge of length 0 counts 0.
  std::vector<double> MinimumCornerAngle; ///< per face
  double MinCornerAngle = 0;              ///< over all corners (0 without faces)
  double CornerAngleP1 = 0;               ///< the 1st percentile of all corners' angles
  /// Per face the longest over the shortest edge (+inf with an edge of length 0), and the
  /// largest over the faces (0 without faces).
  std::vector<double> EdgeRatio;
  double MaxEdgeRatio = 0;
  /// The 95th over the 5th percentile of the face areas (+inf when the 5th is 0; 0 without
  /// faces): the spread of panel sizes.
  double AreaSpread = 0;
  /// Interior vertices whose valence is not 4: the special nodes of a quad mesh.
  Index NumIrregularVertices = 0;

  bool IsManifold() const { return NumNonManifoldEdges == 0 && NumNonManifoldVertices == 0; }
  bool IsOriented() const { return NumMisorientedEdges == 0; }
};

/// Measures `mesh` (faces with repeated corners count as they are). Throws InputError for a
/// corner index out of range. O(total corners · log).
PolygonMeshQuality MeasurePolygonMesh(const PolygonMesh& mesh);

} // namespace pqmesh
