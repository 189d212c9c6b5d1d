#include "LineReport.h"

#include "Mesh/PointIndex.h"
#include "Mesh/TriangleGeometry.h"
#include "Umbilics/UmbilicDetection.h"

#include <cmath>
#include <map>
#include <sstream>

namespace pqmesh
{
namespace testing
{

LineTracingResult Trace(const TriangleMesh& mesh, const CurvatureField& field,
  const LineTracingOptions& options, const std::vector<UserSeed>& seeds,
  std::vector<Umbilic>* umbilics)
{
  const PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
    field.Directions2, field.Valid };
  const UmbilicResult detected = DetectUmbilics(mesh, view);
  if (umbilics)
  {
    *umbilics = detected.Umbilics;
  }
  return TraceCurvatureLines(mesh, view, view, detected.Umbilics, options, seeds);
}

std::string Describe(const LineTracingResult& result)
{
  std::ostringstream out;
  int closed = 0;
  std::map<int, int> ends;
  for (const TracedLine& line : result.Lines)
  {
    closed += line.Closed;
    ++ends[line.StartTermination];
    ++ends[line.EndTermination];
  }
  out << result.NumLines[0] << " + " << result.NumLines[1] << " lines (" << closed << " closed), "
      << result.NumRejected << " rejected, " << result.NumSeedsTried << " seeds tried, uncovered "
      << 100 * result.UncoveredFraction[0] << "% / " << 100 * result.UncoveredFraction[1]
      << "%, spacing " << result.MinimumSpacing << " .. " << result.MaximumSpacing << ", ends:";
  for (const auto& [code, count] : ends)
  {
    out << " " << code << "x" << count;
  }
  return out.str();
}

namespace
{
struct Segment
{
  Eigen::Vector3d A, B;
  std::size_t Line;
  std::size_t Index;
};

// Proper crossing of two segments of one plane (the face's), in its 2D projection.
bool Cross(const Segment& s, const Segment& t, const Eigen::Vector3d& normal)
{
  Eigen::Vector3d u, v;
  TangentFrame(normal, u, v);
  const auto p = [&](const Eigen::Vector3d& q) { return Eigen::Vector2d(q.dot(u), q.dot(v)); };
  const Eigen::Vector2d a = p(s.A), b = p(s.B), c = p(t.A), d = p(t.B);
  const auto orient =
    [](const Eigen::Vector2d& o, const Eigen::Vector2d& x, const Eigen::Vector2d& y)
  {
    const Eigen::Vector2d e = x - o, f = y - o;
    return e.x() * f.y() - e.y() * f.x();
  };
  const double scale = std::max((b - a).squaredNorm(), (d - c).squaredNorm());
  const double tol = 1e-9 * scale;
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > tol && o2 < -tol) || (o1 < -tol && o2 > tol)) &&
         ((o3 > tol && o4 < -tol) || (o3 < -tol && o4 > tol));
}
} // namespace

int CountSameFamilyCrossings(const TriangleMesh& mesh, const LineTracingResult& result)
{
  int crossings = 0;
  for (int family = 1; family <= 2; ++family)
  {
    std::map<Index, std::vector<Segment>> byFace;
    for (std::size_t l = 0; l < result.Lines.size(); ++l)
    {
      const TracedLine& line = result.Lines[l];
      if (line.Family != family)
      {
        continue;
      }
      const std::size_t n = line.Points.size();
      const std::size_t segments = line.Closed ? n : n - 1;
      for (std::size_t i = 0; i < segments; ++i)
      {
        byFace[line.Faces[i]].push_back({ line.Points[i], line.Points[(i + 1) % n], l, i });
      }
    }
    for (const auto& [face, segments] : byFace)
    {
      const Eigen::Vector3d normal = mesh.FaceNormal(face);
      for (std::size_t i = 0; i < segments.size(); ++i)
      {
        for (std::size_t j = i + 1; j < segments.size(); ++j)
        {
          const Segment& s = segments[i];
          const Segment& t = segments[j];
          if (s.Line == t.Line &&
              (s.Index + 1 == t.Index || t.Index + 1 == s.Index || s.Index == t.Index))
          {
            continue;
          }
          crossings += Cross(s, t, normal);
        }
      }
    }
  }
  return crossings;
}

double LargestDistanceFromFaces(const TriangleMesh& mesh, const LineTracingResult& result)
{
  double largest = 0;
  for (const TracedLine& line : result.Lines)
  {
    for (std::size_t i = 0; i < line.Points.size(); ++i)
    {
      const Face& face = mesh.GetFace(line.Faces[i]);
      const Eigen::Vector3d lambda = ClosestPointBarycentric(
        line.Points[i], mesh.Point(face[0]), mesh.Point(face[1]), mesh.Point(face[2]));
      const Eigen::Vector3d on = lambda[0] * mesh.Point(face[0]) + lambda[1] * mesh.Point(face[1]) +
                                 lambda[2] * mesh.Point(face[2]);
      largest = std::max(largest, (on - line.Points[i]).norm());
    }
  }
  return largest;
}

void NeighbourSpacing(
  const LineTracingResult& result, int family, double cutoff, double& mean, double& deviation)
{
  std::vector<Index> owner;
  std::vector<Eigen::Vector3d> all, tangents;
  for (std::size_t l = 0; l < result.Lines.size(); ++l)
  {
    const TracedLine& line = result.Lines[l];
    if (line.Family != family || line.Points.size() < 2)
    {
      continue;
    }
    const std::size_t n = line.Points.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      all.push_back(line.Points[i]);
      owner.push_back(static_cast<Index>(l));
      const std::size_t before = i > 0 ? i - 1 : (line.Closed ? n - 1 : 0);
      const std::size_t after = i + 1 < n ? i + 1 : (line.Closed ? 0 : n - 1);
      tangents.push_back((line.Points[after] - line.Points[before]).normalized());
    }
  }
  Points where(3, static_cast<Index>(all.size()));
  for (std::size_t i = 0; i < all.size(); ++i)
  {
    where.col(static_cast<Index>(i)) = all[i];
  }
  const PointIndex index(where);
  double sum = 0, squares = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < all.size(); ++i)
  {
    for (const Neighbor& n : index.WithinRadius(all[i], cutoff))
    {
      const Eigen::Vector3d offset = all[static_cast<std::size_t>(n.Id)] - all[i];
      // A neighbour beside the line (at least 60° off its tangent), not one ahead of it.
      if (owner[static_cast<std::size_t>(n.Id)] != owner[i] &&
          std::abs(offset.dot(tangents[i])) <= 0.5 * offset.norm())
      {
        sum += n.Distance;
        squares += n.Distance * n.Distance;
        ++count;
        break;
      }
    }
  }
  mean = count ? sum / static_cast<double>(count) : 0.0;
  deviation =
    count ? std::sqrt(std::max(0.0, squares / static_cast<double>(count) - mean * mean)) : 0.0;
}

} // namespace testing
} // namespace pqmesh
