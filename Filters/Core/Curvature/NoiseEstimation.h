// The noise level of a surface mesh, estimated from the data: what `CurvatureMethod::Automatic`
// chooses the estimator and its scale by.
//
// A smooth surface is locally a graph h(u, v) over its tangent plane that a cubic polynomial
// matches to fourth order; vertices that lie on it leave the cubic least-squares fit over a small
// ball (RadiusFactor mean edge lengths) a residual of that order only, far below an edge length.
// Noise along the normal of standard deviation σ leaves a residual of root mean square
// σ √((N − 10) / N) over N vertices; the estimate is the median over a sample of vertices of
// the residual's root mean square corrected by √(N / (N − 10)), so features (creases, the
// boundary) that spoil some fits do not move it. Measured on irregular ellipsoid meshes with
// Gaussian normal noise of 0.02h–0.3h: within 6% of σ; clean: below 2e-4 h
// (Testing/Core/TestNoiseEstimation.cxx).
#pragma once

#include "Mesh/TriangleMesh.h"
#include "Support/OptionRange.h"

namespace pqmesh
{

struct NoiseEstimationOptions
{
  /// Vertices fitted, spread evenly over the vertex ids (every n / MaxSamples-th): the median
  /// of 2,000 fits is within a few percent of the whole mesh's.
  int MaxSamples = 2000;
  static constexpr OptionRange<int> MaxSamplesRange{ 1, kNoIntUpperBound };
  /// The ball of each fit, in mean edge lengths: about 30 vertices on a regular mesh.
  double RadiusFactor = 3.0;
  static constexpr OptionRange<double> RadiusFactorRange{ 2, 100 };
};

struct NoiseEstimate
{
  /// The estimated standard deviation of the vertices' offsets along the normal, model units.
  double Sigma = 0;
  /// Sigma in mean edge lengths (the noise level the defaults follow).
  double Level = 0;
  double MeanEdgeLength = 0;
  /// Fits the median is over (vertices with enough neighbours in their ball).
  Index NumSamples = 0;
};

/// The median, over every (n / maxSamples)-th vertex with at least twice as many vertices in
/// its ball as the fit has coefficients, of the root mean square residual of the least-squares
/// polynomial graph of `degree` (2 to 4) over the vertex normal's plane, fitted to the
/// vertices within `radius` that connect to it inside the ball, and corrected for the fit's
/// degrees of freedom. Noise alone leaves the noise's σ at every radius; a radius too large
/// for the polynomial to follow the surface leaves more (what CurvatureMethod::Automatic
/// checks its radius by). 0 when no vertex qualifies; `numSamples`, when given, receives how
/// many did.
double MedianFitResidual(const TriangleMesh& mesh, const Points& vertexNormals, double radius,
  int degree, int maxSamples, Index* numSamples = nullptr);

/// Estimates the noise of `mesh` (see above) with vertex normals `vertexNormals`: the cubic
/// MedianFitResidual at RadiusFactor mean edge lengths. A mesh with no
/// vertex that has enough neighbours (fewer than 20 in its ball) gets NumSamples 0 and Sigma 0.
/// Throws InputError for options out of range. The result does not depend on the thread count.
NoiseEstimate EstimateNoise(const TriangleMesh& mesh, const Points& vertexNormals,
  const NoiseEstimationOptions& options = {});

} // namespace pqmesh
