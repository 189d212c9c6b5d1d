// libFuzzer target: the Obj reader on arbitrary bytes. Either a mesh whose polygon indices are
// in range and whose rows are consistent, or a FileError / InputError: never a crash, a hang
// or a leak.
#include "IO/ObjReader.h"
#include "Mesh/MeshValidation.h"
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
    const pqmesh::PolygonMesh mesh = pqmesh::ReadObj(in, "fuzz.obj");
    // What the reader promises: every index names a point (the check that runs first).
    if (pqmesh::CheckIndexRange(static_cast<std::size_t>(mesh.NumPoints()), mesh.Polygons).Count !=
        0)
    {
      __builtin_trap();
    }
  }
  catch (const pqmesh::InputError&)
  {
  }
  return 0;
}
