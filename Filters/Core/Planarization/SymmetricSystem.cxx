#include "Planarization/SymmetricSystem.h"

#include <algorithm>
#include <numeric>

namespace pqmesh
{
namespace planarization
{

SymmetricSystem::SymmetricSystem(Index numFree, const std::vector<std::array<Index, 2>>& couplings)
  : NumFree(numFree)
{
  // Block columns: the free vertices i >= j coupled to j (j itself first).
  std::vector<std::array<Index, 2>> pairs;
  pairs.reserve(couplings.size() + static_cast<std::size_t>(numFree));
  for (Index j = 0; j < numFree; ++j)
  {
    pairs.push_back({ j, j });
  }
  for (const auto& c : couplings)
  {
    pairs.push_back({ std::min(c[0], c[1]), std::max(c[0], c[1]) });
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  BlockOffsets.assign(static_cast<std::size_t>(numFree) + 1, 0);
  for (const auto& p : pairs)
  {
    ++BlockOffsets[static_cast<std::size_t>(p[0]) + 1];
  }
  std::partial_sum(BlockOffsets.begin(), BlockOffsets.end(), BlockOffsets.begin());
  BlockRows.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k)
  {
    BlockRows[k] = pairs[k][1]; // sorted by column, then row: self first
  }
  // Scalar column 3j + c holds rows 3j + c .. 3j + 2, then 3 rows per further block.
  const Index n = 3 * NumFree;
  Matrix.resize(n, n);
  std::vector<int> outer(static_cast<std::size_t>(n) + 1, 0);
  for (Index j = 0; j < NumFree; ++j)
  {
    const Index blocks = BlockOffsets[j + 1] - BlockOffsets[j];
    for (int c = 0; c < 3; ++c)
    {
      outer[3 * j + c + 1] = (3 - c) + 3 * (blocks - 1);
    }
  }
  std::partial_sum(outer.begin(), outer.end(), outer.begin());
  Matrix.resizeNonZeros(outer.back());
  std::copy(outer.begin(), outer.end(), Matrix.outerIndexPtr());
  int* inner = Matrix.innerIndexPtr();
  for (Index j = 0; j < NumFree; ++j)
  {
    for (int c = 0; c < 3; ++c)
    {
      Index at = outer[3 * j + c];
      for (int r = c; r < 3; ++r)
      {
        inner[at++] = 3 * j + r;
      }
      for (Index b = BlockOffsets[j] + 1; b < BlockOffsets[j + 1]; ++b)
      {
        for (int r = 0; r < 3; ++r)
        {
          inner[at++] = 3 * BlockRows[b] + r;
        }
      }
    }
  }
}

void SymmetricSystem::AddBlock(Index i, Index j, const Matrix3& block)
{
  if (i < j)
  {
    AddBlock(j, i, block.transpose());
    return;
  }
  double* values = Matrix.valuePtr();
  const int* outer = Matrix.outerIndexPtr();
  if (i == j)
  {
    for (int c = 0; c < 3; ++c)
    {
      for (int r = c; r < 3; ++r)
      {
        values[outer[3 * j + c] + (r - c)] += block(r, c);
      }
    }
    return;
  }
  const Index* begin = BlockRows.data() + BlockOffsets[j] + 1;
  const Index* end = BlockRows.data() + BlockOffsets[j + 1];
  const Index position = static_cast<Index>(std::lower_bound(begin, end, i) - begin);
  for (int c = 0; c < 3; ++c)
  {
    const Index at = outer[3 * j + c] + (3 - c) + 3 * position;
    for (int r = 0; r < 3; ++r)
    {
      values[at + r] += block(r, c);
    }
  }
}

} // namespace planarization
} // namespace pqmesh
