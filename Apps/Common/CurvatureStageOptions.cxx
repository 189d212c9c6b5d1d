// Stage 1's options as pqmesh and pqmesh-studio register and apply them, and its summary.
#include "StageOptions.h"

#include "vtkPQArrayNames.h"

#include "vtkPQCurvatureTensor.h"
#include "vtkPQMeshValidator.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <chrono>
#include <iomanip>
#include <iostream>

namespace pqmesh
{
namespace cli
{

void CurvatureOptionsForCli::Register(CLI::App* sub)
{
  sub
    ->add_option("--method", Method,
      "Estimator: jet (local polynomial fit, the most accurate on clean meshes), face (per-face "
      "tensors, the fastest), ii (integral invariants, for noisy input)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "jet", "face", "ii" }));
  sub
    ->add_option("--radius", Radius,
      "Integral-invariant radius in model units (0: --radius-factor mean edge lengths)")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::RadiusRange));
  sub
    ->add_option("--radius-factor", RadiusFactor,
      "Integral-invariant radius in mean edge lengths when --radius is 0 (raise it for noisy "
      "input: Documentation/curvature.md)")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::RadiusFactorRange));
  sub
    ->add_option("--domain", Domain,
      "Integral-invariant domain: patch (surface patch, robust to noise) or ball (ball "
      "neighbourhood, the thesis' PCA)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "patch", "ball" }));
  sub
    ->add_option("--patch-degree", PatchDegree,
      "Degree of the integral-invariant patch fit, 2 to 4 (4 for large radii on noisy input)")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::PatchDegreeRange));
  sub
    ->add_option("--scales", Scales,
      "Multi-scale integral invariants: radii tried per vertex, from the radius up by "
      "--scale-ratio; each vertex keeps the largest that agrees with the smaller ones (1: off)")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::ScalesRange));
  sub->add_option("--scale-ratio", ScaleRatio, "Ratio of consecutive multi-scale radii")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::ScaleRatioRange));
  sub
    ->add_option("--confidence", Confidence,
      "Multi-scale agreement, in standard deviations of the estimated noise")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::ConfidenceFactorRange));
  sub->add_option("--degree", Degree, "Jet degree (2 or 3)")
    ->capture_default_str()
    ->check(InRange(JetFitOptions::DegreeRange));
  sub->add_option("--rings", Rings, "Rings of neighbours the jet is fitted to")
    ->capture_default_str()
    ->check(InRange(JetFitOptions::RingsRange));
  sub
    ->add_option(
      "--smooth", Smooth, "Iterations of confidence-weighted Laplacian smoothing of the tensors")
    ->capture_default_str()
    ->check(InRange(CurvatureOptions::SmoothingIterationsRange));
}

void CurvatureOptionsForCli::Apply(vtkPQCurvatureTensor* filter) const
{
  if (Scales > 1 && Domain == "ball")
  {
    throw CommandError(kUsage, "--scales needs --domain patch");
  }
  filter->SetMethod(Method == "face" ? vtkPQCurvatureTensor::FACE_TENSORS
                    : Method == "ii" ? vtkPQCurvatureTensor::INTEGRAL_INVARIANTS
                                     : vtkPQCurvatureTensor::JET_FIT);
  filter->SetRadius(Radius);
  filter->SetRadiusFactor(RadiusFactor);
  filter->SetIntegralInvariantDomain(
    Domain == "ball" ? vtkPQCurvatureTensor::BALL : vtkPQCurvatureTensor::PATCH);
  filter->SetPatchDegree(PatchDegree);
  filter->SetScales(Scales);
  filter->SetScaleRatio(ScaleRatio);
  filter->SetScaleConfidence(Confidence);
  filter->SetJetDegree(Degree);
  filter->SetJetRings(Rings);
  filter->SetSmoothingIterations(Smooth);
}

std::string CurvatureSummary(vtkPolyData* surface)
{
  vtkFieldData* fd = surface->GetFieldData();
  vtkDataArray* range = fd->GetArray(names::CurvatureRange);
  vtkDataArray* invalid = fd->GetArray(names::NumberOfInvalidCurvatures);
  std::ostringstream out;
  out << std::setprecision(4) << "k1 in [" << range->GetComponent(0, 0) << ", "
      << range->GetComponent(1, 0) << "], k2 in [" << range->GetComponent(2, 0) << ", "
      << range->GetComponent(3, 0) << "], " << static_cast<long long>(invalid->GetTuple1(0))
      << " of " << surface->GetNumberOfPoints() << " vertices invalid";
  return out.str();
}

} // namespace cli
} // namespace pqmesh
