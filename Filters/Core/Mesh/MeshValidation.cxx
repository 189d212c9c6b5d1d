#include "Mesh/MeshValidation.h"

#include <algorithm>

#include <sstream>

namespace pqmesh
{

const char* ToString(MeshDefect defect)
{
  switch (defect)
  {
    case MeshDefect::EmptyMesh:
      return "empty-mesh";
    case MeshDefect::NonFiniteCoordinate:
      return "non-finite-coordinate";
    case MeshDefect::IndexOutOfRange:
      return "index-out-of-range";
    case MeshDefect::DegenerateFace:
      return "degenerate-face";
    case MeshDefect::DuplicateFace:
      return "duplicate-face";
    case MeshDefect::NonManifoldEdge:
      return "non-manifold-edge";
    case MeshDefect::NonManifoldVertex:
      return "non-manifold-vertex";
    case MeshDefect::NonOrientable:
      return "non-orientable";
    case MeshDefect::InconsistentOrientation:
      return "inconsistent-orientation";
    case MeshDefect::UnreferencedVertex:
      return "unreferenced-vertex";
    case MeshDefect::CoordinateScale:
      return "coordinate-scale";
  }
  return "unknown";
}

const char* ToString(Severity severity)
{
  return severity == Severity::Error ? "error" : "warning";
}

bool ValidationReport::HasErrors() const
{
  return FirstError() != nullptr;
}

const MeshIssue* ValidationReport::FirstError() const
{
  for (const MeshIssue& issue : Issues)
  {
    if (issue.Level == Severity::Error)
    {
      return &issue;
    }
  }
  return nullptr;
}

const MeshIssue* ValidationReport::Find(MeshDefect defect) const
{
  for (const MeshIssue& issue : Issues)
  {
    if (issue.Defect == defect)
    {
      return &issue;
    }
  }
  return nullptr;
}

namespace
{
std::string ErrorMessage(const MeshIssue& issue, std::size_t otherErrors)
{
  std::ostringstream out;
  out << ToString(issue.Defect) << ": " << issue.Message;
  if (otherErrors > 0)
  {
    out << " (and " << otherErrors << " other kind" << (otherErrors > 1 ? "s" : "")
        << " of defect)";
  }
  return out.str();
}
} // namespace

MeshDefectError::MeshDefectError(MeshIssue issue, std::size_t otherErrors)
  : InputError(ErrorMessage(issue, otherErrors))
  , Issue(std::move(issue))
{
}

MeshIssue CheckCoordinates(const Points& points)
{
  MeshIssue issue;
  issue.Defect = MeshDefect::NonFiniteCoordinate;
  issue.Level = Severity::Error;
  for (Eigen::Index v = 0; v < points.cols(); ++v)
  {
    if (!points.col(v).allFinite())
    {
      if (issue.Elements.size() < MeshIssue::kMaxListedElements)
      {
        issue.Elements.push_back(static_cast<Index>(v));
      }
      ++issue.Count;
    }
  }
  if (issue.Count > 0)
  {
    std::ostringstream out;
    out << issue.Count << (issue.Count > 1 ? " points have" : " point has")
        << " NaN or infinite coordinates: " << (issue.Count > 1 ? "vertices " : "vertex ");
    for (std::size_t i = 0; i < issue.Elements.size(); ++i)
    {
      out << (i > 0 ? ", " : "") << issue.Elements[i];
    }
    out << (issue.Count > issue.Elements.size() ? ", ..." : "");
    issue.Message = out.str();
  }
  return issue;
}

MeshIssue CheckCoordinateScale(const Points& points)
{
  MeshIssue issue;
  issue.Defect = MeshDefect::CoordinateScale;
  issue.Level = Severity::Error;
  if (points.cols() == 0 || !points.allFinite())
  {
    return issue;
  }
  const double size = (points.rowwise().maxCoeff() - points.rowwise().minCoeff()).norm();
  const double largest = points.cwiseAbs().maxCoeff();
  std::ostringstream out;
  out.precision(3);
  if (largest > kLargestCoordinate)
  {
    out << "a coordinate is " << largest << ": pqmesh works with coordinates up to "
        << kLargestCoordinate << " (rescale the model, or move it to the origin)";
  }
  else if (size > 0 && size < kSmallestModelSize)
  {
    out << "the model is " << size << " across: pqmesh works with models at least "
        << kSmallestModelSize << " across (rescale it, e.g. to other units)";
  }
  else if (size > 0 && size < kSmallestRelativeSize * largest)
  {
    out << "the model is " << size << " across at coordinates up to " << largest
        << ": its shape is below the coordinates' rounding (move it to the origin)";
  }
  else
  {
    return issue;
  }
  issue.Count = 1;
  issue.Message = out.str();
  return issue;
}

MeshIssue CheckIndexRange(std::size_t numPoints, const CompressedRows& polygons)
{
  MeshIssue issue;
  issue.Defect = MeshDefect::IndexOutOfRange;
  issue.Level = Severity::Error;
  Index firstBad = kInvalidIndex;
  Index firstValue = 0;
  for (std::size_t p = 0; p < polygons.NumRows(); ++p)
  {
    for (Index v : polygons.Row(static_cast<Index>(p)))
    {
      if (v < 0 || static_cast<std::size_t>(v) >= numPoints)
      {
        if (issue.Count == 0)
        {
          firstBad = static_cast<Index>(p);
          firstValue = v;
        }
        if (issue.Elements.size() < MeshIssue::kMaxListedElements)
        {
          issue.Elements.push_back(static_cast<Index>(p));
        }
        ++issue.Count;
        break;
      }
    }
  }
  if (issue.Count > 0)
  {
    std::ostringstream out;
    out << issue.Count << " face" << (issue.Count > 1 ? "s refer" : " refers")
        << " to vertices that do not exist (face " << firstBad << " uses vertex " << firstValue
        << "; there are " << numPoints << " points)";
    issue.Message = out.str();
  }
  return issue;
}

PolygonCheck CheckPolygons(
  std::size_t numPoints, const CompressedRows& polygons, const std::vector<CompressedRows>& others)
{
  PolygonCheck check;
  check.Issue = CheckIndexRange(numPoints, polygons);
  for (const CompressedRows& cells : others)
  {
    if (check.Issue.Count == 0)
    {
      check.Issue = CheckIndexRange(numPoints, cells);
    }
  }
  if (check.Issue.Count > 0)
  {
    return check;
  }
  MeshIssue degenerate;
  degenerate.Defect = MeshDefect::DegenerateFace;
  std::vector<Index> sorted;
  for (std::size_t p = 0; p < polygons.NumRows(); ++p)
  {
    const Span<Index> polygon = polygons.Row(static_cast<Index>(p));
    check.NumTriangles += polygon.size() >= 3 ? polygon.size() - 2 : 0;
    if (polygon.size() == 3)
    {
      continue;
    }
    check.NumLargePolygons += polygon.size() > 3 ? 1 : 0;
    sorted.assign(polygon.begin(), polygon.end());
    std::sort(sorted.begin(), sorted.end());
    if (polygon.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
      if (degenerate.Elements.size() < MeshIssue::kMaxListedElements)
      {
        degenerate.Elements.push_back(static_cast<Index>(p));
      }
      ++degenerate.Count;
    }
  }
  if (degenerate.Count > 0)
  {
    std::ostringstream out;
    out << degenerate.Count << (degenerate.Count == 1 ? " polygon has" : " polygons have")
        << " fewer than three distinct points: " << (degenerate.Count > 1 ? "faces" : "face");
    for (std::size_t i = 0; i < degenerate.Elements.size(); ++i)
    {
      out << (i ? ", " : " ") << degenerate.Elements[i];
    }
    out << (degenerate.Count > degenerate.Elements.size() ? ", ..." : "");
    degenerate.Message = out.str();
    check.Issue = degenerate;
  }
  return check;
}

} // namespace pqmesh
