#include "RingMesher.h"

#include "Random.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>

namespace pqmesh
{

namespace
{

constexpr int kThetaSamples = 256;
constexpr int kTSamples = 256;
constexpr double kTwoPi = 2.0 * M_PI;

// Inverts a monotone table (x[i] increasing, y given) at value `x`: linear interpolation.
double Invert(const std::vector<double>& x, const std::vector<double>& y, double value)
{
  if (value <= x.front())
  {
    return y.front();
  }
  if (value >= x.back())
  {
    return y.back();
  }
  const auto it = std::upper_bound(x.begin(), x.end(), value);
  const std::size_t i = static_cast<std::size_t>(it - x.begin());
  const double w = (value - x[i - 1]) / std::max(x[i] - x[i - 1], 1e-300);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

struct Ring
{
  std::vector<Index> Vertices;
  std::vector<double> Theta; // increasing, in [Theta[0], Theta[0] + 2 pi)
};

// Meridian arc-length tables: for each theta sample, t as a function of the arc fraction.
class Meridians
{
public:
  explicit Meridians(const RingSurface& surface)
  {
    const std::vector<double> tGrid = Grid(kTSamples + 1, 1.0);
    Fractions.resize(kThetaSamples);
    Lengths.resize(kThetaSamples);
    for (int j = 0; j < kThetaSamples; ++j)
    {
      const double theta = kTwoPi * j / kThetaSamples;
      std::vector<double> arc(kTSamples + 1, 0.0);
      Eigen::Vector3d previous = surface.Point(0.0, theta);
      for (int i = 1; i <= kTSamples; ++i)
      {
        const Eigen::Vector3d p = surface.Point(tGrid[i], theta);
        arc[i] = arc[i - 1] + (p - previous).norm();
        previous = p;
      }
      Lengths[j] = arc.back();
      for (double& a : arc)
      {
        a /= std::max(Lengths[j], 1e-300);
      }
      Fractions[j] = std::move(arc);
    }
    TGrid = tGrid;
  }

  double MeanLength() const
  {
    double sum = 0;
    for (double l : Lengths)
    {
      sum += l;
    }
    return sum / kThetaSamples;
  }

  // t at arc fraction `tau` of the meridian through `theta` (linear in theta between samples).
  double T(double tau, double theta) const
  {
    const double s = theta / kTwoPi * kThetaSamples;
    const double base = std::floor(s);
    const int j0 = static_cast<int>(base) % kThetaSamples;
    const int j1 = (j0 + 1) % kThetaSamples;
    const double w = s - base;
    const double t0 = Invert(Fractions[(j0 + kThetaSamples) % kThetaSamples], TGrid, tau);
    const double t1 = Invert(Fractions[j1], TGrid, tau);
    return (1 - w) * t0 + w * t1;
  }

  static std::vector<double> Grid(int n, double end)
  {
    std::vector<double> g(n);
    for (int i = 0; i < n; ++i)
    {
      g[i] = end * i / (n - 1);
    }
    return g;
  }

private:
  std::vector<std::vector<double>> Fractions;
  std::vector<double> Lengths;
  std::vector<double> TGrid;
};

double WrapAngle(double theta)
{
  theta = std::fmod(theta, kTwoPi);
  return theta < 0 ? theta + kTwoPi : theta;
}

// Zips ring `a` (smaller t) to ring `b` (larger t): |a| + |b| triangles, advancing along
// whichever ring's next point comes first in theta. A one-point ring makes a fan.
void Zip(const Ring& a, const Ring& b, std::vector<Face>& faces)
{
  const std::size_t na = a.Vertices.size();
  const std::size_t nb = b.Vertices.size();
  if (na == 1 || nb == 1)
  {
    const Ring& ring = na == 1 ? b : a;
    const Index apex = na == 1 ? a.Vertices[0] : b.Vertices[0];
    const std::size_t n = ring.Vertices.size();
    for (std::size_t k = 0; k < n; ++k)
    {
      const Index v0 = ring.Vertices[k];
      const Index v1 = ring.Vertices[(k + 1) % n];
      faces.push_back(na == 1 ? Face{ apex, v0, v1 } : Face{ v0, apex, v1 });
    }
    return;
  }
  // Start b at its point closest in angle to a's first point, unwrapped to increase from there.
  std::size_t start = 0;
  double best = 1e300;
  for (std::size_t k = 0; k < nb; ++k)
  {
    const double d = std::abs(std::remainder(b.Theta[k] - a.Theta[0], kTwoPi));
    if (d < best)
    {
      best = d;
      start = k;
    }
  }
  auto thetaA = [&](std::size_t i)
  { return a.Theta[0] + WrapAngle(a.Theta[i % na] - a.Theta[0]) + (i >= na ? kTwoPi : 0.0); };
  const double b0 = a.Theta[0] + std::remainder(b.Theta[start] - a.Theta[0], kTwoPi);
  auto thetaB = [&](std::size_t j)
  { return b0 + WrapAngle(b.Theta[(start + j) % nb] - b.Theta[start]) + (j >= nb ? kTwoPi : 0.0); };
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < na || j < nb)
  {
    const Index ai = a.Vertices[i % na];
    const Index bj = b.Vertices[(start + j) % nb];
    if (i < na && (j == nb || thetaA(i + 1) < thetaB(j + 1)))
    {
      faces.push_back({ ai, bj, a.Vertices[(i + 1) % na] });
      ++i;
    }
    else
    {
      faces.push_back({ ai, bj, b.Vertices[(start + j + 1) % nb] });
      ++j;
    }
  }
}

std::uint64_t EdgeKey(Index a, Index b)
{
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

double Angle(const Eigen::Vector3d& u, const Eigen::Vector3d& v)
{
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

} // namespace

GeneratedMesh MeshRingSurface(const RingSurface& surface, const RingMeshOptions& options)
{
  const double h = options.EdgeLength;
  Random random(options.Seed);
  const Meridians meridians(surface);
  const int intervals = std::max(2, static_cast<int>(std::lround(meridians.MeanLength() / h)));
  const int numRings = surface.PeriodicInT ? intervals : intervals + 1;

  std::vector<Eigen::Vector3d> points;
  std::vector<Ring> rings(numRings);
  const double jitter = std::clamp(options.Jitter, 0.0, 0.95);
  for (int k = 0; k < numRings; ++k)
  {
    const bool first = k == 0 && !surface.PeriodicInT;
    const bool last = k == numRings - 1 && !surface.PeriodicInT;
    const double tau = static_cast<double>(k) / intervals;
    Ring& ring = rings[k];
    if ((first && surface.StartsAtPoint) || (last && surface.EndsAtPoint))
    {
      ring.Vertices.push_back(static_cast<Index>(points.size()));
      ring.Theta.push_back(0.0);
      points.push_back(surface.Point(first ? 0.0 : 1.0, 0.0));
      continue;
    }
    // Arc length along the ring, to space its points evenly in 3D.
    std::vector<double> arc(kThetaSamples + 1, 0.0);
    std::vector<double> thetas = Meridians::Grid(kThetaSamples + 1, kTwoPi);
    Eigen::Vector3d previous = surface.Point(meridians.T(tau, 0.0), 0.0);
    for (int j = 1; j <= kThetaSamples; ++j)
    {
      const double theta = thetas[j];
      const Eigen::Vector3d p = surface.Point(meridians.T(tau, WrapAngle(theta)), theta);
      arc[j] = arc[j - 1] + (p - previous).norm();
      previous = p;
    }
    const int n = std::max(3, static_cast<int>(std::lround(arc.back() / h)));
    const double offset = random.Uniform();
    for (int i = 0; i < n; ++i)
    {
      const double along = (i + offset + jitter * random.Uniform(-0.5, 0.5)) / n;
      const double theta = Invert(arc, thetas, (along - std::floor(along)) * arc.back());
      // Boundary rings stay on the boundary; interior rings also move across.
      const bool boundary = first || last;
      const double across = boundary ? tau : tau + jitter * random.Uniform(-0.5, 0.5) / intervals;
      ring.Vertices.push_back(static_cast<Index>(points.size()));
      ring.Theta.push_back(theta);
      points.push_back(surface.Point(meridians.T(std::clamp(across, 0.0, 1.0), theta), theta));
    }
    // Keep the ring ordered by theta, starting from its smallest angle.
    std::vector<std::size_t> order(n);
    for (int i = 0; i < n; ++i)
    {
      order[i] = static_cast<std::size_t>(i);
    }
    std::sort(order.begin(), order.end(),
      [&](std::size_t x, std::size_t y) { return ring.Theta[x] < ring.Theta[y]; });
    Ring sorted;
    for (std::size_t i : order)
    {
      sorted.Vertices.push_back(ring.Vertices[i]);
      sorted.Theta.push_back(ring.Theta[i]);
    }
    ring = std::move(sorted);
  }

  GeneratedMesh mesh;
  for (int k = 0; k + 1 < numRings; ++k)
  {
    Zip(rings[k], rings[k + 1], mesh.Faces);
  }
  if (surface.PeriodicInT)
  {
    Zip(rings[numRings - 1], rings[0], mesh.Faces);
  }
  mesh.Coordinates.resize(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    mesh.Coordinates.col(static_cast<Eigen::Index>(i)) = points[i];
  }
  if (options.DelaunayFlips)
  {
    FlipToDelaunay(mesh.Coordinates, mesh.Faces);
  }
  return mesh;
}

std::size_t FlipToDelaunay(const Points& points, std::vector<Face>& faces)
{
  // Each undirected edge -> the faces on its two sides (kInvalidIndex on the boundary).
  std::unordered_map<std::uint64_t, std::array<Index, 2>> sides;
  sides.reserve(3 * faces.size());
  for (Index f = 0; f < static_cast<Index>(faces.size()); ++f)
  {
    for (int i = 0; i < 3; ++i)
    {
      auto [it, inserted] = sides.try_emplace(
        EdgeKey(faces[f][i], faces[f][(i + 1) % 3]), std::array<Index, 2>{ f, kInvalidIndex });
      if (!inserted)
      {
        it->second[1] = f;
      }
    }
  }
  auto replace = [&](Index a, Index b, Index from, Index to)
  {
    auto& s = sides.at(EdgeKey(a, b));
    (s[0] == from ? s[0] : s[1]) = to;
  };
  auto normal = [&](const Face& t)
  {
    return (points.col(t[1]) - points.col(t[0]))
      .cross(points.col(t[2]) - points.col(t[0]))
      .normalized();
  };

  std::deque<std::uint64_t> queue;
  for (Index f = 0; f < static_cast<Index>(faces.size()); ++f)
  {
    for (int i = 0; i < 3; ++i)
    {
      const Index a = faces[f][i];
      const Index b = faces[f][(i + 1) % 3];
      if (a < b)
      {
        queue.push_back(EdgeKey(a, b));
      }
    }
  }
  std::size_t flips = 0;
  const std::size_t maxFlips = 50 * faces.size();
  while (!queue.empty() && flips < maxFlips)
  {
    const std::uint64_t key = queue.front();
    queue.pop_front();
    const auto found = sides.find(key);
    if (found == sides.end() || found->second[1] == kInvalidIndex)
    {
      continue;
    }
    const Index f1 = found->second[0];
    const Index f2 = found->second[1];
    // Rotate so that f1 = (a, b, c) and f2 = (b, a, d).
    const Index u = static_cast<Index>(key >> 32);
    const Index w = static_cast<Index>(key & 0xffffffffu);
    int i1 = 0;
    while (!((faces[f1][i1] == u && faces[f1][(i1 + 1) % 3] == w) ||
             (faces[f1][i1] == w && faces[f1][(i1 + 1) % 3] == u)))
    {
      ++i1;
    }
    const Index a = faces[f1][i1];
    const Index b = faces[f1][(i1 + 1) % 3];
    const Index c = faces[f1][(i1 + 2) % 3];
    const Index d = faces[f2][0] != a && faces[f2][0] != b
                      ? faces[f2][0]
                      : (faces[f2][1] != a && faces[f2][1] != b ? faces[f2][1] : faces[f2][2]);
    if (c == d || sides.count(EdgeKey(c, d)))
    {
      continue;
    }
    const Eigen::Vector3d pa = points.col(a), pb = points.col(b), pc = points.col(c),
                          pd = points.col(d);
    if (Angle(pa - pc, pb - pc) + Angle(pa - pd, pb - pd) <= M_PI + 1e-10)
    {
      continue;
    }
    const Face n1{ a, d, c };
    const Face n2{ d, b, c };
    const Eigen::Vector3d before = (normal(faces[f1]) + normal(faces[f2])).normalized();
    const Eigen::Vector3d after1 = normal(n1);
    const Eigen::Vector3d after2 = normal(n2);
    if (!(after1.dot(before) > 0.5 && after2.dot(before) > 0.5))
    {
      continue;
    }
    faces[f1] = n1;
    faces[f2] = n2;
    sides.erase(found);
    sides.emplace(EdgeKey(c, d), std::array<Index, 2>{ f1, f2 });
    replace(a, d, f2, f1);
    replace(b, c, f1, f2);
    for (const auto& [x, y] :
      { std::pair{ a, d }, std::pair{ d, b }, std::pair{ b, c }, std::pair{ c, a } })
    {
      queue.push_back(EdgeKey(x, y));
    }
    ++flips;
  }
  return flips;
}

} // namespace pqmesh
