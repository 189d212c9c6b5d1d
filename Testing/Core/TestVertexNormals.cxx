// Vertex normals against the exact normals of analytic surfaces on irregular meshes.
#include "AnalyticSurfaces.h"
#include "Mesh/TriangleMesh.h"
#include "Mesh/VertexNormals.h"

#include <gtest/gtest.h>

namespace pqmesh
{
namespace
{

struct NormalError
{
  double Rms = 0;   ///< radians, over interior vertices
  double Max = 0;   ///< radians
  double Scale = 0; ///< mean edge length times the largest |k|: first-order error scale
};

NormalError MeasureNormals(
  const testing::AnalyticSurface& surface, int vertices, NormalWeighting weighting)
{
  const GeneratedMesh generated = surface.Mesh(vertices, 21);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Points normals = ComputeVertexNormals(mesh, weighting);
  NormalError error;
  double sum = 0;
  int count = 0;
  double maxCurvature = 0;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    if (mesh.IsBoundaryVertex(v))
    {
      continue; // one-sided fans: a different error, not what this test measures
    }
    const testing::SurfaceTruth truth = surface.TruthAt(mesh.Point(v));
    EXPECT_NEAR(normals.col(v).norm(), 1.0, 1e-12);
    const double angle =
      std::atan2(normals.col(v).cross(truth.Normal).norm(), normals.col(v).dot(truth.Normal));
    sum += angle * angle;
    ++count;
    error.Max = std::max(error.Max, angle);
    maxCurvature = std::max({ maxCurvature, std::abs(truth.K1), std::abs(truth.K2) });
  }
  error.Rms = std::sqrt(sum / count);
  error.Scale = mesh.MeanEdgeLength() * maxCurvature;
  return error;
}

// Measured (see Documentation/mesh-core.md): on irregular meshes both weightings converge at
// first order; angle weighting has about half the error of area weighting.
TEST(VertexNormals, ConvergeOnIrregularMeshes)
{
  const auto ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  const auto torus = testing::MakeTorus(2.0, 0.7);
  const auto roof = testing::MakeDefaultRoof();
  for (const testing::AnalyticSurface* surface : { ellipsoid.get(), torus.get(), roof.get() })
  {
    SCOPED_TRACE(surface->Name());
    const NormalError angleCoarse = MeasureNormals(*surface, 1000, NormalWeighting::Angle);
    const NormalError angleFine = MeasureNormals(*surface, 4000, NormalWeighting::Angle);
    const NormalError areaCoarse = MeasureNormals(*surface, 1000, NormalWeighting::Area);
    const NormalError areaFine = MeasureNormals(*surface, 4000, NormalWeighting::Area);
    // Half the edge length: the error at least halves, give or take irregularity.
    EXPECT_LT(angleFine.Rms, 0.6 * angleCoarse.Rms);
    EXPECT_LT(areaFine.Rms, 0.6 * areaCoarse.Rms);
    EXPECT_LT(angleFine.Rms, 0.8 * areaFine.Rms) << "angle weighting is the better default";
    EXPECT_LT(angleFine.Max, 0.2 * angleFine.Scale);
  }
}

TEST(VertexNormals, OutwardOnClosedMeshesAndZeroWhereUnused)
{
  GeneratedMesh generated = testing::MakeSphere(2.0)->Mesh(600, 2);
  generated.Coordinates.conservativeResize(3, generated.Coordinates.cols() + 1);
  generated.Coordinates.col(generated.Coordinates.cols() - 1).setConstant(5.0);
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const Points normals = ComputeVertexNormals(mesh);
  for (Index v = 0; v + 1 < mesh.NumVertices(); ++v)
  {
    EXPECT_GT(normals.col(v).dot(mesh.Point(v)), 0.99 * mesh.Point(v).norm());
  }
  EXPECT_EQ(normals.col(mesh.NumVertices() - 1), Eigen::Vector3d::Zero());
}

TEST(VertexNormals, AngleWeightingIgnoresHowAFaceIsSplit)
{
  // A vertex with four faces; one of them split in two coplanar faces by a point on its far
  // edge. The normal is a property of the surface, not of its tessellation: no change.
  Points points(3, 6);
  points.col(0) = Eigen::Vector3d(0, 0, 1);
  points.col(1) = Eigen::Vector3d(1, 0, 0);
  points.col(2) = Eigen::Vector3d(0, 1, 0.3);
  points.col(3) = Eigen::Vector3d(-1, 0, 0.1);
  points.col(4) = Eigen::Vector3d(0, -1, 0);
  points.col(5) = 0.5 * (points.col(1) + points.col(2));
  const std::vector<Face> four{ { 0, 1, 2 }, { 0, 2, 3 }, { 0, 3, 4 }, { 0, 4, 1 } };
  std::vector<Face> five{ { 0, 1, 5 }, { 0, 5, 2 }, { 0, 2, 3 }, { 0, 3, 4 }, { 0, 4, 1 } };
  Points fourPoints = points.leftCols(5);
  const Eigen::Vector3d before = ComputeVertexNormals(TriangleMesh(fourPoints, four)).col(0);
  const Eigen::Vector3d after = ComputeVertexNormals(TriangleMesh(points, five)).col(0);
  EXPECT_LT((before - after).norm(), 1e-14);
}

} // namespace
} // namespace pqmesh
