// pqmesh render: pictures of pqmesh's outputs, one view or several side by side.
#include "CommandSupport.h"

#include "Commands.h"

#include "Mesh/MeshValidation.h"

#include "vtkPQArrayNames.h"
#include "vtkPQConversion.h"

#include "vtkPQMessageCollector.h"
#include "vtkPQScene.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellTypes.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace pqmesh
{
namespace cli
{
namespace
{

struct RenderOptions
{
  std::vector<std::string> Views;
  std::string Output;
  std::vector<std::string> Titles;
  std::vector<std::string> Annotations;
  std::string Color = "auto";
  std::string Edges = "auto";
  std::string Glyphs = "none";
  double GlyphSpacing = 0.03;
  std::string GlyphScale = "fixed";
  std::string GlyphColor = "family";
  std::string Camera = "isometric";
  std::vector<int> ImageSize;
  int Columns = 0;
  bool Dark = false;
  double TubeRadius = 0.0015;
  double UmbilicRadius = 0.008;
  double RangeQuantile = 0.0;
  std::vector<double> ColorRange;
  std::string Shading = "plain";
  int Stripes = 12;
};

/// What a file holds, by its cells and arrays.
enum class Content
{
  Surface,
  Sphere,  ///< a relative sphere R (polygons with PrincipalRadii)
  Regions, ///< umbilic regions (polygons with RegionId)
  Lines,
  Umbilics,
};

Content Classify(vtkPolyData* data, const std::string& path)
{
  if (data->GetCellData()->GetArray(names::RegionId))
  {
    return Content::Regions; // possibly none: pqmesh writes the file without regions too
  }
  if (data->GetNumberOfPolys() > 0 || data->GetNumberOfStrips() > 0)
  {
    return data->GetPointData()->GetArray(names::PrincipalRadii) ? Content::Sphere
                                                                 : Content::Surface;
  }
  if (data->GetNumberOfLines() > 0)
  {
    return Content::Lines;
  }
  if (data->GetPointData()->GetArray(names::UmbilicType))
  {
    return Content::Umbilics;
  }
  if (data->GetNumberOfPoints() == 0)
  {
    return Content::Umbilics; // an empty umbilics file (a surface without umbilics)
  }
  throw CommandError(kBadInput, path + ": nothing to draw (no polygons, no polylines, no umbilics "
                                       "with UmbilicType)");
}

std::vector<std::string> SplitView(const std::string& view)
{
  std::error_code error;
  if (view.empty())
  {
    throw CommandError(kUsage, "an empty VIEW (a file name, or file names joined by '+')");
  }
  if (std::filesystem::exists(view, error))
  {
    return { view }; // a file whose name has a '+' in it
  }
  std::vector<std::string> files;
  std::string::size_type start = 0;
  while (true)
  {
    const std::string::size_type plus = view.find('+', start);
    files.push_back(view.substr(start, plus == std::string::npos ? plus : plus - start));
    if (plus == std::string::npos)
    {
      break;
    }
    start = plus + 1;
  }
  for (const std::string& file : files)
  {
    if (file.empty())
    {
      throw CommandError(kUsage, "view '" + view + "': an empty file name around '+'");
    }
  }
  return files;
}

struct UserCamera
{
  double Position[3], FocalPoint[3], ViewUp[3];
  double ParallelScale = 0;
};

UserCamera ReadCamera(const std::string& path)
{
  std::error_code error;
  std::ifstream in(path);
  if (!std::filesystem::is_regular_file(path, error) || !in)
  {
    throw CommandError(kBadInput, path + ": cannot read the camera file (--camera takes isometric, "
                                         "top, front or a JSON file)");
  }
  UserCamera camera;
  try
  {
    const nlohmann::json json = nlohmann::json::parse(in);
    const auto vector = [&json, &path](const char* key, double* out)
    {
      const auto& value = json.at(key);
      if (!value.is_array() || value.size() != 3)
      {
        throw CommandError(kBadInput, path + ": \"" + key + "\" must be an array of 3 numbers");
      }
      for (int i = 0; i < 3; ++i)
      {
        out[i] = value.at(static_cast<std::size_t>(i)).get<double>();
      }
    };
    vector("position", camera.Position);
    vector("focalPoint", camera.FocalPoint);
    vector("viewUp", camera.ViewUp);
    if (json.contains("parallelScale"))
    {
      camera.ParallelScale = json.at("parallelScale").get<double>();
    }
  }
  catch (const CommandError&)
  {
    throw;
  }
  catch (const std::exception& error) // JSON syntax, wrong types, an unreadable file
  {
    throw CommandError(kBadInput, path +
                                    ": not a camera (JSON with position, focalPoint, viewUp "
                                    "and optionally parallelScale): " +
                                    error.what());
  }
  const Eigen::Vector3d position(camera.Position), focal(camera.FocalPoint), up(camera.ViewUp);
  const Eigen::Vector3d direction = focal - position;
  if (!position.allFinite() || !focal.allFinite() || !up.allFinite() ||
      !std::isfinite(camera.ParallelScale) || camera.ParallelScale < 0)
  {
    throw CommandError(
      kBadInput, path + ": the camera's numbers must be finite, parallelScale not negative");
  }
  if (direction.norm() == 0 || up.norm() == 0 ||
      direction.normalized().cross(up.normalized()).norm() < 1e-6)
  {
    throw CommandError(kBadInput, path +
                                    ": the camera's position must differ from its focalPoint and "
                                    "viewUp must not be parallel to the viewing direction");
  }
  return camera;
}

bool EndsWithPng(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".png";
}

/// Whether a surface has faces of more than three corners (a quad mesh: draw its edges).
bool HasPolygons(vtkPolyData* surface)
{
  auto types = vtkSmartPointer<vtkCellTypes>::New();
  surface->GetCellTypes(types);
  for (vtkIdType i = 0; i < types->GetNumberOfTypes(); ++i)
  {
    const int type = types->GetCellType(i);
    if (type == VTK_QUAD || type == VTK_POLYGON)
    {
      return true;
    }
  }
  return false;
}

int RunRender(const RenderOptions& options, const GlobalOptions& global)
{
  if (!EndsWithPng(options.Output))
  {
    throw CommandError(kUsage, options.Output + ": the picture must be a .png file");
  }
  if (options.Titles.size() > options.Views.size() ||
      options.Annotations.size() > options.Views.size())
  {
    throw CommandError(kUsage,
      "more --title or --annotation than views (" + std::to_string(options.Views.size()) + ")");
  }
  if (!options.ImageSize.empty() &&
      (options.ImageSize.size() != 2 || options.ImageSize[0] < 16 || options.ImageSize[1] < 16 ||
        options.ImageSize[0] > 8192 || options.ImageSize[1] > 8192))
  {
    throw CommandError(kUsage, "--image-size takes a width and a height from 16 to 8192");
  }
  std::vector<std::vector<std::string>> views;
  std::vector<std::string> inputs;
  for (const std::string& view : options.Views)
  {
    views.push_back(SplitView(view));
    inputs.insert(inputs.end(), views.back().begin(), views.back().end());
  }
  const bool userCamera =
    options.Camera != "isometric" && options.Camera != "top" && options.Camera != "front";
  RefuseToOverwrite(options.Output, inputs);
  if (userCamera)
  {
    RefuseToOverwrite(options.Output, { options.Camera });
  }
  UserCamera camera;
  if (userCamera)
  {
    camera = ReadCamera(options.Camera);
  }
  std::string colorArray = options.Color;
  int component = -1;
  if (const auto colon = colorArray.rfind(':'); colon != std::string::npos)
  {
    try
    {
      std::size_t used = 0;
      component = std::stoi(colorArray.substr(colon + 1), &used);
      if (used != colorArray.size() - colon - 1 || component < 0)
      {
        throw std::invalid_argument("component");
      }
    }
    catch (const std::exception&)
    {
      throw CommandError(
        kUsage, "--color " + options.Color + ": ARRAY or ARRAY:COMPONENT (0, 1, ...)");
    }
    colorArray.resize(colon);
  }
  if (colorArray.empty())
  {
    throw CommandError(kUsage, "--color " + options.Color + ": no array name");
  }

  // Read everything before drawing: a bad file fails the command before any rendering.
  std::map<std::string, vtkSmartPointer<vtkPolyData>> data;
  for (const std::string& file : inputs)
  {
    if (!data.count(file))
    {
      vtkSmartPointer<vtkPolyData> mesh = ReadMesh(file, global).Mesh;
      // Drawn as it is, but not at coordinates no picture can show (NaN; a model 1e-8 across
      // rendered blank): the validator's checks of the coordinates.
      if (mesh->GetPoints())
      {
        const Points points = convert::ToPoints(mesh->GetPoints());
        MeshIssue issue = CheckCoordinates(points);
        if (issue.Count == 0)
        {
          issue = CheckCoordinateScale(points);
        }
        if (issue.Count > 0)
        {
          throw CommandError(
            kBadInput, file + ": " + ToString(issue.Defect) + ": " + issue.Message);
        }
      }
      // VTK draws whatever the cells say: an index past the points would read past the end,
      // a polygon of two points or a line of one makes its cell map fail (and crash).
      const vtkIdType n = mesh->GetNumberOfPoints();
      const std::pair<vtkCellArray*, vtkIdType> kinds[] = { { mesh->GetVerts(), 1 },
        { mesh->GetLines(), 2 }, { mesh->GetPolys(), 3 }, { mesh->GetStrips(), 3 } };
      for (const auto& [cells, smallest] : kinds)
      {
        vtkIdType size = 0;
        const vtkIdType* ids = nullptr;
        for (cells->InitTraversal(); cells->GetNextCell(size, ids);)
        {
          if (size < smallest)
          {
            throw CommandError(kBadInput,
              file + ": degenerate-cell: a cell of " + std::to_string(size) + " point(s)");
          }
          if (std::any_of(ids, ids + size, [n](vtkIdType id) { return id < 0 || id >= n; }))
          {
            throw CommandError(kBadInput,
              file + ": out-of-range-index: a cell names a point the file does not have");
          }
        }
      }
      data[file] = mesh;
    }
  }

  auto scene = vtkSmartPointer<vtkPQScene>::New();
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  scene->AddObserver(vtkCommand::ErrorEvent, messages);
  scene->SetColumns(options.Columns);
  scene->SetColorRangeQuantile(options.RangeQuantile);
  if (!options.ColorRange.empty())
  {
    if (options.ColorRange.size() != 2 || !(options.ColorRange[0] < options.ColorRange[1]))
    {
      throw CommandError(kUsage, "--color-range takes MIN MAX with MIN < MAX");
    }
    scene->SetColorRange(options.ColorRange[0], options.ColorRange[1]);
  }
  if (options.Dark)
  {
    scene->SetBackgroundToDark();
  }
  const int count = static_cast<int>(views.size());
  const int columns = options.Columns > 0 ? std::min(options.Columns, count) : count;
  const int rows = (count + columns - 1) / columns;
  if (options.ImageSize.empty())
  {
    scene->SetImageSize(std::min(8192, 800 * columns), std::min(8192, 650 * rows));
  }
  else
  {
    scene->SetImageSize(options.ImageSize[0], options.ImageSize[1]);
  }
  std::ostringstream report;
  int glyphSurfaces = 0; // surfaces with the arrays --glyphs asks for
  for (std::size_t v = 0; v < views.size(); ++v)
  {
    std::string title;
    for (const std::string& file : views[v])
    {
      title += (title.empty() ? "" : " + ") + std::filesystem::path(file).filename().string();
    }
    const int view =
      scene->AddView(v < options.Titles.size() ? options.Titles[v].c_str() : title.c_str());
    if (v < options.Annotations.size())
    {
      scene->SetViewAnnotation(view, options.Annotations[v].c_str());
    }
    if (userCamera)
    {
      scene->SetViewUserCamera(
        view, camera.Position, camera.FocalPoint, camera.ViewUp, camera.ParallelScale);
    }
    else
    {
      scene->SetViewCamera(view, options.Camera == "top"     ? vtkPQScene::CAMERA_TOP
                                 : options.Camera == "front" ? vtkPQScene::CAMERA_FRONT
                                                             : vtkPQScene::CAMERA_ISOMETRIC);
    }
    // Sizes relative to the view's extent (its surfaces', else everything's).
    double size = 0;
    for (const std::string& file : views[v])
    {
      if (Classify(data[file], file) == Content::Surface)
      {
        size = std::max(size, data[file]->GetLength());
      }
    }
    if (size == 0)
    {
      for (const std::string& file : views[v])
      {
        size = std::max(size, data[file]->GetLength());
      }
    }
    size = size > 0 ? size : 1.0; // a single point: markers of a fixed size
    vtkPolyData* regions = nullptr;
    std::vector<vtkPolyData*> umbilics;
    vtkPolyData* sphere = nullptr;
    std::string sphereFile, gaussFile;
    vtkPolyData* gaussImage = nullptr; // the surface whose Gauss image goes on the sphere
    for (const std::string& file : views[v])
    {
      if (Classify(data[file], file) == Content::Sphere)
      {
        if (sphere)
        {
          throw CommandError(
            kUsage, "view '" + options.Views[v] + "': one relative sphere per view");
        }
        sphere = data[file];
        sphereFile = file;
      }
    }
    report << "view " << v + 1 << ":";
    for (const std::string& file : views[v])
    {
      vtkPolyData* item = data[file];
      switch (Classify(item, file))
      {
        case Content::Sphere:
          break;
        case Content::Surface:
        {
          if (sphere && item->GetPointData()->GetArray(names::RelativeGaussImage))
          {
            if (gaussImage)
            {
              throw CommandError(kUsage,
                "view '" + options.Views[v] + "': one surface's Gauss image per relative sphere");
            }
            gaussImage = item;
            gaussFile = file;
            report << " Gauss image of " << item->GetNumberOfPoints() << " points";
            break;
          }
          std::string array = colorArray;
          if (array == "auto")
          {
            array = item->GetCellData()->GetArray(names::Planarity) ? names::Planarity : "none";
          }
          vtkDataArray* found = nullptr;
          if (array != "none")
          {
            found = item->GetPointData()->GetArray(array.c_str());
            found = found ? found : item->GetCellData()->GetArray(array.c_str());
          }
          const bool hasArray = found != nullptr;
          if (found && component >= found->GetNumberOfComponents())
          {
            throw CommandError(kUsage, "--color " + options.Color + ": " + file + "'s " + array +
                                         " has " + std::to_string(found->GetNumberOfComponents()) +
                                         " component(s)");
          }
          if (array != "none" && !hasArray && options.Color != "auto")
          {
            throw CommandError(kBadInput,
              file + ": has no point or cell array " + array + " to colour by (--color)");
          }
          const bool edges =
            options.Edges == "on" || (options.Edges == "auto" && HasPolygons(item));
          if (options.Shading == "reflection")
          {
            scene->AddReflectionLines(item, options.Stripes, edges);
          }
          else
          {
            scene->AddSurface(item, hasArray ? array.c_str() : nullptr, edges, component);
          }
          report << " surface " << item->GetNumberOfCells() << " faces";
          const std::string field = options.Glyphs == "relative" ? "Relative" : "Principal";
          if (options.Glyphs != "none" &&
              item->GetPointData()->GetArray((field + "Direction1").c_str()))
          {
            ++glyphSurfaces;
            const int crosses = scene->AddDirectionGlyphs(item, field.c_str(),
              options.GlyphSpacing * item->GetLength(),
              options.GlyphColor == "sign" ? vtkPQScene::GLYPHS_BY_SIGN
                                           : vtkPQScene::GLYPHS_BY_FAMILY,
              options.GlyphScale == "curvature");
            if (crosses < 0)
            {
              throw CommandError(kBadInput, file + ": " + messages->GetErrorText());
            }
            report << ", " << crosses << " " << options.Glyphs << " direction crosses";
          }
          break;
        }
        case Content::Regions:
          if (regions)
          {
            throw CommandError(
              kUsage, "view '" + options.Views[v] + "': one umbilic regions file per view");
          }
          regions = item;
          break;
        case Content::Lines:
          scene->AddCurvatureLines(item, options.TubeRadius * size);
          report << " " << item->GetNumberOfLines() << " lines";
          break;
        case Content::Umbilics:
          umbilics.push_back(item);
          report << " " << item->GetNumberOfPoints() << " umbilics";
          break;
      }
    }
    if (umbilics.empty() && regions && regions->GetNumberOfCells() > 0)
    {
      throw CommandError(kUsage, "view '" + options.Views[v] +
                                   "': umbilic regions are drawn with their umbilics file "
                                   "(add umbilics.vtp to the view)");
    }
    if (sphere)
    {
      if (!scene->AddRelativeSphere(sphere, gaussImage))
      {
        throw CommandError(kBadInput,
          sphereFile + (gaussImage ? " with " + gaussFile : "") + ": " + messages->GetErrorText());
      }
      report << " relative sphere";
    }
    for (std::size_t u = 0; u < umbilics.size(); ++u)
    {
      scene->AddUmbilics(umbilics[u], u == 0 ? regions : nullptr, options.UmbilicRadius * size);
    }
    report << "; ";
  }
  if (options.Glyphs != "none" && glyphSurfaces == 0)
  {
    throw CommandError(kBadInput,
      "--glyphs " + options.Glyphs + ": no surface has the point array " +
        (options.Glyphs == "relative" ? "RelativeDirection1 (pqmesh relative's output)"
                                      : "PrincipalDirection1 (pqmesh curvature's output)"));
  }
  if (!scene->WritePNG(options.Output.c_str()))
  {
    throw CommandError(kFailure, messages->GetErrorText());
  }
  if (!global.Quiet)
  {
    std::cout << "pqmesh render: " << report.str() << "wrote " << options.Output << "\n";
  }
  return kSuccess;
}

} // namespace

Command AddRenderCommand(CLI::App& app, const GlobalOptions& global)
{
  auto options = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand("render",
    "Draw surfaces, curvature lines, umbilics, quad and PQ meshes to a PNG, one view per VIEW "
    "side by side (needs an X display: xvfb-run)");
  sub
    ->add_option("VIEW", options->Views,
      "FILE or FILE+FILE+...: what one view draws together (a VIEW that names an existing file is "
      "that file, '+' and all); each file by what it holds: "
      "polygons a surface (umbilic regions with their umbilics), polygons with PrincipalRadii "
      "a relative sphere R (pqmesh sphere), coloured by its radius ratio, with the Gauss image "
      "of a surface of the view that has RelativeGaussImage instead of that surface, polylines "
      "curvature lines (tubes by Family), points with UmbilicType umbilics")
    ->required();
  sub->add_option("-o,--output", options->Output, "Output picture (.png)")->required();
  sub->add_option("--title", options->Titles,
    "A view's title, once per view in order (default: its files' names)");
  sub->add_option("--annotation", options->Annotations,
    "Text in a view's top left corner, once per view in order");
  sub
    ->add_option("--color", options->Color,
      "Colour surfaces by this point or cell array (ARRAY or ARRAY:COMPONENT; none: plain; "
      "auto: Planarity where a mesh has it)")
    ->capture_default_str();
  sub->add_option("--edges", options->Edges, "Draw mesh edges (auto: on for quad meshes)")
    ->check(CLI::IsMember({ "auto", "on", "off" }))
    ->capture_default_str();
  sub
    ->add_option("--glyphs", options->Glyphs,
      "Crosses of the principal or relative directions on the surfaces that have them")
    ->check(CLI::IsMember({ "none", "principal", "relative" }))
    ->capture_default_str();
  sub
    ->add_option("--glyph-spacing", options->GlyphSpacing,
      "Distance between the crosses, as a fraction of the surface's bounding-box diagonal")
    ->check(CLI::Range(0.002, 0.5))
    ->capture_default_str();
  sub
    ->add_option(
      "--glyph-scale", options->GlyphScale, "Arm length: fixed, or in proportion to |curvature|")
    ->check(CLI::IsMember({ "fixed", "curvature" }))
    ->capture_default_str();
  sub
    ->add_option("--glyph-color", options->GlyphColor,
      "Arm colour: by family (1 orange, 2 blue) or by the sign of its curvature (red +, blue -)")
    ->check(CLI::IsMember({ "family", "sign" }))
    ->capture_default_str();
  sub
    ->add_option("--camera", options->Camera,
      "isometric | top | front (parallel projections fitted to the view) | FILE.json (position, "
      "focalPoint, viewUp, optional parallelScale; ./top for a file named top)")
    ->capture_default_str();
  sub
    ->add_option("--image-size", options->ImageSize,
      "Width and height in pixels (default: 800 x 650 per view)")
    ->expected(2);
  sub->add_option("--columns", options->Columns, "Views per row (0: all in one row)")
    ->check(CLI::Range(0, 64))
    ->capture_default_str();
  sub->add_flag("--dark", options->Dark, "Dark background");
  sub
    ->add_option("--tube-radius", options->TubeRadius,
      "Radius of the line tubes, as a fraction of the view's surface diagonal")
    ->check(CLI::Range(1e-5, 0.1))
    ->capture_default_str();
  sub
    ->add_option("--umbilic-radius", options->UmbilicRadius,
      "Radius of the umbilic markers, as a fraction of the view's surface diagonal")
    ->check(CLI::Range(1e-5, 0.2))
    ->capture_default_str();
  sub
    ->add_option("--range-quantile", options->RangeQuantile,
      "Colour range between the quantiles q and 1 - q of the values (0: the full range)")
    ->check(CLI::Range(0.0, 0.25))
    ->capture_default_str();
  sub
    ->add_option("--shading", options->Shading,
      "plain (lit, coloured by --color) or reflection (reflection lines of horizontal light "
      "bars: a planar face shows one shade, a kinked one a step)")
    ->check(CLI::IsMember({ "plain", "reflection" }))
    ->capture_default_str();
  sub
    ->add_option(
      "--stripes", options->Stripes, "Light bars per half turn with --shading reflection")
    ->check(CLI::Range(1, 200))
    ->capture_default_str();
  sub
    ->add_option("--color-range", options->ColorRange,
      "MIN MAX: one colour scale for every view (e.g. planarity before and after)")
    ->expected(2);
  return { sub, [options, &global] { return RunRender(*options, global); } };
}

} // namespace cli
} // namespace pqmesh
