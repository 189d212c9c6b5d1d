// Umbilic detection in tests and peer programs: run it on a field, count, describe, measure.
#pragma once

#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureField.h"
#include "Relative/RelativeCurvature.h"
#include "Umbilics/UmbilicDetection.h"

#include <string>

namespace pqmesh
{
namespace testing
{

/// DetectUmbilics on a classical field.
UmbilicResult Detect(const TriangleMesh& mesh, const CurvatureField& field,
  const UmbilicOptions& options = {}, const std::vector<Eigen::Vector3d>& manual = {});

/// DetectUmbilics on a relative field (S's normals, R's curvature unit `unit`).
UmbilicResult DetectRelative(const TriangleMesh& mesh, const CurvatureField& surface,
  const RelativeCurvatureField& relative, double unit, const UmbilicOptions& options = {});

/// The number of isolated umbilics of a type.
int Count(const UmbilicResult& result, UmbilicType type);

/// Counts, index sum and every umbilic, for failure messages.
std::string Describe(const UmbilicResult& result);

/// The largest distance from a known umbilic to the detected one nearest to it.
double WorstPositionError(const UmbilicResult& result, const std::vector<KnownUmbilic>& truth);

/// A smooth random closed surface: a sphere (genus 0) or a torus (genus 1) displaced along its
/// normals by six Gaussian bumps of random height and place, with optional normal noise of
/// `noise` mean edge lengths.
TriangleMesh RandomBlob(int genus, std::uint64_t seed, int vertices, double noise = 0);

} // namespace testing
} // namespace pqmesh
