// Validation of triangle meshes: what is wrong with a mesh, where, and how bad.
//
// pqmesh's algorithms need a manifold, consistently oriented triangle mesh without degenerate
// or duplicate faces. ValidateMesh() lists every defect it finds; the TriangleMesh constructor
// runs the same checks and throws MeshDefectError for the first error.
#pragma once

#include "Mesh/MeshOptions.h"
#include "Support/Error.h"
#include "Support/Types.h"

#include <string>
#include <vector>

namespace pqmesh
{

/// What can be wrong with a mesh, in the order the checks run. The first error found is the one
/// MeshDefectError reports.
enum class MeshDefect
{
  EmptyMesh,           ///< no points or no faces
  NonFiniteCoordinate, ///< a point has a NaN or infinite coordinate; elements: vertices
  IndexOutOfRange,     ///< a face refers to a vertex that does not exist; elements: faces
  DegenerateFace,      ///< a face repeats a vertex or has zero area; elements: faces
  DuplicateFace,       ///< a face has the same three vertices as an earlier one; elements: faces
  NonManifoldEdge,     ///< an edge is shared by more than two faces; elements: vertex pairs
  NonManifoldVertex,   ///< the faces around a vertex form more than one fan; elements: vertices
  NonOrientable,       ///< no consistent orientation exists (a Möbius strip); elements: faces
  InconsistentOrientation, ///< neighbouring faces disagree on an edge's direction; elements: vertex
                           ///< pairs
  UnreferencedVertex,      ///< a point no face uses (a warning only); elements: vertices
  CoordinateScale,         ///< the model is too small or too far out for double precision (see
                           ///< CheckCoordinateScale); no elements
};

/// A short stable name, e.g. "non-manifold-edge" (used in messages and in JSON).
const char* ToString(MeshDefect defect);

enum class Severity
{
  Warning, ///< reported; the mesh is still usable
  Error,   ///< the mesh cannot be used
};

const char* ToString(Severity severity);

/// One kind of defect and where it occurs.
struct MeshIssue
{
  MeshDefect Defect = MeshDefect::EmptyMesh;
  Severity Level = Severity::Error;
  /// How many elements have the defect.
  std::size_t Count = 0;
  /// The first offending elements (at most kMaxListedElements of them): vertex or face indices,
  /// or for edge defects the two vertex indices of each edge, one after the other.
  std::vector<Index> Elements;
  /// A sentence for people: what, how many, and where.
  std::string Message;

  static constexpr std::size_t kMaxListedElements = 16;
};

/// What validation found, and what it changed (see MeshOptions).
struct ValidationReport
{
  std::vector<MeshIssue> Issues;
  /// Changes made to the faces: orientation repaired, closed parts reversed to face outward.
  std::vector<std::string> Repairs;

  bool HasErrors() const;
  /// The first issue of Severity::Error, or nullptr.
  const MeshIssue* FirstError() const;
  /// The issue of that kind, or nullptr.
  const MeshIssue* Find(MeshDefect defect) const;
};

/// Thrown for a mesh pqmesh cannot work on. The message names the defect and where it is.
class MeshDefectError : public InputError
{
public:
  MeshDefectError(MeshIssue issue, std::size_t otherErrors);
  MeshDefect GetDefect() const { return Issue.Defect; }
  const MeshIssue& GetIssue() const { return Issue; }

private:
  MeshIssue Issue;
};

/// Checks `points` and `faces` and lists every defect found (see MeshDefect for the checks and
/// their order). Does not throw for a bad mesh (inspect the report), only InputError for one of
/// more than kMaxElements points or faces.
ValidationReport ValidateMesh(
  const Points& points, const std::vector<Face>& faces, const MeshOptions& options = {});

/// Checks that every point is finite. Returns a NonFiniteCoordinate issue, or an issue with
/// Count == 0 when all coordinates are finite.
MeshIssue CheckCoordinates(const Points& points);

/// The sizes pqmesh works at: a model at least kSmallestModelSize across (its bounding-box
/// diagonal), coordinates up to kLargestCoordinate, and a model at least kSmallestRelativeSize
/// times its largest coordinate (a shape far below the coordinates' rounding has no
/// curvature). Site coordinates (a model 1e7 sizes from the origin) are well inside.
constexpr double kSmallestModelSize = 1e-6;
constexpr double kLargestCoordinate = 1e15;
constexpr double kSmallestRelativeSize = 1e-11;

/// A CoordinateScale issue (Count 1) when the finite `points` are outside those sizes.
MeshIssue CheckCoordinateScale(const Points& points);

/// Checks the vertex indices of polygons given in compressed rows against `numPoints`: the one
/// check that must run before anything reads a point through a face. Returns an
/// IndexOutOfRange issue, or an issue with Count == 0 when all indices are valid.
MeshIssue CheckIndexRange(std::size_t numPoints, const CompressedRows& polygons);

/// What a polygon mesh gets checked for before it is triangulated, and what triangulating it
/// makes.
struct PolygonCheck
{
  /// The first defect: IndexOutOfRange (CheckIndexRange), else DegenerateFace for polygons of
  /// fewer than three points or of more than three that repeat one (a triangulation would drop
  /// them; a triangle that repeats a vertex is TriangleMesh's to report); Count 0 for none.
  MeshIssue Issue;
  /// Polygons of more than three points, and the triangles a triangulation makes of all of them.
  std::size_t NumLargePolygons = 0;
  std::size_t NumTriangles = 0;
};
/// `others`: the mesh's other cells (strips, lines, vertices), whose indices are checked too,
/// after the polygons' and before the degenerate polygons.
PolygonCheck CheckPolygons(std::size_t numPoints, const CompressedRows& polygons,
  const std::vector<CompressedRows>& others = {});

} // namespace pqmesh
