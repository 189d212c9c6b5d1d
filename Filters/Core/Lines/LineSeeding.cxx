// Stage 4: the seed queue (separatrices first, then hierarchy levels), the fill pass, the
// coverage.
#include "Lines/LineTracer.h"

#include "Curvature/CurvatureField.h"
#include "Support/Parallel.h"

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

Seed Tracer::MakeSeed(
  Index face, const Eigen::Vector3d& barycentric, int family, int level, SeedKind kind) const
{
  Seed s;
  s.Face = face;
  s.Barycentric = barycentric;
  const Face& corners = Mesh.GetFace(face);
  s.Position = barycentric[0] * Mesh.Point(corners[0]) + barycentric[1] * Mesh.Point(corners[1]) +
               barycentric[2] * Mesh.Point(corners[2]);
  s.Family = family;
  s.Level = level;
  s.Kind = kind;
  return s;
}

void Tracer::SeedInitial(const std::vector<UserSeed>& userSeeds)
{
  for (const UserSeed& user : userSeeds)
  {
    const SurfacePoint where = Locator.Locate(user.Position);
    if (where.Face == kInvalidIndex)
    {
      continue;
    }
    for (int family = 1; family <= 2; ++family)
    {
      if ((user.Family == 0 || user.Family == family) && TraceFamily(family))
      {
        Push(MakeSeed(where.Face, where.Barycentric, family, 0, kSeedUser));
      }
    }
  }
  std::vector<char> componentHasUmbilic(static_cast<std::size_t>(Mesh.NumComponents()), 0);
  if (Options.Initial == InitialSeeds::Separatrices)
  {
    for (std::size_t i = 0; i < Umbilics.size(); ++i)
    {
      const Umbilic& u = Umbilics[i];
      if (u.Face < 0 || u.Face >= Mesh.NumFaces() || u.NumSeparatrices == 0)
      {
        continue;
      }
      const FaceField ff = MakeFaceField(u.Face);
      if (!ff.Usable)
      {
        continue;
      }
      const Eigen::Vector2d origin = ff.FromBarycentric(u.Barycentric);
      for (int s = 0; s < u.NumSeparatrices; ++s)
      {
        for (int family = 1; family <= 2; ++family)
        {
          if (!TraceFamily(family))
          {
            continue;
          }
          // Family 1 leaves along the ray, family 2 along the opposite ray.
          Eigen::Vector2d ray = ff.Direction2D(u.Separatrices[s]);
          if (!(ray.norm() > 0))
          {
            continue;
          }
          ray.normalize();
          if (family == 2)
          {
            ray = -ray;
          }
          // The separatrix leaves the umbilic's face straight along the ray (to first
          // order it is the ray); the line is traced from where the ray crosses the face's
          // edge, in the neighbour face.
          const Eigen::Vector3d l0 = ff.Barycentric(origin);
          const Eigen::Vector3d dl = ff.Barycentric(origin + ray) - l0;
          double exit = kInfinity;
          int exitCorner = -1;
          for (int c = 0; c < 3; ++c)
          {
            if (dl[c] < 0 && std::max(0.0, l0[c]) / -dl[c] < exit)
            {
              exit = std::max(0.0, l0[c]) / -dl[c];
              exitCorner = c;
            }
          }
          if (exitCorner < 0 || !std::isfinite(exit))
          {
            continue;
          }
          const Index next = Mesh.FaceNeighbor(u.Face, (exitCorner + 1) % 3);
          if (next == kInvalidIndex || UmbilicFace[static_cast<std::size_t>(next)])
          {
            continue;
          }
          Eigen::Vector3d lambda = ff.Barycentric(origin + exit * ray);
          lambda[exitCorner] = 0;
          lambda = lambda.cwiseMax(0.0);
          lambda /= lambda.sum();
          const Face& from = Mesh.GetFace(u.Face);
          const Face& to = Mesh.GetFace(next);
          Eigen::Vector3d entry = Eigen::Vector3d::Zero();
          for (int c = 0; c < 3; ++c)
          {
            for (int k = 0; k < 3; ++k)
            {
              if (k != exitCorner && to[c] == from[k])
              {
                entry[c] = lambda[k];
              }
            }
          }
          const FaceField nf = MakeFaceField(next);
          if (!nf.Usable)
          {
            continue;
          }
          Seed seed = MakeSeed(next, entry, family, 0, kSeedSeparatrix);
          seed.Umbilic = static_cast<Index>(i);
          // The line goes on along the field, with the ray's sense: for family 1 that is the
          // ray; family 2's separatrix is the opposite ray only where the directions are
          // orthogonal (classical fields).
          const Eigen::Vector2d along =
            nf.Direction2D(TransportTangent(ff.Direction3D(ray), ff.Field.Normal, nf.Field.Normal));
          const LocalField there = Evaluate(nf, nf.FromBarycentric(entry));
          if (!there.Real)
          {
            continue;
          }
          const Eigen::Vector2d e = there.Directions[family - 1];
          seed.Direction = nf.Direction3D(e.dot(along) >= 0 ? e : Eigen::Vector2d(-e));
          Push(seed);
          componentHasUmbilic[static_cast<std::size_t>(Mesh.FaceComponent(u.Face))] = 1;
        }
      }
    }
  }
  // Components without umbilics (or all, by option): the most anisotropic vertex.
  std::vector<Index> best(static_cast<std::size_t>(Mesh.NumComponents()), kInvalidIndex);
  std::vector<double> bestAnisotropy(best.size(), -1);
  for (Index v = 0; v < Mesh.NumVertices(); ++v)
  {
    if (!Mesh.IsReferenced(v) || !Field.Valid[v] || !Surface.Valid[v])
    {
      continue;
    }
    const double k1 = Field.Curvatures(0, v), k2 = Field.Curvatures(1, v);
    const double anisotropy = (k1 - k2) / (std::abs(k1) + std::abs(k2) + Kappa0);
    const std::size_t c = static_cast<std::size_t>(Mesh.VertexComponent(v));
    if (anisotropy > bestAnisotropy[c])
    {
      bestAnisotropy[c] = anisotropy;
      best[c] = v;
    }
  }
  for (std::size_t c = 0; c < best.size(); ++c)
  {
    if (best[c] == kInvalidIndex || componentHasUmbilic[c] ||
        bestAnisotropy[c] < Options.IsotropyThreshold)
    {
      continue;
    }
    const Index v = best[c];
    const Index f = Mesh.VertexFaces(v)[0];
    const Face& face = Mesh.GetFace(f);
    Eigen::Vector3d lambda = Eigen::Vector3d::Constant(0.1);
    for (int i = 0; i < 3; ++i)
    {
      if (face[i] == v)
      {
        lambda[i] = 0.8;
      }
    }
    for (int family = 1; family <= 2; ++family)
    {
      if (TraceFamily(family))
      {
        Push(MakeSeed(f, lambda, family, 0, kSeedAnisotropic));
      }
    }
  }
}

bool Tracer::TraceSeed(const Seed& seed)
{
  ++NumSeedsTried;
  const int fi = seed.Family - 1;
  const FaceField ff = MakeFaceField(seed.Face);
  if (!ff.Usable)
  {
    return false;
  }
  const Eigen::Vector2d x = ff.FromBarycentric(seed.Barycentric);
  const LocalField local = Evaluate(ff, x);
  if (!local.Real || local.Anisotropy < Options.IsotropyThreshold)
  {
    return false;
  }
  const double d = Spacing(ff, x, local, seed.Family);
  // No line is longer than MaximumLength; and a seed on a short loop traces that loop again.
  if (Options.MinimumLengthFactor * d > MaximumLength ||
      ShortLoops[fi].AnyWithin(seed.Position, 0.5 * d))
  {
    ++NumSeedsTooShort;
    return false;
  }
  const Eigen::Vector3d start =
    seed.Umbilic >= 0 ? seed.Direction : Eigen::Vector3d(ff.Direction3D(local.Directions[fi]));
  const Index lineId = static_cast<Index>(Lines.size());
  const double stopScale = seed.Retry ? 0.5 : 1.0;
  const std::size_t firstSample = SampleLines[fi].size();
  // The seed itself is the line's first sample.
  SampleLines[fi].push_back({ lineId, 0.0 });
  Samples[fi].Add(seed.Position);

  HalfLine forward = Walk(seed.Face, seed.Barycentric, seed.Family, start, MaximumLength, lineId,
    1.0, stopScale, seed.Umbilic >= 0 ? nullptr : &seed.Position);
  TracedLine line;
  line.Family = seed.Family;
  line.Level = seed.Level;
  line.Seed = seed.Kind;
  if (forward.Closed)
  {
    // Ends exactly at the seed: drop the repeated point, the line connects back to it.
    forward.Points.pop_back();
    line.Points = std::move(forward.Points);
    line.Faces = std::move(forward.SegmentFaces);
    line.Closed = true;
    line.StartTermination = kClosedLoop;
    line.EndTermination = kClosedLoop;
    line.Length = forward.Length;
  }
  else
  {
    HalfLine backward;
    if (seed.Umbilic >= 0)
    {
      // A separatrix line starts at its umbilic (the seed is on its face's edge).
      const Eigen::Vector3d umbilic = Umbilics[static_cast<std::size_t>(seed.Umbilic)].Position;
      backward.Points = { seed.Position, umbilic };
      backward.SegmentFaces = { Umbilics[static_cast<std::size_t>(seed.Umbilic)].Face };
      backward.Length = (umbilic - seed.Position).norm();
      backward.Termination = kUmbilicFace;
    }
    else
    {
      backward = Walk(seed.Face, seed.Barycentric, seed.Family, -start,
        std::max(0.0, MaximumLength - forward.Length), lineId, -1.0, stopScale, nullptr);
    }
    const std::size_t nb = backward.Points.size();
    line.Points.reserve(nb + forward.Points.size() - 1);
    line.Faces.reserve(nb + forward.Points.size() - 1);
    for (std::size_t i = nb; i-- > 1;)
    {
      line.Points.push_back(backward.Points[i]);
      line.Faces.push_back(backward.SegmentFaces[i - 1]);
    }
    line.Points.insert(line.Points.end(), forward.Points.begin(), forward.Points.end());
    line.Faces.insert(line.Faces.end(), forward.SegmentFaces.begin(), forward.SegmentFaces.end());
    // The last point's face: that of the segment ending there.
    line.Faces.push_back(line.Faces.empty() ? seed.Face : line.Faces.back());
    line.StartTermination = backward.Termination;
    line.EndTermination = forward.Termination;
    line.Length = forward.Length + backward.Length;
  }
  if (line.Closed)
  {
    // Points and Faces: one per point, Faces[i] the segment i → i + 1 (the last one closes).
    line.Faces.resize(line.Points.size(), seed.Face);
  }

  if (line.Length < Options.MinimumLengthFactor * d || line.Points.size() < 2)
  {
    for (std::size_t s = firstSample; s < SampleLines[fi].size(); ++s)
    {
      Samples[fi].Remove(static_cast<Index>(s));
    }
    ++NumRejected;
    RejectedLength += line.Length;
    if (RejectedLength > RejectedLengthBudget)
    {
      BudgetExhausted = true;
      Queue = {};
      return false;
    }
    if (line.Closed)
    {
      for (const Eigen::Vector3d& p : line.Points)
      {
        ShortLoops[fi].Add(p);
      }
    }
    else if (!seed.Retry)
    {
      Seed retry = seed;
      retry.Retry = true;
      retry.Level = seed.Level + 1;
      Push(retry);
    }
    return false;
  }
  MaxLevel = std::max(MaxLevel, line.Level);
  Lines.push_back(std::move(line));
  AddSeedsAlong(Lines.back());
  return true;
}

void Tracer::AddSeedsAlong(const TracedLine& line)
{
  const int own = line.Family, other = 3 - line.Family;
  const int level = line.Level + 1;
  double sinceType1 = 0, sinceType2 = 0;
  for (std::size_t i = 1; i < line.Points.size(); ++i)
  {
    const double step = (line.Points[i] - line.Points[i - 1]).norm();
    sinceType1 += step;
    sinceType2 += step;
    const Index f = line.Faces[i];
    const FaceField ff = MakeFaceField(f);
    if (!ff.Usable)
    {
      continue;
    }
    const Eigen::Vector3d& p = line.Points[i];
    const Eigen::Vector3d bary = Interior(ff.Barycentric(ff.Direction2D(p - ff.Field.Origin)));
    const Eigen::Vector2d x = ff.FromBarycentric(bary);
    const LocalField local = Evaluate(ff, x);
    if (!local.Real)
    {
      continue;
    }
    // Type 1: the other family's seeds on the line, spaced by that family's d.
    if (TraceFamily(other) && sinceType1 >= Spacing(ff, x, local, other))
    {
      sinceType1 = 0;
      Push(MakeSeed(f, bary, other, level, kSeedType1));
    }
    // Type 2: the own family's seeds at distance d on both sides, along the other family.
    const double d = Spacing(ff, x, local, own);
    if (sinceType2 >= d)
    {
      sinceType2 = 0;
      const Eigen::Vector3d across = ff.Direction3D(local.Directions[other - 1]);
      for (const double side : { 1.0, -1.0 })
      {
        const HalfLine walk =
          Walk(f, bary, other, side * across, RelaxedSpacing(p, d), -1, 1.0, 1.0, nullptr);
        if (walk.Termination == kMaximumLength && walk.SegmentFaces.size() > 0)
        {
          const Index wf = walk.SegmentFaces.back();
          const FaceField wff = MakeFaceField(wf);
          if (wff.Usable)
          {
            const Eigen::Vector3d end = walk.Points.back();
            Push(MakeSeed(wf, Interior(wff.Barycentric(wff.Direction2D(end - wff.Field.Origin))),
              own, level, kSeedType2));
          }
        }
      }
    }
  }
}

void Tracer::RunQueue()
{
  while (!Queue.empty() && !BudgetExhausted)
  {
    if (Options.MaximumLines > 0 && static_cast<Index>(Lines.size()) >= Options.MaximumLines)
    {
      Queue = {};
      return;
    }
    Seed seed = Queue.top();
    Queue.pop();
    if (!(SpacingAtSeed(seed) > 0))
    {
      continue;
    }
    // Lines traced since the seed was queued may have come closer.
    const double ratio = SeedRatio(seed);
    if (ratio < Options.SeedFactor)
    {
      continue;
    }
    if (!seed.Repushed && ratio < 0.95 * seed.Ratio && !Queue.empty())
    {
      seed.Repushed = true; // once: its priority is now up to date
      Push(seed);
      continue;
    }
    TraceSeed(seed);
    ReportProgress(Progress, ProgressFraction);
  }
}

void Tracer::FillPass()
{
  if (!(Options.FillFactor > 0))
  {
    return;
  }
  // Vertices, most anisotropic first (ties by index).
  std::vector<Index> order;
  std::vector<double> anisotropy(static_cast<std::size_t>(Mesh.NumVertices()), -1);
  for (Index v = 0; v < Mesh.NumVertices(); ++v)
  {
    if (!Mesh.IsReferenced(v) || !Field.Valid[v] || !Surface.Valid[v])
    {
      continue;
    }
    const double k1 = Field.Curvatures(0, v), k2 = Field.Curvatures(1, v);
    anisotropy[static_cast<std::size_t>(v)] = (k1 - k2) / (std::abs(k1) + std::abs(k2) + Kappa0);
    if (anisotropy[static_cast<std::size_t>(v)] >= Options.IsotropyThreshold)
    {
      order.push_back(v);
    }
  }
  std::stable_sort(order.begin(), order.end(),
    [&](Index a, Index b)
    { return anisotropy[static_cast<std::size_t>(a)] > anisotropy[static_cast<std::size_t>(b)]; });
  for (std::size_t i = 0; i < order.size() && !BudgetExhausted; ++i)
  {
    ProgressFraction = static_cast<double>(i) / static_cast<double>(order.size());
    if (Options.MaximumLines > 0 && static_cast<Index>(Lines.size()) >= Options.MaximumLines)
    {
      return;
    }
    const Index v = order[i];
    for (int family = 1; family <= 2; ++family)
    {
      if (!TraceFamily(family))
      {
        continue;
      }
      const double d = SpacingAtVertex(v, family);
      if (Samples[family - 1].AnyWithin(Mesh.Point(v), Options.FillFactor * d))
      {
        continue;
      }
      for (const Index f : Mesh.VertexFaces(v))
      {
        if (UmbilicFace[static_cast<std::size_t>(f)])
        {
          continue;
        }
        const Face& face = Mesh.GetFace(f);
        Eigen::Vector3d lambda = Eigen::Vector3d::Constant(0.1);
        for (int c = 0; c < 3; ++c)
        {
          if (face[c] == v)
          {
            lambda[c] = 0.8;
          }
        }
        Seed seed = MakeSeed(f, lambda, family, MaxLevel + 1, kSeedFill);
        Push(seed);
        RunQueue();
        break;
      }
    }
  }
  ProgressFraction = 1;
}

void Tracer::ComputeCoverage(LineTracingResult& result) const
{
  const Index nv = Mesh.NumVertices();
  std::vector<double> area(static_cast<std::size_t>(nv), 0.0);
  for (Index f = 0; f < Mesh.NumFaces(); ++f)
  {
    for (const Index v : Mesh.GetFace(f))
    {
      area[static_cast<std::size_t>(v)] += Mesh.FaceArea(f) / 3;
    }
  }
  const double total = std::accumulate(area.begin(), area.end(), 0.0);
  for (int family = 1; family <= 2; ++family)
  {
    if (!TraceFamily(family) || !(total > 0))
    {
      result.UncoveredFraction[family - 1] = TraceFamily(family) ? 1.0 : 0.0;
      continue;
    }
    std::vector<double> uncovered(static_cast<std::size_t>(nv), 0.0);
    ParallelFor(nv,
      [&](Index begin, Index end)
      {
        for (Index v = begin; v < end; ++v)
        {
          if (!Mesh.IsReferenced(v))
          {
            continue;
          }
          const double d = SpacingAtVertex(v, family);
          if (!Samples[family - 1].AnyWithin(Mesh.Point(v), 1.5 * d))
          {
            uncovered[static_cast<std::size_t>(v)] = area[static_cast<std::size_t>(v)];
          }
        }
      });
    // Summed in index order: the figure does not depend on the threads.
    result.UncoveredFraction[family - 1] =
      std::accumulate(uncovered.begin(), uncovered.end(), 0.0) / total;
  }
}

} // namespace lines
} // namespace pqmesh
