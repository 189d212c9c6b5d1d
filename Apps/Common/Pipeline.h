// The whole pipeline as one object: `pqmesh run`'s options, and the connected filters they set
// (surface → validator → curvature → relative curvature → umbilics → lines → quads → PQ mesh).
// `pqmesh run` updates it once and writes every result; pqmesh-studio keeps one and updates
// the stages its views show after each change (VTK re-executes only what a change affects).
#pragma once

#include "StageOptions.h"

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;
class vtkPQCurvatureLineTracer;
class vtkPQCurvatureTensor;
class vtkPQDefaultSurfaceSource;
class vtkPQMeshValidator;
class vtkPQPlanarizer;
class vtkPQQuadExtractor;
class vtkPQRelativeCurvature;
class vtkPQRelativeSphere;
class vtkPQUmbilicDetector;

namespace pqmesh
{
namespace cli
{

/// `pqmesh run`'s option groups, one per stage: the headings `--help` lists the options under
/// (CLI11's Option::group), and the panels pqmesh-studio makes of them. Groups, not CLI11
/// option-group subcommands: those have empty names, and CLI11 2.1 takes an empty argument
/// for such a subcommand and loops forever (found by the command-line fuzzer).
inline constexpr const char* kCurvatureGroup = "Stage 1: curvature";
inline constexpr const char* kRelativeGroup = "Stage 2: the relative sphere R";
inline constexpr const char* kUmbilicGroup = "Stage 3: umbilics";
inline constexpr const char* kLineGroup = "Stage 4: curvature lines";
inline constexpr const char* kQuadGroup = "Stage 5: quad extraction";
inline constexpr const char* kPlanarizeGroup = "Stage 6: planarization";

struct RunOptions
{
  CurvatureOptionsForCli Curvature;
  RelativeSphereOptionsForCli Sphere;
  UmbilicOptionsForCli Umbilics;
  TraceOptionsForCli Trace;
  ExtractOptionsForCli Extract;
  PlanarizeOptionsForCli Planarize;
  /// POINTS options (ReadPointList): R prescribed by umbilics (stage 2, thesis 5.3), umbilics
  /// added by hand (stage 3, remark 6.4), seeds of curvature lines (stage 4).
  std::vector<std::string> Prescribe;
  std::vector<std::string> ManualUmbilics;
  std::vector<std::string> Seeds;
  std::string Input;
  std::string Config;
  std::string OutputFolder = "pqmesh-out";
  double EdgeLength = 0.2;
  unsigned Seed = 20261214;
  bool RepairOrientation = false;
  std::vector<int> ImageSize{ 1200, 900 };
  bool Dark = false;
};

/// Registers `pqmesh run`'s arguments and options on `run`, bound to `options` (which must
/// outlive it): the input and output ones first, then one option group per stage.
void RegisterRunOptions(CLI::App* run, RunOptions& options);

class Pipeline
{
public:
  enum Stage : int
  {
    kSurface = 0, ///< the input, validated (with normals)
    kCurvature,   ///< stage 1's tensors
    kRelative,    ///< stage 2's relative tensors: the surface every later stage reads
    kUmbilics,
    kLines,
    kQuads,
    kPQ,
    kNumberOfStages
  };
  static const char* StageName(Stage stage);

  Pipeline();
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  /// Sets every filter from `options`. The input is read again and R rebuilt only when their
  /// options changed, and so are the POINTS options' points. Errors (an unreadable input, a
  /// SPEC R cannot be made of, R not strictly convex, a malformed point, --prescribe with
  /// --sphere) are CommandErrors. A prescribed R needs stage 1's curvature, so Update makes it
  /// (as part of stage 2) when the points, --sphere-lmax or the curvature changed.
  void Configure(const RunOptions& options, const GlobalOptions& global);

  /// Brings the stages up to `last` up to date, one after the other; each stage's errors are a
  /// CommandError naming the input. Seconds(stage) is the time its update took (near 0 when
  /// nothing changed; the surface's includes reading the input).
  void Update(Stage last, const GlobalOptions& global);

  /// The last stage the latest Update brought up to date (-1: none, also after Configure;
  /// below `last` when a stage failed or was cancelled).
  int LastCompleted() const { return Completed; }
  double Seconds(Stage stage) const { return StageSeconds[static_cast<std::size_t>(stage)]; }
  vtkAlgorithm* Filter(Stage stage) const;
  /// "default surface" or the input's path: the subject of error messages.
  const std::string& Subject() const { return SubjectName; }

  vtkPolyData* Surface() const; ///< stage 2's output: the validated surface with all tensors
  vtkPolyData* Umbilics() const;
  vtkPolyData* UmbilicRegions() const;
  vtkPolyData* Lines() const;
  /// The umbilics the lines started from: stage 3's, or with `--field smooth` the smooth
  /// field's singularities (the tracer's output 2).
  vtkPolyData* LineUmbilics() const;
  vtkPolyData* Quads() const;
  vtkPolyData* PQMesh() const;
  /// R as last configured, or (--prescribe) as last prescribed by Update.
  vtkPQRelativeSphere* Sphere() const;
  /// The prescribed R's summary ("2 prescribed umbilics at degree 3: …"); empty without
  /// --prescribe or before Update made it.
  const std::string& PrescriptionSummary() const { return Prescription.Summary; }

private:
  /// Makes R from the prescribed points unless it was made for this curvature and degree.
  void PrescribeSphereIfNeeded(const GlobalOptions& global);

  vtkSmartPointer<vtkPQDefaultSurfaceSource> DefaultSurface;
  vtkSmartPointer<vtkPolyData> InputMesh;
  vtkSmartPointer<vtkPQMeshValidator> Validator;
  vtkSmartPointer<vtkPQCurvatureTensor> Curvature;
  vtkSmartPointer<vtkPQRelativeSphere> RelativeSphere;
  vtkSmartPointer<vtkPQRelativeCurvature> Relative;
  vtkSmartPointer<vtkPQUmbilicDetector> UmbilicDetector;
  vtkSmartPointer<vtkPQCurvatureLineTracer> Tracer;
  vtkSmartPointer<vtkPQQuadExtractor> Extractor;
  vtkSmartPointer<vtkPQPlanarizer> Planarizer;
  std::array<double, kNumberOfStages> StageSeconds{};
  std::string SubjectName;
  std::string ReadPath; ///< the input InputMesh was read from
  /// Spec, FitDegree, Rotation R was built with ("prescribed" as Spec for --prescribe).
  std::array<std::string, 3> SphereOptions;
  std::vector<std::string> PrescribeItems, ManualItems, SeedItems; ///< as last configured
  vtkSmartPointer<vtkPolyData> PrescribePoints, ManualPoints, SeedPointData;
  int PrescribeDegree = 0;
  /// What the prescribed R was made for: the curvature output's MTime and --sphere-lmax
  /// (0: not made yet).
  std::array<vtkMTimeType, 2> PrescribedFor{};
  PrescribedSphere Prescription;
  bool Configured = false;
  int Completed = -1;
  double ReadSeconds = 0; ///< reading the input in the latest Configure, until Update counts it
};

} // namespace cli
} // namespace pqmesh
