// pqmesh's index type and its limits (no Eigen: option headers and VTK-wrapped headers use it).
#pragma once

#include <cstddef>
#include <cstdint>

namespace pqmesh
{

/// Index of a vertex, face or edge. 32 bits: meshes of up to two billion elements, and half
/// the memory (and cache traffic) of 64-bit indices.
using Index = std::int32_t;

/// The most points, faces or face indices pqmesh handles (about 536 million), so that indices
/// such as 3 * face + corner never overflow Index.
inline constexpr std::size_t kMaxElements = 0x1fffffff;

/// Marks a missing element, e.g. the second face of a boundary edge.
inline constexpr Index kInvalidIndex = -1;

} // namespace pqmesh
