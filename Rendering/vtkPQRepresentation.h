/**
 * @class   vtkPQRepresentation
 * @brief   how a pqmesh result looks: the props of one stage's picture (Rendering owns them)
 *
 * The recipes of pqmesh's pictures, in one place: a surface (plain, with edges, or coloured by
 * a point or cell array with a scalar bar: diverging colours for signed values, viridis
 * otherwise), reflection lines, umbilics (spheres coloured by type, separatrix ticks, regions),
 * curvature lines (tubes or shaded lines, coloured by family), R with the Gauss image, and the
 * crosses of a tensor field's directions. Each Add* appends to the representation; its props
 * go into any renderer (AddToRenderer), and can be shown and hidden together.
 *
 * vtkPQScene composes its views of representations (each view has one); pqmesh-studio keeps
 * one per layer; `pqmesh run` and `pqmesh render` draw through vtkPQScene. The style (colour
 * range, quantile, tubes, line width) is read when something is added.
 */
#ifndef vtkPQRepresentation_h
#define vtkPQRepresentation_h

#include "PQMeshRenderingModule.h" // For export macro
#include "vtkObject.h"

#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <memory> // For std::unique_ptr
#include <vector> // For std::vector

class vtkCamera;
class vtkPolyData;
class vtkPropCollection;
class vtkRenderer;

class PQMESHRENDERING_EXPORT vtkPQRepresentation : public vtkObject
{
public:
  static vtkPQRepresentation* New();
  vtkTypeMacro(vtkPQRepresentation, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Colour scales of surfaces added from now on span the quantiles q and 1 - q of the array's
  /// values (robust to a few extreme values), unless ColorRange is set. Default: 0 (the range).
  vtkSetClampMacro(ColorRangeQuantile, double, 0.0, 0.25);
  vtkGetMacro(ColorRangeQuantile, double);
  ///@}

  ///@{
  /// A fixed colour range for surfaces added from now on (lower < upper; else the array's).
  vtkSetVector2Macro(ColorRange, double);
  vtkGetVector2Macro(ColorRange, double);
  ///@}

  ///@{
  /// Curvature lines as tubes (on) or as lines LineWidthInPixels wide (off). Default: on.
  vtkSetMacro(LineTubes, vtkTypeBool);
  vtkGetMacro(LineTubes, vtkTypeBool);
  vtkBooleanMacro(LineTubes, vtkTypeBool);
  vtkSetClampMacro(LineWidthInPixels, double, 1.0, 20.0);
  vtkGetMacro(LineWidthInPixels, double);
  ///@}

  /// The recipes; see vtkPQScene's methods of the same names.
  void AddSurface(vtkPolyData* surface, const char* colorArray = nullptr, bool showEdges = false,
    int component = -1);
  void AddReflectionLines(vtkPolyData* surface, int stripes = 12, bool showEdges = true);
  void AddUmbilics(vtkPolyData* umbilics, vtkPolyData* regions, double radius);
  void AddCurvatureLines(vtkPolyData* lines, double radius);
  int AddRelativeSphere(vtkPolyData* sphere, vtkPolyData* surface = nullptr);
  int AddDirectionGlyphs(vtkPolyData* surface, const char* field, double spacing, int colors = 0,
    bool scaleByCurvature = false);

  /// The 3D props (actors) and the 2D overlays (scalar bars).
  vtkPropCollection* GetProps();
  vtkPropCollection* GetOverlays();
  /// Adds the props (and, with `overlays`, the scalar bars) not yet in `renderer`; removes them.
  void AddToRenderer(vtkRenderer* renderer, bool overlays = true);
  void RemoveFromRenderer(vtkRenderer* renderer);
  /// Shows or hides every prop and overlay.
  void SetVisibility(bool visible);
  /// Whether a scalar bar was added (a view fits its content clear of it).
  bool HasScalarBar() const;
  /// Reflection lines follow the camera: shades them for `camera` (call before rendering).
  void UpdateForCamera(vtkCamera* camera);

  /// Sizes of markers and tubes that suit `surface` (a stage-1 output with MeanEdgeLength, or
  /// any surface): umbilic spheres a little over a mean edge, tubes thin enough for lines a few
  /// edges apart, both visible on coarse views; direction crosses 3% of the diagonal apart.
  static double DefaultUmbilicRadius(vtkPolyData* surface);
  static double DefaultLineTubeRadius(vtkPolyData* surface);
  static double DefaultGlyphSpacing(vtkPolyData* surface);

  /// How direction crosses are coloured (vtkPQScene::GlyphColors has the same values).
  enum GlyphColors
  {
    GLYPHS_BY_FAMILY = 0,
    GLYPHS_BY_SIGN = 1,
  };

#ifndef __VTK_WRAP__
  /// What a camera fits: the surfaces added, else the lines and umbilics.
  const std::vector<vtkSmartPointer<vtkPolyData>>& GetFitGeometry() const;
#endif

protected:
  vtkPQRepresentation();
  ~vtkPQRepresentation() override;

  double ColorRangeQuantile = 0.0;
  double ColorRange[2] = { 0.0, 0.0 };
  vtkTypeBool LineTubes = true;
  double LineWidthInPixels = 3.0;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkPQRepresentation(const vtkPQRepresentation&) = delete;
  void operator=(const vtkPQRepresentation&) = delete;
};

#endif
