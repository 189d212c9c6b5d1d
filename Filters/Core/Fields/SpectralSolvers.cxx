#include "Fields/SpectralSolvers.h"

#include "Support/Error.h"

#include <utility>

namespace pqmesh
{

SparseCholesky::SparseCholesky()
{
  cholmod().print = 0;
  cholmod().nmethods = 1;
  cholmod().method[0].ordering = CHOLMOD_AMD;
}

ShiftInvertOperator::ShiftInvertOperator(const SparseMatrix& a, const SparseMatrix& b,
  std::string what, std::function<void(double*)> projection)
  : A(a)
  , B(b)
  , What(std::move(what))
  , Projection(std::move(projection))
{
}

void ShiftInvertOperator::set_shift(double sigma)
{
  Factorisation.compute(A - sigma * B);
  if (Factorisation.info() != Eigen::Success)
  {
    throw NumericalError(What + ": the shifted matrix cannot be factorised");
  }
}

void ShiftInvertOperator::perform_op(const double* in, double* out) const
{
  Eigen::Map<const Eigen::VectorXd> x(in, A.rows());
  Eigen::Map<Eigen::VectorXd> y(out, A.rows());
  y = Factorisation.solve(x);
  if (Projection)
  {
    Projection(out);
  }
}

double CornerCotangent(const TriangleMesh& mesh, Index f, int c)
{
  const Face& face = mesh.GetFace(f);
  const Eigen::Vector3d p = mesh.Point(face[static_cast<std::size_t>(c)]);
  const Eigen::Vector3d a = mesh.Point(face[static_cast<std::size_t>((c + 1) % 3)]) - p;
  const Eigen::Vector3d b = mesh.Point(face[static_cast<std::size_t>((c + 2) % 3)]) - p;
  const double sine = a.cross(b).norm();
  return sine > 0 ? a.dot(b) / sine : 0.0;
}

double EdgeCotangentWeight(const TriangleMesh& mesh, Index e)
{
  const EdgeRecord& edge = mesh.GetEdge(e);
  double w = 0;
  for (const Index f : edge.Faces)
  {
    if (f == kInvalidIndex)
    {
      continue;
    }
    const Face& face = mesh.GetFace(f);
    for (int c = 0; c < 3; ++c)
    {
      const Index v = face[static_cast<std::size_t>(c)];
      if (v != edge.Vertices[0] && v != edge.Vertices[1])
      {
        w += 0.5 * CornerCotangent(mesh, f, c);
      }
    }
  }
  return w;
}

} // namespace pqmesh
