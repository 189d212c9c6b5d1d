// Adjacency, components, boundary loops, Euler characteristic and orientation of TriangleMesh,
// on irregular closed, open and multi-component meshes.
#include "AnalyticSurfaces.h"
#include "BadMeshes.h"
#include "Mesh/TriangleMesh.h"
#include "Random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace pqmesh
{
namespace
{

TriangleMesh Build(
  const GeneratedMesh& mesh, const MeshOptions& options = {}, ValidationReport* report = nullptr)
{
  return TriangleMesh(mesh.Coordinates, mesh.Faces, options, report);
}

// Appends `b` to `a`, shifted by `offset`.
GeneratedMesh Concatenate(
  const GeneratedMesh& a, const GeneratedMesh& b, const Eigen::Vector3d& offset)
{
  GeneratedMesh out = a;
  const Index base = static_cast<Index>(a.Coordinates.cols());
  out.Coordinates.conservativeResize(3, a.Coordinates.cols() + b.Coordinates.cols());
  out.Coordinates.rightCols(b.Coordinates.cols()) = b.Coordinates.colwise() + offset;
  for (const Face& t : b.Faces)
  {
    out.Faces.push_back({ t[0] + base, t[1] + base, t[2] + base });
  }
  return out;
}

// Face i of a vertex's fan is (v, n_i, n_{i+1}) up to rotation: the fan is ordered and
// counter-clockwise.
void ExpectOrderedFans(const TriangleMesh& mesh)
{
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Span<Index> faces = mesh.VertexFaces(v);
    const Span<Index> ring = mesh.VertexNeighbors(v);
    if (faces.empty())
    {
      continue;
    }
    ASSERT_EQ(ring.size(), faces.size() + (mesh.IsBoundaryVertex(v) ? 1 : 0)) << "vertex " << v;
    for (std::size_t i = 0; i < faces.size(); ++i)
    {
      const Face& t = mesh.GetFace(faces[i]);
      const Index a = ring[i];
      const Index b = ring[(i + 1) % ring.size()];
      const bool rotation = (t[0] == v && t[1] == a && t[2] == b) ||
                            (t[1] == v && t[2] == a && t[0] == b) ||
                            (t[2] == v && t[0] == a && t[1] == b);
      ASSERT_TRUE(rotation) << "vertex " << v << ", fan position " << i;
    }
    if (mesh.IsBoundaryVertex(v))
    {
      EXPECT_TRUE(mesh.IsBoundaryVertex(ring.front()));
      EXPECT_TRUE(mesh.IsBoundaryVertex(ring.back()));
      EXPECT_TRUE(mesh.GetEdge(mesh.FindEdge(v, ring.front())).IsBoundary());
      EXPECT_TRUE(mesh.GetEdge(mesh.FindEdge(v, ring.back())).IsBoundary());
    }
  }
}

void ExpectConsistentEdges(const TriangleMesh& mesh)
{
  std::set<std::pair<Index, Index>> seen;
  for (Index e = 0; e < mesh.NumEdges(); ++e)
  {
    const EdgeRecord& edge = mesh.GetEdge(e);
    const auto key = std::minmax(edge.Vertices[0], edge.Vertices[1]);
    EXPECT_TRUE(seen.insert(key).second) << "edge listed twice";
    EXPECT_EQ(mesh.FindEdge(edge.Vertices[0], edge.Vertices[1]), e);
    EXPECT_EQ(mesh.FindEdge(edge.Vertices[1], edge.Vertices[0]), e);
    // Vertices run in Faces[0]'s direction, and against it in Faces[1].
    for (int side = 0; side < 2; ++side)
    {
      if (edge.Faces[side] == kInvalidIndex)
      {
        continue;
      }
      const Face& t = mesh.GetFace(edge.Faces[side]);
      bool forward = false;
      bool backward = false;
      for (int i = 0; i < 3; ++i)
      {
        forward |= t[i] == edge.Vertices[0] && t[(i + 1) % 3] == edge.Vertices[1];
        backward |= t[i] == edge.Vertices[1] && t[(i + 1) % 3] == edge.Vertices[0];
      }
      EXPECT_TRUE(side == 0 ? forward : backward) << "edge " << e;
    }
  }
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    for (int i = 0; i < 3; ++i)
    {
      const Index g = mesh.FaceNeighbor(f, i);
      const EdgeRecord& edge = mesh.GetEdge(mesh.FaceEdges(f)[i]);
      EXPECT_EQ(edge.IsBoundary(), g == kInvalidIndex);
      if (g != kInvalidIndex)
      {
        const auto edges = mesh.FaceEdges(g);
        EXPECT_NE(std::find(edges.begin(), edges.end(), mesh.FaceEdges(f)[i]), edges.end());
      }
    }
  }
}

TEST(TriangleMesh, ClosedSphere)
{
  const auto sphere = testing::MakeSphere(1.5);
  const TriangleMesh mesh = Build(sphere->Mesh(1200, 3));
  EXPECT_EQ(mesh.NumComponents(), 1);
  EXPECT_TRUE(mesh.IsClosed());
  EXPECT_TRUE(mesh.BoundaryLoops().empty());
  EXPECT_EQ(mesh.EulerCharacteristic(), 2);
  EXPECT_EQ(mesh.Component(0).Genus(), 0);
  EXPECT_EQ(mesh.NumEdges() * 2, mesh.NumFaces() * 3);
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    EXPECT_FALSE(mesh.IsBoundaryVertex(v));
  }
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    const Face& t = mesh.GetFace(f);
    const Eigen::Vector3d centroid = (mesh.Point(t[0]) + mesh.Point(t[1]) + mesh.Point(t[2])) / 3;
    EXPECT_GT(mesh.FaceNormal(f).dot(centroid), 0) << "face " << f << " points inward";
  }
  ExpectOrderedFans(mesh);
  ExpectConsistentEdges(mesh);
}

TEST(TriangleMesh, OpenDiskBoundaryLoop)
{
  const auto saddle = testing::MakeSaddle(2.0, 1.0);
  const TriangleMesh mesh = Build(saddle->Mesh(900, 5));
  EXPECT_EQ(mesh.NumComponents(), 1);
  EXPECT_FALSE(mesh.IsClosed());
  ASSERT_EQ(mesh.BoundaryLoops().size(), 1u);
  EXPECT_EQ(mesh.EulerCharacteristic(), 1);
  EXPECT_EQ(mesh.Component(0).Genus(), 0);
  const auto& loop = mesh.BoundaryLoops()[0];
  Index boundaryVertices = 0;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    boundaryVertices += mesh.IsBoundaryVertex(v) ? 1 : 0;
  }
  EXPECT_EQ(static_cast<std::size_t>(boundaryVertices), loop.size());
  // The loop runs along its faces' edges: the surface is on its left.
  double turning = 0;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Index a = loop[i];
    const Index b = loop[(i + 1) % loop.size()];
    const EdgeRecord& edge = mesh.GetEdge(mesh.FindEdge(a, b));
    ASSERT_TRUE(edge.IsBoundary());
    EXPECT_EQ(edge.Vertices[0], a);
    EXPECT_EQ(edge.Vertices[1], b);
    const Eigen::Vector2d u = (mesh.Point(b) - mesh.Point(a)).head<2>();
    const Eigen::Vector2d w = (mesh.Point(loop[(i + 2) % loop.size()]) - mesh.Point(b)).head<2>();
    turning += std::atan2(u.x() * w.y() - u.y() * w.x(), u.dot(w));
  }
  // Faces point up, so the boundary runs counter-clockwise seen from above: +2 pi.
  EXPECT_NEAR(turning, 2 * M_PI, 1e-9);
  ExpectOrderedFans(mesh);
  ExpectConsistentEdges(mesh);
}

TEST(TriangleMesh, TorusAndCylinder)
{
  const TriangleMesh torus = Build(testing::MakeTorus(2.0, 0.6)->Mesh(1500, 7));
  EXPECT_EQ(torus.EulerCharacteristic(), 0);
  EXPECT_EQ(torus.Component(0).Genus(), 1);
  EXPECT_TRUE(torus.IsClosed());
  ExpectOrderedFans(torus);

  const TriangleMesh cylinder = Build(testing::MakeCylinder(1.0, 3.0)->Mesh(900, 7));
  EXPECT_EQ(cylinder.EulerCharacteristic(), 0);
  EXPECT_EQ(cylinder.BoundaryLoops().size(), 2u);
  EXPECT_EQ(cylinder.Component(0).NumBoundaryLoops, 2);
  EXPECT_EQ(cylinder.Component(0).Genus(), 0);
  ExpectOrderedFans(cylinder);
  ExpectConsistentEdges(cylinder);
}

TEST(TriangleMesh, SeveralComponents)
{
  const GeneratedMesh sphere = testing::MakeSphere(1.0)->Mesh(400, 1);
  const GeneratedMesh torus = testing::MakeTorus(2.0, 0.5)->Mesh(600, 2);
  const GeneratedMesh disk = testing::MakeSaddle(3.0, 1.0)->Mesh(300, 3);
  const GeneratedMesh all =
    Concatenate(Concatenate(sphere, torus, { 10, 0, 0 }), disk, { 0, 10, 0 });
  const TriangleMesh mesh = Build(all);
  ASSERT_EQ(mesh.NumComponents(), 3);
  EXPECT_EQ(mesh.EulerCharacteristic(), 2 + 0 + 1);
  const int expectedChi[3] = { 2, 0, 1 };
  const int expectedGenus[3] = { 0, 1, 0 };
  const int expectedLoops[3] = { 0, 0, 1 };
  const Index expectedFaces[3] = { static_cast<Index>(sphere.Faces.size()),
    static_cast<Index>(torus.Faces.size()), static_cast<Index>(disk.Faces.size()) };
  for (Index c = 0; c < 3; ++c)
  {
    EXPECT_EQ(mesh.Component(c).EulerCharacteristic, expectedChi[c]);
    EXPECT_EQ(mesh.Component(c).Genus(), expectedGenus[c]);
    EXPECT_EQ(mesh.Component(c).NumBoundaryLoops, expectedLoops[c]);
    EXPECT_EQ(mesh.Component(c).NumFaces, expectedFaces[c]);
  }
  // Components are numbered by their first face, so they follow the concatenation order.
  EXPECT_EQ(mesh.FaceComponent(0), 0);
  EXPECT_EQ(mesh.FaceComponent(mesh.NumFaces() - 1), 2);
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    for (Index v : mesh.GetFace(f))
    {
      EXPECT_EQ(mesh.VertexComponent(v), mesh.FaceComponent(f));
    }
  }
}

TEST(TriangleMesh, ClosedComponentsAreReversedToFaceOutward)
{
  GeneratedMesh inward = testing::MakeEllipsoid(2, 1.5, 1)->Mesh(500, 4);
  for (Face& t : inward.Faces)
  {
    std::swap(t[1], t[2]);
  }
  ValidationReport report;
  const TriangleMesh mesh = Build(inward, {}, &report);
  ASSERT_EQ(report.Repairs.size(), 1u);
  EXPECT_NE(report.Repairs[0].find("reversed"), std::string::npos);
  EXPECT_FALSE(report.HasErrors());
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    const Face& t = mesh.GetFace(f);
    EXPECT_GT(mesh.FaceNormal(f).dot(mesh.Point(t[0]) + mesh.Point(t[1]) + mesh.Point(t[2])), 0);
  }
  ExpectOrderedFans(mesh);
  ExpectConsistentEdges(mesh);

  MeshOptions keep;
  keep.OrientClosedOutward = false;
  ValidationReport untouched;
  const TriangleMesh kept = Build(inward, keep, &untouched);
  EXPECT_TRUE(untouched.Repairs.empty());
  EXPECT_EQ(kept.GetFaces(), inward.Faces);
}

TEST(TriangleMesh, RepairOrientationKeepsTheMajority)
{
  GeneratedMesh mesh = testing::MakeSaddle(2.0, 1.0)->Mesh(500, 9);
  Random random(11);
  std::size_t flipped = 0;
  for (Face& t : mesh.Faces)
  {
    if (random.Uniform() < 0.3)
    {
      std::swap(t[1], t[2]);
      ++flipped;
    }
  }
  ASSERT_GT(flipped, 0u);
  EXPECT_THROW(Build(mesh), MeshDefectError);

  MeshOptions options;
  options.RepairOrientation = true;
  ValidationReport report;
  const TriangleMesh repaired = Build(mesh, options, &report);
  ASSERT_EQ(report.Repairs.size(), 1u);
  EXPECT_NE(report.Repairs[0].find(std::to_string(flipped) + " faces flipped"), std::string::npos)
    << report.Repairs[0];
  for (Index f = 0; f < repaired.NumFaces(); ++f)
  {
    EXPECT_GT(repaired.FaceNormal(f).z(), 0) << "the majority of the faces point up";
  }
  ExpectOrderedFans(repaired);
  ExpectConsistentEdges(repaired);
}

TEST(TriangleMesh, GeometryOfAGrid)
{
  const GeneratedMesh grid = testing::MakeGrid(4);
  const TriangleMesh mesh = Build(grid);
  EXPECT_EQ(mesh.NumVertices(), 25);
  EXPECT_EQ(mesh.NumFaces(), 32);
  EXPECT_EQ(mesh.NumEdges(), 56);
  EXPECT_EQ(mesh.EulerCharacteristic(), 1);
  EXPECT_DOUBLE_EQ(mesh.TotalArea(), 16.0);
  // 40 unit edges along the axes and 16 diagonals.
  EXPECT_NEAR(mesh.MeanEdgeLength(), (40.0 + 16.0 * std::sqrt(2.0)) / 56.0, 1e-15);
  const Eigen::AlignedBox3d box = mesh.BoundingBox();
  EXPECT_EQ(box.min(), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(box.max(), Eigen::Vector3d(4, 4, 0));
  EXPECT_EQ(mesh.FindEdge(0, 24), kInvalidIndex);
  EXPECT_NE(mesh.FindEdge(0, 6), kInvalidIndex); // a diagonal
  // Interior vertex 6 = (1, 1): valence 6 on this grid.
  EXPECT_EQ(mesh.VertexNeighbors(6).size(), 6u);
  ExpectOrderedFans(mesh);
  ExpectConsistentEdges(mesh);
}

TEST(TriangleMesh, UnreferencedVerticesAreKeptAndIgnored)
{
  GeneratedMesh grid = testing::MakeGrid(2);
  grid.Coordinates.conservativeResize(3, grid.Coordinates.cols() + 1);
  grid.Coordinates.col(grid.Coordinates.cols() - 1) = Eigen::Vector3d(100, 100, 100);
  ValidationReport report;
  const TriangleMesh mesh = Build(grid, {}, &report);
  const Index extra = mesh.NumVertices() - 1;
  EXPECT_FALSE(mesh.IsReferenced(extra));
  EXPECT_EQ(mesh.VertexComponent(extra), kInvalidIndex);
  EXPECT_TRUE(mesh.VertexNeighbors(extra).empty());
  EXPECT_EQ(mesh.BoundingBox().max(), Eigen::Vector3d(2, 2, 0));
  EXPECT_EQ(mesh.EulerCharacteristic(), 1);
  ASSERT_NE(report.Find(MeshDefect::UnreferencedVertex), nullptr);
  EXPECT_EQ(report.Find(MeshDefect::UnreferencedVertex)->Level, Severity::Warning);
}

} // namespace
} // namespace pqmesh
