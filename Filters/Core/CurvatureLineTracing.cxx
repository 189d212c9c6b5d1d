#include "CurvatureLineTracing.h"

#include "ConformalParameterization.h"
#include "CurvatureField.h"
#include "GrowingPointIndex.h"
#include "Parallel.h"
#include "ParameterSpaceTracing.h"
#include "PointIndex.h"
#include "SurfaceLocator.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <queue>
#include <string>

namespace pqmesh
{

namespace
{

constexpr double kPi = 3.14159265358979323846;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Both fields restricted to one face's plane, with what a walker needs there.
struct FaceField
{
  Index Id = kInvalidIndex;
  FacePlaneTensors Field;
  FacePlaneTensors Surface; ///< S's classical tensor, in the same frame
  /// Barycentric (λ1, λ2) of a point x of the frame: ToBarycentric (x − corner 0).
  Eigen::Matrix2d ToBarycentric = Eigen::Matrix2d::Zero();
  double MeanEdge = 0;
  bool Usable = false;

  Eigen::Vector3d Barycentric(const Eigen::Vector2d& x) const
  {
    const Eigen::Vector2d l = ToBarycentric * (x - Field.Corners[0]);
    return { 1 - l.x() - l.y(), l.x(), l.y() };
  }
  Eigen::Vector2d FromBarycentric(const Eigen::Vector3d& lambda) const
  {
    return lambda[0] * Field.Corners[0] + lambda[1] * Field.Corners[1] +
           lambda[2] * Field.Corners[2];
  }
  Eigen::Vector3d To3D(const Eigen::Vector2d& x) const
  {
    return Field.Origin + x.x() * Field.T1 + x.y() * Field.T2;
  }
  Eigen::Vector3d Direction3D(const Eigen::Vector2d& u) const
  {
    return u.x() * Field.T1 + u.y() * Field.T2;
  }
  Eigen::Vector2d Direction2D(const Eigen::Vector3d& u) const
  {
    return { u.dot(Field.T1), u.dot(Field.T2) };
  }
};

/// The field at one point of a face.
struct LocalField
{
  /// Unit eigenvectors of families 1 and 2 (in the face frame, arbitrary sign).
  std::array<Eigen::Vector2d, 2> Directions{ Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero() };
  double Anisotropy = 0;
  bool Real = false; ///< the eigenvalues are real and distinct
};

/// The line of the growing index a sample belongs to and its signed arc length along it.
struct SampleInfo
{
  Index Line = kInvalidIndex;
  double Arc = 0;
};

struct Seed
{
  Index Face = kInvalidIndex;
  Eigen::Vector3d Barycentric = Eigen::Vector3d::Constant(1.0 / 3);
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  int Family = 1;
  int Level = 0;
  SeedKind Kind = kSeedUser;
  double Ratio = 0;
  std::uint64_t Order = 0; ///< FIFO among equals: deterministic
  /// For separatrix seeds: the umbilic and the ray's direction.
  Index Umbilic = -1;
  Eigen::Vector3d Direction = Eigen::Vector3d::Zero();
  bool Retry = false;
  bool Repushed = false;
};

struct SeedOrder
{
  bool operator()(const Seed& a, const Seed& b) const
  {
    // std::priority_queue pops the largest: "a < b" means b comes first.
    if (a.Level != b.Level)
    {
      return a.Level > b.Level;
    }
    if (a.Ratio != b.Ratio)
    {
      return a.Ratio < b.Ratio;
    }
    return a.Order > b.Order;
  }
};

/// One end of a line being traced.
struct HalfLine
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<Index> SegmentFaces; ///< one fewer than Points
  LineTermination Termination = kBoundary;
  bool Closed = false;
  double Length = 0;
};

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

double Diagonal(const TriangleMesh& mesh)
{
  const Eigen::AlignedBox3d box = mesh.BoundingBox();
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

/// The tracer: the options resolved, the per-family sample indices, the queue.
class Tracer
{
public:
  Tracer(const TriangleMesh& mesh, const PrincipalFieldView& field,
    const PrincipalFieldView& surface, const std::vector<Umbilic>& umbilics,
    const LineTracingOptions& options, const ProgressCallback& progress)
    : Mesh(mesh)
    , Field(field)
    , Surface(surface)
    , Umbilics(umbilics)
    , Options(options)
    , Progress(progress)
    , Locator(mesh)
    , UmbilicPositions(UmbilicPoints(umbilics))
  {
    const double diagonal = Diagonal(mesh);
    Epsilon = options.Epsilon > 0 ? options.Epsilon : 1e-3 * diagonal;
    FlatCurvature = options.FlatCurvature > 0 ? options.FlatCurvature
                    : diagonal > 0            ? 20 / diagonal
                                              : 1;
    MaximumLength = options.MaximumLength > 0 ? options.MaximumLength : 10 * diagonal;
    Kappa0 = diagonal > 0 ? field.CurvatureUnit / diagonal : 1;
    UmbilicFace.assign(static_cast<std::size_t>(mesh.NumFaces()), 0);
    for (const Umbilic& u : umbilics)
    {
      if (u.Face >= 0 && u.Face < mesh.NumFaces())
      {
        UmbilicFace[static_cast<std::size_t>(u.Face)] = 1;
      }
    }
    MeanEdge = mesh.MeanEdgeLength();
    MinimumSpacing = 0.25 * MeanEdge;
  }

  LineTracingResult Run(const std::vector<UserSeed>& userSeeds);

private:
  static PointIndex UmbilicPoints(const std::vector<Umbilic>& umbilics)
  {
    Points where(3, static_cast<Index>(umbilics.size()));
    for (std::size_t i = 0; i < umbilics.size(); ++i)
    {
      where.col(static_cast<Index>(i)) = umbilics[i].Position;
    }
    return PointIndex(where);
  }

  bool TraceFamily(int family) const { return Options.Families == 0 || Options.Families == family; }

  FaceField MakeFaceField(Index f) const;
  LocalField Evaluate(const FaceField& ff, const Eigen::Vector2d& x) const;
  /// Optimal spacing d of family `family`'s lines at x (4.23, 4.24 or Spacing).
  double Spacing(
    const FaceField& ff, const Eigen::Vector2d& x, const LocalField& local, int family) const;
  double SpacingAtVertex(Index v, int family) const;
  /// d at a seed; 0 where the field there is unusable or isotropic.
  double SpacingAtSeed(const Seed& seed) const;
  double SpacingFromCurvature(double kn) const;
  /// d scaled down near umbilics (linearly to 0 at the umbilic, from 2 d).
  double RelaxedSpacing(const Eigen::Vector3d& p, double d) const;
  double DistanceToFamily(int family, const Eigen::Vector3d& p) const
  {
    return Samples[family - 1].Nearest(p).Distance;
  }

  /// Traces from (face, barycentric) along `family` starting with 3D direction `start` (its
  /// sign matters). With `lineId` >= 0 samples are added to the index and proximity stops the
  /// line; with lineId < 0 (a walk for type 2 seeds) only the field, boundary and `maxLength`
  /// stop it. `stopScale` scales StopFactor (retries).
  HalfLine Walk(Index face, const Eigen::Vector3d& barycentric, int family,
    const Eigen::Vector3d& start, double maxLength, Index lineId, double arcSign, double stopScale,
    const Eigen::Vector3d* closeTo);
  /// Walk's LineDomain::Conformal counterpart (same arguments and result).
  HalfLine WalkInPlane(Index face, const Eigen::Vector3d& barycentric, int family,
    const Eigen::Vector3d& start, double maxLength, Index lineId, double arcSign, double stopScale,
    const Eigen::Vector3d* closeTo);
  /// Whether a new sample p of line `lineId` (at `arc` along it) stops it: kTooClose within r of
  /// another line of its family, kSelfClose within r of a part of itself more than `selfArc`
  /// away along it (not while `closing`); kBoundary for no stop.
  LineTermination ProximityStop(int fi, const Eigen::Vector3d& p, double r, Index lineId,
    double arc, double selfArc, bool closing) const;
  void AddSample(int fi, const Eigen::Vector3d& p, Index lineId, double arc)
  {
    SampleLines[fi].push_back({ lineId, arc });
    Samples[fi].Add(p);
    CheckProgress();
  }
  /// LineDomain::Conformal: the map and the field in its plane (Plane stays null otherwise).
  void SetUpDomain(LineTracingResult& result);

  /// Queues a seed with its priority: the ratio of its distance to its family's lines to the
  /// optimal distance there (capped at 10: an empty neighbourhood).
  void Push(Seed seed)
  {
    seed.Order = NextOrder++;
    seed.Ratio = SeedRatio(seed);
    Queue.push(seed);
  }
  double SeedRatio(const Seed& seed) const
  {
    const double relaxed = RelaxedSpacing(seed.Position, SpacingAtSeed(seed));
    const double actual = DistanceToFamily(seed.Family, seed.Position);
    return relaxed > 0 ? std::min(10.0, actual / relaxed) : 10.0;
  }
  Seed MakeSeed(
    Index face, const Eigen::Vector3d& barycentric, int family, int level, SeedKind kind) const;
  void SeedInitial(const std::vector<UserSeed>& userSeeds);
  /// Traces the seed's line; adds it (and its seeds) or rejects it. True if a line was added.
  bool TraceSeed(const Seed& seed);
  void AddSeedsAlong(const TracedLine& line);
  void RunQueue();
  void FillPass();
  void ComputeCoverage(LineTracingResult& result) const;
  void CheckProgress()
  {
    if (Progress && ++Calls % 16 == 0)
    {
      // Progress is not known in advance: report the uncovered share of the fill order.
      ReportProgress(Progress, ProgressFraction);
    }
  }

  const TriangleMesh& Mesh;
  const PrincipalFieldView& Field;
  const PrincipalFieldView& Surface;
  const std::vector<Umbilic>& Umbilics;
  const LineTracingOptions& Options;
  const ProgressCallback& Progress;
  SurfaceLocator Locator;
  PointIndex UmbilicPositions;
  std::vector<char> UmbilicFace;
  double Epsilon = 0, FlatCurvature = 0, MaximumLength = 0, Kappa0 = 1, MeanEdge = 0;
  /// Lines closer than a quarter edge carry nothing the interpolation does not; the bound
  /// also bounds the work for a spacing given in the wrong units.
  double MinimumSpacing = 0;

  Eigen::Matrix2Xd Uv;
  std::unique_ptr<ConformalPlaneField> Plane;
  mutable Index PlaneSteps = 0, PlaneRejected = 0;

  std::array<GrowingPointIndex, 2> Samples;
  std::array<std::vector<SampleInfo>, 2> SampleLines;
  std::priority_queue<Seed, std::vector<Seed>, SeedOrder> Queue;
  std::uint64_t NextOrder = 0;
  std::vector<TracedLine> Lines;
  Index NumRejected = 0;
  Index NumSeedsTried = 0;
  int MaxLevel = 0;
  double ProgressFraction = 0;
  std::uint64_t Calls = 0;
};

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

/// Barycentric coordinates moved a thousandth into the face: seeds start inside a face, so a
/// closed line returning to its seed finds it there.
Eigen::Vector3d Interior(const Eigen::Vector3d& lambda)
{
  Eigen::Vector3d l = lambda.cwiseMax(1e-3);
  return l / l.sum();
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

void Tracer::SetUpDomain(LineTracingResult& result)
{
  result.Domain = LineDomain::Surface;
  if (Options.Domain != LineDomain::Conformal)
  {
    return;
  }
  try
  {
    ConformalParameterizationResult map = ComputeConformalParameterization(Mesh);
    if (map.NumFlippedFaces > 0 || !std::isfinite(map.MaximumAngleDistortion))
    {
      // Overlapping or collapsed triangles: a point of the plane would lie on two places of the
      // surface, or a face on none.
      result.DomainFallback =
        map.NumFlippedFaces > 0
          ? "the conformal map folds " + std::to_string(map.NumFlippedFaces) + " faces over others"
          : std::string("the conformal map collapses a face");
      return;
    }
    Uv = std::move(map.Coordinates);
    result.MeanAngleDistortion = map.MeanAngleDistortion;
  }
  catch (const InputError& e)
  {
    result.DomainFallback = e.what();
    return;
  }
  catch (const NumericalError& e)
  {
    result.DomainFallback = e.what();
    return;
  }
  ParameterSpaceTracingOptions plane;
  plane.Tolerance = Options.DomainTolerance;
  plane.IsotropyThreshold = Options.IsotropyThreshold;
  Plane = std::make_unique<ConformalPlaneField>(Mesh, Uv, Field, plane);
  result.Domain = LineDomain::Conformal;
}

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
    if (!seed.Retry)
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
  while (!Queue.empty())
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
  for (std::size_t i = 0; i < order.size(); ++i)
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

LineTracingResult Tracer::Run(const std::vector<UserSeed>& userSeeds)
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
    SetUpDomain(result);
    SeedInitial(userSeeds);
    RunQueue();
    FillPass();
  }
  ComputeCoverage(result);
  result.NumRejected = NumRejected;
  result.NumSeedsTried = NumSeedsTried;
  for (const TracedLine& line : Lines)
  {
    ++result.NumLines[static_cast<std::size_t>(line.Family - 1)];
  }
  result.Lines = std::move(Lines);
  result.NumSteps = PlaneSteps;
  result.NumRejectedSteps = PlaneRejected;
  Plane.reset();
  result.Parameters = std::move(Uv);
  ReportProgress(Progress, 1.0);
  return result;
}

} // namespace

LineTracingResult TraceCurvatureLines(const TriangleMesh& mesh, const PrincipalFieldView& field,
  const PrincipalFieldView& surface, const std::vector<Umbilic>& umbilics,
  const LineTracingOptions& options, const std::vector<UserSeed>& seeds,
  const ProgressCallback& progress)
{
  CheckInput(mesh, field, surface, options);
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
  Tracer tracer(mesh, field, surface, umbilics, options, progress);
  return tracer.Run(seeds);
}

} // namespace pqmesh
