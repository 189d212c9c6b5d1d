// TriangleMesh: a validated, manifold, consistently oriented triangle mesh with the adjacency
// every pqmesh stage needs.
//
// Built once from vertex and face arrays (O(F log F)); afterwards every query is O(1) or
// proportional to its answer. The constructor validates (see MeshValidation.h) and throws
// MeshDefectError for a mesh it cannot represent, so code holding a TriangleMesh may assume:
// every edge has one or two faces, every vertex's faces form one fan, and neighbouring faces
// agree on orientation. Closed components are oriented outward unless told otherwise.
#pragma once

#include "Mesh/MeshValidation.h"
#include "Support/Types.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace pqmesh
{

/// An undirected edge: its two vertices, in the direction the edge runs in Faces[0], and the one
/// or two faces beside it (Faces[1] == kInvalidIndex on the boundary).
struct EdgeRecord
{
  std::array<Index, 2> Vertices{ kInvalidIndex, kInvalidIndex };
  std::array<Index, 2> Faces{ kInvalidIndex, kInvalidIndex };
  bool IsBoundary() const { return Faces[1] == kInvalidIndex; }
};

/// Counts of one connected component (faces connected through edges).
struct ComponentInfo
{
  Index NumVertices = 0;
  Index NumEdges = 0;
  Index NumFaces = 0;
  Index NumBoundaryLoops = 0;
  /// V − E + F of the component.
  int EulerCharacteristic = 0;
  bool IsClosed() const { return NumBoundaryLoops == 0; }
  /// (2 − χ − b) / 2: the number of handles of the (orientable) component.
  int Genus() const { return (2 - EulerCharacteristic - NumBoundaryLoops) / 2; }
};

class TriangleMesh
{
public:
  /// Validates and builds the adjacency. Faces may be re-oriented (MeshOptions says when); the
  /// report, if given, receives every issue found and the repairs made.
  /// Throws MeshDefectError when the mesh has an error-level defect.
  TriangleMesh(Points points, std::vector<Face> faces, const MeshOptions& options = {},
    ValidationReport* report = nullptr);

  // ---- elements
  Index NumVertices() const { return static_cast<Index>(Coordinates.cols()); }
  Index NumFaces() const { return static_cast<Index>(FaceList.size()); }
  Index NumEdges() const { return static_cast<Index>(Edges.size()); }
  const Points& GetPoints() const { return Coordinates; }
  Eigen::Vector3d Point(Index v) const { return Coordinates.col(v); }
  /// The faces, possibly re-oriented by the constructor: use these, not the input faces.
  const std::vector<Face>& GetFaces() const { return FaceList; }
  const Face& GetFace(Index f) const { return FaceList[f]; }
  const EdgeRecord& GetEdge(Index e) const { return Edges[e]; }

  // ---- adjacency
  /// The faces around `v` in counter-clockwise order (seen from the normals' side). For a
  /// boundary vertex the fan runs from the face on the boundary edge leaving `v` (in the
  /// direction of its boundary loop) to the face on the boundary edge entering `v`.
  Span<Index> VertexFaces(Index v) const { return VertexFaceRows.Row(v); }
  /// The one-ring of `v`, counter-clockwise, matching VertexFaces: face i of the fan lies between
  /// neighbours i and i+1 (cyclically for interior vertices). A boundary vertex has one more
  /// neighbour than faces; its first and last neighbours are on the boundary.
  Span<Index> VertexNeighbors(Index v) const { return VertexNeighborRows.Row(v); }
  /// The edges of face f: edge i runs from corner i to corner (i+1) mod 3.
  std::array<Index, 3> FaceEdges(Index f) const
  {
    return { FaceEdgeList[3 * f], FaceEdgeList[3 * f + 1], FaceEdgeList[3 * f + 2] };
  }
  /// The face across edge i of face f, or kInvalidIndex on the boundary.
  Index FaceNeighbor(Index f, int i) const { return FaceNeighborList[3 * f + i]; }
  /// The edge between two vertices, or kInvalidIndex if they are not adjacent.
  Index FindEdge(Index a, Index b) const;
  bool IsBoundaryVertex(Index v) const { return BoundaryVertex[v] != 0; }
  /// Whether any face uses the vertex (see MeshDefect::UnreferencedVertex).
  bool IsReferenced(Index v) const { return !VertexFaceRows.Row(v).empty(); }

  // ---- global structure
  /// Boundary loops as vertex cycles, each running in the direction of its faces' edges (the
  /// surface lies to the left, seen from the normals' side).
  const std::vector<std::vector<Index>>& BoundaryLoops() const { return Loops; }
  Index NumComponents() const { return static_cast<Index>(Components.size()); }
  const ComponentInfo& Component(Index c) const { return Components[c]; }
  /// The component of each face, numbered by their first face.
  Index FaceComponent(Index f) const { return FaceComponentIds[f]; }
  /// The component of each vertex; kInvalidIndex for unreferenced vertices.
  Index VertexComponent(Index v) const { return VertexComponentIds[v]; }
  /// V − E + F over the referenced vertices (the sum over components).
  int EulerCharacteristic() const;
  bool IsClosed() const { return Loops.empty(); }

  // ---- geometry
  /// Unit normal of face f (counter-clockwise corners).
  Eigen::Vector3d FaceNormal(Index f) const;
  double FaceArea(Index f) const;
  double TotalArea() const;
  /// Bounding box of the referenced vertices.
  Eigen::AlignedBox3d BoundingBox() const;
  double MeanEdgeLength() const;

private:
  friend class TriangleMeshBuilder;

  Points Coordinates;
  std::vector<Face> FaceList;
  std::vector<EdgeRecord> Edges;
  std::vector<Index> FaceEdgeList;     // 3 per face
  std::vector<Index> FaceNeighborList; // 3 per face, across FaceEdgeList's edges (patch walks)
  CompressedRows VertexFaceRows;
  CompressedRows VertexNeighborRows;
  std::vector<char> BoundaryVertex;
  std::vector<std::vector<Index>> Loops;
  std::vector<ComponentInfo> Components;
  std::vector<Index> FaceComponentIds;
  std::vector<Index> VertexComponentIds;
};

/// The vertices within `rings` edges of `v` (v first, then by ring), using `scratch` (one entry
/// per vertex, all 0 on entry and on return) to mark visited vertices.
void CollectRings(const TriangleMesh& mesh, Index v, int rings, std::vector<Index>& out,
  std::vector<std::uint8_t>& scratch);

/// A surface's counts and figures as stage 1 and later report them.
struct SurfaceFigures
{
  Index NumEdges = 0;
  Index NumComponents = 0;
  Index NumBoundaryLoops = 0;
  Index NumBoundaryEdges = 0;
  int EulerCharacteristic = 0;
  double MeanEdgeLength = 0;
  /// Per component.
  std::vector<int> Genus, BoundaryLoops, ComponentEulerCharacteristic;
};

/// `mesh`'s figures; with `polygons` (the faces `mesh` triangulates, on its points) the edges and
/// their mean length are the polygons', not the triangulation's.
SurfaceFigures MeasureSurface(const TriangleMesh& mesh, const CompressedRows* polygons = nullptr);

} // namespace pqmesh
