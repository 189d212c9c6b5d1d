#include "vtkPQRepresentation.h"

#include "vtkPQArrayNames.h"

#include "Mesh/EvenSamples.h"
#include "Support/Error.h"

#include <Eigen/Geometry>

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTriangleFilter.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace names = pqmesh::names;

vtkStandardNewMacro(vtkPQRepresentation);

struct vtkPQRepresentation::Internals
{
  vtkSmartPointer<vtkPropCollection> Props = vtkSmartPointer<vtkPropCollection>::New();
  vtkSmartPointer<vtkPropCollection> Overlays = vtkSmartPointer<vtkPropCollection>::New();
  std::vector<vtkSmartPointer<vtkPolyData>> Surfaces;
  /// Lines and umbilics: the camera fits them when there is no surface.
  std::vector<vtkSmartPointer<vtkPolyData>> Others;
  bool ScalarBar = false;
  /// Triangulated surfaces with reflection lines, shaded once the camera is known.
  struct Reflection
  {
    vtkSmartPointer<vtkPolyData> Triangles;
    vtkSmartPointer<vtkUnsignedCharArray> Colors;
    int Stripes;
  };
  std::vector<Reflection> Reflections;
};

namespace
{

// A diverging map (Moreland's cool to warm) symmetric about 0 for signed values, a
// perceptually ordered one (viridis stops) otherwise.
vtkSmartPointer<vtkColorTransferFunction> MakeColorMap(double& lo, double& hi)
{
  if (lo < 0 && hi > 0)
  {
    const double m = std::max(-lo, hi);
    lo = -m;
    hi = m;
    auto map = vtkSmartPointer<vtkColorTransferFunction>::New();
    map->SetColorSpaceToDiverging();
    map->AddRGBPoint(-m, 0.230, 0.299, 0.754);
    map->AddRGBPoint(0.0, 0.865, 0.865, 0.865);
    map->AddRGBPoint(m, 0.706, 0.016, 0.150);
    return map;
  }
  static const double stops[][3] = { { 0.267, 0.005, 0.329 }, { 0.230, 0.322, 0.546 },
    { 0.128, 0.567, 0.551 }, { 0.369, 0.789, 0.383 }, { 0.993, 0.906, 0.144 } };
  auto map = vtkSmartPointer<vtkColorTransferFunction>::New();
  if (!(hi > lo))
  {
    hi = lo + 1.0;
  }
  for (int i = 0; i < 5; ++i)
  {
    map->AddRGBPoint(lo + (hi - lo) * i / 4.0, stops[i][0], stops[i][1], stops[i][2]);
  }
  return map;
}

// Family 1 orange, family 2 blue: the lines' tubes and the direction glyphs' arms alike.
constexpr unsigned char kFamilyColors[2][3] = { { 230, 120, 20 }, { 30, 100, 200 } };

} // namespace

vtkPQRepresentation::vtkPQRepresentation()
  : Internal(new Internals)
{
}

vtkPQRepresentation::~vtkPQRepresentation() = default;

vtkPropCollection* vtkPQRepresentation::GetProps()
{
  return this->Internal->Props;
}

vtkPropCollection* vtkPQRepresentation::GetOverlays()
{
  return this->Internal->Overlays;
}

void vtkPQRepresentation::AddToRenderer(vtkRenderer* renderer, bool overlays)
{
  for (vtkPropCollection* props :
    { this->Internal->Props.Get(), overlays ? this->Internal->Overlays.Get() : nullptr })
  {
    if (!props)
    {
      continue;
    }
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp())
    {
      if (!renderer->HasViewProp(prop))
      {
        renderer->AddViewProp(prop);
      }
    }
  }
}

void vtkPQRepresentation::RemoveFromRenderer(vtkRenderer* renderer)
{
  for (vtkPropCollection* props : { this->Internal->Props.Get(), this->Internal->Overlays.Get() })
  {
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp())
    {
      renderer->RemoveViewProp(prop);
    }
  }
}

void vtkPQRepresentation::SetVisibility(bool visible)
{
  for (vtkPropCollection* props : { this->Internal->Props.Get(), this->Internal->Overlays.Get() })
  {
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp())
    {
      prop->SetVisibility(visible);
    }
  }
}

const std::vector<vtkSmartPointer<vtkPolyData>>& vtkPQRepresentation::GetFitGeometry() const
{
  return this->Internal->Surfaces.empty() ? this->Internal->Others : this->Internal->Surfaces;
}

bool vtkPQRepresentation::HasScalarBar() const
{
  return this->Internal->ScalarBar;
}

double vtkPQRepresentation::DefaultUmbilicRadius(vtkPolyData* surface)
{
  vtkDataArray* edge = surface ? surface->GetFieldData()->GetArray(names::MeanEdgeLength) : nullptr;
  const double h = edge && edge->GetNumberOfTuples() > 0 ? edge->GetComponent(0, 0) : 0.0;
  return std::max(0.8 * h, 0.006 * (surface ? surface->GetLength() : 1.0));
}

double vtkPQRepresentation::DefaultLineTubeRadius(vtkPolyData* surface)
{
  vtkDataArray* edge = surface ? surface->GetFieldData()->GetArray(names::MeanEdgeLength) : nullptr;
  const double h = edge && edge->GetNumberOfTuples() > 0 ? edge->GetComponent(0, 0) : 0.0;
  return std::max(0.15 * h, 0.0012 * (surface ? surface->GetLength() : 1.0));
}

double vtkPQRepresentation::DefaultGlyphSpacing(vtkPolyData* surface)
{
  return 0.03 * (surface ? surface->GetLength() : 1.0);
}

void vtkPQRepresentation::AddSurface(
  vtkPolyData* surface, const char* colorArray, bool showEdges, int component)
{
  if (!surface)
  {
    vtkErrorMacro(<< "AddSurface: no surface");
    return;
  }
  this->Internal->Surfaces.emplace_back(surface);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(surface);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkDataArray* scalars = colorArray ? surface->GetPointData()->GetArray(colorArray) : nullptr;
  const bool onCells =
    !scalars && colorArray && (scalars = surface->GetCellData()->GetArray(colorArray)) != nullptr;
  if (scalars)
  {
    if (component >= scalars->GetNumberOfComponents())
    {
      component = -1;
    }
    const int used = scalars->GetNumberOfComponents() == 1 ? 0 : component;
    double range[2];
    scalars->GetRange(range, used);
    if (this->ColorRange[0] < this->ColorRange[1])
    {
      range[0] = this->ColorRange[0];
      range[1] = this->ColorRange[1];
    }
    else if (this->ColorRangeQuantile > 0 && scalars->GetNumberOfTuples() > 0 &&
             std::isfinite(range[0]) && std::isfinite(range[1]))
    {
      std::vector<double> values;
      for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
      {
        const double value =
          used >= 0 ? scalars->GetComponent(i, used) : vtkMath::Norm(scalars->GetTuple3(i));
        if (std::isfinite(value)) // NaN has no place in an order
        {
          values.push_back(value);
        }
      }
      const auto at = [&values](double q)
      {
        const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
        std::nth_element(
          values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
        return values[k];
      };
      range[0] = at(this->ColorRangeQuantile);
      range[1] = at(1 - this->ColorRangeQuantile);
    }
    if (onCells)
    {
      mapper->SetScalarModeToUseCellFieldData();
    }
    else
    {
      mapper->SetScalarModeToUsePointFieldData();
    }
    mapper->SelectColorArray(colorArray);
    mapper->SetColorModeToMapScalars();
    auto map = MakeColorMap(range[0], range[1]);
    if (used >= 0)
    {
      map->SetVectorModeToComponent();
      map->SetVectorComponent(used);
    }
    else
    {
      map->SetVectorModeToMagnitude();
    }
    mapper->SetLookupTable(map);
    mapper->SetScalarRange(range);
    mapper->ScalarVisibilityOn();
    auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
    bar->SetLookupTable(mapper->GetLookupTable());
    // One component of a vector: the view's title says which; the array's name alone would mislead.
    bar->SetTitle(scalars->GetNumberOfComponents() == 1 ? colorArray : "");
    bar->SetNumberOfLabels(5);
    bar->UnconstrainedFontSizeOn();
    bar->GetTitleTextProperty()->SetFontSize(16);
    bar->GetLabelTextProperty()->SetFontSize(14);
    bar->GetTitleTextProperty()->ItalicOff();
    bar->GetLabelTextProperty()->ItalicOff();
    bar->GetTitleTextProperty()->BoldOff();
    bar->SetWidth(0.08);
    bar->SetHeight(0.55);
    bar->SetPosition(0.83, 0.22);
    this->Internal->ScalarBar = true;
    bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
    this->Internal->Overlays->AddItem(bar);
  }
  else
  {
    mapper->ScalarVisibilityOff();
    actor->GetProperty()->SetColor(0.92, 0.88, 0.80);
  }
  actor->GetProperty()->SetEdgeVisibility(showEdges);
  actor->GetProperty()->SetEdgeColor(0.45, 0.43, 0.40);
  actor->GetProperty()->SetLineWidth(1.0);
  // VTK's headlight with some ambient light: every view direction is lit the same way.
  actor->GetProperty()->SetAmbient(0.15);
  actor->GetProperty()->SetDiffuse(0.85);
  actor->GetProperty()->SetSpecular(0.1);
  this->Internal->Props->AddItem(actor);
  this->Modified();
}

void vtkPQRepresentation::AddReflectionLines(vtkPolyData* surface, int stripes, bool showEdges)
{
  if (!surface)
  {
    vtkErrorMacro(<< "AddReflectionLines: no surface");
    return;
  }
  this->Internal->Surfaces.emplace_back(surface);
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputData(surface);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  Internals::Reflection reflection;
  reflection.Triangles = vtkSmartPointer<vtkPolyData>::New();
  reflection.Triangles->ShallowCopy(triangles->GetOutput());
  reflection.Triangles->GetPointData()->Initialize();
  reflection.Triangles->GetCellData()->Initialize();
  reflection.Colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  reflection.Colors->SetName("ReflectionLines");
  reflection.Colors->SetNumberOfComponents(3);
  reflection.Colors->SetNumberOfTuples(reflection.Triangles->GetNumberOfCells());
  reflection.Colors->Fill(128);
  reflection.Triangles->GetCellData()->SetScalars(reflection.Colors);
  reflection.Stripes = std::max(1, stripes);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(reflection.Triangles);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLighting(false); // the shade is the reflection alone
  this->Internal->Props->AddItem(actor);
  if (showEdges)
  {
    // The polygons' own edges (not the triangles'), drawn over the shading.
    auto edges = vtkSmartPointer<vtkPolyDataMapper>::New();
    edges->SetInputData(surface);
    edges->ScalarVisibilityOff();
    edges->SetResolveCoincidentTopologyToPolygonOffset();
    auto wire = vtkSmartPointer<vtkActor>::New();
    wire->SetMapper(edges);
    wire->GetProperty()->SetRepresentationToWireframe();
    wire->GetProperty()->SetColor(0.85, 0.45, 0.1);
    wire->GetProperty()->SetLighting(false);
    this->Internal->Props->AddItem(wire);
  }
  this->Internal->Reflections.push_back(reflection);
  this->Modified();
}

void vtkPQRepresentation::AddUmbilics(vtkPolyData* umbilics, vtkPolyData* regions, double radius)
{
  if (!umbilics)
  {
    vtkErrorMacro(<< "AddUmbilics: no umbilics");
    return;
  }
  this->Internal->Others.emplace_back(umbilics);
  if (regions && regions->GetNumberOfPolys() > 0)
  {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(regions);
    mapper->ScalarVisibilityOff();
    // Drawn over the surface it is part of.
    mapper->SetResolveCoincidentTopologyToPolygonOffset();
    mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-2, -2);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.62, 0.45, 0.80);
    actor->GetProperty()->SetAmbient(0.2);
    this->Internal->Props->AddItem(actor);
  }
  vtkDataArray* type = umbilics->GetPointData()->GetArray(names::UmbilicType);
  vtkDataArray* manual = umbilics->GetPointData()->GetArray(names::Manual);
  vtkDataArray* count = umbilics->GetPointData()->GetArray(names::Separatrices);
  vtkDataArray* directions = umbilics->GetPointData()->GetArray(names::SeparatrixDirections);
  auto markers = vtkSmartPointer<vtkAppendPolyData>::New();
  auto ticks = vtkSmartPointer<vtkPolyData>::New();
  auto tickPoints = vtkSmartPointer<vtkPoints>::New();
  auto tickLines = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType i = 0; i < umbilics->GetNumberOfPoints(); ++i)
  {
    double p[3];
    umbilics->GetPoint(i, p);
    const int kind = type ? static_cast<int>(type->GetComponent(i, 0)) : 0;
    const bool byHand = manual && manual->GetComponent(i, 0) != 0;
    const unsigned char color[3][3] = { { 140, 140, 140 }, { 215, 50, 40 }, { 40, 90, 215 } };
    const unsigned char green[3] = { 40, 170, 70 };
    const unsigned char* rgb = byHand ? green : color[std::clamp(kind, 0, 2)];
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetCenter(p);
    sphere->SetRadius(radius);
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(12);
    sphere->Update();
    auto marker = vtkSmartPointer<vtkPolyData>::New();
    marker->ShallowCopy(sphere->GetOutput());
    auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colors->SetName("Colors");
    colors->SetNumberOfComponents(3);
    for (vtkIdType k = 0; k < marker->GetNumberOfPoints(); ++k)
    {
      colors->InsertNextTypedTuple(rgb);
    }
    marker->GetPointData()->SetScalars(colors);
    markers->AddInputData(marker);
    const int n = count && directions && directions->GetNumberOfComponents() == 9
                    ? std::clamp(static_cast<int>(count->GetComponent(i, 0)), 0, 3)
                    : 0;
    for (int s = 0; s < n; ++s)
    {
      double q[3];
      for (int c = 0; c < 3; ++c)
      {
        q[c] = p[c] + 4 * radius * directions->GetComponent(i, 3 * s + c);
      }
      const vtkIdType ids[2] = { tickPoints->InsertNextPoint(p), tickPoints->InsertNextPoint(q) };
      tickLines->InsertNextCell(2, ids);
    }
  }
  if (umbilics->GetNumberOfPoints() > 0)
  {
    markers->Update();
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(markers->GetOutputPort());
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    this->Internal->Props->AddItem(actor);
  }
  if (tickLines->GetNumberOfCells() > 0)
  {
    ticks->SetPoints(tickPoints);
    ticks->SetLines(tickLines);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(ticks);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.1, 0.1, 0.1);
    actor->GetProperty()->SetLineWidth(3.0);
    actor->GetProperty()->SetLighting(false);
    this->Internal->Props->AddItem(actor);
  }
  this->Modified();
}

void vtkPQRepresentation::AddCurvatureLines(vtkPolyData* lines, double radius)
{
  if (!lines)
  {
    vtkErrorMacro(<< "AddCurvatureLines: no lines");
    return;
  }
  if (lines->GetNumberOfLines() == 0)
  {
    return;
  }
  this->Internal->Others.emplace_back(lines);
  // Colours per cell from Family, as direct scalars (tubes carry the cell data along).
  vtkDataArray* family = lines->GetCellData()->GetArray(names::Family);
  if (family && family->GetNumberOfTuples() != lines->GetNumberOfCells())
  {
    family = nullptr;
  }
  auto coloured = vtkSmartPointer<vtkPolyData>::New();
  coloured->ShallowCopy(lines);
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("LineColors");
  colors->SetNumberOfComponents(3);
  const auto& palette = kFamilyColors;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    const int f = family ? static_cast<int>(family->GetComponent(c, 0)) : 1;
    colors->InsertNextTypedTuple(palette[f == 2 ? 1 : 0]);
  }
  coloured->GetCellData()->SetScalars(colors);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  auto actor = vtkSmartPointer<vtkActor>::New();
  if (this->LineTubes)
  {
    auto tubes = vtkSmartPointer<vtkTubeFilter>::New();
    tubes->SetInputData(coloured);
    tubes->SetRadius(radius);
    tubes->SetNumberOfSides(8);
    tubes->CappingOn();
    mapper->SetInputConnection(tubes->GetOutputPort());
  }
  else
  {
    mapper->SetInputData(coloured);
    actor->GetProperty()->SetLineWidth(static_cast<float>(this->LineWidthInPixels));
    actor->GetProperty()->RenderLinesAsTubesOn();
  }
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  actor->SetMapper(mapper);
  this->Internal->Props->AddItem(actor);
  this->Modified();
}

int vtkPQRepresentation::AddRelativeSphere(vtkPolyData* sphere, vtkPolyData* surface)
{
  if (!sphere)
  {
    vtkErrorMacro(<< "AddRelativeSphere: no sphere");
    return 0;
  }
  vtkDataArray* radii = sphere->GetPointData()->GetArray(names::PrincipalRadii);
  if (!radii || radii->GetNumberOfComponents() != 2 ||
      radii->GetNumberOfTuples() != sphere->GetNumberOfPoints())
  {
    vtkErrorMacro(<< "AddRelativeSphere: the sphere has no point array PrincipalRadii (2 "
                     "components): vtkPQRelativeSphere's mesh has");
    return 0;
  }
  vtkDataArray* image = nullptr;
  if (surface)
  {
    image = surface->GetPointData()->GetArray(names::RelativeGaussImage);
    if (!image || image->GetNumberOfComponents() != 3 ||
        image->GetNumberOfTuples() != surface->GetNumberOfPoints())
    {
      vtkErrorMacro(<< "AddRelativeSphere: the surface has no point array RelativeGaussImage (3 "
                       "components): vtkPQRelativeCurvature's output has");
      return 0;
    }
  }
  auto coloured = vtkSmartPointer<vtkPolyData>::New();
  coloured->ShallowCopy(sphere);
  auto ratio = vtkSmartPointer<vtkDoubleArray>::New();
  ratio->SetName("RadiusRatio");
  ratio->SetNumberOfTuples(sphere->GetNumberOfPoints());
  for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
  {
    const double a = std::abs(radii->GetComponent(i, 0));
    const double b = std::abs(radii->GetComponent(i, 1));
    const double small = std::min(a, b);
    ratio->SetValue(
      i, small > 0 ? std::max(a, b) / small : std::numeric_limits<double>::quiet_NaN());
  }
  coloured->GetPointData()->AddArray(ratio);
  // R's ratio has its own scale, whatever range the views' other surfaces share.
  const double shared[2] = { this->ColorRange[0], this->ColorRange[1] };
  this->ColorRange[0] = this->ColorRange[1] = 0.0;
  this->AddSurface(coloured, "RadiusRatio", false);
  this->ColorRange[0] = shared[0];
  this->ColorRange[1] = shared[1];
  if (image)
  {
    double bounds[6];
    sphere->GetBounds(bounds);
    const Eigen::Vector3d center(
      0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
    const double lift = 0.005 * sphere->GetLength();
    auto dots = vtkSmartPointer<vtkPolyData>::New();
    auto dotPoints = vtkSmartPointer<vtkPoints>::New();
    auto dotCells = vtkSmartPointer<vtkCellArray>::New();
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      Eigen::Vector3d q;
      image->GetTuple(i, q.data());
      if (!q.allFinite())
      {
        continue;
      }
      const Eigen::Vector3d out = q - center;
      if (out.norm() > 0)
      {
        q += lift * out.normalized(); // R is convex around its centre: outwards is off it
      }
      const vtkIdType id = dotPoints->InsertNextPoint(q.data());
      dotCells->InsertNextCell(1, &id);
    }
    dots->SetPoints(dotPoints);
    dots->SetVerts(dotCells);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(dots);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.15, 0.15, 0.15);
    actor->GetProperty()->SetPointSize(2.0);
    actor->GetProperty()->SetLighting(false);
    this->Internal->Props->AddItem(actor);
  }
  this->Modified();
  return 1;
}

int vtkPQRepresentation::AddDirectionGlyphs(
  vtkPolyData* surface, const char* field, double spacing, int colors, bool scaleByCurvature)
{
  if (!surface || !field)
  {
    vtkErrorMacro(<< "AddDirectionGlyphs: no surface or no field");
    return -1;
  }
  if (!(spacing > 0) || !std::isfinite(spacing))
  {
    vtkErrorMacro(<< "AddDirectionGlyphs: the spacing must be positive (it is " << spacing << ")");
    return -1;
  }
  const std::string name(field);
  if (name != "Principal" && name != "Relative")
  {
    vtkErrorMacro(<< "AddDirectionGlyphs: the field is \"Principal\" or \"Relative\", not \""
                  << name << "\"");
    return -1;
  }
  const names::TensorArrayNames& arrays =
    name == "Relative" ? names::RelativeTensor : names::PrincipalTensor;
  vtkPointData* pd = surface->GetPointData();
  vtkDataArray* direction[2] = { pd->GetArray(arrays.Direction1), pd->GetArray(arrays.Direction2) };
  vtkDataArray* curvatures = pd->GetArray(arrays.Curvatures);
  const vtkIdType n = surface->GetNumberOfPoints();
  const auto fits = [n](vtkDataArray* a, int components)
  { return a && a->GetNumberOfComponents() == components && a->GetNumberOfTuples() == n; };
  if (!fits(direction[0], 3) || !fits(direction[1], 3) || !fits(curvatures, 2))
  {
    vtkErrorMacro(<< "AddDirectionGlyphs: the surface has no point arrays " << arrays.Direction1
                  << ", " << arrays.Direction2 << " (3 components) and " << arrays.Curvatures
                  << " (2 components)");
    return -1;
  }
  vtkDataArray* normals = pd->GetArray(names::Normals);
  vtkSmartPointer<vtkPolyDataNormals> computed;
  if (!fits(normals, 3))
  {
    computed = vtkSmartPointer<vtkPolyDataNormals>::New();
    computed->SetInputData(surface);
    computed->SplittingOff();
    computed->ConsistencyOff();
    computed->ComputePointNormalsOn();
    computed->Update();
    normals = computed->GetOutput()->GetPointData()->GetNormals();
    if (!fits(normals, 3))
    {
      normals = nullptr;
    }
  }
  vtkDataArray* valid = pd->GetArray(arrays.Valid);
  if (valid && (valid->GetNumberOfTuples() != n || valid->GetNumberOfComponents() != 1))
  {
    valid = nullptr;
  }
  pqmesh::Points points(3, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    surface->GetPoint(i, points.col(i).data());
    bool usable = !valid || valid->GetComponent(i, 0) != 0;
    for (int c = 0; c < 3 && usable; ++c)
    {
      usable = std::isfinite(direction[0]->GetComponent(i, c)) &&
               std::isfinite(direction[1]->GetComponent(i, c));
    }
    for (int k = 0; k < 2 && usable; ++k)
    {
      usable = std::isfinite(curvatures->GetComponent(i, k));
    }
    if (!usable)
    {
      points.col(i).setConstant(std::numeric_limits<double>::quiet_NaN()); // never sampled
    }
  }
  const std::vector<pqmesh::Index> samples = pqmesh::SampleEvenly(points, spacing);
  // The scale of |k|: its 95th percentile over the samples (a few spikes, at a relative
  // sphere's flat spots say, would shrink every other arm to nothing); larger ones are capped.
  std::vector<double> magnitudes;
  for (const pqmesh::Index i : samples)
  {
    magnitudes.push_back(std::abs(curvatures->GetComponent(i, 0)));
    magnitudes.push_back(std::abs(curvatures->GetComponent(i, 1)));
  }
  double largest = 0;
  if (!magnitudes.empty())
  {
    const auto at = magnitudes.begin() +
                    static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(magnitudes.size() - 1));
    std::nth_element(magnitudes.begin(), at, magnitudes.end());
    largest = *at;
  }
  const double lift = 0.002 * surface->GetLength();
  auto glyphs = vtkSmartPointer<vtkPolyData>::New();
  auto glyphPoints = vtkSmartPointer<vtkPoints>::New();
  auto glyphLines = vtkSmartPointer<vtkCellArray>::New();
  auto glyphColors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  glyphColors->SetName("GlyphColors");
  glyphColors->SetNumberOfComponents(3);
  const auto& family = kFamilyColors;
  const unsigned char sign[3][3] = { { 40, 90, 215 }, { 140, 140, 140 }, { 215, 50, 40 } };
  for (const pqmesh::Index i : samples)
  {
    Eigen::Vector3d center = points.col(i);
    if (normals)
    {
      Eigen::Vector3d normal;
      normals->GetTuple(i, normal.data());
      if (normal.norm() > 0 && normal.allFinite())
      {
        center += lift * normal.normalized();
      }
    }
    for (int k = 0; k < 2; ++k)
    {
      Eigen::Vector3d d;
      direction[k]->GetTuple(i, d.data());
      const double kappa = curvatures->GetComponent(i, k);
      if (d.norm() == 0)
      {
        continue;
      }
      const double length =
        0.8 * spacing *
        (scaleByCurvature ? (largest > 0 ? std::min(1.0, std::abs(kappa) / largest) : 0.0) : 1.0);
      const Eigen::Vector3d half = 0.5 * length * d.normalized();
      const Eigen::Vector3d a = center - half, b = center + half;
      const vtkIdType ids[2] = { glyphPoints->InsertNextPoint(a.data()),
        glyphPoints->InsertNextPoint(b.data()) };
      glyphLines->InsertNextCell(2, ids);
      const int s = std::abs(kappa) <= 1e-6 * largest ? 1 : (kappa > 0 ? 2 : 0);
      glyphColors->InsertNextTypedTuple(colors == GLYPHS_BY_SIGN ? sign[s] : family[k]);
    }
  }
  glyphs->SetPoints(glyphPoints);
  glyphs->SetLines(glyphLines);
  glyphs->GetCellData()->SetScalars(glyphColors);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(glyphs);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(2.5);
  actor->GetProperty()->SetLighting(false);
  this->Internal->Props->AddItem(actor);
  this->Modified();
  return static_cast<int>(samples.size());
}

void vtkPQRepresentation::UpdateForCamera(vtkCamera* camera)
{
  if (!camera || this->Internal->Reflections.empty())
  {
    return;
  }
  Eigen::Vector3d position, focal, up;
  camera->GetPosition(position.data());
  camera->GetFocalPoint(focal.data());
  camera->GetViewUp(up.data());
  const Eigen::Vector3d direction = (focal - position).normalized();
  up = (up - up.dot(direction) * direction).normalized();
  for (Internals::Reflection& reflection : this->Internal->Reflections)
  {
    vtkPoints* points = reflection.Triangles->GetPoints();
    vtkCellArray* cells = reflection.Triangles->GetPolys();
    vtkIdType c = 0;
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    for (cells->InitTraversal(); cells->GetNextCell(size, ids); ++c)
    {
      Eigen::Vector3d p[3] = { Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
        Eigen::Vector3d::Zero() };
      for (int k = 0; k < 3 && size == 3; ++k)
      {
        points->GetPoint(ids[k], p[k].data());
      }
      Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]);
      double shade = 0.5;
      if (size == 3 && normal.norm() > 0 && normal.allFinite())
      {
        normal.normalize();
        const Eigen::Vector3d reflected = direction - 2 * direction.dot(normal) * normal;
        const double elevation = std::asin(std::clamp(reflected.dot(up), -1.0, 1.0));
        shade = 0.5 + 0.5 * std::sin(reflection.Stripes * 2.0 * elevation);
      }
      const auto grey = static_cast<unsigned char>(25 + std::lround(215 * shade));
      const unsigned char rgb[3] = { grey, grey, grey };
      reflection.Colors->SetTypedTuple(c, rgb);
    }
    reflection.Colors->Modified();
  }
}

void vtkPQRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ColorRangeQuantile: " << this->ColorRangeQuantile << "\n";
  os << indent << "ColorRange: " << this->ColorRange[0] << ", " << this->ColorRange[1] << "\n";
  os << indent << "LineTubes: " << (this->LineTubes ? "on" : "off") << "\n";
  os << indent << "LineWidthInPixels: " << this->LineWidthInPixels << "\n";
  os << indent << "Props: " << this->Internal->Props->GetNumberOfItems() << "\n";
}
