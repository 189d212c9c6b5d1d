// Stage 4 in the conformal domain: the map of a disc, a line walked in its parameter plane.
#include "Lines/LineTracer.h"

#include "Curvature/CurvatureField.h"
#include "Fields/ConformalParameterization.h"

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

void Tracer::SetUpDomain(LineTracingResult& result, const Eigen::Matrix2Xd* given)
{
  result.Domain = Domain::Surface;
  if (Options.Domain == Domain::Surface || (Options.Domain == Domain::Automatic && !given))
  {
    return;
  }
  DomainMap map = ResolveConformalMap(Mesh, given);
  if (map.Parameters.size() == 0)
  {
    result.DomainFallback = map.Fallback;
    return;
  }
  Uv = std::move(map.Parameters);
  result.MeanAngleDistortion = map.MeanAngleDistortion;
  result.MapSolved = map.Solved;
  ParameterSpaceTracingOptions plane;
  plane.Tolerance = Options.DomainTolerance;
  plane.IsotropyThreshold = Options.IsotropyThreshold;
  Plane = std::make_unique<ConformalPlaneField>(Mesh, Uv, Field, plane);
  result.Domain = Domain::Conformal;
}

HalfLine Tracer::WalkInPlane(Index face, const Eigen::Vector3d& barycentric, int family,
  const Eigen::Vector3d& start, double maxLength, Index lineId, double arcSign, double stopScale,
  const Eigen::Vector3d* closeTo)
{
  HalfLine half;
  const int fi = family - 1;
  PlaneLocation current{ face, barycentric };
  half.Points.push_back(Plane->ToSurface(current));
  PlaneWalk walk;
  const auto stopFor = [](PlaneStepStatus status)
  {
    return status == PlaneStepStatus::Boundary  ? kBoundary
           : status == PlaneStepStatus::Invalid ? kInvalidField
                                                : kIsotropic;
  };
  const auto finish = [&](LineTermination termination)
  {
    half.Termination = termination;
    PlaneSteps += walk.Steps;
    PlaneRejected += walk.Rejected;
    return half;
  };
  const PlaneStepStatus started =
    Plane->Start(current, family, Plane->TangentToPlane(face, start), walk);
  if (started != PlaneStepStatus::Accepted)
  {
    return finish(stopFor(started));
  }
  const bool tracing = lineId >= 0;
  // Half an edge of the seed's face in the plane: the map's scale varies across the surface.
  const double closeRadius = 0.5 * Plane->FaceEdgeLength(face);
  const Eigen::Vector2d seed = walk.Point, heading = walk.Direction;
  FaceField ff = MakeFaceField(face);
  if (!ff.Usable)
  {
    return finish(kInvalidField);
  }
  // The spacing where the field has no real direction: the last point's (as on the mesh).
  double d = MinimumSpacing;
  {
    const Eigen::Vector2d x = ff.FromBarycentric(barycentric);
    const LocalField at = Evaluate(ff, x);
    d = at.Real ? Spacing(ff, x, at, family) : d;
  }
  bool closing = false, closingFailed = false, leftSeed = false;
  // The same bound on the work as on the mesh.
  const std::size_t maxSteps =
    static_cast<std::size_t>(std::min(4e7, 64 * maxLength / std::max(MeanEdge, 1e-300))) + 1000;
  for (std::size_t step = 0; step < maxSteps; ++step)
  {
    const Eigen::Vector2d y = walk.Point;
    const PlaneStepStatus status = Plane->Advance(walk, family);
    if (status != PlaneStepStatus::Accepted && walk.Point == y)
    {
      return finish(stopFor(status));
    }
    // Closing: the step passes within half an edge of the seed, heading the way the line started.
    Eigen::Vector2d target = walk.Point;
    bool closes = false;
    if (closing && status == PlaneStepStatus::Accepted)
    {
      const Eigen::Vector2d chord = walk.Point - y;
      const double along = (seed - y).dot(chord) / std::max(chord.squaredNorm(), 1e-300);
      if ((y + std::clamp(along, 0.0, 1.0) * chord - seed).norm() < closeRadius &&
          walk.Direction.dot(heading) > 0.5)
      {
        target = seed;
        closes = true;
      }
      else if (along >= 0 && along <= 1)
      {
        closing = false; // went past without reaching the seed: it does not close
        closingFailed = true;
      }
    }
    const PlaneCrossings crossings = Plane->Crossings(current, target);
    const std::vector<PlaneLocation>& pieces = crossings.Pieces;
    const bool reached = crossings.End == PlaneCrossings::Reached;
    for (std::size_t k = 0; k < pieces.size(); ++k)
    {
      const PlaneLocation& next = pieces[k];
      const bool last = k + 1 == pieces.size();
      const bool closed = closes && reached && last;
      const Eigen::Vector3d p = closed ? *closeTo : Plane->ToSurface(next);
      const Eigen::Vector3d previous = half.Points.back();
      const Index segmentFace = current.Face;
      current = next;
      // A piece of no length (through a vertex, or out of the edge it started on) adds no point:
      // the last point, on both faces, goes on in the new one.
      const bool moved = closed || (p - previous).norm() > 1e-9 * MeanEdge;
      if (moved)
      {
        half.Points.push_back(p);
        half.SegmentFaces.push_back(segmentFace);
        half.Length += (p - previous).norm();
      }
      if (closed)
      {
        half.Closed = true;
        return finish(kClosedLoop);
      }
      if (next.Face != segmentFace)
      {
        if (UmbilicFace[static_cast<std::size_t>(next.Face)] && next.Face != face)
        {
          return finish(kUmbilicFace);
        }
        ff = MakeFaceField(next.Face);
        if (!ff.Usable)
        {
          return finish(kInvalidField);
        }
      }
      if (!moved)
      {
        continue;
      }
      if (half.Length >= maxLength)
      {
        return finish(kMaximumLength);
      }
      if (!tracing)
      {
        continue;
      }
      const Eigen::Vector2d x = ff.FromBarycentric(next.Barycentric);
      const LocalField at = Evaluate(ff, x);
      d = at.Real ? Spacing(ff, x, at, family) : d;
      const double r = Options.StopFactor * stopScale * RelaxedSpacing(p, d);
      if (closeTo && !closingFailed)
      {
        // As on the mesh: once the line has been away, back near the seed heading the way it
        // started, its own samples there do not stop it until it closes or leaves again.
        const double window = std::max(r, 2 * ff.MeanEdge);
        const double toSeed = (p - *closeTo).norm();
        leftSeed = leftSeed || toSeed > 2 * window;
        if (!closing && leftSeed && toSeed < window && walk.Direction.dot(heading) > 0.5)
        {
          closing = true;
        }
        else if (closing && toSeed > 2 * window)
        {
          closing = false;
          closingFailed = true;
        }
      }
      const double arc = arcSign * half.Length;
      const LineTermination stop =
        ProximityStop(fi, p, r, lineId, arc, 4 * r + 2 * ff.MeanEdge, closing);
      if (stop != kBoundary)
      {
        return finish(stop);
      }
      AddSample(fi, p, lineId, arc);
    }
    if (crossings.End != PlaneCrossings::Reached)
    {
      // Out of the domain between two stage points (a reflex boundary), or lost by rounding.
      return finish(crossings.End == PlaneCrossings::Boundary ? kBoundary : kIsotropic);
    }
    if (status != PlaneStepStatus::Accepted)
    {
      return finish(stopFor(status));
    }
    // The walk goes on from where its pieces ended (the same point, located in the face its last
    // piece lies in).
    walk.Where = current;
  }
  return finish(kMaximumLength);
}

} // namespace lines
} // namespace pqmesh
