// Translational nets v_ij = a_i + b_j: quad meshes whose faces are planar by construction
// (thesis section 4), on the translational surface z = f(x) + g(y), for the planarization tests
// and benchmarks.
#pragma once

#include "AnalyticSurfaces.h"
#include "Mesh/PolygonMesh.h"
#include "Mesh/TriangleMesh.h"

#include <cstdint>

namespace pqmesh
{
namespace testing
{

/// z = 0.3 sin(1.3 x) + 0.15 y² (translational: a function of x plus a function of y).
HeightSample TranslationalHeight(double x, double y);

/// A rows × columns quad grid of the surface over [-1, 1]², unevenly spaced (seeded jitter of
/// the rows and columns, so the quads are not all alike), every quad planar.
PolygonMesh TranslationalNet(int rows, int columns, std::uint64_t seed);

/// An irregular triangle mesh of the same surface over a disc of radius 1.6 (it covers the
/// net), with about `vertices` vertices.
TriangleMesh TranslationalReference(int vertices, std::uint64_t seed = 7);

/// Adds Gaussian noise of standard deviation `sigma` to every coordinate (seeded).
void AddCoordinateNoise(PolygonMesh& mesh, double sigma, std::uint64_t seed);

} // namespace testing
} // namespace pqmesh
