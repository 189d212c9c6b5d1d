// pqmesh run [INPUT] [-o DIR] [--config FILE]: the whole pipeline (Pipeline.h), on the embedded
// default surface when no input is given. Each stage writes its file and picture into DIR, and
// summary.json (written last) records every stage's time and figures.
#include "Commands.h"

#include "vtkPQArrayNames.h"

#include "Pipeline.h"
#include "RunConfig.h"
#include "vtkPQConversion.h"

#include "Support/ProcessMemory.h"

#include "Support/AtomicFile.h"
#include "Support/Error.h"

#include "vtkPQMessageCollector.h"
#include "vtkPQRelativeSphere.h"
#include "vtkPQRepresentation.h"
#include "vtkPQScene.h"

#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <unistd.h>

namespace pqmesh
{
namespace cli
{

namespace
{

class Stopwatch
{
public:
  double Seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - Start).count();
  }

private:
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
};

/// The files pqmesh run may write into its folder (Documentation/cli.md).
const std::vector<std::string>& RunFiles()
{
  static const std::vector<std::string> files = { "surface.vtp", "surface.png", "curvature.png",
    "relative.png", "umbilics.vtp", "umbilic-regions.vtp", "umbilics.png", "lines.vtp", "lines.png",
    "quads.vtp", "quads.png", "pq.vtp", "pq.obj", "pq.png", "overview.png", "summary.json" };
  return files;
}

/// Where a run writes before its files replace the folder's: a hidden folder inside it (the
/// same file system, so that each move is a rename), removed with what it holds unless
/// committed. An interrupted or failed run thus leaves no file of its own, and never a mix of
/// its files and an earlier run's.
class StagingFolder
{
public:
  explicit StagingFolder(const std::filesystem::path& folder)
    : Folder(folder)
    , Path(folder / Name())
  {
    std::error_code error;
    std::filesystem::remove_all(Path, error);
    if (!std::filesystem::create_directory(Path, error))
    {
      throw CommandError(
        kFailure, Path.string() + ": cannot create the folder: " + error.message());
    }
  }
  ~StagingFolder()
  {
    std::error_code error;
    std::filesystem::remove_all(Path, error);
  }
  /// The staging folder's name (in the run's folder).
  static std::string Name() { return ".pqmesh-run-" + std::to_string(::getpid()); }
  /// `message` with the staging folder's files named as the run's folder's.
  static std::string Public(std::string message)
  {
    const std::string hidden = "/" + Name();
    for (std::size_t at = message.find(hidden); at != std::string::npos; at = message.find(hidden))
    {
      message.erase(at, hidden.size());
    }
    return message;
  }
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  /// Where to write the run's file `name` (one of RunFiles()).
  std::string File(const std::string& name) const
  {
    if (std::find(RunFiles().begin(), RunFiles().end(), name) == RunFiles().end())
    {
      throw CommandError(kFailure, "internal error: " + name + " is not a file of pqmesh run");
    }
    return (Path / name).string();
  }

  /// Moves `files` (in their order: summary.json last) into the folder, after removing the
  /// files an earlier run wrote there that this one did not.
  void Commit(const std::vector<std::string>& files) const
  {
    namespace fs = std::filesystem;
    std::error_code error;
    for (const std::string& name : RunFiles())
    {
      if (std::find(files.begin(), files.end(), name) == files.end())
      {
        fs::remove(Folder / name, error);
      }
    }
    for (const std::string& name : files)
    {
      fs::rename(Path / name, Folder / name, error);
      if (error)
      {
        throw CommandError(
          kFailure, (Folder / name).string() + ": cannot write the file: " + error.message());
      }
    }
  }

private:
  std::filesystem::path Folder;
  std::filesystem::path Path;
};

void WritePicture(vtkPQScene* scene, const RunOptions& options, const std::string& path)
{
  scene->SetImageSize(options.ImageSize[0], options.ImageSize[1]);
  if (options.Dark)
  {
    scene->SetBackgroundToDark();
  }
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  scene->AddObserver(vtkCommand::ErrorEvent, messages);
  if (!scene->WritePNG(path.c_str()))
  {
    throw CommandError(kFailure, messages->GetErrorText());
  }
}

/// What a fabricator sees of a stage-5 or stage-6 mesh (summary.json's `fabrication`; degrees;
/// a ratio that is infinite, from an edge or a face of size 0, is null).
nlohmann::ordered_json FabricationFigures(vtkPolyData* mesh)
{
  auto finite = [](double value)
  { return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(); };
  return { { "irregularVertices",
             static_cast<long long>(FieldValue(mesh, names::NumberOfIrregularVertices)) },
    { "minCornerAngle", FieldValue(mesh, names::MinCornerAngle) },
    { "cornerAngleP1", FieldValue(mesh, names::CornerAngleP1) },
    { "maxEdgeRatio", finite(FieldValue(mesh, names::MaxEdgeRatio)) },
    { "areaSpread", finite(FieldValue(mesh, names::AreaSpread)) } };
}

/// Appends a stage's summary and prints one line for it as it finishes ("pqmesh run: lines
/// 1.24 s: family1 69, family2 102, ..."): the scalar figures of summary.json's entry.
void AddStage(
  nlohmann::ordered_json& stages, const GlobalOptions& global, nlohmann::ordered_json stage)
{
  if (!global.Quiet)
  {
    std::ostringstream line;
    line << "pqmesh run: " << stage["stage"].get<std::string>() << " " << std::fixed
         << std::setprecision(2) << stage["seconds"].get<double>() << " s";
    const char* separator = ": ";
    for (const auto& [key, value] : stage.items())
    {
      if (key == "stage" || key == "seconds" || key == "file" || !value.is_primitive())
      {
        continue;
      }
      line << separator << key << " ";
      if (value.is_number_float())
      {
        line << std::defaultfloat << std::setprecision(4) << value.get<double>();
      }
      else
      {
        line << (value.is_string() ? value.get<std::string>() : value.dump());
      }
      separator = ", ";
    }
    std::cout << line.str() << std::endl; // as it happens, also into a pipe
  }
  stages.push_back(std::move(stage));
}

int RunPipeline(const RunOptions& options, const GlobalOptions& global)
{
  namespace fs = std::filesystem;
  // Stage 6's factorisations reuse freed memory instead of mapping it afresh
  // (planarization.md: a sixth of the time at 100k quads).
  pqmesh::RetainFreedMemory();
  const Stopwatch total;
  const fs::path folder = options.OutputFolder;
  std::error_code error;
  if (fs::exists(folder, error) && !fs::is_directory(folder, error))
  {
    throw CommandError(kUsage, folder.string() + ": exists and is not a folder");
  }
  if (options.ImageSize.size() != 2 || options.ImageSize[0] < 16 || options.ImageSize[1] < 16 ||
      options.ImageSize[0] > 8192 || options.ImageSize[1] > 8192)
  {
    throw CommandError(kUsage, "--image-size takes two sizes between 16 and 8192 pixels");
  }
  // The staging folder is new: no input can be among its files (RefuseToOverwriteInputs checked
  // the folder's own before the run).
  const std::vector<std::string> inputs;
  // A failed run leaves no summary.json (Documentation/cli.md): an earlier run's would present
  // the folder as this run's result.
  fs::remove(folder / "summary.json", error);

  nlohmann::ordered_json summary;
  summary["pqmesh"] = PQMESH_VERSION;
  summary["input"] = options.Input.empty() ? "embedded default surface" : options.Input;
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();

  // Configure builds R first: a SPEC that cannot be used stops the run before any file.
  Pipeline pipeline;
  pipeline.Configure(options, global);
  for (int s = 0; s < Pipeline::kNumberOfStages; ++s)
  {
    const auto stage = static_cast<Pipeline::Stage>(s);
    AttachProgressBar(pipeline.Filter(stage),
      s == Pipeline::kRelative  ? "relative curvature"
      : s == Pipeline::kSurface ? "surface"
                                : Pipeline::StageName(stage),
      global);
  }
  pipeline.Update(Pipeline::kPQ, global);
  vtkPolyData* surface = pipeline.Surface();
  vtkPolyData* lines = pipeline.Lines();
  vtkPolyData* quads = pipeline.Quads();
  vtkPolyData* pq = pipeline.PQMesh();
  vtkPQRelativeSphere* sphere = pipeline.Sphere();
  const double validationSeconds = pipeline.Seconds(Pipeline::kSurface);
  const double curvatureSeconds = pipeline.Seconds(Pipeline::kCurvature);
  const double relativeSeconds = pipeline.Seconds(Pipeline::kRelative);
  const double umbilicSeconds = pipeline.Seconds(Pipeline::kUmbilics);
  const double lineSeconds = pipeline.Seconds(Pipeline::kLines);
  const double quadSeconds = pipeline.Seconds(Pipeline::kQuads);
  const double pqSeconds = pipeline.Seconds(Pipeline::kPQ);

  fs::create_directories(folder, error);
  if (error)
  {
    throw CommandError(
      kFailure, folder.string() + ": cannot create the folder: " + error.message());
  }
  const StagingFolder staging(folder);
  auto output = [&staging](const char* name) { return staging.File(name); };
  const std::string surfacePath = output("surface.vtp");
  const Stopwatch writeTime;
  WriteMesh(surface, surfacePath, inputs);
  const double surfaceSeconds = validationSeconds + writeTime.Seconds();

  std::vector<std::string> files = { "surface.vtp" };
  {
    auto scene = vtkSmartPointer<vtkPQScene>::New();
    const std::string title = "surface: " + std::to_string(surface->GetNumberOfPolys()) +
                              " triangles, " + std::to_string(surface->GetNumberOfPoints()) +
                              " points";
    scene->AddView(title.c_str());
    scene->AddSurface(surface, nullptr, true);
    WritePicture(scene, options, output("surface.png"));
    files.push_back("surface.png");
  }
  AddStage(stages, global,
    { { "stage", "surface" }, { "seconds", surfaceSeconds },
      { "points", surface->GetNumberOfPoints() }, { "triangles", surface->GetNumberOfPolys() },
      { "components", static_cast<int>(FieldValue(surface, names::NumberOfComponents)) },
      { "boundaryLoops", static_cast<int>(FieldValue(surface, names::NumberOfBoundaryLoops)) },
      { "eulerCharacteristic", static_cast<int>(FieldValue(surface, names::EulerCharacteristic)) },
      { "meanEdgeLength", FieldValue(surface, names::MeanEdgeLength) },
      { "file", "surface.vtp" } });

  {
    auto scene = vtkSmartPointer<vtkPQScene>::New();
    scene->AddView("k1 (larger principal curvature)");
    scene->AddSurface(surface, names::PrincipalCurvatures, false, 0);
    scene->AddView("k2 (smaller principal curvature)");
    scene->AddSurface(surface, names::PrincipalCurvatures, false, 1);
    WritePicture(scene, options, output("curvature.png"));
    files.push_back("curvature.png");
  }
  vtkDataArray* range = surface->GetFieldData()->GetArray(names::CurvatureRange);
  AddStage(stages, global,
    { { "stage", "curvature" }, { "seconds", curvatureSeconds },
      { "method", convert::FieldString(surface->GetFieldData(), names::CurvatureMethod) },
      { "requestedMethod", options.Curvature.RequestedMethod() },
      { "choice", convert::FieldString(surface->GetFieldData(), names::CurvatureChoice) },
      { "noiseLevel", FieldValue(surface, names::NoiseLevel) },
      { "scale", FieldValue(surface, names::CurvatureScale) },
      { "k1", { range->GetComponent(0, 0), range->GetComponent(1, 0) } },
      { "k2", { range->GetComponent(2, 0), range->GetComponent(3, 0) } },
      { "invalid", static_cast<long long>(FieldValue(surface, names::NumberOfInvalidCurvatures)) },
      { "file", "surface.vtp" } });

  {
    auto scene = vtkSmartPointer<vtkPQScene>::New();
    scene->SetColorRangeQuantile(0.01); // R's flat spots make extreme values
    scene->AddView("k1R (larger relative curvature)");
    scene->AddSurface(surface, names::RelativeCurvatures, false, 0);
    scene->AddView("angle between the relative directions (degrees)");
    scene->AddSurface(surface, names::RelativeAngle, false, 0);
    scene->SetColumns(2);
    scene->AddView("relative directions (1 orange, 2 blue)");
    scene->AddSurface(surface, nullptr, false);
    // R itself, with the part of it the surface's normals use. Stage 2 made the arrays and R
    // was checked before it: a failure here is ours.
    auto tessellation = vtkSmartPointer<vtkPolyData>::New();
    scene->SetColorRangeQuantile(0.0);
    const bool glyphs = scene->AddDirectionGlyphs(surface, "Relative",
                          vtkPQRepresentation::DefaultGlyphSpacing(surface)) >= 0;
    const bool tessellated = sphere->Tessellate(tessellation, 4) == 1;
    scene->AddView(("R (" + sphere->Describe() + ") and the Gauss image of S").c_str());
    if (!glyphs || !tessellated || !scene->AddRelativeSphere(tessellation, surface))
    {
      throw CommandError(kFailure, "relative.png: cannot draw the relative directions or R");
    }
    WritePicture(scene, options, output("relative.png"));
    files.push_back("relative.png");
  }
  {
    vtkDataArray* k = surface->GetPointData()->GetArray(names::RelativeCurvatures);
    double k1[2], k2[2];
    k->GetRange(k1, 0);
    k->GetRange(k2, 1);
    AddStage(stages, global,
      { { "stage", "relative" }, { "seconds", relativeSeconds },
        { "sphere", pipeline.PrescriptionSummary().empty()
                      ? sphere->Describe()
                      : sphere->Describe() + " of " + pipeline.PrescriptionSummary() },
        { "k1R", { k1[0], k1[1] } }, { "k2R", { k2[0], k2[1] } },
        { "smallestAngle", FieldValue(surface, names::SmallestRelativeAngle) },
        { "angleBound", FieldValue(surface, names::MinimumAngleBound) },
        { "nonConvexNormals",
          static_cast<long long>(FieldValue(surface, names::NumberOfNonConvexNormals)) },
        { "file", "surface.vtp" } });
  }

  {
    const Stopwatch writeUmbilics;
    WriteMesh(pipeline.Umbilics(), output("umbilics.vtp"), inputs);
    WriteMesh(pipeline.UmbilicRegions(), output("umbilic-regions.vtp"), inputs);
    files.push_back("umbilics.vtp");
    files.push_back("umbilic-regions.vtp");
    auto scene = vtkSmartPointer<vtkPQScene>::New();
    const std::string title = "umbilics: " + UmbilicSummary(pipeline.Umbilics());
    scene->AddView(title.c_str());
    scene->AddSurface(surface, nullptr, false);
    scene->AddUmbilics(pipeline.Umbilics(), pipeline.UmbilicRegions(),
      vtkPQRepresentation::DefaultUmbilicRadius(surface));
    WritePicture(scene, options, output("umbilics.png"));
    files.push_back("umbilics.png");
    vtkPolyData* points = pipeline.Umbilics();
    AddStage(stages, global,
      { { "stage", "umbilics" }, { "seconds", umbilicSeconds + writeUmbilics.Seconds() },
        { "field", convert::FieldString(points->GetFieldData(), names::UmbilicField) },
        { "umbilics", points->GetNumberOfPoints() },
        { "wedges", static_cast<int>(FieldValue(points, names::NumberOfWedges)) },
        { "trisectors", static_cast<int>(FieldValue(points, names::NumberOfTrisectors)) },
        { "notGeneric", static_cast<int>(FieldValue(points, names::NumberOfNotGeneric)) },
        { "manual", static_cast<int>(FieldValue(points, names::NumberOfManual)) },
        { "regions", static_cast<int>(FieldValue(points, names::NumberOfRegions)) },
        { "cancelledPairs", static_cast<int>(FieldValue(points, names::NumberOfCancelledPairs)) },
        { "indexSum", FieldValue(points, names::IndexSum) }, { "file", "umbilics.vtp" } });
  }

  {
    const Stopwatch writeLines;
    WriteMesh(lines, output("lines.vtp"), inputs);
    files.push_back("lines.vtp");
    auto scene = vtkSmartPointer<vtkPQScene>::New();
    const std::string title = "lines: " + LineSummary(lines);
    scene->AddView(title.c_str());
    scene->AddSurface(surface, nullptr, false);
    scene->AddCurvatureLines(lines, vtkPQRepresentation::DefaultLineTubeRadius(surface));
    scene->AddUmbilics(
      pipeline.LineUmbilics(), nullptr, vtkPQRepresentation::DefaultUmbilicRadius(surface));
    WritePicture(scene, options, output("lines.png"));
    files.push_back("lines.png");
    nlohmann::ordered_json stage = { { "stage", "lines" },
      { "seconds", lineSeconds + writeLines.Seconds() },
      { "field", convert::FieldString(lines->GetFieldData(), names::LineField) },
      { "family1", static_cast<int>(FieldValue(lines, names::NumberOfFamily1Lines)) },
      { "family2", static_cast<int>(FieldValue(lines, names::NumberOfFamily2Lines)) },
      { "rejected", static_cast<int>(FieldValue(lines, names::NumberOfRejectedLines)) },
      { "userSeeded", UserSeededLines(lines) },
      { "uncovered1", FieldValue(lines, names::UncoveredFraction1) },
      { "uncovered2", FieldValue(lines, names::UncoveredFraction2) },
      { "epsilon", FieldValue(lines, names::Epsilon) },
      { "medianSpacing", FieldValue(lines, names::MedianSpacing) }, { "file", "lines.vtp" } };
    if (lines->GetFieldData()->GetArray(names::FieldEnergy))
    {
      // --field smooth: the smooth field's figures.
      stage["directionField"] = "smooth";
      stage["fieldEnergy"] = FieldValue(lines, names::FieldEnergy);
      stage["fieldSingularities"] =
        static_cast<int>(FieldValue(lines, names::NumberOfFieldSingularities));
      stage["fieldIndexSum"] = FieldValue(lines, names::FieldIndexSum);
      stage["minimumPairAngle"] = FieldValue(lines, names::MinimumPairAngle);
      stage["medianPairAngle"] = FieldValue(lines, names::MedianPairAngle);
      stage["degeneratePairs"] =
        static_cast<int>(FieldValue(lines, names::NumberOfDegeneratePairs));
    }
    stage["domain"] = convert::FieldString(lines->GetFieldData(), names::Domain);
    if (lines->GetFieldData()->GetArray(names::MeanAngleDistortion))
    {
      stage["meanAngleDistortion"] = FieldValue(lines, names::MeanAngleDistortion);
      stage["steps"] = static_cast<long long>(FieldValue(lines, names::NumberOfSteps));
      stage["rejectedSteps"] =
        static_cast<long long>(FieldValue(lines, names::NumberOfRejectedSteps));
    }
    AddStage(stages, global, stage);
  }

  {
    const Stopwatch writeQuads;
    WriteMesh(quads, output("quads.vtp"), inputs);
    files.push_back("quads.vtp");
    auto scene = vtkSmartPointer<vtkPQScene>::New();
    std::ostringstream title;
    title << "quad mesh: " << quads->GetNumberOfPolys() << " faces, " << std::fixed
          << std::setprecision(1) << 100 * FieldValue(quads, names::QuadFraction)
          << "% quads, coloured by planarity (1st to 99th percentile)";
    scene->AddView(title.str().c_str());
    scene->SetColorRangeQuantile(0.01); // a few skew n-gons would take the whole range
    scene->AddSurface(quads, names::Planarity, true);
    WritePicture(scene, options, output("quads.png"));
    files.push_back("quads.png");
    std::map<std::string, int> sizes;
    if (vtkDataArray* counts = quads->GetFieldData()->GetArray(names::FaceSizeCounts))
    {
      for (vtkIdType n = 0; n < counts->GetNumberOfTuples(); ++n)
      {
        if (counts->GetComponent(n, 0) > 0)
        {
          sizes[std::to_string(n)] = static_cast<int>(counts->GetComponent(n, 0));
        }
      }
    }
    AddStage(stages, global,
      { { "stage", "quads" }, { "seconds", quadSeconds + writeQuads.Seconds() },
        { "faces", static_cast<long long>(quads->GetNumberOfPolys()) },
        { "quadFraction", FieldValue(quads, names::QuadFraction) }, { "faceSizes", sizes },
        { "maxPlanarity", FieldValue(quads, names::MaxPlanarity) },
        { "meanPlanarity", FieldValue(quads, names::MeanPlanarity) },
        { "minimumCrossingAngle", FieldValue(quads, names::MinimumCrossingAngle) },
        { "fabrication", FabricationFigures(quads) },
        { "areaRatio", FieldValue(quads, names::AreaRatio) },
        { "eulerCharacteristic", static_cast<int>(FieldValue(quads, names::EulerCharacteristic)) },
        { "topologyMatches", FieldValue(quads, names::TopologyMatches) == 1 },
        { "domain", convert::FieldString(quads->GetFieldData(), names::Domain) },
        { "file", "quads.vtp" } });
  }

  {
    const Stopwatch writePq;
    WriteMesh(pq, output("pq.vtp"), inputs);
    WriteMesh(pq, output("pq.obj"), inputs);
    files.push_back("pq.vtp");
    files.push_back("pq.obj");
    const double writeSeconds = writePq.Seconds();
    auto scene = vtkSmartPointer<vtkPQScene>::New();
    std::ostringstream title;
    title << "PQ mesh: " << pq->GetNumberOfPolys() << " faces, max planarity " << std::scientific
          << std::setprecision(1) << FieldValue(pq, names::MaxPlanarity) << " (before "
          << FieldValue(quads, names::MaxPlanarity) << "), coloured by planarity";
    scene->AddView(title.str().c_str());
    scene->AddSurface(pq, names::Planarity, true);
    WritePicture(scene, options, output("pq.png"));
    files.push_back("pq.png");
    const double diagonal = FieldValue(pq, names::ReferenceDiagonal);
    AddStage(stages, global,
      { { "stage", "pq" }, { "seconds", pqSeconds + writeSeconds },
        { "converged", FieldValue(pq, names::Converged) == 1 },
        { "iterations", static_cast<int>(FieldValue(pq, names::Iterations)) },
        { "solver", options.Planarize.Solver },
        { "faces", static_cast<long long>(pq->GetNumberOfPolys()) },
        { "quadFraction", FieldValue(pq, names::QuadFraction) },
        { "maxPlanarity", FieldValue(pq, names::MaxPlanarity) },
        { "meanPlanarity", FieldValue(pq, names::MeanPlanarity) },
        { "maxAbsAngleDefect", FieldValue(pq, names::MaxAbsAngleDefect) },
        { "fabrication", FabricationFigures(pq) },
        { "meanCloseness", FieldValue(pq, names::MeanCloseness) },
        { "maxCloseness", FieldValue(pq, names::MaxCloseness) },
        { "meanClosenessOfDiagonal", FieldValue(pq, names::MeanCloseness) / diagonal },
        { "maxClosenessOfDiagonal", FieldValue(pq, names::MaxCloseness) / diagonal },
        { "file", "pq.vtp" } });
  }

  // The overview: every stage's result, in the grid that shows them largest.
  {
    auto scene = vtkSmartPointer<vtkPQScene>::New();
    scene->SetColumns(vtkPQScene::AUTOMATIC_COLUMNS);
    scene->AddView("surface");
    scene->AddSurface(surface, nullptr, true);
    scene->AddView("principal curvature k1");
    scene->AddSurface(surface, names::PrincipalCurvatures, false, 0);
    scene->AddView("umbilics");
    scene->AddSurface(surface, nullptr, false);
    scene->AddUmbilics(pipeline.Umbilics(), pipeline.UmbilicRegions(),
      vtkPQRepresentation::DefaultUmbilicRadius(surface));
    scene->AddView("curvature lines");
    scene->AddSurface(surface, nullptr, false);
    scene->AddCurvatureLines(lines, vtkPQRepresentation::DefaultLineTubeRadius(surface));
    scene->AddUmbilics(
      pipeline.LineUmbilics(), nullptr, vtkPQRepresentation::DefaultUmbilicRadius(surface));
    scene->AddView("quad mesh (planarity)");
    scene->SetColorRangeQuantile(0.01); // as quads.png: a few skew n-gons would take the range
    scene->AddSurface(quads, names::Planarity, true);
    scene->SetColorRangeQuantile(0.0);
    scene->AddView("PQ mesh (planarity)");
    scene->AddSurface(pq, names::Planarity, true);
    WritePicture(scene, options, output("overview.png"));
    files.push_back("overview.png");
  }

  summary["stages"] = stages;
  files.push_back("summary.json");
  summary["files"] = files;
  summary["seconds"] = total.Seconds();
  try
  {
    // A file name that is not UTF-8 is written with U+FFFD where its bytes are not.
    WriteFileAtomically(output("summary.json"),
      summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  }
  catch (const FileError& failure)
  {
    throw CommandError(kFailure, failure.what());
  }
  ThrowIfInterrupted();
  staging.Commit(files);
  if (!global.Quiet)
  {
    std::cout << "pqmesh run: wrote";
    for (const std::string& file : files)
    {
      std::cout << " " << file;
    }
    std::cout << " to " << folder.string() << "/ in " << std::fixed << std::setprecision(2)
              << total.Seconds() << " s\n";
  }
  return kSuccess;
}

} // namespace

Command AddRunCommand(CLI::App& app, const GlobalOptions& global)
{
  auto options = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run",
    "Run the whole pipeline on INPUT (the embedded default surface without one) and write "
    "every stage's result, pictures and summary.json into a folder");
  RegisterRunOptions(sub, *options);
  return { sub, [sub, options, &global]
    {
      if (!options->Config.empty())
      {
        ApplyRunConfig(sub, ReadRunConfig(options->Config), options->Config);
      }
      // Also the files the config names are inputs; every file run may write is an output.
      std::vector<std::string> outputs;
      for (const std::string& name : RunFiles())
      {
        outputs.push_back((std::filesystem::path(options->OutputFolder) / name).string());
      }
      RefuseToOverwriteInputs(*sub, outputs);
      try
      {
        return RunPipeline(*options, global);
      }
      catch (const CommandError& error)
      {
        throw CommandError(error.Code, StagingFolder::Public(error.what()));
      }
    } };
}

} // namespace cli
} // namespace pqmesh
