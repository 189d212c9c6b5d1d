#include "Mesh/PolygonQuality.h"

#include "Support/Error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace pqmesh
{
namespace
{

double QuadPlanarity(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
  const Eigen::Vector3d& d)
{
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d bd = d - b;
  const double mean = 0.5 * (ac.norm() + bd.norm());
  const Eigen::Vector3d n = ac.cross(bd);
  const double nn = n.norm();
  // Parallel diagonals always lie in one plane.
  if (mean == 0.0 || nn == 0.0)
  {
    return 0.0;
  }
  return std::abs((b - a).dot(n)) / nn / mean;
}

// The q-quantile (0 <= q <= 1) of `values` by the nearest rank (reorders them); 0 if empty.
double Quantile(std::vector<double>& values, double q)
{
  if (values.empty())
  {
    return 0;
  }
  const std::size_t k = std::min(values.size() - 1,
    static_cast<std::size_t>(std::floor(q * static_cast<double>(values.size() - 1) + 0.5)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

Index Find(std::vector<Index>& parent, Index i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

} // namespace

double PolygonPlanarity(const Points& points, Span<Index> corners)
{
  const std::size_t n = corners.size();
  if (n < 4)
  {
    return 0.0;
  }
  double worst = 0.0;
  // A quad has one 4-tuple; an n-gon its n cyclic ones.
  const std::size_t tuples = n == 4 ? 1 : n;
  for (std::size_t i = 0; i < tuples; ++i)
  {
    worst = std::max(worst, QuadPlanarity(points.col(corners[i]), points.col(corners[(i + 1) % n]),
                              points.col(corners[(i + 2) % n]), points.col(corners[(i + 3) % n])));
  }
  return worst;
}

double PolygonAngleDefect(const Points& points, Span<Index> corners)
{
  const std::size_t n = corners.size();
  if (n < 3)
  {
    return 0.0;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector3d p = points.col(corners[i]);
    const Eigen::Vector3d u = points.col(corners[(i + n - 1) % n]) - p;
    const Eigen::Vector3d v = points.col(corners[(i + 1) % n]) - p;
    sum += std::atan2(u.cross(v).norm(), u.dot(v));
  }
  return static_cast<double>(n - 2) * M_PI - sum;
}

Eigen::Vector3d PolygonNormal(const Points& points, Span<Index> corners)
{
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  const std::size_t size = corners.size();
  for (std::size_t i = 1; i + 1 < size; ++i)
  {
    n += (points.col(corners[i]) - points.col(corners[0]))
           .cross(points.col(corners[i + 1]) - points.col(corners[0]));
  }
  return n;
}

double PolygonArea(const Points& points, Span<Index> corners)
{
  const std::size_t n = corners.size();
  if (n < 3)
  {
    return 0.0;
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (Index c : corners)
  {
    centroid += points.col(c);
  }
  centroid /= static_cast<double>(n);
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    area +=
      0.5 *
      (points.col(corners[i]) - centroid).cross(points.col(corners[(i + 1) % n]) - centroid).norm();
  }
  return area;
}

PolygonMeshQuality MeasurePolygonMesh(const PolygonMesh& mesh)
{
  PolygonMeshQuality q;
  const Index nv = mesh.NumPoints();
  const Index nf = mesh.NumPolygons();
  for (Index f = 0; f < nf; ++f)
  {
    for (Index c : mesh.Polygons.Row(f))
    {
      if (c < 0 || c >= nv)
      {
        throw InputError("polygon " + std::to_string(f) + " has corner " + std::to_string(c) +
                         " of " + std::to_string(nv) + " points");
      }
    }
  }
  q.NumFaces = nf;
  q.Planarity.assign(static_cast<std::size_t>(nf), 0.0);
  q.AngleDefect.assign(static_cast<std::size_t>(nf), 0.0);

  std::vector<char> referenced(static_cast<std::size_t>(nv), 0);
  Index polygonsWithFour = 0;
  Index quads = 0;
  double planaritySum = 0.0;
  double defectSum = 0.0;
  for (Index f = 0; f < nf; ++f)
  {
    const Span<Index> corners = mesh.Polygons.Row(f);
    const std::size_t n = corners.size();
    if (q.FaceSizeCounts.size() <= n)
    {
      q.FaceSizeCounts.resize(n + 1, 0);
    }
    ++q.FaceSizeCounts[n];
    quads += n == 4 ? 1 : 0;
    for (Index c : corners)
    {
      referenced[static_cast<std::size_t>(c)] = 1;
    }
    q.Area += PolygonArea(mesh.Coordinates, corners);
    if (n >= 4)
    {
      const double planarity = PolygonPlanarity(mesh.Coordinates, corners);
      const double defect = PolygonAngleDefect(mesh.Coordinates, corners);
      q.Planarity[static_cast<std::size_t>(f)] = planarity;
      q.AngleDefect[static_cast<std::size_t>(f)] = defect;
      q.MaxPlanarity = std::max(q.MaxPlanarity, planarity);
      q.MaxAbsAngleDefect = std::max(q.MaxAbsAngleDefect, std::abs(defect));
      planaritySum += planarity;
      defectSum += std::abs(defect);
      ++polygonsWithFour;
    }
    else if (n == 3)
    {
      q.AngleDefect[static_cast<std::size_t>(f)] = PolygonAngleDefect(mesh.Coordinates, corners);
    }
  }
  if (polygonsWithFour > 0)
  {
    q.MeanPlanarity = planaritySum / static_cast<double>(polygonsWithFour);
    q.MeanAbsAngleDefect = defectSum / static_cast<double>(polygonsWithFour);
  }
  q.QuadFraction = nf > 0 ? static_cast<double>(quads) / static_cast<double>(nf) : 0.0;

  // Corner angles, edge ratios and the spread of the face areas.
  q.MinimumCornerAngle.assign(static_cast<std::size_t>(nf), 0.0);
  q.EdgeRatio.assign(static_cast<std::size_t>(nf), 0.0);
  std::vector<double> angles, areas;
  angles.reserve(mesh.Polygons.Values.size());
  areas.reserve(static_cast<std::size_t>(nf));
  for (Index f = 0; f < nf; ++f)
  {
    const Span<Index> corners = mesh.Polygons.Row(f);
    const std::size_t n = corners.size();
    double smallest = M_PI, shortest = std::numeric_limits<double>::infinity(), longest = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      const Eigen::Vector3d c = mesh.Coordinates.col(corners[i]);
      const Eigen::Vector3d toPrevious = mesh.Coordinates.col(corners[(i + n - 1) % n]) - c;
      const Eigen::Vector3d toNext = mesh.Coordinates.col(corners[(i + 1) % n]) - c;
      const double length = toNext.norm();
      shortest = std::min(shortest, length);
      longest = std::max(longest, length);
      const double angle = toPrevious.norm() > 0 && length > 0
                             ? std::atan2(toPrevious.cross(toNext).norm(), toPrevious.dot(toNext))
                             : 0.0;
      angles.push_back(angle);
      smallest = std::min(smallest, angle);
    }
    q.MinimumCornerAngle[static_cast<std::size_t>(f)] = n > 0 ? smallest : 0.0;
    q.EdgeRatio[static_cast<std::size_t>(f)] =
      shortest > 0 ? longest / shortest : std::numeric_limits<double>::infinity();
    q.MaxEdgeRatio = std::max(q.MaxEdgeRatio, q.EdgeRatio[static_cast<std::size_t>(f)]);
    areas.push_back(PolygonArea(mesh.Coordinates, corners));
  }
  if (!angles.empty())
  {
    q.MinCornerAngle = *std::min_element(angles.begin(), angles.end());
    q.CornerAngleP1 = Quantile(angles, 0.01);
  }
  if (!areas.empty())
  {
    const double p5 = Quantile(areas, 0.05);
    const double p95 = Quantile(areas, 0.95);
    q.AreaSpread = p5 > 0 ? p95 / p5 : std::numeric_limits<double>::infinity();
  }
  q.NumVertices = static_cast<Index>(std::count(referenced.begin(), referenced.end(), 1));

  // Edge uses: (smaller, larger, forward?) sorted, so that each edge's uses are adjacent.
  struct Use
  {
    Index A, B;
    bool Forward;
    bool operator<(const Use& o) const { return A != o.A ? A < o.A : B < o.B; }
  };
  std::vector<Use> uses;
  uses.reserve(mesh.Polygons.Values.size());
  for (Index f = 0; f < nf; ++f)
  {
    const Span<Index> corners = mesh.Polygons.Row(f);
    for (std::size_t i = 0; i < corners.size(); ++i)
    {
      const Index a = corners[i];
      const Index b = corners[(i + 1) % corners.size()];
      uses.push_back({ std::min(a, b), std::max(a, b), a < b });
    }
  }
  std::sort(uses.begin(), uses.end());
  std::vector<Index> boundaryParent(static_cast<std::size_t>(nv));
  std::iota(boundaryParent.begin(), boundaryParent.end(), 0);
  std::vector<char> onBoundary(static_cast<std::size_t>(nv), 0);
  std::vector<Index> degree(static_cast<std::size_t>(nv), 0);
  for (std::size_t i = 0; i < uses.size();)
  {
    std::size_t j = i;
    while (j < uses.size() && uses[j].A == uses[i].A && uses[j].B == uses[i].B)
    {
      ++j;
    }
    const std::size_t count = j - i;
    ++q.NumEdges;
    ++degree[static_cast<std::size_t>(uses[i].A)];
    ++degree[static_cast<std::size_t>(uses[i].B)];
    if (count > 2)
    {
      ++q.NumNonManifoldEdges;
    }
    else if (count == 2 && uses[i].Forward == uses[i + 1].Forward)
    {
      ++q.NumMisorientedEdges;
    }
    else if (count == 1)
    {
      onBoundary[static_cast<std::size_t>(uses[i].A)] = 1;
      onBoundary[static_cast<std::size_t>(uses[i].B)] = 1;
      const Index ra = Find(boundaryParent, uses[i].A);
      const Index rb = Find(boundaryParent, uses[i].B);
      if (ra != rb)
      {
        boundaryParent[static_cast<std::size_t>(ra)] = rb;
      }
    }
    i = j;
  }
  for (Index v = 0; v < nv; ++v)
  {
    if (onBoundary[static_cast<std::size_t>(v)] && Find(boundaryParent, v) == v)
    {
      ++q.NumBoundaryLoops;
    }
    if (referenced[static_cast<std::size_t>(v)] && !onBoundary[static_cast<std::size_t>(v)])
    {
      const std::size_t k = static_cast<std::size_t>(degree[static_cast<std::size_t>(v)]);
      if (q.ValenceCounts.size() <= k)
      {
        q.ValenceCounts.resize(k + 1, 0);
      }
      ++q.ValenceCounts[k];
    }
  }
  for (std::size_t k = 0; k < q.ValenceCounts.size(); ++k)
  {
    q.NumIrregularVertices += k == 4 ? 0 : q.ValenceCounts[k];
  }
  q.EulerCharacteristic = static_cast<int>(q.NumVertices - q.NumEdges + q.NumFaces);

  // Vertex fans: the corners at a vertex are joined when they share a neighbouring vertex (an
  // edge); a manifold vertex has one group.
  struct Corner
  {
    Index Vertex, Previous, Next;
  };
  std::vector<Corner> corners;
  corners.reserve(mesh.Polygons.Values.size());
  for (Index f = 0; f < nf; ++f)
  {
    const Span<Index> row = mesh.Polygons.Row(f);
    const std::size_t n = row.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      corners.push_back({ row[i], row[(i + n - 1) % n], row[(i + 1) % n] });
    }
  }
  std::sort(corners.begin(), corners.end(),
    [](const Corner& a, const Corner& b) { return a.Vertex < b.Vertex; });
  std::vector<Index> parent;
  std::vector<std::array<Index, 2>> pairs;
  for (std::size_t i = 0; i < corners.size();)
  {
    std::size_t j = i;
    while (j < corners.size() && corners[j].Vertex == corners[i].Vertex)
    {
      ++j;
    }
    const Index count = static_cast<Index>(j - i);
    parent.resize(static_cast<std::size_t>(count));
    std::iota(parent.begin(), parent.end(), 0);
    // (neighbour, corner) pairs sorted: corners sharing a neighbour become adjacent.
    pairs.clear();
    for (Index a = 0; a < count; ++a)
    {
      const Corner& c = corners[i + static_cast<std::size_t>(a)];
      pairs.push_back({ c.Previous, a });
      pairs.push_back({ c.Next, a });
    }
    std::sort(pairs.begin(), pairs.end());
    for (std::size_t k = 1; k < pairs.size(); ++k)
    {
      if (pairs[k][0] == pairs[k - 1][0])
      {
        const Index ra = Find(parent, pairs[k][1]);
        const Index rb = Find(parent, pairs[k - 1][1]);
        if (ra != rb)
        {
          parent[static_cast<std::size_t>(ra)] = rb;
        }
      }
    }
    Index groups = 0;
    for (Index a = 0; a < count; ++a)
    {
      groups += Find(parent, a) == a ? 1 : 0;
    }
    q.NumNonManifoldVertices += groups > 1 ? 1 : 0;
    i = j;
  }
  return q;
}

} // namespace pqmesh
