// What the spectral methods (SmoothLineField, ConformalParameterization) share: CHOLMOD's
// Cholesky factorisation, Spectra's shift-invert operator on it, and the cotangent weights of
// the mesh's edges.
#pragma once

#include "Mesh/TriangleMesh.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>

#include <functional>
#include <string>

namespace pqmesh
{

using SparseMatrix = Eigen::SparseMatrix<double>;

/// CHOLMOD's supernodal Cholesky (as the planarizer's): on 200k unknowns several times faster
/// than Eigen's simplicial LDLᵀ. AMD ordering; CHOLMOD prints nothing (failures are reported
/// through info()).
class SparseCholesky : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower>
{
public:
  SparseCholesky();
};

/// Spectra's operator for SymGEigsShiftSolver in GEigsMode::ShiftInvert: y = (A − σB)⁻¹ x,
/// with A − σB positive definite (σ below the spectrum). An optional projection is applied to
/// every result: with a B-orthogonal projector P (P = I − E (EᵀBE)⁻¹ EᵀB) it removes the span
/// of E from the Krylov space, deflating known eigenvectors (the constants of a Laplacian).
class ShiftInvertOperator
{
public:
  using Scalar = double;
  /// `what` names the caller in the NumericalError thrown when A − σB cannot be factorised.
  ShiftInvertOperator(const SparseMatrix& a, const SparseMatrix& b, std::string what,
    std::function<void(double*)> projection = {});
  Eigen::Index rows() const { return A.rows(); }
  Eigen::Index cols() const { return A.cols(); }
  void set_shift(double sigma);
  void perform_op(const double* in, double* out) const;

private:
  const SparseMatrix& A;
  const SparseMatrix& B;
  std::string What;
  std::function<void(double*)> Projection;
  SparseCholesky Factorisation;
};

/// cot of the angle at corner `c` of face f (opposite the edge of the other two corners); 0 for
/// a degenerate face.
double CornerCotangent(const TriangleMesh& mesh, Index f, int c);

/// The cotangent weight of edge e, ½ Σ cot of the angles opposite it in its one or two faces:
/// Σ_e w_e |u_i − u_j|² is twice the Dirichlet energy ½ ∫ |∇u|² of the piecewise linear u.
/// Negative on edges of obtuse-angled pairs of faces.
double EdgeCotangentWeight(const TriangleMesh& mesh, Index e);

} // namespace pqmesh
