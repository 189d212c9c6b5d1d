// Spectral conformal parameterization (ConformalParameterization.h) on irregular meshes: a
// planar mesh is mapped to itself up to a similarity, on any triangulation; curved discs get a
// nearly conformal map with no flipped face; surfaces that are not discs are named errors.
#include "AnalyticSurfaces.h"
#include "Fields/ConformalParameterization.h"
#include "Support/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

namespace pqmesh
{
namespace
{

using Complex = std::complex<double>;

/// The RMS distance of `uv` from the best similarity image a z + b of the (x, y) of `mesh`
/// (least squares in complex numbers), relative to the mesh's size.
double SimilarityResidual(const TriangleMesh& mesh, const Eigen::Matrix2Xd& uv)
{
  const Index n = mesh.NumVertices();
  Complex zMean = 0, wMean = 0;
  for (Index v = 0; v < n; ++v)
  {
    zMean += Complex(mesh.Point(v).x(), mesh.Point(v).y());
    wMean += Complex(uv(0, v), uv(1, v));
  }
  zMean /= static_cast<double>(n);
  wMean /= static_cast<double>(n);
  Complex zw = 0;
  double zz = 0;
  for (Index v = 0; v < n; ++v)
  {
    const Complex z = Complex(mesh.Point(v).x(), mesh.Point(v).y()) - zMean;
    const Complex w = Complex(uv(0, v), uv(1, v)) - wMean;
    zw += std::conj(z) * w;
    zz += std::norm(z);
  }
  const Complex a = zw / zz;
  double residual = 0;
  for (Index v = 0; v < n; ++v)
  {
    const Complex z = Complex(mesh.Point(v).x(), mesh.Point(v).y()) - zMean;
    residual += std::norm(Complex(uv(0, v), uv(1, v)) - wMean - a * z);
  }
  return std::sqrt(residual / static_cast<double>(n) / (zz / static_cast<double>(n)));
}

// A planar region has a conformal map with E_C = 0: itself. The spectral map recovers it up to
// a similarity on two different irregular triangulations of a non-convex domain.
TEST(ConformalParameterization, PlanarMeshIsMappedToItself)
{
  StarDomain domain;
  domain.RadiusX = 2;
  domain.RadiusY = 1.2;
  domain.Shape = [](double theta) { return 1 + 0.3 * std::cos(3 * theta); };
  const auto flat = testing::MakeHeightField(
    "flat", [](double, double) { return HeightSample{}; }, domain);
  for (const std::uint64_t seed : { 1, 2 })
  {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const GeneratedMesh generated = flat->Mesh(3000, seed);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const ConformalParameterizationResult map = ComputeConformalParameterization(mesh);
    const double residual = SimilarityResidual(mesh, map.Coordinates);
    EXPECT_LT(residual, 2e-6); // measured 3e-7 and 4e-8: the shifted factorisation's accuracy
    RecordProperty("Residual" + std::to_string(seed), std::to_string(residual * 1e9) + "e-9");
    EXPECT_LT(map.MaximumAngleDistortion, 1 + 1e-6);
    EXPECT_LT(map.MeanLogAreaDistortion, 2e-6) << "the area is the surface's";
    EXPECT_EQ(map.NumFlippedFaces, 0);
    EXPECT_LT(map.Eigenvalue, 1e-8);
    EXPECT_GT(map.Iterations, 0);
    EXPECT_EQ(map.AngleDistortion.size(), static_cast<std::size_t>(mesh.NumFaces()));
  }
}

// Curved discs (a spherical cap, a saddle, the default roof): nearly conformal, no flipped face,
// the area distortion what the curvature forces (the cap's edge is stretched).
TEST(ConformalParameterization, CurvedDiscsAreNearlyConformal)
{
  const double radius = 1;
  StarDomain disc;
  disc.RadiusX = disc.RadiusY = 0.8;
  const auto cap = testing::MakeHeightField(
    "cap",
    [radius](double x, double y)
    {
      HeightSample s;
      const double w = std::sqrt(radius * radius - x * x - y * y);
      s.Value = w;
      s.Gradient = { -x / w, -y / w };
      s.Hessian << -(radius * radius - y * y) / (w * w * w), -x * y / (w * w * w),
        -x * y / (w * w * w), -(radius * radius - x * x) / (w * w * w);
      return s;
    },
    disc);
  struct Case
  {
    const testing::AnalyticSurface* Surface;
    double MeanAngle;
  };
  const auto saddle = testing::MakeSaddle(1, 1);
  const auto roof = testing::MakeDefaultRoof();
  for (const auto& [surface, bound] :
    { Case{ cap.get(), 1.01 }, Case{ saddle.get(), 1.01 }, Case{ roof.get(), 1.01 } })
  {
    SCOPED_TRACE(surface->Name());
    const GeneratedMesh generated = surface->Mesh(4000, 3);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const ConformalParameterizationResult map = ComputeConformalParameterization(mesh);
    EXPECT_LT(map.MeanAngleDistortion, bound);
    EXPECT_EQ(map.NumFlippedFaces, 0);
    EXPECT_GT(map.MeanLogAreaDistortion, 1e-4) << "curved: the area cannot be kept everywhere";
    RecordProperty(
      surface->Name() + "MeanAngleDistortion", std::to_string(map.MeanAngleDistortion));
    RecordProperty(
      surface->Name() + "MaximumAngleDistortion", std::to_string(map.MaximumAngleDistortion));
    RecordProperty(
      surface->Name() + "MeanLogAreaDistortion", std::to_string(map.MeanLogAreaDistortion));
  }
}

TEST(ConformalParameterization, SurfacesThatAreNotDiscsAreErrors)
{
  const auto check = [](const GeneratedMesh& generated, const std::string& expected)
  {
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    try
    {
      ComputeConformalParameterization(mesh);
      ADD_FAILURE() << "no error for " << expected;
    }
    catch (const InputError& error)
    {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
    }
  };
  check(testing::MakeSphere(1)->Mesh(500, 1), "closed");
  check(testing::MakeCylinder(1, 2)->Mesh(500, 1), "2 boundary loops");
  GeneratedMesh two = testing::MakeSaddle(1, 1)->Mesh(300, 1);
  GeneratedMesh other = two;
  const Index offset = static_cast<Index>(two.Coordinates.cols());
  two.Coordinates.conservativeResize(3, 2 * offset);
  two.Coordinates.rightCols(offset) = other.Coordinates.colwise() + Eigen::Vector3d(5, 0, 0);
  for (Face f : other.Faces)
  {
    two.Faces.push_back({ f[0] + offset, f[1] + offset, f[2] + offset });
  }
  check(two, "2 components");
  ConformalParameterizationOptions bad;
  bad.Tolerance = 0;
  const GeneratedMesh disc = testing::MakeSaddle(1, 1)->Mesh(300, 1);
  EXPECT_THROW(
    ComputeConformalParameterization(TriangleMesh(disc.Coordinates, disc.Faces), bad), InputError);
}

} // namespace
} // namespace pqmesh
