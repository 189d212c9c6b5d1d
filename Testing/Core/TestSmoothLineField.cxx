// Globally smoothest line fields (SmoothLineField.h) on irregular meshes: a flat disc, the
// ellipsoid's principal directions, and the local smoothing of 4.21 beside them.
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "Curvature/CurvatureSmoothing.h"
#include "CurvatureErrors.h"
#include "Fields/ConjugateLineField.h"
#include "Fields/SmoothLineField.h"
#include "Mesh/VertexNormals.h"
#include "Relative/RelativeCurvature.h"
#include "Support/Error.h"
#include "Umbilics/UmbilicDetection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pqmesh
{
namespace
{

constexpr double kDegrees = 180 / 3.14159265358979323846;

/// The angle in degrees between two lines (0 to 90).
double LineAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * kDegrees;
}

double Median(std::vector<double> values)
{
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

/// The distance from `p` to the nearest of the surface's known umbilics.
double DistanceToUmbilics(const testing::AnalyticSurface& surface, const Eigen::Vector3d& p)
{
  double nearest = std::numeric_limits<double>::infinity();
  for (const testing::KnownUmbilic& u : surface.Umbilics())
  {
    nearest = std::min(nearest, (u.Position - p).norm());
  }
  return nearest;
}

Points TruthNormals(const testing::AnalyticSurface& surface, const TriangleMesh& mesh)
{
  Points normals(3, mesh.NumVertices());
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    normals.col(v) = surface.TruthAt(mesh.Point(v)).Normal;
  }
  return normals;
}

// The smoothest field of a flat disc is a constant line (energy 0, the discrete minimum, no
// singularity); pulled to the boundary's tangent it must turn once around the disc, with two
// singularities of index +1/2 inside (Poincaré–Hopf: their sum is the disc's χ = 1).
TEST(SmoothLineField, FlatDisc)
{
  const auto disc = testing::MakeHeightField(
    "plane", [](double, double) { return HeightSample(); }, StarDomain());
  const GeneratedMesh generated = disc->Mesh(3000, 5);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Points normals = TruthNormals(*disc, mesh);

  const SmoothLineFieldResult smoothest = ComputeSmoothLineField(mesh, normals);
  EXPECT_LT(std::abs(smoothest.SmallestEigenvalue), 1e-8);
  EXPECT_LT(smoothest.Energy, 1e-8);
  EXPECT_TRUE(smoothest.SingularFaces.empty());
  double worst = 0;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    worst = std::max(worst, LineAngle(smoothest.Directions.col(v), smoothest.Directions.col(0)));
  }
  EXPECT_LT(worst, 1e-4) << "one line everywhere";

  SmoothLineFieldOptions boundary;
  boundary.Alignment = 1;
  boundary.AlignToBoundary = true;
  const SmoothLineFieldResult tangent = ComputeSmoothLineField(mesh, normals, {}, boundary);
  ASSERT_EQ(tangent.SingularFaces.size(), 2u);
  for (const double index : tangent.SingularIndices)
  {
    EXPECT_EQ(index, 0.5);
  }
  EXPECT_EQ(tangent.IndexSum, 1.0);
  EXPECT_GT(tangent.Energy, smoothest.Energy);
  // The boundary follows its tangent.
  std::vector<double> off;
  for (const std::vector<Index>& loop : mesh.BoundaryLoops())
  {
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      const Eigen::Vector3d t = mesh.Point(loop[(k + 1) % loop.size()]) -
                                mesh.Point(loop[(k + loop.size() - 1) % loop.size()]);
      off.push_back(LineAngle(tangent.Directions.col(loop[k]), t));
    }
  }
  EXPECT_LT(Median(off), 5.0);
}

// On an ellipsoid with three axes, a field pulled hard towards the exact principal directions
// (weighted by their anisotropy) follows them away from the four umbilics and has exactly four
// singularities of index +1/2, where the umbilics are. From a noisy mesh's estimated field, a
// lightly pulled one keeps four singularities and is far closer to the truth than the estimate
// or the local smoothing of 4.21 (the figures are recorded as test properties).
TEST(SmoothLineField, EllipsoidFollowsThePrincipalDirections)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = ellipsoid->Mesh(8000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField truth = testing::TruthField(*ellipsoid, mesh);
  SmoothLineFieldOptions strong;
  strong.Alignment = 10;
  const SmoothLineFieldResult field =
    ComputeSmoothLineField(mesh, truth.Normals, PrincipalDirectionGuide(truth), strong);
  ASSERT_EQ(field.SingularFaces.size(), 4u);
  for (const double index : field.SingularIndices)
  {
    EXPECT_EQ(index, 0.5);
  }
  EXPECT_EQ(field.IndexSum, 2.0);
  const double h = mesh.MeanEdgeLength();
  for (const Index f : field.SingularFaces)
  {
    const Face& face = mesh.GetFace(f);
    const Eigen::Vector3d centre =
      (mesh.Point(face[0]) + mesh.Point(face[1]) + mesh.Point(face[2])) / 3;
    EXPECT_LT(DistanceToUmbilics(*ellipsoid, centre), 3 * h) << "a singularity at an umbilic";
  }
  // Away from the umbilics (farther than 0.3 of the middle semi-axis).
  std::vector<double> angles;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    if (DistanceToUmbilics(*ellipsoid, mesh.Point(v)) > 0.6)
    {
      angles.push_back(LineAngle(field.Directions.col(v), truth.Directions1.col(v)));
    }
  }
  ASSERT_GT(angles.size(), 1000u);
  const double median = Median(angles);
  EXPECT_LT(median, 1.0);

  // The smoothest field (no guide) is smoother still and keeps the index sum.
  const SmoothLineFieldResult smoothest = ComputeSmoothLineField(mesh, truth.Normals);
  EXPECT_LE(smoothest.Energy, field.Energy);
  EXPECT_NEAR(smoothest.Energy, smoothest.SmallestEigenvalue, 1e-6 * field.Energy);
  EXPECT_EQ(smoothest.IndexSum, 2.0);
  EXPECT_GT(smoothest.Iterations, 0);

  // 4.21's local smoothing of the same field: recorded beside (the test states the figures).
  CurvatureField local = truth;
  SmoothCurvatureField(mesh, local, 10);
  std::vector<double> localAngles;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    localAngles.push_back(LineAngle(local.Directions1.col(v), truth.Directions1.col(v)));
  }
  // With noise (normal displacements of 0.05 mean edge lengths) and curvature estimated by the
  // 2-ring jet (the default would choose the noise estimators: CurvatureNoise tests): the raw
  // estimate, 4.21's smoothing of it and the aligned field, against the exact directions.
  GeneratedMesh noisy = generated;
  testing::AddNormalNoise(noisy, *ellipsoid, 0.05, 11);
  const TriangleMesh noisyMesh(noisy.Coordinates, noisy.Faces);
  CurvatureOptions jet;
  jet.Method = CurvatureMethod::JetFit;
  const CurvatureField estimated = EstimateCurvature(noisyMesh, jet);
  CurvatureField smoothed = estimated;
  SmoothCurvatureField(noisyMesh, smoothed, 10);
  // A light pull: the smoothness averages the noise out (alignment 10 would follow it: 762
  // singularities; 0.001 to 0.1 all keep four and a median error of 1.9–2.5°).
  SmoothLineFieldOptions light;
  light.Alignment = 0.01;
  const SmoothLineFieldResult fromNoise =
    ComputeSmoothLineField(noisyMesh, estimated.Normals, PrincipalDirectionGuide(estimated), light);
  const auto medianError = [&](const Points& directions)
  {
    std::vector<double> errors;
    for (Index v = 0; v < noisyMesh.NumVertices(); ++v)
    {
      if (DistanceToUmbilics(*ellipsoid, mesh.Point(v)) > 0.6)
      {
        errors.push_back(LineAngle(directions.col(v), truth.Directions1.col(v)));
      }
    }
    return Median(errors);
  };
  const auto singularities = [&](const CurvatureField& field)
  {
    const PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
      field.Directions2, field.Valid };
    const std::vector<double> indices = FaceLineFieldIndices(noisyMesh, view);
    return std::count_if(
      indices.begin(), indices.end(), [](double index) { return std::abs(index) > 0.25; });
  };
  const double rawError = medianError(estimated.Directions1);
  const double smoothedError = medianError(smoothed.Directions1);
  const double alignedError = medianError(fromNoise.Directions);
  EXPECT_EQ(fromNoise.SingularFaces.size(), 4u) << "the noise makes no singularity";
  EXPECT_LT(alignedError, 0.5 * smoothedError) << "better than the local smoothing of 4.21";
  EXPECT_LT(alignedError, 0.25 * rawError);
  EXPECT_GT(singularities(smoothed), 4) << "4.21 keeps some of the noise's singularities";
  RecordProperty("NoisyRawMedianDegrees", std::to_string(rawError));
  RecordProperty("NoisyLocalSmoothingMedianDegrees", std::to_string(smoothedError));
  RecordProperty("NoisyAlignedMedianDegrees", std::to_string(alignedError));
  RecordProperty("NoisyRawSingularities", std::to_string(singularities(estimated)));
  RecordProperty("NoisyLocalSmoothingSingularities", std::to_string(singularities(smoothed)));
  RecordProperty("NoisyAlignedSingularities", std::to_string(fromNoise.SingularFaces.size()));
  RecordProperty("AlignedMedianDegrees", std::to_string(median));
  RecordProperty("AlignedEnergy", std::to_string(field.Energy));
  RecordProperty("SmoothestEnergy", std::to_string(smoothest.Energy));
  RecordProperty("LocalSmoothingMedianDegrees", std::to_string(Median(localAngles)));
}

// A sphere's smoothest line field has four singularities of index +1/2 (their sum its χ),
// spread out: a wrong connection would smooth the frames' coordinates instead and keep the
// frames' own singularities (two of them in one place).
TEST(SmoothLineField, SphereHasFourSpreadSingularities)
{
  const auto sphere = testing::MakeSphere(1);
  const GeneratedMesh generated = sphere->Mesh(2000, 4);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Points normals = TruthNormals(*sphere, mesh);
  const SmoothLineFieldResult result = ComputeSmoothLineField(mesh, normals);
  EXPECT_EQ(result.IndexSum, 2.0);
  ASSERT_EQ(result.SingularFaces.size(), 4u);
  for (const double index : result.SingularIndices)
  {
    EXPECT_EQ(index, 0.5);
  }
  double closest = 1e300;
  for (std::size_t a = 0; a < 4; ++a)
  {
    for (std::size_t b = a + 1; b < 4; ++b)
    {
      closest = std::min(closest, (mesh.Point(mesh.GetFace(result.SingularFaces[a])[0]) -
                                    mesh.Point(mesh.GetFace(result.SingularFaces[b])[0]))
                                    .norm());
    }
  }
  EXPECT_GT(closest, 1.0) << "the four are spread (a regular tetrahedron's are 1.63 apart)";
}

// Rough input: an ellipsoid with normal noise of a whole edge length (obtuse triangles, 12% of
// the cotangent weights negative: clamped, or the energy would be indefinite and no Cholesky
// factorisation would exist), a vertex of no face, a guide with the boundary pull.
TEST(SmoothLineField, RoughMeshesAndStrayVertices)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  for (const std::uint64_t seed : { 1, 2 })
  {
    GeneratedMesh generated = ellipsoid->Mesh(600, seed);
    testing::AddNormalNoise(generated, *ellipsoid, 1.0, seed);
    const TriangleMesh mesh(generated.Coordinates, generated.Faces);
    const Points normals = ComputeVertexNormals(mesh);
    const SmoothLineFieldResult smoothest = ComputeSmoothLineField(mesh, normals);
    EXPECT_GE(smoothest.SmallestEigenvalue, -1e-9);
    EXPECT_TRUE(smoothest.Directions.allFinite());
    const CurvatureField estimated = EstimateCurvature(mesh);
    for (const double alignment : { 0.01, 0.1, 1.0 })
    {
      SmoothLineFieldOptions options;
      options.Alignment = alignment;
      EXPECT_NO_THROW(
        ComputeSmoothLineField(mesh, normals, PrincipalDirectionGuide(estimated), options))
        << "seed " << seed << ", alignment " << alignment;
    }
  }

  // A disc with a stray vertex, and a guide (a constant line) with the boundary pull too.
  const auto disc = testing::MakeHeightField(
    "plane", [](double, double) { return HeightSample(); }, StarDomain());
  GeneratedMesh generated = disc->Mesh(1500, 2);
  const Index stray = static_cast<Index>(generated.Coordinates.cols());
  generated.Coordinates.conservativeResize(3, stray + 1);
  generated.Coordinates.col(stray) = Eigen::Vector3d(5, 5, 5);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  Points normals = ComputeVertexNormals(mesh);
  ASSERT_EQ(normals.col(stray).norm(), 0.0);
  const SmoothLineFieldResult smoothest = ComputeSmoothLineField(mesh, normals);
  EXPECT_EQ(smoothest.Magnitudes[static_cast<std::size_t>(stray)], 0.0);
  EXPECT_LT(smoothest.Energy, 1e-8);
  LineFieldGuide constant;
  constant.Directions = Points::Zero(3, mesh.NumVertices());
  constant.Directions.row(0).setOnes();
  constant.Weights.assign(static_cast<std::size_t>(mesh.NumVertices()), 1.0);
  SmoothLineFieldOptions both;
  both.Alignment = 1;
  both.AlignToBoundary = true;
  const SmoothLineFieldResult pulled = ComputeSmoothLineField(mesh, normals, constant, both);
  // The boundary pull turns the field towards the boundary's tangent there.
  SmoothLineFieldOptions guideOnly = both;
  guideOnly.AlignToBoundary = false;
  const SmoothLineFieldResult unpulled = ComputeSmoothLineField(mesh, normals, constant, guideOnly);
  const auto offTangent = [&mesh](const SmoothLineFieldResult& field)
  {
    std::vector<double> off;
    const std::vector<Index>& loop = mesh.BoundaryLoops().front();
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      const Eigen::Vector3d t = mesh.Point(loop[(k + 1) % loop.size()]) -
                                mesh.Point(loop[(k + loop.size() - 1) % loop.size()]);
      off.push_back(LineAngle(field.Directions.col(loop[k]), t));
    }
    return Median(off);
  };
  EXPECT_LT(offTangent(pulled), offTangent(unpulled) - 10)
    << "the pull is felt (the guide pulls too)";
  constant.Weights.pop_back();
  EXPECT_THROW(ComputeSmoothLineField(mesh, normals, constant, both), InputError)
    << "a guide of the wrong size, even with the boundary pull";
  normals.col(0).setZero();
  EXPECT_THROW(ComputeSmoothLineField(mesh, normals), InputError) << "a zero normal";
}

TEST(SmoothLineField, BadInputIsAnError)
{
  const auto sphere = testing::MakeSphere(1);
  const GeneratedMesh generated = sphere->Mesh(500, 1);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Points normals = TruthNormals(*sphere, mesh);
  EXPECT_THROW(ComputeSmoothLineField(mesh, Points(3, 2)), InputError);
  SmoothLineFieldOptions options;
  options.Alignment = -1;
  EXPECT_THROW(ComputeSmoothLineField(mesh, normals, {}, options), InputError);
  options.Alignment = 1;
  EXPECT_THROW(ComputeSmoothLineField(mesh, normals, {}, options), InputError) << "no guide";
  LineFieldGuide nothing;
  nothing.Directions = Points::Zero(3, mesh.NumVertices());
  nothing.Weights.assign(static_cast<std::size_t>(mesh.NumVertices()), 0.0);
  EXPECT_THROW(ComputeSmoothLineField(mesh, normals, nothing, options), NumericalError);
  SmoothLineFieldOptions three;
  three.Symmetry = 3;
  EXPECT_THROW(ComputeSmoothLineField(mesh, normals, {}, three), InputError);
}

// A cross field (Symmetry 4) on the flat disc: the smoothest is one cross everywhere; pulled
// towards crosses turned by quarter turns at random it still is, as a line field it is not.
TEST(SmoothLineField, CrossFieldIgnoresQuarterTurns)
{
  const auto disc = testing::MakeHeightField(
    "plane", [](double, double) { return HeightSample(); }, StarDomain());
  const GeneratedMesh generated = disc->Mesh(2000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Points normals = TruthNormals(*disc, mesh);
  LineFieldGuide guide;
  guide.Directions.resize(3, mesh.NumVertices());
  guide.Weights.assign(static_cast<std::size_t>(mesh.NumVertices()), 1.0);
  const double angle = 0.4;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const double turned = angle + (v % 4) * 3.14159265358979323846 / 2;
    guide.Directions.col(v) = Eigen::Vector3d(std::cos(turned), std::sin(turned), 0);
  }
  SmoothLineFieldOptions options;
  options.Alignment = 1;
  options.Symmetry = 4;
  const SmoothLineFieldResult cross = ComputeSmoothLineField(mesh, normals, guide, options);
  EXPECT_TRUE(cross.SingularFaces.empty());
  double worst = 0;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    // The angle of the cross arm to the guide's, modulo a quarter turn.
    const Eigen::Vector3d d = cross.Directions.col(v);
    const double a = std::atan2(d.y(), d.x()) - angle;
    const double quarter = 3.14159265358979323846 / 2;
    worst = std::max(worst, std::abs(std::remainder(a, quarter)) * kDegrees);
  }
  EXPECT_LT(worst, 1e-6);
  options.Symmetry = 2;
  const SmoothLineFieldResult lines = ComputeSmoothLineField(mesh, normals, guide, options);
  double spread = 0;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    spread = std::max(spread, LineAngle(lines.Directions.col(v), lines.Directions.col(0)));
  }
  EXPECT_GT(spread, 1) << "as lines, the quarter turns disagree";
}

/// II(a, b) / |S| at vertex v of a classical field: 0 for a conjugate pair.
double RelativeSecondForm(
  const CurvatureField& surface, Index v, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const double largest =
    std::max(std::abs(surface.Curvatures(0, v)), std::abs(surface.Curvatures(1, v)));
  return std::abs(a.dot(surface.Tensor(v) * b)) / largest;
}

// The thesis' figure 4.7: a cylinder closed by a hemisphere. On the cap every point is umbilic,
// so an estimated tensor field has no reliable direction there (noise, many singularities). The
// smooth conjugate field follows the cylinder's circles and lines exactly and carries the
// circles on into the cap, where the pole's index +1 is all it has (Poincaré–Hopf for a disc
// with the field tangent to the boundary); compared with the estimate and 4.21's smoothing of
// it: energy, singularities, angle to the curvature directions (recorded as properties).
TEST(ConjugateLineField, CapsuleFieldFollowsTheCylinderIntoTheCap)
{
  const double r = 1;
  const auto capsule = testing::MakeCapsule(r, 3);
  const GeneratedMesh generated = capsule->Mesh(6000, 5);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField estimated = EstimateCurvature(mesh);
  CurvatureField smoothed = estimated;
  SmoothCurvatureField(mesh, smoothed, 10);
  const ConjugateLineFieldResult pair = ComputeConjugateLineField(mesh, estimated, estimated);
  const Points& d1 = pair.Field.Directions1;
  const Points& d2 = pair.Field.Directions2;

  // The circles: z × p; on the cylinder (below z = −r/2, clear of the join and one ring clear of
  // the open end) family 1 follows them and family 2 the axis.
  const double h = mesh.MeanEdgeLength();
  std::vector<double> cylinder1, cylinder2, cap, local, raw;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Eigen::Vector3d p = mesh.Point(v);
    const Eigen::Vector3d circle = Eigen::Vector3d::UnitZ().cross(p);
    if (p.z() < -0.5 * r && p.z() > -3 + 2 * h)
    {
      cylinder1.push_back(LineAngle(d1.col(v), circle));
      cylinder2.push_back(LineAngle(d2.col(v), Eigen::Vector3d::UnitZ()));
      raw.push_back(LineAngle(estimated.Directions1.col(v), circle));
      local.push_back(LineAngle(smoothed.Directions1.col(v), circle));
    }
    else if (p.z() > 0 && p.z() < std::cos(M_PI / 4) * r)
    {
      cap.push_back(LineAngle(d1.col(v), circle)); // the cap below 45° from the pole
    }
  }
  ASSERT_GT(cylinder1.size(), 1000u);
  ASSERT_GT(cap.size(), 300u);
  EXPECT_LT(Median(cylinder1), 1.0);
  EXPECT_LT(Median(cylinder2), 1.0);
  EXPECT_LT(Median(cap), 5.0) << "the circles carried on into the cap";
  EXPECT_EQ(pair.NumDegeneratePairs, 0);
  EXPECT_GT(pair.MedianPairAngle, 89.0);

  // Singularities: only in the cap, near the pole, with the disc's index sum 1.
  EXPECT_EQ(pair.Smooth.IndexSum, 1.0);
  EXPECT_LE(pair.Smooth.SingularFaces.size(), 2u);
  for (const Index f : pair.Smooth.SingularFaces)
  {
    EXPECT_GT(mesh.Point(mesh.GetFace(f)[0]).z(), 0.8 * r);
  }
  const auto singularities = [&](const CurvatureField& field)
  {
    const PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
      field.Directions2, field.Valid };
    const std::vector<double> indices = FaceLineFieldIndices(mesh, view);
    return static_cast<std::size_t>(std::count_if(
      indices.begin(), indices.end(), [](double index) { return std::abs(index) > 0.25; }));
  };
  const std::size_t rawSingular = singularities(estimated);
  const std::size_t localSingular = singularities(smoothed);
  EXPECT_GT(localSingular, 2 * pair.Smooth.SingularFaces.size())
    << "4.21 keeps singularities of the cap's noise";
  const double smoothEnergy = LineFieldEnergy(mesh, estimated.Normals, d1);
  const double localEnergy = LineFieldEnergy(mesh, estimated.Normals, smoothed.Directions1);
  const double rawEnergy = LineFieldEnergy(mesh, estimated.Normals, estimated.Directions1);
  EXPECT_LT(smoothEnergy, localEnergy);
  EXPECT_LT(localEnergy, rawEnergy);
  RecordProperty("SmoothEnergy", std::to_string(smoothEnergy));
  RecordProperty("LocalSmoothingEnergy", std::to_string(localEnergy));
  RecordProperty("RawEnergy", std::to_string(rawEnergy));
  RecordProperty("SmoothSingularFaces", std::to_string(pair.Smooth.SingularFaces.size()));
  RecordProperty("LocalSmoothingSingularFaces", std::to_string(localSingular));
  RecordProperty("RawSingularFaces", std::to_string(rawSingular));
  RecordProperty("SmoothCylinderMedianDegrees", std::to_string(Median(cylinder1)));
  RecordProperty("LocalSmoothingCylinderMedianDegrees", std::to_string(Median(local)));
  RecordProperty("RawCylinderMedianDegrees", std::to_string(Median(raw)));
  RecordProperty("SmoothCapMedianDegrees", std::to_string(Median(cap)));
}

// Family 2 is conjugate to family 1 w.r.t. S (2.11), for the classical and the relative field:
// with the exact tensors of an ellipsoid and a strong pull the pair is the principal pair, with
// an ellipsoidal R the relative pair (not orthogonal); where the blend towards n × d1 does not
// act (|S d1| > 0.5 |S|) II(d1, d2) vanishes to round-off everywhere, umbilic regions included.
TEST(ConjugateLineField, PairIsConjugateForClassicalAndRelativeFields)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  const GeneratedMesh generated = ellipsoid->Mesh(8000, 3);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const CurvatureField truth = testing::TruthField(*ellipsoid, mesh);
  const auto sphere = RelativeSphere::Ellipsoid(1, 1.6, 0.7);
  const RelativeCurvatureField relative = ComputeRelativeCurvature(truth, *sphere);
  CurvatureField relativeField(mesh.NumVertices());
  relativeField.Normals = truth.Normals;
  relativeField.Curvatures = relative.Curvatures;
  relativeField.Directions1 = relative.Directions1;
  relativeField.Directions2 = relative.Directions2;
  relativeField.Valid = relative.Valid;

  ConjugateLineFieldOptions strong;
  strong.Smooth.Alignment = 10;
  for (const bool isRelative : { false, true })
  {
    SCOPED_TRACE(isRelative ? "relative" : "classical");
    const CurvatureField& field = isRelative ? relativeField : truth;
    const ConjugateLineFieldResult pair = ComputeConjugateLineField(mesh, field, truth, strong);
    std::vector<double> toE1, toE2;
    double worstConjugacy = 0;
    for (Index v = 0; v < mesh.NumVertices(); ++v)
    {
      const Eigen::Vector3d d1 = pair.Field.Directions1.col(v);
      const Eigen::Vector3d d2 = pair.Field.Directions2.col(v);
      ASSERT_TRUE(pair.Field.Valid[static_cast<std::size_t>(v)]);
      const double largest =
        std::max(std::abs(truth.Curvatures(0, v)), std::abs(truth.Curvatures(1, v)));
      if ((truth.Tensor(v) * d1).norm() > 0.5 * largest)
      {
        worstConjugacy = std::max(worstConjugacy, RelativeSecondForm(truth, v, d1, d2));
      }
      // Away from the (relative) umbilics: the field's own pair.
      const double anisotropy =
        std::abs(field.Curvatures(0, v) - field.Curvatures(1, v)) /
        (std::abs(field.Curvatures(0, v)) + std::abs(field.Curvatures(1, v)));
      if (anisotropy > 0.2)
      {
        toE1.push_back(LineAngle(d1, field.Directions1.col(v)));
        toE2.push_back(LineAngle(d2, field.Directions2.col(v)));
      }
    }
    ASSERT_GT(toE1.size(), 4000u);
    EXPECT_LT(worstConjugacy, 1e-12);
    EXPECT_LT(Median(toE1), 0.1);
    EXPECT_LT(Median(toE2), 0.1);
    EXPECT_EQ(pair.Smooth.SingularFaces.size(), 4u);
    EXPECT_EQ(pair.Smooth.IndexSum, 2.0);
    if (isRelative)
    {
      std::vector<double> truthAngles;
      for (Index v = 0; v < mesh.NumVertices(); ++v)
      {
        truthAngles.push_back(relative.Angles[static_cast<std::size_t>(v)]);
      }
      EXPECT_NEAR(pair.MedianPairAngle, Median(truthAngles), 0.5);
      EXPECT_LT(pair.MedianPairAngle, 88.0) << "the relative pair is not orthogonal";
    }
    else
    {
      EXPECT_GT(pair.MedianPairAngle, 89.9);
    }
  }

  // Options out of range and mismatched fields are errors.
  ConjugateLineFieldOptions bad;
  bad.Smooth.Alignment = 0;
  EXPECT_THROW(ComputeConjugateLineField(mesh, truth, truth, bad), InputError);
  bad = {};
  bad.MinimumAngle = 90;
  EXPECT_THROW(ComputeConjugateLineField(mesh, truth, truth, bad), InputError);
  bad = {};
  bad.FlatCurvature = -1;
  EXPECT_THROW(ComputeConjugateLineField(mesh, truth, truth, bad), InputError);
  EXPECT_THROW(ComputeConjugateLineField(mesh, CurvatureField(3), truth), InputError);
  EXPECT_THROW(LineFieldEnergy(mesh, truth.Normals, Points(3, 2)), InputError);
}

// Where S is flat along d1 (a plane; a parabolic point's asymptotic direction) the conjugate is
// n × d1, continuously: the blend, and a saddle's asymptotic direction is its own conjugate.
TEST(ConjugateLineField, ConjugateDirectionAtFlatParabolicAndHyperbolicPoints)
{
  CurvatureField field(1);
  field.Normals.col(0) = Eigen::Vector3d::UnitZ();
  field.Directions1.col(0) = Eigen::Vector3d::UnitX();
  field.Directions2.col(0) = Eigen::Vector3d::UnitY();
  field.Valid[0] = 1;
  const Eigen::Vector3d diagonal = Eigen::Vector3d(1, 1, 0).normalized();
  // Flat: n × d1.
  EXPECT_LT(
    LineAngle(ConjugateDirection(field, 0, diagonal, 0).Direction, Eigen::Vector3d(-1, 1, 0)),
    1e-9);
  // A cylinder (k1 = 1 along x, k2 = 0): the conjugate of any direction but y is y.
  field.Curvatures(0, 0) = 1;
  const Eigen::Vector3d tilted = Eigen::Vector3d(1, 0.3, 0).normalized();
  EXPECT_LT(
    LineAngle(ConjugateDirection(field, 0, tilted, 0).Direction, Eigen::Vector3d::UnitY()), 1e-9);
  // Along the asymptotic direction y itself S y = 0: n × y, the principal pair.
  EXPECT_LT(LineAngle(ConjugateDirection(field, 0, Eigen::Vector3d::UnitY(), 0).Direction,
              Eigen::Vector3d::UnitX()),
    1e-9);
  // Near it the conjugate turns continuously from x (not a jump to y).
  const Eigen::Vector3d nearY = Eigen::Vector3d(0.01, 1, 0).normalized();
  EXPECT_LT(
    LineAngle(ConjugateDirection(field, 0, nearY, 0).Direction, Eigen::Vector3d::UnitX()), 1.0);
  // A saddle k = ±1: the conjugate of a direction at θ from e1 is at 90° − θ; the asymptotic
  // direction (45°) is self-conjugate.
  field.Curvatures(1, 0) = -1;
  const double theta = 20 * M_PI / 180;
  const Eigen::Vector3d d(std::cos(theta), std::sin(theta), 0);
  const Eigen::Vector3d c = ConjugateDirection(field, 0, d, 0).Direction;
  EXPECT_NEAR(std::atan2(c.y(), c.x()) * kDegrees, 70.0, 1e-9);
  const ConjugateDirectionResult self = ConjugateDirection(field, 0, diagonal, 0);
  EXPECT_LT(LineAngle(self.Direction, diagonal), 1e-6);
  EXPECT_TRUE(self.NearlySelfConjugate);
  EXPECT_FALSE(ConjugateDirection(field, 0, d, 0).NearlySelfConjugate);
  // A near-parabolic saddle (k = 1, −0.02): as d1 passes the asymptotic direction inside the
  // blend band, the conjugate's sign flips; those vertices are the nearly self-conjugate ones.
  field.Curvatures(1, 0) = -0.02;
  const double asymptotic = std::atan(std::sqrt(1 / 0.02));
  int flagged = 0;
  Eigen::Vector3d previous = ConjugateDirection(field, 0, Eigen::Vector3d::UnitX(), 0).Direction;
  for (int k = 1; k <= 2000; ++k)
  {
    const double angle = asymptotic * 2 * k / 2000;
    const ConjugateDirectionResult r =
      ConjugateDirection(field, 0, Eigen::Vector3d(std::cos(angle), std::sin(angle), 0), 0);
    if (r.NearlySelfConjugate)
    {
      ++flagged;
    }
    else
    {
      EXPECT_LT(LineAngle(r.Direction, previous), 2.0) << "a jump at " << angle * kDegrees;
    }
    previous = r.Direction;
  }
  EXPECT_GT(flagged, 0);
}

} // namespace
} // namespace pqmesh
