#include "Relative/SphericalHarmonicsFile.h"

#include "IO/InputFile.h"
#include "Support/AtomicFile.h"
#include "Support/Error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

namespace pqmesh
{
namespace
{

const char* const kFormat = "pqmesh-spherical-harmonics";
const char* const kConvention =
  "real, orthonormal, no Condon-Shortley phase; Y_l^m = C P_l^m(cos t) cos(m p) for m >= 0, "
  "C P_l^|m|(cos t) sin(|m| p) for m < 0; n = (sin t cos p, sin t sin p, cos t); coefficient "
  "of (l, m) at index l(l+1)+m";

} // namespace

SphericalHarmonicCoefficients ReadSphericalHarmonics(const std::string& path)
{
  std::ifstream in = OpenInputFile(path);
  return ReadSphericalHarmonics(in, path);
}

SphericalHarmonicCoefficients ReadSphericalHarmonics(std::istream& in, const std::string& path)
{
  nlohmann::json document;
  try
  {
    document = nlohmann::json::parse(in);
  }
  catch (const nlohmann::json::exception& error)
  {
    throw FileError(path, std::string("not a JSON file (") + error.what() + ")");
  }
  if (!document.is_object() || !document.contains("format") || document["format"] != kFormat)
  {
    throw FileError(
      path, std::string("not a spherical-harmonics file (\"format\" must be \"") + kFormat + "\")");
  }
  if (!document.contains("version") || document["version"] != 1)
  {
    throw FileError(path, "unsupported version (this pqmesh reads version 1)");
  }
  const nlohmann::json& degreeValue = document.contains("degree") ? document["degree"] : nullptr;
  if (!degreeValue.is_number_integer() || degreeValue.get<long long>() < 0 ||
      degreeValue.get<long long>() > SphericalHarmonicCoefficients::kMaxDegree)
  {
    throw FileError(path, "\"degree\" must be an integer from 0 to " +
                            std::to_string(SphericalHarmonicCoefficients::kMaxDegree));
  }
  const int degree = degreeValue.get<int>();
  const nlohmann::json& values =
    document.contains("coefficients") ? document["coefficients"] : nullptr;
  const std::size_t expected = SphericalHarmonicCoefficients::Count(degree);
  if (!values.is_array() || values.size() != expected)
  {
    throw FileError(path, "\"coefficients\" must be an array of (degree + 1)² = " +
                            std::to_string(expected) + " numbers");
  }
  SphericalHarmonicCoefficients coefficients(degree);
  for (std::size_t i = 0; i < expected; ++i)
  {
    if (!values[i].is_number() || !std::isfinite(values[i].get<double>()))
    {
      throw FileError(path, "coefficient " + std::to_string(i) + " is not a finite number");
    }
    coefficients.Values(static_cast<Eigen::Index>(i)) = values[i].get<double>();
  }
  return coefficients;
}

void WriteSphericalHarmonics(
  const std::string& path, const SphericalHarmonicCoefficients& coefficients)
{
  nlohmann::json document;
  document["format"] = kFormat;
  document["version"] = 1;
  document["convention"] = kConvention;
  document["degree"] = coefficients.Degree();
  nlohmann::json values = nlohmann::json::array();
  for (Eigen::Index i = 0; i < coefficients.Values.size(); ++i)
  {
    values.push_back(coefficients.Values(i));
  }
  document["coefficients"] = std::move(values);
  WriteFileAtomically(path, document.dump(1) + "\n");
}

} // namespace pqmesh
