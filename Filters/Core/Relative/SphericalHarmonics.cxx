#include "Relative/SphericalHarmonics.h"

#include "Relative/SphericalHarmonicRotation.h"
#include "Support/Error.h"
#include "Support/Parallel.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pqmesh
{
namespace
{

const double kPi = std::acos(-1.0);

void CheckDegree(int degree)
{
  if (degree < 0 || degree > SphericalHarmonicCoefficients::kMaxDegree)
  {
    throw InputError("spherical-harmonic degree " + std::to_string(degree) + " is outside 0 … " +
                     std::to_string(SphericalHarmonicCoefficients::kMaxDegree));
  }
}

/// The normalised P_m^m = C_m^m P_m^m at sin θ = s, from P_{m−1}^{m−1}: the factor besides s.
double DiagonalFactor(int m)
{
  // √((2m + 1) / 2m), and √2 more at m = 1, where C_l^m's 2π replaces 4π.
  return m == 1 ? std::sqrt(3.0) : std::sqrt((2.0 * m + 1) / (2.0 * m));
}

/// The three-term recurrence in l: P_l = A (x P_{l−1} − B P_{l−2}) for the normalised P_l^m.
double RecurrenceA(int l, int m)
{
  return std::sqrt((4.0 * l * l - 1) / (double(l) * l - double(m) * m));
}
double RecurrenceB(int l, int m)
{
  return std::sqrt(((l - 1.0) * (l - 1) - double(m) * m) / (4.0 * (l - 1) * (l - 1) - 1));
}
/// ∂θ P_l = (l x P_l − F P_{l−1}) / s: 5.23 with the normalisations of P_l and P_{l−1}.
double DerivativeF(int l, int m)
{
  return std::sqrt((2.0 * l + 1) * (double(l) * l - double(m) * m) / (2.0 * l - 1));
}

/// The normalised associated Legendre functions C_l^m P_l^m(x), m ≥ 0, at index l(l + 1) + m.
void NormalizedLegendre(int degree, double x, double s, std::vector<double>& values)
{
  values.assign(SphericalHarmonicCoefficients::Count(degree), 0.0);
  double diagonal = 1 / std::sqrt(4 * kPi);
  for (int m = 0; m <= degree; ++m)
  {
    if (m > 0)
    {
      diagonal *= s * DiagonalFactor(m);
    }
    double previous = 0, current = diagonal;
    values[SphericalHarmonicCoefficients::Index(m, m)] = current;
    for (int l = m + 1; l <= degree; ++l)
    {
      const double next = RecurrenceA(l, m) * (x * current - RecurrenceB(l, m) * previous);
      previous = current;
      current = next;
      values[SphericalHarmonicCoefficients::Index(l, m)] = current;
    }
  }
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton's method on P_count).
void GaussLegendre(int count, std::vector<double>& nodes, std::vector<double>& weights)
{
  nodes.resize(static_cast<std::size_t>(count));
  weights.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
  {
    double z = std::cos(kPi * (i + 0.75) / (count + 0.5));
    double derivative = 1;
    for (int iteration = 0; iteration < 100; ++iteration)
    {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= count; ++k)
      {
        const double p2 = ((2.0 * k - 1) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (count == 1)
      {
        p0 = 1;
      }
      derivative = count * (z * p1 - p0) / (z * z - 1);
      const double step = p1 / derivative;
      z -= step;
      if (std::abs(step) < 1e-16)
      {
        break;
      }
    }
    nodes[static_cast<std::size_t>(i)] = z;
    weights[static_cast<std::size_t>(i)] = 2 / ((1 - z * z) * derivative * derivative);
  }
}

/// The frame of 6.3: a normal within 45° of the z axis is evaluated as m = G n.
Eigen::Matrix3d PoleFrame()
{
  Eigen::Matrix3d frame;
  frame << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return frame;
}

} // namespace

SphericalHarmonicCoefficients::SphericalHarmonicCoefficients(int degree)
  : MaxDegree(degree)
{
  CheckDegree(degree);
  Values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(Count(degree)));
}

Eigen::VectorXd EvaluateSphericalHarmonics(int degree, const Eigen::Vector3d& n)
{
  CheckDegree(degree);
  const Eigen::Vector3d u = n.normalized();
  const double s = std::hypot(u.x(), u.y());
  const double cosPhi = s > 0 ? u.x() / s : 1, sinPhi = s > 0 ? u.y() / s : 0;
  std::vector<double> legendre;
  NormalizedLegendre(degree, u.z(), s, legendre);
  Eigen::VectorXd values(static_cast<Eigen::Index>(SphericalHarmonicCoefficients::Count(degree)));
  double cosM = 1, sinM = 0;
  for (int m = 0; m <= degree; ++m)
  {
    if (m > 0)
    {
      const double c = cosM * cosPhi - sinM * sinPhi;
      sinM = sinM * cosPhi + cosM * sinPhi;
      cosM = c;
    }
    for (int l = m; l <= degree; ++l)
    {
      const double p = legendre[SphericalHarmonicCoefficients::Index(l, m)];
      values(static_cast<Eigen::Index>(SphericalHarmonicCoefficients::Index(l, m))) = p * cosM;
      if (m > 0)
      {
        values(static_cast<Eigen::Index>(SphericalHarmonicCoefficients::Index(l, -m))) = p * sinM;
      }
    }
  }
  return values;
}

SphericalHarmonicCoefficients FitSphericalHarmonics(
  const std::function<double(const Eigen::Vector3d&)>& function, int degree, int quadratureDegree)
{
  CheckDegree(degree);
  if (quadratureDegree < 0)
  {
    throw InputError("the quadrature degree must not be negative");
  }
  const int q = quadratureDegree > 0 ? std::max(quadratureDegree, degree) : 4 * degree + 8;
  if (q > 8 * SphericalHarmonicCoefficients::kMaxDegree)
  {
    throw InputError("the quadrature degree " + std::to_string(q) + " is too large");
  }
  // Exact for polynomials of degree 2·rings − 1 ≥ q in cos θ and trigonometric polynomials of
  // degree < columns in φ.
  const int rings = q / 2 + 1, columns = q + 1;
  std::vector<double> nodes, weights;
  GaussLegendre(rings, nodes, weights);

  // Ring by ring (parallel, each ring's sums kept apart and added in order afterwards, so the
  // result does not depend on the threads): the Fourier sums of f in φ, then the Legendre sums.
  const std::size_t count = SphericalHarmonicCoefficients::Count(degree);
  std::vector<Eigen::VectorXd> ringSums(static_cast<std::size_t>(rings));
  std::vector<std::string> failures(static_cast<std::size_t>(rings));
  ParallelFor(
    rings,
    [&](Index begin, Index end)
    {
      std::vector<double> legendre, cosSums, sinSums, samples(static_cast<std::size_t>(columns));
      for (Index j = begin; j < end; ++j)
      {
        const double x = nodes[static_cast<std::size_t>(j)];
        const double s = std::sqrt(std::max(0.0, 1 - x * x));
        for (int k = 0; k < columns; ++k)
        {
          const double phi = 2 * kPi * k / columns;
          const double value =
            function(Eigen::Vector3d(s * std::cos(phi), s * std::sin(phi), x).normalized());
          if (!std::isfinite(value))
          {
            failures[static_cast<std::size_t>(j)] = "the function to fit is not finite at a normal";
          }
          samples[static_cast<std::size_t>(k)] = value;
        }
        cosSums.assign(static_cast<std::size_t>(degree + 1), 0.0);
        sinSums.assign(static_cast<std::size_t>(degree + 1), 0.0);
        for (int m = 0; m <= degree; ++m)
        {
          for (int k = 0; k < columns; ++k)
          {
            // The angle reduced mod 2π exactly through the integer product m·k.
            const double phi = 2 * kPi * static_cast<double>((m * k) % columns) / columns;
            cosSums[static_cast<std::size_t>(m)] +=
              samples[static_cast<std::size_t>(k)] * std::cos(phi);
            sinSums[static_cast<std::size_t>(m)] +=
              samples[static_cast<std::size_t>(k)] * std::sin(phi);
          }
        }
        NormalizedLegendre(degree, x, s, legendre);
        Eigen::VectorXd sums = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(count));
        const double weight = weights[static_cast<std::size_t>(j)] * 2 * kPi / columns;
        for (int l = 0; l <= degree; ++l)
        {
          for (int m = 0; m <= l; ++m)
          {
            const double p = weight * legendre[SphericalHarmonicCoefficients::Index(l, m)];
            sums(static_cast<Eigen::Index>(SphericalHarmonicCoefficients::Index(l, m))) =
              p * cosSums[static_cast<std::size_t>(m)];
            if (m > 0)
            {
              sums(static_cast<Eigen::Index>(SphericalHarmonicCoefficients::Index(l, -m))) =
                p * sinSums[static_cast<std::size_t>(m)];
            }
          }
        }
        ringSums[static_cast<std::size_t>(j)] = std::move(sums);
      }
    },
    1);
  for (const std::string& failure : failures)
  {
    if (!failure.empty())
    {
      throw NumericalError(failure);
    }
  }
  SphericalHarmonicCoefficients fitted(degree);
  for (const Eigen::VectorXd& sums : ringSums)
  {
    fitted.Values += sums;
  }
  return fitted;
}

SphericalHarmonicCoefficients FitSphericalHarmonics(
  const RelativeSphere& sphere, int degree, int quadratureDegree)
{
  return FitSphericalHarmonics([&sphere](const Eigen::Vector3d& n)
    { return sphere.Evaluate(n).Value; },
    degree, quadratureDegree);
}

SphericalHarmonicSupport::SphericalHarmonicSupport(
  const SphericalHarmonicCoefficients& coefficients)
  : Original(coefficients)
  , Degree(coefficients.Degree())
  , Terms(BuildTerms(coefficients))
  , PoleTerms(BuildTerms(RotateSphericalHarmonics(coefficients, PoleFrame())))
{
  DiagonalFactors.resize(static_cast<std::size_t>(Degree + 1), 1.0);
  for (int m = 1; m <= Degree; ++m)
  {
    DiagonalFactors[static_cast<std::size_t>(m)] = DiagonalFactor(m);
  }
}

std::vector<SphericalHarmonicSupport::Term> SphericalHarmonicSupport::BuildTerms(
  const SphericalHarmonicCoefficients& coefficients)
{
  const int degree = coefficients.Degree();
  std::vector<Term> terms;
  terms.reserve(SphericalHarmonicCoefficients::Count(degree));
  for (int m = 0; m <= degree; ++m)
  {
    for (int l = m; l <= degree; ++l)
    {
      Term term;
      term.A = l > m ? RecurrenceA(l, m) : 0;
      term.B = l > m ? RecurrenceB(l, m) : 0;
      term.F = l > m ? DerivativeF(l, m) : 0;
      term.Cos = coefficients(l, m);
      term.Sin = m > 0 ? coefficients(l, -m) : 0;
      term.CosEigen = term.Cos * l * (l + 1);
      term.SinEigen = term.Sin * l * (l + 1);
      terms.push_back(term);
    }
  }
  return terms;
}

SupportSample SphericalHarmonicSupport::Evaluate(const Eigen::Vector3d& normal) const
{
  const Eigen::Vector3d n = normal.normalized();
  if (n.z() * n.z() <= 0.5)
  {
    return EvaluateInFrame(n, Terms);
  }
  const Eigen::Matrix3d frame = PoleFrame();
  SupportSample sample = EvaluateInFrame(frame * n, PoleTerms);
  sample.Point = frame.transpose() * sample.Point;
  sample.InverseWeingarten = frame.transpose() * sample.InverseWeingarten * frame;
  return sample;
}

SupportSample SphericalHarmonicSupport::EvaluateInFrame(
  const Eigen::Vector3d& n, const std::vector<Term>& terms) const
{
  const double x = n.z();
  const double s = std::hypot(n.x(), n.y()); // ≥ 1/√2 by the choice of frame
  const double inverseS = 1 / s;
  const double cosPhi = n.x() * inverseS, sinPhi = n.y() * inverseS;
  // h, Σ l(l+1) h_l^m Y_l^m, ∂θ h, ∂φ h, ∂φφ h, ∂θφ h.
  double h = 0, eigen = 0, hT = 0, hP = 0, hPP = 0, hTP = 0;
  double diagonal = 1 / std::sqrt(4 * kPi), cosM = 1, sinM = 0;
  const Term* term = terms.data();
  for (int m = 0; m <= Degree; ++m)
  {
    if (m > 0)
    {
      diagonal *= s * DiagonalFactors[static_cast<std::size_t>(m)];
      const double c = cosM * cosPhi - sinM * sinPhi;
      sinM = sinM * cosPhi + cosM * sinPhi;
      cosM = c;
    }
    double previous = 0, p = diagonal;
    double dp = m * x * p * inverseS;
    double aC = term->Cos * p, aS = term->Sin * p;
    double bC = term->CosEigen * p, bS = term->SinEigen * p;
    double dC = term->Cos * dp, dS = term->Sin * dp;
    ++term;
    for (int l = m + 1; l <= Degree; ++l, ++term)
    {
      const double next = term->A * (x * p - term->B * previous);
      previous = p;
      p = next;
      dp = (l * x * p - term->F * previous) * inverseS;
      aC += term->Cos * p;
      aS += term->Sin * p;
      bC += term->CosEigen * p;
      bS += term->SinEigen * p;
      dC += term->Cos * dp;
      dS += term->Sin * dp;
    }
    const double order = m;
    const double value = aC * cosM + aS * sinM;
    h += value;
    eigen += bC * cosM + bS * sinM;
    hT += dC * cosM + dS * sinM;
    hP += order * (aS * cosM - aC * sinM);
    hPP -= order * order * value;
    hTP += order * (dS * cosM - dC * sinM);
  }
  // Legendre's equation: Δ_S Y_l^m = −l(l+1) Y_l^m with Δ_S = ∂θθ + cot θ ∂θ + ∂φφ / sin²θ.
  const double cot = x * inverseS;
  const double hTT = -eigen - cot * hT - hPP * inverseS * inverseS;
  // The spherical Hessian in the orthonormal frame e_θ, e_φ (5.13 in that frame).
  const double hessianTT = hTT;
  const double hessianTP = (hTP - cot * hP) * inverseS;
  const double hessianPP = hPP * inverseS * inverseS + cot * hT;
  const Eigen::Vector3d eTheta(x * cosPhi, x * sinPhi, -s), ePhi(-sinPhi, cosPhi, 0);
  SupportSample sample;
  sample.Value = h;
  sample.Point = h * n + hT * eTheta + hP * inverseS * ePhi; // 5.12
  sample.InverseWeingarten = (h + hessianTT) * eTheta * eTheta.transpose() +
                             hessianTP * (eTheta * ePhi.transpose() + ePhi * eTheta.transpose()) +
                             (h + hessianPP) * ePhi * ePhi.transpose();
  return sample;
}

SphericalHarmonicBasis::SphericalHarmonicBasis(int degree)
  : MaxDegree(degree)
{
  CheckDegree(degree);
  PoleBlocks = SphericalHarmonicRotationMatrices(PoleFrame(), degree);
}

void SphericalHarmonicBasis::Evaluate(
  const Eigen::Vector3d& normal, std::vector<Eigen::Matrix3d>& maps) const
{
  const Eigen::Vector3d n = normal.normalized();
  if (n.z() * n.z() <= 0.5)
  {
    EvaluateInFrame(n, maps);
    return;
  }
  // h(n) = Σ_k (D c)_k Y_k(G n): basis function j is Σ_k D_kj Y_k(G n), in the frame of G n.
  const Eigen::Matrix3d frame = PoleFrame();
  std::vector<Eigen::Matrix3d> rotated;
  EvaluateInFrame(frame * n, rotated);
  maps.assign(rotated.size(), Eigen::Matrix3d::Zero());
  for (int l = 0; l <= MaxDegree; ++l)
  {
    const Eigen::MatrixXd& block = PoleBlocks[static_cast<std::size_t>(l)];
    const std::size_t first = static_cast<std::size_t>(l * l);
    for (int j = 0; j < 2 * l + 1; ++j)
    {
      Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 2 * l + 1; ++k)
      {
        sum += block(k, j) * rotated[first + static_cast<std::size_t>(k)];
      }
      maps[first + static_cast<std::size_t>(j)] = frame.transpose() * sum * frame;
    }
  }
}

void SphericalHarmonicBasis::EvaluateInFrame(
  const Eigen::Vector3d& n, std::vector<Eigen::Matrix3d>& maps) const
{
  maps.assign(SphericalHarmonicCoefficients::Count(MaxDegree), Eigen::Matrix3d::Zero());
  const double x = n.z();
  const double s = std::hypot(n.x(), n.y()); // ≥ 1/√2 by the choice of frame
  const double inverseS = 1 / s, cot = x / s;
  const double cosPhi = n.x() * inverseS, sinPhi = n.y() * inverseS;
  const Eigen::Vector3d eTheta(x * cosPhi, x * sinPhi, -s), ePhi(-sinPhi, cosPhi, 0);
  const Eigen::Matrix3d tt = eTheta * eTheta.transpose(), pp = ePhi * ePhi.transpose();
  const Eigen::Matrix3d tp = eTheta * ePhi.transpose() + ePhi * eTheta.transpose();
  // The map of f from f, ∂θ f, ∂φ f, ∂φφ f, ∂θφ f and l(l+1) (as EvaluateInFrame of the support).
  auto map = [&](double f, double fT, double fP, double fPP, double fTP, double eigen)
  {
    const double hessianTT = -eigen * f - cot * fT - fPP * inverseS * inverseS;
    const double hessianTP = (fTP - cot * fP) * inverseS;
    const double hessianPP = fPP * inverseS * inverseS + cot * fT;
    return Eigen::Matrix3d((f + hessianTT) * tt + hessianTP * tp + (f + hessianPP) * pp);
  };
  double diagonal = 1 / std::sqrt(4 * kPi), cosM = 1, sinM = 0;
  for (int m = 0; m <= MaxDegree; ++m)
  {
    if (m > 0)
    {
      diagonal *= s * DiagonalFactor(m);
      const double c = cosM * cosPhi - sinM * sinPhi;
      sinM = sinM * cosPhi + cosM * sinPhi;
      cosM = c;
    }
    double previous = 0, p = diagonal;
    for (int l = m; l <= MaxDegree; ++l)
    {
      if (l > m)
      {
        const double next = RecurrenceA(l, m) * (x * p - RecurrenceB(l, m) * previous);
        previous = p;
        p = next;
      }
      const double dp = (l * x * p - (l > m ? DerivativeF(l, m) : 0) * previous) * inverseS;
      const double eigen = double(l) * (l + 1), order = m;
      maps[SphericalHarmonicCoefficients::Index(l, m)] = map(p * cosM, dp * cosM, -order * p * sinM,
        -order * order * p * cosM, -order * dp * sinM, eigen);
      if (m > 0)
      {
        maps[SphericalHarmonicCoefficients::Index(l, -m)] = map(p * sinM, dp * sinM,
          order * p * cosM, -order * order * p * sinM, order * dp * cosM, eigen);
      }
    }
  }
}

PerturbationCondition EvaluatePerturbationCondition(
  const SphericalHarmonicCoefficients& coefficients, int samples)
{
  PerturbationCondition condition;
  condition.Radius = coefficients(0, 0) / std::sqrt(4 * kPi);
  SphericalHarmonicCoefficients perturbation = coefficients;
  perturbation(0, 0) = 0;
  const SphericalHarmonicSupport support(perturbation);
  const std::size_t count = static_cast<std::size_t>(std::max(samples, 1));
  std::vector<double> left(count);
  ParallelFor(static_cast<Index>(count),
    [&](Index begin, Index end)
    {
      for (Index i = begin; i < end; ++i)
      {
        const Eigen::Vector3d n = FibonacciSphereNormal(static_cast<std::size_t>(i), count);
        const SupportSample g = support.Evaluate(n);
        // The derivatives of the 0-homogeneous g(x/|x|) from those of the 1-homogeneous g̃.
        const Eigen::Vector3d first = g.Point - g.Value * n;
        const Eigen::Matrix3d second =
          g.InverseWeingarten - g.Point * n.transpose() - n * g.Point.transpose() -
          g.Value * (Eigen::Matrix3d::Identity() - 3 * n * n.transpose());
        left[static_cast<std::size_t>(i)] = 54 * second.cwiseAbs().maxCoeff() +
                                            27 * std::sqrt(2.0) * first.cwiseAbs().maxCoeff() +
                                            std::abs(g.Value);
      }
    });
  for (std::size_t i = 0; i < count; ++i)
  {
    if (left[i] > condition.Largest)
    {
      condition.Largest = left[i];
      condition.LargestNormal = FibonacciSphereNormal(i, count);
    }
  }
  return condition;
}

} // namespace pqmesh
