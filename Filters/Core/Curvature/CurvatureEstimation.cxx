#include "Curvature/CurvatureEstimation.h"

#include "Curvature/CurvatureSmoothing.h"
#include "Curvature/FaceTensorCurvature.h"
#include "Mesh/VertexNormals.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace pqmesh
{

const char* ToString(CurvatureMethod method)
{
  switch (method)
  {
    case CurvatureMethod::JetFit:
      return "jet";
    case CurvatureMethod::FaceTensors:
      return "face";
    case CurvatureMethod::IntegralInvariants:
      return "ii";
    case CurvatureMethod::Automatic:
      return "auto";
  }
  return "unknown";
}

bool ParseCurvatureMethod(const std::string& text, CurvatureMethod& method)
{
  for (CurvatureMethod m : { CurvatureMethod::JetFit, CurvatureMethod::FaceTensors,
         CurvatureMethod::IntegralInvariants, CurvatureMethod::Automatic })
  {
    if (text == ToString(m))
    {
      method = m;
      return true;
    }
  }
  return false;
}

double AutomaticRadiusFactor(double level)
{
  return std::clamp(13 * std::pow(std::max(level, 0.0) / 0.1, 1.0 / 6), 6.0, 16.0);
}

CurvatureOptions ChooseCurvatureOptions(const CurvatureOptions& requested, double level)
{
  CurvatureOptions chosen = requested;
  if (requested.Method != CurvatureMethod::Automatic)
  {
    return chosen;
  }
  if (!(level >= kCleanNoiseLevel))
  {
    chosen.Method = CurvatureMethod::JetFit;
    return chosen;
  }
  chosen.Method = CurvatureMethod::IntegralInvariants;
  chosen.Integral.Domain = IntegralInvariantDomain::Patch;
  chosen.Integral.Radius = 0;
  chosen.Integral.RadiusFactor = AutomaticRadiusFactor(level);
  chosen.Integral.PatchDegree = 4;
  chosen.Integral.FrameDegree = 3;
  chosen.Integral.Scales = 1;
  if (chosen.SmoothingIterations == 0)
  {
    chosen.SmoothingIterations = 2;
  }
  return chosen;
}

const char* ToString(CurvatureChoiceReason reason)
{
  switch (reason)
  {
    case CurvatureChoiceReason::Requested:
      return "requested";
    case CurvatureChoiceReason::Clean:
      return "clean input";
    case CurvatureChoiceReason::Noisy:
      return "noisy input";
    case CurvatureChoiceReason::Unresolved:
      return "surface detail, not noise";
  }
  return "unknown";
}

namespace
{

// The estimator `options.Method` names (not Automatic).
CurvatureField RunEstimator(
  const TriangleMesh& mesh, const Points& normals, const CurvatureOptions& options)
{
  switch (options.Method)
  {
    case CurvatureMethod::FaceTensors:
    {
      FaceTensorOptions face;
      face.Progress = options.Progress;
      return EstimateCurvatureByFaceTensors(mesh, normals, face);
    }
    case CurvatureMethod::IntegralInvariants:
    {
      IntegralInvariantOptions integral = options.Integral;
      integral.Progress = options.Progress;
      return EstimateCurvatureByIntegralInvariants(mesh, normals, integral);
    }
    default:
    {
      JetFitOptions jet = options.Jet;
      jet.Progress = options.Progress;
      return EstimateCurvatureByJetFit(mesh, normals, jet);
    }
  }
}

// The radius each vertex's estimate depends on (CurvatureChoice::Scale).
double EstimateScale(const CurvatureOptions& options, double h)
{
  switch (options.Method)
  {
    case CurvatureMethod::JetFit:
      return options.Jet.Rings * h;
    case CurvatureMethod::IntegralInvariants:
      return (options.Integral.Radius > 0 ? options.Integral.Radius
                                          : options.Integral.RadiusFactor * h) *
             std::pow(options.Integral.ScaleRatio, std::max(0, options.Integral.Scales - 1));
    default:
      return h;
  }
}

// The largest of the radius factors start, 0.85 start, 0.85² start, ... (down to
// kMinAutomaticRadiusFactor) at which the quartic graph still explains the surface up to its
// noise (MedianFitResidual at most kResolvedResidualRatio times Sigma); 0 if none does.
double ResolvedRadiusFactor(
  const TriangleMesh& mesh, const Points& normals, const NoiseEstimate& noise, double start)
{
  for (double factor = start; factor >= kMinAutomaticRadiusFactor * (1 - 1e-12); factor *= 0.85)
  {
    const double residual =
      MedianFitResidual(mesh, normals, factor * noise.MeanEdgeLength, 4, kResolutionSamples);
    if (residual <= kResolvedResidualRatio * noise.Sigma)
    {
      return factor;
    }
  }
  return 0;
}

} // namespace

CurvatureField EstimateCurvature(
  const TriangleMesh& mesh, const CurvatureOptions& requested, CurvatureChoice* choice)
{
  if (requested.SmoothingIterations < 0)
  {
    throw InputError("the number of smoothing iterations cannot be negative");
  }
  if (requested.Jet.Degree < 2 || requested.Jet.Degree > 3 || requested.Jet.Rings < 1)
  {
    throw InputError("the jet fit needs degree 2 or 3 and at least one ring");
  }
  const Points normals = ComputeVertexNormals(mesh);
  const NoiseEstimate noise = EstimateNoise(mesh, normals);
  CurvatureOptions options = ChooseCurvatureOptions(requested, noise.Level);
  CurvatureChoiceReason reason =
    requested.Method != CurvatureMethod::Automatic ? CurvatureChoiceReason::Requested
    : options.Method == CurvatureMethod::JetFit    ? CurvatureChoiceReason::Clean
                                                   : CurvatureChoiceReason::Noisy;
  if (reason == CurvatureChoiceReason::Noisy)
  {
    const double factor = ResolvedRadiusFactor(mesh, normals, noise, options.Integral.RadiusFactor);
    if (factor > 0)
    {
      options.Integral.RadiusFactor = factor;
    }
    else
    {
      // The small fits' residual is the surface's own detail at this resolution, not noise
      // (bumpytorus.stl, torus.obj): a radius that averaged it out would average the shape out.
      options = requested;
      options.Method = CurvatureMethod::JetFit;
      reason = CurvatureChoiceReason::Unresolved;
    }
  }
  CurvatureField field = RunEstimator(mesh, normals, options);
  // A component too small to have a shape (a lone triangle, a sliver) has no curvature to speak
  // of, whatever an estimator makes of its few points.
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Index component = mesh.VertexComponent(v);
    if (component != kInvalidIndex && mesh.Component(component).NumVertices < kMinComponentVertices)
    {
      field.SetInvalid(v, normals.col(v));
    }
  }
  SmoothCurvatureField(mesh, field, options.SmoothingIterations);
  if (choice)
  {
    choice->Options = options;
    choice->Options.Progress = nullptr;
    choice->Noise = noise;
    choice->Reason = reason;
    choice->Scale = EstimateScale(options, noise.MeanEdgeLength);
  }
  return field;
}

} // namespace pqmesh
