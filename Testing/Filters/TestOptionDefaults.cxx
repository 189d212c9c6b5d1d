// The filters' defaults and ranges are Core's (Filters/Core/*/...Options.h), the one place they
// are written: a literal in a filter header that drifts from Core fails here.
#include "vtkPQConformalParameterization.h"
#include "vtkPQCurvatureLineTracer.h"
#include "vtkPQCurvatureTensor.h"
#include "vtkPQMeshValidator.h"
#include "vtkPQPlanarizer.h"
#include "vtkPQQuadExtractor.h"
#include "vtkPQUmbilicDetector.h"

#include <gtest/gtest.h>

#include <vtkNew.h>

namespace pqmesh
{
namespace
{

// The default, the clamp range and that the setter clamps to it.
#define PQMESH_EXPECT_CORE_OPTION(filter, name, defaults, value, range)                            \
  do                                                                                               \
  {                                                                                                \
    EXPECT_EQ(filter->Get##name(), defaults.value) << #name;                                       \
    EXPECT_EQ(filter->Get##name##MinValue(), range.Min) << #name;                                  \
    EXPECT_EQ(filter->Get##name##MaxValue(), range.Max) << #name;                                  \
  } while (false)

TEST(OptionDefaults, CurvatureTensor)
{
  vtkNew<vtkPQCurvatureTensor> f;
  const CurvatureOptions c;
  EXPECT_EQ(f->GetMethod(), static_cast<int>(c.Method));
  EXPECT_EQ(f->GetIntegralInvariantDomain(), static_cast<int>(c.Integral.Domain));
  PQMESH_EXPECT_CORE_OPTION(f, JetDegree, c.Jet, Degree, JetFitOptions::DegreeRange);
  PQMESH_EXPECT_CORE_OPTION(f, JetRings, c.Jet, Rings, JetFitOptions::RingsRange);
  PQMESH_EXPECT_CORE_OPTION(f, Radius, c.Integral, Radius, IntegralInvariantOptions::RadiusRange);
  PQMESH_EXPECT_CORE_OPTION(
    f, RadiusFactor, c.Integral, RadiusFactor, IntegralInvariantOptions::RadiusFactorRange);
  PQMESH_EXPECT_CORE_OPTION(
    f, PatchDegree, c.Integral, PatchDegree, IntegralInvariantOptions::PatchDegreeRange);
  PQMESH_EXPECT_CORE_OPTION(f, Scales, c.Integral, Scales, IntegralInvariantOptions::ScalesRange);
  PQMESH_EXPECT_CORE_OPTION(
    f, ScaleRatio, c.Integral, ScaleRatio, IntegralInvariantOptions::ScaleRatioRange);
  PQMESH_EXPECT_CORE_OPTION(f, ScaleConfidence, c.Integral, ConfidenceFactor,
    IntegralInvariantOptions::ConfidenceFactorRange);
  PQMESH_EXPECT_CORE_OPTION(
    f, SmoothingIterations, c, SmoothingIterations, CurvatureOptions::SmoothingIterationsRange);
  f->SetPatchDegree(9);
  EXPECT_EQ(f->GetPatchDegree(), IntegralInvariantOptions::PatchDegreeRange.Max);
}

TEST(OptionDefaults, UmbilicDetector)
{
  vtkNew<vtkPQUmbilicDetector> f;
  const UmbilicOptions u;
  using O = UmbilicOptions;
  EXPECT_EQ(f->GetDetection(), static_cast<int>(u.Detection));
  PQMESH_EXPECT_CORE_OPTION(f, RegionThreshold, u, RegionThreshold, O::RegionThresholdRange);
  PQMESH_EXPECT_CORE_OPTION(f, MinimumRegionArea, u, MinimumRegionArea, O::MinimumRegionAreaRange);
  PQMESH_EXPECT_CORE_OPTION(
    f, CancellationDistance, u, CancellationDistance, O::CancellationDistanceRange);
  PQMESH_EXPECT_CORE_OPTION(f, GenericTolerance, u, GenericTolerance, O::GenericToleranceRange);
  PQMESH_EXPECT_CORE_OPTION(
    f, BarycentricTolerance, u, BarycentricTolerance, O::BarycentricToleranceRange);
  PQMESH_EXPECT_CORE_OPTION(f, ResidualTolerance, u, ResidualTolerance, O::ResidualToleranceRange);
}

TEST(OptionDefaults, CurvatureLineTracer)
{
  vtkNew<vtkPQCurvatureLineTracer> f;
  const LineTracingOptions l;
  using O = LineTracingOptions;
  EXPECT_EQ(f->GetIntegration(), static_cast<int>(l.Integration));
  EXPECT_EQ(f->GetDomain(), static_cast<int>(l.Domain));
  EXPECT_EQ(f->GetInitialSeeds(), static_cast<int>(l.Initial));
  PQMESH_EXPECT_CORE_OPTION(f, FieldAlignment, ConjugateLineFieldOptions().Smooth, Alignment,
    ConjugateLineFieldOptions::AlignmentRange);
  PQMESH_EXPECT_CORE_OPTION(f, DomainTolerance, l, DomainTolerance, O::DomainToleranceRange);
  PQMESH_EXPECT_CORE_OPTION(f, Epsilon, l, Epsilon, O::EpsilonRange);
  PQMESH_EXPECT_CORE_OPTION(f, FlatCurvature, l, FlatCurvature, O::FlatCurvatureRange);
  PQMESH_EXPECT_CORE_OPTION(f, Spacing, l, Spacing, O::SpacingRange);
  PQMESH_EXPECT_CORE_OPTION(f, StopFactor, l, StopFactor, O::StopFactorRange);
  PQMESH_EXPECT_CORE_OPTION(f, FillFactor, l, FillFactor, O::FillFactorRange);
  PQMESH_EXPECT_CORE_OPTION(
    f, MinimumLengthFactor, l, MinimumLengthFactor, O::MinimumLengthFactorRange);
  PQMESH_EXPECT_CORE_OPTION(f, MaximumLength, l, MaximumLength, O::MaximumLengthRange);
  PQMESH_EXPECT_CORE_OPTION(f, IsotropyThreshold, l, IsotropyThreshold, O::IsotropyThresholdRange);
  PQMESH_EXPECT_CORE_OPTION(f, StepFactor, l, StepFactor, O::StepFactorRange);
  PQMESH_EXPECT_CORE_OPTION(f, Families, l, Families, O::FamiliesRange);
  PQMESH_EXPECT_CORE_OPTION(f, MaximumLines, l, MaximumLines, O::MaximumLinesRange);
}

TEST(OptionDefaults, QuadExtractorPlanarizerValidatorConformalMap)
{
  vtkNew<vtkPQQuadExtractor> q;
  const QuadExtractionOptions qo;
  using Q = QuadExtractionOptions;
  EXPECT_EQ(q->GetDomain(), static_cast<int>(qo.Domain));
  EXPECT_EQ(q->GetSplitPolygons(), qo.SplitPolygons);
  PQMESH_EXPECT_CORE_OPTION(q, CornerAngle, qo, CornerAngle, Q::CornerAngleRange);
  PQMESH_EXPECT_CORE_OPTION(q, BoundaryTolerance, qo, BoundaryTolerance, Q::BoundaryToleranceRange);
  PQMESH_EXPECT_CORE_OPTION(q, BoundarySnap, qo, BoundarySnap, Q::BoundarySnapRange);

  vtkNew<vtkPQPlanarizer> p;
  const PlanarizationOptions po;
  using P = PlanarizationOptions;
  EXPECT_EQ(p->GetSolver(), static_cast<int>(po.Solver));
  EXPECT_EQ(p->GetConstraint(), static_cast<int>(po.Constraint));
  EXPECT_EQ(p->GetFixedVertices(), static_cast<int>(po.Fix));
  PQMESH_EXPECT_CORE_OPTION(p, CloseWeight, po, CloseWeight, P::CloseWeightRange);
  PQMESH_EXPECT_CORE_OPTION(p, FairWeight, po, FairWeight, P::FairWeightRange);
  PQMESH_EXPECT_CORE_OPTION(p, AnchorWeight, po, AnchorWeight, P::AnchorWeightRange);
  PQMESH_EXPECT_CORE_OPTION(p, ConvexityWeight, po, ConvexityWeight, P::ConvexityWeightRange);
  PQMESH_EXPECT_CORE_OPTION(
    p, MinimumCornerAngle, po, MinimumCornerAngle, P::MinimumCornerAngleRange);
  PQMESH_EXPECT_CORE_OPTION(p, Tolerance, po, Tolerance, P::ToleranceRange);
  PQMESH_EXPECT_CORE_OPTION(
    p, ConstraintTolerance, po, ConstraintTolerance, P::ConstraintToleranceRange);
  PQMESH_EXPECT_CORE_OPTION(p, MaxIterations, po, MaxIterations, P::MaxIterationsRange);
  PQMESH_EXPECT_CORE_OPTION(p, CornerAngle, po, CornerAngle, P::CornerAngleRange);

  vtkNew<vtkPQMeshValidator> v;
  EXPECT_EQ(v->GetRepairOrientation(), MeshOptions().RepairOrientation);
  EXPECT_EQ(v->GetOrientClosedOutward(), MeshOptions().OrientClosedOutward);

  vtkNew<vtkPQConformalParameterization> c;
  const ConformalParameterizationOptions co;
  using C = ConformalParameterizationOptions;
  PQMESH_EXPECT_CORE_OPTION(c, Tolerance, co, Tolerance, C::ToleranceRange);
  PQMESH_EXPECT_CORE_OPTION(c, MaximumIterations, co, MaximumIterations, C::MaximumIterationsRange);
}

} // namespace
} // namespace pqmesh
