// Image regression: compare a rendering with a baseline PNG kept in the repository.
#pragma once

#include <string>

class vtkRenderWindow;

namespace pqmesh
{
namespace testing
{

struct ImageComparison
{
  bool Passed = false;
  /// What vtkTesting reported (the image error, or why the baseline is missing).
  std::string Report;
  /// Where the new image was written when the comparison failed ("" otherwise).
  std::string NewImage;
};

/// Renders `window` and compares it with `baselinePng` using vtkTesting at VTK's default
/// threshold (10). On failure, or when the baseline does not exist yet, the new image is written
/// to `outputFolder` (with a .diff.png next to it) so that it can be reviewed and copied over the
/// baseline. Render at a fixed size with multisampling off (vtkPQScene does) for stable images.
ImageComparison CompareWithBaseline(
  vtkRenderWindow* window, const std::string& baselinePng, const std::string& outputFolder);

/// VTK's default threshold for image differences.
constexpr double kDefaultImageThreshold = 10.0;

} // namespace testing
} // namespace pqmesh
