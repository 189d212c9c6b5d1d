#include "ImageRegression.h"

#include "Support/LeakCheckExemption.h"

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkTesting.h>

#include <filesystem>
#include <sstream>

namespace pqmesh
{
namespace testing
{

ImageComparison CompareWithBaseline(
  vtkRenderWindow* window, const std::string& baselinePng, const std::string& outputFolder)
{
  std::filesystem::create_directories(outputFolder);
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baselinePng.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(outputFolder.c_str());
  testing->SetRenderWindow(window);
  [[maybe_unused]] const IgnoreLeaksInScope driverLeaks; // Mesa's, see LeakCheckExemption.h
  window->Render();
  std::ostringstream report;
  ImageComparison result;
  result.Passed = testing->RegressionTest(kDefaultImageThreshold, report) == vtkTesting::PASSED;
  result.Report = report.str();
  if (!result.Passed)
  {
    result.NewImage =
      (std::filesystem::path(outputFolder) / std::filesystem::path(baselinePng).filename())
        .string();
  }
  return result;
}

} // namespace testing
} // namespace pqmesh
