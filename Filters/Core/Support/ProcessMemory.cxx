#include "Support/ProcessMemory.h"

#include <cstdlib> // defines __GLIBC__ where it applies
#include <limits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace pqmesh
{

bool RetainFreedMemory()
{
#if defined(__GLIBC__)
  // No block is mapped on its own (glibc caps the mapping threshold at 32 MiB, below the
  // factorisation's blocks), and the heap is not trimmed.
  const bool unmapped = mallopt(M_MMAP_MAX, 0) == 1;
  const bool kept = mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max()) == 1;
  return unmapped && kept;
#else
  return false;
#endif
}

} // namespace pqmesh
