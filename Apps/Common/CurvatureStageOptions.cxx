// Stage 1's options as pqmesh and pqmesh-studio register and apply them, and its summary.
#include "StageOptions.h"

#include "vtkPQArrayNames.h"

#include "vtkPQConversion.h"
#include "vtkPQCurvatureTensor.h"
#include "vtkPQMeshValidator.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <algorithm>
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
      "Estimator: auto (estimates the noise: jet on clean input, else ii with a quartic patch at "
      "a radius that grows with the noise; an ii or jet option given picks that method), jet "
      "(local polynomial fit, the most accurate on clean meshes), face (per-face tensors, the "
      "fastest), ii (integral invariants, for noisy input)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "auto", "jet", "face", "ii" }));
  IntegralOptionGiven = JetOptionGiven = false;
  const auto integral = [this](const std::string&) { IntegralOptionGiven = true; };
  const auto jet = [this](const std::string&) { JetOptionGiven = true; };
  sub
    ->add_option("--radius", Radius,
      "Integral-invariant radius in model units (0: --radius-factor mean edge lengths)")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::RadiusRange))
    ->each(integral);
  sub
    ->add_option("--radius-factor", RadiusFactor,
      "Integral-invariant radius in mean edge lengths when --radius is 0 (raise it for noisy "
      "input: Documentation/curvature.md)")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::RadiusFactorRange))
    ->each(integral);
  sub
    ->add_option("--domain", Domain,
      "Integral-invariant domain: patch (surface patch, robust to noise) or ball (ball "
      "neighbourhood, the thesis' PCA)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "patch", "ball" }))
    ->each(integral);
  sub
    ->add_option("--patch-degree", PatchDegree,
      "Degree of the integral-invariant patch fit, 2 to 4 (4 for large radii on noisy input)")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::PatchDegreeRange))
    ->each(integral);
  sub
    ->add_option("--frame-degree", FrameDegree,
      "Degree of the fit over the same patch that gives the normal and principal directions, 2 "
      "up to --patch-degree (0: the patch degree; 3 with --patch-degree 4 halves the direction "
      "error on noisy input)")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::FrameDegreeRange))
    ->each(integral);
  sub
    ->add_option("--scales", Scales,
      "Multi-scale integral invariants: radii tried per vertex, from the radius up by "
      "--scale-ratio; each vertex keeps the largest that agrees with the smaller ones (1: off)")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::ScalesRange))
    ->each(integral);

  sub->add_option("--scale-ratio", ScaleRatio, "Ratio of consecutive multi-scale radii")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::ScaleRatioRange))
    ->each(integral);
  sub
    ->add_option("--confidence", Confidence,
      "Multi-scale agreement, in standard deviations of the estimated noise")
    ->capture_default_str()
    ->check(InRange(IntegralInvariantOptions::ConfidenceFactorRange))
    ->each(integral);
  sub->add_option("--degree", Degree, "Jet degree (2 or 3)")
    ->capture_default_str()
    ->check(InRange(JetFitOptions::DegreeRange))
    ->each(jet);
  sub->add_option("--rings", Rings, "Rings of neighbours the jet is fitted to")
    ->capture_default_str()
    ->check(InRange(JetFitOptions::RingsRange))
    ->each(jet);
  sub
    ->add_option("--smooth", Smooth,
      "Iterations of confidence-weighted Laplacian smoothing of the tensors (auto on noisy "
      "input: 2 when 0)")
    ->capture_default_str()
    ->check(InRange(CurvatureOptions::SmoothingIterationsRange));
}

std::string CurvatureOptionsForCli::RequestedMethod() const
{
  if (Method != "auto")
  {
    return Method;
  }
  return IntegralOptionGiven ? "ii" : JetOptionGiven ? "jet" : "auto";
}

void CurvatureOptionsForCli::Apply(vtkPQCurvatureTensor* filter) const
{
  if (Scales > 1 && Domain == "ball")
  {
    throw CommandError(kUsage, "--scales needs --domain patch");
  }
  if (FrameDegree > PatchDegree)
  {
    throw CommandError(kUsage, "--frame-degree cannot exceed --patch-degree");
  }
  const std::string method = RequestedMethod();
  filter->SetMethod(method == "face"  ? vtkPQCurvatureTensor::FACE_TENSORS
                    : method == "ii"  ? vtkPQCurvatureTensor::INTEGRAL_INVARIANTS
                    : method == "jet" ? vtkPQCurvatureTensor::JET_FIT
                                      : vtkPQCurvatureTensor::AUTOMATIC);
  filter->SetRadius(Radius);
  filter->SetRadiusFactor(RadiusFactor);
  filter->SetIntegralInvariantDomain(
    Domain == "ball" ? vtkPQCurvatureTensor::BALL : vtkPQCurvatureTensor::PATCH);
  filter->SetPatchDegree(PatchDegree);
  filter->SetFrameDegree(FrameDegree);
  filter->SetScales(Scales);
  filter->SetScaleRatio(ScaleRatio);
  filter->SetScaleConfidence(Confidence);
  filter->SetJetDegree(Degree);
  filter->SetJetRings(Rings);
  filter->SetSmoothingIterations(Smooth);
}

std::string CurvatureOptionsForCli::ChoiceSummary(vtkPolyData* surface) const
{
  vtkFieldData* fd = surface->GetFieldData();
  const std::string ran = convert::FieldString(fd, names::CurvatureMethod);
  const double level = FieldValue(surface, names::NoiseLevel);
  const bool automatic = RequestedMethod() == "auto";
  std::ostringstream out;
  out << (automatic ? "auto: " : "") << ran << ", noise " << FormatNumber(level, 2) << "h";
  if (automatic && ran == "ii")
  {
    CurvatureOptions requested;
    requested.SmoothingIterations = Smooth;
    const CurvatureOptions chosen = ChooseCurvatureOptions(requested, level);
    out << ", quartic patch " << std::fixed << std::setprecision(1)
        << FieldValue(surface, names::CurvatureScale) / FieldValue(surface, names::MeanEdgeLength)
        << "h, cubic frame, " << chosen.SmoothingIterations << " smoothing steps";
  }
  const std::string reason = convert::FieldString(fd, names::CurvatureChoice);
  if (automatic && ran == "jet" && reason != "clean input")
  {
    out << " (" << reason << ")";
  }
  return out.str();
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
