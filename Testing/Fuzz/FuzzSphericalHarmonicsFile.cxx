// libFuzzer target: the spherical-harmonics JSON reader on arbitrary bytes. Either
// coefficients of a supported degree, all finite, or a FileError naming the defect.
#include "Relative/SphericalHarmonicsFile.h"
#include "Support/Error.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try
  {
    const pqmesh::SphericalHarmonicCoefficients c = pqmesh::ReadSphericalHarmonics(in, "fuzz.json");
    if (c.Degree() < 0 || c.Degree() > pqmesh::SphericalHarmonicCoefficients::kMaxDegree ||
        !c.Values.allFinite())
    {
      __builtin_trap();
    }
  }
  catch (const pqmesh::InputError&)
  {
  }
  return 0;
}
