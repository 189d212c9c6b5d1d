#include "Lines/CurvatureLineTracing.h"

#include "Lines/LineTracer.h"
#include "Mesh/TriangleGeometry.h"
#include "Support/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <string>

namespace pqmesh
{
namespace lines
{

void CheckInput(const TriangleMesh& mesh, const PrincipalFieldView& field,
  const PrincipalFieldView& surface, const LineTracingOptions& o)
{
  const Index n = mesh.NumVertices();
  for (const PrincipalFieldView* view : { &field, &surface })
  {
    if (view->Normals.cols() != n || view->Curvatures.cols() != n ||
        view->Directions1.cols() != n || view->Directions2.cols() != n ||
        static_cast<Index>(view->Valid.size()) != n)
    {
      throw InputError("curvature line tracing: a tensor field has " +
                       std::to_string(view->Normals.cols()) + " vertices, the mesh " +
                       std::to_string(n));
    }
  }
  const auto require = [](bool ok, const char* what)
  {
    if (!ok)
    {
      throw InputError(std::string("curvature line tracing: ") + what);
    }
  };
  const auto nonNegative = [](double v) { return std::isfinite(v) && v >= 0; };
  require(nonNegative(o.Epsilon), "Epsilon must be >= 0");
  require(nonNegative(o.FlatCurvature), "FlatCurvature must be >= 0");
  require(nonNegative(o.Spacing), "Spacing must be >= 0");
  require(std::isfinite(o.StopFactor) && o.StopFactor > 0 && o.StopFactor <= 1,
    "StopFactor must be in (0, 1]");
  require(std::isfinite(o.SeedFactor) && o.SeedFactor > 0, "SeedFactor must be positive");
  require(nonNegative(o.FillFactor), "FillFactor must be >= 0");
  require(nonNegative(o.MinimumLengthFactor), "MinimumLengthFactor must be >= 0");
  require(nonNegative(o.MaximumLength), "MaximumLength must be >= 0");
  require(std::isfinite(o.IsotropyThreshold) && o.IsotropyThreshold >= 0 && o.IsotropyThreshold < 1,
    "IsotropyThreshold must be in [0, 1)");
  require(std::isfinite(o.StepFactor) && o.StepFactor >= 0.01 && o.StepFactor <= 1,
    "StepFactor must be in [0.01, 1]");
  require(std::isfinite(o.MaximumTurn) && o.MaximumTurn > 0 && o.MaximumTurn < 90,
    "MaximumTurn must be in (0, 90) degrees");
  require(o.Families >= 0 && o.Families <= 2, "Families must be 0, 1 or 2");
  require(o.MaximumLines >= 0, "MaximumLines must be >= 0");
  require(std::isfinite(o.DomainTolerance) && o.DomainTolerance > 0 && o.DomainTolerance <= 0.1,
    "DomainTolerance must be in (0, 0.1]");
  require(std::isfinite(field.CurvatureUnit) && field.CurvatureUnit > 0,
    "CurvatureUnit must be positive");
}

LineTracingResult Tracer::Run(
  const std::vector<UserSeed>& userSeeds, const Eigen::Matrix2Xd* parameters)
{
  LineTracingResult result;
  result.Epsilon = Epsilon;
  result.FlatCurvature = FlatCurvature;
  result.MaximumLength = MaximumLength;
  std::vector<double> spacings;
  for (Index v = 0; v < Mesh.NumVertices(); ++v)
  {
    if (Mesh.IsReferenced(v) && Field.Valid[v] && Surface.Valid[v])
    {
      spacings.push_back(SpacingAtVertex(v, 1));
      spacings.push_back(SpacingAtVertex(v, 2));
    }
  }
  if (!spacings.empty())
  {
    std::sort(spacings.begin(), spacings.end());
    result.MinimumSpacing = spacings.front();
    result.MedianSpacing = spacings[spacings.size() / 2];
    result.MaximumSpacing = spacings.back();
  }
  if (Mesh.NumFaces() > 0)
  {
    // Ten times the length of a whole network at the median spacing (both families).
    RejectedLengthBudget = 10 * 2 * Mesh.TotalArea() / std::max(result.MedianSpacing, MeanEdge);
    SetUpDomain(result, parameters);
    SeedInitial(userSeeds);
    RunQueue();
    FillPass();
  }
  ComputeCoverage(result);
  result.NumRejected = NumRejected;
  result.NumSeedsTried = NumSeedsTried;
  result.NumSeedsTooShort = NumSeedsTooShort;
  result.RejectionBudgetExhausted = BudgetExhausted;
  result.MinimumLengthUnreachable =
    !spacings.empty() && Options.MinimumLengthFactor * result.MinimumSpacing > MaximumLength;
  for (const TracedLine& line : Lines)
  {
    ++result.NumLines[static_cast<std::size_t>(line.Family - 1)];
  }
  result.Lines = std::move(Lines);
  result.NumSteps = PlaneSteps;
  result.NumRejectedSteps = PlaneRejected;
  Plane.reset();
  if (result.Domain == Domain::Conformal)
  {
    // Each point's (u, v), from its face's corners.
    for (TracedLine& line : result.Lines)
    {
      line.Parameters.resize(line.Points.size());
      for (std::size_t i = 0; i < line.Points.size(); ++i)
      {
        const Face& face = Mesh.GetFace(line.Faces[i]);
        const Eigen::Vector3d w = ClosestPointBarycentric(
          line.Points[i], Mesh.Point(face[0]), Mesh.Point(face[1]), Mesh.Point(face[2]));
        line.Parameters[i] =
          w[0] * Uv.col(face[0]) + w[1] * Uv.col(face[1]) + w[2] * Uv.col(face[2]);
      }
    }
  }
  result.Parameters = std::move(Uv);
  ReportProgress(Progress, 1.0);
  return result;
}

} // namespace lines

LineTracingResult TraceCurvatureLines(const TriangleMesh& mesh, const PrincipalFieldView& field,
  const PrincipalFieldView& surface, const std::vector<Umbilic>& umbilics,
  const LineTracingOptions& options, const std::vector<UserSeed>& seeds,
  const ProgressCallback& progress, const Eigen::Matrix2Xd* parameters)
{
  lines::CheckInput(mesh, field, surface, options);
  for (const UserSeed& seed : seeds)
  {
    if (!seed.Position.allFinite())
    {
      throw InputError("curvature line tracing: a seed point has a non-finite coordinate");
    }
    if (seed.Family < 0 || seed.Family > 2)
    {
      throw InputError("curvature line tracing: a seed's family must be 0, 1 or 2");
    }
  }
  for (const Umbilic& u : umbilics)
  {
    if (u.Face < 0 || u.Face >= mesh.NumFaces() || u.NumSeparatrices < 0 || u.NumSeparatrices > 3 ||
        !u.Position.allFinite() || !u.Barycentric.allFinite())
    {
      throw InputError("curvature line tracing: an umbilic has a face outside the mesh, more "
                       "than three separatrices or a non-finite position");
    }
    for (int s = 0; s < u.NumSeparatrices; ++s)
    {
      if (!u.Separatrices[s].allFinite())
      {
        throw InputError("curvature line tracing: an umbilic has a non-finite separatrix");
      }
    }
  }
  ReportProgress(progress, 0.0);
  lines::Tracer tracer(mesh, field, surface, umbilics, options, progress);
  return tracer.Run(seeds, parameters);
}

} // namespace pqmesh
