#include "Fields/SmoothLineField.h"

#include "Curvature/FacePlaneTensors.h"
#include "Fields/SpectralSolvers.h"
#include "Support/Error.h"
#include "Umbilics/UmbilicDetection.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

namespace pqmesh
{

namespace
{

using Complex = std::complex<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;
/// Adds the complex entry c at (row, column) of a Hermitian matrix to the triplets of its real
/// form (2 × 2 blocks [[Re, −Im], [Im, Re]]).
void AddComplex(Triplets& triplets, Index row, Index column, Complex c)
{
  triplets.emplace_back(2 * row, 2 * column, c.real());
  triplets.emplace_back(2 * row, 2 * column + 1, -c.imag());
  triplets.emplace_back(2 * row + 1, 2 * column, c.imag());
  triplets.emplace_back(2 * row + 1, 2 * column + 1, c.real());
}

/// The angle of `vector` projected onto the tangent plane of frame (t1, t2).
double AngleIn(const Eigen::Vector3d& vector, const Eigen::Vector3d& t1, const Eigen::Vector3d& t2)
{
  return std::atan2(vector.dot(t2), vector.dot(t1));
}

/// The energy's real form A (Hermitian z^H A z written for 2 real unknowns per vertex) and the
/// lumped mass M over the vertices of a face, with each vertex's tangent frame.
struct LineFieldSystem
{
  std::vector<Index> Unknown; ///< per vertex: its unknown, kInvalidIndex for no face
  Index NumUnknowns = 0;
  Points T1, T2;
  Eigen::VectorXd Area; ///< lumped, per unknown
  SparseMatrix A, M;
};

LineFieldSystem BuildLineFieldSystem(const TriangleMesh& mesh, const Points& normals, int symmetry)
{
  const Index n = mesh.NumVertices();
  if (normals.cols() != n)
  {
    throw InputError("smooth line field: " + std::to_string(normals.cols()) + " normals for " +
                     std::to_string(n) + " vertices");
  }
  if (n == 0 || mesh.NumFaces() == 0)
  {
    throw InputError("smooth line field: the mesh has no faces");
  }
  if (n > (std::numeric_limits<Index>::max() / 32))
  {
    throw InputError("smooth line field: the mesh has too many vertices for 32-bit sparse indices");
  }
  // Vertices of no face (the validator only warns of them) are left out of the system.
  LineFieldSystem system;
  std::vector<Index>& unknown = system.Unknown;
  unknown.assign(static_cast<std::size_t>(n), kInvalidIndex);
  Index m = 0;
  for (Index v = 0; v < n; ++v)
  {
    if (mesh.IsReferenced(v))
    {
      if (!normals.col(v).allFinite() || normals.col(v).norm() == 0)
      {
        throw InputError("smooth line field: vertex " + std::to_string(v) +
                         " has a normal that is zero or not finite");
      }
      unknown[static_cast<std::size_t>(v)] = m++;
    }
  }

  system.NumUnknowns = m;
  // Tangent frames, lumped areas.
  Points& t1 = system.T1;
  Points& t2 = system.T2;
  t1.resize(3, n);
  t2.resize(3, n);
  for (Index v = 0; v < n; ++v)
  {
    Eigen::Vector3d a, b;
    const Eigen::Vector3d normal = normals.col(v);
    TangentFrame(unknown[static_cast<std::size_t>(v)] != kInvalidIndex ? normal.normalized()
                                                                       : Eigen::Vector3d::UnitZ(),
      a, b);
    t1.col(v) = a;
    t2.col(v) = b;
  }
  Eigen::VectorXd& area = system.Area;
  area = Eigen::VectorXd::Zero(m);
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    for (const Index v : mesh.GetFace(f))
    {
      area(unknown[static_cast<std::size_t>(v)]) += mesh.FaceArea(f) / 3;
    }
  }

  // The energy's real form A and the mass M.
  Triplets energy;
  energy.reserve(16 * static_cast<std::size_t>(mesh.NumEdges()));
  for (Index e = 0; e < mesh.NumEdges(); ++e)
  {
    const EdgeRecord& edge = mesh.GetEdge(e);
    const Index i = edge.Vertices[0];
    const Index j = edge.Vertices[1];
    double w = EdgeCotangentWeight(mesh, e);
    // Negative weights (an obtuse-angled, noisy mesh) would make the energy indefinite, with no
    // smallest field to find: clamped, A is a sum of positive semi-definite terms.
    w = std::max(w, 0.0);
    const Eigen::Vector3d direction = mesh.Point(j) - mesh.Point(i);
    const double turn =
      AngleIn(direction, t1.col(j), t2.col(j)) - AngleIn(direction, t1.col(i), t2.col(i));
    const Complex r = std::polar(1.0, symmetry * turn); // i's line carried to j
    const Index a = unknown[static_cast<std::size_t>(i)];
    const Index b = unknown[static_cast<std::size_t>(j)];
    AddComplex(energy, a, a, w);
    AddComplex(energy, b, b, w);
    AddComplex(energy, b, a, -w * r);
    AddComplex(energy, a, b, -w * std::conj(r));
  }
  SparseMatrix& A = system.A;
  A.resize(2 * m, 2 * m);
  A.setFromTriplets(energy.begin(), energy.end());
  SparseMatrix& M = system.M;
  M.resize(2 * m, 2 * m);
  {
    Triplets mass;
    for (Index k = 0; k < m; ++k)
    {
      mass.emplace_back(2 * k, 2 * k, area(k));
      mass.emplace_back(2 * k + 1, 2 * k + 1, area(k));
    }
    M.setFromTriplets(mass.begin(), mass.end());
  }

  return system;
}

} // namespace

LineFieldGuide PrincipalDirectionGuide(const CurvatureField& field, double floor)
{
  LineFieldGuide guide;
  guide.Directions = field.Directions1;
  guide.Weights.assign(static_cast<std::size_t>(field.NumVertices()), 0.0);
  for (Index v = 0; v < field.NumVertices(); ++v)
  {
    const double k1 = field.Curvatures(0, v);
    const double k2 = field.Curvatures(1, v);
    const double scale = std::abs(k1) + std::abs(k2) + std::max(floor, 0.0);
    guide.Weights[static_cast<std::size_t>(v)] =
      field.Valid[static_cast<std::size_t>(v)] && scale > 0 ? std::abs(k1 - k2) / scale : 0.0;
  }
  return guide;
}

SmoothLineFieldResult ComputeSmoothLineField(const TriangleMesh& mesh, const Points& normals,
  const LineFieldGuide& guide, const SmoothLineFieldOptions& options)
{
  const Index n = mesh.NumVertices();
  if (!(options.Alignment >= 0) || !std::isfinite(options.Alignment))
  {
    throw InputError("smooth line field: the alignment weight must be a number >= 0");
  }
  if (options.Symmetry != 2 && options.Symmetry != 4)
  {
    throw InputError("smooth line field: the symmetry must be 2 (lines) or 4 (crosses), not " +
                     std::to_string(options.Symmetry));
  }
  if (options.KrylovDimension < 4 || options.MaximumIterations < 1 || !(options.Tolerance > 0))
  {
    throw InputError("smooth line field: Krylov dimension >= 4, iterations >= 1, tolerance > 0");
  }
  const bool aligned = options.Alignment > 0;
  const bool guided = guide.Directions.cols() > 0 || !guide.Weights.empty();
  if ((guided || (aligned && !options.AlignToBoundary)) &&
      (guide.Directions.cols() != n || static_cast<Index>(guide.Weights.size()) != n))
  {
    throw InputError("smooth line field: the guide must have a direction and a weight per vertex");
  }
  const LineFieldSystem system = BuildLineFieldSystem(mesh, normals, options.Symmetry);
  const Index m = system.NumUnknowns;
  const std::vector<Index>& unknown = system.Unknown;
  const Points& t1 = system.T1;
  const Points& t2 = system.T2;
  const Eigen::VectorXd& area = system.Area;
  const SparseMatrix& A = system.A;
  const SparseMatrix& M = system.M;

  SmoothLineFieldResult result;
  Eigen::VectorXd z(2 * m);
  if (!aligned)
  {
    // The eigenvalues nearest a shift just below 0 (A is positive semi-definite), the smallest
    // first.
    const double scale = A.diagonal().maxCoeff() / std::max(area.maxCoeff(), 1e-300);
    ShiftInvertOperator op(A, M, "smooth line field");
    Spectra::SparseSymMatProd<double> massProduct(M);
    const int ncv = std::min<int>(options.KrylovDimension, static_cast<int>(2 * m));
    Spectra::SymGEigsShiftSolver<ShiftInvertOperator, Spectra::SparseSymMatProd<double>,
      Spectra::GEigsMode::ShiftInvert>
      solver(op, massProduct, std::min(2, ncv - 1), ncv, -1e-6 * scale);
    solver.init();
    solver.compute(Spectra::SortRule::LargestMagn, options.MaximumIterations, options.Tolerance,
      Spectra::SortRule::SmallestAlge);
    if (solver.info() != Spectra::CompInfo::Successful)
    {
      throw NumericalError("smooth line field: the eigen solver did not converge in " +
                           std::to_string(options.MaximumIterations) + " restarts");
    }
    result.Iterations = static_cast<int>(solver.num_iterations());
    result.SmallestEigenvalue = solver.eigenvalues()(0);
    z = solver.eigenvectors().col(0);
  }
  else
  {
    // The pull: t w_i M_i |z_i − e^{2iθ_i}|², θ_i the guide's angle in the vertex's frame and
    // w_i its weight (a weak direction pulls weakly; boundary vertices with weight 1).
    const double h = mesh.MeanEdgeLength();
    const double t = options.Alignment / (h * h);
    Eigen::VectorXd weight = Eigen::VectorXd::Zero(m);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(2 * m);
    const auto pull = [&](Index v, double w, const Eigen::Vector3d& d)
    {
      const Index k = unknown[static_cast<std::size_t>(v)];
      if (k == kInvalidIndex || !(w > 0) || !std::isfinite(w) || !d.allFinite())
      {
        return;
      }
      const double angle = AngleIn(d, t1.col(v), t2.col(v));
      if (std::abs(d.dot(t1.col(v))) + std::abs(d.dot(t2.col(v))) == 0)
      {
        return; // along the normal: no direction in the tangent plane
      }
      const Complex c = std::polar(1.0, options.Symmetry * angle);
      weight(k) = w;
      q(2 * k) = c.real();
      q(2 * k + 1) = c.imag();
    };
    for (Index v = 0; guided && v < n; ++v)
    {
      pull(v, guide.Weights[static_cast<std::size_t>(v)], guide.Directions.col(v));
    }
    if (options.AlignToBoundary)
    {
      for (const std::vector<Index>& loop : mesh.BoundaryLoops())
      {
        for (std::size_t k = 0; k < loop.size(); ++k)
        {
          pull(loop[k], 1.0,
            mesh.Point(loop[(k + 1) % loop.size()]) -
              mesh.Point(loop[(k + loop.size() - 1) % loop.size()]));
        }
      }
    }
    Triplets pulls;
    for (Index k = 0; k < m; ++k)
    {
      pulls.emplace_back(2 * k, 2 * k, t * weight(k) * area(k));
      pulls.emplace_back(2 * k + 1, 2 * k + 1, t * weight(k) * area(k));
    }
    SparseMatrix P(2 * m, 2 * m);
    P.setFromTriplets(pulls.begin(), pulls.end());
    SparseCholesky solver;
    solver.compute(A + P);
    if (solver.info() != Eigen::Success)
    {
      throw NumericalError("smooth line field: the aligned system cannot be factorised");
    }
    z = solver.solve(P * q);
    if (solver.info() != Eigen::Success || !z.allFinite() || z.squaredNorm() == 0)
    {
      throw NumericalError("smooth line field: the aligned system has no usable solution (is "
                           "the guide's weight 0 everywhere?)");
    }
  }

  const double norm = z.dot(M * z);
  result.Energy = norm > 0 ? z.dot(A * z) / norm : 0.0;
  const double rms = std::sqrt(norm / std::max(area.sum(), 1e-300));
  result.Directions.resize(3, n);
  result.Magnitudes.resize(static_cast<std::size_t>(n));
  for (Index v = 0; v < n; ++v)
  {
    const Index k = unknown[static_cast<std::size_t>(v)];
    const Complex c = k == kInvalidIndex ? Complex(0, 0) : Complex(z(2 * k), z(2 * k + 1));
    const double phi = std::arg(c) / options.Symmetry;
    result.Directions.col(v) = std::cos(phi) * t1.col(v) + std::sin(phi) * t2.col(v);
    result.Magnitudes[static_cast<std::size_t>(v)] = rms > 0 ? std::abs(c) / rms : 0.0;
  }

  if (options.Symmetry != 2)
  {
    return result; // a cross field's singularities: FrameFieldTopology.h
  }
  // Singularities: stage 3's line-field index of a field that is anisotropic everywhere.
  Eigen::Matrix2Xd curvatures(2, n);
  curvatures.row(0).setOnes();
  curvatures.row(1).setZero();
  Points second(3, n);
  Points unitNormals(3, n);
  std::vector<std::uint8_t> valid(static_cast<std::size_t>(n), 0);
  for (Index v = 0; v < n; ++v)
  {
    unitNormals.col(v) = t1.col(v).cross(t2.col(v));
    second.col(v) = unitNormals.col(v).cross(result.Directions.col(v));
    valid[static_cast<std::size_t>(v)] = unknown[static_cast<std::size_t>(v)] != kInvalidIndex;
  }
  const PrincipalFieldView view{ unitNormals, curvatures, result.Directions, second, valid, 1.0 };
  const std::vector<double> indices = FaceLineFieldIndices(mesh, view);
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    result.NumSkippedFaces += !CornersAgreeWithFace(mesh, view, f);
    const double index = indices[static_cast<std::size_t>(f)];
    if (std::abs(index) > 0.25)
    {
      result.SingularFaces.push_back(f);
      result.SingularIndices.push_back(index);
      result.IndexSum += index;
    }
  }
  return result;
}

double LineFieldEnergy(const TriangleMesh& mesh, const Points& normals, const Points& directions)
{
  if (directions.cols() != mesh.NumVertices())
  {
    throw InputError("line field energy: " + std::to_string(directions.cols()) +
                     " directions for " + std::to_string(mesh.NumVertices()) + " vertices");
  }
  const LineFieldSystem system = BuildLineFieldSystem(mesh, normals, 2);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(2 * system.NumUnknowns);
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Index k = system.Unknown[static_cast<std::size_t>(v)];
    const Eigen::Vector3d d = directions.col(v);
    if (k == kInvalidIndex || !d.allFinite())
    {
      continue;
    }
    const Complex c = std::polar(1.0, 2 * AngleIn(d, system.T1.col(v), system.T2.col(v)));
    z(2 * k) = c.real();
    z(2 * k + 1) = c.imag();
  }
  const double norm = z.dot(system.M * z);
  return norm > 0 ? z.dot(system.A * z) / norm : 0.0;
}

} // namespace pqmesh
