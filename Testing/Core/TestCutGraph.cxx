// The cut graph of an integer-grid map (Grid/CutGraph.h): discs, annuli, tori and spheres with
// cones, on analytic surfaces and on the shared meshes, each cut into a disc per component.
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "CurvatureErrors.h"
#include "Fields/FrameFieldTopology.h"
#include "Grid/CutGraph.h"
#include "IO/ObjReader.h"
#include "SharedData.h"
#include "Support/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace pqmesh
{
namespace
{

struct Cut
{
  FrameFieldTopology Topology;
  CutGraph Graph;
};

Cut CutAlong(const TriangleMesh& mesh, const CurvatureField& field)
{
  Cut cut;
  cut.Topology = ComputeFrameFieldTopology(mesh, FaceFramesFromField(mesh, field));
  cut.Graph = ComputeCutGraph(mesh, cut.Topology);
  return cut;
}

// What every cut graph satisfies: the cut mesh is a disc per component of the mesh, its faces
// are the mesh's on copies of their corners, every seam is in exactly one arc, arcs run between
// nodes, every cone is a node, and each seam edge's two sides have different cut vertices.
void ExpectValidCut(const TriangleMesh& mesh, const Cut& cut)
{
  const CutGraph& graph = cut.Graph;
  ASSERT_TRUE(graph.CutMesh);
  EXPECT_EQ(graph.CutMesh->NumComponents(), mesh.NumComponents());
  for (Index c = 0; c < graph.CutMesh->NumComponents(); ++c)
  {
    EXPECT_EQ(graph.CutMesh->Component(c).EulerCharacteristic, 1);
    EXPECT_EQ(graph.CutMesh->Component(c).NumBoundaryLoops, 1);
  }
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_EQ(graph.Sources[graph.CornerVertices[3 * f + i]], mesh.GetFace(f)[i]);
    }
  }
  Index seams = 0;
  std::set<Index> nodes(graph.Nodes.begin(), graph.Nodes.end());
  for (Index v : cut.Topology.Cones)
  {
    EXPECT_TRUE(nodes.count(v)) << "cone " << v << " is not a node";
  }
  for (std::size_t a = 0; a < graph.Arcs.size(); ++a)
  {
    const CutArc& arc = graph.Arcs[a];
    ASSERT_EQ(arc.Vertices.size(), arc.Edges.size() + 1);
    EXPECT_TRUE(nodes.count(arc.Vertices.front()));
    EXPECT_TRUE(nodes.count(arc.Vertices.back()));
    for (std::size_t i = 0; i < arc.Edges.size(); ++i)
    {
      const EdgeRecord& edge = mesh.GetEdge(arc.Edges[i]);
      EXPECT_FALSE(edge.IsBoundary());
      EXPECT_EQ(graph.EdgeArcs[arc.Edges[i]], static_cast<Index>(a));
      EXPECT_EQ(std::set<Index>(edge.Vertices.begin(), edge.Vertices.end()),
        std::set<Index>({ arc.Vertices[i], arc.Vertices[i + 1] }));
      if (i > 0)
      {
        EXPECT_FALSE(nodes.count(arc.Vertices[i])) << "an arc runs through a node";
      }
    }
    seams += static_cast<Index>(arc.Edges.size());
  }
  EXPECT_EQ(seams, graph.NumSeamEdges);
  std::vector<int> cutDegree(mesh.NumVertices(), 0);
  for (Index e = 0; e < mesh.NumEdges(); ++e)
  {
    for (Index v : mesh.GetEdge(e).Vertices)
    {
      cutDegree[v] += graph.Cut[e];
    }
  }
  for (Index e = 0; e < mesh.NumEdges(); ++e)
  {
    const EdgeRecord& edge = mesh.GetEdge(e);
    if (edge.IsBoundary())
    {
      EXPECT_TRUE(graph.Cut[e]);
      continue;
    }
    // The two sides of a seam have different copies of its ends, but for the tip of a slit (a
    // cone at the end of one seam); elsewhere the same.
    for (Index v : edge.Vertices)
    {
      const Index a =
        graph.CornerVertices[3 * edge.Faces[0] + (mesh.GetFace(edge.Faces[0])[0] == v    ? 0
                                                   : mesh.GetFace(edge.Faces[0])[1] == v ? 1
                                                                                         : 2)];
      const Index b =
        graph.CornerVertices[3 * edge.Faces[1] + (mesh.GetFace(edge.Faces[1])[0] == v    ? 0
                                                   : mesh.GetFace(edge.Faces[1])[1] == v ? 1
                                                                                         : 2)];
      if (graph.Cut[e] && cutDegree[v] > 1)
      {
        EXPECT_NE(a, b) << "seam edge " << e;
      }
      else if (!graph.Cut[e])
      {
        EXPECT_EQ(a, b) << "edge " << e;
      }
    }
  }
}

TEST(CutGraph, DiscWithoutConesIsNotCut)
{
  const auto disc = testing::MakeHeightField(
    "bowl",
    [](double x, double y)
    {
      HeightSample s;
      s.Value = 0.3 * x * x + 0.1 * y * y;
      s.Gradient = Eigen::Vector2d(0.6 * x, 0.2 * y);
      s.Hessian << 0.6, 0, 0, 0.2;
      return s;
    },
    StarDomain());
  const GeneratedMesh generated = disc->Mesh(2000, 2);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  // The frames of the x and y directions: no cones.
  FaceFrameField frames;
  frames.U.resize(3, mesh.NumFaces());
  frames.V.resize(3, mesh.NumFaces());
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    const Eigen::Vector3d n = mesh.FaceNormal(f);
    frames.U.col(f) = (Eigen::Vector3d::UnitX() - n * n.x()).normalized();
    frames.V.col(f) = n.cross(frames.U.col(f));
  }
  Cut cut;
  cut.Topology = ComputeFrameFieldTopology(mesh, frames);
  ASSERT_TRUE(cut.Topology.Cones.empty());
  cut.Graph = ComputeCutGraph(mesh, cut.Topology);
  EXPECT_EQ(cut.Graph.NumSeamEdges, 0);
  EXPECT_TRUE(cut.Graph.Arcs.empty());
  EXPECT_EQ(cut.Graph.NumCutVertices(), mesh.NumVertices());
  ExpectValidCut(mesh, cut);
}

TEST(CutGraph, TorusIsCutAlongTwoLoops)
{
  const auto torus = testing::MakeTorus(4, 1);
  for (std::uint64_t seed : { 1, 2 })
  {
    const GeneratedMesh generated = torus->Mesh(3000, seed);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const Cut cut = CutAlong(mesh, testing::TruthField(*torus, mesh));
    ASSERT_TRUE(cut.Topology.Cones.empty());
    ExpectValidCut(mesh, cut);
    // Two loops through one node (or two arcs and two nodes where they share a path).
    EXPECT_GE(cut.Graph.Arcs.size(), 2u);
    EXPECT_LE(cut.Graph.Arcs.size(), 3u);
    // V − E + F = 0 becomes 1: the seams, each doubled, add one vertex per seam edge less the
    // nodes' shared copies.
    EXPECT_GT(cut.Graph.NumCutVertices(), mesh.NumVertices());
  }
}

TEST(CutGraph, CylinderIsCutAlongOnePath)
{
  const auto cylinder = testing::MakeCylinder(1, 3);
  const GeneratedMesh generated = cylinder->Mesh(3000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Cut cut = CutAlong(mesh, testing::TruthField(*cylinder, mesh));
  ASSERT_TRUE(cut.Topology.Cones.empty());
  ExpectValidCut(mesh, cut);
  ASSERT_EQ(cut.Graph.Arcs.size(), 1u);
  const CutArc& arc = cut.Graph.Arcs[0];
  EXPECT_TRUE(mesh.IsBoundaryVertex(arc.Vertices.front()));
  EXPECT_TRUE(mesh.IsBoundaryVertex(arc.Vertices.back()));
  EXPECT_GT(
    std::abs(mesh.Point(arc.Vertices.front()).z() - mesh.Point(arc.Vertices.back()).z()), 2.9);
}

// The ellipsoid's cones (at its four umbilics) are joined by a tree of arcs; each cone ends at
// least one arc.
TEST(CutGraph, EllipsoidConesAreJoined)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = ellipsoid->Mesh(5000, 2);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Cut cut = CutAlong(mesh, testing::TruthField(*ellipsoid, mesh));
  ASSERT_GE(cut.Topology.Cones.size(), 4u);
  ExpectValidCut(mesh, cut);
  for (Index cone : cut.Topology.Cones)
  {
    int ends = 0;
    for (const CutArc& arc : cut.Graph.Arcs)
    {
      ends += (arc.Vertices.front() == cone) + (arc.Vertices.back() == cone);
    }
    EXPECT_GE(ends, 1) << "cone " << cone;
  }
}

// A closed surface with one cone cannot be cut into a disc.
TEST(CutGraph, ClosedSurfaceWithOneConeIsAnError)
{
  const auto sphere = testing::MakeSphere(1);
  const GeneratedMesh generated = sphere->Mesh(800, 1);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  FrameFieldTopology topology = ComputeFrameFieldTopology(
    mesh, FaceFramesFromField(mesh,
            [&]
            {
              CurvatureField field = testing::TruthField(*sphere, mesh);
              for (Index v = 0; v < mesh.NumVertices(); ++v)
              {
                // Lines of latitude and longitude: cones of +1 at the poles.
                const Eigen::Vector3d n = field.Normals.col(v);
                Eigen::Vector3d east = Eigen::Vector3d::UnitZ().cross(n);
                east = east.norm() > 1e-9 ? east.normalized() : Eigen::Vector3d::UnitX();
                field.Directions1.col(v) = east;
                field.Directions2.col(v) = n.cross(east);
              }
              return field;
            }()));
  ASSERT_EQ(topology.QuarterIndexSum, 8);
  // Keep only the first cone: the topology no longer adds up, and the retraction leaves no cut.
  for (std::size_t k = 1; k < topology.Cones.size(); ++k)
  {
    topology.QuarterIndices[topology.Cones[k]] = 0;
  }
  EXPECT_THROW(ComputeCutGraph(mesh, topology), NumericalError);
  FrameFieldTopology empty;
  EXPECT_THROW(ComputeCutGraph(mesh, empty), InputError);
}

// Real meshes, with the estimated principal frames: spot (genus 0, many cones), the exact torus
// (genus 1) and lilium (a disc).
TEST(CutGraph, SharedMeshesAreCutIntoDiscs)
{
  PQMESH_SKIP_WITHOUT_SHARED_DATA();
  for (const char* name : { "spot.obj", "torus.obj", "lilium.obj" })
  {
    const PolygonMesh polygons = ReadObj(std::string(PQMESH_SHARED_DIR) + "/data/" + name);
    std::vector<Face> faces;
    for (Index f = 0; f < polygons.NumPolygons(); ++f)
    {
      const Span<Index> row = polygons.Polygons.Row(f);
      faces.push_back({ row[0], row[1], row[2] });
    }
    const TriangleMesh mesh(polygons.Coordinates, faces);
    const Cut cut = CutAlong(mesh, EstimateCurvature(mesh));
    SCOPED_TRACE(name);
    ExpectValidCut(mesh, cut);
    const ComponentInfo& info = mesh.Component(0);
    if (info.IsClosed())
    {
      EXPECT_EQ(cut.Topology.QuarterIndexSum, 4 * info.EulerCharacteristic);
    }
    RecordProperty(std::string(name) + "_cones", static_cast<int>(cut.Topology.Cones.size()));
    RecordProperty(std::string(name) + "_seams", static_cast<int>(cut.Graph.NumSeamEdges));
  }
}

} // namespace
} // namespace pqmesh
