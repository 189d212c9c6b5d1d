/**
 * @class   vtkPQScene
 * @brief   an offscreen scene of one or more views, written to PNG
 *
 * Pictures of pqmesh results for reports and regression tests: one image of fixed size holding
 * one view or several side by side (comparisons), each with its own title, camera preset and
 * surfaces. Rendering is offscreen, with multisampling off so that images are reproducible.
 *
 * @code
 * vtkNew<vtkPQScene> scene;
 * scene->AddView("isometric");
 * scene->AddSurface(surface, nullptr, true);
 * scene->AddView("top");
 * scene->SetViewCamera(1, vtkPQScene::CAMERA_TOP);
 * scene->AddSurface(surface, nullptr, true);
 * scene->WritePNG("overview.png");
 * @endcode
 *
 * Debian's VTK renders through X only: without a display (run under
 * `xvfb-run -a -s "-screen 0 1280x1024x24"`) WritePNG() reports an error instead of rendering.
 */
#ifndef vtkPQScene_h
#define vtkPQScene_h

#include "PQMeshRenderingModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr

class vtkPolyData;
class vtkPQRepresentation;
class vtkRenderWindow;
class vtkRenderer;

class PQMESHRENDERING_EXPORT vtkPQScene : public vtkObject
{
public:
  static vtkPQScene* New();
  vtkTypeMacro(vtkPQScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Size of the whole image in pixels. Default: 1200 x 900.
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  enum BackgroundColors
  {
    WHITE_BACKGROUND = 0,
    DARK_BACKGROUND = 1,
  };

  ///@{
  /// Background of every view. Default: WHITE_BACKGROUND.
  vtkSetClampMacro(Background, int, WHITE_BACKGROUND, DARK_BACKGROUND);
  vtkGetMacro(Background, int);
  void SetBackgroundToWhite() { this->SetBackground(WHITE_BACKGROUND); }
  void SetBackgroundToDark() { this->SetBackground(DARK_BACKGROUND); }
  ///@}

  /// SetColumns' value for a grid chosen from the views' content (GetGridColumns).
  static constexpr int AUTOMATIC_COLUMNS = -1;

  ///@{
  /// Views per row; more views continue on the next row. 0: all views in one row;
  /// AUTOMATIC_COLUMNS: the grid in which the views' content appears largest (each view's
  /// fitted camera in a cell of the image; e.g. three columns of two rows for six views of
  /// the default surface in 1200 × 900). Default: 0.
  vtkSetClampMacro(Columns, int, AUTOMATIC_COLUMNS, 64);
  vtkGetMacro(Columns, int);
  /// The number of columns the views are laid out in (Columns resolved).
  int GetGridColumns();
  ///@}

  /// Fits `renderer`'s camera to `data` as the scene fits its views: a parallel projection
  /// along `preset` (CAMERA_ISOMETRIC, CAMERA_TOP or CAMERA_FRONT), the points' projected
  /// extent with a margin, for the renderer's aspect ratio (4:3 before it has a size), clear of
  /// a scalar bar's place with `scalarBar`. For interactive views of the same data
  /// (pqmesh-studio).
  static void FitCamera(
    vtkRenderer* renderer, vtkPolyData* data, int preset = 0, bool scalarBar = false);

  /// Cameras use parallel projection (axonometric views) and fit the view's surfaces.
  enum CameraPresets
  {
    /// From above at an angle (from +x −y +z), z up. The default.
    CAMERA_ISOMETRIC = 0,
    /// Straight down the −z axis, y up.
    CAMERA_TOP = 1,
    /// Along +y (from −y), z up.
    CAMERA_FRONT = 2,
    /// The camera given by SetViewUserCamera (it does not fit the surfaces).
    CAMERA_USER = 3,
  };

  /// Starts a new view with a title (may be empty) and returns its index.
  int AddView(const char* title);
  int GetNumberOfViews() const;

  /// The renderer of a view (null for a view that does not exist): for applications that show
  /// a view's props in their own window (pqmesh-studio), with the scene's colours and shapes.
  vtkRenderer* GetViewRenderer(int view);

  /// Camera preset of a view. Default: CAMERA_ISOMETRIC. The camera fits the view's surfaces.
  void SetViewCamera(int view, int preset);

  /// A camera of one's own for a view (and its preset becomes CAMERA_USER): position, focal
  /// point and view-up direction in model coordinates; parallel projection with
  /// `parallelScale` (half the view's height in model units) when it is positive, else
  /// perspective with a 30° view angle. The up direction must not be parallel to the viewing
  /// direction, nor the position equal to the focal point (an error, the view keeps its camera).
  void SetViewUserCamera(int view, const double position[3], const double focalPoint[3],
    const double viewUp[3], double parallelScale);

  /// Text in the top left corner of a view (several lines allowed; empty: none), e.g. figures
  /// that go with the picture. The title stays at the bottom.
  void SetViewAnnotation(int view, const char* text);

  /// Adds a surface to the last view: shaded, coloured by the point array `colorArray` (a cell
  /// array of that name when there is no such point array, e.g. a quad mesh's `Planarity`;
  /// with a scalar bar) or in a plain colour when it is null or missing, with the mesh edges drawn
  /// when `showEdges` is true. `component` picks one component of a multi-component array (-1:
  /// the magnitude). Values of both signs get a diverging map symmetric about 0 (blue negative,
  /// red positive), others a sequential one. The surface is kept by reference. Starts a view if
  /// there is none.
  void AddSurface(vtkPolyData* surface, const char* colorArray, bool showEdges, int component = -1);

  /// Adds a surface to the last view shaded with reflection lines, the way the thesis judges
  /// planarity: the reflection, in the view's own camera direction, of an environment of
  /// `stripes` horizontal light bars per half turn (the elevation of the reflected ray above
  /// the view's up direction, as a sinusoidal grey). Each triangle of the surface (polygons
  /// are cut into triangles by vtkTriangleFilter's ear cutting) takes the shade of its own
  /// normal: the triangles of a planar
  /// face have one shade and the face looks flat, a non-planar face shows a step between its
  /// triangles, and curved regions show the stripes bending. Edges are drawn when `showEdges`
  /// is true. The surface is kept by reference.
  void AddReflectionLines(vtkPolyData* surface, int stripes = 12, bool showEdges = true);

  /// Adds umbilic markers (vtkPQUmbilicDetector's outputs) to the last view: a sphere of
  /// `radius` per umbilic, red for wedges, blue for trisectors, grey where not generic, green
  /// for manual ones, with a tick of 4 radii along each of family 1's separatrices; and, if
  /// `regions` is given, the umbilic regions shaded in violet over the surface.
  void AddUmbilics(vtkPolyData* umbilics, vtkPolyData* regions, double radius);

  /// Adds curvature lines (vtkPQCurvatureLineTracer's output) to the last view as tubes of
  /// `radius` (or, with LineTubes off, as lines LineWidthInPixels wide), coloured by the cell
  /// array `Family`: family 1 orange, family 2 blue (one colour without it).
  void AddCurvatureLines(vtkPolyData* lines, double radius);

  ///@{
  /// Whether AddCurvatureLines makes tubes of the lines' geometry (for pictures) or draws them
  /// as lines shaded like tubes, LineWidthInPixels wide, whatever the zoom (for interactive
  /// views: the default surface's 178 lines of 52,697 points are 840,000 tube triangles, and
  /// llvmpipe takes 0.3 s to draw them). Default: on, 3 pixels.
  vtkSetMacro(LineTubes, vtkTypeBool);
  vtkGetMacro(LineTubes, vtkTypeBool);
  vtkBooleanMacro(LineTubes, vtkTypeBool);
  vtkSetClampMacro(LineWidthInPixels, double, 1.0, 20.0);
  vtkGetMacro(LineWidthInPixels, double);
  ///@}

  /// Adds the relative sphere R (vtkPQRelativeSphere's mesh, with its `PrincipalRadii`) to the
  /// last view, coloured by the ratio of its principal radii (1 where R is locally a sphere, the
  /// larger the more it bends the relative lines away from the classical ones; on its own
  /// scale, whatever ColorRange says), and, when
  /// `surface` is given and has `RelativeGaussImage`, the Gauss image of S on it: a dark dot per
  /// vertex of S at the point of R with S's normal there, lifted by 0.5% of R's size: which part
  /// of R the design uses, and how densely. Returns 0 with an error when R has no
  /// `PrincipalRadii` (2 components) or `surface` no `RelativeGaussImage`.
  int AddRelativeSphere(vtkPolyData* sphere, vtkPolyData* surface = nullptr);

  enum GlyphColors
  {
    /// Direction 1 orange, direction 2 blue (as the curvature lines' families).
    GLYPHS_BY_FAMILY = 0,
    /// By the sign of the arm's curvature: red positive, blue negative, grey where |k| is below
    /// 1e-6 of the samples' 95th percentile of |k|.
    GLYPHS_BY_SIGN = 1,
  };

  /// Adds crosses of a curvature field's two directions to the last view, the tensor-field
  /// glyphs of a curvature picture. `field` is "Principal" or "Relative": the point arrays
  /// `<field>Direction1`, `<field>Direction2` and `<field>Curvatures` (2 components) of
  /// `surface`. The crosses sit at points `spacing` apart or more, and every point is within
  /// `spacing` of one (vertices chosen by SampleEvenly, whatever the triangulation). Each arm
  /// runs along its direction as it is (relative directions are conjugate, not orthogonal:
  /// the cross shows the angle), 0.8 `spacing` long, or with `scaleByCurvature` in proportion
  /// to its |k| (the 95th percentile of the samples' |k| gets 0.8 `spacing`, larger ones are
  /// capped there). The crosses lie on the
  /// tangent plane lifted by 0.2% of the surface's size along its `Normals` (computed when the
  /// surface has none) against z-fighting. Vertices whose `CurvatureValid` (`RelativeValid`) is 0
  /// or whose directions are not finite get none. Returns the number of crosses; -1 with an error
  /// when an array is missing or `spacing` is not positive.
  int AddDirectionGlyphs(vtkPolyData* surface, const char* field, double spacing,
    int colors = GLYPHS_BY_FAMILY, bool scaleByCurvature = false);

  ///@{
  /// The colour range of surfaces added from now on: the values between the quantiles q and
  /// 1 − q, so that a few extreme values (a relative sphere's flat spots, a curvature spike) do
  /// not wash out the rest; values outside get the end colours. Default: 0 (the full range).
  vtkSetClampMacro(ColorRangeQuantile, double, 0.0, 0.25);
  vtkGetMacro(ColorRangeQuantile, double);
  ///@}

  ///@{
  /// One colour range for the surfaces added from now on (min < max), so that the views of a
  /// comparison share a scale; values outside get the end colours. It overrides
  /// ColorRangeQuantile (not for a relative sphere's radius ratio). Default: 0, 0 (each
  /// surface its own range).
  vtkSetVector2Macro(ColorRange, double);
  vtkGetVector2Macro(ColorRange, double);
  ///@}

  /// The render window holding the scene, laid out at ImageSize (for regression tests).
  vtkRenderWindow* GetRenderWindow();

  /// Renders and writes a PNG atomically (no partial file on failure). 1 on success; on failure
  /// 0 with an error naming the file.
  int WritePNG(const char* fileName);

protected:
  vtkPQScene();
  ~vtkPQScene() override;

  int ImageSize[2] = { 1200, 900 };
  int Background = WHITE_BACKGROUND;
  int Columns = 0;
  double ColorRangeQuantile = 0.0;
  double ColorRange[2] = { 0.0, 0.0 };
  vtkTypeBool LineTubes = 1;
  double LineWidthInPixels = 3.0;

private:
  vtkPQScene(const vtkPQScene&) = delete;
  void operator=(const vtkPQScene&) = delete;
  /// The last view's content (a view is made if there is none), with the scene's style.
  vtkPQRepresentation* Content();
  /// Puts the last view's content into its renderer.
  void Show();

  struct Internals;
  std::unique_ptr<Internals> Scene;
};

#endif
