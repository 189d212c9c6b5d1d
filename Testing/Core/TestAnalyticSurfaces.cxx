// The test support itself: exact truth where it is known in closed form, and meshes that are
// valid, irregular, oriented like the truth and reproducible.
#include "AnalyticSurfaces.h"
#include "DefaultSurface.h"
#include "Mesh/TriangleMesh.h"

#include <gtest/gtest.h>

#include <map>
#include <numeric>

namespace pqmesh
{
namespace
{

using testing::SurfaceTruth;

TEST(AnalyticSurfaces, SphereTruth)
{
  const auto sphere = testing::MakeSphere(2.0);
  const SurfaceTruth t = sphere->TruthAt(Eigen::Vector3d(0, 2, 0));
  EXPECT_NEAR(t.K1, 0.5, 1e-14);
  EXPECT_NEAR(t.K2, 0.5, 1e-14);
  EXPECT_NEAR((t.Normal - Eigen::Vector3d(0, 1, 0)).norm(), 0, 1e-14);
}

TEST(AnalyticSurfaces, EllipsoidTruth)
{
  const double a = 3, b = 2, c = 1;
  const auto ellipsoid = testing::MakeEllipsoid(a, b, c);
  // At the end of the x axis the normal sections are ellipses with curvatures a/b^2, a/c^2.
  const SurfaceTruth x = ellipsoid->TruthAt(Eigen::Vector3d(a, 0, 0));
  EXPECT_NEAR(x.K1, a / (c * c), 1e-12);
  EXPECT_NEAR(x.K2, a / (b * b), 1e-12);
  EXPECT_NEAR(std::abs(x.E1.z()), 1.0, 1e-12); // the tighter curvature is in the x-z plane
  const SurfaceTruth z = ellipsoid->TruthAt(Eigen::Vector3d(0, 0, c));
  EXPECT_NEAR(z.K1, c / (b * b), 1e-12);
  EXPECT_NEAR(z.K2, c / (a * a), 1e-12);
  const auto umbilics = ellipsoid->Umbilics();
  ASSERT_EQ(umbilics.size(), 4u);
  for (const auto& u : umbilics)
  {
    const Eigen::Vector3d& p = u.Position;
    EXPECT_NEAR(
      p.x() * p.x() / (a * a) + p.y() * p.y() / (b * b) + p.z() * p.z() / (c * c), 1, 1e-12);
    EXPECT_EQ(p.y(), 0.0);
    const SurfaceTruth t = ellipsoid->TruthAt(p);
    EXPECT_NEAR(t.K1 - t.K2, 0.0, 1e-12) << "not umbilic at " << p.transpose();
    EXPECT_EQ(u.Index, 0.5);
  }
  // Away from them it is not umbilic.
  const SurfaceTruth off =
    ellipsoid->TruthAt(Eigen::Vector3d(a * std::sqrt(0.5), b * std::sqrt(0.5), 0));
  EXPECT_GT(off.K1 - off.K2, 0.1);
  EXPECT_TRUE(testing::MakeEllipsoid(2, 2, 1)->Umbilics().empty()); // a spheroid: poles only
}

TEST(AnalyticSurfaces, TorusTruthInAnyFrame)
{
  const double R = 2, r = 0.5;
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();
  const auto torus = testing::MakeTorus(R, r, axis);
  const Eigen::Vector3d radial = axis.unitOrthogonal();
  // Outer equator: both curvatures positive; inner equator: a saddle.
  const SurfaceTruth outer = torus->TruthAt((R + r) * radial);
  EXPECT_NEAR(outer.K1, 1 / r, 1e-12);
  EXPECT_NEAR(outer.K2, 1 / (R + r), 1e-12);
  EXPECT_NEAR(outer.Normal.dot(radial), 1, 1e-12);
  const SurfaceTruth inner = torus->TruthAt((R - r) * radial);
  EXPECT_NEAR(inner.K1, 1 / r, 1e-12);
  EXPECT_NEAR(inner.K2, -1 / (R - r), 1e-12);
  EXPECT_NEAR(inner.Normal.dot(radial), -1, 1e-12);
  EXPECT_NEAR(std::abs(inner.E2.dot(axis.cross(radial))), 1, 1e-12); // along the parallel
}

TEST(AnalyticSurfaces, CylinderAndHeightFieldTruth)
{
  const SurfaceTruth cylinder =
    testing::MakeCylinder(0.5, 2)->TruthAt(Eigen::Vector3d(0, 0.5, 0.3));
  EXPECT_NEAR(cylinder.K1, 2.0, 1e-12);
  EXPECT_NEAR(cylinder.K2, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(cylinder.E2.z()), 1.0, 1e-12);

  // Saddle z = (x^2 - y^2) / (2R) with upward normals: k = +-1/R at the origin.
  const SurfaceTruth saddle = testing::MakeSaddle(4.0, 1.0)->TruthAt(Eigen::Vector3d::Zero());
  EXPECT_NEAR(saddle.K1, 0.25, 1e-12);
  EXPECT_NEAR(saddle.K2, -0.25, 1e-12);
  // A bump z = exp(-r^2/2) (concave, normals up, like a dome with outward normals): k > 0 on top.
  const auto bump = testing::MakeHeightField(
    "bump", [](double x, double y) { return GaussianBump(x, y, 1.0, 0, 0, 1, 1); }, StarDomain{});
  const SurfaceTruth top = bump->TruthAt(Eigen::Vector3d(0, 0, 1));
  EXPECT_NEAR(top.K1, 1.0, 1e-12);
  EXPECT_NEAR(top.K2, 1.0, 1e-12);
  const auto monkey = testing::MakeMonkeySaddle(0.5, 1.0);
  ASSERT_EQ(monkey->Umbilics().size(), 1u);
  EXPECT_EQ(monkey->Umbilics()[0].Index, -0.5);
  const SurfaceTruth flat = monkey->TruthAt(Eigen::Vector3d::Zero());
  EXPECT_NEAR(flat.K1, 0, 1e-14);
  EXPECT_NEAR(flat.K2, 0, 1e-14);
}

TEST(AnalyticSurfaces, HeightFieldDerivativesMatchFiniteDifferences)
{
  const double h = 1e-5;
  for (const auto& [x, y] :
    { std::pair{ 1.0, -2.0 }, std::pair{ -6.0, -1.0 }, std::pair{ 4.0, 3.0 } })
  {
    const HeightSample s = DefaultRoofHeight(x, y);
    const HeightSample px = DefaultRoofHeight(x + h, y), mx = DefaultRoofHeight(x - h, y);
    const HeightSample py = DefaultRoofHeight(x, y + h), my = DefaultRoofHeight(x, y - h);
    EXPECT_NEAR(s.Gradient.x(), (px.Value - mx.Value) / (2 * h), 1e-8);
    EXPECT_NEAR(s.Gradient.y(), (py.Value - my.Value) / (2 * h), 1e-8);
    EXPECT_NEAR(s.Hessian(0, 0), (px.Gradient.x() - mx.Gradient.x()) / (2 * h), 1e-7);
    EXPECT_NEAR(s.Hessian(0, 1), (py.Gradient.x() - my.Gradient.x()) / (2 * h), 1e-7);
    EXPECT_NEAR(s.Hessian(1, 0), (px.Gradient.y() - mx.Gradient.y()) / (2 * h), 1e-7);
    EXPECT_NEAR(s.Hessian(1, 1), (py.Gradient.y() - my.Gradient.y()) / (2 * h), 1e-7);
  }
}

struct MeshCase
{
  std::string Name;
  std::shared_ptr<testing::AnalyticSurface> Surface;
  int EulerCharacteristic;
  std::size_t BoundaryLoops;
};

void PrintTo(const MeshCase& c, std::ostream* out)
{
  *out << c.Name;
}

std::vector<MeshCase> MeshCases()
{
  return {
    { "sphere", testing::MakeSphere(1.0), 2, 0 },
    { "ellipsoid", testing::MakeEllipsoid(3, 2, 1), 2, 0 },
    { "torus", testing::MakeTorus(1.0, 0.25, Eigen::Vector3d::UnitY()), 0, 0 },
    { "cylinder", testing::MakeCylinder(1.0, 2.0), 0, 2 },
    { "saddle", testing::MakeSaddle(1.0, 1.0), 1, 1 },
    { "monkey", testing::MakeMonkeySaddle(1.0, 1.0), 1, 1 },
    { "roof", testing::MakeDefaultRoof(), 1, 1 },
  };
}

class AnalyticMeshTest : public ::testing::TestWithParam<MeshCase>
{
};

TEST_P(AnalyticMeshTest, ValidIrregularOrientedReproducible)
{
  const MeshCase& c = GetParam();
  const int target = 2000;
  const GeneratedMesh generated = c.Surface->Mesh(target, 17);
  EXPECT_NEAR(static_cast<double>(generated.Coordinates.cols()) / target, 1.0, 0.05);
  ValidationReport report;
  const TriangleMesh mesh(generated.Coordinates, generated.Faces, {}, &report);
  EXPECT_TRUE(report.Issues.empty());
  EXPECT_TRUE(report.Repairs.empty()) << "already oriented outward";
  EXPECT_EQ(mesh.EulerCharacteristic(), c.EulerCharacteristic);
  EXPECT_EQ(mesh.BoundaryLoops().size(), c.BoundaryLoops);

  std::map<std::size_t, int> valences;
  double minAngle = M_PI;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    // On the surface.
    double value = 0;
    Eigen::Vector3d gradient;
    Eigen::Matrix3d hessian;
    c.Surface->Implicit(mesh.Point(v), value, gradient, hessian);
    EXPECT_LT(std::abs(value) / gradient.norm(), 1e-9);
    if (!mesh.IsBoundaryVertex(v))
    {
      ++valences[mesh.VertexNeighbors(v).size()];
    }
  }
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    const Face& t = mesh.GetFace(f);
    const Eigen::Vector3d centroid = (mesh.Point(t[0]) + mesh.Point(t[1]) + mesh.Point(t[2])) / 3;
    EXPECT_GT(mesh.FaceNormal(f).dot(c.Surface->TruthAt(centroid).Normal), 0.5) << "face " << f;
    for (int i = 0; i < 3; ++i)
    {
      const Eigen::Vector3d a = mesh.Point(t[(i + 1) % 3]) - mesh.Point(t[i]);
      const Eigen::Vector3d b = mesh.Point(t[(i + 2) % 3]) - mesh.Point(t[i]);
      minAngle = std::min(minAngle, std::atan2(a.cross(b).norm(), a.dot(b)));
    }
  }
  // Irregular: at least four valences, and not mostly six.
  EXPECT_GE(valences.size(), 4u);
  const int interior = std::accumulate(
    valences.begin(), valences.end(), 0, [](int sum, const auto& kv) { return sum + kv.second; });
  EXPECT_LT(valences[6], 0.75 * interior);
  EXPECT_GT(minAngle, 10.0 * M_PI / 180) << "no slivers";

  // Reproducible for a seed, different for another.
  const GeneratedMesh again = c.Surface->Mesh(target, 17);
  EXPECT_EQ(again.Faces, generated.Faces);
  EXPECT_EQ(again.Coordinates, generated.Coordinates);
  const GeneratedMesh other = c.Surface->Mesh(target, 18);
  EXPECT_FALSE(other.Coordinates.cols() == generated.Coordinates.cols() &&
               other.Coordinates == generated.Coordinates);
}

INSTANTIATE_TEST_SUITE_P(Surfaces, AnalyticMeshTest, ::testing::ValuesIn(MeshCases()),
  [](const auto& info) { return info.param.Name; });

TEST(AnalyticSurfaces, NormalNoiseHasTheRequestedSize)
{
  const auto sphere = testing::MakeSphere(1.0);
  const GeneratedMesh clean = sphere->Mesh(3000, 4);
  GeneratedMesh noisy = clean;
  testing::AddNormalNoise(noisy, *sphere, 0.2, 9);
  const double expected = 0.2 * testing::MeanEdgeLength(clean);
  double sum = 0;
  for (Eigen::Index v = 0; v < clean.Coordinates.cols(); ++v)
  {
    const Eigen::Vector3d d = noisy.Coordinates.col(v) - clean.Coordinates.col(v);
    EXPECT_LT(d.cross(clean.Coordinates.col(v)).norm(), 1e-12) << "displaced along the normal";
    sum += d.squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(sum / clean.Coordinates.cols()), expected, 0.1 * expected);
}

} // namespace
} // namespace pqmesh
