#include "Grid/CutGraph.h"

#include "Support/Error.h"

#include <algorithm>
#include <deque>
#include <string>

namespace pqmesh
{

namespace
{

// Per vertex, the edge to each neighbour of its ring (VertexNeighbors order).
std::vector<std::vector<Index>> RingEdges(const TriangleMesh& mesh)
{
  std::vector<std::vector<Index>> edges(mesh.NumVertices());
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    for (Index w : mesh.VertexNeighbors(v))
    {
      edges[v].push_back(mesh.FindEdge(v, w));
    }
  }
  return edges;
}

Index OtherVertex(const EdgeRecord& edge, Index v)
{
  return edge.Vertices[0] == v ? edge.Vertices[1] : edge.Vertices[0];
}

// Whether a → b runs counter-clockwise in face f.
bool RunsForward(const Face& face, Index a, Index b)
{
  const int i = CornerOf(face, a);
  return face[i] == a && face[(i + 1) % 3] == b;
}

// Drops interior cut edges at non-cone vertices of cut degree 1 until none is left.
void Retract(const TriangleMesh& mesh, const std::vector<std::vector<Index>>& ringEdges,
  const std::vector<char>& isCone, std::vector<char>& cut, std::vector<int>& degree)
{
  std::deque<Index> queue;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    if (degree[v] == 1 && !isCone[v])
    {
      queue.push_back(v);
    }
  }
  while (!queue.empty())
  {
    const Index v = queue.front();
    queue.pop_front();
    if (degree[v] != 1 || isCone[v])
    {
      continue;
    }
    for (Index e : ringEdges[v])
    {
      if (!cut[e] || mesh.GetEdge(e).IsBoundary())
      {
        continue;
      }
      cut[e] = 0;
      --degree[v];
      const Index w = OtherVertex(mesh.GetEdge(e), v);
      if (--degree[w] == 1 && !isCone[w])
      {
        queue.push_back(w);
      }
      break;
    }
  }
}

// Splits each vertex's fan at its cut edges into cut vertices.
void SplitVertices(
  const TriangleMesh& mesh, const std::vector<std::vector<Index>>& ringEdges, CutGraph& graph)
{
  graph.CornerVertices.assign(3 * static_cast<std::size_t>(mesh.NumFaces()), kInvalidIndex);
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Span<Index> fan = mesh.VertexFaces(v);
    const std::size_t n = fan.size();
    if (n == 0)
    {
      continue;
    }
    // The edge between face i - 1 and face i of the fan is the edge to neighbour i.
    std::size_t start = 0;
    const bool boundary = mesh.IsBoundaryVertex(v);
    if (!boundary)
    {
      while (start < n && !graph.Cut[ringEdges[v][start]])
      {
        ++start;
      }
      start = start == n ? 0 : start;
    }
    Index id = kInvalidIndex;
    for (std::size_t k = 0; k < n; ++k)
    {
      const std::size_t i = (start + k) % n;
      if (k == 0 || graph.Cut[ringEdges[v][i]])
      {
        id = static_cast<Index>(graph.Sources.size());
        graph.Sources.push_back(v);
      }
      const Index f = fan[i];
      graph.CornerVertices[3 * static_cast<std::size_t>(f) + CornerOf(mesh.GetFace(f), v)] = id;
    }
  }
}

// Walks an arc from `start` along seam edge `e` until a node.
CutArc WalkArc(const TriangleMesh& mesh, const FrameFieldTopology& topology,
  const std::vector<std::vector<Index>>& ringEdges, const std::vector<char>& isNode, Index start,
  Index e, Index arcIndex, CutGraph& graph)
{
  CutArc arc;
  arc.Vertices.push_back(start);
  Index current = start;
  bool first = true;
  while (true)
  {
    const EdgeRecord& edge = mesh.GetEdge(e);
    const Index next = OtherVertex(edge, current);
    const Index left =
      RunsForward(mesh.GetFace(edge.Faces[0]), current, next) ? edge.Faces[0] : edge.Faces[1];
    const int matching =
      left == edge.Faces[0] ? topology.Matchings[e] : (4 - topology.Matchings[e]) % 4;
    if (first)
    {
      arc.Matching = matching;
      first = false;
    }
    else if (matching != arc.Matching)
    {
      throw NumericalError("cut graph: the matchings along a seam disagree at vertex " +
                           std::to_string(current) + " (" + std::to_string(arc.Matching) + " and " +
                           std::to_string(matching) + ")");
    }
    graph.EdgeArcs[e] = arcIndex;
    graph.SeamLeftFaces[e] = left;
    arc.Edges.push_back(e);
    arc.Vertices.push_back(next);
    if (isNode[next])
    {
      return arc;
    }
    current = next;
    e = kInvalidIndex;
    for (Index g : ringEdges[current])
    {
      if (graph.EdgeArcs[g] == kInvalidIndex && graph.Cut[g] && !mesh.GetEdge(g).IsBoundary())
      {
        e = g;
        break;
      }
    }
    if (e == kInvalidIndex)
    {
      throw NumericalError(
        "cut graph: a seam ends at vertex " + std::to_string(current) + ", which is not a node");
    }
  }
}

void BuildArcs(const TriangleMesh& mesh, const FrameFieldTopology& topology,
  const std::vector<std::vector<Index>>& ringEdges, const std::vector<char>& isCone,
  const std::vector<int>& degree, CutGraph& graph)
{
  const Index nv = mesh.NumVertices();
  std::vector<char> isNode(nv, 0);
  for (Index v = 0; v < nv; ++v)
  {
    if (degree[v] > 0 && (isCone[v] || degree[v] != 2))
    {
      isNode[v] = 1;
      graph.Nodes.push_back(v);
    }
  }
  graph.EdgeArcs.assign(mesh.NumEdges(), kInvalidIndex);
  graph.SeamLeftFaces.assign(mesh.NumEdges(), kInvalidIndex);
  auto walkFrom = [&](Index node)
  {
    for (Index e : ringEdges[node])
    {
      if (graph.Cut[e] && !mesh.GetEdge(e).IsBoundary() && graph.EdgeArcs[e] == kInvalidIndex)
      {
        const Index index = static_cast<Index>(graph.Arcs.size());
        graph.Arcs.push_back(WalkArc(mesh, topology, ringEdges, isNode, node, e, index, graph));
      }
    }
  };
  for (std::size_t k = 0; k < graph.Nodes.size(); ++k)
  {
    walkFrom(graph.Nodes[k]);
  }
  // Closed loops through vertices of degree 2 only: their lowest edge's first vertex is a node.
  for (Index e = 0; e < mesh.NumEdges(); ++e)
  {
    if (graph.Cut[e] && !mesh.GetEdge(e).IsBoundary() && graph.EdgeArcs[e] == kInvalidIndex)
    {
      const Index node = mesh.GetEdge(e).Vertices[0];
      isNode[node] = 1;
      graph.Nodes.push_back(node);
      walkFrom(node);
    }
  }
}

// The cut mesh, and the check that each of its components is a disc.
void BuildCutMesh(const TriangleMesh& mesh, CutGraph& graph)
{
  Points points(3, graph.NumCutVertices());
  for (Index c = 0; c < graph.NumCutVertices(); ++c)
  {
    points.col(c) = mesh.Point(graph.Sources[c]);
  }
  std::vector<Face> faces(mesh.NumFaces());
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    for (int i = 0; i < 3; ++i)
    {
      faces[f][i] = graph.CornerVertices[3 * static_cast<std::size_t>(f) + i];
    }
  }
  MeshOptions options;
  options.OrientClosedOutward = false;
  try
  {
    graph.CutMesh = std::make_unique<TriangleMesh>(points, faces, options);
  }
  catch (const InputError& error)
  {
    throw NumericalError(
      std::string("cut graph: the cut mesh is not a valid mesh: ") + error.what());
  }
  if (graph.CutMesh->GetFaces() != faces)
  {
    throw NumericalError("cut graph: the cut mesh's faces were re-oriented");
  }
  for (Index c = 0; c < graph.CutMesh->NumComponents(); ++c)
  {
    const ComponentInfo& info = graph.CutMesh->Component(c);
    if (info.EulerCharacteristic != 1 || info.NumBoundaryLoops != 1)
    {
      throw NumericalError("cut graph: a component of the cut mesh has Euler characteristic " +
                           std::to_string(info.EulerCharacteristic) + " and " +
                           std::to_string(info.NumBoundaryLoops) +
                           " boundary loops, not a disc (a closed surface with fewer than two "
                           "cones cannot be cut open)");
    }
  }
}

} // namespace

CutGraph ComputeCutGraph(const TriangleMesh& mesh, const FrameFieldTopology& topology)
{
  const Index nv = mesh.NumVertices(), ne = mesh.NumEdges(), nf = mesh.NumFaces();
  if (static_cast<Index>(topology.InTree.size()) != ne ||
      static_cast<Index>(topology.Matchings.size()) != ne ||
      static_cast<Index>(topology.QuarterIndices.size()) != nv ||
      static_cast<Index>(topology.TreeEdges.size()) != nf)
  {
    throw InputError("cut graph: the frame field topology does not match the mesh");
  }
  CutGraph graph;
  const std::vector<std::vector<Index>> ringEdges = RingEdges(mesh);
  std::vector<char> isCone(nv, 0);
  for (Index v = 0; v < nv; ++v)
  {
    isCone[v] = topology.QuarterIndices[v] != 0;
  }
  graph.Cut.assign(ne, 0);
  std::vector<int> degree(nv, 0);
  for (Index e = 0; e < ne; ++e)
  {
    if (!topology.InTree[e])
    {
      graph.Cut[e] = 1;
      ++degree[mesh.GetEdge(e).Vertices[0]];
      ++degree[mesh.GetEdge(e).Vertices[1]];
    }
  }
  Retract(mesh, ringEdges, isCone, graph.Cut, degree);
  // Inside the cut mesh (a disc, its cones on the cut) the combed field has no holonomy: every
  // edge the retraction dropped has matching 0.
  for (Index e = 0; e < ne; ++e)
  {
    if (!graph.Cut[e] && topology.Matchings[e] != 0)
    {
      throw NumericalError("cut graph: edge " + std::to_string(e) +
                           " is not cut but has matching " + std::to_string(topology.Matchings[e]));
    }
    graph.NumSeamEdges += graph.Cut[e] && !mesh.GetEdge(e).IsBoundary();
  }
  SplitVertices(mesh, ringEdges, graph);
  BuildArcs(mesh, topology, ringEdges, isCone, degree, graph);
  BuildCutMesh(mesh, graph);
  return graph;
}

} // namespace pqmesh
