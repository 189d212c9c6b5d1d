// The extraction's graph of a line network on the surface, shared by its phases (internal to
// Filters/Core/Quads; QuadExtraction.h is the stage's interface):
// - QuadVertices.cxx: vertices where lines cross, end, meet the boundary, and at umbilics;
// - QuadEdges.cxx: edges along the lines and the boundary loops;
// - QuadFaces.cxx: the faces of the half-edge construction (thesis 4.2.5), umbilic tips joined;
// - QuadRepairs.cxx: facing T-junctions joined, boundary ends snapped, faces cut convex;
// - QuadExtraction.cxx: the whole run and its result; QuadExtractionInPlane.cxx: the same in a
//   conformal parameter plane.
#pragma once

#include "Quads/QuadExtraction.h"

#include "Mesh/PointIndex.h"

#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace pqmesh
{
namespace quads
{

/// A point of an edge's path on the surface, with the face the path continues in.
struct PathPoint
{
  Eigen::Vector3d Position;
  Index Face;
};

struct GraphVertex
{
  Eigen::Vector3d Position;
  Index Face;
  int Kind;
  std::array<Index, 2> Lines{ kInvalidIndex, kInvalidIndex };
};

struct GraphEdge
{
  Index From, To;
  std::vector<PathPoint> Path; ///< From's position first, To's last
  bool Boundary;
  Index Line = kInvalidIndex; ///< the line it runs along (kInvalidIndex on the boundary)
};

/// A vertex on a line (or a boundary loop) at a parameter: segment index + fraction.
struct Station
{
  double Parameter;
  Index Vertex;
  bool operator<(const Station& o) const
  {
    return Parameter != o.Parameter ? Parameter < o.Parameter : Vertex < o.Vertex;
  }
};

/// An interior vertex to join to the face around it (an umbilic at the tip of a dangling
/// edge, or reached by no line).
struct Tip
{
  Index Vertex;
  Index Anchor; ///< the corner it hung from, or kInvalidIndex
};

double Angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// Two unit tangents spanning the plane orthogonal to `n`.
std::array<Eigen::Vector3d, 2> TangentBasis(const Eigen::Vector3d& n);

/// The point at `fraction` of a path's arclength, with the face it lies in.
PathPoint PointAlong(const std::vector<PathPoint>& path, double fraction);

/// Splits `path` at `fraction` of its arclength: the part before (ending at the split point)
/// and after (starting there).
std::array<std::vector<PathPoint>, 2> SplitPath(
  const std::vector<PathPoint>& path, double fraction);

/// Newell's normal of a polygon (unnormalised: its length is twice the projected area).
Eigen::Vector3d PolygonNormal(const std::vector<Eigen::Vector3d>& corners);

/// Whether `p` lies inside the polygon `corners` projected onto the plane orthogonal to `n`.
bool ContainsProjected(
  const std::vector<Eigen::Vector3d>& corners, const Eigen::Vector3d& p, const Eigen::Vector3d& n);

std::size_t NumSegments(const TracedLine& line);

Eigen::Vector3d LinePoint(const TracedLine& line, std::size_t i);

/// The direction of `line` at segment k: the chord over the neighbouring segments as far as
/// needed to be `length` (a mean edge) long (a segment can be a sliver where the line crosses a
/// mesh edge next to a vertex, and a closed line's closing segment a sideways step of up to half
/// an edge back to its seed).
Eigen::Vector3d WidenedChord(const TracedLine& line, std::size_t k, double length);

/// Throws InputError naming the first line that is not a stage-4 line of `mesh`.
void ValidateLines(const TriangleMesh& mesh, const std::vector<TracedLine>& lines);

class Extractor
{
public:
  Extractor(const TriangleMesh& mesh, const std::vector<TracedLine>& lines,
    const std::vector<Umbilic>& umbilics, const QuadExtractionOptions& options,
    const ProgressCallback& progress)
    : Mesh(mesh)
    , Lines(lines)
    , Options(options)
    , Progress(progress)
  {
    const Eigen::AlignedBox3d box = mesh.BoundingBox();
    Diagonal = box.isEmpty() ? 1.0 : std::max(box.diagonal().norm(), 1e-300);
    MergeDistance = 1e-7 * Diagonal;
    EdgeLength = mesh.MeanEdgeLength();
    ValidateLines(mesh, lines);
    CollectUmbilics(umbilics);
  }

  QuadExtractionResult Run();

private:
  const TriangleMesh& Mesh;
  const std::vector<TracedLine>& Lines;
  const QuadExtractionOptions& Options;
  const ProgressCallback& Progress;
  double Diagonal = 1;
  double MergeDistance = 0;
  double EdgeLength = 0;

  std::vector<GraphVertex> Vertices;
  std::vector<GraphEdge> Edges;
  std::vector<std::vector<Station>> Stations;     // per line
  std::vector<std::vector<double>> Arc;           // per line: arclength at each point (and
                                                  // after a closed line's closing segment)
  std::vector<std::vector<Station>> LoopStations; // per boundary loop
  std::vector<Index> UmbilicVertices;             // vertex ids
  std::unique_ptr<PointIndex> UmbilicIndex;       // their positions
  std::vector<std::vector<Index>> Polygons;
  std::vector<Tip> PendingTips;
  std::vector<double> CrossingAngles; // per vertex (crossings only)
  Index NumTrimmed = 0;
  Index NumJoined = 0;
  Index NumDropped = 0;
  Index NumHoles = 0;
  Index NumSplit = 0;
  Index NumFacing = 0;
  Index NumSnapped = 0;

  Eigen::Vector3d PointAt(const TracedLine& line, double parameter) const
  {
    const std::size_t segments = NumSegments(line);
    const std::size_t k = std::min(static_cast<std::size_t>(parameter), segments - 1);
    const double t = parameter - static_cast<double>(k);
    return LinePoint(line, k) + t * (LinePoint(line, k + 1) - LinePoint(line, k));
  }

  /// The arclength along line `l` between two parameters (segment index + fraction); the
  /// shorter way round for a closed line.
  double ArcGap(Index l, double p, double q) const;

  Index FaceAt(const TracedLine& line, double parameter) const
  {
    const std::size_t k = std::min(static_cast<std::size_t>(parameter), NumSegments(line) - 1);
    return line.Faces[k];
  }

  Index AddVertex(const Eigen::Vector3d& p, Index face, int kind)
  {
    Vertices.push_back({ p, face, kind, { kInvalidIndex, kInvalidIndex } });
    CrossingAngles.push_back(0.0);
    return static_cast<Index>(Vertices.size() - 1);
  }

  void CollectUmbilics(const std::vector<Umbilic>& umbilics);

  bool AtLineEnd(Index line, const Eigen::Vector3d& p) const;

  bool EndsAt(Index line, Index vertex) const
  {
    const auto& ends = EndVertices[static_cast<std::size_t>(line)];
    return ends[0] == vertex || ends[1] == vertex;
  }

  Index NearestUmbilic(const Eigen::Vector3d& p, double radius) const;

  /// The boundary loop and parameter (loop edge index + fraction) of a point on the
  /// boundary edges of `face`; loop −1 if the face has none.
  std::pair<Index, double> BoundaryPosition(Index face, const Eigen::Vector3d& p) const;

  std::vector<std::pair<Index, Index>> LoopOf;   // boundary vertex -> (loop, position)
  std::vector<std::array<Index, 2>> EndVertices; // the vertices a line starts and ends at

  void AttachLineEnds();

  void FindCrossings();

  /// The path of `line` from station a to station b: b after a, or, with `wrap` (a closed
  /// line's last station to its first), through the line's closing segment.
  std::vector<PathPoint> LinePath(
    const TracedLine& line, const Station& a, const Station& b, bool wrap) const;

  void BuildLineEdges();

  void BuildBoundaryEdges();

  /// Loops (an edge from a vertex to itself) get two split vertices, edges joining the same
  /// two vertices as another one split vertex, so that faces have distinct corners.
  void SplitRepeatedEdges();

  void BuildFaces();

  /// Twice the signed area of a walk seen from the surface's normals (positive when it runs
  /// counter-clockwise).
  double Turning(const std::vector<Index>& walk) const;

  /// A part of the network connected to nothing else (lines that reach neither the boundary
  /// nor the rest, a hole no line reaches) has one walk around its outline, clockwise: the
  /// inner boundary of the face around it, which one polygon cannot represent. In each surface
  /// component the part with the most edges is the network; every other part loses its most
  /// clockwise walk (counted as a hole). Decided by connectivity, not by sign alone: a face of
  /// the network that spans a strongly curved region can have any turning sign.
  void DropInnerOutlines(std::vector<std::vector<Index>>& walks);

  /// A face loop: dangling edges (spikes) removed, their umbilic tips kept to be joined.
  void AddLoop(std::vector<Index> loop);

  std::vector<Eigen::Vector3d> CornerPositions(const std::vector<Index>& polygon) const
  {
    std::vector<Eigen::Vector3d> corners;
    for (Index v : polygon)
    {
      corners.push_back(Vertices[static_cast<std::size_t>(v)].Position);
    }
    return corners;
  }

  /// Joins each pending tip to every second corner of the face that holds it.
  void JoinTips();

  /// Two lines of one family that stop short of each other, one from each side of a cell,
  /// leave a hexagon with a straight corner (a T-junction) on two opposite sides: the edge
  /// between those corners completes the grid, two quads.
  void JoinFacingTJunctions();

  /// Where the boundary passes obliquely next to a crossing, the lines through it reach the
  /// boundary a short way apart and leave slivers: a short boundary edge in a pentagon (the
  /// crossing outside), or a small triangle of the crossing and the two boundary vertices
  /// between two pentagons (the crossing inside). Merging the two boundary vertices (with
  /// the crossing) into the middle of their boundary edge makes those pentagons quads; the
  /// two lines then end together on the boundary. Merges that would turn a quad into a
  /// triangle are not made.
  void SnapBoundaryEnds();

  /// Cuts faces into convex quads and triangles: every n-gon and concave quad when
  /// `allPolygons`, else only the faces with a reflex corner (NearlyConvex). A concave or folded
  /// face cannot become a planar convex panel (its angle sum stays short of (n - 2) pi), so
  /// stage 6 could never meet its angle-defect bar on it.
  void CutPolygons(bool allPolygons);

  void Finish(QuadExtractionResult& result);
};

} // namespace quads
} // namespace pqmesh
