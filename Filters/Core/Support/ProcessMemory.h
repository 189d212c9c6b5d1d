// ProcessMemory: how the process's allocator treats large freed blocks.
//
// Stage 6 factorises a sparse system every iteration, and CHOLMOD allocates its workspace
// afresh each time: blocks above glibc's mapping threshold, which glibc maps and unmaps with
// the system. On this machine the page faults of mapping them again cost about a sixth of a
// 100k-quad planarization (planarization.md). Programs that run such stages (the pqmesh
// command line, the benchmarks) keep freed blocks for reuse instead.
#pragma once

namespace pqmesh
{

/// Asks the C library's allocator to serve every block from its heap and to keep freed memory
/// (up to 2 GiB) for reuse rather than return it to the system. Process-wide and permanent:
/// for programs to call, not libraries. Without glibc it does nothing and returns false.
bool RetainFreedMemory();

} // namespace pqmesh
