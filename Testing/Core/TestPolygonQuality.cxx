// What a fabricator sees of a polygon mesh (Mesh/PolygonQuality.h): corner angles, edge ratios,
// the spread of panel sizes and the irregular vertices, on meshes whose figures are known.
#include "Mesh/PolygonQuality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pqmesh
{
namespace
{

constexpr double kDegree = M_PI / 180;

/// Polygons of the given sizes from their corners in order.
CompressedRows Polygons(const std::vector<Index>& sizes, const std::vector<Index>& corners)
{
  CompressedRows rows;
  rows.Values = corners;
  for (Index size : sizes)
  {
    rows.Offsets.push_back(rows.Offsets.back() + size);
  }
  return rows;
}

/// An n x n grid of parallelograms with sides a (along x) and b at the angle `angle` to it.
PolygonMesh Parallelograms(int n, double a, double b, double angle)
{
  PolygonMesh mesh;
  mesh.Coordinates.resize(3, (n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      mesh.Coordinates.col(j * (n + 1) + i) << i * a + j * b * std::cos(angle),
        j * b * std::sin(angle), 0;
    }
  }
  std::vector<Index> sizes, corners;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const Index v = j * (n + 1) + i;
      corners.insert(corners.end(), { v, v + 1, v + n + 2, v + n + 1 });
      sizes.push_back(4);
    }
  }
  mesh.Polygons = Polygons(sizes, corners);
  return mesh;
}

TEST(PolygonQuality, SquaresAreIdeal)
{
  const PolygonMeshQuality q = MeasurePolygonMesh(Parallelograms(6, 1, 1, M_PI / 2));
  EXPECT_NEAR(q.MinCornerAngle, M_PI / 2, 1e-12);
  EXPECT_NEAR(q.CornerAngleP1, M_PI / 2, 1e-12);
  EXPECT_NEAR(q.MaxEdgeRatio, 1, 1e-12);
  EXPECT_NEAR(q.AreaSpread, 1, 1e-12);
  EXPECT_EQ(q.NumIrregularVertices, 0);
  ASSERT_EQ(q.MinimumCornerAngle.size(), 36u);
  ASSERT_EQ(q.EdgeRatio.size(), 36u);
}

TEST(PolygonQuality, ParallelogramsShowTheirAngleAndSides)
{
  const PolygonMeshQuality q = MeasurePolygonMesh(Parallelograms(5, 2, 1, 40 * kDegree));
  EXPECT_NEAR(q.MinCornerAngle, 40 * kDegree, 1e-12);
  EXPECT_NEAR(q.CornerAngleP1, 40 * kDegree, 1e-12); // half the corners are 40°
  for (double angle : q.MinimumCornerAngle)
  {
    EXPECT_NEAR(angle, 40 * kDegree, 1e-12);
  }
  EXPECT_NEAR(q.MaxEdgeRatio, 2, 1e-12);
  EXPECT_NEAR(q.AreaSpread, 1, 1e-12);
}

TEST(PolygonQuality, OnePulledVertexIsSeen)
{
  // 10 x 10 unit squares; vertex (5, 5) pulled to (5.9, 5), 0.1 from (6, 5): the four faces
  // around it get corners of atan(1 / 0.9) = 48.0° and the two on its right an edge of 0.1
  // against one of hypot(0.9, 1).
  PolygonMesh mesh = Parallelograms(10, 1, 1, M_PI / 2);
  mesh.Coordinates.col(5 * 11 + 5).x() += 0.9;
  const PolygonMeshQuality q = MeasurePolygonMesh(mesh);
  EXPECT_NEAR(q.MaxEdgeRatio, std::hypot(0.9, 1) / 0.1, 1e-9);
  EXPECT_NEAR(q.MinCornerAngle, std::atan2(1, 0.9), 1e-12);
  EXPECT_NEAR(q.CornerAngleP1, M_PI / 2, 1e-12); // 4 of 400 corners are below 90°
  EXPECT_NEAR(q.AreaSpread, 1, 1e-12);           // 4 faces of 100 changed: outside p5..p95
  EXPECT_EQ(q.NumIrregularVertices, 0);          // the valences stay 4
  int worse = 0;
  for (double angle : q.MinimumCornerAngle)
  {
    worse += angle < 80 * kDegree ? 1 : 0;
  }
  EXPECT_EQ(worse, 4);
}

TEST(PolygonQuality, IrregularVerticesAndDegenerateEdges)
{
  // Three quads around one interior vertex of valence 3 (a cube's corner, flattened): that
  // vertex is interior and irregular; the others are on the boundary.
  PolygonMesh mesh;
  mesh.Coordinates.resize(3, 7);
  mesh.Coordinates.col(0) << 0, 0, 0;
  for (int k = 0; k < 6; ++k)
  {
    const double angle = k * M_PI / 3;
    mesh.Coordinates.col(1 + k) << std::cos(angle), std::sin(angle), 0;
  }
  mesh.Polygons = Polygons({ 4, 4, 4 }, { 0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1 });
  PolygonMeshQuality q = MeasurePolygonMesh(mesh);
  EXPECT_EQ(q.NumIrregularVertices, 1);
  EXPECT_NEAR(q.MinCornerAngle, 60 * kDegree, 1e-12);
  // A repeated corner makes an edge of length 0: the ratio is infinite, the corner angle 0.
  mesh.Polygons = Polygons({ 4 }, { 1, 2, 2, 3 });
  q = MeasurePolygonMesh(mesh);
  EXPECT_EQ(q.MaxEdgeRatio, std::numeric_limits<double>::infinity());
  EXPECT_EQ(q.MinCornerAngle, 0);
}

} // namespace
} // namespace pqmesh
