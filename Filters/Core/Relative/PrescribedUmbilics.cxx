#include "Relative/PrescribedUmbilics.h"

#include "Relative/RelativeSphere.h"
#include "Support/Error.h"
#include "Support/Parallel.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace pqmesh
{
namespace
{

const double kPi = std::acos(-1.0);

/// The unknowns: every coefficient but those of degree 1 (translations), full index of each.
std::vector<int> UnknownIndices(int degree)
{
  std::vector<int> indices{ 0 };
  for (int i = 4; i < static_cast<int>(SphericalHarmonicCoefficients::Count(degree)); ++i)
  {
    indices.push_back(i);
  }
  return indices;
}

/// dν⁻¹ of each unknown's basis function in a tangent frame (t1, t2): rows Y11, Y12, Y22.
class TangentialBasis
{
public:
  TangentialBasis(int degree, const std::vector<int>& unknowns)
    : Basis(degree)
    , Unknowns(unknowns)
  {
  }
  Eigen::Matrix<double, 3, Eigen::Dynamic> At(
    const Eigen::Vector3d& n, const Eigen::Vector3d& t1, const Eigen::Vector3d& t2) const
  {
    std::vector<Eigen::Matrix3d> maps;
    Basis.Evaluate(n, maps);
    Eigen::Matrix<double, 3, Eigen::Dynamic> rows(3, static_cast<Eigen::Index>(Unknowns.size()));
    for (std::size_t k = 0; k < Unknowns.size(); ++k)
    {
      const Eigen::Matrix3d& map = maps[static_cast<std::size_t>(Unknowns[k])];
      rows.col(static_cast<Eigen::Index>(k)) << t1.dot(map * t1), t1.dot(map * t2),
        t2.dot(map * t2);
    }
    return rows;
  }

private:
  SphericalHarmonicBasis Basis;
  std::vector<int> Unknowns;
};

void CheckTarget(const UmbilicTarget& target, std::size_t i)
{
  const bool finite = target.Normal.allFinite() && target.Curvatures.allFinite() &&
                      target.Direction1.allFinite() && target.Direction2.allFinite();
  const double tolerance = 1e-6;
  if (!finite || std::abs(target.Normal.norm() - 1) > tolerance ||
      std::abs(target.Direction1.norm() - 1) > tolerance ||
      std::abs(target.Direction2.norm() - 1) > tolerance ||
      std::abs(target.Direction1.dot(target.Direction2)) > tolerance ||
      std::abs(target.Direction1.dot(target.Normal)) > tolerance ||
      std::abs(target.Direction2.dot(target.Normal)) > tolerance)
  {
    throw InputError("prescribed umbilic " + std::to_string(i) +
                     ": the normal and principal directions must be finite, unit and orthogonal");
  }
}

/// The smallest eigenvalue of [[a, b], [b, e]] (smoothed by ε where it is umbilic) and its
/// gradient with respect to (a, b, e).
double SmallestEigenvalue(double a, double b, double e, double epsilon, Eigen::Vector3d& gradient)
{
  const double half = (a - e) / 2;
  const double r = std::sqrt(half * half + b * b + epsilon * epsilon);
  gradient << 0.5 - half / (2 * r), -b / r, 0.5 + half / (2 * r);
  return (a + e) / 2 - r;
}

/// The margin over the samples, min_i λ_i(q + P c), smoothed as −log Σ exp(−β λ_i) / β.
class Margin
{
public:
  Margin(Eigen::VectorXd offsets, Eigen::MatrixXd slopes, double epsilon)
    : Offsets(std::move(offsets))
    , Slopes(std::move(slopes))
    , Epsilon(epsilon)
  {
  }
  Eigen::Index Samples() const { return Offsets.size() / 3; }
  /// The exact minimum over the samples.
  double Minimum(const Eigen::VectorXd& c) const
  {
    const Eigen::VectorXd y = Offsets + Slopes * c;
    double smallest = std::numeric_limits<double>::infinity();
    Eigen::Vector3d unused;
    for (Eigen::Index i = 0; i < Samples(); ++i)
    {
      smallest =
        std::min(smallest, SmallestEigenvalue(y(3 * i), y(3 * i + 1), y(3 * i + 2), 0, unused));
    }
    return smallest;
  }
  /// The smooth minimum and its gradient.
  double Smooth(const Eigen::VectorXd& c, double beta, Eigen::VectorXd& gradient) const
  {
    const Eigen::VectorXd y = Offsets + Slopes * c;
    Eigen::VectorXd values(Samples());
    Eigen::Matrix3Xd gradients(3, Samples());
    for (Eigen::Index i = 0; i < Samples(); ++i)
    {
      Eigen::Vector3d g;
      values(i) = SmallestEigenvalue(y(3 * i), y(3 * i + 1), y(3 * i + 2), Epsilon, g);
      gradients.col(i) = g;
    }
    const double lowest = values.minCoeff();
    const Eigen::VectorXd weights = (-beta * (values.array() - lowest)).exp().matrix();
    const double total = weights.sum();
    Eigen::VectorXd dy(3 * Samples());
    for (Eigen::Index i = 0; i < Samples(); ++i)
    {
      dy.segment<3>(3 * i) = gradients.col(i) * (weights(i) / total);
    }
    gradient = Slopes.transpose() * dy;
    return lowest - std::log(total) / beta;
  }

private:
  Eigen::VectorXd Offsets;
  Eigen::MatrixXd Slopes;
  double Epsilon;
};

/// Maximises the smooth margin by BFGS with a backtracking line search.
void Maximise(const Margin& margin, double beta, int iterations, Eigen::VectorXd& c)
{
  const Eigen::Index d = c.size();
  if (d == 0)
  {
    return;
  }
  Eigen::MatrixXd inverse = Eigen::MatrixXd::Identity(d, d);
  Eigen::VectorXd gradient;
  double value = margin.Smooth(c, beta, gradient);
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    const Eigen::VectorXd direction = inverse * gradient; // ascent
    const double slope = gradient.dot(direction);
    if (!(slope > 1e-18))
    {
      break;
    }
    double step = 1;
    Eigen::VectorXd next, nextGradient;
    double nextValue = value;
    bool accepted = false;
    for (int halving = 0; halving < 50; ++halving, step *= 0.5)
    {
      next = c + step * direction;
      nextValue = margin.Smooth(next, beta, nextGradient);
      if (nextValue >= value + 1e-4 * step * slope)
      {
        accepted = true;
        break;
      }
    }
    if (!accepted)
    {
      break;
    }
    // BFGS on −F: s = step, y = −(∇F_next − ∇F).
    const Eigen::VectorXd s = next - c;
    const Eigen::VectorXd y = gradient - nextGradient;
    const double sy = s.dot(y);
    if (sy > 1e-16 * s.norm() * y.norm())
    {
      const Eigen::VectorXd hy = inverse * y;
      inverse += ((sy + y.dot(hy)) / (sy * sy)) * (s * s.transpose()) -
                 (hy * s.transpose() + s * hy.transpose()) / sy;
    }
    const double change = nextValue - value;
    c = next;
    gradient = nextGradient;
    value = nextValue;
    if (change < 1e-10 * (1 + std::abs(value)))
    {
      break;
    }
  }
}

} // namespace

UmbilicTarget UmbilicTargetAt(const TriangleMesh& mesh, const CurvatureField& field,
  const PointIndex& vertices, const Eigen::Vector3d& p, double* distance)
{
  const Index nearest = vertices.Nearest(p).Id;
  if (nearest == kInvalidIndex)
  {
    throw InputError("the surface has no vertices");
  }
  Eigen::Vector3d weights = Eigen::Vector3d::UnitX();
  Face corners = { nearest, nearest, nearest };
  Eigen::Vector3d projection = mesh.Point(nearest);
  for (const Index f : mesh.VertexFaces(nearest))
  {
    const Face& face = mesh.GetFace(f);
    const Eigen::Vector3d a = mesh.Point(face[0]), b = mesh.Point(face[1]), c = mesh.Point(face[2]);
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    const double area2 = normal.squaredNorm();
    if (!(area2 > 0))
    {
      continue;
    }
    const Eigen::Vector3d q = p - normal * (normal.dot(p - a) / area2);
    const Eigen::Vector3d lambda((b - q).cross(c - q).dot(normal) / area2,
      (c - q).cross(a - q).dot(normal) / area2, (a - q).cross(b - q).dot(normal) / area2);
    if (lambda.minCoeff() >= -1e-9)
    {
      weights = lambda;
      corners = face;
      projection = q;
      break;
    }
  }
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i)
  {
    const Index v = corners[static_cast<std::size_t>(i)];
    n += weights(i) * field.Normals.col(v);
    tensor += weights(i) * field.Tensor(v);
  }
  n.normalize();
  const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  Eigen::Matrix<double, 3, 2> frame;
  frame << t1, t2;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(frame.transpose() * tensor * frame);
  UmbilicTarget target;
  target.Normal = n;
  target.Curvatures << eigen.eigenvalues()(1), eigen.eigenvalues()(0);
  target.Direction1 = (frame * eigen.eigenvectors().col(1)).normalized();
  target.Direction2 = n.cross(target.Direction1);
  if (distance)
  {
    *distance = (p - projection).norm();
  }
  return target;
}

UmbilicPrescriptionResult PrescribeUmbilics(
  const std::vector<UmbilicTarget>& targets, const UmbilicPrescriptionOptions& options)
{
  if (options.Degree < 2 || options.Degree > kMaxPrescribedDegree)
  {
    throw InputError("the degree of a prescribed relative sphere must be 2 to " +
                     std::to_string(kMaxPrescribedDegree));
  }
  if (!(options.Radius > 0) || !std::isfinite(options.Radius))
  {
    throw InputError("the prescribed relative sphere's radius must be positive and finite");
  }
  if (options.Samples < 100 || options.Samples > 1000000 || options.MaximumIterations < 1)
  {
    throw InputError("prescribing umbilics needs 100 to 1,000,000 samples and an iteration");
  }
  for (std::size_t i = 0; i < targets.size(); ++i)
  {
    CheckTarget(targets[i], i);
  }
  const int degree = options.Degree;
  const std::vector<int> unknowns = UnknownIndices(degree);
  const Eigen::Index count = static_cast<Eigen::Index>(unknowns.size());
  const TangentialBasis basis(degree, unknowns);

  // A h = 0: Y12 = 0 and (k1 Y11 − k2 Y22) / (|k1| + |k2|) = 0 at each point that is not flat.
  std::vector<Eigen::RowVectorXd> rows;
  for (const UmbilicTarget& target : targets)
  {
    const double scale = std::abs(target.Curvatures(0)) + std::abs(target.Curvatures(1));
    if (!(scale > 0))
    {
      continue; // a flat point: dn = 0, umbilic for every R
    }
    const Eigen::Matrix<double, 3, Eigen::Dynamic> y =
      basis.At(target.Normal, target.Direction1, target.Direction2);
    rows.push_back(y.row(1));
    rows.push_back((target.Curvatures(0) * y.row(0) - target.Curvatures(1) * y.row(2)) / scale);
  }
  UmbilicPrescriptionResult result;
  result.Equations = static_cast<int>(rows.size());
  Eigen::MatrixXd a(static_cast<Eigen::Index>(rows.size()), count);
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    a.row(static_cast<Eigen::Index>(i)) = rows[i];
  }
  Eigen::MatrixXd kernel;
  if (rows.empty())
  {
    kernel = Eigen::MatrixXd::Identity(count, count);
  }
  else
  {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
    const Eigen::VectorXd& sigma = svd.singularValues();
    result.Rank = static_cast<int>((sigma.array() > 1e-10 * sigma(0)).count());
    kernel = svd.matrixV().rightCols(count - result.Rank);
  }
  // The mean radius fixed: h = h0 + B c with h0's h_0^0 = r √(4π) and B's h_0^0 = 0.
  const Eigen::RowVectorXd meanRow = kernel.row(0);
  if (kernel.cols() == 0 || meanRow.norm() < 1e-12)
  {
    throw NumericalError("no support function of degree " + std::to_string(degree) +
                         " makes these " + std::to_string(targets.size()) +
                         " points relative umbilics (raise the degree)");
  }
  const double mean = options.Radius * std::sqrt(4 * kPi);
  const Eigen::VectorXd h0 = kernel * (meanRow.transpose() * (mean / meanRow.squaredNorm()));
  Eigen::MatrixXd free;
  {
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(meanRow.transpose());
    const Eigen::MatrixXd q =
      qr.householderQ() * Eigen::MatrixXd::Identity(meanRow.size(), meanRow.size());
    free = kernel * q.rightCols(meanRow.size() - 1);
  }

  // The margin at the samples, linear in c per sample: q_i + P_i c.
  const Index samples = options.Samples;
  Eigen::VectorXd offsets(3 * samples);
  Eigen::MatrixXd slopes(3 * samples, free.cols());
  ParallelFor(
    samples,
    [&](Index begin, Index end)
    {
      for (Index i = begin; i < end; ++i)
      {
        const Eigen::Vector3d n =
          FibonacciSphereNormal(static_cast<std::size_t>(i), static_cast<std::size_t>(samples));
        const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
        const Eigen::Matrix<double, 3, Eigen::Dynamic> y = basis.At(n, t1, t2);
        offsets.segment<3>(3 * i) = y * h0;
        slopes.middleRows<3>(3 * i) = y * free;
      }
    },
    8);
  const Margin margin(std::move(offsets), std::move(slopes), 1e-6 * options.Radius);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(free.cols());
  result.MinimumNormRadius = margin.Minimum(c);
  for (const double sharpness : { 10.0, 100.0, 1000.0, 10000.0 })
  {
    Maximise(margin, sharpness / options.Radius, options.MaximumIterations, c);
  }

  const Eigen::VectorXd h = h0 + free * c;
  result.Coefficients = SphericalHarmonicCoefficients(degree);
  result.Kernel = Eigen::MatrixXd::Zero(
    static_cast<Eigen::Index>(SphericalHarmonicCoefficients::Count(degree)), free.cols());
  for (Eigen::Index k = 0; k < count; ++k)
  {
    result.Coefficients.Values(unknowns[static_cast<std::size_t>(k)]) = h(k);
    result.Kernel.row(unknowns[static_cast<std::size_t>(k)]) = free.row(k);
  }
  result.Residual = rows.empty() ? 0 : (a * h).cwiseAbs().maxCoeff() / h.norm();
  const RelativeSphereSurvey survey =
    SurveyRelativeSphere(*RelativeSphere::SphericalHarmonics(result.Coefficients), 20000);
  result.MinimumRadius = survey.MinimumRadius;
  result.MinimumRadiusNormal = survey.MinimumRadiusNormal;
  return result;
}

SurfacePrescription PrescribeUmbilicsAt(const TriangleMesh& mesh, const CurvatureField& field,
  const std::vector<Eigen::Vector3d>& points, const UmbilicPrescriptionOptions& options)
{
  if (points.empty())
  {
    throw InputError("no points to prescribe");
  }
  const PointIndex index(mesh.GetPoints());
  SurfacePrescription prescription;
  std::vector<UmbilicTarget> targets;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (!points[i].allFinite())
    {
      throw InputError(
        "point " + std::to_string(i) + " has a coordinate that is not a finite number");
    }
    double distance = 0;
    targets.push_back(UmbilicTargetAt(mesh, field, index, points[i], &distance));
    prescription.Distances.push_back(distance);
  }
  prescription.Result = PrescribeUmbilics(targets, options);
  const UmbilicPrescriptionResult& result = prescription.Result;
  if (!result.Convex())
  {
    const Eigen::Vector3d& n = result.MinimumRadiusNormal;
    std::ostringstream message;
    message << "no strictly convex relative sphere of degree " << options.Degree
            << " was found that makes "
            << (targets.size() == 1
                   ? std::string("this point a relative umbilic")
                   : "these " + std::to_string(targets.size()) + " points relative umbilics")
            << ": the best has principal radius " << result.MinimumRadius << " at the normal ("
            << n.x() << ", " << n.y() << ", " << n.z()
            << "); raise the degree, or move the points (a saddle point can never be one)";
    throw NumericalError(message.str());
  }
  std::ostringstream summary;
  summary << targets.size() << " prescribed umbilic" << (targets.size() == 1 ? "" : "s")
          << " at degree " << options.Degree << ": " << result.Kernel.cols()
          << " free directions, smallest principal radius " << std::setprecision(4)
          << result.MinimumNormRadius << " (minimum-norm solution) raised to "
          << result.MinimumRadius << " (mean radius 1), residual " << result.Residual;
  prescription.Summary = summary.str();
  return prescription;
}

} // namespace pqmesh
