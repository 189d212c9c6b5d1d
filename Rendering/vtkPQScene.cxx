#include "vtkPQScene.h"

#include "vtkPQArrayNames.h"
#include "vtkPQRepresentation.h"

#include "Mesh/EvenSamples.h"
#include "Support/AtomicFile.h"
#include "Support/Error.h"
#include "Support/LeakCheckExemption.h"

#include <Eigen/Geometry>

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkAutoInit.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTriangleFilter.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace names = pqmesh::names;

#include <X11/Xlib.h> // last: its macros (Status, None, Bool) must not reach VTK's headers

// The factories of the OpenGL render window and of text rendering, so that the scene works in
// any program or Python session that loads this library.
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);
VTK_MODULE_INIT(vtkInteractionStyle);

vtkStandardNewMacro(vtkPQScene);

static_assert(int(vtkPQScene::GLYPHS_BY_SIGN) == int(vtkPQRepresentation::GLYPHS_BY_SIGN) &&
                int(vtkPQScene::GLYPHS_BY_FAMILY) == int(vtkPQRepresentation::GLYPHS_BY_FAMILY),
  "the scene's glyph colours are the representation's");

namespace
{

// A view's geometry seen along a camera preset: its projected extent in the view plane.
struct Projection
{
  Eigen::Vector3d Direction, Up, Right, Center;
  Eigen::Vector2d Middle, Extent;
  double Diagonal = 1;
};

Projection Project(const std::vector<vtkSmartPointer<vtkPolyData>>& surfaces, int preset)
{
  Projection p;
  switch (preset)
  {
    case vtkPQScene::CAMERA_TOP:
      p.Direction = { 0, 0, -1 };
      p.Up = { 0, 1, 0 };
      break;
    case vtkPQScene::CAMERA_FRONT:
      p.Direction = { 0, 1, 0 };
      p.Up = { 0, 0, 1 };
      break;
    default:
      p.Direction = Eigen::Vector3d(-1, 1.6, -1.1).normalized();
      p.Up = { 0, 0, 1 };
      break;
  }
  p.Up = (p.Up - p.Up.dot(p.Direction) * p.Direction).normalized();
  p.Right = p.Direction.cross(p.Up);
  // The extent of the surfaces' points themselves: a bounding box's corners would stick out.
  Eigen::AlignedBox3d box;
  for (const auto& surface : surfaces)
  {
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      const Eigen::Vector3d q(surface->GetPoint(i));
      if (q.allFinite())
      {
        box.extend(q);
      }
    }
  }
  if (box.isEmpty() || !box.sizes().allFinite())
  {
    box = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
  }
  p.Center = box.center();
  Eigen::AlignedBox2d projected(Eigen::Vector2d::Zero());
  for (const auto& surface : surfaces)
  {
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      const Eigen::Vector3d q(surface->GetPoint(i));
      if (q.allFinite())
      {
        projected.extend(Eigen::Vector2d(p.Right.dot(q - p.Center), p.Up.dot(q - p.Center)));
      }
    }
  }
  p.Middle = projected.center();
  p.Extent = projected.sizes().cwiseMax(1e-12);
  p.Diagonal = box.diagonal().norm();
  return p;
}

// The parallel scale that fits `p` into a viewport of `aspect` (width over height) with a
// margin, clear of the scalar bar (the right fifth) and of the title band at the bottom.
double FitScale(const Projection& p, double aspect, bool scalarBar, double titleBand)
{
  const double usable = scalarBar ? 0.8 : 1.0;
  const double tall = 1.0 - titleBand;
  return 0.5 * 1.12 * std::max(p.Extent.y() / tall, p.Extent.x() / (aspect * usable));
}

// Parallel projection (axonometric views, as in architectural drawings), fitted to the
// projected extent of the view's surfaces with a margin, for any viewport aspect ratio (and
// clear of the scalar bar, if any).
void FitParallelCamera(
  vtkRenderer* renderer, const Projection& p, double aspect, bool scalarBar, double titleBand)
{
  const double usable = scalarBar ? 0.8 : 1.0;
  const double scale = FitScale(p, aspect, scalarBar, titleBand);
  const double shift = scalarBar ? (1 - usable) * scale * aspect : 0.0;
  const Eigen::Vector3d focal =
    p.Center + (p.Middle.x() + shift) * p.Right + (p.Middle.y() - titleBand * scale) * p.Up;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(focal.data());
  const Eigen::Vector3d position = focal - 2.0 * std::max(p.Diagonal, 1e-12) * p.Direction;
  camera->SetPosition(position.data());
  camera->SetViewUp(p.Up.data());
  camera->SetParallelScale(scale);
  renderer->ResetCameraClippingRange();
}

// The title band of a titled view `height` pixels tall.
double TitleBand(bool titled, double height)
{
  return titled ? std::min(0.25, 44.0 / height) : 0.0;
}

} // namespace

struct vtkPQScene::Internals
{
  struct View
  {
    vtkSmartPointer<vtkRenderer> Renderer;
    vtkSmartPointer<vtkTextActor> Title;
    /// What the view shows (every Add* appends to it).
    vtkSmartPointer<vtkPQRepresentation> Content;
    int Camera = CAMERA_ISOMETRIC;
    vtkSmartPointer<vtkTextActor> Annotation;
    struct
    {
      Eigen::Vector3d Position = Eigen::Vector3d::Zero();
      Eigen::Vector3d FocalPoint = Eigen::Vector3d::Zero();
      Eigen::Vector3d ViewUp = Eigen::Vector3d::Zero(); // zero until SetViewUserCamera
      double ParallelScale = 0;
    } User;
    /// What the camera fits: the surfaces, else the lines and umbilics.
    const std::vector<vtkSmartPointer<vtkPolyData>>& Fitted() const
    {
      return this->Content->GetFitGeometry();
    }
  };
  /// Passes the views' representations' errors on as the scene's own.
  vtkSmartPointer<vtkCallbackCommand> Errors;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Backdrop; // the background of grid cells no view takes
  std::vector<View> Views;
  // Our connection to the X server, handed to the window: VTK 9.1 aborts the process when it
  // cannot connect itself, and a loaded Xvfb refuses a connection now and then.
  Display* XDisplay = nullptr;

  ~Internals()
  {
    if (this->Window)
    {
      this->Window->Finalize(); // releases its GL context on our connection
      this->Window = nullptr;
    }
    if (this->XDisplay)
    {
      XCloseDisplay(this->XDisplay);
    }
  }

  // Connects to `name`, retrying for about two seconds.
  bool Connect(const char* name)
  {
    for (int attempt = 0; !this->XDisplay && attempt < 12; ++attempt)
    {
      if (attempt > 0)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(std::min(400, 10 << attempt)));
      }
      this->XDisplay = XOpenDisplay(name);
    }
    return this->XDisplay != nullptr;
  }
};

vtkPQScene::vtkPQScene()
  : Scene(new Internals)
{
  this->Scene->Errors = vtkSmartPointer<vtkCallbackCommand>::New();
  this->Scene->Errors->SetClientData(this);
  this->Scene->Errors->SetCallback(
    [](vtkObject*, unsigned long event, void* scene, void* message)
    {
      auto* self = static_cast<vtkPQScene*>(scene);
      if (self->HasObserver(event))
      {
        self->InvokeEvent(event, message);
      }
      else if (event == vtkCommand::ErrorEvent)
      {
        vtkOutputWindowDisplayErrorText(static_cast<const char*>(message));
      }
      else
      {
        vtkOutputWindowDisplayWarningText(static_cast<const char*>(message));
      }
    });
}

vtkPQRepresentation* vtkPQScene::Content()
{
  if (this->Scene->Views.empty())
  {
    this->AddView("");
  }
  vtkPQRepresentation* content = this->Scene->Views.back().Content;
  content->SetColorRange(this->ColorRange);
  content->SetColorRangeQuantile(this->ColorRangeQuantile);
  content->SetLineTubes(this->LineTubes);
  content->SetLineWidthInPixels(this->LineWidthInPixels);
  return content;
}

void vtkPQScene::Show()
{
  Internals::View& view = this->Scene->Views.back();
  view.Content->AddToRenderer(view.Renderer);
  this->Modified();
}

vtkPQScene::~vtkPQScene() = default;

int vtkPQScene::AddView(const char* title)
{
  Internals::View view;
  view.Renderer = vtkSmartPointer<vtkRenderer>::New();
  view.Title = vtkSmartPointer<vtkTextActor>::New();
  view.Title->SetInput(title ? title : "");
  view.Title->GetTextProperty()->SetFontSize(20);
  view.Title->GetTextProperty()->SetFontFamilyToArial();
  view.Title->SetPosition(12, 12);
  view.Renderer->AddViewProp(view.Title);
  view.Annotation = vtkSmartPointer<vtkTextActor>::New();
  view.Annotation->GetTextProperty()->SetFontSize(16);
  view.Annotation->GetTextProperty()->SetFontFamilyToArial();
  view.Annotation->GetTextProperty()->SetVerticalJustificationToTop();
  view.Annotation->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  view.Annotation->SetPosition(0.015, 0.98);
  view.Renderer->AddViewProp(view.Annotation);
  view.Content = vtkSmartPointer<vtkPQRepresentation>::New();
  view.Content->AddObserver(vtkCommand::ErrorEvent, this->Scene->Errors);
  view.Content->AddObserver(vtkCommand::WarningEvent, this->Scene->Errors);
  this->Scene->Views.push_back(view);
  this->Modified();
  return static_cast<int>(this->Scene->Views.size()) - 1;
}

int vtkPQScene::GetNumberOfViews() const
{
  return static_cast<int>(this->Scene->Views.size());
}

vtkRenderer* vtkPQScene::GetViewRenderer(int view)
{
  return view >= 0 && view < this->GetNumberOfViews() ? this->Scene->Views[view].Renderer.Get()
                                                      : nullptr;
}

void vtkPQScene::SetViewCamera(int view, int preset)
{
  if (view < 0 || view >= this->GetNumberOfViews())
  {
    vtkErrorMacro(<< "SetViewCamera: no view " << view);
    return;
  }
  if (preset < CAMERA_ISOMETRIC || preset > CAMERA_USER ||
      (preset == CAMERA_USER && this->Scene->Views[view].User.ViewUp.norm() == 0))
  {
    vtkErrorMacro(<< "SetViewCamera: no preset " << preset
                  << " (CAMERA_USER needs SetViewUserCamera)");
    return;
  }
  this->Scene->Views[view].Camera = preset;
  this->Modified();
}

void vtkPQScene::SetViewUserCamera(int view, const double position[3], const double focalPoint[3],
  const double viewUp[3], double parallelScale)
{
  if (view < 0 || view >= this->GetNumberOfViews())
  {
    vtkErrorMacro(<< "SetViewUserCamera: no view " << view);
    return;
  }
  const Eigen::Vector3d p(position), f(focalPoint), u(viewUp);
  const Eigen::Vector3d direction = f - p;
  if (!p.allFinite() || !f.allFinite() || !u.allFinite() || !std::isfinite(parallelScale) ||
      direction.norm() == 0 || u.norm() == 0 ||
      direction.normalized().cross(u.normalized()).norm() < 1e-6)
  {
    vtkErrorMacro(<< "SetViewUserCamera: the position must differ from the focal point and the "
                     "view-up direction must not be parallel to the viewing direction");
    return;
  }
  Internals::View& v = this->Scene->Views[view];
  v.User.Position = p;
  v.User.FocalPoint = f;
  v.User.ViewUp = u;
  v.User.ParallelScale = parallelScale;
  v.Camera = CAMERA_USER;
  this->Modified();
}

void vtkPQScene::SetViewAnnotation(int view, const char* text)
{
  if (view < 0 || view >= this->GetNumberOfViews())
  {
    vtkErrorMacro(<< "SetViewAnnotation: no view " << view);
    return;
  }
  this->Scene->Views[view].Annotation->SetInput(text ? text : "");
  this->Modified();
}

void vtkPQScene::AddSurface(
  vtkPolyData* surface, const char* colorArray, bool showEdges, int component)
{
  this->Content()->AddSurface(surface, colorArray, showEdges, component);
  this->Show();
}

void vtkPQScene::AddReflectionLines(vtkPolyData* surface, int stripes, bool showEdges)
{
  this->Content()->AddReflectionLines(surface, stripes, showEdges);
  this->Show();
}

void vtkPQScene::AddUmbilics(vtkPolyData* umbilics, vtkPolyData* regions, double radius)
{
  this->Content()->AddUmbilics(umbilics, regions, radius);
  this->Show();
}

void vtkPQScene::AddCurvatureLines(vtkPolyData* lines, double radius)
{
  this->Content()->AddCurvatureLines(lines, radius);
  this->Show();
}

int vtkPQScene::AddRelativeSphere(vtkPolyData* sphere, vtkPolyData* surface)
{
  const int added = this->Content()->AddRelativeSphere(sphere, surface);
  this->Show();
  return added;
}

int vtkPQScene::AddDirectionGlyphs(
  vtkPolyData* surface, const char* field, double spacing, int colors, bool scaleByCurvature)
{
  const int added =
    this->Content()->AddDirectionGlyphs(surface, field, spacing, colors, scaleByCurvature);
  this->Show();
  return added;
}

void vtkPQScene::FitCamera(vtkRenderer* renderer, vtkPolyData* data, int preset, bool scalarBar)
{
  if (!renderer || !data || data->GetNumberOfPoints() == 0)
  {
    return;
  }
  const int* size = renderer->GetRenderWindow() ? renderer->GetSize() : nullptr;
  const double aspect =
    size && size[0] > 0 && size[1] > 0 ? static_cast<double>(size[0]) / size[1] : 4.0 / 3.0;
  const std::vector<vtkSmartPointer<vtkPolyData>> fitted{ data };
  FitParallelCamera(renderer, Project(fitted, preset), aspect, scalarBar, 0.0);
}

int vtkPQScene::GetGridColumns()
{
  const int n = std::max(1, this->GetNumberOfViews());
  if (this->Columns > 0)
  {
    return std::min(this->Columns, n);
  }
  if (this->Columns == 0)
  {
    return n;
  }
  // AUTOMATIC_COLUMNS: the grid that shows the views' content largest. Each view's content
  // gets the pixels per model unit its fitted camera gives in a cell of that grid; the grid
  // whose smallest such scale is largest wins (ties: fewer empty cells, then fewer columns).
  std::vector<Projection> projections;
  std::vector<const Internals::View*> fitted;
  for (const Internals::View& view : this->Scene->Views)
  {
    if (view.Camera != CAMERA_USER)
    {
      projections.push_back(Project(view.Fitted(), view.Camera));
      fitted.push_back(&view);
    }
  }
  int best = n;
  double bestScore = -1;
  int bestEmpty = 0;
  for (int columns = 1; columns <= n; ++columns)
  {
    const int rows = (n + columns - 1) / columns;
    const double width = this->ImageSize[0] / static_cast<double>(columns);
    const double height = this->ImageSize[1] / static_cast<double>(rows);
    double score = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < projections.size(); ++k)
    {
      const bool titled = fitted[k]->Title->GetInput() && *fitted[k]->Title->GetInput();
      const double scale = FitScale(projections[k], width / height,
        fitted[k]->Content->HasScalarBar(), TitleBand(titled, height));
      score = std::min(score, height / (2 * scale));
    }
    if (projections.empty())
    {
      score = std::min(width, height); // user cameras only: square-ish cells
    }
    const int empty = rows * columns - n;
    if (score > bestScore * (1 + 1e-9) || (score >= bestScore * (1 - 1e-9) && empty < bestEmpty))
    {
      best = columns;
      bestScore = score;
      bestEmpty = empty;
    }
  }
  return best;
}

vtkRenderWindow* vtkPQScene::GetRenderWindow()
{
  if (!this->Scene->Window)
  {
    this->Scene->Window = vtkSmartPointer<vtkRenderWindow>::New();
    this->Scene->Window->SetOffScreenRendering(1);
    this->Scene->Window->SetMultiSamples(0);
    this->Scene->Backdrop = vtkSmartPointer<vtkRenderer>::New();
    this->Scene->Backdrop->InteractiveOff();
    this->Scene->Window->AddRenderer(this->Scene->Backdrop); // first: the views draw over it
  }
  vtkRenderWindow* window = this->Scene->Window;
  window->SetSize(this->ImageSize[0], this->ImageSize[1]);
  const int n = std::max(1, this->GetNumberOfViews());
  const int columns = this->GetGridColumns();
  const int rows = (n + columns - 1) / columns;
  const bool dark = this->Background == DARK_BACKGROUND;
  if (dark)
  {
    this->Scene->Backdrop->SetBackground(0.12, 0.12, 0.14);
  }
  else
  {
    this->Scene->Backdrop->SetBackground(1.0, 1.0, 1.0);
  }
  for (int i = 0; i < this->GetNumberOfViews(); ++i)
  {
    Internals::View& view = this->Scene->Views[i];
    const int column = i % columns;
    const int row = rows - 1 - i / columns; // first row on top
    view.Renderer->SetViewport(static_cast<double>(column) / columns,
      static_cast<double>(row) / rows, static_cast<double>(column + 1) / columns,
      static_cast<double>(row + 1) / rows);
    if (dark)
    {
      view.Renderer->SetBackground(0.12, 0.12, 0.14);
      view.Title->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
    }
    else
    {
      view.Renderer->SetBackground(1.0, 1.0, 1.0);
      view.Title->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
    }
    const double width = this->ImageSize[0] / static_cast<double>(columns);
    const double height = this->ImageSize[1] / static_cast<double>(rows);
    view.Annotation->GetTextProperty()->SetColor(view.Title->GetTextProperty()->GetColor());
    if (view.Camera == CAMERA_USER)
    {
      vtkCamera* camera = view.Renderer->GetActiveCamera();
      camera->SetPosition(view.User.Position.data());
      camera->SetFocalPoint(view.User.FocalPoint.data());
      camera->SetViewUp(view.User.ViewUp.data());
      camera->SetParallelProjection(view.User.ParallelScale > 0);
      if (view.User.ParallelScale > 0)
      {
        camera->SetParallelScale(view.User.ParallelScale);
      }
      else
      {
        camera->SetViewAngle(30);
      }
      view.Renderer->ResetCameraClippingRange();
    }
    else
    {
      const bool titled = view.Title->GetInput() && *view.Title->GetInput();
      FitParallelCamera(view.Renderer, Project(view.Fitted(), view.Camera), width / height,
        view.Content->HasScalarBar(), TitleBand(titled, height));
    }
    view.Content->UpdateForCamera(view.Renderer->GetActiveCamera());
    if (!window->HasRenderer(view.Renderer))
    {
      window->AddRenderer(view.Renderer);
    }
  }
  return window;
}

int vtkPQScene::WritePNG(const char* fileName)
{
  if (!fileName || !*fileName)
  {
    vtkErrorMacro(<< "WritePNG: no file name");
    return 0;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    vtkErrorMacro(<< fileName << ": cannot render: no X display (VTK renders through X; run "
                  << "under xvfb-run -a -s \"-screen 0 1280x1024x24\")");
    return 0;
  }
  vtkRenderWindow* window = this->GetRenderWindow();
  if (!window->GetGenericDisplayId()) // not yet connected (by us, or by a caller's render)
  {
    if (!this->Scene->XDisplay && !this->Scene->Connect(display))
    {
      vtkErrorMacro(<< fileName << ": cannot render: cannot connect to the X display " << display
                    << " (run under xvfb-run -a -s \"-screen 0 1280x1024x24\")");
      return 0;
    }
    window->SetDisplayId(this->Scene->XDisplay);
  }
  try
  {
    pqmesh::AtomicFile file(fileName);
    [[maybe_unused]] const pqmesh::IgnoreLeaksInScope
      driverLeaks; // Mesa's, see LeakCheckExemption.h
    window->Render();
    auto capture = vtkSmartPointer<vtkWindowToImageFilter>::New();
    capture->SetInput(window);
    capture->SetInputBufferTypeToRGB();
    capture->ReadFrontBufferOff();
    capture->Update();
    auto png = vtkSmartPointer<vtkPNGWriter>::New();
    png->SetInputConnection(capture->GetOutputPort());
    png->SetFileName(file.TemporaryPath().c_str());
    png->Write();
    if (png->GetErrorCode() != 0)
    {
      vtkErrorMacro(<< fileName << ": cannot write the image");
      return 0;
    }
    file.Commit();
  }
  catch (const pqmesh::FileError& error)
  {
    vtkErrorMacro(<< error.what());
    return 0;
  }
  return 1;
}

void vtkPQScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Background: " << (this->Background == DARK_BACKGROUND ? "dark" : "white")
     << "\n";
  os << indent << "Columns: " << this->Columns << "\n";
  os << indent << "ColorRangeQuantile: " << this->ColorRangeQuantile << "\n";
  os << indent << "ColorRange: " << this->ColorRange[0] << ", " << this->ColorRange[1] << "\n";
  os << indent << "LineTubes: " << (this->LineTubes ? "on" : "off") << "\n";
  os << indent << "LineWidthInPixels: " << this->LineWidthInPixels << "\n";
  os << indent << "Views: " << this->GetNumberOfViews() << "\n";
}
