#include "Quads/QuadExtraction.h"

#include "Mesh/PointIndex.h"
#include "Mesh/TriangleGeometry.h"
#include "Quads/PolygonCutting.h"
#include "Quads/QuadNetwork.h"
#include "Support/Error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <tuple>

namespace pqmesh
{
namespace quads
{

double Angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

std::array<Eigen::Vector3d, 2> TangentBasis(const Eigen::Vector3d& n)
{
  const Eigen::Vector3d helper =
    std::abs(n.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d t1 = n.cross(helper).normalized();
  return { t1, n.cross(t1) };
}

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

Eigen::Vector3d PolygonNormal(const std::vector<Eigen::Vector3d>& corners)
{
  // Over edge vectors from the first corner (Mesh/PolygonQuality.h's PolygonNormal).
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i + 1 < corners.size(); ++i)
  {
    n += (corners[i] - corners[0]).cross(corners[i + 1] - corners[0]);
  }
  return n;
}

bool ContainsProjected(
  const std::vector<Eigen::Vector3d>& corners, const Eigen::Vector3d& p, const Eigen::Vector3d& n)
{
  const auto basis = TangentBasis(n);
  std::vector<Eigen::Vector2d> flat(corners.size());
  const Eigen::Vector3d& origin = corners.front(); // local coordinates keep the digits
  for (std::size_t i = 0; i < corners.size(); ++i)
  {
    const Eigen::Vector3d c = corners[i] - origin;
    flat[i] = Eigen::Vector2d(c.dot(basis[0]), c.dot(basis[1]));
  }
  const Eigen::Vector3d q = p - origin;
  return Inside2(flat, Eigen::Vector2d(q.dot(basis[0]), q.dot(basis[1])));
}

std::size_t NumSegments(const TracedLine& line)
{
  return line.Closed ? line.Points.size() : line.Points.size() - 1;
}

Eigen::Vector3d LinePoint(const TracedLine& line, std::size_t i)
{
  return line.Points[i % line.Points.size()];
}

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

QuadExtractionResult Extractor::Run()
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

void Extractor::Finish(QuadExtractionResult& result)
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
    result.Mesh.Polygons.Offsets.push_back(static_cast<Index>(result.Mesh.Polygons.Values.size()));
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

} // namespace quads

using quads::Extractor;

QuadExtractionResult ExtractQuadMeshOnSurface(const TriangleMesh& mesh,
  const std::vector<TracedLine>& lines, const std::vector<Umbilic>& umbilics,
  const QuadExtractionOptions& options, const ProgressCallback& progress)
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

QuadExtractionResult ExtractQuadMesh(const TriangleMesh& mesh, const std::vector<TracedLine>& lines,
  const std::vector<Umbilic>& umbilics, const QuadExtractionOptions& options,
  const ProgressCallback& progress, const Eigen::Matrix2Xd* parameters)
{
  const bool tracedInPlane = std::any_of(
    lines.begin(), lines.end(), [](const TracedLine& line) { return !line.Parameters.empty(); });
  const bool inPlane = options.Domain == Domain::Conformal ||
                       (options.Domain == Domain::Automatic && (parameters || tracedInPlane));
  std::string fallback;
  if (inPlane)
  {
    DomainMap map = ResolveConformalMap(mesh, parameters);
    if (map.Parameters.size() > 0)
    {
      try
      {
        QuadExtractionResult result =
          ExtractQuadMeshInPlane(mesh, map.Parameters, lines, umbilics, options, progress);
        result.MapSolved = map.Solved;
        return result;
      }
      catch (const PlaneDomainError& e)
      {
        fallback = e.what(); // a folded map: on the surface instead
      }
    }
    else
    {
      fallback = map.Fallback;
    }
  }
  QuadExtractionResult result = ExtractQuadMeshOnSurface(mesh, lines, umbilics, options, progress);
  result.DomainFallback = fallback;
  return result;
}

} // namespace pqmesh
