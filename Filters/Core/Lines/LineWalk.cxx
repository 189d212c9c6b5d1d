// Stage 4: the field in a face, the spacing, a line walked across the faces, the stopping rules.
#include "Lines/LineTracer.h"

#include "Curvature/CurvatureField.h"

#include <Eigen/LU>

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

FaceField Tracer::MakeFaceField(Index f) const
{
  FaceField ff;
  ff.Id = f;
  ff.Field = ComputeFacePlaneTensors(Mesh, Field, f);
  const Face& face = Mesh.GetFace(f);
  const bool valid = Field.Valid[face[0]] && Field.Valid[face[1]] && Field.Valid[face[2]] &&
                     Surface.Valid[face[0]] && Surface.Valid[face[1]] && Surface.Valid[face[2]];
  if (!ff.Field.Usable || !valid)
  {
    return ff;
  }
  ff.Surface = &Surface == &Field ? ff.Field : ComputeFacePlaneTensors(Mesh, Surface, f);
  if (!ff.Surface.Usable)
  {
    return ff;
  }
  Eigen::Matrix2d edges;
  edges << ff.Field.Corners[1] - ff.Field.Corners[0], ff.Field.Corners[2] - ff.Field.Corners[0];
  const double det = edges.determinant();
  if (!(std::abs(det) > 0))
  {
    return ff;
  }
  ff.ToBarycentric = edges.inverse();
  ff.MeanEdge = ((ff.Field.Corners[1] - ff.Field.Corners[0]).norm() +
                  (ff.Field.Corners[2] - ff.Field.Corners[1]).norm() +
                  (ff.Field.Corners[0] - ff.Field.Corners[2]).norm()) /
                3;
  ff.Usable = ff.ToBarycentric.allFinite() && ff.MeanEdge > 0;
  return ff;
}

/// A unit eigenvector of the 2×2 deviator d = [[a, g], [b, −a]] for eigenvalue `lambda`.
Eigen::Vector2d Eigenvector(double a, double g, double b, double lambda)
{
  const Eigen::Vector2d first(g, lambda - a);
  const Eigen::Vector2d second(a + lambda, b);
  const Eigen::Vector2d v = first.squaredNorm() >= second.squaredNorm() ? first : second;
  const double norm = v.norm();
  return norm > 0 ? Eigen::Vector2d(v / norm) : Eigen::Vector2d(1, 0);
}

LocalField Tracer::Evaluate(const FaceField& ff, const Eigen::Vector2d& x) const
{
  LocalField local;
  const Eigen::Vector3d lambda = ff.Barycentric(x);
  const Eigen::Matrix2d t = lambda[0] * ff.Field.Tensors[0] + lambda[1] * ff.Field.Tensors[1] +
                            lambda[2] * ff.Field.Tensors[2];
  const double a = 0.5 * (t(0, 0) - t(1, 1));
  const double g = t(0, 1); // T w2's w1 component
  const double b = t(1, 0);
  const double mu2 = a * a + g * b;
  if (!(mu2 > 0))
  {
    return local;
  }
  const double mu = std::sqrt(mu2);
  const double half = 0.5 * (t(0, 0) + t(1, 1));
  local.Anisotropy = 2 * mu / (std::abs(half + mu) + std::abs(half - mu) + Kappa0);
  local.Directions[0] = Eigenvector(a, g, b, mu);
  local.Directions[1] = Eigenvector(a, g, b, -mu);
  local.Real = true;
  return local;
}

double Tracer::SpacingFromCurvature(double kn) const
{
  if (Options.Spacing > 0)
  {
    return std::max(Options.Spacing, MinimumSpacing);
  }
  const double k = FlatCurvature + std::abs(kn);
  if (Epsilon >= 1 / k)
  {
    return std::max(2 / k, MinimumSpacing); // a chord deviates by at most the radius
  }
  return std::max(2 * std::sqrt(Epsilon * (2 / k - Epsilon)), MinimumSpacing);
}

double Tracer::Spacing(
  const FaceField& ff, const Eigen::Vector2d& x, const LocalField& local, int family) const
{
  if (Options.Spacing > 0)
  {
    return SpacingFromCurvature(0);
  }
  const Eigen::Vector3d lambda = ff.Barycentric(x);
  const Eigen::Matrix2d s = lambda[0] * ff.Surface.Tensors[0] + lambda[1] * ff.Surface.Tensors[1] +
                            lambda[2] * ff.Surface.Tensors[2];
  // Lines of family a are spaced along the other family's direction.
  const Eigen::Vector2d& across = local.Directions[family == 1 ? 1 : 0];
  return SpacingFromCurvature(across.dot(s * across));
}

double Tracer::SpacingAtVertex(Index v, int family) const
{
  if (Options.Spacing > 0)
  {
    return SpacingFromCurvature(0);
  }
  const Eigen::Vector3d across =
    (family == 1 ? Field.Directions2.col(v) : Field.Directions1.col(v)).normalized();
  const double c1 = across.dot(Surface.Directions1.col(v));
  const double c2 = across.dot(Surface.Directions2.col(v));
  // S's classical directions are orthonormal: kn = k1 cos² + k2 sin².
  return SpacingFromCurvature(
    Surface.Curvatures(0, v) * c1 * c1 + Surface.Curvatures(1, v) * c2 * c2);
}

double Tracer::SpacingAtSeed(const Seed& seed) const
{
  const FaceField ff = MakeFaceField(seed.Face);
  if (!ff.Usable)
  {
    return 0;
  }
  const Eigen::Vector2d x = ff.FromBarycentric(seed.Barycentric);
  const LocalField local = Evaluate(ff, x);
  return local.Real ? Spacing(ff, x, local, seed.Family) : 0.0;
}

double Tracer::RelaxedSpacing(const Eigen::Vector3d& p, double d) const
{
  if (UmbilicPositions.NumPoints() == 0)
  {
    return d;
  }
  const double distance = UmbilicPositions.Nearest(p).Distance;
  return d * std::min(1.0, distance / (2 * d));
}

HalfLine Tracer::Walk(Index face, const Eigen::Vector3d& barycentric, int family,
  const Eigen::Vector3d& start, double maxLength, Index lineId, double arcSign, double stopScale,
  const Eigen::Vector3d* closeTo)
{
  if (Plane)
  {
    return WalkInPlane(
      face, barycentric, family, start, maxLength, lineId, arcSign, stopScale, closeTo);
  }
  HalfLine half;
  const int fi = family - 1;
  FaceField ff = MakeFaceField(face);
  Eigen::Vector2d x = ff.FromBarycentric(barycentric);
  half.Points.push_back(ff.To3D(x));
  if (!ff.Usable)
  {
    half.Termination = kInvalidField;
    return half;
  }
  Eigen::Vector2d u = ff.Direction2D(start);
  if (!(u.norm() > 0))
  {
    half.Termination = kIsotropic;
    return half;
  }
  u.normalize();
  const bool tracing = lineId >= 0;
  const double cosTurn = std::cos(Options.MaximumTurn * kPi / 180);
  const bool segments = Options.Integration == LineIntegration::FaceSegments;
  bool closing = false, closingFailed = false, leftSeed = false;
  int stalls = 0;
  // Bounds the work: a step moves at least 1e-6 edges (or counts as a stall), a line has at
  // most 64 steps per mean edge of its maximum length (reported as kMaximumLength).
  const std::size_t maxSteps =
    static_cast<std::size_t>(std::min(4e7, 64 * maxLength / std::max(MeanEdge, 1e-300))) + 1000;

  const auto aligned = [](const Eigen::Vector2d& v, const Eigen::Vector2d& ref)
  { return v.dot(ref) >= 0 ? v : Eigen::Vector2d(-v); };

  for (std::size_t step = 0; step < maxSteps; ++step)
  {
    const LocalField here = Evaluate(ff, x);
    if (!here.Real || here.Anisotropy < Options.IsotropyThreshold)
    {
      half.Termination = kIsotropic;
      return half;
    }
    // The step: a direction and a length (inside the face or to its exit edge).
    Eigen::Vector2d next;
    int exitCorner = -1; // the corner opposite the exit edge, if the step ends on one
    if (segments)
    {
      const LocalField centre =
        Evaluate(ff, (ff.Field.Corners[0] + ff.Field.Corners[1] + ff.Field.Corners[2]) / 3);
      if (!centre.Real)
      {
        half.Termination = kIsotropic;
        return half;
      }
      const Eigen::Vector2d w = aligned(centre.Directions[fi], u);
      // The exit: the first barycentric coordinate to reach 0 along w.
      const Eigen::Vector3d l0 = ff.Barycentric(x);
      const Eigen::Vector3d dl = ff.Barycentric(x + w) - l0;
      double t = kInfinity;
      for (int i = 0; i < 3; ++i)
      {
        if (dl[i] < 0)
        {
          const double ti = std::max(0.0, l0[i]) / -dl[i];
          if (ti < t)
          {
            t = ti;
            exitCorner = i;
          }
        }
      }
      if (exitCorner < 0 || !std::isfinite(t))
      {
        half.Termination = kIsotropic;
        return half;
      }
      next = x + t * w;
      u = w;
    }
    else
    {
      // The four Runge–Kutta stage directions of a step of length hh from x, each with the sign
      // of the one before; false where a stage point has no real direction.
      const auto stages = [&](double hh, std::array<Eigen::Vector2d, 4>& k)
      {
        k[0] = aligned(here.Directions[fi], u);
        for (int stage = 1; stage < 4; ++stage)
        {
          const double along = stage == 3 ? hh : 0.5 * hh;
          const LocalField f = Evaluate(ff, x + along * k[stage - 1]);
          if (!f.Real)
          {
            return false;
          }
          k[stage] = aligned(f.Directions[fi], k[stage - 1]);
        }
        return true;
      };
      const double scale = std::min(1.0, here.Anisotropy / 0.1);
      double h = Options.StepFactor * ff.MeanEdge * std::max(0.05, scale);
      const double smallest = 1e-4 * ff.MeanEdge;
      Eigen::Vector2d v;
      bool ok = false;
      while (h >= smallest)
      {
        std::array<Eigen::Vector2d, 4> k;
        if (stages(h, k) && k[0].dot(u) >= cosTurn && k[1].dot(k[0]) >= cosTurn &&
            k[2].dot(k[1]) >= cosTurn && k[3].dot(k[2]) >= cosTurn)
        {
          v = (k[0] + 2 * k[1] + 2 * k[2] + k[3]) / 6;
          ok = v.norm() > 0;
          if (ok)
          {
            break;
          }
        }
        h *= 0.5;
      }
      if (!ok)
      {
        half.Termination = kIsotropic;
        return half;
      }
      next = x + h * v;
      Eigen::Vector3d l = ff.Barycentric(next);
      if (l.minCoeff() < 0)
      {
        // Shorten the step until it ends on the exit edge (secant on the step length).
        const Eigen::Vector3d l0 = ff.Barycentric(x);
        double t = 1;
        for (int i = 0; i < 3; ++i)
        {
          if (l[i] < 0)
          {
            const double ti = std::max(0.0, l0[i]) / (std::max(0.0, l0[i]) - l[i]);
            if (ti < t)
            {
              t = ti;
              exitCorner = i;
            }
          }
        }
        if (exitCorner < 0)
        {
          // The step ends a rounding error outside the face (l0 / (l0 − l) rounds to 1): it
          // ends on the edge of its most negative coordinate.
          for (int i = 0; i < 3; ++i)
          {
            if (l[i] < 0 && (exitCorner < 0 || l[i] < l[exitCorner]))
            {
              exitCorner = i;
            }
          }
        }
        if (exitCorner < 0)
        {
          half.Termination = kInvalidField; // coordinates that are not numbers
          return half;
        }
        // Where a stage falls where the field has no direction, the chord's exit instead.
        double ha = 0, ga = std::max(0.0, l0[exitCorner]);
        double hb = h, gb = l[exitCorner];
        double hc = t * h;
        Eigen::Vector2d vc = v;
        for (int iteration = 0; iteration < 4; ++iteration)
        {
          std::array<Eigen::Vector2d, 4> k;
          if (!stages(hc, k))
          {
            hc = t * h;
            vc = v;
            break;
          }
          vc = (k[0] + 2 * k[1] + 2 * k[2] + k[3]) / 6;
          const double gc = ff.Barycentric(x + hc * vc)[exitCorner];
          if (std::abs(gc) <= 1e-12 || iteration == 3)
          {
            break; // (hc, vc) belong together
          }
          if (gc > 0)
          {
            ha = hc;
            ga = gc;
          }
          else
          {
            hb = hc;
            gb = gc;
          }
          hc = ha + (hb - ha) * ga / (ga - gb);
        }
        next = x + hc * vc;
        v = vc;
      }
      u = v.normalized();
    }

    // The new point, on an edge if the step ends there.
    Index nextFace = ff.Id;
    Eigen::Vector3d lambda = ff.Barycentric(next);
    if (exitCorner >= 0)
    {
      lambda[exitCorner] = 0;
      lambda = lambda.cwiseMax(0.0);
      const double sum = lambda.sum();
      if (sum > 0)
      {
        lambda /= sum;
      }
      else
      {
        lambda.setConstant(0.5);
        lambda[exitCorner] = 0;
      }
      // Not through a vertex: which face comes next would be ambiguous.
      const int a = (exitCorner + 1) % 3, b = (exitCorner + 2) % 3;
      const double nudge = 1e-7;
      if (lambda[a] < nudge)
      {
        lambda[a] = nudge;
        lambda[b] = 1 - nudge;
      }
      else if (lambda[b] < nudge)
      {
        lambda[b] = nudge;
        lambda[a] = 1 - nudge;
      }
      next = ff.FromBarycentric(lambda);
    }
    else
    {
      lambda = lambda.cwiseMax(0.0);
      const double sum = lambda.sum();
      lambda = sum > 0 ? Eigen::Vector3d(lambda / sum) : Eigen::Vector3d::Constant(1.0 / 3);
      next = ff.FromBarycentric(lambda);
    }
    const Eigen::Vector3d p = ff.To3D(next);
    const Eigen::Vector3d previous = half.Points.back();
    const double advance = (p - previous).norm();

    // Closing: the step passes the seed, heading the way the line started. The line ends
    // exactly at the seed: from the step's point nearest to it when the step is in a neighbour
    // of the seed's face (the closing segment then crosses their common edge).
    if (closeTo && closing)
    {
      const Eigen::Vector3d seg = p - previous;
      const double t =
        seg.squaredNorm() > 0 ? (*closeTo - previous).dot(seg) / seg.squaredNorm() : 2.0;
      const Eigen::Vector3d q = previous + std::clamp(t, 0.0, 1.0) * seg;
      const bool near = ff.Id == face || Mesh.FaceNeighbor(ff.Id, 0) == face ||
                        Mesh.FaceNeighbor(ff.Id, 1) == face || Mesh.FaceNeighbor(ff.Id, 2) == face;
      if (t >= 0 && t <= 1 && near && (q - *closeTo).norm() <= 0.5 * ff.MeanEdge)
      {
        if (ff.Id != face)
        {
          half.Points.push_back(q);
          half.SegmentFaces.push_back(ff.Id);
          half.Length += (q - previous).norm();
        }
        half.Length += (*closeTo - half.Points.back()).norm();
        half.Points.push_back(*closeTo);
        half.SegmentFaces.push_back(ff.Id); // the face of the last point
        half.Termination = kClosedLoop;
        half.Closed = true;
        return half;
      }
      if (t < 0 || (t <= 1 && !near))
      {
        closing = false; // went past without reaching the seed: it does not close
        closingFailed = true;
      }
    }

    // A step that does not move (rounding, or a face whose direction sends the line straight
    // back across the edge it came in by) adds no point but moves the last one onto this
    // step's end, so that it lies on the face the line goes on in; eight in a row end the line.
    const bool moved = advance > 1e-6 * ff.MeanEdge;
    stalls = moved ? 0 : stalls + 1;
    if (stalls > 8)
    {
      half.Termination = kIsotropic;
      return half;
    }
    if (!moved && half.Points.size() > 1)
    {
      half.Points.back() = p;
      half.Length += advance;
    }
    if (moved)
    {
      half.Points.push_back(p);
      half.SegmentFaces.push_back(ff.Id);
      half.Length += advance;
      if (half.Length >= maxLength)
      {
        half.Termination = kMaximumLength;
        return half;
      }

      if (tracing)
      {
        const LocalField at = Evaluate(ff, next);
        const double d = at.Real ? Spacing(ff, next, at, family) : Spacing(ff, next, here, family);
        const double r = Options.StopFactor * stopScale * RelaxedSpacing(p, d);
        const double arc = arcSign * half.Length;
        if (closeTo && !closingFailed)
        {
          // One attempt, once the line has been away: back near the seed heading the way it
          // started, until it reaches or passes the seed (the seed's own samples do not stop it
          // meanwhile).
          const double window = std::max(r, 2 * ff.MeanEdge);
          const double toSeed = (p - *closeTo).norm();
          leftSeed = leftSeed || toSeed > 2 * window;
          if (!closing && leftSeed && toSeed < window && ff.Direction3D(u).dot(start) > 0.5)
          {
            closing = true;
          }
          else if (closing && toSeed > 2 * window)
          {
            closing = false;
            closingFailed = true;
          }
        }
        const LineTermination stop =
          ProximityStop(fi, p, r, lineId, arc, 4 * r + 2 * ff.MeanEdge, closing);
        if (stop != kBoundary)
        {
          half.Termination = stop;
          return half;
        }
        AddSample(fi, p, lineId, arc);
      }
    }

    if (exitCorner < 0)
    {
      x = next;
      continue;
    }
    // Cross into the neighbour face, the direction unfolded about the shared edge.
    const int edge = (exitCorner + 1) % 3;
    nextFace = Mesh.FaceNeighbor(ff.Id, edge);
    if (nextFace == kInvalidIndex)
    {
      half.Termination = kBoundary;
      return half;
    }
    if (UmbilicFace[static_cast<std::size_t>(nextFace)] && nextFace != face)
    {
      half.Termination = kUmbilicFace;
      return half;
    }
    const Face& from = Mesh.GetFace(ff.Id);
    const Index va = from[(exitCorner + 1) % 3], vb = from[(exitCorner + 2) % 3];
    const double la = lambda[(exitCorner + 1) % 3], lb = lambda[(exitCorner + 2) % 3];
    const Eigen::Vector3d heading = ff.Direction3D(u);
    const Eigen::Vector3d oldNormal = ff.Field.Normal;
    ff = MakeFaceField(nextFace);
    if (!ff.Usable)
    {
      half.Termination = kInvalidField;
      return half;
    }
    const Face& to = Mesh.GetFace(nextFace);
    Eigen::Vector3d entry = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
    {
      entry[i] = to[i] == va ? la : to[i] == vb ? lb : 0.0;
    }
    x = ff.FromBarycentric(entry);
    u = ff.Direction2D(TransportTangent(heading, oldNormal, ff.Field.Normal));
    if (!(u.norm() > 0))
    {
      half.Termination = kIsotropic;
      return half;
    }
    u.normalize();
  }
  half.Termination = kMaximumLength;
  return half;
}

LineTermination Tracer::ProximityStop(int fi, const Eigen::Vector3d& p, double r, Index lineId,
  double arc, double selfArc, bool closing) const
{
  LineTermination stop = kBoundary;
  Samples[fi].AnyWithin(p, r,
    [&](Index id, double)
    {
      const SampleInfo& info = SampleLines[fi][static_cast<std::size_t>(id)];
      if (info.Line != lineId)
      {
        stop = kTooClose;
        return true;
      }
      if (!closing && std::abs(info.Arc - arc) > selfArc)
      {
        stop = kSelfClose;
        return true;
      }
      return false;
    });
  return stop;
}

} // namespace lines
} // namespace pqmesh
