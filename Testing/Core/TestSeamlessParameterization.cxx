// The seamless map of a frame field (Grid/SeamlessParameterization.h) and its greedy integer
// rounding (Grid/MixedIntegerRounding.h): exact affine maps where the frames are integrable,
// seams that close, integer cones and translations.
#include "AnalyticSurfaces.h"
#include "CurvatureErrors.h"
#include "Fields/FrameFieldTopology.h"
#include "Grid/CutGraph.h"
#include "Grid/MixedIntegerRounding.h"
#include "Grid/SeamlessParameterization.h"
#include "Support/Error.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace pqmesh
{
namespace
{

constexpr double kPi = 3.14159265358979323846;

// The reference greedy rounding: the whole dense system solved again after every fix.
Eigen::VectorXd NaiveGreedy(
  const Eigen::MatrixXd& k, const Eigen::VectorXd& b, const std::vector<Index>& integers)
{
  const Eigen::Index n = k.rows();
  std::vector<char> fixed(n, 0);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  for (std::size_t step = 0; step <= integers.size(); ++step)
  {
    std::vector<Eigen::Index> free;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      if (!fixed[i])
      {
        free.push_back(i);
      }
    }
    Eigen::MatrixXd a(free.size(), free.size());
    Eigen::VectorXd r(free.size());
    for (std::size_t i = 0; i < free.size(); ++i)
    {
      r(i) = b(free[i]);
      for (Eigen::Index j = 0; j < n; ++j)
      {
        if (fixed[j])
        {
          r(i) -= k(free[i], j) * y(j);
        }
      }
      for (std::size_t j = 0; j < free.size(); ++j)
      {
        a(i, j) = k(free[i], free[j]);
      }
    }
    const Eigen::VectorXd solution = a.llt().solve(r);
    for (std::size_t i = 0; i < free.size(); ++i)
    {
      y(free[i]) = solution(i);
    }
    Index nearest = -1;
    double best = 1;
    for (Index i : integers)
    {
      if (!fixed[i] && std::abs(y(i) - std::round(y(i))) < best)
      {
        best = std::abs(y(i) - std::round(y(i)));
        nearest = i;
      }
    }
    if (nearest < 0)
    {
      break;
    }
    y(nearest) = std::round(y(nearest));
    fixed[nearest] = 1;
  }
  return y;
}

TEST(MixedIntegerRounding, SchurGreedyEqualsTheFullGreedy)
{
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 5; ++trial)
  {
    const int n = 30;
    Eigen::MatrixXd g(n, n);
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        g(i, j) = normal(random);
      }
    }
    const Eigen::MatrixXd dense = g * g.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i)
    {
      b(i) = 3 * normal(random);
    }
    const std::vector<Index> integers = { 2, 5, 11, 17, 23, 29 };
    const Eigen::SparseMatrix<double> k = dense.sparseView();
    const MixedIntegerResult result = SolveMixedInteger(k, b, integers);
    const Eigen::VectorXd reference = NaiveGreedy(dense, b, integers);
    EXPECT_LT((result.Solution - reference).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
    for (Index i : integers)
    {
      EXPECT_EQ(result.Solution(i), std::round(result.Solution(i)));
    }
    EXPECT_LT((dense.llt().solve(b) - result.Continuous).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_GE(result.Energy, result.ContinuousEnergy - 1e-12);
    EXPECT_EQ(result.Steps, static_cast<int>(integers.size()));
  }
  const Eigen::SparseMatrix<double> k = Eigen::MatrixXd::Identity(3, 3).sparseView();
  EXPECT_THROW(SolveMixedInteger(k, Eigen::VectorXd::Zero(2), {}), InputError);
  EXPECT_THROW(SolveMixedInteger(k, Eigen::VectorXd::Zero(3), { 1, 1 }), InputError);
}

struct Pipeline
{
  FrameFieldTopology Topology;
  CutGraph Cut;
  SeamlessParameterization Map;
};

Pipeline Parameterize(
  const TriangleMesh& mesh, const FaceFrameField& frames, double spacing, bool integer = true)
{
  Pipeline p;
  p.Topology = ComputeFrameFieldTopology(mesh, frames);
  p.Cut = ComputeCutGraph(mesh, p.Topology);
  SeamlessParameterizationOptions options;
  options.Spacing = spacing;
  options.Integer = integer;
  p.Map = ComputeSeamlessParameterization(mesh, p.Topology, p.Cut, options);
  return p;
}

// Constant frames on a flat disc, orthogonal and at 60°: the map is the affine map that sends
// a step of h along U to (1, 0) and along V to (0, 1), to rounding.
TEST(SeamlessParameterization, ConstantFramesOnAFlatDiscGiveTheAffineMap)
{
  const auto disc = testing::MakeHeightField(
    "plane", [](double, double) { return HeightSample(); }, StarDomain());
  const GeneratedMesh generated = disc->Mesh(2000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  for (const double skew : { 90.0, 60.0 })
  {
    const double t = 0.3;
    const Eigen::Vector3d u(std::cos(t), std::sin(t), 0);
    const Eigen::Vector3d v(std::cos(t + skew * kPi / 180), std::sin(t + skew * kPi / 180), 0);
    FaceFrameField frames;
    frames.U = u.replicate(1, mesh.NumFaces());
    frames.V = v.replicate(1, mesh.NumFaces());
    const double h = 0.1;
    const Pipeline p = Parameterize(mesh, frames, h);
    ASSERT_EQ(p.Cut.NumSeamEdges, 0);
    EXPECT_LT(p.Map.Energy, 1e-20);
    EXPECT_EQ(p.Map.NumFlippedFaces, 0);
    // uv(x) = M⁻¹ (x − x0) / h, M = [u v] in the plane.
    Eigen::Matrix2d frame;
    frame << u.x(), v.x(), u.y(), v.y();
    const Eigen::Matrix2d inverse = frame.inverse() / h;
    const Index c0 = 0;
    const Eigen::Vector2d x0 = mesh.Point(p.Cut.Sources[c0]).head<2>();
    const Eigen::Vector2d uv0 = p.Map.Coordinates.col(c0);
    double worst = 0;
    for (Index c = 0; c < p.Cut.NumCutVertices(); ++c)
    {
      const Eigen::Vector2d expected =
        uv0 + inverse * (mesh.Point(p.Cut.Sources[c]).head<2>() - x0);
      worst = std::max(worst, (p.Map.Coordinates.col(c) - expected).norm());
    }
    EXPECT_LT(worst, 1e-10) << "skew " << skew;
    for (double det : p.Map.Determinants)
    {
      ASSERT_NEAR(det, 1, 1e-9);
    }
  }
}

// The torus, cut along two loops, with the principal frames: the seams close exactly, the two
// periods are integers after rounding, no face flips.
TEST(SeamlessParameterization, TorusPeriodsAreIntegers)
{
  const auto torus = testing::MakeTorus(4, 1);
  const GeneratedMesh generated = torus->Mesh(4000, 2);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const FaceFrameField frames = FaceFramesFromField(mesh, testing::TruthField(*torus, mesh));
  const Pipeline continuous = Parameterize(mesh, frames, 0.25, false);
  EXPECT_LT(continuous.Map.MaxSeamResidual, 1e-9);
  EXPECT_EQ(continuous.Map.NumFlippedFaces, 0);
  const Pipeline p = Parameterize(mesh, frames, 0.25);
  EXPECT_LT(p.Map.MaxSeamResidual, 1e-9);
  EXPECT_LT(p.Map.MaxIntegerResidual, 1e-9);
  EXPECT_EQ(p.Map.NumFlippedFaces, 0);
  EXPECT_GE(p.Map.Energy, continuous.Map.Energy - 1e-12);
  EXPECT_LT(p.Map.Energy, 1.05 * continuous.Map.Energy + 1e-3);
  // The tube's circumference, 2π, is about 25 steps of 0.25 (the parallels vary in length from
  // 2π·3 to 2π·5, so the other period is a compromise).
  bool tube = false;
  for (const Eigen::Vector2d& t : p.Map.Translations)
  {
    tube = tube || std::abs(std::abs(t.x()) - 25) <= 1 || std::abs(std::abs(t.y()) - 25) <= 1;
  }
  EXPECT_TRUE(tube);
}

// The ellipsoid's principal frames: cones at the umbilics, integer after rounding, seams closed.
TEST(SeamlessParameterization, EllipsoidConesAreIntegers)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = ellipsoid->Mesh(5000, 1);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const FaceFrameField frames = FaceFramesFromField(mesh, testing::TruthField(*ellipsoid, mesh));
  const Pipeline p = Parameterize(mesh, frames, 0.2);
  EXPECT_LT(p.Map.MaxSeamResidual, 1e-9);
  EXPECT_LT(p.Map.MaxIntegerResidual, 1e-9);
  EXPECT_GT(p.Map.NumIntegerUnknowns, 0);
  RecordProperty("flipped", static_cast<int>(p.Map.NumFlippedFaces));
  RecordProperty("energy", std::to_string(p.Map.Energy));
  RecordProperty("continuous_energy", std::to_string(p.Map.ContinuousEnergy));
  EXPECT_LT(p.Map.NumFlippedFaces, mesh.NumFaces() / 100);
}

TEST(SeamlessParameterization, BadInputIsAnError)
{
  const auto torus = testing::MakeTorus(4, 1);
  const GeneratedMesh generated = torus->Mesh(500, 1);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const FaceFrameField frames = FaceFramesFromField(mesh, testing::TruthField(*torus, mesh));
  const FrameFieldTopology topology = ComputeFrameFieldTopology(mesh, frames);
  const CutGraph cut = ComputeCutGraph(mesh, topology);
  SeamlessParameterizationOptions options;
  EXPECT_THROW(ComputeSeamlessParameterization(mesh, topology, cut, options), InputError);
  options.Spacing = 1e-6;
  EXPECT_THROW(ComputeSeamlessParameterization(mesh, topology, cut, options), InputError)
    << "a spacing that makes more than 1e8 cells";
  options.Spacing = 0.2;
  options.BatchDistance = 0.7;
  EXPECT_THROW(ComputeSeamlessParameterization(mesh, topology, cut, options), InputError);
  options.BatchDistance = 0;
  EXPECT_THROW(ComputeSeamlessParameterization(mesh, topology, CutGraph(), options), InputError);
}

} // namespace
} // namespace pqmesh
