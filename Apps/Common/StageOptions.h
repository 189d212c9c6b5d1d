// The stages' options as the command line and pqmesh-studio register them (CLI11 options bound to
// structs whose defaults and ranges are Core's Options), what applies them to the filters, the
// one-line summaries of each stage's output, and the POINTS options (seeds, manual and
// prescribed umbilics). The application layer both programs share (PQMesh::App).
#pragma once

#include "CommandSupport.h"

#include "Curvature/CurvatureOptions.h"
#include "Fields/LineFieldOptions.h"
#include "Lines/LineTracingOptions.h"
#include "Planarization/PlanarizationOptions.h"
#include "Quads/QuadExtractionOptions.h"
#include "Umbilics/UmbilicOptions.h"

#include "Support/Text.h"

#include <CLI/CLI.hpp>

#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

class vtkPQCurvatureLineTracer;
class vtkPQPlanarizer;
class vtkPQQuadExtractor;
class vtkPQCurvatureTensor;
class vtkPQRelativeSphere;
class vtkPQUmbilicDetector;
class vtkPolyData;

namespace pqmesh
{
class RelativeSphere;
struct RelativeSphereSurvey;

namespace cli
{

/// CLI11's check for a Core option's range (Support/OptionRange.h, the one place it is
/// written): NONNEGATIVE or "NUMBER >= min" when it has no upper end, CLI::Range otherwise.
template<class T>
CLI::Validator InRange(const OptionRange<T>& range)
{
  if (range.Max == std::numeric_limits<T>::max())
  {
    // Not CLI11's NonNegativeNumber or Range: their messages print the largest double in
    // full (309 digits).
    const T min = range.Min;
    return CLI::Validator(
      [min](std::string& input) -> std::string
      {
        T value{};
        if (!CLI::detail::lexical_cast(input, value))
        {
          return "'" + input + "' is not a number";
        }
        return value >= min ? std::string()
                            : "Value " + input + " is below " + FormatNumber(double(min));
      },
      min == 0 ? std::string("NONNEGATIVE") : "NUMBER >= " + FormatNumber(double(min)));
  }
  return CLI::Range(range.Min, range.Max);
}

/// The curvature stage's options, shared by `pqmesh curvature` and `pqmesh run`.
struct CurvatureOptionsForCli
{
  std::string Method = ToString(CurvatureOptions().Method);
  double Radius = IntegralInvariantOptions().Radius;
  double RadiusFactor = IntegralInvariantOptions().RadiusFactor;
  std::string Domain = "patch";
  int PatchDegree = IntegralInvariantOptions().PatchDegree;
  int FrameDegree = IntegralInvariantOptions().FrameDegree;
  int Scales = IntegralInvariantOptions().Scales;
  double ScaleRatio = IntegralInvariantOptions().ScaleRatio;
  double Confidence = IntegralInvariantOptions().ConfidenceFactor;
  int Degree = JetFitOptions().Degree;
  int Rings = JetFitOptions().Rings;
  int Smooth = CurvatureOptions().SmoothingIterations;
  /// Whether an option only the integral invariants (or only the jet) read was given (set
  /// while parsing, so copies of the struct keep it): with --method auto it chooses its method
  /// (explicit flags win over the automatic choice).
  bool IntegralOptionGiven = false, JetOptionGiven = false;

  void Register(CLI::App* sub);
  /// The method the options ask for: Method, except that "auto" with an integral-invariant
  /// option given is "ii", and with a jet option given "jet".
  std::string RequestedMethod() const;
  void Apply(vtkPQCurvatureTensor* filter) const;
  /// What ran, from vtkPQCurvatureTensor's output: "jet, noise 0.0001h" or "auto: ii, noise
  /// 0.099h, quartic patch 12.9h, cubic frame, 2 smoothing steps".
  std::string ChoiceSummary(vtkPolyData* surface) const;
};

/// "k1 in [.., ..], k2 in [.., ..], N of M vertices invalid" from vtkPQCurvatureTensor's output.
std::string CurvatureSummary(vtkPolyData* surface);

/// The relative sphere's options (`--sphere SPEC --sphere-lmax L --sphere-rotate RX,RY,RZ`),
/// shared by `pqmesh relative`, `pqmesh sphere` and `pqmesh run`.
struct RelativeSphereOptionsForCli
{
  std::string Spec = "sphere";
  int FitDegree = 0;
  std::string Rotation;
  /// `positional`: SPEC is the command's first argument (`pqmesh sphere SPEC`).
  void Register(CLI::App* sub, bool positional);
  /// The sphere the options describe; a malformed SPEC is a CommandError(kUsage), a file that
  /// cannot be read one with kBadInput.
  vtkSmartPointer<vtkPQRelativeSphere> Build(const GlobalOptions& global) const;
  /// sphere->Build(), its errors as CommandErrors (bad parameters 3, a non-convex mesh 4).
  std::unique_ptr<RelativeSphere> BuildCore(vtkPQRelativeSphere* sphere) const;
  /// For commands where --sphere is optional (`umbilics`, `trace`): the sphere, checked to be
  /// strictly convex (RequireConvex), or null without --sphere (then --sphere-rotate and
  /// --sphere-lmax are usage errors).
  vtkSmartPointer<vtkPQRelativeSphere> BuildIfGiven(const GlobalOptions& global) const;
};

/// `surface` with stage 2's arrays for `sphere` (vtkPQRelativeCurvature, with a progress bar);
/// errors as CommandErrors naming `subject`.
vtkSmartPointer<vtkPolyData> WithRelativeCurvature(vtkPolyData* surface,
  vtkPQRelativeSphere* sphere, const std::string& subject, const GlobalOptions& global);

/// A relative sphere prescribed by umbilics (thesis 5.3) and what `pqmesh sphere` reports of it.
struct PrescribedSphere
{
  vtkSmartPointer<vtkPQRelativeSphere> Sphere;
  std::string Summary; ///< "2 prescribed umbilics at degree 3: 5 free directions, …"
};

/// The spherical-harmonic R of degree `degree` (0: 3) with the largest convexity margin for
/// which `points` (projected onto `surface`, a stage-1 output) are relative umbilics. Errors
/// (no points, a degree out of range, no convex R: kNumerical) are CommandErrors naming
/// `subject`; a point far from the surface gets a warning.
PrescribedSphere PrescribeSphere(vtkPolyData* surface, vtkPolyData* points,
  const std::string& subject, int degree, const GlobalOptions& global);

/// R's survey (20,000 normals); throws CommandError(kNumerical) naming where R is not
/// strictly convex.
RelativeSphereSurvey RequireConvex(const RelativeSphere& sphere, const std::string& spec);

/// "k1R in [.., ..], k2R in [.., ..], smallest angle ..." from vtkPQRelativeCurvature's output.
std::string RelativeSummary(vtkPolyData* surface);

/// Whether `mesh` (read from `path`) carries stage 1's tensor; arrays of those names with the
/// wrong shape are a CommandError(kBadInput).
bool HasCurvatureTensor(vtkPolyData* mesh, const std::string& path);

/// The validated surface read from `path` with its curvature tensor: its own arrays if it has
/// them, else stage 1's estimate with `curvatureOptions` (`*estimated` says which).
vtkSmartPointer<vtkPolyData> SurfaceWithTensor(const std::string& path,
  const CurvatureOptionsForCli& curvatureOptions, const GlobalOptions& global,
  bool* estimated = nullptr);

/// The umbilic stage's options, shared by `pqmesh umbilics` and `pqmesh run`.
struct UmbilicOptionsForCli
{
  std::string Detection = "index";
  double RegionThreshold = UmbilicOptions().RegionThreshold;
  double MinimumRegionArea = UmbilicOptions().MinimumRegionArea;
  double CancellationDistance = UmbilicOptions().CancellationDistance;
  double GenericTolerance = UmbilicOptions().GenericTolerance;

  void Register(CLI::App* sub);
  void Apply(vtkPQUmbilicDetector* filter) const;
};

/// "4 umbilics (4 wedges, 0 trisectors), 0 regions, 0 cancelled pairs, index sum 2" from
/// vtkPQUmbilicDetector's output.
std::string UmbilicSummary(vtkPolyData* umbilics);

/// The line tracing stage's options, shared by `pqmesh trace` and `pqmesh run`.
struct TraceOptionsForCli
{
  std::string Integration = "rk4";
  std::string Initial = "separatrices";
  double Epsilon = LineTracingOptions().Epsilon;
  double FlatCurvature = LineTracingOptions().FlatCurvature;
  double Spacing = LineTracingOptions().Spacing;
  double StopFactor = LineTracingOptions().StopFactor;
  double FillFactor = LineTracingOptions().FillFactor;
  double MinimumLengthFactor = LineTracingOptions().MinimumLengthFactor;
  double MaximumLength = LineTracingOptions().MaximumLength;
  double IsotropyThreshold = LineTracingOptions().IsotropyThreshold;
  int Families = LineTracingOptions().Families;
  int MaximumLines = LineTracingOptions().MaximumLines;
  std::string Field = "tensor";
  double FieldAlignment = ConjugateLineFieldOptions().Smooth.Alignment;
  bool FieldBoundary = ConjugateLineFieldOptions().Smooth.AlignToBoundary;
  std::string Domain = "surface";

  void Register(CLI::App* sub);
  void Apply(vtkPQCurvatureLineTracer* filter) const;
};

/// "52 + 48 lines, 3 rejected, uncovered 0.10% / 0.20%, median spacing 0.12" from
/// vtkPQCurvatureLineTracer's output.
std::string LineSummary(vtkPolyData* lines);

/// The quad extraction stage's options, shared by `pqmesh extract` and `pqmesh run`. Register
/// offers `--split-ngons` when SplitPolygons is false (extract), `--keep-ngons` when it is
/// true (run).
struct ExtractOptionsForCli
{
  bool SplitPolygons = false;
  double CornerAngle = QuadExtractionOptions().CornerAngle;
  double BoundaryTolerance = QuadExtractionOptions().BoundaryTolerance;
  double BoundarySnap = QuadExtractionOptions().BoundarySnap;
  std::string Domain = "auto";

  void Register(CLI::App* sub);
  void Apply(vtkPQQuadExtractor* filter) const;
};

/// "1852 faces, 89.6% quads (39×3, 125×5), planarity max 0.42 mean 0.0018, area ratio 0.999,
/// Euler characteristic 1 (as the surface)" from vtkPQQuadExtractor's output.
std::string QuadSummary(vtkPolyData* quads);

/// The planarization stage's options, shared by `pqmesh planarize` and `pqmesh run`.
struct PlanarizeOptionsForCli
{
  std::string Solver = "sqp";
  std::string Constraint = "diagonal";
  double Tolerance = PlanarizationOptions().Tolerance;
  std::string Fix = "none";
  double CloseWeight = PlanarizationOptions().CloseWeight;
  double FairWeight = PlanarizationOptions().FairWeight;
  double AnchorWeight = PlanarizationOptions().AnchorWeight;
  double ConvexityWeight = PlanarizationOptions().ConvexityWeight;
  double MinimumCornerAngle = PlanarizationOptions().MinimumCornerAngle;
  int MaxIterations = PlanarizationOptions().MaxIterations;
  void Register(CLI::App* sub);
  void Apply(vtkPQPlanarizer* filter) const;
};

/// "converged in 5 iterations; planarity max 0.0004 mean 3e-06, |angle defect| max 0.03,
/// closeness mean 0.032% max 0.22% of the diagonal" from vtkPQPlanarizer's output.
std::string PlanarizeSummary(vtkPolyData* pq);

/// The number of lines of stage 4's output traced from the user's seeds (SeedType kSeedUser).
int UserSeededLines(vtkPolyData* lines);

/// The points of the mesh file `path` (seeds, manual umbilics); a non-finite coordinate is a
/// CommandError(kBadInput) naming the file and the point.
vtkSmartPointer<vtkPolyData> ReadPoints(const std::string& path, const GlobalOptions& global);

/// Adds a POINTS option `name` bound to `items`: repeatable, one item per repetition (so that a
/// positional argument after it stays positional), inline points checked as they are parsed
/// (`families`: a seed's fourth number is allowed).
CLI::Option* AddPointsOption(CLI::App* sub, const std::string& name,
  std::vector<std::string>& items, const std::string& help, bool families = false);
/// Whether `option` is a POINTS option (AddPointsOption).
bool IsPointsOption(const CLI::Option* option);

/// True when `item` of a POINTS option spells one point ("X,Y,Z" or "X,Y,Z,FAMILY": digits,
/// signs, points, exponents and commas only), false when it names a file.
bool IsInlinePoint(const std::string& item);
/// The items of a POINTS option that name files (the inputs an output must not overwrite).
std::vector<std::string> PointListFiles(const std::vector<std::string>& items);
/// One point as an item of a POINTS option: "X,Y,Z", or "X,Y,Z,FAMILY" for `family` ≥ 0
/// (9 significant digits: far below any mesh's edge length).
std::string SpellPoint(const double point[3], int family = -1);
/// The points of a POINTS option (`--seeds`, `--manual-umbilics`, `--prescribe`): each item
/// is one point (IsInlinePoint) or a mesh file whose points are used (ReadPoints). With
/// `families` (seeds) the result has the int point array Family: an inline point's fourth
/// number (1, 2, or 0 for both; both when absent), a file's own Family array or 0. A malformed
/// item is a CommandError(kUsage) naming `option` and the item.
vtkSmartPointer<vtkPolyData> ReadPointList(const std::vector<std::string>& items,
  const std::string& option, bool families, const GlobalOptions& global);

/// Adds to every floating-point option of `app` and its subcommands a check that its value is a
/// finite number (CLI11's range checks let "nan" through: NaN compares false with every
/// bound). Applying it twice adds the check once.
void RequireFiniteNumbers(CLI::App* app);

} // namespace cli
} // namespace pqmesh
