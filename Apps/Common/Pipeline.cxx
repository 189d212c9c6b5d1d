#include "Pipeline.h"

#include "vtkPQArrayNames.h"

#include "Relative/PrescribedUmbilics.h"
#include "Relative/RelativeSphere.h"

#include "vtkPQCurvatureLineTracer.h"
#include "vtkPQCurvatureTensor.h"
#include "vtkPQDefaultSurfaceSource.h"
#include "vtkPQMeshValidator.h"
#include "vtkPQPlanarizer.h"
#include "vtkPQQuadExtractor.h"
#include "vtkPQRelativeCurvature.h"
#include "vtkPQRelativeSphere.h"
#include "vtkPQUmbilicDetector.h"

#include <vtkAlgorithm.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>

namespace pqmesh
{
namespace cli
{

void RegisterRunOptions(CLI::App* sub, RunOptions& options)
{
  sub->add_option("INPUT", options.Input, "Input surface (.vtp .vtk .obj .ply .stl .off)");
  sub->add_option("-o,--output", options.OutputFolder, "Output folder")->capture_default_str();
  sub
    ->add_option("--config", options.Config,
      "JSON object of run's options (keys: option names without the dashes, \"input\" for "
      "INPUT); the command line wins over it. pqmesh-studio saves its sessions so")
    ->check(CLI::ExistingFile);
  sub
    ->add_option("--edge-length", options.EdgeLength,
      "Edge length of the default surface's triangulation, in metres")
    ->capture_default_str()
    ->check(CLI::Range(0.02, 10.0));
  sub->add_option("--seed", options.Seed, "Seed of the default surface's triangulation")
    ->capture_default_str();
  sub->add_flag("--repair-orientation", options.RepairOrientation,
    "Re-orient faces that disagree with their neighbours instead of rejecting the input");
  sub->add_option("--image-size", options.ImageSize, "Width and height of the pictures in pixels")
    ->expected(2)
    ->capture_default_str();
  sub->add_flag("--dark", options.Dark, "Dark background in the pictures");
  // One group per stage: `--help` lists them so, pqmesh-studio makes its panels of them.
  const auto grouped = [sub](const char* group, const auto& registerOptions)
  {
    const std::size_t before = sub->get_options().size();
    registerOptions();
    const std::vector<CLI::Option*> all = sub->get_options();
    for (std::size_t i = before; i < all.size(); ++i)
    {
      all[i]->group(group);
    }
  };
  grouped(kCurvatureGroup, [&] { options.Curvature.Register(sub); });
  grouped(kRelativeGroup,
    [&]
    {
      options.Sphere.Register(sub, false);
      AddPointsOption(sub, "--prescribe", options.Prescribe,
        "Make R a spherical-harmonic support function (degree --sphere-lmax, default 3) for "
        "which these points are relative umbilics (thesis 5.3), instead of --sphere "
        "(repeatable): X,Y,Z, or any mesh file whose points are them");
    });
  grouped(kUmbilicGroup,
    [&]
    {
      options.Umbilics.Register(sub);
      AddPointsOption(sub, "--manual-umbilics", options.ManualUmbilics,
        "Umbilics to add by hand (thesis remark 6.4; repeatable): X,Y,Z, or any mesh file "
        "whose points are them");
    });
  grouped(kLineGroup,
    [&]
    {
      options.Trace.Register(sub);
      AddPointsOption(sub, "--seeds", options.Seeds,
        "Seed points of curvature lines (repeatable): X,Y,Z or X,Y,Z,FAMILY (1, 2, 0 = both), "
        "or any mesh file whose points are them (a .vtp int point array Family picks the "
        "families)",
        true);
    });
  options.Extract.SplitPolygons = true;
  grouped(kQuadGroup, [&] { options.Extract.Register(sub); });
  grouped(kPlanarizeGroup, [&] { options.Planarize.Register(sub); });
  RequireFiniteNumbers(sub); // pqmesh-studio's parsers too
}

const char* Pipeline::StageName(Stage stage)
{
  static const char* const names[] = { "surface", "curvature", "relative", "umbilics", "lines",
    "quads", "pq" };
  return stage >= 0 && stage < kNumberOfStages ? names[stage] : "";
}

Pipeline::Pipeline()
  : DefaultSurface(vtkSmartPointer<vtkPQDefaultSurfaceSource>::New())
  , Validator(vtkSmartPointer<vtkPQMeshValidator>::New())
  , Curvature(vtkSmartPointer<vtkPQCurvatureTensor>::New())
  , Relative(vtkSmartPointer<vtkPQRelativeCurvature>::New())
  , UmbilicDetector(vtkSmartPointer<vtkPQUmbilicDetector>::New())
  , Tracer(vtkSmartPointer<vtkPQCurvatureLineTracer>::New())
  , Extractor(vtkSmartPointer<vtkPQQuadExtractor>::New())
  , Planarizer(vtkSmartPointer<vtkPQPlanarizer>::New())
{
  Curvature->SetInputConnection(Validator->GetOutputPort());
  Relative->SetInputConnection(Curvature->GetOutputPort());
  UmbilicDetector->SetInputConnection(Relative->GetOutputPort());
  // Stage 4 starts on the umbilics' separatrices; stage 5 joins the umbilics no line reached.
  Tracer->SetInputConnection(Relative->GetOutputPort());
  Tracer->SetUmbilicsConnection(UmbilicDetector->GetOutputPort(0));
  // The tracer's output 1 is the surface with the map its lines were traced in (if any): the
  // extractor builds in that map, solved once.
  Extractor->SetInputConnection(Tracer->GetOutputPort(1));
  Extractor->SetLinesConnection(Tracer->GetOutputPort());
  Extractor->SetUmbilicsConnection(UmbilicDetector->GetOutputPort(0));
  // PQ perturbation stays near the surface.
  Planarizer->SetInputConnection(Extractor->GetOutputPort());
  Planarizer->SetReferenceConnection(Relative->GetOutputPort());
}

Pipeline::~Pipeline() = default;

void Pipeline::Configure(const RunOptions& options, const GlobalOptions& global)
{
  Completed = -1;
  // R first: a SPEC that cannot be used stops before any work.
  const bool prescribed = !options.Prescribe.empty();
  if (prescribed && (options.Sphere.Spec != RelativeSphereOptionsForCli().Spec ||
                      !options.Sphere.Rotation.empty()))
  {
    throw CommandError(kUsage, "--prescribe makes R: give no --sphere and no --sphere-rotate");
  }
  if (prescribed && options.Sphere.FitDegree != 0 &&
      (options.Sphere.FitDegree < 2 || options.Sphere.FitDegree > kMaxPrescribedDegree))
  {
    throw CommandError(kUsage, "--prescribe: --sphere-lmax must be 2 to " +
                                 std::to_string(kMaxPrescribedDegree) + " (0: 3)");
  }
  if (options.Trace.Field == "smooth" && !options.ManualUmbilics.empty())
  {
    throw CommandError(kUsage, "--manual-umbilics does not reach the lines with --field smooth "
                               "(the smooth field's singularities seed them): give one or the "
                               "other");
  }
  const std::array<std::string, 3> sphereOptions = { prescribed ? "prescribed"
                                                                : options.Sphere.Spec,
    std::to_string(options.Sphere.FitDegree), options.Sphere.Rotation };
  // The points, read again only when their items change.
  const auto readPoints = [&global](const std::vector<std::string>& items,
                            std::vector<std::string>& lastItems,
                            vtkSmartPointer<vtkPolyData>& points, const char* option, bool families)
  {
    if (items != lastItems || (!items.empty() && !points))
    {
      points = items.empty() ? nullptr : ReadPointList(items, option, families, global);
      lastItems = items;
      return true;
    }
    return false;
  };
  if (readPoints(options.Prescribe, PrescribeItems, PrescribePoints, "--prescribe", false))
  {
    PrescribedFor = {};
  }
  if (readPoints(options.ManualUmbilics, ManualItems, ManualPoints, "--manual-umbilics", false))
  {
    UmbilicDetector->SetManualUmbilicsData(ManualPoints);
  }
  if (readPoints(options.Seeds, SeedItems, SeedPointData, "--seeds", true))
  {
    Tracer->SetSeedsData(SeedPointData);
  }
  PrescribeDegree = options.Sphere.FitDegree;
  if (prescribed && sphereOptions != SphereOptions)
  {
    PrescribedFor = {};
    SphereOptions = sphereOptions;
  }
  else if (!prescribed && (!RelativeSphere || sphereOptions != SphereOptions))
  {
    Prescription = {};
    vtkSmartPointer<vtkPQRelativeSphere> sphere = options.Sphere.Build(global);
    RequireConvex(*options.Sphere.BuildCore(sphere), options.Sphere.Spec);
    RelativeSphere = sphere;
    SphereOptions = sphereOptions;
    Relative->SetRelativeSphere(RelativeSphere);
  }
  if (options.Input.empty())
  {
    DefaultSurface->SetEdgeLength(options.EdgeLength);
    DefaultSurface->SetSeed(options.Seed);
    if (Validator->GetInputAlgorithm() != DefaultSurface.GetPointer())
    {
      Validator->SetInputConnection(DefaultSurface->GetOutputPort());
    }
    InputMesh = nullptr;
    ReadPath.clear();
    SubjectName = "default surface";
  }
  else if (!Configured || options.Input != ReadPath)
  {
    const auto start = std::chrono::steady_clock::now();
    InputMesh = ReadMesh(options.Input, global).Mesh;
    ReadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ReadPath = options.Input;
    SubjectName = options.Input;
    Validator->SetInputData(InputMesh);
  }
  Validator->SetRepairOrientation(options.RepairOrientation);
  options.Curvature.Apply(Curvature);
  options.Umbilics.Apply(UmbilicDetector);
  options.Trace.Apply(Tracer);
  options.Extract.Apply(Extractor);
  options.Planarize.Apply(Planarizer);
  Configured = true;
}

vtkAlgorithm* Pipeline::Filter(Stage stage) const
{
  switch (stage)
  {
    case kSurface:
      return Validator;
    case kCurvature:
      return Curvature;
    case kRelative:
      return Relative;
    case kUmbilics:
      return UmbilicDetector;
    case kLines:
      return Tracer;
    case kQuads:
      return Extractor;
    case kPQ:
      return Planarizer;
    default:
      return nullptr;
  }
}

void Pipeline::Update(Stage last, const GlobalOptions& global)
{
  if (!Configured)
  {
    throw CommandError(kFailure, "the pipeline was updated before it was configured");
  }
  Completed = -1;
  for (int s = 0; s <= last && s < kNumberOfStages; ++s)
  {
    const auto start = std::chrono::steady_clock::now();
    try
    {
      if (s == kSurface && !InputMesh)
      {
        // The generated surface first, so that its errors name it.
        UpdateOrThrow(DefaultSurface, SubjectName, global);
      }
      if (s == kRelative && PrescribePoints)
      {
        PrescribeSphereIfNeeded(global);
      }
      UpdateOrThrow(Filter(static_cast<Stage>(s)), SubjectName, global);
    }
    catch (...)
    {
      // Cancelled or failed: the stage runs again at the next update, whatever VTK recorded.
      Filter(static_cast<Stage>(s))->Modified();
      throw;
    }
    // The surface stage's time includes reading the input, when Configure read it.
    StageSeconds[static_cast<std::size_t>(s)] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() +
      (s == kSurface ? ReadSeconds : 0.0);
    ReadSeconds = s == kSurface ? 0.0 : ReadSeconds;
    Completed = s;
  }
}

void Pipeline::PrescribeSphereIfNeeded(const GlobalOptions& global)
{
  const std::array<vtkMTimeType, 2> madeFor = { Curvature->GetOutput()->GetMTime(),
    static_cast<vtkMTimeType>(PrescribeDegree) };
  if (madeFor == PrescribedFor && RelativeSphere)
  {
    return;
  }
  Prescription = PrescribeSphere(Curvature->GetOutput(), PrescribePoints,
    SubjectName + ": --prescribe", PrescribeDegree, global);
  RelativeSphere = Prescription.Sphere;
  Relative->SetRelativeSphere(RelativeSphere);
  PrescribedFor = madeFor;
}

vtkPolyData* Pipeline::Surface() const
{
  return Relative->GetOutput();
}

vtkPolyData* Pipeline::Umbilics() const
{
  return UmbilicDetector->GetOutput(0);
}

vtkPolyData* Pipeline::UmbilicRegions() const
{
  return UmbilicDetector->GetOutput(1);
}

vtkPolyData* Pipeline::LineUmbilics() const
{
  return Tracer->GetDirectionField() == vtkPQCurvatureLineTracer::SMOOTH ? Tracer->GetOutput(2)
                                                                         : Umbilics();
}

vtkPolyData* Pipeline::Lines() const
{
  return Tracer->GetOutput();
}

vtkPolyData* Pipeline::Quads() const
{
  return Extractor->GetOutput();
}

vtkPQRelativeSphere* Pipeline::Sphere() const
{
  return RelativeSphere;
}

vtkPolyData* Pipeline::PQMesh() const
{
  return Planarizer->GetOutput();
}

} // namespace cli
} // namespace pqmesh
