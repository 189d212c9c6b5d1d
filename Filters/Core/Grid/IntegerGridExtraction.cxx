#include "Grid/IntegerGridExtraction.h"

#include "Support/Error.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace pqmesh
{

namespace
{

constexpr int kSlotX[4] = { 0, 1, 1, 0 };
constexpr int kSlotY[4] = { 0, 0, 1, 1 };

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

// The area of triangle (a, b, c) inside the open cell [i, i + 1] × [j, j + 1] (Sutherland–Hodgman).
double OverlapArea(const Eigen::Vector2d corners[3], int i, int j)
{
  std::vector<Eigen::Vector2d> polygon(corners, corners + 3), next;
  const double bounds[4] = { static_cast<double>(i), static_cast<double>(i + 1),
    static_cast<double>(j), static_cast<double>(j + 1) };
  for (int side = 0; side < 4 && !polygon.empty(); ++side)
  {
    const int axis = side / 2;
    const double sign = side % 2 == 0 ? 1 : -1; // keep sign * (x - bound) >= 0
    auto inside = [&](const Eigen::Vector2d& p) { return sign * (p(axis) - bounds[side]) >= 0; };
    next.clear();
    for (std::size_t k = 0; k < polygon.size(); ++k)
    {
      const Eigen::Vector2d& a = polygon[k];
      const Eigen::Vector2d& b = polygon[(k + 1) % polygon.size()];
      if (inside(a))
      {
        next.push_back(a);
      }
      if (inside(a) != inside(b))
      {
        const double t = (bounds[side] - a(axis)) / (b(axis) - a(axis));
        next.push_back(a + t * (b - a));
      }
    }
    polygon.swap(next);
  }
  double area = 0;
  for (std::size_t k = 0; k + 2 < polygon.size(); ++k)
  {
    area += 0.5 * Cross(polygon[k + 1] - polygon[0], polygon[k + 2] - polygon[0]);
  }
  return area;
}

// The length of segment p → q inside the open cell [i, i + 1] × [j, j + 1] (Liang–Barsky).
double OverlapLength(const Eigen::Vector2d& p, const Eigen::Vector2d& q, int i, int j)
{
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = q - p;
  const double lower[2] = { static_cast<double>(i), static_cast<double>(j) };
  for (int axis = 0; axis < 2; ++axis)
  {
    if (d(axis) == 0)
    {
      if (!(p(axis) > lower[axis] && p(axis) < lower[axis] + 1))
      {
        return 0;
      }
      continue;
    }
    double a = (lower[axis] - p(axis)) / d(axis), b = (lower[axis] + 1 - p(axis)) / d(axis);
    if (a > b)
    {
      std::swap(a, b);
    }
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t1 > t0 ? (t1 - t0) * d.norm() : 0;
}

// Union-find over the pieces, each link carrying the rotation of the cell's corner slots:
// slot s of a piece is slot (s + Offset) of its parent.
struct RotatingSets
{
  std::vector<Index> Parent;
  std::vector<int> Offset;

  Index Add()
  {
    Parent.push_back(static_cast<Index>(Parent.size()));
    Offset.push_back(0);
    return Parent.back();
  }

  std::pair<Index, int> Find(Index p)
  {
    int offset = 0;
    Index root = p;
    while (Parent[root] != root)
    {
      offset += Offset[root];
      root = Parent[root];
    }
    // Path compression, keeping each node's offset to the root.
    int remaining = offset;
    while (Parent[p] != root && Parent[p] != p)
    {
      const Index next = Parent[p];
      const int step = Offset[p];
      Parent[p] = root;
      Offset[p] = ((remaining % 4) + 4) % 4;
      remaining -= step;
      p = next;
    }
    return { root, ((offset % 4) + 4) % 4 };
  }

  /// Slot s of p is slot s + offset of q; returns false when they are joined already with
  /// another rotation.
  bool Unite(Index p, Index q, int offset)
  {
    const auto [rp, op] = Find(p);
    const auto [rq, oq] = Find(q);
    const int link = (((offset + oq - op) % 4) + 4) % 4;
    if (rp == rq)
    {
      return link == 0;
    }
    // Lower index becomes the root, for a fixed output order.
    if (rp < rq)
    {
      Parent[rq] = rp;
      Offset[rq] = (4 - link) % 4;
    }
    else
    {
      Parent[rp] = rq;
      Offset[rp] = link;
    }
    return true;
  }
};

class Extractor
{
public:
  Extractor(const TriangleMesh& mesh, const CutGraph& cut, const SeamlessParameterization& map,
    const IntegerGridExtractionOptions& options)
    : Mesh(mesh)
    , Cut(cut)
    , Map(map)
    , Tolerance(options.Tolerance)
    , Snap(options.BoundarySnap)
    , FacePieces(mesh.NumFaces())
    , VertexPoints(mesh.NumVertices(), kInvalidIndex)
    , EdgePoints(mesh.NumEdges())
    , FacePoints(mesh.NumFaces())
  {
  }

  IntegerGridMesh Run()
  {
    for (Index f = 0; f < Mesh.NumFaces(); ++f)
    {
      AddFacePieces(f);
    }
    for (Index e = 0; e < Mesh.NumEdges(); ++e)
    {
      if (!Mesh.GetEdge(e).IsBoundary())
      {
        LinkAcross(e);
      }
    }
    CollectCorners();
    return std::move(Result);
  }

private:
  struct Piece
  {
    int I, J;
    Index Id;
  };

  void Corners(Index f, Eigen::Vector2d uv[3]) const
  {
    for (int k = 0; k < 3; ++k)
    {
      uv[k] = Map.Coordinates.col(Cut.CornerVertices[3 * static_cast<std::size_t>(f) + k]);
    }
  }

  // Flipped and collapsed faces have no cells: theirs are counted as incomplete.
  bool Usable(Index f) const { return Map.Determinants[f] > kCollapsedDeterminant; }

  Index FindPiece(Index f, int i, int j) const
  {
    for (const Piece& p : FacePieces[f])
    {
      if (p.I == i && p.J == j)
      {
        return p.Id;
      }
    }
    return kInvalidIndex;
  }

  Index PieceOf(Index f, int i, int j)
  {
    const Index found = FindPiece(f, i, j);
    if (found != kInvalidIndex)
    {
      return found;
    }
    const Index id = Sets.Add();
    FacePieces[f].push_back({ i, j, id });
    PieceFaces.push_back(f);
    Broken.push_back(0);
    return id;
  }

  void AddFacePieces(Index f)
  {
    if (!Usable(f))
    {
      return;
    }
    Eigen::Vector2d uv[3];
    Corners(f, uv);
    const Eigen::Vector2d lo = uv[0].cwiseMin(uv[1]).cwiseMin(uv[2]);
    const Eigen::Vector2d hi = uv[0].cwiseMax(uv[1]).cwiseMax(uv[2]);
    for (int i = static_cast<int>(std::floor(lo.x())); i < std::ceil(hi.x()); ++i)
    {
      for (int j = static_cast<int>(std::floor(lo.y())); j < std::ceil(hi.y()); ++j)
      {
        if (OverlapArea(uv, i, j) > 1e-12)
        {
          PieceOf(f, i, j);
        }
      }
    }
  }

  // The map from f's chart to g's across edge e, and the slot rotation.
  Eigen::Vector2d Transition(Index e, Index f, const Eigen::Vector2d& x, int& offset) const
  {
    const Index arc = Cut.EdgeArcs[e];
    if (arc == kInvalidIndex)
    {
      offset = 0;
      return x;
    }
    const int r = Cut.Arcs[arc].Matching;
    const Eigen::Vector2d& t = Map.Translations[arc];
    if (f == Cut.SeamLeftFaces[e])
    {
      offset = r;
      return RotateQuarters(x, r) + t;
    }
    offset = (4 - r) % 4;
    return RotateQuarters(x - t, -r);
  }

  void LinkAcross(Index e)
  {
    const EdgeRecord& edge = Mesh.GetEdge(e);
    Index f = edge.Faces[0], g = edge.Faces[1];
    if (!Usable(f) && !Usable(g))
    {
      return;
    }
    // Next to a flipped or collapsed face the cells the edge passes through are broken: they are
    // missing that face's part (counted as incomplete, not output misshapen).
    const bool broken = !Usable(f) || !Usable(g);
    if (!Usable(f))
    {
      std::swap(f, g);
    }
    const Face& face = Mesh.GetFace(f);
    const Eigen::Vector2d p =
      Map.Coordinates.col(Cut.CornerVertices[3 * f + CornerOf(face, edge.Vertices[0])]);
    const Eigen::Vector2d q =
      Map.Coordinates.col(Cut.CornerVertices[3 * f + CornerOf(face, edge.Vertices[1])]);
    const Eigen::Vector2d lo = p.cwiseMin(q), hi = p.cwiseMax(q);
    for (int i = static_cast<int>(std::floor(lo.x())); i <= static_cast<int>(std::floor(hi.x()));
         ++i)
    {
      for (int j = static_cast<int>(std::floor(lo.y())); j <= static_cast<int>(std::floor(hi.y()));
           ++j)
      {
        if (!(OverlapLength(p, q, i, j) > Tolerance))
        {
          continue;
        }
        if (broken)
        {
          Broken[PieceOf(f, i, j)] = 1;
          continue;
        }
        // The cell on the other side: the one holding the image of this cell's centre (the
        // transitions are quarter turns and integer translations, so it is exact).
        int offset = 0;
        const Eigen::Vector2d centre = Transition(e, f, Eigen::Vector2d(i + 0.5, j + 0.5), offset);
        const Index a = PieceOf(f, i, j);
        const Index b = PieceOf(
          g, static_cast<int>(std::floor(centre.x())), static_cast<int>(std::floor(centre.y())));
        if (!Sets.Unite(a, b, offset))
        {
          ++Result.NumInconsistentLinks;
        }
      }
    }
  }

  // The grid point at integer point (x, y) of face f's chart, if the face's closed triangle
  // holds it.
  Index GridPoint(Index f, int x, int y)
  {
    Eigen::Vector2d uv[3];
    Corners(f, uv);
    const Eigen::Vector2d point(x, y);
    const double area = Cross(uv[1] - uv[0], uv[2] - uv[0]);
    double lambda[3];
    for (int k = 0; k < 3; ++k)
    {
      lambda[k] = Cross(uv[(k + 1) % 3] - point, uv[(k + 2) % 3] - point) / area;
    }
    if (std::min({ lambda[0], lambda[1], lambda[2] }) < -Tolerance)
    {
      return kInvalidIndex;
    }
    const Face& face = Mesh.GetFace(f);
    for (int k = 0; k < 3; ++k)
    {
      // At a corner by its distance in the map, which every face around it sees alike.
      if ((uv[k] - point).cwiseAbs().maxCoeff() < Tolerance)
      {
        Index& id = VertexPoints[face[k]];
        if (id == kInvalidIndex)
        {
          id = NewPoint(Mesh.Point(face[k]), GridPointLocation::Vertex, face[k]);
        }
        return id;
      }
    }
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double sum = 0;
    for (int k = 0; k < 3; ++k)
    {
      lambda[k] = std::max(0.0, lambda[k]);
      sum += lambda[k];
    }
    for (int k = 0; k < 3; ++k)
    {
      position += lambda[k] / sum * Mesh.Point(face[k]);
    }
    for (int k = 0; k < 3; ++k)
    {
      if (lambda[k] < Tolerance)
      {
        // On the edge opposite corner k, from corner k + 1 to k + 2: by its position along it.
        const Index e = Mesh.FaceEdges(f)[(k + 1) % 3];
        const double along = lambda[(k + 2) % 3] / (lambda[(k + 1) % 3] + lambda[(k + 2) % 3]);
        const double t = Mesh.GetEdge(e).Vertices[0] == face[(k + 1) % 3] ? along : 1 - along;
        return EdgePoint(e, t, position, false);
      }
    }
    for (const auto& [key, id] : FacePoints[f])
    {
      if (key == std::make_pair(x, y))
      {
        return id;
      }
    }
    const Index id = NewPoint(position, GridPointLocation::Face, f);
    FacePoints[f].emplace_back(std::make_pair(x, y), id);
    return id;
  }

  Index NewPoint(const Eigen::Vector3d& position, GridPointLocation location, Index element,
    bool onBoundary = false)
  {
    Positions.push_back(position);
    Result.Locations.push_back(location);
    Result.Elements.push_back(element);
    Result.OnBoundary.push_back(onBoundary);
    return static_cast<Index>(Positions.size() - 1);
  }

  // The point at parameter t along edge e (from Vertices[0]), shared by the edge's crossings.
  Index EdgePoint(Index e, double t, const Eigen::Vector3d& position, bool onBoundary)
  {
    for (const auto& [existing, id] : EdgePoints[e])
    {
      if (std::abs(existing - t) < 1e3 * Tolerance)
      {
        return id;
      }
    }
    const Index id = NewPoint(position, GridPointLocation::Edge, e, onBoundary);
    EdgePoints[e].emplace_back(t, id);
    return id;
  }

  // A point's position along the perimeter of cell (i, j), counter-clockwise from its corner
  // (i, j): side k runs from corner slot k to slot k + 1.
  double PerimeterPosition(const Eigen::Vector2d& x, int i, int j) const
  {
    const double a = x.x() - i, b = x.y() - j;
    const double tolerance = 1e3 * Tolerance;
    if (std::abs(b) < tolerance)
    {
      return std::clamp(a, 0.0, 1.0);
    }
    if (std::abs(a - 1) < tolerance)
    {
      return 1 + std::clamp(b, 0.0, 1.0);
    }
    if (std::abs(b - 1) < tolerance)
    {
      return 2 + std::clamp(1 - a, 0.0, 1.0);
    }
    return 3 + std::clamp(1 - b, 0.0, 1.0);
  }

  // Where the boundary edge e crosses the iso-lines: a point of the cells on both sides.
  void AddBoundaryCrossings(Index e, const std::vector<std::array<Index, 4>>& corners,
    std::vector<std::vector<std::pair<double, Index>>>& perimeter)
  {
    const EdgeRecord& edge = Mesh.GetEdge(e);
    const Index f = edge.Faces[0];
    if (!Usable(f))
    {
      return;
    }
    const Face& face = Mesh.GetFace(f);
    const Eigen::Vector2d p =
      Map.Coordinates.col(Cut.CornerVertices[3 * f + CornerOf(face, edge.Vertices[0])]);
    const Eigen::Vector2d q =
      Map.Coordinates.col(Cut.CornerVertices[3 * f + CornerOf(face, edge.Vertices[1])]);
    for (int axis = 0; axis < 2; ++axis)
    {
      const double lo = std::min(p(axis), q(axis)), hi = std::max(p(axis), q(axis));
      for (int line = static_cast<int>(std::ceil(lo)); line <= static_cast<int>(std::floor(hi));
           ++line)
      {
        if (hi - lo < Tolerance)
        {
          break; // the edge runs along the iso-line: its grid points are corners
        }
        const double t = (line - p(axis)) / (q(axis) - p(axis));
        const Eigen::Vector2d x = p + t * (q - p);
        const double other = x(1 - axis);
        if (std::abs(other - std::round(other)) < 1e3 * Tolerance)
        {
          continue; // a grid point: a corner of its cells
        }
        Index id;
        if (t < 1e3 * Tolerance || t > 1 - 1e3 * Tolerance)
        {
          const Index v = edge.Vertices[t < 0.5 ? 0 : 1];
          Index& point = VertexPoints[v];
          if (point == kInvalidIndex)
          {
            point = NewPoint(Mesh.Point(v), GridPointLocation::Vertex, v, true);
          }
          id = point;
        }
        else
        {
          id = EdgePoint(
            e, t, (1 - t) * Mesh.Point(edge.Vertices[0]) + t * Mesh.Point(edge.Vertices[1]), true);
        }
        const int across = static_cast<int>(std::floor(other));
        for (int side = -1; side <= 0; ++side)
        {
          const int i = axis == 0 ? line + side : across;
          const int j = axis == 0 ? across : line + side;
          const Index piece = FindPiece(f, i, j);
          if (piece == kInvalidIndex)
          {
            continue;
          }
          const auto [root, offset] = Sets.Find(piece);
          const double position = PerimeterPosition(x, i, j);
          const double nearest = std::round(position);
          if (std::abs(position - nearest) < Snap &&
              corners[root][(static_cast<int>(nearest) + offset) % 4] != kInvalidIndex)
          {
            continue; // snapped to the corner
          }
          perimeter[root].emplace_back(std::fmod(position + offset, 4.0), id);
        }
      }
    }
  }

  void CollectCorners()
  {
    const Index numPieces = static_cast<Index>(PieceFaces.size());
    // Per root: its points with their positions along its perimeter (corner slot s at s).
    std::vector<std::vector<std::pair<double, Index>>> perimeter(numPieces);
    std::vector<char> broken(numPieces, 0);
    for (Index p = 0; p < numPieces; ++p)
    {
      broken[Sets.Find(p).first] |= Broken[p];
    }
    std::vector<std::array<Index, 4>> corners(
      numPieces, { kInvalidIndex, kInvalidIndex, kInvalidIndex, kInvalidIndex });
    for (Index f = 0; f < Mesh.NumFaces(); ++f)
    {
      for (const Piece& piece : FacePieces[f])
      {
        const auto [root, offset] = Sets.Find(piece.Id);
        for (int s = 0; s < 4; ++s)
        {
          const Index id = GridPoint(f, piece.I + kSlotX[s], piece.J + kSlotY[s]);
          if (id == kInvalidIndex)
          {
            continue;
          }
          Index& slot = corners[root][(s + offset) % 4];
          if (slot != kInvalidIndex && slot != id)
          {
            broken[root] = 1;
          }
          slot = id;
        }
      }
    }
    for (Index p = 0; p < numPieces; ++p)
    {
      for (int s = 0; s < 4; ++s)
      {
        if (corners[p][s] != kInvalidIndex)
        {
          perimeter[p].emplace_back(static_cast<double>(s), corners[p][s]);
        }
      }
    }
    for (Index e = 0; e < Mesh.NumEdges(); ++e)
    {
      if (Mesh.GetEdge(e).IsBoundary())
      {
        AddBoundaryCrossings(e, corners, perimeter);
      }
    }
    std::vector<std::vector<Index>> cells;
    std::vector<double> wholeEdges;
    for (Index p = 0; p < numPieces; ++p)
    {
      if (Sets.Find(p).first != p)
      {
        continue;
      }
      std::vector<std::pair<double, Index>>& points = perimeter[p];
      std::sort(points.begin(), points.end());
      std::vector<Index> polygon;
      for (const auto& point : points)
      {
        if (std::find(polygon.begin(), polygon.end(), point.second) == polygon.end())
        {
          polygon.push_back(point.second);
        }
      }
      if (broken[p])
      {
        ++Result.NumIncompleteCells;
        continue;
      }
      if (polygon.size() < 3)
      {
        ++Result.NumDroppedCells;
        continue;
      }
      for (std::size_t k = 0; IsWhole(polygon) && k < 4; ++k)
      {
        wholeEdges.push_back((Positions[polygon[k]] - Positions[polygon[(k + 1) % 4]]).norm());
      }
      cells.push_back(std::move(polygon));
    }
    MergeCloseCrossings(cells, wholeEdges);
    Emit(cells);
  }

  // A whole cell: four corners, all grid points (no boundary crossing).
  bool IsWhole(const std::vector<Index>& polygon) const
  {
    return polygon.size() == 4 && std::none_of(polygon.begin(), polygon.end(),
                                    [this](Index a) { return Result.OnBoundary[a] != 0; });
  }

  // Consecutive boundary crossings of a cell closer than Snap times the median edge of the whole
  // cells become one point (the boundary's chord between them would be a sliver's edge).
  void MergeCloseCrossings(std::vector<std::vector<Index>>& cells, std::vector<double>& wholeEdges)
  {
    if (wholeEdges.empty() || !(Snap > 0))
    {
      return;
    }
    std::nth_element(
      wholeEdges.begin(), wholeEdges.begin() + wholeEdges.size() / 2, wholeEdges.end());
    const double limit = Snap * wholeEdges[wholeEdges.size() / 2];
    std::vector<Index> parent(Positions.size());
    for (std::size_t k = 0; k < parent.size(); ++k)
    {
      parent[k] = static_cast<Index>(k);
    }
    auto find = [&parent](Index a)
    {
      while (parent[a] != a)
      {
        a = parent[a] = parent[parent[a]];
      }
      return a;
    };
    for (const std::vector<Index>& polygon : cells)
    {
      for (std::size_t k = 0; k < polygon.size(); ++k)
      {
        const Index a = polygon[k], b = polygon[(k + 1) % polygon.size()];
        if (Result.OnBoundary[a] && Result.OnBoundary[b] &&
            (Positions[a] - Positions[b]).norm() < limit)
        {
          const Index ra = find(a), rb = find(b);
          parent[std::max(ra, rb)] = std::min(ra, rb);
        }
      }
    }
    std::vector<std::vector<Index>> merged;
    for (std::vector<Index>& polygon : cells)
    {
      std::vector<Index> out;
      for (Index a : polygon)
      {
        const Index r = find(a);
        if (out.empty() || out.back() != r)
        {
          out.push_back(r);
        }
      }
      while (out.size() > 1 && out.front() == out.back())
      {
        out.pop_back();
      }
      if (out.size() < 3)
      {
        ++Result.NumDroppedCells;
        continue;
      }
      merged.push_back(std::move(out));
    }
    cells.swap(merged);
  }

  // The polygons on the points they use, renumbered in order of first use.
  void Emit(const std::vector<std::vector<Index>>& cells)
  {
    std::vector<Index> renumber(Positions.size(), kInvalidIndex);
    std::vector<Index> used;
    CompressedRows& polygons = Result.Mesh.Polygons;
    for (const std::vector<Index>& polygon : cells)
    {
      for (Index a : polygon)
      {
        if (renumber[a] == kInvalidIndex)
        {
          renumber[a] = static_cast<Index>(used.size());
          used.push_back(a);
        }
        polygons.Values.push_back(renumber[a]);
      }
      polygons.Offsets.push_back(static_cast<Index>(polygons.Values.size()));
      (IsWhole(polygon) ? Result.NumQuads : Result.NumTrimmed) += 1;
    }
    Result.Mesh.Coordinates.resize(3, static_cast<Index>(used.size()));
    std::vector<GridPointLocation> locations;
    std::vector<Index> elements;
    std::vector<char> onBoundary;
    for (std::size_t k = 0; k < used.size(); ++k)
    {
      Result.Mesh.Coordinates.col(static_cast<Index>(k)) = Positions[used[k]];
      locations.push_back(Result.Locations[used[k]]);
      elements.push_back(Result.Elements[used[k]]);
      onBoundary.push_back(Result.OnBoundary[used[k]]);
    }
    Result.Locations.swap(locations);
    Result.Elements.swap(elements);
    Result.OnBoundary.swap(onBoundary);
  }

  const TriangleMesh& Mesh;
  const CutGraph& Cut;
  const SeamlessParameterization& Map;
  const double Tolerance;
  const double Snap;
  RotatingSets Sets;
  std::vector<std::vector<Piece>> FacePieces;
  std::vector<Index> PieceFaces;
  std::vector<char> Broken; ///< per piece: next to a flipped or collapsed face
  std::vector<Index> VertexPoints;
  std::vector<std::vector<std::pair<double, Index>>> EdgePoints;
  std::vector<std::vector<std::pair<std::pair<int, int>, Index>>> FacePoints;
  std::vector<Eigen::Vector3d> Positions;
  IntegerGridMesh Result;
};

} // namespace

IntegerGridMesh ExtractIntegerGrid(const TriangleMesh& mesh, const CutGraph& cut,
  const SeamlessParameterization& map, const IntegerGridExtractionOptions& options)
{
  if (cut.CornerVertices.size() != 3 * static_cast<std::size_t>(mesh.NumFaces()) ||
      map.Coordinates.cols() != cut.NumCutVertices() ||
      static_cast<Index>(map.Determinants.size()) != mesh.NumFaces() ||
      map.Translations.size() != cut.Arcs.size() ||
      static_cast<Index>(cut.SeamLeftFaces.size()) != mesh.NumEdges() ||
      static_cast<Index>(cut.EdgeArcs.size()) != mesh.NumEdges())
  {
    throw InputError("integer-grid extraction: the cut graph or the map does not match the mesh");
  }
  if (!(map.MaxIntegerResidual < 1e-6))
  {
    throw InputError("integer-grid extraction: the map's cones and translations are not integers "
                     "(a continuous map; set SeamlessParameterizationOptions::Integer)");
  }
  if (map.Coordinates.size() > 0 && !(map.Coordinates.cwiseAbs().maxCoeff() < 1 << 30))
  {
    throw InputError("integer-grid extraction: the map's coordinates exceed 2^30 cells");
  }
  if (!(options.BoundarySnap >= 0 && options.BoundarySnap < 0.5))
  {
    throw InputError("integer-grid extraction: the boundary snap must be in [0, 0.5)");
  }
  if (!(options.Tolerance > 0 && options.Tolerance < 1e-3))
  {
    throw InputError("integer-grid extraction: the tolerance must be in (0, 1e-3)");
  }
  return Extractor(mesh, cut, map, options).Run();
}

} // namespace pqmesh
