// libFuzzer target: the structural check of legacy .vtk files (IO/LegacyVtkCheck.h) on arbitrary
// bytes. It must return or throw FileError, never crash, hang or allocate by a count it read.
#include "IO/LegacyVtkCheck.h"
#include "Support/Error.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try
  {
    pqmesh::CheckLegacyVtk(in, "fuzz.vtk", size);
  }
  catch (const pqmesh::FileError&)
  {
  }
  return 0;
}
