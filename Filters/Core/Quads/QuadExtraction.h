// QuadExtraction: the quad-dominant polygon mesh of a curvature line network (stage 5, thesis
// 4.2.5).
//
// Vertices. Where a family-1 line crosses a family-2 line (found per face of the surface, the
// lines being polylines with one face per segment), where a line ends on the boundary, at the
// boundary's corners (it turns by more than CornerAngle) and where the boundary must bend to
// stay within BoundaryTolerance of the surface's boundary, and at the umbilics. Umbilics come
// from the separatrix lines (which start at theirs) and from the `umbilics` argument. A line
// that stops in an umbilic's face (kUmbilicFace) is not drawn on to the umbilic: a straight
// piece there would cut across the separatrices; it ends like any free end (below).
//
// Edges. Consecutive vertices along each line; consecutive vertices along each boundary loop.
// A line's free end (it stopped for being too close to another line, or for isotropy, ...)
// is trimmed back to its last vertex, which then is a T-junction on the line it crosses there
// (kind End). A closed line or a pair of lines that would join the same two vertices twice gets
// a split vertex half-way (kind Split), so that every face has three distinct corners.
//
// Faces. The half-edge construction of 4.2.5: each vertex orders its edges by the angle of
// their departure directions in its tangent plane (the surface face's normal), each half-edge
// is followed by the next edge clockwise around its end vertex, and the loops of that
// permutation are the faces, counter-clockwise seen from the surface's normals (boundary
// edges carry one half-edge, the surface on its left, so there is no outer face). Then what
// 4.2.5 leaves open: an umbilic reached by a single line (a wedge's one separatrix) or by none
// lies inside a face; it is joined to every second corner of that face, which makes quads
// (one triangle for an odd corner count). Two lines of a family that stop short of each
// other from opposite sides of a cell leave a hexagon with two straight corners (T-junctions)
// facing each other: it is cut between them into two quads. Loops that visit a vertex twice
// are cut there. A walk that cannot close (edges whose order flipped in the projection)
// leaves a hole, counted in NumHoles; so does the outline of a part of the network connected
// to nothing else (a cluster of lines, a hole of the surface no line reaches): in each surface
// component the part with the most edges is the network, and every other part's most
// clockwise walk is the inner boundary of a face around it, which one polygon cannot
// represent.
//
// Where the boundary passes obliquely next to a crossing, the two lines' boundary vertices are
// merged (BoundarySnap), which turns the slivers' pentagons into quads.
//
// Convex n-gons are kept (stage 6 planarizes their consecutive sub-quads) or, with
// SplitPolygons, cut into convex quads and triangles. Faces with a corner reflex by more than
// 1° in their own plane (concave, or folded at an umbilic or a run of T-junctions) are cut in
// both modes: no planar panel has their corners' order, so stage 6 could not make them planar and
// convex. The output keeps the orientation of the surface.
//
// Cost: O(segments + crossings · log) and O(V log V) for the face loops; sequential (the
// stage takes a few milliseconds for the default surface's network, see lines.md).
#pragma once

#include "Fields/ConformalParameterization.h"
#include "Lines/CurvatureLineTracing.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/PolygonQuality.h"
#include "Mesh/TriangleMesh.h"
#include "Quads/QuadExtractionOptions.h"
#include "Support/Progress.h"

#include <array>
#include <string>
#include <vector>

namespace pqmesh
{

/// Where a vertex of the quad mesh comes from (the stage's VertexKind codes).
enum QuadVertexKind : int
{
  kVertexCrossing = 1, ///< a family-1 line crosses a family-2 line
  kVertexBoundary = 2, ///< a line ends on the boundary
  kVertexCorner = 3,   ///< the boundary turns (a corner, or a point that keeps it close)
  kVertexUmbilic = 4,
  kVertexEnd = 5,  ///< a crossing where one of the lines ends: a T-junction
  kVertexSplit = 6 ///< a point of a line that keeps faces from repeating corners
};

struct QuadExtractionResult
{
  /// Faces counter-clockwise seen from the surface's normals.
  PolygonMesh Mesh;
  /// Per vertex: QuadVertexKind, the surface face it lies on, and the input lines (indices
  /// into `lines`) of family 1 and family 2 through it (kInvalidIndex when none: a boundary
  /// vertex has its line's family only, or both where two lines end together (BoundarySnap),
  /// an umbilic or corner none unless a line was snapped to it).
  std::vector<int> Kinds;
  std::vector<Index> SurfaceFaces;
  std::vector<std::array<Index, 2>> Lines;
  /// The quality of Mesh (per-face Planarity and AngleDefect included).
  PolygonMeshQuality Quality;
  /// The smallest and the median angle between the two lines at crossings, in degrees (0
  /// without crossings).
  double MinimumCrossingAngle = 0;
  double MedianCrossingAngle = 0;
  /// The surface's figures, to compare: area, Euler characteristic, boundary loops.
  double SurfaceArea = 0;
  int SurfaceEulerCharacteristic = 0;
  Index SurfaceBoundaryLoops = 0;
  Index NumTrimmedEnds = 0;      ///< free line ends cut back to their last vertex
  Index NumUmbilicsJoined = 0;   ///< umbilics joined to the corners of the face around them
  Index NumUmbilicsDropped = 0;  ///< umbilics no face could take
  Index NumHoles = 0;            ///< half-edge walks that did not close or ran clockwise
  Index NumPolygonsSplit = 0;    ///< faces cut (all n-gons with SplitPolygons, else the non-convex)
  Index NumTJunctionsJoined = 0; ///< hexagons cut into two quads between facing T-junctions
  Index NumBoundaryEndsSnapped = 0; ///< line ends merged with another's or with a corner
  /// Where the mesh was built, whether the map was solved here (not given), and why not in the
  /// plane when it was asked for ("" otherwise).
  pqmesh::Domain Domain = pqmesh::Domain::Surface;
  bool MapSolved = false;
  std::string DomainFallback;
  /// Area over the surface's area, and whether the Euler characteristic and the boundary loops
  /// match the surface's while the mesh is manifold and oriented.
  double AreaRatio() const { return SurfaceArea > 0 ? Quality.Area / SurfaceArea : 0.0; }
  bool TopologyMatches() const
  {
    return Quality.EulerCharacteristic == SurfaceEulerCharacteristic &&
           Quality.NumBoundaryLoops == SurfaceBoundaryLoops && Quality.IsManifold() &&
           Quality.IsOriented();
  }
};

/// Stage 5: the quad-dominant mesh of `lines` (stage 4's network, on `mesh`), built where
/// options.Domain says: on the surface (ExtractQuadMeshOnSurface) or in the plane of
/// `parameters` (a conformal map of `mesh`, one (u, v) per vertex; solved here when it is
/// needed and not given) with ExtractQuadMeshInPlane, falling back to the surface (with the
/// reason in DomainFallback) when the surface is not a disc or the map folds. Throws as those
/// two, and InputError for a given map of the wrong size.
QuadExtractionResult ExtractQuadMesh(const TriangleMesh& mesh, const std::vector<TracedLine>& lines,
  const std::vector<Umbilic>& umbilics = {}, const QuadExtractionOptions& options = {},
  const ProgressCallback& progress = {}, const Eigen::Matrix2Xd* parameters = nullptr);

/// The construction on the surface. `umbilics` may be empty (the separatrix lines still give
/// theirs). Lines have a face per point (TracedLine) or, if open, per segment. Throws
/// InputError when a line refers to a face the mesh does not have, has a point off its face
/// (lines of another mesh), fewer than two points, a family other than 1 or 2, or mismatched
/// point and face counts; CancelledError when `progress` asks to stop.
QuadExtractionResult ExtractQuadMeshOnSurface(const TriangleMesh& mesh,
  const std::vector<TracedLine>& lines, const std::vector<Umbilic>& umbilics = {},
  const QuadExtractionOptions& options = {}, const ProgressCallback& progress = {});

/// Thrown by ExtractQuadMeshInPlane when the parameters cannot carry the construction: they fold
/// faces over others or make one degenerate (callers may build the mesh on the surface instead).
class PlaneDomainError : public InputError
{
public:
  using InputError::InputError;
};

/// The same construction in a parameter domain of `mesh` (Documentation/fields.md): `parameters` holds one
/// (u, v) per vertex (ConformalParameterizationResult::Coordinates), the lines and umbilics are
/// carried into the plane through their faces' barycentric coordinates, the mesh is built
/// there, where crossings and the edges' order around a vertex are those of flat triangles,
/// and its vertices are carried back onto the surface the same way. Kinds, SurfaceFaces, Lines
/// and the counts are those of the plane's construction; Quality, the area, the topology and the
/// crossing angles (as ExtractQuadMeshOnSurface measures them) are measured on the
/// surface; the options' thresholds (corners, boundary tolerance, reflex cuts) are judged in the
/// plane. Throws as ExtractQuadMeshOnSurface (the lines are checked on the surface), InputError
/// when `parameters` does not have one finite column per vertex, PlaneDomainError when it folds or
/// degenerates a face.
QuadExtractionResult ExtractQuadMeshInPlane(const TriangleMesh& mesh,
  const Eigen::Matrix2Xd& parameters, const std::vector<TracedLine>& lines,
  const std::vector<Umbilic>& umbilics = {}, const QuadExtractionOptions& options = {},
  const ProgressCallback& progress = {});

} // namespace pqmesh
