// Stage 4's options (and the POINTS options: seeds, manual and prescribed umbilics) as pqmesh
// and pqmesh-studio register and apply them, and its summary.
#include "StageOptions.h"

#include "vtkPQArrayNames.h"

#include "vtkPQConversion.h"

#include "Lines/CurvatureLineTracing.h"
#include "Relative/RelativeSphere.h"
#include "vtkPQCurvatureLineTracer.h"
#include "vtkPQRelativeSphere.h"
#include "vtkPQUmbilicDetector.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <sstream>

namespace pqmesh
{
namespace cli
{

void TraceOptionsForCli::Register(CLI::App* sub)
{
  sub
    ->add_option("--integration", Integration,
      "Inside faces: rk4 (4th-order Runge-Kutta on the interpolated field, exact edge "
      "crossings) | segments (the thesis' one straight segment per face)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "rk4", "segments" }));
  sub
    ->add_option("--epsilon", Epsilon,
      "Largest deviation of a chord from the surface, sets the spacing (4.23; 0: 1e-3 of the "
      "bounding-box diagonal)")
    ->capture_default_str()
    ->check(InRange(LineTracingOptions::EpsilonRange));
  sub
    ->add_option("--flat-curvature", FlatCurvature,
      "c of 4.24, caps the spacing in flat regions (0: 20 / bounding-box diagonal)")
    ->capture_default_str()
    ->check(InRange(LineTracingOptions::FlatCurvatureRange));
  sub
    ->add_option("--spacing", Spacing,
      "A constant spacing in model units instead of --epsilon (0: use --epsilon)")
    ->capture_default_str()
    ->check(InRange(LineTracingOptions::SpacingRange));
  sub
    ->add_option("--stop-factor", StopFactor,
      "Lines stop closer than this times the spacing to a line of their family")
    ->capture_default_str()
    ->check(InRange(LineTracingOptions::StopFactorRange));
  sub
    ->add_option("--fill-factor", FillFactor,
      "The fill pass seeds where a family's nearest line is farther than this times the "
      "spacing (0: no fill pass)")
    ->capture_default_str()
    ->check(InRange(LineTracingOptions::FillFactorRange));
  sub
    ->add_option(
      "--min-length", MinimumLengthFactor, "Lines shorter than this times the spacing are removed")
    ->capture_default_str()
    ->check(InRange(LineTracingOptions::MinimumLengthFactorRange));
  sub->add_option("--max-length", MaximumLength, "Longest line (0: 10 bounding-box diagonals)")
    ->capture_default_str()
    ->check(InRange(LineTracingOptions::MaximumLengthRange));
  sub
    ->add_option("--isotropy", IsotropyThreshold,
      "Lines stop where the anisotropy (k1-k2)/(|k1|+|k2|+k0) is below this")
    ->capture_default_str()
    ->check(InRange(LineTracingOptions::IsotropyThresholdRange));
  sub
    ->add_option("--initial", Initial,
      "First lines: separatrices (of the umbilics; components without: the most anisotropic "
      "vertex) | anisotropic (the most anisotropic vertex of each component)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "separatrices", "anisotropic" }));
  sub->add_option("--families", Families, "Families to trace: 1, 2, or 0 for both")
    ->capture_default_str()
    ->check(InRange(LineTracingOptions::FamiliesRange));
  sub->add_option("--max-lines", MaximumLines, "At most this many lines (0: no limit)")
    ->capture_default_str()
    ->check(InRange(LineTracingOptions::MaximumLinesRange));
  sub
    ->add_option("--field", Field,
      "Line directions: tensor (the field's principal directions) | smooth (the globally "
      "smoothest line field pulled towards them, and its conjugate directions; 4.2.2)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "tensor", "smooth" }));
  sub
    ->add_option("--field-alignment", FieldAlignment,
      "--field smooth: the pull towards the principal directions, per (mean edge length)^2 "
      "(smaller: smoother)")
    ->capture_default_str()
    ->check(InRange(ConjugateLineFieldOptions::AlignmentRange));
  sub->add_flag("--field-boundary", FieldBoundary,
    "--field smooth: also pull the smooth family towards the boundary's tangent");
  sub
    ->add_option("--line-domain", Domain,
      "Where lines are integrated: surface (across the mesh's faces) | conformal (RK5(4) in "
      "the surface's conformal parameter plane, mapped back; discs only, other surfaces are "
      "traced on the mesh with a warning)")
    ->capture_default_str()
    ->check(CLI::IsMember({ "surface", "conformal" }));
}

void TraceOptionsForCli::Apply(vtkPQCurvatureLineTracer* filter) const
{
  filter->SetIntegration(Integration == "segments" ? vtkPQCurvatureLineTracer::FACE_SEGMENTS
                                                   : vtkPQCurvatureLineTracer::RUNGE_KUTTA);
  filter->SetInitialSeeds(Initial == "anisotropic" ? vtkPQCurvatureLineTracer::ANISOTROPIC
                                                   : vtkPQCurvatureLineTracer::SEPARATRICES);
  filter->SetEpsilon(Epsilon);
  filter->SetFlatCurvature(FlatCurvature);
  filter->SetSpacing(Spacing);
  filter->SetStopFactor(StopFactor);
  filter->SetFillFactor(FillFactor);
  filter->SetMinimumLengthFactor(MinimumLengthFactor);
  filter->SetMaximumLength(MaximumLength);
  filter->SetIsotropyThreshold(IsotropyThreshold);
  filter->SetDirectionField(
    Field == "smooth" ? vtkPQCurvatureLineTracer::SMOOTH : vtkPQCurvatureLineTracer::TENSOR);
  filter->SetFieldAlignment(FieldAlignment);
  filter->SetFieldBoundaryAlignment(FieldBoundary);
  filter->SetDomain(Domain == "conformal" ? vtkPQCurvatureLineTracer::CONFORMAL
                                          : vtkPQCurvatureLineTracer::SURFACE);
  filter->SetFamilies(Families);
  filter->SetMaximumLines(MaximumLines);
}

std::string LineSummary(vtkPolyData* lines)
{
  std::ostringstream out;
  out << FieldValue(lines, names::NumberOfFamily1Lines) << " + "
      << FieldValue(lines, names::NumberOfFamily2Lines) << " lines, "
      << FieldValue(lines, names::NumberOfRejectedLines) << " rejected, uncovered " << std::fixed
      << std::setprecision(2) << 100 * FieldValue(lines, names::UncoveredFraction1) << "% / "
      << 100 * FieldValue(lines, names::UncoveredFraction2) << "%, median spacing "
      << std::defaultfloat << std::setprecision(4) << FieldValue(lines, names::MedianSpacing);
  if (lines->GetFieldData()->GetArray(names::FieldEnergy))
  {
    out << "; smooth field: " << FieldValue(lines, names::NumberOfFieldSingularities)
        << " singularities, energy " << std::setprecision(3)
        << FieldValue(lines, names::FieldEnergy)
        << ", pair angles >= " << FieldValue(lines, names::MinimumPairAngle) << " deg";
  }
  if (lines->GetFieldData()->GetArray(names::MeanAngleDistortion))
  {
    out << "; in the conformal plane";
  }
  return out.str();
}

vtkSmartPointer<vtkPolyData> ReadPoints(const std::string& path, const GlobalOptions& global)
{
  vtkSmartPointer<vtkPolyData> seeds = ReadMesh(path, global).Mesh;
  for (vtkIdType i = 0; i < seeds->GetNumberOfPoints(); ++i)
  {
    double p[3];
    seeds->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw CommandError(kBadInput,
        path + ": point " + std::to_string(i) + " has a coordinate that is not a finite number");
    }
  }
  return seeds;
}

int UserSeededLines(vtkPolyData* lines)
{
  vtkDataArray* type = lines->GetCellData()->GetArray(names::SeedType);
  int count = 0;
  for (vtkIdType i = 0; type && i < type->GetNumberOfTuples(); ++i)
  {
    count += type->GetComponent(i, 0) == kSeedUser;
  }
  return count;
}

namespace
{

/// Why `item`, an inline point (IsInlinePoint), is not a point of a POINTS option: "" when it is
/// one, then `numbers` (if given) receives its numbers.
std::string InlinePointDefect(
  const std::string& item, bool families, std::vector<double>* numbers = nullptr)
{
  std::vector<double> values;
  std::istringstream in(item);
  std::string word;
  while (std::getline(in, word, ','))
  {
    const std::size_t first = word.find_first_not_of(' ');
    const std::size_t last = word.find_last_not_of(' ');
    word = first == std::string::npos ? std::string() : word.substr(first, last - first + 1);
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (word.empty() || *end != '\0' || !std::isfinite(value))
    {
      return item + ": \"" + word + "\" is not a finite number";
    }
    values.push_back(value);
  }
  if (item.back() == ',')
  {
    return item + ": ends with a comma";
  }
  const bool withFamily = families && values.size() == 4;
  if (values.size() != 3 && !withFamily)
  {
    return item + ": a point is X,Y,Z" + (families ? std::string(" or X,Y,Z,FAMILY") : "");
  }
  if (withFamily && values[3] != 0 && values[3] != 1 && values[3] != 2)
  {
    return item + ": FAMILY is 1, 2 or 0 (both)";
  }
  if (numbers)
  {
    *numbers = values;
  }
  return "";
}

const char* const kEmptyPointItem = "an empty item (give a point X,Y,Z or a file)";

} // namespace

CLI::Option* AddPointsOption(CLI::App* sub, const std::string& name,
  std::vector<std::string>& items, const std::string& help, bool families)
{
  // Inline points are checked as the command line (or a config file) is read, so that the
  // error names the option (and the file and key).
  const CLI::Validator points(
    [families](std::string& item)
    {
      return item.empty()          ? std::string(kEmptyPointItem)
             : IsInlinePoint(item) ? InlinePointDefect(item, families)
                                   : std::string();
    },
    families ? "X,Y,Z[,FAMILY]|FILE" : "X,Y,Z|FILE");
  return sub->add_option(name, items, help)
    ->expected(1)
    ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
    ->check(points);
}

bool IsPointsOption(const CLI::Option* option)
{
  return option->get_multi_option_policy() == CLI::MultiOptionPolicy::TakeAll;
}

bool IsInlinePoint(const std::string& item)
{
  return item.find(',') != std::string::npos &&
         item.find_first_not_of("0123456789+-.eE, ") == std::string::npos;
}

std::vector<std::string> PointListFiles(const std::vector<std::string>& items)
{
  std::vector<std::string> files;
  std::copy_if(items.begin(), items.end(), std::back_inserter(files),
    [](const std::string& item) { return !IsInlinePoint(item); });
  return files;
}

std::string SpellPoint(const double point[3], int family)
{
  std::ostringstream out;
  out.precision(9);
  out << point[0] << "," << point[1] << "," << point[2];
  if (family >= 0)
  {
    out << "," << family;
  }
  return out.str();
}

vtkSmartPointer<vtkPolyData> ReadPointList(const std::vector<std::string>& items,
  const std::string& option, bool families, const GlobalOptions& global)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto family = vtkSmartPointer<vtkIntArray>::New();
  family->SetName(names::Family);
  for (const std::string& item : items)
  {
    if (item.empty())
    {
      throw CommandError(kUsage, option + ": " + kEmptyPointItem);
    }
    if (IsInlinePoint(item))
    {
      std::vector<double> numbers;
      const std::string defect = InlinePointDefect(item, families, &numbers);
      if (!defect.empty())
      {
        throw CommandError(kUsage, option + ": " + defect);
      }
      points->InsertNextPoint(numbers.data());
      family->InsertNextValue(numbers.size() == 4 ? static_cast<int>(numbers[3]) : 0);
      continue;
    }
    std::error_code error;
    if (item.find(',') != std::string::npos && !std::filesystem::exists(item, error))
    {
      throw CommandError(
        kUsage, option + ": " + item + ": neither a point X,Y,Z of finite numbers nor a file");
    }
    vtkSmartPointer<vtkPolyData> file;
    try
    {
      file = ReadPoints(item, global);
    }
    catch (const CommandError& failure)
    {
      throw CommandError(failure.Code, option + ": " + failure.what());
    }
    // A Family array of another length than the points is not theirs; other values: both.
    vtkDataArray* fileFamily = file->GetPointData()->GetArray(names::Family);
    fileFamily = fileFamily && fileFamily->GetNumberOfTuples() == file->GetNumberOfPoints()
                   ? fileFamily
                   : nullptr;
    for (vtkIdType i = 0; i < file->GetNumberOfPoints(); ++i)
    {
      points->InsertNextPoint(file->GetPoint(i));
      const double value = fileFamily ? fileFamily->GetComponent(i, 0) : 0;
      family->InsertNextValue(value == 1 || value == 2 ? static_cast<int>(value) : 0);
    }
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(points);
  if (families)
  {
    result->GetPointData()->AddArray(family);
  }
  return result;
}

} // namespace cli
} // namespace pqmesh
