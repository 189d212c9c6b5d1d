// Basic types shared by every pqmesh algorithm.
#pragma once

#include "Support/Index.h"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pqmesh
{

/// A triangle as three vertex indices, counter-clockwise seen from the side its normal points to.
using Face = std::array<Index, 3>;

/// The corner (0, 1 or 2) of `face` at vertex v; 2 when v is not one of its first two corners.
inline int CornerOf(const Face& face, Index v)
{
  return face[0] == v ? 0 : (face[1] == v ? 1 : 2);
}

/// Points as the columns of a 3×N matrix: x, y, z of one point are contiguous.
using Points = Eigen::Matrix3Xd;

/// A read-only view of a contiguous range (C++17 has no std::span).
template<class T>
class Span
{
public:
  Span() = default;
  Span(const T* begin, const T* end)
    : Begin(begin)
    , End(end)
  {
  }
  const T* begin() const { return Begin; }
  const T* end() const { return End; }
  std::size_t size() const { return static_cast<std::size_t>(End - Begin); }
  bool empty() const { return Begin == End; }
  const T& operator[](std::size_t i) const { return Begin[i]; }
  const T& front() const { return *Begin; }
  const T& back() const { return *(End - 1); }

private:
  const T* Begin = nullptr;
  const T* End = nullptr;
};

/// Compressed rows (CSR): row i is Values[Offsets[i] .. Offsets[i+1]).
struct CompressedRows
{
  std::vector<Index> Offsets{ 0 };
  std::vector<Index> Values;

  std::size_t NumRows() const { return Offsets.size() - 1; }
  Span<Index> Row(Index i) const
  {
    return { Values.data() + Offsets[i], Values.data() + Offsets[i + 1] };
  }
};

} // namespace pqmesh
