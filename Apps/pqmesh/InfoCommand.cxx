// pqmesh info MESH: counts, topology, geometry and the validation report of a mesh file.
#include "Commands.h"

#include "vtkPQArrayNames.h"

#include "Mesh/PolygonQuality.h"
#include "Support/Error.h"
#include "vtkPQConversion.h"
#include "vtkPQMeshValidator.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace pqmesh
{
namespace cli
{

namespace
{

struct InfoOptions
{
  std::string Path;
  bool Json = false;
  bool RepairOrientation = false;
};

std::vector<int> IntArray(vtkFieldData* fd, const char* name)
{
  std::vector<int> values;
  if (vtkDataArray* array = fd->GetArray(name))
  {
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      values.push_back(static_cast<int>(array->GetTuple1(i)));
    }
  }
  return values;
}

double DoubleValue(vtkFieldData* fd, const char* name)
{
  vtkDataArray* array = fd->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : 0.0;
}

std::string FaceSizeName(int size)
{
  switch (size)
  {
    case 3:
      return "triangles";
    case 4:
      return "quads";
    default:
      return std::to_string(size) + "-gons";
  }
}

int RunInfo(const InfoOptions& options, const GlobalOptions& global)
{
  GlobalOptions quiet = global;
  quiet.Quiet = true; // the report lists the warnings
  const ReadResult read = ReadMesh(options.Path, quiet);
  vtkPolyData* mesh = read.Mesh;

  nlohmann::ordered_json info;
  info["file"] = options.Path;
  info["format"] = read.Format;
  info["points"] = mesh->GetNumberOfPoints();
  if (read.MergedPoints > 0)
  {
    info["mergedCoincidentPoints"] = read.MergedPoints;
  }
  std::map<int, long long> sizes;
  {
    vtkCellArray* polys = mesh->GetPolys();
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      ++sizes[static_cast<int>(polys->GetCellSize(c))];
    }
  }
  info["faces"] = mesh->GetNumberOfPolys();
  nlohmann::ordered_json faceSizes = nlohmann::ordered_json::object();
  for (const auto& [size, count] : sizes)
  {
    faceSizes[std::to_string(size)] = count;
  }
  info["faceSizes"] = faceSizes;
  info["strips"] = mesh->GetNumberOfStrips();
  info["lines"] = mesh->GetNumberOfLines();
  info["vertexCells"] = mesh->GetNumberOfVerts();

  // A polygon mesh (a stage-5 or stage-6 result): its quality as polygons, before the
  // validation as the triangle mesh pqmesh's stages 1-4 would see.
  const bool polygons = !sizes.empty() && sizes.rbegin()->first > 3;
  PolygonMeshQuality quality;
  bool measured = false;
  if (polygons)
  {
    PolygonMesh polygonMesh;
    polygonMesh.Coordinates = convert::ToPoints(mesh->GetPoints());
    polygonMesh.Polygons = convert::ToRows(mesh->GetPolys());
    try
    {
      quality = MeasurePolygonMesh(polygonMesh);
      measured = true;
    }
    catch (const InputError&)
    {
      // Out-of-range corners: the validation below names them.
    }
  }
  if (measured)
  {
    nlohmann::ordered_json valence = nlohmann::ordered_json::object();
    for (std::size_t k = 0; k < quality.ValenceCounts.size(); ++k)
    {
      if (quality.ValenceCounts[k] > 0)
      {
        valence[std::to_string(k)] = quality.ValenceCounts[k];
      }
    }
    // A ratio that is infinite (an edge or a face of size 0) is null in JSON.
    auto finite = [](double value)
    { return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(); };
    info["polygonMesh"] = { { "quadFraction", quality.QuadFraction },
      { "interiorValences", valence }, { "irregularVertices", quality.NumIrregularVertices },
      { "minCornerAngle", quality.MinCornerAngle * 180 / M_PI },
      { "cornerAngleP1", quality.CornerAngleP1 * 180 / M_PI },
      { "maxEdgeRatio", finite(quality.MaxEdgeRatio) },
      { "areaSpread", finite(quality.AreaSpread) }, { "maxPlanarity", quality.MaxPlanarity },
      { "meanPlanarity", quality.MeanPlanarity },
      { "maxAbsAngleDefect", quality.MaxAbsAngleDefect }, { "area", quality.Area },
      { "eulerCharacteristic", quality.EulerCharacteristic },
      { "boundaryLoops", quality.NumBoundaryLoops }, { "manifold", quality.IsManifold() },
      { "oriented", quality.IsOriented() } };
  }

  auto validator = vtkSmartPointer<vtkPQMeshValidator>::New();
  validator->SetInputData(mesh);
  validator->SetRepairOrientation(options.RepairOrientation);
  std::string failure;
  try
  {
    UpdateOrThrow(validator, options.Path, quiet);
  }
  catch (const CommandError& error)
  {
    failure = error.what();
  }
  info["valid"] = failure.empty();
  nlohmann::ordered_json issues = nlohmann::ordered_json::array();
  for (int i = 0; i < validator->GetNumberOfIssues(); ++i)
  {
    issues.push_back({ { "name", validator->GetIssueName(i) },
      { "severity", validator->GetIssueIsError(i) ? "error" : "warning" },
      { "count", validator->GetIssueCount(i) }, { "message", validator->GetIssueMessage(i) } });
  }
  info["issues"] = issues;
  nlohmann::ordered_json repairs = nlohmann::ordered_json::array();
  for (int i = 0; i < validator->GetNumberOfRepairs(); ++i)
  {
    repairs.push_back(validator->GetRepair(i));
  }
  info["repairs"] = repairs;

  if (failure.empty())
  {
    vtkPolyData* surface = validator->GetOutput();
    vtkFieldData* fd = surface->GetFieldData();
    info["triangles"] = surface->GetNumberOfPolys();
    info["edges"] = IntArray(fd, names::NumberOfEdges).at(0);
    info["boundaryEdges"] = IntArray(fd, names::NumberOfBoundaryEdges).at(0);
    info["boundaryLoops"] = IntArray(fd, names::NumberOfBoundaryLoops).at(0);
    const std::vector<int> genus = IntArray(fd, names::ComponentGenus);
    const std::vector<int> loops = IntArray(fd, names::ComponentBoundaryLoops);
    const std::vector<int> chi = IntArray(fd, names::ComponentEulerCharacteristic);
    info["components"] = genus.size();
    info["eulerCharacteristic"] = IntArray(fd, names::EulerCharacteristic).at(0);
    int totalGenus = 0;
    bool closed = true;
    nlohmann::ordered_json components = nlohmann::ordered_json::array();
    for (std::size_t c = 0; c < genus.size(); ++c)
    {
      totalGenus += genus[c];
      closed = closed && loops[c] == 0;
      components.push_back({ { "eulerCharacteristic", chi[c] }, { "boundaryLoops", loops[c] },
        { "genus", genus[c] }, { "closed", loops[c] == 0 } });
    }
    info["genus"] = totalGenus;
    info["closed"] = closed;
    info["componentDetails"] = components;
    double bounds[6];
    surface->GetBounds(bounds);
    info["boundingBox"] = { { "min", { bounds[0], bounds[2], bounds[4] } },
      { "max", { bounds[1], bounds[3], bounds[5] } } };
    info["meanEdgeLength"] = DoubleValue(fd, names::MeanEdgeLength);
  }

  if (options.Json)
  {
    std::cout << info.dump(2) << "\n";
  }
  else
  {
    std::ostringstream out;
    out << std::setprecision(6);
    auto row = [&out](const std::string& label) -> std::ostream&
    { return out << "  " << std::left << std::setw(22) << label; };
    out << options.Path << "\n";
    row("format") << read.Format << "\n";
    row("points") << info["points"].get<long long>();
    if (read.MergedPoints > 0)
    {
      out << " (after merging " << read.MergedPoints << " coincident points)";
    }
    out << "\n";
    row("faces") << info["faces"].get<long long>();
    std::string separator = " (";
    for (const auto& [size, count] : sizes)
    {
      out << separator << count << " " << FaceSizeName(size);
      separator = ", ";
    }
    out << (sizes.empty() ? "" : ")") << "\n";
    for (const char* key : { "strips", "lines", "vertexCells" })
    {
      if (info[key].get<long long>() > 0)
      {
        row(key) << info[key].get<long long>() << " (not used)\n";
      }
    }
    if (measured)
    {
      row("quad fraction") << 100 * quality.QuadFraction << "%\n";
      row("interior valences");
      for (std::size_t k = 0; k < quality.ValenceCounts.size(); ++k)
      {
        if (quality.ValenceCounts[k] > 0)
        {
          out << " " << k << ": " << quality.ValenceCounts[k];
        }
      }
      out << "\n";
      row("irregular vertices") << quality.NumIrregularVertices
                                << " (interior, valence other than 4)\n";
      row("corner angles") << "min " << quality.MinCornerAngle * 180 / M_PI
                           << " deg, 1st percentile " << quality.CornerAngleP1 * 180 / M_PI
                           << " deg\n";
      row("edge ratio") << "max " << quality.MaxEdgeRatio
                        << " (longest over shortest edge of a face)\n";
      row("face area spread") << quality.AreaSpread << " (95th over 5th percentile)\n";
      row("planarity") << "max " << quality.MaxPlanarity << ", mean " << quality.MeanPlanarity
                       << " (diagonal distance / mean diagonal)\n";
      row("angle defect") << "max |" << quality.MaxAbsAngleDefect << "| rad\n";
      row("polygon topology") << "Euler characteristic " << quality.EulerCharacteristic << ", "
                              << quality.NumBoundaryLoops << " boundary loops, "
                              << (quality.IsManifold() ? "manifold" : "NOT manifold") << ", "
                              << (quality.IsOriented() ? "oriented" : "NOT oriented") << "\n";
    }
    if (failure.empty())
    {
      row("edges") << info["edges"].get<int>() << " (" << info["boundaryEdges"].get<int>()
                   << " on the boundary)\n";
      row("boundary loops") << info["boundaryLoops"].get<int>() << "\n";
      row("components") << info["components"].get<std::size_t>() << "\n";
      row("Euler characteristic") << info["eulerCharacteristic"].get<int>() << "\n";
      row("genus") << info["genus"].get<int>();
      if (info["components"].get<std::size_t>() > 1)
      {
        out << " (per component:";
        for (const auto& c : info["componentDetails"])
        {
          out << " " << c["genus"].get<int>();
        }
        out << ")";
      }
      out << "\n";
      row("closed") << (info["closed"].get<bool>() ? "yes" : "no") << "\n";
      const auto& box = info["boundingBox"];
      row("bounding box");
      for (int k = 0; k < 3; ++k)
      {
        out << (k ? " x " : "") << "[" << box["min"][k].get<double>() << ", "
            << box["max"][k].get<double>() << "]";
      }
      out << "\n";
      row("mean edge length") << info["meanEdgeLength"].get<double>() << "\n";
    }
    row("validation") << (failure.empty() ? "ok" : "FAILED") << "\n";
    for (int i = 0; i < validator->GetNumberOfIssues(); ++i)
    {
      out << "    " << (validator->GetIssueIsError(i) ? "error   " : "warning ")
          << validator->GetIssueName(i) << ": " << validator->GetIssueMessage(i) << "\n";
    }
    for (int i = 0; i < validator->GetNumberOfRepairs(); ++i)
    {
      out << "    repair  " << validator->GetRepair(i) << "\n";
    }
    std::cout << out.str();
  }
  if (!failure.empty())
  {
    throw CommandError(kBadInput, failure);
  }
  return kSuccess;
}

} // namespace

Command AddInfoCommand(CLI::App& app, const GlobalOptions& global)
{
  auto options = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand("info",
    "Print a mesh's counts, topology (edges, boundary loops, components, Euler characteristic, "
    "genus), size and validation report; exit code 3 if pqmesh cannot use it");
  sub->add_option("MESH", options->Path, "Mesh file (.vtp .vtk .obj .ply .stl .off)")->required();
  sub->add_flag("--json", options->Json, "Print the report as JSON");
  sub->add_flag("--repair-orientation", options->RepairOrientation,
    "Re-orient faces that disagree with their neighbours instead of reporting them");
  return { sub, [options, &global] { return RunInfo(*options, global); } };
}

} // namespace cli
} // namespace pqmesh
