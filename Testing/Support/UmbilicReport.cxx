#include "UmbilicReport.h"

#include <algorithm>
#include <limits>
#include <random>
#include <sstream>

namespace pqmesh
{
namespace testing
{

UmbilicResult Detect(const TriangleMesh& mesh, const CurvatureField& field,
  const UmbilicOptions& options, const std::vector<Eigen::Vector3d>& manual)
{
  const PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
    field.Directions2, field.Valid };
  return DetectUmbilics(mesh, view, options, manual);
}

UmbilicResult DetectRelative(const TriangleMesh& mesh, const CurvatureField& surface,
  const RelativeCurvatureField& relative, double unit, const UmbilicOptions& options)
{
  const PrincipalFieldView view{ surface.Normals, relative.Curvatures, relative.Directions1,
    relative.Directions2, relative.Valid, unit };
  return DetectUmbilics(mesh, view, options);
}

int Count(const UmbilicResult& result, UmbilicType type)
{
  return static_cast<int>(std::count_if(result.Umbilics.begin(), result.Umbilics.end(),
    [type](const Umbilic& u) { return u.Type == type; }));
}

std::string Describe(const UmbilicResult& result)
{
  std::ostringstream out;
  out << result.Umbilics.size() << " umbilics (" << Count(result, kWedge) << " wedges, "
      << Count(result, kTrisector) << " trisectors, " << Count(result, kNotGeneric)
      << " not generic), " << result.Regions.size() << " regions, " << result.CancelledPairs.size()
      << " cancelled pairs, index sum " << result.IndexSum << ", skipped "
      << result.NumSkippedFaces;
  for (const Umbilic& u : result.Umbilics)
  {
    out << "\n  " << u.Position.transpose() << " type " << u.Type << " index " << u.IndexValue
        << " separatrices " << u.NumSeparatrices << " rel.delta " << u.RelativeDelta << " residual "
        << u.Residual;
  }
  return out.str();
}

double WorstPositionError(const UmbilicResult& result, const std::vector<KnownUmbilic>& truth)
{
  double worst = 0;
  for (const KnownUmbilic& known : truth)
  {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Umbilic& u : result.Umbilics)
    {
      nearest = std::min(nearest, (u.Position - known.Position).norm());
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

TriangleMesh RandomBlob(int genus, std::uint64_t seed, int vertices, double noise)
{
  const auto base = genus == 0 ? MakeSphere(1.0) : MakeTorus(1.6, 0.7);
  GeneratedMesh generated = base->Mesh(vertices, seed);
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal;
  std::vector<std::pair<Eigen::Vector3d, double>> bumps;
  for (int i = 0; i < 6; ++i)
  {
    Eigen::Vector3d centre(normal(random), normal(random), normal(random));
    centre = centre.normalized() * (genus == 0 ? 1.0 : 1.6);
    bumps.emplace_back(centre, 0.12 * normal(random));
  }
  Points moved = generated.Coordinates;
  for (Eigen::Index v = 0; v < moved.cols(); ++v)
  {
    const Eigen::Vector3d p = generated.Coordinates.col(v);
    double offset = 0;
    for (const auto& [centre, height] : bumps)
    {
      offset += height * std::exp(-(p - centre).squaredNorm() / 0.5);
    }
    moved.col(v) = p + offset * base->TruthAt(p).Normal;
  }
  generated.Coordinates = moved;
  if (noise > 0)
  {
    AddNormalNoise(generated, *base, noise, seed + 100);
  }
  return TriangleMesh(generated.Coordinates, generated.Faces);
}

} // namespace testing
} // namespace pqmesh
