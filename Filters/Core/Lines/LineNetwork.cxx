#include "Lines/LineNetwork.h"

#include "Support/Text.h"

#include <algorithm>

namespace pqmesh
{

LineNetworkResult ComputeLineNetwork(const TriangleMesh& mesh, const StageFields& fields,
  const std::vector<Umbilic>* umbilics, const std::vector<UserSeed>& seeds,
  const LineNetworkOptions& options, const ProgressCallback& progress,
  const Eigen::Matrix2Xd* parameters)
{
  LineNetworkResult result;
  result.IsRelative = fields.IsRelative;
  result.Directions = options.Directions;
  const CurvatureField& classical = fields.Classical;
  const CurvatureField* lines = &fields.Field();
  double unit = fields.IsRelative ? fields.Unit : 1.0;
  ReportProgress(progress, 0.0);
  if (options.Directions == DirectionField::Smooth)
  {
    ConjugateLineFieldOptions pairOptions = options.Pair;
    pairOptions.CurvatureUnit = unit;
    result.Pair = ComputeConjugateLineField(mesh, *lines, classical, pairOptions);
    lines = &result.Pair.Field;
    // The pair's ±1 are numbers, not curvatures: a unit of 1/100 of the diagonal makes the
    // isotropy floor κ0 = unit / diagonal the same 0.01 at any scale.
    unit = 0.01 * mesh.BoundingBox().diagonal().norm();
    if (umbilics &&
        std::any_of(umbilics->begin(), umbilics->end(), [](const Umbilic& u) { return u.Manual; }))
    {
      result.Warnings.push_back("DirectionField SMOOTH: the manual umbilics given are not used "
                                "(the smooth field's singularities seed the lines)");
    }
  }
  ReportProgress(progress, 0.05);
  const PrincipalFieldView view{ lines->Normals, lines->Curvatures, lines->Directions1,
    lines->Directions2, lines->Valid, unit };
  const PrincipalFieldView surface{ classical.Normals, classical.Curvatures, classical.Directions1,
    classical.Directions2, classical.Valid };
  if (umbilics && options.Directions == DirectionField::Tensor)
  {
    result.Umbilics = *umbilics;
  }
  else
  {
    result.Umbilics =
      DetectUmbilics(mesh, view, options.Umbilics, {}, SubProgress(progress, 0.05, 0.05)).Umbilics;
  }
  result.Network = TraceCurvatureLines(mesh, view, surface, result.Umbilics, options.Tracing, seeds,
    SubProgress(progress, 0.1, 0.9), parameters);
  if (!result.Network.DomainFallback.empty())
  {
    result.Warnings.push_back(
      "Domain CONFORMAL: " + result.Network.DomainFallback + "; the lines are traced on the mesh");
  }
  if (result.Network.MinimumLengthUnreachable)
  {
    const LineTracingResult& n = result.Network;
    result.Warnings.push_back(
      "MinimumLengthFactor " + FormatNumber(options.Tracing.MinimumLengthFactor) +
      " × the smallest spacing " + FormatNumber(n.MinimumSpacing) +
      " exceeds the longest a line may be (MaximumLength " + FormatNumber(n.MaximumLength) +
      "): no line can be kept" + (n.Lines.empty() ? "" : " but where the spacing is smaller"));
  }
  if (result.Network.RejectionBudgetExhausted)
  {
    const LineTracingResult& n = result.Network;
    result.Warnings.push_back("MinimumLengthFactor " +
                              FormatNumber(options.Tracing.MinimumLengthFactor) + ": " +
                              std::to_string(n.NumRejected) +
                              " lines were shorter and removed, ten times the length of a whole "
                              "network; the seeding stopped there, with " +
                              std::to_string(n.Lines.size()) + " lines");
  }
  return result;
}

} // namespace pqmesh
