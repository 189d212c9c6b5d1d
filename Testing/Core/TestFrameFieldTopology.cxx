// Frame fields and their topology (Fields/FrameFieldTopology.h): matchings, quarter indices,
// cones and combing on closed and open irregular meshes, with orthogonal and skew frames.
#include "AnalyticSurfaces.h"
#include "CurvatureErrors.h"
#include "Fields/FrameFieldTopology.h"
#include "Support/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pqmesh
{
namespace
{

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d Centroid(const TriangleMesh& mesh, Index f)
{
  const Face& face = mesh.GetFace(f);
  return (mesh.Point(face[0]) + mesh.Point(face[1]) + mesh.Point(face[2])) / 3;
}

// Every combed tree edge has matching 0; frames stay unit, in the face plane, positively ordered.
void ExpectCombedFrames(const TriangleMesh& mesh, const FrameFieldTopology& topology)
{
  Index treeEdges = 0;
  for (Index e = 0; e < mesh.NumEdges(); ++e)
  {
    if (topology.InTree[e])
    {
      ++treeEdges;
      EXPECT_EQ(topology.Matchings[e], 0) << "edge " << e;
    }
  }
  EXPECT_EQ(treeEdges, mesh.NumFaces() - mesh.NumComponents());
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    const Eigen::Vector3d n = mesh.FaceNormal(f);
    const Eigen::Vector3d u = topology.Frames.U.col(f), v = topology.Frames.V.col(f);
    ASSERT_NEAR(u.norm(), 1, 1e-12);
    ASSERT_NEAR(v.norm(), 1, 1e-12);
    ASSERT_LT(std::abs(u.dot(n)), 1e-9);
    ASSERT_LT(std::abs(v.dot(n)), 1e-9);
    ASSERT_GT(u.cross(v).dot(n), 0);
  }
}

TEST(FrameFieldTopology, TorusPrincipalFramesHaveNoCones)
{
  const auto torus = testing::MakeTorus(4, 1);
  for (std::uint64_t seed : { 1, 2, 3 })
  {
    const GeneratedMesh generated = torus->Mesh(4000, seed);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const FaceFrameField frames = FaceFramesFromField(mesh, testing::TruthField(*torus, mesh));
    const FrameFieldTopology topology = ComputeFrameFieldTopology(mesh, frames);
    EXPECT_TRUE(topology.Cones.empty()) << "seed " << seed;
    EXPECT_EQ(topology.QuarterIndexSum, 0);
    ExpectCombedFrames(mesh, topology);
  }
}

// The principal frames of an ellipsoid with three axes turn by half a turn around each of its
// four umbilics: cones adding up to +1/2 (two quarters) at each umbilic, Σ I = χ = 2. The frames
// are crosses to the topology, so an umbilic's half turn may show as one cone of +1/2 or as two
// neighbouring cones of +1/4 (the quad grid's valence 3, which is what an integer grid wants).
TEST(FrameFieldTopology, EllipsoidConesAreItsUmbilics)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  for (std::uint64_t seed : { 1, 2, 3 })
  {
    const GeneratedMesh generated = ellipsoid->Mesh(6000, seed);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const FaceFrameField frames = FaceFramesFromField(mesh, testing::TruthField(*ellipsoid, mesh));
    const FrameFieldTopology topology = ComputeFrameFieldTopology(mesh, frames);
    EXPECT_EQ(topology.QuarterIndexSum, 8) << "seed " << seed;
    EXPECT_GE(topology.Cones.size(), 4u) << "seed " << seed;
    EXPECT_LE(topology.Cones.size(), 8u) << "seed " << seed;
    const double h = mesh.MeanEdgeLength();
    const std::vector<testing::KnownUmbilic> umbilics = ellipsoid->Umbilics();
    std::vector<int> quarters(umbilics.size(), 0);
    for (Index v : topology.Cones)
    {
      EXPECT_GT(topology.QuarterIndices[v], 0);
      std::size_t nearest = 0;
      for (std::size_t k = 1; k < umbilics.size(); ++k)
      {
        if ((umbilics[k].Position - mesh.Point(v)).norm() <
            (umbilics[nearest].Position - mesh.Point(v)).norm())
        {
          nearest = k;
        }
      }
      const double distance = (umbilics[nearest].Position - mesh.Point(v)).norm();
      EXPECT_LT(distance, 2 * h) << "cone " << v << " is " << distance / h << " h from an umbilic";
      quarters[nearest] += topology.QuarterIndices[v];
    }
    for (std::size_t k = 0; k < umbilics.size(); ++k)
    {
      EXPECT_EQ(quarters[k], 2) << "umbilic " << k << ", seed " << seed;
    }
    ExpectCombedFrames(mesh, topology);
  }
}

// On a flat disc, the frames A c(φ) of a cross c turning by a quarter around the centre
// (c_0 at angle φ/4), sheared by a fixed A so that the pair meets at 60°: u turns into v. One
// cone of +1/4 near the centre, whatever the skew; the orthogonal cross gives the same.
TEST(FrameFieldTopology, SkewFramesSwapAroundAQuarterCone)
{
  const auto disc = testing::MakeHeightField(
    "plane", [](double, double) { return HeightSample(); }, StarDomain());
  const GeneratedMesh generated = disc->Mesh(3000, 4);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Eigen::Vector3d centre = Eigen::Vector3d(0.013, -0.021, 0);
  for (const double skew : { 90.0, 60.0 })
  {
    // A maps x to x and y to (cos skew, sin skew).
    Eigen::Matrix3d shear = Eigen::Matrix3d::Identity();
    shear(0, 1) = std::cos(skew * kPi / 180);
    shear(1, 1) = std::sin(skew * kPi / 180);
    FaceFrameField frames;
    frames.U.resize(3, mesh.NumFaces());
    frames.V.resize(3, mesh.NumFaces());
    for (Index f = 0; f < mesh.NumFaces(); ++f)
    {
      const Eigen::Vector3d x = Centroid(mesh, f) - centre;
      const double phi = std::atan2(x.y(), x.x()) / 4;
      const Eigen::Vector3d c0(std::cos(phi), std::sin(phi), 0);
      const Eigen::Vector3d c1(-std::sin(phi), std::cos(phi), 0);
      frames.U.col(f) = (shear * c0).normalized();
      frames.V.col(f) = (shear * c1).normalized();
    }
    const FrameFieldTopology topology = ComputeFrameFieldTopology(mesh, frames);
    ASSERT_EQ(topology.Cones.size(), 1u) << "skew " << skew;
    const Index cone = topology.Cones[0];
    EXPECT_EQ(topology.QuarterIndices[cone], 1);
    EXPECT_LT((mesh.Point(cone) - centre).norm(), 2 * mesh.MeanEdgeLength());
    ExpectCombedFrames(mesh, topology);
    // Around the cone the labels cannot be combed: the non-tree edges' matchings add up to a
    // quarter shift there.
    int shifts = 0;
    for (Index e = 0; e < mesh.NumEdges(); ++e)
    {
      shifts += topology.Matchings[e] != 0;
    }
    EXPECT_GT(shifts, 0);
  }
}

// Frames from a line field: faces whose corners are all invalid take a neighbour's frame.
TEST(FrameFieldTopology, FramesFromAFieldWithInvalidVertices)
{
  const auto torus = testing::MakeTorus(4, 1);
  const GeneratedMesh generated = torus->Mesh(3000, 5);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  CurvatureField field = testing::TruthField(*torus, mesh);
  for (Index v = 0; v < mesh.NumVertices(); v += 3)
  {
    field.Valid[v] = 0;
  }
  for (Index v : mesh.GetFace(7))
  {
    field.Valid[v] = 0;
  }
  const FaceFrameField frames = FaceFramesFromField(mesh, field);
  const FrameFieldTopology topology = ComputeFrameFieldTopology(mesh, frames);
  EXPECT_TRUE(topology.Cones.empty());
  ExpectCombedFrames(mesh, topology);
}

// Cross arms at every vertex, each turned by a random number of quarter turns: the frames are
// the same crosses, so the torus's principal crosses still have no cone.
TEST(FrameFieldTopology, FramesFromACrossFieldIgnoreQuarterTurns)
{
  const auto torus = testing::MakeTorus(4, 1);
  const GeneratedMesh generated = torus->Mesh(3000, 6);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField field = testing::TruthField(*torus, mesh);
  Points arms(3, mesh.NumVertices());
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Eigen::Vector3d d1 = field.Directions1.col(v), d2 = field.Normals.col(v).cross(d1);
    const Eigen::Vector3d turns[4] = { d1, d2, -d1, -d2 };
    arms.col(v) = turns[(v * 7 + v / 3) % 4];
  }
  const FaceFrameField frames = FaceFramesFromCrossField(mesh, field.Normals, arms);
  const FrameFieldTopology topology = ComputeFrameFieldTopology(mesh, frames);
  EXPECT_TRUE(topology.Cones.empty());
  ExpectCombedFrames(mesh, topology);
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    ASSERT_NEAR(frames.U.col(f).dot(frames.V.col(f)), 0, 1e-12);
  }
  EXPECT_THROW(FaceFramesFromCrossField(mesh, field.Normals, Points(3, 2)), InputError);
}

TEST(FrameFieldTopology, BadInputIsAnError)
{
  const auto torus = testing::MakeTorus(4, 1);
  const GeneratedMesh generated = torus->Mesh(500, 1);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  CurvatureField field = testing::TruthField(*torus, mesh);
  FaceFrameField frames = FaceFramesFromField(mesh, field);
  FaceFrameField short_ = frames;
  short_.U.conservativeResize(3, mesh.NumFaces() - 1);
  EXPECT_THROW(ComputeFrameFieldTopology(mesh, short_), InputError);
  FaceFrameField reversed = frames;
  reversed.V.col(5) = -reversed.V.col(5);
  EXPECT_THROW(ComputeFrameFieldTopology(mesh, reversed), InputError) << "negatively ordered";
  reversed.V.col(5) = reversed.U.col(5);
  EXPECT_THROW(ComputeFrameFieldTopology(mesh, reversed), InputError) << "parallel";
  frames.V(0, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ComputeFrameFieldTopology(mesh, frames), InputError);
  std::fill(field.Valid.begin(), field.Valid.end(), 0);
  EXPECT_THROW(FaceFramesFromField(mesh, field), InputError);
}

} // namespace
} // namespace pqmesh
