#include "Mesh/TriangleMesh.h"

#include "Mesh/PolygonMesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace pqmesh
{

namespace
{

// Collects the elements of one kind of defect; words the message when done.
class IssueCollector
{
public:
  IssueCollector(MeshDefect defect, Severity level)
  {
    Issue.Defect = defect;
    Issue.Level = level;
  }
  void Add(Index id)
  {
    if (Issue.Elements.size() < MeshIssue::kMaxListedElements)
    {
      Issue.Elements.push_back(id);
    }
    ++Issue.Count;
  }
  void AddPair(Index a, Index b)
  {
    if (Issue.Elements.size() + 2 <= MeshIssue::kMaxListedElements)
    {
      Issue.Elements.push_back(a);
      Issue.Elements.push_back(b);
    }
    ++Issue.Count;
  }
  bool Empty() const { return Issue.Count == 0; }
  std::size_t Count() const { return Issue.Count; }

  // "3 faces are degenerate: 4, 9, 12": `what` is worded for the count, `list` names the
  // elements.
  void Finish(ValidationReport& report, const std::string& what, bool pairs, const char* noun,
    const char* nouns)
  {
    if (Empty())
    {
      return;
    }
    std::ostringstream out;
    out << what << ": " << (Issue.Count > 1 ? nouns : noun) << " ";
    const std::size_t step = pairs ? 2 : 1;
    for (std::size_t i = 0; i < Issue.Elements.size(); i += step)
    {
      out << (i > 0 ? ", " : "") << Issue.Elements[i];
      if (pairs)
      {
        out << "-" << Issue.Elements[i + 1];
      }
    }
    if (Issue.Count > Issue.Elements.size() / step)
    {
      out << ", ...";
    }
    Issue.Message = out.str();
    report.Issues.push_back(std::move(Issue));
  }

private:
  MeshIssue Issue;
};

std::string Plural(std::size_t n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Union-find with path halving, for grouping face corners into fans.
struct DisjointSets
{
  explicit DisjointSets(std::size_t n)
    : Parent(n)
  {
    std::iota(Parent.begin(), Parent.end(), Index(0));
  }
  Index Find(Index x)
  {
    while (Parent[x] != x)
    {
      Parent[x] = Parent[Parent[x]];
      x = Parent[x];
    }
    return x;
  }
  void Unite(Index a, Index b)
  {
    a = Find(a);
    b = Find(b);
    if (a != b)
    {
      Parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<Index> Parent;
};

// Rows of `numRows` filled from (row, value) pairs in the order given.
template<class Pairs>
CompressedRows MakeRows(std::size_t numRows, const Pairs& pairs)
{
  CompressedRows rows;
  rows.Offsets.assign(numRows + 1, 0);
  for (const auto& pair : pairs)
  {
    ++rows.Offsets[pair.first + 1];
  }
  std::partial_sum(rows.Offsets.begin(), rows.Offsets.end(), rows.Offsets.begin());
  rows.Values.resize(rows.Offsets.back());
  std::vector<Index> fill(rows.Offsets.begin(), rows.Offsets.end() - 1);
  for (const auto& pair : pairs)
  {
    rows.Values[fill[pair.first]++] = pair.second;
  }
  return rows;
}

} // namespace

// Runs the checks of MeshValidation.h in order and builds the adjacency of a TriangleMesh.
// Checks that cannot run after an earlier failure (nothing can be read through out-of-range
// indices) are skipped; the others all run so that the report is complete.
class TriangleMeshBuilder
{
public:
  TriangleMeshBuilder(TriangleMesh& mesh, const MeshOptions& options, ValidationReport& report)
    : Mesh(mesh)
    , Options(options)
    , Report(report)
  {
  }

  // Returns false when the report has errors; the mesh is then incomplete.
  bool Run()
  {
    if (static_cast<std::size_t>(Mesh.Coordinates.cols()) > kMaxElements ||
        Mesh.FaceList.size() > kMaxElements)
    {
      throw InputError("the mesh is too large for pqmesh (at most " + std::to_string(kMaxElements) +
                       " points and faces)");
    }
    const Index numFaces = Mesh.NumFaces();
    if (Mesh.NumVertices() == 0 || numFaces == 0)
    {
      MeshIssue issue;
      issue.Defect = MeshDefect::EmptyMesh;
      issue.Count = 1;
      issue.Message = "the mesh has " + Plural(Mesh.NumVertices(), "point", "points") + " and " +
                      Plural(numFaces, "face", "faces");
      Report.Issues.push_back(issue);
      return false;
    }
    CheckCoordinates();
    if (!CheckIndices())
    {
      return false;
    }
    Skip.assign(numFaces, 0);
    CheckDegenerateFaces();
    CheckDuplicateFaces();
    GroupEdges();
    CheckFans();
    OrientFaces();
    CheckUnreferenced();
    if (Report.HasErrors())
    {
      return false;
    }
    BuildVertexAdjacency();
    BuildBoundaryLoops();
    BuildComponentInfo();
    BuildFaceNeighbors();
    return true;
  }

private:
  void CheckCoordinates()
  {
    MeshIssue issue = pqmesh::CheckCoordinates(Mesh.Coordinates);
    if (issue.Count == 0)
    {
      issue = pqmesh::CheckCoordinateScale(Mesh.Coordinates);
    }
    if (issue.Count > 0)
    {
      Report.Issues.push_back(std::move(issue));
    }
  }

  bool CheckIndices()
  {
    const auto n = static_cast<std::size_t>(Mesh.NumVertices());
    CompressedRows rows;
    rows.Offsets.resize(Mesh.FaceList.size() + 1);
    for (std::size_t f = 0; f <= Mesh.FaceList.size(); ++f)
    {
      rows.Offsets[f] = static_cast<Index>(3 * f);
    }
    rows.Values.reserve(3 * Mesh.FaceList.size());
    for (const Face& face : Mesh.FaceList)
    {
      rows.Values.insert(rows.Values.end(), face.begin(), face.end());
    }
    MeshIssue issue = CheckIndexRange(n, rows);
    if (issue.Count > 0)
    {
      Report.Issues.push_back(std::move(issue));
      return false;
    }
    return true;
  }

  void CheckDegenerateFaces()
  {
    IssueCollector bad(MeshDefect::DegenerateFace, Severity::Error);
    const Points& p = Mesh.Coordinates;
    for (Index f = 0; f < Mesh.NumFaces(); ++f)
    {
      const Face& t = Mesh.FaceList[f];
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      {
        Skip[f] = 1; // its edges would make nonsense of the topology
        bad.Add(f);
        continue;
      }
      if (!(p.col(t[0]).allFinite() && p.col(t[1]).allFinite() && p.col(t[2]).allFinite()))
      {
        continue; // reported as a non-finite coordinate, not again as zero area
      }
      const Eigen::Vector3d a = p.col(t[1]) - p.col(t[0]);
      const Eigen::Vector3d b = p.col(t[2]) - p.col(t[0]);
      const Eigen::Vector3d c = p.col(t[2]) - p.col(t[1]);
      const double longest = std::max({ a.squaredNorm(), b.squaredNorm(), c.squaredNorm() });
      if (!(a.cross(b).norm() > Options.DegenerateAreaTolerance * longest))
      {
        bad.Add(f);
      }
    }
    bad.Finish(Report,
      Plural(bad.Count(), "face is degenerate (repeats a vertex or has zero area)",
        "faces are degenerate (repeat a vertex or have zero area)"),
      false, "face", "faces");
  }

  void CheckDuplicateFaces()
  {
    // Faces bucketed by their smallest vertex (a counting sort, O(F)); duplicates share a bucket.
    const Index numFaces = Mesh.NumFaces();
    std::vector<Index> offsets(Mesh.NumVertices() + 1, 0);
    std::vector<Face> sorted(numFaces);
    for (Index f = 0; f < numFaces; ++f)
    {
      sorted[f] = Mesh.FaceList[f];
      std::sort(sorted[f].begin(), sorted[f].end());
      if (!Skip[f])
      {
        ++offsets[sorted[f][0] + 1];
      }
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<Index> bucket(offsets.back());
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for (Index f = 0; f < numFaces; ++f)
    {
      if (!Skip[f])
      {
        bucket[fill[sorted[f][0]]++] = f;
      }
    }
    IssueCollector bad(MeshDefect::DuplicateFace, Severity::Error);
    std::vector<Index> duplicates;
    for (Index v = 0; v < Mesh.NumVertices(); ++v)
    {
      const auto begin = bucket.begin() + offsets[v];
      const auto end = bucket.begin() + offsets[v + 1];
      std::sort(begin, end,
        [&sorted](Index a, Index b)
        { return sorted[a] < sorted[b] || (sorted[a] == sorted[b] && a < b); });
      for (auto it = begin; it != end && it + 1 != end; ++it)
      {
        if (sorted[*it] == sorted[*(it + 1)])
        {
          duplicates.push_back(*(it + 1)); // the later face is the duplicate
        }
      }
    }
    std::sort(duplicates.begin(), duplicates.end());
    for (Index f : duplicates)
    {
      Skip[f] = 1;
      bad.Add(f);
    }
    bad.Finish(Report,
      Plural(bad.Count(), "face has the same vertices as an earlier face",
        "faces have the same vertices as earlier faces"),
      false, "face", "faces");
  }

  // Half-edges bucketed by their smaller vertex (a counting sort, O(F)), then by the larger one
  // within each bucket: each run of equal pairs is one edge. Edges come out ordered by
  // (smaller, larger) vertex.
  void GroupEdges()
  {
    const Index numFaces = Mesh.NumFaces();
    const Index numVertices = Mesh.NumVertices();
    std::vector<Index> offsets(numVertices + 1, 0);
    for (Index f = 0; f < numFaces; ++f)
    {
      if (Skip[f])
      {
        continue;
      }
      for (int i = 0; i < 3; ++i)
      {
        ++offsets[std::min(Mesh.FaceList[f][i], Mesh.FaceList[f][(i + 1) % 3]) + 1];
      }
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<std::pair<Index, Index>> entries(offsets.back()); // (larger vertex, half-edge)
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for (Index f = 0; f < numFaces; ++f)
    {
      if (Skip[f])
      {
        continue;
      }
      for (int i = 0; i < 3; ++i)
      {
        const Index a = Mesh.FaceList[f][i];
        const Index b = Mesh.FaceList[f][(i + 1) % 3];
        entries[fill[std::min(a, b)]++] = { std::max(a, b), 3 * f + i };
      }
    }

    Mesh.FaceEdgeList.assign(3 * static_cast<std::size_t>(numFaces), kInvalidIndex);
    Mesh.Edges.clear();
    Mesh.Edges.reserve(entries.size() / 2 + 1);
    OnNonManifoldEdge.assign(numVertices, 0);
    IssueCollector nonManifold(MeshDefect::NonManifoldEdge, Severity::Error);
    for (Index lo = 0; lo < numVertices; ++lo)
    {
      const auto first = entries.begin() + offsets[lo];
      const auto last = entries.begin() + offsets[lo + 1];
      std::sort(first, last);
      for (auto begin = first; begin != last;)
      {
        auto end = begin + 1;
        while (end != last && end->first == begin->first)
        {
          ++end;
        }
        if (end - begin > 2)
        {
          nonManifold.AddPair(lo, begin->first);
          OnNonManifoldEdge[lo] = OnNonManifoldEdge[begin->first] = 1;
        }
        else
        {
          EdgeRecord edge;
          const Index e = static_cast<Index>(Mesh.Edges.size());
          for (auto k = begin; k != end; ++k)
          {
            edge.Faces[k - begin] = k->second / 3;
            Mesh.FaceEdgeList[k->second] = e;
          }
          // Consistent neighbours run through the edge in opposite directions.
          if (end - begin == 2 &&
              HalfEdgeStart(begin->second) == HalfEdgeStart((begin + 1)->second))
          {
            SameDirection.push_back(e);
          }
          Mesh.Edges.push_back(edge);
        }
        begin = end;
      }
    }
    nonManifold.Finish(Report,
      Plural(nonManifold.Count(), "edge is shared by more than two faces",
        "edges are shared by more than two faces"),
      true, "edge", "edges");
  }

  Index HalfEdgeStart(Index h) const { return Mesh.FaceList[h / 3][h % 3]; }

  // A vertex is manifold when the corners around it, joined across their shared edges, form a
  // single fan. Independent of orientation, so it runs before orientation is checked.
  void CheckFans()
  {
    const Index numFaces = Mesh.NumFaces();
    DisjointSets corners(3 * static_cast<std::size_t>(numFaces));
    for (const EdgeRecord& edge : Mesh.Edges)
    {
      if (edge.IsBoundary())
      {
        continue;
      }
      const Face& f = Mesh.FaceList[edge.Faces[0]];
      const Face& g = Mesh.FaceList[edge.Faces[1]];
      for (int i = 0; i < 3; ++i)
      {
        const int j = CornerOf(g, f[i]);
        if (g[j] == f[i])
        {
          corners.Unite(3 * edge.Faces[0] + i, 3 * edge.Faces[1] + j);
        }
      }
    }
    std::vector<Index> fanOf(Mesh.NumVertices(), kInvalidIndex);
    std::vector<char> reported(Mesh.NumVertices(), 0);
    IssueCollector bad(MeshDefect::NonManifoldVertex, Severity::Error);
    for (Index f = 0; f < numFaces; ++f)
    {
      if (Skip[f])
      {
        continue;
      }
      for (int i = 0; i < 3; ++i)
      {
        const Index v = Mesh.FaceList[f][i];
        const Index fan = corners.Find(3 * f + i);
        if (fanOf[v] == kInvalidIndex)
        {
          fanOf[v] = fan;
        }
        else if (fanOf[v] != fan && !reported[v] && !OnNonManifoldEdge[v])
        {
          reported[v] = 1;
          bad.Add(v);
        }
      }
    }
    // A vertex on a non-manifold edge is reported through the edge, not again here.
    bad.Finish(Report,
      Plural(bad.Count(), "vertex joins faces that form more than one fan (a bow-tie)",
        "vertices join faces that form more than one fan (bow-ties)"),
      false, "vertex", "vertices");
  }

  // Labels components and orients each by breadth-first search: a neighbour across an edge run
  // in the same direction needs the opposite orientation. A contradiction means the component is
  // not orientable.
  void OrientFaces()
  {
    const Index numFaces = Mesh.NumFaces();
    std::vector<char> sameDirection(Mesh.Edges.size(), 0);
    for (Index e : SameDirection)
    {
      sameDirection[e] = 1;
    }
    std::vector<char> flip(numFaces, 0);
    Mesh.FaceComponentIds.assign(numFaces, kInvalidIndex);
    std::vector<Index> queue;
    queue.reserve(numFaces);
    IssueCollector nonOrientable(MeshDefect::NonOrientable, Severity::Error);
    Index numComponents = 0;
    std::vector<std::size_t>
      flips; // per component: faces whose orientation disagrees with its first
    std::vector<std::size_t> sizes;
    for (Index seed = 0; seed < numFaces; ++seed)
    {
      if (Skip[seed] || Mesh.FaceComponentIds[seed] != kInvalidIndex)
      {
        continue;
      }
      const Index component = numComponents++;
      bool contradiction = false;
      std::size_t flipped = 0;
      queue.clear();
      queue.push_back(seed);
      Mesh.FaceComponentIds[seed] = component;
      for (std::size_t head = 0; head < queue.size(); ++head)
      {
        const Index f = queue[head];
        for (int i = 0; i < 3; ++i)
        {
          const Index e = Mesh.FaceEdgeList[3 * f + i];
          if (e == kInvalidIndex || Mesh.Edges[e].IsBoundary())
          {
            continue;
          }
          const EdgeRecord& edge = Mesh.Edges[e];
          const Index g = edge.Faces[0] == f ? edge.Faces[1] : edge.Faces[0];
          const char wanted = static_cast<char>(flip[f] ^ sameDirection[e]);
          if (Mesh.FaceComponentIds[g] == kInvalidIndex)
          {
            Mesh.FaceComponentIds[g] = component;
            flip[g] = wanted;
            flipped += static_cast<std::size_t>(wanted);
            queue.push_back(g);
          }
          else if (flip[g] != wanted && !contradiction)
          {
            contradiction = true;
            nonOrientable.Add(g);
          }
        }
      }
      flips.push_back(flipped);
      sizes.push_back(queue.size());
    }
    nonOrientable.Finish(Report,
      Plural(nonOrientable.Count(),
        "component cannot be oriented consistently (like a Moebius strip)",
        "components cannot be oriented consistently (like a Moebius strip)"),
      false, "face", "faces");
    if (!nonOrientable.Empty())
    {
      return;
    }

    if (!SameDirection.empty())
    {
      if (!Options.RepairOrientation)
      {
        IssueCollector bad(MeshDefect::InconsistentOrientation, Severity::Error);
        for (Index e : SameDirection)
        {
          const Index f = Mesh.Edges[e].Faces[0];
          const int slot = SlotOf(f, e);
          bad.AddPair(Mesh.FaceList[f][slot], Mesh.FaceList[f][(slot + 1) % 3]);
        }
        bad.Finish(Report,
          Plural(bad.Count(), "edge is run in the same direction by both of its faces",
            "edges are run in the same direction by both of their faces") +
            " (the mesh is orientable: repair the orientation to use it)",
          true, "edge", "edges");
        return;
      }
      // Keep the orientation of the majority of each component's faces.
      std::size_t repaired = 0;
      for (Index f = 0; f < numFaces; ++f)
      {
        if (Skip[f])
        {
          continue;
        }
        const Index c = Mesh.FaceComponentIds[f];
        const bool flipMarked = 2 * flips[c] < sizes[c];
        if (static_cast<bool>(flip[f]) == flipMarked)
        {
          FlipFace(f);
          ++repaired;
        }
      }
      Report.Repairs.push_back("orientation repaired: " + Plural(repaired, "face", "faces") +
                               " flipped to agree with their neighbours");
    }
    NumComponents = numComponents;
    if (Options.OrientClosedOutward)
    {
      OrientClosedComponentsOutward();
    }
    FixEdgeDirections();
  }

  int SlotOf(Index f, Index e) const
  {
    for (int i = 0; i < 3; ++i)
    {
      if (Mesh.FaceEdgeList[3 * f + i] == e)
      {
        return i;
      }
    }
    throw std::logic_error("TriangleMeshBuilder: edge not in face");
  }

  // (a, b, c) -> (a, c, b): edge slots 0 (a-b) and 2 (c-a) trade places.
  void FlipFace(Index f)
  {
    std::swap(Mesh.FaceList[f][1], Mesh.FaceList[f][2]);
    std::swap(Mesh.FaceEdgeList[3 * f], Mesh.FaceEdgeList[3 * f + 2]);
  }

  void OrientClosedComponentsOutward()
  {
    std::vector<char> open(NumComponents, 0);
    for (const EdgeRecord& edge : Mesh.Edges)
    {
      if (edge.IsBoundary())
      {
        open[Mesh.FaceComponentIds[edge.Faces[0]]] = 1;
      }
    }
    // Signed volume about a point near each component, for accuracy far from the origin.
    std::vector<Eigen::Vector3d> origin(NumComponents, Eigen::Vector3d::Zero());
    std::vector<double> volume(NumComponents, 0.0);
    std::vector<char> hasOrigin(NumComponents, 0);
    const Points& p = Mesh.Coordinates;
    for (Index f = 0; f < Mesh.NumFaces(); ++f)
    {
      const Index c = Mesh.FaceComponentIds[f];
      if (c == kInvalidIndex || open[c])
      {
        continue;
      }
      const Face& t = Mesh.FaceList[f];
      if (!hasOrigin[c])
      {
        hasOrigin[c] = 1;
        origin[c] = p.col(t[0]);
      }
      const Eigen::Vector3d a = p.col(t[0]) - origin[c];
      const Eigen::Vector3d b = p.col(t[1]) - origin[c];
      const Eigen::Vector3d d = p.col(t[2]) - origin[c];
      volume[c] += a.dot(b.cross(d));
    }
    std::size_t reversed = 0;
    for (Index f = 0; f < Mesh.NumFaces(); ++f)
    {
      const Index c = Mesh.FaceComponentIds[f];
      if (c != kInvalidIndex && !open[c] && volume[c] < 0)
      {
        FlipFace(f);
      }
    }
    for (Index c = 0; c < NumComponents; ++c)
    {
      reversed += (!open[c] && volume[c] < 0) ? 1 : 0;
    }
    if (reversed > 0)
    {
      Report.Repairs.push_back(
        Plural(reversed, "closed component", "closed components") + " reversed to face outward");
    }
  }

  void FixEdgeDirections()
  {
    for (Index e = 0; e < Mesh.NumEdges(); ++e)
    {
      EdgeRecord& edge = Mesh.Edges[e];
      const Index f = edge.Faces[0];
      const int slot = SlotOf(f, e);
      edge.Vertices = { Mesh.FaceList[f][slot], Mesh.FaceList[f][(slot + 1) % 3] };
    }
  }

  void CheckUnreferenced()
  {
    std::vector<char> used(Mesh.NumVertices(), 0);
    for (Index f = 0; f < Mesh.NumFaces(); ++f)
    {
      for (Index v : Mesh.FaceList[f])
      {
        used[v] = 1;
      }
    }
    IssueCollector unused(MeshDefect::UnreferencedVertex, Severity::Warning);
    for (Index v = 0; v < Mesh.NumVertices(); ++v)
    {
      if (!used[v])
      {
        unused.Add(v);
      }
    }
    unused.Finish(Report,
      Plural(unused.Count(), "point is not used by any face", "points are not used by any face"),
      false, "vertex", "vertices");
  }

  Index OtherFace(Index e, Index f) const
  {
    const EdgeRecord& edge = Mesh.Edges[e];
    return edge.Faces[0] == f ? edge.Faces[1] : edge.Faces[0];
  }

  // Orders each vertex's faces into its fan (see TriangleMesh::VertexFaces).
  void BuildVertexAdjacency()
  {
    const Index numVertices = Mesh.NumVertices();
    const Index numFaces = Mesh.NumFaces();
    std::vector<std::pair<Index, Index>> incidence;
    incidence.reserve(3 * static_cast<std::size_t>(numFaces));
    for (Index f = 0; f < numFaces; ++f)
    {
      for (Index v : Mesh.FaceList[f])
      {
        incidence.emplace_back(v, f);
      }
    }
    const CompressedRows unordered = MakeRows(numVertices, incidence);

    Mesh.BoundaryVertex.assign(numVertices, 0);
    for (const EdgeRecord& edge : Mesh.Edges)
    {
      if (edge.IsBoundary())
      {
        Mesh.BoundaryVertex[edge.Vertices[0]] = 1;
        Mesh.BoundaryVertex[edge.Vertices[1]] = 1;
      }
    }

    CompressedRows& faces = Mesh.VertexFaceRows;
    CompressedRows& neighbors = Mesh.VertexNeighborRows;
    faces.Offsets = unordered.Offsets;
    faces.Values.resize(unordered.Values.size());
    neighbors.Offsets.assign(numVertices + 1, 0);
    for (Index v = 0; v < numVertices; ++v)
    {
      const Index n = static_cast<Index>(unordered.Row(v).size());
      neighbors.Offsets[v + 1] =
        neighbors.Offsets[v] + n + (n > 0 && Mesh.BoundaryVertex[v] ? 1 : 0);
    }
    neighbors.Values.resize(neighbors.Offsets.back());

    for (Index v = 0; v < numVertices; ++v)
    {
      const Span<Index> around = unordered.Row(v);
      if (around.empty())
      {
        continue;
      }
      Index start = around[0];
      if (Mesh.BoundaryVertex[v])
      {
        for (Index f : around)
        {
          // The first face has no face before it: its edge leaving v is on the boundary.
          if (OtherFace(Mesh.FaceEdgeList[3 * f + CornerOf(Mesh.FaceList[f], v)], f) ==
              kInvalidIndex)
          {
            start = f;
            break;
          }
        }
      }
      Index* outFaces = faces.Values.data() + faces.Offsets[v];
      Index* outNeighbors = neighbors.Values.data() + neighbors.Offsets[v];
      std::size_t count = 0;
      Index f = start;
      {
        const Face& t = Mesh.FaceList[f];
        outNeighbors[0] = t[(CornerOf(t, v) + 1) % 3];
      }
      while (true)
      {
        const Face& t = Mesh.FaceList[f];
        const int i = CornerOf(t, v);
        outFaces[count] = f;
        if (count + 1 < around.size() || Mesh.BoundaryVertex[v])
        {
          outNeighbors[count + 1] = t[(i + 2) % 3];
        }
        ++count;
        const Index next = OtherFace(Mesh.FaceEdgeList[3 * f + (i + 2) % 3], f);
        if (next == kInvalidIndex || next == start || count == around.size())
        {
          break;
        }
        f = next;
      }
      if (count != around.size())
      {
        throw std::logic_error("TriangleMeshBuilder: fan walk did not visit every face");
      }
    }
  }

  void BuildBoundaryLoops()
  {
    std::vector<Index> next(Mesh.NumVertices(), kInvalidIndex);
    for (const EdgeRecord& edge : Mesh.Edges)
    {
      if (edge.IsBoundary())
      {
        next[edge.Vertices[0]] = edge.Vertices[1];
      }
    }
    Mesh.Loops.clear();
    for (const EdgeRecord& edge : Mesh.Edges)
    {
      if (!edge.IsBoundary() || next[edge.Vertices[0]] == kInvalidIndex)
      {
        continue;
      }
      std::vector<Index> loop;
      Index v = edge.Vertices[0];
      while (next[v] != kInvalidIndex)
      {
        loop.push_back(v);
        const Index w = next[v];
        next[v] = kInvalidIndex;
        v = w;
      }
      Mesh.Loops.push_back(std::move(loop));
    }
  }

  // The face across each face edge, stored: the patch walks of stage 1 ask for it per face.
  void BuildFaceNeighbors()
  {
    Mesh.FaceNeighborList.resize(Mesh.FaceEdgeList.size());
    for (std::size_t k = 0; k < Mesh.FaceEdgeList.size(); ++k)
    {
      const Index e = Mesh.FaceEdgeList[k];
      const Index f = static_cast<Index>(k / 3);
      Mesh.FaceNeighborList[k] = e == kInvalidIndex            ? kInvalidIndex
                                 : Mesh.Edges[e].Faces[0] == f ? Mesh.Edges[e].Faces[1]
                                                               : Mesh.Edges[e].Faces[0];
    }
  }

  void BuildComponentInfo()
  {
    Mesh.Components.assign(NumComponents, ComponentInfo{});
    for (Index f = 0; f < Mesh.NumFaces(); ++f)
    {
      ++Mesh.Components[Mesh.FaceComponentIds[f]].NumFaces;
    }
    for (const EdgeRecord& edge : Mesh.Edges)
    {
      ++Mesh.Components[Mesh.FaceComponentIds[edge.Faces[0]]].NumEdges;
    }
    Mesh.VertexComponentIds.assign(Mesh.NumVertices(), kInvalidIndex);
    for (Index v = 0; v < Mesh.NumVertices(); ++v)
    {
      const Span<Index> around = Mesh.VertexFaces(v);
      if (!around.empty())
      {
        const Index c = Mesh.FaceComponentIds[around[0]];
        Mesh.VertexComponentIds[v] = c;
        ++Mesh.Components[c].NumVertices;
      }
    }
    for (const auto& loop : Mesh.Loops)
    {
      ++Mesh.Components[Mesh.VertexComponentIds[loop.front()]].NumBoundaryLoops;
    }
    for (ComponentInfo& c : Mesh.Components)
    {
      c.EulerCharacteristic = c.NumVertices - c.NumEdges + c.NumFaces;
    }
  }

  TriangleMesh& Mesh;
  const MeshOptions& Options;
  ValidationReport& Report;
  std::vector<char> Skip;              // faces left out of the topology checks
  std::vector<Index> SameDirection;    // interior edges whose faces disagree on orientation
  std::vector<char> OnNonManifoldEdge; // vertices of edges with more than two faces
  Index NumComponents = 0;
};

TriangleMesh::TriangleMesh(
  Points points, std::vector<Face> faces, const MeshOptions& options, ValidationReport* report)
  : Coordinates(std::move(points))
  , FaceList(std::move(faces))
{
  ValidationReport local;
  ValidationReport& out = report ? *report : local;
  out = ValidationReport{};
  if (!TriangleMeshBuilder(*this, options, out).Run())
  {
    std::size_t errors = 0;
    for (const MeshIssue& issue : out.Issues)
    {
      errors += issue.Level == Severity::Error ? 1 : 0;
    }
    throw MeshDefectError(*out.FirstError(), errors - 1);
  }
}

ValidationReport ValidateMesh(
  const Points& points, const std::vector<Face>& faces, const MeshOptions& options)
{
  ValidationReport report;
  try
  {
    TriangleMesh mesh(points, faces, options, &report);
  }
  catch (const MeshDefectError&)
  {
    // The report has it all.
  }
  return report;
}

Index TriangleMesh::FindEdge(Index a, Index b) const
{
  for (Index f : VertexFaces(a))
  {
    for (int i = 0; i < 3; ++i)
    {
      const Index e = FaceEdgeList[3 * f + i];
      const EdgeRecord& edge = Edges[e];
      if ((edge.Vertices[0] == a && edge.Vertices[1] == b) ||
          (edge.Vertices[0] == b && edge.Vertices[1] == a))
      {
        return e;
      }
    }
  }
  return kInvalidIndex;
}

int TriangleMesh::EulerCharacteristic() const
{
  int chi = 0;
  for (const ComponentInfo& c : Components)
  {
    chi += c.EulerCharacteristic;
  }
  return chi;
}

Eigen::Vector3d TriangleMesh::FaceNormal(Index f) const
{
  const Face& t = FaceList[f];
  const Eigen::Vector3d n = (Coordinates.col(t[1]) - Coordinates.col(t[0]))
                              .cross(Coordinates.col(t[2]) - Coordinates.col(t[0]));
  return n.normalized();
}

double TriangleMesh::FaceArea(Index f) const
{
  const Face& t = FaceList[f];
  return 0.5 * (Coordinates.col(t[1]) - Coordinates.col(t[0]))
                 .cross(Coordinates.col(t[2]) - Coordinates.col(t[0]))
                 .norm();
}

double TriangleMesh::TotalArea() const
{
  double area = 0.0;
  for (Index f = 0; f < NumFaces(); ++f)
  {
    area += FaceArea(f);
  }
  return area;
}

Eigen::AlignedBox3d TriangleMesh::BoundingBox() const
{
  Eigen::AlignedBox3d box;
  for (Index v = 0; v < NumVertices(); ++v)
  {
    if (IsReferenced(v))
    {
      box.extend(Coordinates.col(v));
    }
  }
  return box;
}

double TriangleMesh::MeanEdgeLength() const
{
  double sum = 0.0;
  for (const EdgeRecord& edge : Edges)
  {
    sum += (Coordinates.col(edge.Vertices[0]) - Coordinates.col(edge.Vertices[1])).norm();
  }
  return Edges.empty() ? 0.0 : sum / static_cast<double>(Edges.size());
}

void CollectRings(const TriangleMesh& mesh, Index v, int rings, std::vector<Index>& out,
  std::vector<std::uint8_t>& scratch)
{
  out.clear();
  out.push_back(v);
  scratch[v] = 1;
  std::size_t begin = 0;
  for (int ring = 0; ring < rings; ++ring)
  {
    const std::size_t end = out.size();
    for (std::size_t i = begin; i < end; ++i)
    {
      for (Index w : mesh.VertexNeighbors(out[i]))
      {
        if (!scratch[w])
        {
          scratch[w] = 1;
          out.push_back(w);
        }
      }
    }
    begin = end;
  }
  for (Index w : out)
  {
    scratch[w] = 0;
  }
}

SurfaceFigures MeasureSurface(const TriangleMesh& mesh, const CompressedRows* polygons)
{
  SurfaceFigures figures;
  for (const auto& loop : mesh.BoundaryLoops())
  {
    figures.NumBoundaryEdges += static_cast<Index>(loop.size());
  }
  for (Index c = 0; c < mesh.NumComponents(); ++c)
  {
    figures.Genus.push_back(mesh.Component(c).Genus());
    figures.BoundaryLoops.push_back(mesh.Component(c).NumBoundaryLoops);
    figures.ComponentEulerCharacteristic.push_back(mesh.Component(c).EulerCharacteristic);
  }
  figures.NumEdges = mesh.NumEdges();
  figures.MeanEdgeLength = mesh.MeanEdgeLength();
  if (polygons)
  {
    const auto edges = UniqueEdges(*polygons);
    figures.NumEdges = static_cast<Index>(edges.size());
    figures.MeanEdgeLength = pqmesh::MeanEdgeLength(mesh.GetPoints(), edges);
  }
  figures.NumComponents = mesh.NumComponents();
  figures.NumBoundaryLoops = static_cast<Index>(mesh.BoundaryLoops().size());
  figures.EulerCharacteristic = mesh.EulerCharacteristic();
  return figures;
}

} // namespace pqmesh
