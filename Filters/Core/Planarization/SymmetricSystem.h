// The planarizer's sparse symmetric system: 3×3 blocks per free vertex, pattern built once.
#pragma once

#include "Planarization/PlanarityConstraints.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <vector>

namespace pqmesh
{
namespace planarization
{

/// The lower triangle of a symmetric matrix with 3×3 blocks per free vertex, in Eigen's
/// compressed column format. The pattern is built once; values are written in place.
class SymmetricSystem
{
public:
  SymmetricSystem(Index numFree, const std::vector<std::array<Index, 2>>& couplings);

  void Zero() { std::fill_n(Matrix.valuePtr(), Matrix.nonZeros(), 0.0); }

  /// H_ij += block (and H_ji += blockᵀ, implied by symmetry).
  void AddBlock(Index i, Index j, const Matrix3& block);

  void AddDiagonal(double value)
  {
    for (Index j = 0; j < 3 * NumFree; ++j)
    {
      Matrix.valuePtr()[Matrix.outerIndexPtr()[j]] += value;
    }
  }

  Eigen::SparseMatrix<double> Matrix;

private:
  Index NumFree;
  std::vector<Index> BlockOffsets, BlockRows;
};

} // namespace planarization
} // namespace pqmesh
