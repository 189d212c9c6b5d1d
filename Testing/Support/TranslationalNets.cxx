#include "TranslationalNets.h"

#include <cmath>
#include <random>
#include <vector>

namespace pqmesh
{
namespace testing
{

HeightSample TranslationalHeight(double x, double y)
{
  HeightSample s;
  s.Value = 0.3 * std::sin(1.3 * x) + 0.15 * y * y;
  s.Gradient = { 0.39 * std::cos(1.3 * x), 0.3 * y };
  s.Hessian << -0.507 * std::sin(1.3 * x), 0, 0, 0.3;
  return s;
}

PolygonMesh TranslationalNet(int rows, int columns, std::uint64_t seed)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  auto spacing = [&](int n)
  {
    std::vector<double> t(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
    {
      const double inner = (i == 0 || i == n - 1) ? 0.0 : jitter(random);
      t[static_cast<std::size_t>(i)] = -1.0 + 2.0 * (i + inner) / (n - 1);
    }
    return t;
  };
  const std::vector<double> xs = spacing(columns);
  const std::vector<double> ys = spacing(rows);
  PolygonMesh mesh;
  mesh.Coordinates.resize(3, static_cast<Index>(rows) * columns);
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const double x = xs[static_cast<std::size_t>(i)];
      const double y = ys[static_cast<std::size_t>(j)];
      mesh.Coordinates.col(j * columns + i) << x, y, TranslationalHeight(x, y).Value;
    }
  }
  for (int j = 0; j + 1 < rows; ++j)
  {
    for (int i = 0; i + 1 < columns; ++i)
    {
      const Index a = j * columns + i;
      for (Index v : { a, a + 1, a + 1 + columns, a + columns })
      {
        mesh.Polygons.Values.push_back(v);
      }
      mesh.Polygons.Offsets.push_back(static_cast<Index>(mesh.Polygons.Values.size()));
    }
  }
  return mesh;
}

TriangleMesh TranslationalReference(int vertices, std::uint64_t seed)
{
  StarDomain domain;
  domain.RadiusX = domain.RadiusY = 1.6;
  const auto surface = MakeHeightField("translational", TranslationalHeight, domain);
  const GeneratedMesh generated = surface->Mesh(vertices, seed);
  return TriangleMesh(generated.Coordinates, generated.Faces);
}

void AddCoordinateNoise(PolygonMesh& mesh, double sigma, std::uint64_t seed)
{
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (Index v = 0; v < mesh.NumPoints(); ++v)
  {
    mesh.Coordinates.col(v) += Eigen::Vector3d(noise(random), noise(random), noise(random));
  }
}

} // namespace testing
} // namespace pqmesh
