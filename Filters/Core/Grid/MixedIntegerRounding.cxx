#include "Grid/MixedIntegerRounding.h"

#include "Fields/SpectralSolvers.h"
#include "Support/Error.h"

#include <Eigen/Dense>

#include <cmath>
#include <string>

namespace pqmesh
{

namespace
{

double Energy(const SparseMatrix& k, const Eigen::VectorXd& b, const Eigen::VectorXd& y)
{
  const Eigen::VectorXd ky = k.selfadjointView<Eigen::Lower>() * y;
  return 0.5 * y.dot(ky) - b.dot(y);
}

// The minimiser of ½ zᵀ S z − rᵀ z with the unknowns in `fixed` held at z's values.
Eigen::VectorXd SolveFree(const Eigen::MatrixXd& s, const Eigen::VectorXd& r,
  const std::vector<char>& fixed, Eigen::VectorXd z)
{
  std::vector<Eigen::Index> free;
  for (Eigen::Index i = 0; i < s.rows(); ++i)
  {
    if (!fixed[i])
    {
      free.push_back(i);
    }
  }
  if (free.empty())
  {
    return z;
  }
  const Eigen::Index m = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd a(m, m);
  Eigen::VectorXd rhs(m);
  for (Eigen::Index i = 0; i < m; ++i)
  {
    rhs(i) = r(free[i]);
    for (Eigen::Index j = 0; j < s.cols(); ++j)
    {
      if (fixed[j])
      {
        rhs(i) -= s(free[i], j) * z(j);
      }
    }
    for (Eigen::Index j = 0; j < m; ++j)
    {
      a(i, j) = s(free[i], free[j]);
    }
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(a);
  if (llt.info() != Eigen::Success)
  {
    throw NumericalError("mixed-integer rounding: the reduced system is not positive definite");
  }
  const Eigen::VectorXd solution = llt.solve(rhs);
  for (Eigen::Index i = 0; i < m; ++i)
  {
    z(free[i]) = solution(i);
  }
  return z;
}

} // namespace

MixedIntegerResult SolveMixedInteger(const SparseMatrix& k, const Eigen::VectorXd& b,
  const std::vector<Index>& integers, const MixedIntegerOptions& options)
{
  const Eigen::Index n = k.rows();
  if (k.cols() != n || b.size() != n)
  {
    throw InputError("mixed-integer rounding: a " + std::to_string(k.rows()) + " × " +
                     std::to_string(k.cols()) + " system with " + std::to_string(b.size()) +
                     " right-hand sides");
  }
  // Position of each unknown in its block: continuous c or integer z.
  std::vector<Eigen::Index> position(n, -1);
  std::vector<char> isInteger(n, 0);
  for (std::size_t i = 0; i < integers.size(); ++i)
  {
    const Index u = integers[i];
    if (u < 0 || u >= n || isInteger[u])
    {
      throw InputError("mixed-integer rounding: integer unknown " + std::to_string(u) +
                       " is out of range or repeated");
    }
    isInteger[u] = 1;
    position[u] = static_cast<Eigen::Index>(i);
  }
  std::vector<Eigen::Index> continuous;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    if (!isInteger[i])
    {
      position[i] = static_cast<Eigen::Index>(continuous.size());
      continuous.push_back(i);
    }
  }
  const Eigen::Index nc = static_cast<Eigen::Index>(continuous.size());
  const Eigen::Index nz = static_cast<Eigen::Index>(integers.size());

  // The blocks K_cc (lower), K_cz and K_zz of the full symmetric K.
  std::vector<Eigen::Triplet<double>> cc, cz;
  Eigen::MatrixXd zz = Eigen::MatrixXd::Zero(nz, nz);
  for (Eigen::Index col = 0; col < n; ++col)
  {
    for (SparseMatrix::InnerIterator it(k, col); it; ++it)
    {
      const Eigen::Index row = it.row();
      if (row < col)
      {
        continue; // the lower triangle is read
      }
      const double value = it.value();
      const Eigen::Index pr = position[row], pc = position[col];
      if (!isInteger[row] && !isInteger[col])
      {
        cc.emplace_back(std::max(pr, pc), std::min(pr, pc), value);
      }
      else if (isInteger[row] && isInteger[col])
      {
        zz(pr, pc) += value;
        if (row != col)
        {
          zz(pc, pr) += value;
        }
      }
      else if (isInteger[col])
      {
        cz.emplace_back(pr, pc, value);
      }
      else
      {
        cz.emplace_back(pc, pr, value);
      }
    }
  }
  SparseMatrix kcc(nc, nc), kcz(nc, nz);
  kcc.setFromTriplets(cc.begin(), cc.end());
  kcz.setFromTriplets(cz.begin(), cz.end());
  Eigen::VectorXd bc(nc), bz(nz);
  for (Eigen::Index i = 0; i < nc; ++i)
  {
    bc(i) = b(continuous[i]);
  }
  for (Eigen::Index i = 0; i < nz; ++i)
  {
    bz(i) = b(integers[i]);
  }

  SparseCholesky factorization;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(nc);
  if (nc > 0)
  {
    factorization.compute(kcc);
    if (factorization.info() != Eigen::Success)
    {
      throw NumericalError("mixed-integer rounding: the continuous block cannot be factorised");
    }
    w = factorization.solve(bc);
  }
  // S = K_zz − K_zc K_cc⁻¹ K_cz, one back-substitution per integer unknown.
  Eigen::MatrixXd s = zz;
  for (Eigen::Index j = 0; j < nz && nc > 0; ++j)
  {
    const Eigen::VectorXd column = kcz.col(j);
    const Eigen::VectorXd x = factorization.solve(column);
    s.col(j) -= kcz.transpose() * x;
  }
  s = 0.5 * (s + s.transpose()).eval();
  const Eigen::VectorXd r =
    bz - (nc > 0 ? Eigen::VectorXd(kcz.transpose() * w) : Eigen::VectorXd::Zero(nz));

  MixedIntegerResult result;
  std::vector<char> fixed(nz, 0);
  Eigen::VectorXd z = SolveFree(s, r, fixed, Eigen::VectorXd::Zero(nz));
  const Eigen::VectorXd zContinuous = z;
  result.Steps = 1;
  for (Eigen::Index remaining = nz; options.Round && remaining > 0;)
  {
    Eigen::Index nearest = -1;
    double best = 1;
    for (Eigen::Index i = 0; i < nz; ++i)
    {
      const double distance = std::abs(z(i) - std::round(z(i)));
      if (!fixed[i] && distance < best)
      {
        best = distance;
        nearest = i;
      }
    }
    if (nearest < 0)
    {
      throw NumericalError("mixed-integer rounding: an integer unknown is not finite");
    }
    for (Eigen::Index i = 0; i < nz; ++i)
    {
      if (!fixed[i] && (i == nearest || std::abs(z(i) - std::round(z(i))) <= options.BatchDistance))
      {
        z(i) = std::round(z(i));
        fixed[i] = 1;
        --remaining;
      }
    }
    if (remaining > 0)
    {
      z = SolveFree(s, r, fixed, z);
      ++result.Steps;
    }
  }

  auto assemble = [&](const Eigen::VectorXd& zValues)
  {
    Eigen::VectorXd y(n);
    if (nc > 0)
    {
      const Eigen::VectorXd yc = factorization.solve(bc - kcz * zValues);
      for (Eigen::Index i = 0; i < nc; ++i)
      {
        y(continuous[i]) = yc(i);
      }
    }
    for (Eigen::Index i = 0; i < nz; ++i)
    {
      y(integers[i]) = zValues(i);
    }
    return y;
  };
  result.Continuous = assemble(zContinuous);
  result.Solution = options.Round ? assemble(z) : result.Continuous;
  result.ContinuousEnergy = Energy(k, b, result.Continuous);
  result.Energy = Energy(k, b, result.Solution);
  if (!result.Solution.allFinite())
  {
    throw NumericalError("mixed-integer rounding: the solution is not finite");
  }
  return result;
}

} // namespace pqmesh
