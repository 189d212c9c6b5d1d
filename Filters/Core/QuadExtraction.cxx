#include "QuadExtraction.h"

#include "Error.h"
#include "PointIndex.h"
#include "TriangleGeometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <tuple>

namespace pqmesh
{
namespace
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

double Angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// Two unit tangents spanning the plane orthogonal to `n`.
std::array<Eigen::Vector3d, 2> TangentBasis(const Eigen::Vector3d& n)
{
  const Eigen::Vector3d helper =
    std::abs(n.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d t1 = n.cross(helper).normalized();
  return { t1, n.cross(t1) };
}

/// The point at `fraction` of a path's arclength, with the face it lies in.
PathPoint PointAlong(const std::vector<PathPoint>& path, double fraction)
{
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
  {
    total += (path[i].Position - path[i - 1].Position).norm();
  }
  double remaining = fraction * total;
  for (std::size_t i = 1; i < path.size(); ++i)
  {
    const double length = (path[i].Position - path[i - 1].Position).norm();
    if (remaining <= length && length > 0.0)
    {
      const double t = remaining / length;
      return { path[i - 1].Position + t * (path[i].Position - path[i - 1].Position),
        path[i - 1].Face };
    }
    remaining -= length;
  }
  return path.back();
}

/// Splits `path` at `fraction` of its arclength: the part before (ending at the split point)
/// and after (starting there).
std::array<std::vector<PathPoint>, 2> SplitPath(const std::vector<PathPoint>& path, double fraction)
{
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
  {
    total += (path[i].Position - path[i - 1].Position).norm();
  }
  double remaining = fraction * total;
  std::array<std::vector<PathPoint>, 2> parts;
  std::size_t i = 1;
  for (; i < path.size(); ++i)
  {
    const double length = (path[i].Position - path[i - 1].Position).norm();
    if (remaining <= length || i + 1 == path.size())
    {
      break;
    }
    remaining -= length;
  }
  const double length = (path[i].Position - path[i - 1].Position).norm();
  const double t = length > 0.0 ? std::clamp(remaining / length, 0.0, 1.0) : 0.5;
  const PathPoint split{ path[i - 1].Position + t * (path[i].Position - path[i - 1].Position),
    path[i - 1].Face };
  parts[0].assign(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(i));
  parts[0].push_back(split);
  parts[1].push_back(split);
  parts[1].insert(parts[1].end(), path.begin() + static_cast<std::ptrdiff_t>(i), path.end());
  return parts;
}

/// Newell's normal of a polygon (unnormalised: its length is twice the projected area).
Eigen::Vector3d PolygonNormal(const std::vector<Eigen::Vector3d>& corners)
{
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < corners.size(); ++i)
  {
    n += corners[i].cross(corners[(i + 1) % corners.size()]);
  }
  return n;
}

// ---- cutting polygons into convex quads and triangles (2D, counter-clockwise)

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

bool SegmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
  const Eigen::Vector2d& d)
{
  const double d1 = Cross2(b - a, c - a);
  const double d2 = Cross2(b - a, d - a);
  const double d3 = Cross2(d - c, a - c);
  const double d4 = Cross2(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool Inside2(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q)
{
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
  {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
        q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
    {
      inside = !inside;
    }
  }
  return inside;
}

/// Whether `p` lies inside the polygon `corners` projected onto the plane orthogonal to `n`.
bool ContainsProjected(
  const std::vector<Eigen::Vector3d>& corners, const Eigen::Vector3d& p, const Eigen::Vector3d& n)
{
  const auto basis = TangentBasis(n);
  std::vector<Eigen::Vector2d> flat(corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i)
  {
    flat[i] = Eigen::Vector2d(corners[i].dot(basis[0]), corners[i].dot(basis[1]));
  }
  return Inside2(flat, Eigen::Vector2d(p.dot(basis[0]), p.dot(basis[1])));
}

/// Smallest interior angle of a convex polygon, or -1 if it is not strictly convex.
double ConvexMinimumAngle(const std::vector<Eigen::Vector2d>& poly)
{
  double smallest = M_PI;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector2d u = poly[(i + n - 1) % n] - poly[i];
    const Eigen::Vector2d v = poly[(i + 1) % n] - poly[i];
    if (Cross2(v, u) <= 0.0)
    {
      return -1.0;
    }
    smallest = std::min(smallest, std::atan2(Cross2(v, u), u.dot(v)));
  }
  return smallest;
}

/// Whether no corner of `poly` turns against it by more than kStraightCornerSine: corners that are
/// straight but for a little (T-junctions) stage 6 keeps convex, reflex ones it cannot.
bool NearlyConvex(const std::vector<Eigen::Vector2d>& poly)
{
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector2d u = poly[i] - poly[(i + n - 1) % n];
    const Eigen::Vector2d w = poly[(i + 1) % n] - poly[i];
    const double cross = Cross2(u, w);
    // Straight means nearly going on: a corner that turns back on itself (a spike) is reflex.
    if (!(cross >= -kStraightCornerSine * u.norm() * w.norm()) || (cross <= 0 && !(u.dot(w) > 0)))
    {
      return false;
    }
  }
  return true;
}

/// Whether the diagonal (i, j) of `poly` runs inside it.
bool DiagonalInside(const std::vector<Eigen::Vector2d>& poly, std::size_t i, std::size_t j)
{
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::size_t l = (k + 1) % n;
    if (k == i || k == j || l == i || l == j)
    {
      continue;
    }
    if (SegmentsCross(poly[i], poly[j], poly[k], poly[l]))
    {
      return false;
    }
  }
  return Inside2(poly, 0.5 * (poly[i] + poly[j]));
}

/// Cuts `corners` (indices into `uv`) into convex quads and triangles, appended to `out`.
void CutConvex(const std::vector<Eigen::Vector2d>& uv, std::vector<Index> corners,
  std::vector<std::vector<Index>>& out)
{
  while (true)
  {
    const std::size_t n = corners.size();
    std::vector<Eigen::Vector2d> poly(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      poly[i] = uv[static_cast<std::size_t>(corners[i])];
    }
    if (n <= 3 || (n == 4 && ConvexMinimumAngle(poly) > 0.0))
    {
      out.push_back(corners);
      return;
    }
    // A convex quad cut off by a diagonal, the best-shaped one; else the best ear.
    std::size_t best = n;
    std::size_t size = 0;
    double bestAngle = 0.0;
    for (const std::size_t pieceSize : { std::size_t{ 4 }, std::size_t{ 3 } })
    {
      if (size != 0 || (pieceSize == 4 && n <= 4))
      {
        continue;
      }
      for (std::size_t i = 0; i < n; ++i)
      {
        std::vector<Eigen::Vector2d> piece;
        for (std::size_t k = 0; k < pieceSize; ++k)
        {
          piece.push_back(poly[(i + k) % n]);
        }
        const double angle = ConvexMinimumAngle(piece);
        if (angle > bestAngle && DiagonalInside(poly, i, (i + pieceSize - 1) % n))
        {
          best = i;
          bestAngle = angle;
          size = pieceSize;
        }
      }
    }
    if (size == 0)
    {
      // Degenerate (collinear corners): a fan.
      for (std::size_t i = 1; i + 1 < n; ++i)
      {
        out.push_back({ corners[0], corners[i], corners[i + 1] });
      }
      return;
    }
    std::vector<Index> piece;
    for (std::size_t k = 0; k < size; ++k)
    {
      piece.push_back(corners[(best + k) % n]);
    }
    out.push_back(piece);
    std::vector<Index> rest;
    for (std::size_t k = size - 1; k <= n; ++k)
    {
      rest.push_back(corners[(best + k) % n]);
    }
    corners = std::move(rest);
  }
}

std::size_t NumSegments(const TracedLine& line)
{
  return line.Closed ? line.Points.size() : line.Points.size() - 1;
}

Eigen::Vector3d LinePoint(const TracedLine& line, std::size_t i)
{
  return line.Points[i % line.Points.size()];
}

/// The direction of `line` at segment k: the chord over the neighbouring segments as far as
/// needed to be `length` (a mean edge) long (a segment can be a sliver where the line crosses a
/// mesh edge next to a vertex, and a closed line's closing segment a sideways step of up to half
/// an edge back to its seed).
Eigen::Vector3d WidenedChord(const TracedLine& line, std::size_t k, double length)
{
  const std::size_t segments = NumSegments(line);
  std::size_t first = k;
  std::size_t last = k + 1;
  Eigen::Vector3d chord = LinePoint(line, last) - LinePoint(line, first);
  while (chord.norm() < length && (first > 0 || last < segments))
  {
    first = first > 0 ? first - 1 : first;
    last = last < segments ? last + 1 : last;
    chord = LinePoint(line, last) - LinePoint(line, first);
  }
  return chord;
}

/// Throws InputError naming the first line that is not a stage-4 line of `mesh`.
void ValidateLines(const TriangleMesh& mesh, const std::vector<TracedLine>& lines)
{
  const Eigen::AlignedBox3d box = mesh.BoundingBox();
  const double edgeLength = mesh.MeanEdgeLength();
  const double coordinateSize =
    box.isEmpty() ? 0.0
                  : std::max(box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    const TracedLine& line = lines[i];
    const std::string name = "line " + std::to_string(i);
    if (line.Family != 1 && line.Family != 2)
    {
      throw InputError(name + " has family " + std::to_string(line.Family) + " (1 or 2)");
    }
    if (line.Points.size() < 2)
    {
      throw InputError(name + " has fewer than two points");
    }
    if (line.Faces.size() != line.Points.size() &&
        !(line.Faces.size() + 1 == line.Points.size() && !line.Closed))
    {
      throw InputError(name + " has " + std::to_string(line.Points.size()) + " points but " +
                       std::to_string(line.Faces.size()) + " faces");
    }
    for (Index f : line.Faces)
    {
      if (f < 0 || f >= mesh.NumFaces())
      {
        throw InputError(name + " refers to face " + std::to_string(f) + " of a mesh with " +
                         std::to_string(mesh.NumFaces()) + " faces");
      }
    }
    // Each point lies on its face (stage 4 puts it there): lines of another mesh, or of
    // this one with its faces renumbered, would make a mesh of nonsense.
    // (and single-precision rounding of coordinates, for lines written by other programs)
    const double onFace = std::max(1e-3 * edgeLength, 1e-6 * coordinateSize);
    for (std::size_t k = 0; k < line.Points.size(); ++k)
    {
      const Eigen::Vector3d& p = line.Points[k];
      if (!p.allFinite())
      {
        throw InputError(name + " has a point that is not finite");
      }
      const Index f = line.Faces[std::min(k, line.Faces.size() - 1)];
      const Face& corners = mesh.GetFace(f);
      const Eigen::Vector3d a = mesh.Point(corners[0]), b = mesh.Point(corners[1]),
                            c = mesh.Point(corners[2]);
      const Eigen::Vector3d w = ClosestPointBarycentric(p, a, b, c);
      const double distance = (w[0] * a + w[1] * b + w[2] * c - p).norm();
      if (!(distance <= onFace))
      {
        throw InputError(name + ": point " + std::to_string(k) + " is " +
                         std::to_string(distance / std::max(edgeLength, 1e-300)) +
                         " mean edges from its face " + std::to_string(f) +
                         " (were the lines traced on this surface?)");
      }
    }
  }
}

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

  QuadExtractionResult Run()
  {
    QuadExtractionResult result;
    result.SurfaceArea = Mesh.TotalArea();
    result.SurfaceEulerCharacteristic = Mesh.EulerCharacteristic();
    result.SurfaceBoundaryLoops = static_cast<Index>(Mesh.BoundaryLoops().size());
    if (Mesh.NumFaces() == 0)
    {
      return result;
    }
    Stations.resize(Lines.size());
    Arc.resize(Lines.size());
    for (std::size_t l = 0; l < Lines.size(); ++l)
    {
      const TracedLine& line = Lines[l];
      Arc[l].assign(1, 0.0);
      for (std::size_t k = 0; k < NumSegments(line); ++k)
      {
        Arc[l].push_back(Arc[l].back() + (LinePoint(line, k + 1) - LinePoint(line, k)).norm());
      }
    }
    AttachLineEnds();
    FindCrossings();
    ReportProgress(Progress, 0.3);
    BuildLineEdges();
    BuildBoundaryEdges();
    SplitRepeatedEdges();
    ReportProgress(Progress, 0.5);
    BuildFaces();
    ReportProgress(Progress, 0.8);
    JoinFacingTJunctions();
    if (Options.BoundarySnap > 0)
    {
      SnapBoundaryEnds();
    }
    CutPolygons(Options.SplitPolygons);
    Finish(result);
    ReportProgress(Progress, 1.0);
    return result;
  }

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
  double ArcGap(Index l, double p, double q) const
  {
    const std::vector<double>& arc = Arc[static_cast<std::size_t>(l)];
    const auto at = [&arc](double t)
    {
      const std::size_t k = std::min(static_cast<std::size_t>(t), arc.size() - 2);
      return arc[k] + (t - static_cast<double>(k)) * (arc[k + 1] - arc[k]);
    };
    const double gap = std::abs(at(p) - at(q));
    return Lines[static_cast<std::size_t>(l)].Closed ? std::min(gap, arc.back() - gap) : gap;
  }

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

  void CollectUmbilics(const std::vector<Umbilic>& umbilics)
  {
    auto add = [this](const Eigen::Vector3d& p, Index face)
    {
      for (Index v : UmbilicVertices)
      {
        if ((Vertices[static_cast<std::size_t>(v)].Position - p).norm() <= MergeDistance)
        {
          return;
        }
      }
      UmbilicVertices.push_back(AddVertex(p, face, kVertexUmbilic));
    };
    for (const Umbilic& u : umbilics)
    {
      if (u.Face >= 0 && u.Face < Mesh.NumFaces() && u.Position.allFinite())
      {
        add(u.Position, u.Face);
      }
    }
    // A separatrix line starts at its umbilic.
    for (const TracedLine& line : Lines)
    {
      if (line.Seed == kSeedSeparatrix && !line.Closed)
      {
        add(line.Points.front(), line.Faces.front());
      }
    }
    if (!UmbilicVertices.empty())
    {
      Points positions(3, static_cast<Eigen::Index>(UmbilicVertices.size()));
      for (std::size_t u = 0; u < UmbilicVertices.size(); ++u)
      {
        positions.col(static_cast<Eigen::Index>(u)) =
          Vertices[static_cast<std::size_t>(UmbilicVertices[u])].Position;
      }
      UmbilicIndex = std::make_unique<PointIndex>(std::move(positions));
    }
  }

  bool AtLineEnd(Index line, const Eigen::Vector3d& p) const
  {
    for (Index v : EndVertices[static_cast<std::size_t>(line)])
    {
      if (v >= 0 && (Vertices[static_cast<std::size_t>(v)].Position - p).norm() <= MergeDistance)
      {
        return true;
      }
    }
    return false;
  }

  bool EndsAt(Index line, Index vertex) const
  {
    const auto& ends = EndVertices[static_cast<std::size_t>(line)];
    return ends[0] == vertex || ends[1] == vertex;
  }

  Index NearestUmbilic(const Eigen::Vector3d& p, double radius) const
  {
    if (!UmbilicIndex)
    {
      return kInvalidIndex;
    }
    const Neighbor nearest = UmbilicIndex->Nearest(p);
    return nearest.Id >= 0 && nearest.Distance <= radius
             ? UmbilicVertices[static_cast<std::size_t>(nearest.Id)]
             : kInvalidIndex;
  }

  /// The boundary loop and parameter (loop edge index + fraction) of a point on the
  /// boundary edges of `face`; loop −1 if the face has none.
  std::pair<Index, double> BoundaryPosition(Index face, const Eigen::Vector3d& p) const
  {
    std::pair<Index, double> best{ kInvalidIndex, 0.0 };
    double bestDistance = std::numeric_limits<double>::infinity();
    // The face's boundary edges, and those of the faces around its boundary corners (a line
    // that starts at a boundary vertex may leave it through a face with no boundary edge).
    std::vector<Index> edges;
    for (Index e : Mesh.FaceEdges(face))
    {
      edges.push_back(e);
    }
    for (Index corner : Mesh.GetFace(face))
    {
      if (Mesh.IsBoundaryVertex(corner))
      {
        for (Index f : Mesh.VertexFaces(corner))
        {
          for (Index e : Mesh.FaceEdges(f))
          {
            edges.push_back(e);
          }
        }
      }
    }
    for (Index e : edges)
    {
      const EdgeRecord& edge = Mesh.GetEdge(e);
      if (!edge.IsBoundary())
      {
        continue;
      }
      // Boundary edges run in their face's direction, which is the loop's.
      const Index a = edge.Vertices[0];
      const Eigen::Vector3d pa = Mesh.Point(a);
      const Eigen::Vector3d ab = Mesh.Point(edge.Vertices[1]) - pa;
      const double t = std::clamp((p - pa).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
      const double d = (pa + t * ab - p).norm();
      if (d < bestDistance)
      {
        bestDistance = d;
        const auto [loop, k] = LoopOf[static_cast<std::size_t>(a)];
        // At the edge's end: exactly the next loop vertex (k + t would round to it anyway on
        // long loops, and must not stand for the loop's start).
        const std::size_t size = Mesh.BoundaryLoops()[static_cast<std::size_t>(loop)].size();
        best = { loop, t < 1.0 - 1e-9
                         ? static_cast<double>(k) + t
                         : static_cast<double>((static_cast<std::size_t>(k) + 1) % size) };
      }
    }
    return best;
  }

  std::vector<std::pair<Index, Index>> LoopOf;   // boundary vertex -> (loop, position)
  std::vector<std::array<Index, 2>> EndVertices; // the vertices a line starts and ends at

  void AttachLineEnds()
  {
    LoopOf.assign(static_cast<std::size_t>(Mesh.NumVertices()), { kInvalidIndex, 0 });
    LoopStations.resize(Mesh.BoundaryLoops().size());
    for (std::size_t l = 0; l < Mesh.BoundaryLoops().size(); ++l)
    {
      const auto& loop = Mesh.BoundaryLoops()[l];
      for (std::size_t k = 0; k < loop.size(); ++k)
      {
        LoopOf[static_cast<std::size_t>(loop[k])] = { static_cast<Index>(l),
          static_cast<Index>(k) };
      }
    }
    EndVertices.assign(Lines.size(), { kInvalidIndex, kInvalidIndex });
    for (std::size_t i = 0; i < Lines.size(); ++i)
    {
      const TracedLine& line = Lines[i];
      if (line.Closed)
      {
        continue;
      }
      const std::size_t last = line.Points.size() - 1;
      for (int end = 0; end < 2; ++end)
      {
        const Eigen::Vector3d p = line.Points[end == 0 ? 0 : last];
        const LineTermination why = end == 0 ? line.StartTermination : line.EndTermination;
        const double parameter = end == 0 ? 0.0 : static_cast<double>(last);
        // A separatrix starts at its umbilic. Lines that stop in an umbilic's face are not
        // drawn on to it: straight pieces there cross the separatrices (and pinch the faces
        // around the umbilic); they end as T-junctions like other free ends.
        const Index umbilic = NearestUmbilic(p, MergeDistance);
        if (umbilic >= 0)
        {
          Stations[i].push_back({ parameter, umbilic });
          EndVertices[i][static_cast<std::size_t>(end)] = umbilic;
          continue;
        }
        if (why == kBoundary)
        {
          const Index face = line.Faces[end == 0 ? 0 : last - 1];
          const auto [loop, position] = BoundaryPosition(face, p);
          if (loop >= 0)
          {
            // Lines that reach the boundary at one point (both families from a seed there)
            // share the vertex.
            std::vector<Station>& onLoop = LoopStations[static_cast<std::size_t>(loop)];
            Index v = kInvalidIndex;
            for (const Station& other : onLoop)
            {
              if ((Vertices[static_cast<std::size_t>(other.Vertex)].Position - p).norm() <=
                  MergeDistance)
              {
                v = other.Vertex;
              }
            }
            if (v < 0)
            {
              v = AddVertex(p, face, kVertexBoundary);
              onLoop.push_back({ position, v });
            }
            Index& slot = Vertices[static_cast<std::size_t>(v)]
                            .Lines[static_cast<std::size_t>(line.Family - 1)];
            slot = slot < 0 ? static_cast<Index>(i) : slot;
            Stations[i].push_back({ parameter, v });
            EndVertices[i][static_cast<std::size_t>(end)] = v;
          }
        }
      }
    }
  }

  void FindCrossings()
  {
    // Segments bucketed by face.
    struct Segment
    {
      Index Face;
      Index Line;
      Index Index_;
      bool operator<(const Segment& o) const
      {
        return Face != o.Face ? Face < o.Face
                              : (Line != o.Line ? Line < o.Line : Index_ < o.Index_);
      }
    };
    std::vector<Segment> segments;
    for (std::size_t i = 0; i < Lines.size(); ++i)
    {
      for (std::size_t k = 0; k < NumSegments(Lines[i]); ++k)
      {
        segments.push_back({ Lines[i].Faces[k], static_cast<Index>(i), static_cast<Index>(k) });
      }
    }
    std::sort(segments.begin(), segments.end());
    struct Crossing
    {
      std::array<Index, 2> Lines;
      std::array<double, 2> Parameters;
      Eigen::Vector3d Position;
      Index Face;
      double Angle;
    };
    std::vector<Crossing> crossings;
    std::vector<const Segment*> family[2];
    for (std::size_t s = 0; s < segments.size();)
    {
      std::size_t e = s;
      family[0].clear();
      family[1].clear();
      while (e < segments.size() && segments[e].Face == segments[s].Face)
      {
        family[Lines[static_cast<std::size_t>(segments[e].Line)].Family - 1].push_back(
          &segments[e]);
        ++e;
      }
      if (!family[0].empty() && !family[1].empty())
      {
        const Index face = segments[s].Face;
        const auto basis = TangentBasis(Mesh.FaceNormal(face));
        auto flat = [&basis](const Eigen::Vector3d& p)
        { return Eigen::Vector2d(p.dot(basis[0]), p.dot(basis[1])); };
        for (const Segment* a : family[0])
        {
          const TracedLine& la = Lines[static_cast<std::size_t>(a->Line)];
          const Eigen::Vector3d a0 = LinePoint(la, static_cast<std::size_t>(a->Index_));
          const Eigen::Vector3d a1 = LinePoint(la, static_cast<std::size_t>(a->Index_) + 1);
          for (const Segment* b : family[1])
          {
            const TracedLine& lb = Lines[static_cast<std::size_t>(b->Line)];
            const Eigen::Vector3d b0 = LinePoint(lb, static_cast<std::size_t>(b->Index_));
            const Eigen::Vector3d b1 = LinePoint(lb, static_cast<std::size_t>(b->Index_) + 1);
            const Eigen::Vector2d p = flat(a0), r = flat(a1) - p;
            const Eigen::Vector2d q = flat(b0), u = flat(b1) - q;
            const double denominator = Cross2(r, u);
            if (denominator == 0.0)
            {
              continue;
            }
            double t = Cross2(q - p, u) / denominator;
            double w = Cross2(q - p, r) / denominator;
            // Closed intervals (slightly widened): a crossing at a segment's end, e.g. at the
            // seed of a line started on the other (seed type 1), is found in every face the
            // two segments there share, and the duplicates are merged below.
            constexpr double slack = 1e-9;
            if (t < -slack || t > 1.0 + slack || w < -slack || w > 1.0 + slack)
            {
              continue;
            }
            t = std::clamp(t, 0.0, 1.0);
            w = std::clamp(w, 0.0, 1.0);
            const Eigen::Vector3d position = a0 + t * (a1 - a0);
            if (AtLineEnd(a->Line, position) || AtLineEnd(b->Line, position))
            {
              continue; // the lines meet at a vertex one of them ends at already
            }
            // Lines that leave (or reach) the same umbilic meet there, and may touch again
            // within half an edge where their first steps still disagree: not a crossing. A
            // line that passes the umbilic crosses its separatrices there like anywhere else
            // (skipped, the separatrix ran through that line's edge without a vertex and
            // pinched the faces around: lilium.obj).
            const Index umbilic = NearestUmbilic(position, 0.5 * EdgeLength);
            if (umbilic >= 0 &&
                ((EndsAt(a->Line, umbilic) && EndsAt(b->Line, umbilic)) ||
                  (position - Vertices[static_cast<std::size_t>(umbilic)].Position).norm() <=
                    MergeDistance))
            {
              continue;
            }
            const double angle =
              Angle(WidenedChord(la, static_cast<std::size_t>(a->Index_), EdgeLength),
                WidenedChord(lb, static_cast<std::size_t>(b->Index_), EdgeLength));
            crossings.push_back({ { a->Line, b->Line },
              { static_cast<double>(a->Index_) + t, static_cast<double>(b->Index_) + w }, position,
              face, std::min(angle, M_PI - angle) * 180.0 / M_PI });
          }
        }
      }
      s = e;
    }
    // A crossing next to an edge of the surface can be found in both faces beside it (each
    // face's projection rounds differently), and a closed line that returns to its seed on a
    // line of the other family crosses that line again where it comes back (its closing step
    // can run along it for a fraction of an edge): one vertex per pair of lines where two
    // crossings are within half an edge of each other in space and along both lines (so that
    // lines wrapping a wall thinner than that keep both crossings). Lines crossing twice that
    // close otherwise turn by twice their crossing angle within half an edge: tracing noise.
    std::sort(crossings.begin(), crossings.end(),
      [](const Crossing& x, const Crossing& y)
      {
        return std::tie(x.Lines[0], x.Lines[1], x.Parameters[0]) <
               std::tie(y.Lines[0], y.Lines[1], y.Parameters[0]);
      });
    const double duplicate = 0.5 * EdgeLength;
    std::size_t groupStart = 0; // the first crossing of the current pair of lines
    std::vector<const Crossing*> kept;
    const auto close = [&](const Crossing& a, const Crossing& b)
    {
      return (a.Position - b.Position).norm() <= duplicate &&
             ArcGap(a.Lines[0], a.Parameters[0], b.Parameters[0]) <= duplicate &&
             ArcGap(a.Lines[1], a.Parameters[1], b.Parameters[1]) <= duplicate;
    };
    for (std::size_t c = 0; c < crossings.size(); ++c)
    {
      const Crossing& x = crossings[c];
      if (c == 0 || x.Lines != crossings[groupStart].Lines)
      {
        groupStart = c;
        kept.clear();
      }
      // Pairs cross a few times at most: compare with each vertex of the pair made so far
      // (a closed line's crossing at its seed has parameters at both ends).
      if (std::any_of(kept.begin(), kept.end(), [&](const Crossing* k) { return close(*k, x); }))
      {
        continue;
      }
      kept.push_back(&x);
      const Index v = AddVertex(x.Position, x.Face, kVertexCrossing);
      Vertices[static_cast<std::size_t>(v)].Lines = x.Lines;
      CrossingAngles[static_cast<std::size_t>(v)] = x.Angle;
      for (int k = 0; k < 2; ++k)
      {
        Stations[static_cast<std::size_t>(x.Lines[k])].push_back({ x.Parameters[k], v });
      }
    }
  }

  /// The path of `line` from station a to station b: b after a, or, with `wrap` (a closed
  /// line's last station to its first), through the line's closing segment.
  std::vector<PathPoint> LinePath(
    const TracedLine& line, const Station& a, const Station& b, bool wrap) const
  {
    std::vector<PathPoint> path;
    const std::size_t n = line.Points.size();
    path.push_back({ PointAt(line, a.Parameter), FaceAt(line, a.Parameter) });
    double end = b.Parameter;
    if (wrap)
    {
      end += static_cast<double>(n);
    }
    for (std::size_t j = static_cast<std::size_t>(std::floor(a.Parameter)) + 1;
         static_cast<double>(j) < end; ++j)
    {
      path.push_back({ line.Points[j % n], line.Faces[j % n] });
    }
    path.push_back({ PointAt(line, b.Parameter), FaceAt(line, b.Parameter) });
    return path;
  }

  void BuildLineEdges()
  {
    for (std::size_t i = 0; i < Lines.size(); ++i)
    {
      const TracedLine& line = Lines[i];
      std::vector<Station>& stations = Stations[i];
      std::sort(stations.begin(), stations.end());
      stations.erase(std::unique(stations.begin(), stations.end(),
                       [](const Station& a, const Station& b) { return a.Vertex == b.Vertex; }),
        stations.end());
      if (stations.empty())
      {
        continue;
      }
      const std::size_t count = stations.size();
      const std::size_t edges = line.Closed ? count : count - 1;
      for (std::size_t s = 0; s < edges; ++s)
      {
        const Station& a = stations[s];
        const Station& b = stations[(s + 1) % count];
        Edges.push_back({ a.Vertex, b.Vertex, LinePath(line, a, b, s + 1 == count), false,
          static_cast<Index>(i) });
      }
      if (!line.Closed)
      {
        // A free end is trimmed to the last vertex: a T-junction on the line crossed there.
        const double last = static_cast<double>(line.Points.size() - 1);
        const bool freeStart = stations.front().Parameter > 0.0;
        const bool freeEnd = stations.back().Parameter < last;
        for (const auto& [isFree, vertex] : { std::pair{ freeStart, stations.front().Vertex },
               std::pair{ freeEnd, stations.back().Vertex } })
        {
          if (isFree)
          {
            ++NumTrimmed;
            int& kind = Vertices[static_cast<std::size_t>(vertex)].Kind;
            kind = kind == kVertexCrossing ? kVertexEnd : kind;
          }
        }
      }
    }
  }

  void BuildBoundaryEdges()
  {
    // The network's median edge length sets the boundary tolerance.
    std::vector<double> lengths;
    for (const GraphEdge& e : Edges)
    {
      lengths.push_back((Vertices[static_cast<std::size_t>(e.From)].Position -
                         Vertices[static_cast<std::size_t>(e.To)].Position)
                          .norm());
    }
    double scale = 0.05 * Diagonal;
    if (!lengths.empty())
    {
      std::nth_element(lengths.begin(),
        lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
      // A sparse network's edges are long: the boundary still follows within 0.5% of the size.
      scale = std::min(scale, lengths[lengths.size() / 2]);
    }
    const double tolerance = Options.BoundaryTolerance * scale;
    const double cornerAngle = Options.CornerAngle * M_PI / 180.0;

    for (std::size_t l = 0; l < Mesh.BoundaryLoops().size(); ++l)
    {
      const std::vector<Index>& loop = Mesh.BoundaryLoops()[l];
      const std::size_t n = loop.size();
      std::vector<Station>& stations = LoopStations[l];
      auto point = [&](std::size_t k) { return Mesh.Point(loop[k % n]); };
      auto corner = [&](std::size_t k)
      {
        for (const Station& s : stations)
        {
          const double gap = std::abs(s.Parameter - static_cast<double>(k % n));
          if (std::min(gap, static_cast<double>(n) - gap) < 1e-3)
          {
            return; // a line ends there already
          }
        }
        const Index v = AddVertex(point(k), Mesh.VertexFaces(loop[k % n])[0], kVertexCorner);
        stations.push_back({ static_cast<double>(k % n), v });
      };
      for (std::size_t k = 0; k < n; ++k)
      {
        if (Angle(point(k) - point(k + n - 1), point(k + 1) - point(k)) > cornerAngle)
        {
          corner(k);
        }
      }
      // At least three vertices per loop.
      while (stations.size() < 3)
      {
        std::sort(stations.begin(), stations.end());
        double gapStart = 0.0;
        double gapLength = static_cast<double>(n);
        for (std::size_t s = 0; s < stations.size(); ++s)
        {
          const double a = stations[s].Parameter;
          const double b = stations[(s + 1) % stations.size()].Parameter +
                           (s + 1 == stations.size() ? static_cast<double>(n) : 0.0);
          if (s == 0 || b - a > gapLength)
          {
            gapStart = a;
            gapLength = b - a;
          }
        }
        const std::size_t middle =
          static_cast<std::size_t>(std::lround(gapStart + 0.5 * gapLength)) % n;
        bool taken = false;
        for (const Station& s : stations)
        {
          taken = taken || std::abs(s.Parameter - static_cast<double>(middle)) < 0.5;
        }
        if (taken)
        {
          break; // a loop of fewer than three edges' worth of room: leave it
        }
        corner(middle);
      }
      std::sort(stations.begin(), stations.end());
      // Edges between consecutive stations; a stretch farther than the tolerance from its
      // chord gets its farthest loop vertex as another corner (Douglas–Peucker).
      bool refined = true;
      while (refined)
      {
        refined = false;
        std::vector<Station> next;
        for (std::size_t s = 0; s < stations.size(); ++s)
        {
          const Station& a = stations[s];
          const Station& b = stations[(s + 1) % stations.size()];
          next.push_back(a);
          // Only the last station wraps around to the first (stations may share a parameter).
          const double end =
            b.Parameter + (s + 1 == stations.size() ? static_cast<double>(n) : 0.0);
          const Eigen::Vector3d pa = Vertices[static_cast<std::size_t>(a.Vertex)].Position;
          const Eigen::Vector3d pb = Vertices[static_cast<std::size_t>(b.Vertex)].Position;
          const Eigen::Vector3d chord = pb - pa;
          double farthest = tolerance;
          std::size_t at = n;
          for (std::size_t k = static_cast<std::size_t>(std::floor(a.Parameter)) + 1;
               static_cast<double>(k) < end; ++k)
          {
            const Eigen::Vector3d d = point(k) - pa;
            const double t =
              std::clamp(d.dot(chord) / std::max(chord.squaredNorm(), 1e-300), 0.0, 1.0);
            const double distance = (d - t * chord).norm();
            if (distance > farthest)
            {
              farthest = distance;
              at = k % n;
            }
          }
          if (at < n)
          {
            const Index v = AddVertex(point(at), Mesh.VertexFaces(loop[at])[0], kVertexCorner);
            next.push_back({ static_cast<double>(at), v });
            refined = true;
          }
        }
        stations = next;
        std::sort(stations.begin(), stations.end());
      }
      for (std::size_t s = 0; s < stations.size(); ++s)
      {
        const Station& a = stations[s];
        const Station& b = stations[(s + 1) % stations.size()];
        std::vector<PathPoint> path;
        const std::size_t ka = static_cast<std::size_t>(std::floor(a.Parameter));
        auto faceOf = [&](std::size_t k)
        {
          const Index e = Mesh.FindEdge(loop[k % n], loop[(k + 1) % n]);
          return Mesh.GetEdge(e).Faces[0];
        };
        path.push_back({ Vertices[static_cast<std::size_t>(a.Vertex)].Position, faceOf(ka) });
        const double end = b.Parameter + (s + 1 == stations.size() ? static_cast<double>(n) : 0.0);
        for (std::size_t k = ka + 1; static_cast<double>(k) < end; ++k)
        {
          path.push_back({ point(k), faceOf(k) });
        }
        path.push_back({ Vertices[static_cast<std::size_t>(b.Vertex)].Position,
          faceOf(static_cast<std::size_t>(std::floor(end)) % n) });
        Edges.push_back({ a.Vertex, b.Vertex, std::move(path), true });
      }
    }
  }

  /// Loops (an edge from a vertex to itself) get two split vertices, edges joining the same
  /// two vertices as another one split vertex, so that faces have distinct corners.
  void SplitRepeatedEdges()
  {
    std::vector<std::pair<std::array<Index, 2>, std::size_t>> keys;
    for (std::size_t e = 0; e < Edges.size(); ++e)
    {
      keys.push_back(
        { { std::min(Edges[e].From, Edges[e].To), std::max(Edges[e].From, Edges[e].To) },
          Edges[e].Boundary ? 0 : e + 1 });
    }
    std::sort(keys.begin(), keys.end());
    std::vector<std::pair<std::size_t, int>> splits; // edge, number of split points
    for (std::size_t k = 0; k < keys.size(); ++k)
    {
      const std::size_t e = keys[k].second == 0 ? Edges.size() : keys[k].second - 1;
      const bool loop = keys[k].first[0] == keys[k].first[1];
      const bool repeated = k > 0 && keys[k].first == keys[k - 1].first;
      if (e < Edges.size() && (loop || repeated))
      {
        splits.push_back({ e, loop ? 2 : 1 });
      }
    }
    for (const auto& [e, count] : splits)
    {
      GraphEdge edge = Edges[e];
      std::vector<std::vector<PathPoint>> parts;
      if (count == 1)
      {
        auto halves = SplitPath(edge.Path, 0.5);
        parts = { halves[0], halves[1] };
      }
      else
      {
        auto first = SplitPath(edge.Path, 1.0 / 3.0);
        auto rest = SplitPath(first[1], 0.5);
        parts = { first[0], rest[0], rest[1] };
      }
      // The split vertices are on the edge's line.
      std::array<Index, 2> lines{ kInvalidIndex, kInvalidIndex };
      if (edge.Line >= 0)
      {
        lines[static_cast<std::size_t>(Lines[static_cast<std::size_t>(edge.Line)].Family - 1)] =
          edge.Line;
      }
      Index previous = edge.From;
      for (std::size_t p = 0; p < parts.size(); ++p)
      {
        Index next = edge.To;
        if (p + 1 < parts.size())
        {
          next = AddVertex(parts[p].back().Position, parts[p].back().Face, kVertexSplit);
          Vertices[static_cast<std::size_t>(next)].Lines = lines;
        }
        GraphEdge piece{ previous, next, parts[p], false, edge.Line };
        if (p == 0)
        {
          Edges[e] = std::move(piece);
        }
        else
        {
          Edges.push_back(std::move(piece));
        }
        previous = next;
      }
    }
  }

  void BuildFaces()
  {
    // Half-edge 2e runs From → To, 2e + 1 To → From (absent for boundary edges).
    const std::size_t nh = 2 * Edges.size();
    struct Entry
    {
      double Angle;
      Index Out, In;
    };
    std::vector<std::vector<Entry>> around(Vertices.size());
    for (std::size_t e = 0; e < Edges.size(); ++e)
    {
      const GraphEdge& edge = Edges[e];
      for (int side = 0; side < 2; ++side)
      {
        const Index v = side == 0 ? edge.From : edge.To;
        const GraphVertex& vertex = Vertices[static_cast<std::size_t>(v)];
        std::vector<PathPoint> path = edge.Path;
        if (side == 1)
        {
          std::reverse(path.begin(), path.end());
        }
        const Eigen::Vector3d n = Mesh.FaceNormal(vertex.Face);
        const auto basis = TangentBasis(n);
        const Eigen::Vector3d d = PointAlong(path, 0.2).Position - vertex.Position;
        const double angle = std::atan2(d.dot(basis[1]), d.dot(basis[0]));
        const Index forward = static_cast<Index>(2 * e);
        const Index backward = edge.Boundary ? kInvalidIndex : static_cast<Index>(2 * e + 1);
        around[static_cast<std::size_t>(v)].push_back(
          side == 0 ? Entry{ angle, forward, backward } : Entry{ angle, backward, forward });
      }
    }
    std::vector<Index> next(nh, kInvalidIndex);
    std::vector<Index> origin(nh, kInvalidIndex);
    for (std::size_t v = 0; v < Vertices.size(); ++v)
    {
      std::vector<Entry>& entries = around[v];
      std::sort(entries.begin(), entries.end(),
        [](const Entry& a, const Entry& b) { return a.Angle < b.Angle; });
      const std::size_t m = entries.size();
      for (std::size_t i = 0; i < m; ++i)
      {
        if (entries[i].Out >= 0)
        {
          origin[static_cast<std::size_t>(entries[i].Out)] = static_cast<Index>(v);
        }
        if (entries[i].In < 0)
        {
          continue;
        }
        // The face lies left of the incoming half-edge: continue along the next edge clockwise.
        for (std::size_t step = 1; step <= m; ++step)
        {
          const Entry& candidate = entries[(i + m - step % m) % m];
          if (candidate.Out >= 0)
          {
            next[static_cast<std::size_t>(entries[i].In)] = candidate.Out;
            break;
          }
        }
      }
    }
    std::vector<char> used(nh, 0);
    std::vector<Index> walk;
    std::vector<std::vector<Index>> walks;
    for (std::size_t h = 0; h < nh; ++h)
    {
      if (used[h] || origin[h] < 0 || (h % 2 == 1 && Edges[h / 2].Boundary))
      {
        continue;
      }
      walk.clear();
      std::size_t current = h;
      bool closed = false;
      while (!used[current])
      {
        used[current] = 1;
        walk.push_back(origin[current]);
        const Index following = next[current];
        if (following < 0)
        {
          break;
        }
        current = static_cast<std::size_t>(following);
        if (current == h)
        {
          closed = true;
          break;
        }
      }
      if (!closed)
      {
        ++NumHoles;
        continue;
      }
      walks.push_back(walk);
    }
    DropInnerOutlines(walks);
    for (std::vector<Index>& loop : walks)
    {
      if (!loop.empty())
      {
        AddLoop(std::move(loop));
      }
    }
    // Umbilics no line reached lie inside some face.
    std::vector<char> reached(Vertices.size(), 0);
    for (const GraphEdge& e : Edges)
    {
      reached[static_cast<std::size_t>(e.From)] = reached[static_cast<std::size_t>(e.To)] = 1;
    }
    for (Index u : UmbilicVertices)
    {
      if (!reached[static_cast<std::size_t>(u)])
      {
        PendingTips.push_back({ u, kInvalidIndex });
      }
    }
    JoinTips();
  }

  /// Twice the signed area of a walk seen from the surface's normals (positive when it runs
  /// counter-clockwise).
  double Turning(const std::vector<Index>& walk) const
  {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (Index v : walk)
    {
      centroid += Vertices[static_cast<std::size_t>(v)].Position;
    }
    centroid /= static_cast<double>(walk.size());
    double turning = 0.0;
    for (std::size_t i = 0; i < walk.size(); ++i)
    {
      const GraphVertex& a = Vertices[static_cast<std::size_t>(walk[i])];
      const GraphVertex& b = Vertices[static_cast<std::size_t>(walk[(i + 1) % walk.size()])];
      turning += Mesh.FaceNormal(a.Face).dot((a.Position - centroid).cross(b.Position - centroid));
    }
    return turning;
  }

  /// A part of the network connected to nothing else (lines that reach neither the boundary
  /// nor the rest, a hole no line reaches) has one walk around its outline, clockwise: the
  /// inner boundary of the face around it, which one polygon cannot represent. In each surface
  /// component the part with the most edges is the network; every other part loses its most
  /// clockwise walk (counted as a hole). Decided by connectivity, not by sign alone: a face of
  /// the network that spans a strongly curved region can have any turning sign.
  void DropInnerOutlines(std::vector<std::vector<Index>>& walks)
  {
    std::vector<Index> parent(Vertices.size());
    for (std::size_t v = 0; v < parent.size(); ++v)
    {
      parent[v] = static_cast<Index>(v);
    }
    auto find = [&parent](Index v)
    {
      while (parent[static_cast<std::size_t>(v)] != v)
      {
        parent[static_cast<std::size_t>(v)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
        v = parent[static_cast<std::size_t>(v)];
      }
      return v;
    };
    for (const GraphEdge& e : Edges)
    {
      const Index a = find(e.From);
      const Index b = find(e.To);
      if (a != b)
      {
        parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
      }
    }
    std::vector<Index> edgeCount(Vertices.size(), 0);
    for (const GraphEdge& e : Edges)
    {
      ++edgeCount[static_cast<std::size_t>(find(e.From))];
    }
    // The part with the most edges (the lowest root on ties) per surface component.
    std::vector<Index> main(static_cast<std::size_t>(Mesh.NumComponents()), kInvalidIndex);
    for (std::size_t v = 0; v < Vertices.size(); ++v)
    {
      const Index root = find(static_cast<Index>(v));
      if (root != static_cast<Index>(v) || edgeCount[v] == 0)
      {
        continue;
      }
      Index& best = main[static_cast<std::size_t>(Mesh.FaceComponent(Vertices[v].Face))];
      if (best < 0 || edgeCount[v] > edgeCount[static_cast<std::size_t>(best)])
      {
        best = root;
      }
    }
    std::vector<std::size_t> worst(Vertices.size(), walks.size());
    std::vector<double> worstTurning(Vertices.size(), 0.0);
    for (std::size_t w = 0; w < walks.size(); ++w)
    {
      const Index root = find(walks[w].front());
      const Index surface = Mesh.FaceComponent(Vertices[static_cast<std::size_t>(root)].Face);
      if (main[static_cast<std::size_t>(surface)] == root)
      {
        continue;
      }
      const double turning = Turning(walks[w]);
      if (turning < worstTurning[static_cast<std::size_t>(root)])
      {
        worstTurning[static_cast<std::size_t>(root)] = turning;
        worst[static_cast<std::size_t>(root)] = w;
      }
    }
    for (const std::size_t w : worst)
    {
      if (w < walks.size())
      {
        walks[w].clear();
        ++NumHoles;
      }
    }
  }

  /// A face loop: dangling edges (spikes) removed, their umbilic tips kept to be joined.
  void AddLoop(std::vector<Index> loop)
  {
    bool changed = true;
    while (changed && loop.size() >= 3)
    {
      changed = false;
      const std::size_t n = loop.size();
      for (std::size_t i = 0; i < n; ++i)
      {
        if (loop[(i + n - 1) % n] == loop[(i + 1) % n])
        {
          const Index tip = loop[i];
          const Index anchor = loop[(i + n - 1) % n];
          // Tips that hung from this one hang from its anchor now (a chain of spikes).
          for (Tip& pending : PendingTips)
          {
            pending.Anchor = pending.Anchor == tip ? anchor : pending.Anchor;
          }
          if (Vertices[static_cast<std::size_t>(tip)].Kind == kVertexUmbilic)
          {
            PendingTips.push_back({ tip, anchor });
          }
          // Remove the tip and the repeated anchor after it.
          const std::size_t j = (i + 1) % n;
          if (j > i)
          {
            loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(i),
              loop.begin() + static_cast<std::ptrdiff_t>(j) + 1);
          }
          else
          {
            loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(i));
            loop.erase(loop.begin());
          }
          changed = true;
          break;
        }
      }
    }
    if (loop.size() == 2 && loop[0] != loop[1])
    {
      // An edge on its own (a dangling chain): its umbilic ends are tips of the face around.
      for (Index v : loop)
      {
        if (Vertices[static_cast<std::size_t>(v)].Kind == kVertexUmbilic)
        {
          PendingTips.push_back({ v, kInvalidIndex });
        }
      }
      return;
    }
    if (loop.size() < 3)
    {
      return;
    }
    // A loop through a vertex twice is two loops.
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      for (std::size_t j = i + 1; j < loop.size(); ++j)
      {
        if (loop[i] == loop[j])
        {
          std::vector<Index> inner(loop.begin() + static_cast<std::ptrdiff_t>(i),
            loop.begin() + static_cast<std::ptrdiff_t>(j));
          std::vector<Index> outer(loop.begin() + static_cast<std::ptrdiff_t>(j), loop.end());
          outer.insert(outer.end(), loop.begin(), loop.begin() + static_cast<std::ptrdiff_t>(i));
          AddLoop(std::move(inner));
          AddLoop(std::move(outer));
          return;
        }
      }
    }
    Polygons.push_back(std::move(loop));
  }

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
  void JoinTips()
  {
    if (PendingTips.empty())
    {
      return;
    }
    // Candidate faces: those of the anchor, or of the vertices nearest to the tip.
    std::vector<std::vector<std::size_t>> polygonsOf(Vertices.size());
    auto index = [&polygonsOf, this](std::size_t p)
    {
      for (Index v : Polygons[p])
      {
        polygonsOf[static_cast<std::size_t>(v)].push_back(p);
      }
    };
    for (std::size_t p = 0; p < Polygons.size(); ++p)
    {
      index(p);
    }
    // The corners of faces (not unreached umbilics, not corners of dropped walks).
    std::vector<Index> cornerIds;
    for (std::size_t v = 0; v < Vertices.size(); ++v)
    {
      if (!polygonsOf[v].empty())
      {
        cornerIds.push_back(static_cast<Index>(v));
      }
    }
    Points positions(3, static_cast<Eigen::Index>(cornerIds.size()));
    for (std::size_t c = 0; c < cornerIds.size(); ++c)
    {
      positions.col(static_cast<Eigen::Index>(c)) =
        Vertices[static_cast<std::size_t>(cornerIds[c])].Position;
    }
    const PointIndex vertexIndex(std::move(positions));
    std::vector<std::size_t> candidates;
    for (const Tip& tip : PendingTips)
    {
      const GraphVertex& t = Vertices[static_cast<std::size_t>(tip.Vertex)];
      const Eigen::Vector3d n = Mesh.FaceNormal(t.Face);
      candidates.clear();
      if (tip.Anchor >= 0)
      {
        candidates = polygonsOf[static_cast<std::size_t>(tip.Anchor)];
      }
      else
      {
        for (const Neighbor& near : vertexIndex.Nearest(t.Position, 12))
        {
          const auto& of =
            polygonsOf[static_cast<std::size_t>(cornerIds[static_cast<std::size_t>(near.Id)])];
          candidates.insert(candidates.end(), of.begin(), of.end());
        }
      }
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
      // The face containing the tip in its tangent plane (with its anchor), nearest centroid
      // first; every face if none of the candidates does (a face with long sides).
      std::size_t chosen = Polygons.size();
      double nearest = std::numeric_limits<double>::infinity();
      for (int pass = 0; pass < 2 && chosen == Polygons.size(); ++pass)
      {
        if (pass == 1)
        {
          candidates.resize(Polygons.size());
          for (std::size_t p = 0; p < Polygons.size(); ++p)
          {
            candidates[p] = p;
          }
        }
        for (const std::size_t p : candidates)
        {
          const std::vector<Eigen::Vector3d> corners = CornerPositions(Polygons[p]);
          Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
          for (const Eigen::Vector3d& c : corners)
          {
            centroid += c;
          }
          centroid /= static_cast<double>(corners.size());
          const double d = (centroid - t.Position).norm();
          const bool hasAnchor =
            tip.Anchor >= 0 &&
            std::find(Polygons[p].begin(), Polygons[p].end(), tip.Anchor) != Polygons[p].end();
          if (d < nearest && (hasAnchor || tip.Anchor < 0) && PolygonNormal(corners).dot(n) > 0 &&
              ContainsProjected(corners, t.Position, n))
          {
            nearest = d;
            chosen = p;
          }
        }
      }
      if (chosen == Polygons.size())
      {
        ++NumDropped;
        continue;
      }
      std::vector<Index> polygon = Polygons[chosen];
      if (std::find(polygon.begin(), polygon.end(), tip.Vertex) != polygon.end())
      {
        ++NumJoined; // the walks made it a corner of the face around it already
        continue;
      }
      const std::size_t m = polygon.size();
      std::size_t start = 0;
      if (tip.Anchor >= 0)
      {
        start = static_cast<std::size_t>(
          std::find(polygon.begin(), polygon.end(), tip.Anchor) - polygon.begin());
      }
      else
      {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < m; ++i)
        {
          const double d =
            (Vertices[static_cast<std::size_t>(polygon[i])].Position - t.Position).norm();
          if (d < best)
          {
            best = d;
            start = i;
          }
        }
      }
      std::vector<std::vector<Index>> pieces;
      std::size_t j = 0;
      for (; j + 2 <= m; j += 2)
      {
        pieces.push_back({ tip.Vertex, polygon[(start + j) % m], polygon[(start + j + 1) % m],
          polygon[(start + j + 2) % m] });
      }
      if (m % 2 == 1)
      {
        pieces.push_back({ tip.Vertex, polygon[(start + m - 1) % m], polygon[start] });
      }
      Polygons[chosen] = pieces[0];
      index(chosen);
      for (std::size_t k = 1; k < pieces.size(); ++k)
      {
        Polygons.push_back(pieces[k]);
        index(Polygons.size() - 1);
      }
      ++NumJoined;
    }
    PendingTips.clear();
  }

  /// Two lines of one family that stop short of each other, one from each side of a cell,
  /// leave a hexagon with a straight corner (a T-junction) on two opposite sides: the edge
  /// between those corners completes the grid, two quads.
  void JoinFacingTJunctions()
  {
    const double straight = 150.0 * M_PI / 180.0;
    const std::size_t count = Polygons.size();
    for (std::size_t p = 0; p < count; ++p)
    {
      std::vector<Index>& polygon = Polygons[p];
      if (polygon.size() != 6)
      {
        continue;
      }
      std::array<double, 6> angle{};
      for (std::size_t i = 0; i < 6; ++i)
      {
        const Eigen::Vector3d c = Vertices[static_cast<std::size_t>(polygon[i])].Position;
        angle[i] = Angle(Vertices[static_cast<std::size_t>(polygon[(i + 5) % 6])].Position - c,
          Vertices[static_cast<std::size_t>(polygon[(i + 1) % 6])].Position - c);
      }
      for (std::size_t i = 0; i < 3; ++i)
      {
        const Index a = polygon[i];
        const Index b = polygon[i + 3];
        if (angle[i] > straight && angle[i + 3] > straight &&
            Vertices[static_cast<std::size_t>(a)].Kind == kVertexEnd &&
            Vertices[static_cast<std::size_t>(b)].Kind == kVertexEnd)
        {
          const std::vector<Index> second{ b, polygon[(i + 4) % 6], polygon[(i + 5) % 6], a };
          polygon = { a, polygon[i + 1], polygon[i + 2], b };
          Polygons.push_back(second);
          ++NumFacing;
          break;
        }
      }
    }
  }

  /// Where the boundary passes obliquely next to a crossing, the lines through it reach the
  /// boundary a short way apart and leave slivers: a short boundary edge in a pentagon (the
  /// crossing outside), or a small triangle of the crossing and the two boundary vertices
  /// between two pentagons (the crossing inside). Merging the two boundary vertices (with
  /// the crossing) into the middle of their boundary edge makes those pentagons quads; the
  /// two lines then end together on the boundary. Merges that would turn a quad into a
  /// triangle are not made.
  void SnapBoundaryEnds()
  {
    std::vector<double> lengths;
    for (const std::vector<Index>& polygon : Polygons)
    {
      for (std::size_t i = 0; i < polygon.size(); ++i)
      {
        lengths.push_back(
          (Vertices[static_cast<std::size_t>(polygon[i])].Position -
            Vertices[static_cast<std::size_t>(polygon[(i + 1) % polygon.size()])].Position)
            .norm());
      }
    }
    if (lengths.empty())
    {
      return;
    }
    std::nth_element(lengths.begin(),
      lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
    const double reach = Options.BoundarySnap * lengths[lengths.size() / 2];

    std::vector<std::vector<std::size_t>> facesOf(Vertices.size());
    for (std::size_t p = 0; p < Polygons.size(); ++p)
    {
      for (const Index v : Polygons[p])
      {
        facesOf[static_cast<std::size_t>(v)].push_back(p);
      }
    }
    auto vertex = [&](Index v) -> GraphVertex& { return Vertices[static_cast<std::size_t>(v)]; };
    auto distance = [&](Index a, Index b)
    { return (vertex(a).Position - vertex(b).Position).norm(); };
    // The one family a boundary vertex's line belongs to (0 or 1), -1 for a corner.
    auto family = [&](Index v)
    {
      const GraphVertex& g = vertex(v);
      if (g.Kind != kVertexBoundary)
      {
        return -1;
      }
      const bool first = g.Lines[0] != kInvalidIndex;
      const bool second = g.Lines[1] != kInvalidIndex;
      return first != second ? (first ? 0 : 1) : -2;
    };
    // The faces other than `except` holding both a and b.
    auto sharedFaces = [&](Index a, Index b, std::size_t except)
    {
      std::vector<std::size_t> shared;
      for (const std::size_t p : facesOf[static_cast<std::size_t>(a)])
      {
        const std::vector<Index>& polygon = Polygons[p];
        if (p != except && std::find(polygon.begin(), polygon.end(), b) != polygon.end())
        {
          shared.push_back(p);
        }
      }
      return shared;
    };
    std::vector<bool> touched(Vertices.size(), false);
    for (const GraphEdge& edge : Edges)
    {
      const Index a = edge.From;
      const Index b = edge.To;
      if (!edge.Boundary || a == b || touched[static_cast<std::size_t>(a)] ||
          touched[static_cast<std::size_t>(b)] || distance(a, b) > reach)
      {
        continue;
      }
      const int fa = family(a);
      const int fb = family(b);
      // Two lines of different families, or a line and a corner (which stays where it is).
      if (fa == -2 || fb == -2 || (fa < 0 && fb < 0) || fa == fb)
      {
        continue;
      }
      const std::vector<std::size_t> holders = sharedFaces(a, b, Polygons.size());
      if (holders.size() != 1)
      {
        continue;
      }
      const std::size_t face = holders[0];
      const std::vector<Index>& polygon = Polygons[face];
      // The boundary edge must be a side of the face (not two corners of it elsewhere).
      const auto ia =
        static_cast<std::size_t>(std::find(polygon.begin(), polygon.end(), a) - polygon.begin());
      if (polygon[(ia + 1) % polygon.size()] != b &&
          polygon[(ia + polygon.size() - 1) % polygon.size()] != b)
      {
        continue;
      }
      std::vector<Index> merged{ a, b };
      if (polygon.size() == 3)
      {
        // The triangle's third corner must be the crossing of the two lines, close by.
        const Index x = polygon[0] != a && polygon[0] != b
                          ? polygon[0]
                          : (polygon[1] != a && polygon[1] != b ? polygon[1] : polygon[2]);
        const GraphVertex& c = vertex(x);
        if (fa < 0 || fb < 0 || c.Kind != kVertexCrossing || touched[static_cast<std::size_t>(x)] ||
            c.Lines[static_cast<std::size_t>(fa)] !=
              vertex(a).Lines[static_cast<std::size_t>(fa)] ||
            c.Lines[static_cast<std::size_t>(fb)] !=
              vertex(b).Lines[static_cast<std::size_t>(fb)] ||
            distance(x, a) > reach || distance(x, b) > reach)
        {
          continue;
        }
        const std::vector<std::size_t> besideA = sharedFaces(x, a, face);
        const std::vector<std::size_t> besideB = sharedFaces(x, b, face);
        if (besideA.size() != 1 || besideB.size() != 1 || Polygons[besideA[0]].size() < 5 ||
            Polygons[besideB[0]].size() < 5)
        {
          continue;
        }
        merged.push_back(x);
      }
      else if (polygon.size() < 5)
      {
        continue;
      }
      // The survivor: the corner if there is one, else a at the middle of the boundary edge.
      const Index keep = fa < 0 ? a : (fb < 0 ? b : a);
      GraphVertex& survivor = vertex(keep);
      std::array<Index, 2> lines{ kInvalidIndex, kInvalidIndex };
      for (const auto& [v, f] : { std::pair{ a, fa }, std::pair{ b, fb } })
      {
        if (f >= 0)
        {
          lines[static_cast<std::size_t>(f)] = vertex(v).Lines[static_cast<std::size_t>(f)];
        }
      }
      survivor.Lines = lines;
      if (fa >= 0 && fb >= 0)
      {
        const PathPoint middle = PointAlong(edge.Path, 0.5);
        survivor.Position = middle.Position;
        survivor.Face = middle.Face;
      }
      for (const Index v : merged)
      {
        touched[static_cast<std::size_t>(v)] = true;
        if (v == keep)
        {
          continue;
        }
        for (const std::size_t p : facesOf[static_cast<std::size_t>(v)])
        {
          std::vector<Index>& loop = Polygons[p];
          std::replace(loop.begin(), loop.end(), v, keep);
          facesOf[static_cast<std::size_t>(keep)].push_back(p);
        }
      }
      for (const std::size_t p : facesOf[static_cast<std::size_t>(keep)])
      {
        // Collapse the repeats the merge left next to each other (cyclically).
        std::vector<Index>& loop = Polygons[p];
        std::vector<Index> collapsed;
        for (std::size_t i = 0; i < loop.size(); ++i)
        {
          if (loop[i] != loop[(i + 1) % loop.size()])
          {
            collapsed.push_back(loop[i]);
          }
        }
        loop = collapsed.size() >= 3 ? collapsed : std::vector<Index>{};
      }
      ++NumSnapped;
    }
    Polygons.erase(std::remove_if(Polygons.begin(), Polygons.end(),
                     [](const std::vector<Index>& polygon) { return polygon.empty(); }),
      Polygons.end());
  }

  /// Cuts faces into convex quads and triangles: every n-gon and concave quad when
  /// `allPolygons`, else only the faces with a reflex corner (NearlyConvex). A concave or folded
  /// face cannot become a planar convex panel (its angle sum stays short of (n - 2) pi), so
  /// stage 6 could never meet its angle-defect bar on it.
  void CutPolygons(bool allPolygons)
  {
    std::vector<std::vector<Index>> result;
    for (const std::vector<Index>& polygon : Polygons)
    {
      const std::vector<Eigen::Vector3d> corners = CornerPositions(polygon);
      std::vector<Eigen::Vector2d> uv(corners.size());
      const Eigen::Vector3d normal = PolygonNormal(corners);
      const auto basis =
        TangentBasis(normal.norm() > 0 ? normal.normalized() : Eigen::Vector3d::UnitZ());
      for (std::size_t i = 0; i < corners.size(); ++i)
      {
        uv[i] = Eigen::Vector2d(corners[i].dot(basis[0]), corners[i].dot(basis[1]));
      }
      const bool keep =
        allPolygons ? polygon.size() == 4 && ConvexMinimumAngle(uv) > 0.0 : NearlyConvex(uv);
      if (polygon.size() == 3 || keep)
      {
        result.push_back(polygon);
        continue;
      }
      std::vector<Index> local(polygon.size());
      for (std::size_t i = 0; i < polygon.size(); ++i)
      {
        local[i] = static_cast<Index>(i);
      }
      std::vector<std::vector<Index>> pieces;
      CutConvex(uv, local, pieces);
      for (const std::vector<Index>& piece : pieces)
      {
        std::vector<Index> global;
        for (Index i : piece)
        {
          global.push_back(polygon[static_cast<std::size_t>(i)]);
        }
        result.push_back(std::move(global));
      }
      ++NumSplit;
    }
    Polygons = std::move(result);
  }

  void Finish(QuadExtractionResult& result)
  {
    std::vector<Index> newId(Vertices.size(), kInvalidIndex);
    for (const std::vector<Index>& polygon : Polygons)
    {
      for (Index v : polygon)
      {
        newId[static_cast<std::size_t>(v)] = 0;
      }
    }
    Index count = 0;
    for (Index& id : newId)
    {
      id = id == 0 ? count++ : kInvalidIndex;
    }
    result.Mesh.Coordinates.resize(3, count);
    result.Kinds.resize(static_cast<std::size_t>(count));
    result.SurfaceFaces.resize(static_cast<std::size_t>(count));
    result.Lines.resize(static_cast<std::size_t>(count));
    std::vector<double> angles;
    for (std::size_t v = 0; v < Vertices.size(); ++v)
    {
      const Index id = newId[v];
      if (id < 0)
      {
        continue;
      }
      const GraphVertex& vertex = Vertices[v];
      result.Mesh.Coordinates.col(id) = vertex.Position;
      result.Kinds[static_cast<std::size_t>(id)] = vertex.Kind;
      result.SurfaceFaces[static_cast<std::size_t>(id)] = vertex.Face;
      result.Lines[static_cast<std::size_t>(id)] = vertex.Lines;
      if (vertex.Kind == kVertexCrossing || vertex.Kind == kVertexEnd)
      {
        angles.push_back(CrossingAngles[v]);
      }
    }
    for (const std::vector<Index>& polygon : Polygons)
    {
      for (Index v : polygon)
      {
        result.Mesh.Polygons.Values.push_back(newId[static_cast<std::size_t>(v)]);
      }
      result.Mesh.Polygons.Offsets.push_back(
        static_cast<Index>(result.Mesh.Polygons.Values.size()));
    }
    if (!angles.empty())
    {
      std::sort(angles.begin(), angles.end());
      result.MinimumCrossingAngle = angles.front();
      result.MedianCrossingAngle = angles[angles.size() / 2];
    }
    result.Quality = MeasurePolygonMesh(result.Mesh);
    result.NumTrimmedEnds = NumTrimmed;
    result.NumUmbilicsJoined = NumJoined;
    result.NumUmbilicsDropped = NumDropped;
    result.NumHoles = NumHoles;
    result.NumPolygonsSplit = NumSplit;
    result.NumTJunctionsJoined = NumFacing;
    result.NumBoundaryEndsSnapped = NumSnapped;
  }
};

} // namespace

QuadExtractionResult ExtractQuadMesh(const TriangleMesh& mesh, const std::vector<TracedLine>& lines,
  const std::vector<Umbilic>& umbilics, const QuadExtractionOptions& options,
  const ProgressCallback& progress)
{
  if (!(options.CornerAngle >= 0 && options.CornerAngle <= 180))
  {
    throw InputError("the corner angle must be in [0, 180] degrees");
  }
  if (!(options.BoundaryTolerance > 0) || !std::isfinite(options.BoundaryTolerance))
  {
    throw InputError("the boundary tolerance must be positive");
  }
  if (!(options.BoundarySnap >= 0 && options.BoundarySnap <= 0.5))
  {
    throw InputError("the boundary snap distance must be in [0, 0.5]");
  }
  Extractor extractor(mesh, lines, umbilics, options, progress);
  return extractor.Run();
}

QuadExtractionResult ExtractQuadMeshInPlane(const TriangleMesh& mesh,
  const Eigen::Matrix2Xd& parameters, const std::vector<TracedLine>& lines,
  const std::vector<Umbilic>& umbilics, const QuadExtractionOptions& options,
  const ProgressCallback& progress)
{
  if (parameters.cols() != mesh.NumVertices() || !parameters.allFinite())
  {
    throw InputError("quad extraction in the plane: the parameters do not have one finite (u, v) "
                     "per vertex");
  }
  Points flat = Points::Zero(3, mesh.NumVertices());
  flat.topRows(2) = parameters;
  const auto barycentric = [](const TriangleMesh& m, Index f, const Eigen::Vector3d& p)
  {
    const Face& face = m.GetFace(f);
    return ClosestPointBarycentric(p, m.Point(face[0]), m.Point(face[1]), m.Point(face[2]));
  };
  const auto carry = [](const TriangleMesh& to, Index f, const Eigen::Vector3d& w)
  {
    const Face& face = to.GetFace(f);
    return Eigen::Vector3d(
      w[0] * to.Point(face[0]) + w[1] * to.Point(face[1]) + w[2] * to.Point(face[2]));
  };
  ValidateLines(mesh, lines); // on the surface: carried into the plane, any point is on its face
  // One orientation for all faces: a folded map would put two parts of the surface on one point.
  Index positive = 0, negative = 0;
  for (const Face& face : mesh.GetFaces())
  {
    const Eigen::Vector2d e1 = parameters.col(face[1]) - parameters.col(face[0]);
    const Eigen::Vector2d e2 = parameters.col(face[2]) - parameters.col(face[0]);
    const double area = e1.x() * e2.y() - e1.y() * e2.x();
    positive += area > 0;
    negative += area < 0;
  }
  if (positive != mesh.NumFaces() && negative != mesh.NumFaces())
  {
    throw PlaneDomainError("quad extraction in the plane: the map folds or degenerates " +
                           std::to_string(mesh.NumFaces() - std::max(positive, negative)) + " of " +
                           std::to_string(mesh.NumFaces()) + " faces");
  }
  std::unique_ptr<TriangleMesh> planeMesh;
  try
  {
    // The surface's faces as they are: same indices, same corner order.
    planeMesh = std::make_unique<TriangleMesh>(flat, mesh.GetFaces());
  }
  catch (const InputError& e)
  {
    throw PlaneDomainError(std::string("quad extraction in the plane: the map's image is not a "
                                       "valid mesh (") +
                           e.what() + ")");
  }
  const TriangleMesh& plane = *planeMesh;
  std::vector<TracedLine> planeLines = lines;
  for (TracedLine& line : planeLines)
  {
    for (std::size_t i = 0; i < line.Points.size() && !line.Faces.empty(); ++i)
    {
      const Index f = line.Faces[std::min(i, line.Faces.size() - 1)];
      if (f < 0 || f >= mesh.NumFaces())
      {
        break; // ExtractQuadMesh names the defect
      }
      line.Points[i] = carry(plane, f, barycentric(mesh, f, line.Points[i]));
    }
  }
  std::vector<Umbilic> planeUmbilics = umbilics;
  for (Umbilic& u : planeUmbilics)
  {
    if (u.Face >= 0 && u.Face < mesh.NumFaces())
    {
      u.Position = carry(plane, u.Face, barycentric(mesh, u.Face, u.Position));
    }
  }
  QuadExtractionResult result =
    ExtractQuadMesh(plane, planeLines, planeUmbilics, options, progress);
  for (Index v = 0; v < result.Mesh.Coordinates.cols(); ++v)
  {
    const Index f = result.SurfaceFaces[static_cast<std::size_t>(v)];
    result.Mesh.Coordinates.col(v) =
      carry(mesh, f, barycentric(plane, f, result.Mesh.Coordinates.col(v)));
  }
  // The crossing angles on the surface, as ExtractQuadMesh measures them: between the two lines'
  // chords over about an edge around their segments in the vertex's face (the segment nearest
  // the vertex).
  const double edgeLength = mesh.MeanEdgeLength();
  const auto direction = [&](Index lineId, Index f, const Eigen::Vector3d& p)
  {
    const TracedLine& line = lines[static_cast<std::size_t>(lineId)];
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t best = 0;
    for (std::size_t k = 0; k < NumSegments(line); ++k)
    {
      if (line.Faces[std::min(k, line.Faces.size() - 1)] != f)
      {
        continue;
      }
      const Eigen::Vector3d a = LinePoint(line, k), d = LinePoint(line, k + 1) - a;
      const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
      const double distance = (a + t * d - p).norm();
      if (distance < nearest)
      {
        nearest = distance;
        best = k;
      }
    }
    return std::isfinite(nearest) ? WidenedChord(line, best, edgeLength)
                                  : Eigen::Vector3d(Eigen::Vector3d::Zero());
  };
  std::vector<double> angles;
  for (Index v = 0; v < result.Mesh.Coordinates.cols(); ++v)
  {
    const std::size_t i = static_cast<std::size_t>(v);
    const std::array<Index, 2>& through = result.Lines[i];
    if ((result.Kinds[i] != kVertexCrossing && result.Kinds[i] != kVertexEnd) || through[0] < 0 ||
        through[1] < 0)
    {
      continue;
    }
    const Eigen::Vector3d p = result.Mesh.Coordinates.col(v);
    const Eigen::Vector3d d1 = direction(through[0], result.SurfaceFaces[i], p);
    const Eigen::Vector3d d2 = direction(through[1], result.SurfaceFaces[i], p);
    if (d1.squaredNorm() > 0 && d2.squaredNorm() > 0)
    {
      const double angle = Angle(d1, d2);
      angles.push_back(std::min(angle, M_PI - angle) * 180.0 / M_PI);
    }
  }
  std::sort(angles.begin(), angles.end());
  result.MinimumCrossingAngle = angles.empty() ? 0.0 : angles.front();
  result.MedianCrossingAngle = angles.empty() ? 0.0 : angles[angles.size() / 2];
  result.Quality = MeasurePolygonMesh(result.Mesh);
  result.SurfaceArea = mesh.TotalArea();
  result.SurfaceEulerCharacteristic = mesh.EulerCharacteristic();
  result.SurfaceBoundaryLoops = static_cast<Index>(mesh.BoundaryLoops().size());
  return result;
}

} // namespace pqmesh
