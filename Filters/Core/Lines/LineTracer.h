// The network tracer's state, shared by its parts (internal to Filters/Core/Lines;
// CurvatureLineTracing.h is the stage's interface):
// - LineWalk.cxx: the field in a face, the spacing (thesis 4.23, 4.24), a line walked across
//   the faces (Runge-Kutta steps with exact edge crossings, or one segment per face) and the
//   stopping rules;
// - LineWalkInPlane.cxx: the conformal domain and a line walked in its parameter plane;
// - LineSeeding.cxx: the seed queue (separatrices, hierarchy levels 4.2.4), the fill pass and
//   the coverage;
// - CurvatureLineTracing.cxx: the checks and the whole run.
#pragma once

#include "Lines/CurvatureLineTracing.h"

#include "Lines/ParameterSpaceTracing.h"
#include "Mesh/GrowingPointIndex.h"
#include "Mesh/PointIndex.h"
#include "Mesh/SurfaceLocator.h"

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <queue>
#include <vector>

namespace pqmesh
{
namespace lines
{

constexpr double kPi = 3.14159265358979323846;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

inline double Diagonal(const TriangleMesh& mesh)
{
  const Eigen::AlignedBox3d box = mesh.BoundingBox();
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

/// Barycentric coordinates moved a thousandth into the face: seeds start inside a face, so a
/// closed line returning to its seed finds it there.
inline Eigen::Vector3d Interior(const Eigen::Vector3d& lambda)
{
  Eigen::Vector3d l = lambda.cwiseMax(1e-3);
  return l / l.sum();
}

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

  LineTracingResult Run(const std::vector<UserSeed>& userSeeds, const Eigen::Matrix2Xd* parameters);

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
  /// Walk's the conformal domain counterpart (same arguments and result).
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
  /// the conformal domain: the map and the field in its plane (Plane stays null otherwise).
  /// The map to trace in (`given`, or solved for Domain::Conformal) and the field in its plane;
  /// on the surface (with result.DomainFallback saying why) when there is none.
  void SetUpDomain(LineTracingResult& result, const Eigen::Matrix2Xd* given);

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
  /// Per family, the points of closed lines removed for being too short: any seed on or next to
  /// one traces the same loop again (its stopping distance plays no part), so none is tried.
  std::array<GrowingPointIndex, 2> ShortLoops;
  std::priority_queue<Seed, std::vector<Seed>, SeedOrder> Queue;
  std::uint64_t NextOrder = 0;
  std::vector<TracedLine> Lines;
  Index NumRejected = 0;
  Index NumSeedsTried = 0;
  Index NumSeedsTooShort = 0;
  /// The length of the removed lines, and the most it may reach before the seeding stops
  /// (RejectionBudget, CurvatureLineTracing.h).
  double RejectedLength = 0, RejectedLengthBudget = 0;
  bool BudgetExhausted = false;
  int MaxLevel = 0;
  double ProgressFraction = 0;
  std::uint64_t Calls = 0;
};

} // namespace lines
} // namespace pqmesh
