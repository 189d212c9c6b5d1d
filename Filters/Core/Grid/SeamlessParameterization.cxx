#include "Grid/SeamlessParameterization.h"

#include "Fields/SpectralSolvers.h"
#include "Grid/MixedIntegerRounding.h"
#include "Support/Error.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace pqmesh
{

namespace
{

using Term = std::pair<Index, double>; // unknown, coefficient
using Expression = std::vector<Term>;

// Sums the coefficients of equal unknowns and drops the zeros.
void Combine(Expression& terms)
{
  std::sort(
    terms.begin(), terms.end(), [](const Term& a, const Term& b) { return a.first < b.first; });
  Expression combined;
  for (const Term& t : terms)
  {
    if (!combined.empty() && combined.back().first == t.first)
    {
      combined.back().second += t.second;
    }
    else
    {
      combined.push_back(t);
    }
  }
  combined.erase(std::remove_if(combined.begin(), combined.end(),
                   [](const Term& t) { return std::abs(t.second) < 1e-12; }),
    combined.end());
  terms = std::move(combined);
}

// Homogeneous linear constraints on the unknowns, eliminated one unknown per constraint by
// substitution: x = P y over the unknowns left free.
class ConstraintEliminator
{
public:
  ConstraintEliminator(Index numUnknowns, Index firstTranslation)
    : Eliminated(numUnknowns, 0)
    , Expressions(numUnknowns)
    , FirstTranslation(firstTranslation)
  {
  }

  /// Fixes an unknown at 0.
  void Fix(Index unknown)
  {
    if (!Eliminated[unknown])
    {
      Eliminated[unknown] = 1;
      Expressions[unknown].clear();
    }
  }

  /// Σ terms = 0; `preferred` is eliminated if it is still free with coefficient ±1.
  void Add(const Expression& terms, Index preferred)
  {
    Expression resolved;
    for (const Term& t : terms)
    {
      Accumulate(t.first, t.second, resolved);
    }
    Combine(resolved);
    if (resolved.empty())
    {
      return; // implied by the constraints before
    }
    auto unit = [](const Term& t) { return std::abs(std::abs(t.second) - 1) < 1e-12; };
    const Term* chosen = nullptr;
    for (const Term& t : resolved)
    {
      if (t.first == preferred && unit(t))
      {
        chosen = &t;
      }
    }
    // Else a vertex unknown, then a translation, of coefficient ±1 (the last, for a fixed
    // order); else the largest coefficient.
    for (int pass = 0; pass < 2 && !chosen; ++pass)
    {
      for (const Term& t : resolved)
      {
        if (unit(t) && ((t.first < FirstTranslation) == (pass == 0)))
        {
          chosen = &t;
        }
      }
    }
    if (!chosen)
    {
      chosen = &*std::max_element(resolved.begin(), resolved.end(),
        [](const Term& a, const Term& b) { return std::abs(a.second) < std::abs(b.second); });
    }
    const Index unknown = chosen->first;
    const double c = chosen->second;
    Expression expression;
    for (const Term& t : resolved)
    {
      if (t.first != unknown)
      {
        expression.emplace_back(t.first, -t.second / c);
      }
    }
    Eliminated[unknown] = 1;
    Expressions[unknown] = std::move(expression);
  }

  /// The unknown in terms of the free ones (after all constraints are added).
  Expression Resolve(Index unknown) const
  {
    Expression out;
    Accumulate(unknown, 1, out);
    Combine(out);
    return out;
  }

  bool IsFree(Index unknown) const { return !Eliminated[unknown]; }

private:
  void Accumulate(Index unknown, double coefficient, Expression& out) const
  {
    if (!Eliminated[unknown])
    {
      out.emplace_back(unknown, coefficient);
      return;
    }
    for (const Term& t : Expressions[unknown])
    {
      Accumulate(t.first, coefficient * t.second, out);
    }
  }

  std::vector<char> Eliminated;
  std::vector<Expression> Expressions;
  Index FirstTranslation;
};

// Rot^r as a 2 × 2 matrix.
Eigen::Matrix2d QuarterTurns(int r)
{
  switch (((r % 4) + 4) % 4)
  {
    case 0:
      return Eigen::Matrix2d::Identity();
    case 1:
      return (Eigen::Matrix2d() << 0, -1, 1, 0).finished();
    case 2:
      return -Eigen::Matrix2d::Identity();
    default:
      return (Eigen::Matrix2d() << 0, 1, -1, 0).finished();
  }
}

// The hat functions' gradients along U and V in face f, times h.
void FrameGradients(const TriangleMesh& mesh, const FrameFieldTopology& topology, Index f, double h,
  Eigen::Vector3d& gu, Eigen::Vector3d& gv, double& area)
{
  const Face& face = mesh.GetFace(f);
  const Eigen::Vector3d p[3] = { mesh.Point(face[0]), mesh.Point(face[1]), mesh.Point(face[2]) };
  const Eigen::Vector3d cross = (p[1] - p[0]).cross(p[2] - p[0]);
  area = 0.5 * cross.norm();
  const Eigen::Vector3d n = cross.normalized();
  for (int i = 0; i < 3; ++i)
  {
    const Eigen::Vector3d gradient = n.cross(p[(i + 2) % 3] - p[(i + 1) % 3]) / (2 * area);
    gu(i) = h * gradient.dot(topology.Frames.U.col(f));
    gv(i) = h * gradient.dot(topology.Frames.V.col(f));
  }
}

struct SeamEnd
{
  Index Left, Right; // cut vertices
  Index Arc;
  int Matching;
};

// Both ends of every seam edge, as (left copy, right copy, arc, matching).
std::vector<SeamEnd> SeamEnds(const TriangleMesh& mesh, const CutGraph& cut)
{
  std::vector<SeamEnd> ends;
  for (std::size_t a = 0; a < cut.Arcs.size(); ++a)
  {
    const CutArc& arc = cut.Arcs[a];
    for (std::size_t i = 0; i < arc.Edges.size(); ++i)
    {
      const EdgeRecord& edge = mesh.GetEdge(arc.Edges[i]);
      const Index from = arc.Vertices[i], to = arc.Vertices[i + 1];
      const Index left = cut.SeamLeftFaces[arc.Edges[i]];
      const Index right = left == edge.Faces[0] ? edge.Faces[1] : edge.Faces[0];
      for (Index p : { from, to })
      {
        ends.push_back({ cut.CornerVertices[3 * left + CornerOf(mesh.GetFace(left), p)],
          cut.CornerVertices[3 * right + CornerOf(mesh.GetFace(right), p)], static_cast<Index>(a),
          arc.Matching });
      }
    }
  }
  return ends;
}

void CheckInput(const TriangleMesh& mesh, const FrameFieldTopology& topology, const CutGraph& cut,
  const SeamlessParameterizationOptions& options)
{
  if (!(options.Spacing > 0) || !std::isfinite(options.Spacing))
  {
    throw InputError("seamless parameterization: the spacing must be positive, not " +
                     std::to_string(options.Spacing));
  }
  if (!(options.ScaleWeight >= 1e-3 && options.ScaleWeight <= 1))
  {
    throw InputError("seamless parameterization: the scale weight must be in [1e-3, 1]");
  }
  if (options.StiffeningIterations < 0 || !(options.StiffeningFactor >= 0))
  {
    throw InputError(
      "seamless parameterization: stiffening needs iterations >= 0 and a factor >= 0");
  }
  // About one unknown per cell at least: a spacing that would make more than 1e8 cells is a
  // mistake of units, not a mesh.
  if (mesh.TotalArea() / (options.Spacing * options.Spacing) > 1e8)
  {
    throw InputError("seamless parameterization: a spacing of " + std::to_string(options.Spacing) +
                     " makes more than 1e8 cells of the surface");
  }
  if (!(options.BatchDistance >= 0 && options.BatchDistance < 0.5))
  {
    throw InputError("seamless parameterization: the batch distance must be in [0, 0.5)");
  }
  if (topology.Frames.U.cols() != mesh.NumFaces() || topology.Frames.V.cols() != mesh.NumFaces() ||
      static_cast<Index>(topology.QuarterIndices.size()) != mesh.NumVertices() ||
      cut.CornerVertices.size() != 3 * static_cast<std::size_t>(mesh.NumFaces()) || !cut.CutMesh ||
      cut.CutMesh->NumVertices() != cut.NumCutVertices() ||
      static_cast<Index>(cut.EdgeArcs.size()) != mesh.NumEdges() ||
      static_cast<Index>(cut.SeamLeftFaces.size()) != mesh.NumEdges())
  {
    throw InputError(
      "seamless parameterization: the frames or the cut graph do not match the mesh");
  }
}

} // namespace

Eigen::Vector2d RotateQuarters(const Eigen::Vector2d& x, int r)
{
  return QuarterTurns(r) * x;
}

SeamlessParameterization ComputeSeamlessParameterization(const TriangleMesh& mesh,
  const FrameFieldTopology& topology, const CutGraph& cut,
  const SeamlessParameterizationOptions& options)
{
  CheckInput(mesh, topology, cut, options);
  const Index nc = cut.NumCutVertices();
  const Index na = static_cast<Index>(cut.Arcs.size());
  const Index n = 2 * nc + 2 * na;
  const Index firstTranslation = 2 * nc;
  auto translation = [&](Index a, int k) { return firstTranslation + 2 * a + k; };

  // Constraints: the gauge, then x_R − Rot^r x_L − t = 0 at every seam end.
  ConstraintEliminator eliminator(n, firstTranslation);
  const TriangleMesh& cutMesh = *cut.CutMesh;
  // Per component of the cut mesh its first cone's copy, else its first cut vertex (one pass).
  std::vector<Index> gauges(cutMesh.NumComponents(), kInvalidIndex);
  std::vector<char> onCone(cutMesh.NumComponents(), 0);
  for (Index c = 0; c < nc; ++c)
  {
    const Index component = cutMesh.VertexComponent(c);
    if (component == kInvalidIndex || onCone[component])
    {
      continue;
    }
    const bool cone = topology.QuarterIndices[cut.Sources[c]] != 0;
    if (gauges[component] == kInvalidIndex || cone)
    {
      gauges[component] = c;
      onCone[component] = cone;
    }
  }
  for (Index gauge : gauges)
  {
    eliminator.Fix(2 * gauge);
    eliminator.Fix(2 * gauge + 1);
  }
  const std::vector<SeamEnd> ends = SeamEnds(mesh, cut);
  for (const SeamEnd& end : ends)
  {
    const Eigen::Matrix2d rot = QuarterTurns(end.Matching);
    for (int k = 0; k < 2; ++k)
    {
      Expression terms = { { 2 * end.Right + k, 1.0 }, { translation(end.Arc, k), -1.0 } };
      for (int j = 0; j < 2; ++j)
      {
        if (rot(k, j) != 0)
        {
          terms.emplace_back(2 * end.Left + j, -rot(k, j));
        }
      }
      eliminator.Add(terms, 2 * end.Right + k);
    }
  }

  // x = P y.
  std::vector<Index> column(n, -1);
  Index m = 0;
  for (Index i = 0; i < n; ++i)
  {
    if (eliminator.IsFree(i))
    {
      column[i] = m++;
    }
  }
  std::vector<Expression> rows(n);
  std::vector<Eigen::Triplet<double>> pTriplets;
  for (Index i = 0; i < n; ++i)
  {
    rows[i] = eliminator.Resolve(i);
    for (const Term& t : rows[i])
    {
      pTriplets.emplace_back(i, column[t.first], t.second);
    }
  }
  SparseMatrix p(n, m);
  p.setFromTriplets(pTriplets.begin(), pTriplets.end());
  // The integer unknowns: what the cones' coordinates and the translations depend on.
  std::vector<char> integer(m, 0);
  auto requireInteger = [&](Index unknown)
  {
    for (const Term& t : rows[unknown])
    {
      integer[column[t.first]] = 1;
    }
  };
  for (Index c = 0; c < nc; ++c)
  {
    if (topology.QuarterIndices[cut.Sources[c]] != 0)
    {
      requireInteger(2 * c);
      requireInteger(2 * c + 1);
    }
  }
  for (Index i = firstTranslation; i < n; ++i)
  {
    requireInteger(i);
  }
  std::vector<Index> integers;
  for (Index j = 0; j < m; ++j)
  {
    if (integer[j])
    {
      integers.push_back(j);
    }
  }

  // E = xᵀ H x − 2 bᵀ x + 2 Σ A over the faces, u and v alike, each face weighted.
  std::vector<Eigen::Vector3d> gu(mesh.NumFaces()), gv(mesh.NumFaces());
  std::vector<double> areas(mesh.NumFaces());
  double totalArea = 0;
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    FrameGradients(mesh, topology, f, options.Spacing, gu[f], gv[f], areas[f]);
    totalArea += areas[f];
  }
  auto solve = [&](const std::vector<double>& weights)
  {
    std::vector<Eigen::Triplet<double>> hTriplets;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    for (Index f = 0; f < mesh.NumFaces(); ++f)
    {
      // The scale terms (h ∂_U u − 1)², (h ∂_V v − 1)² weigh ScaleWeight, the alignment terms
      // (h ∂_V u)², (h ∂_U v)² one.
      const double w = weights[f] * areas[f];
      const double s = options.ScaleWeight;
      for (int i = 0; i < 3; ++i)
      {
        const Index ci = cut.CornerVertices[3 * f + i];
        b(2 * ci) += w * s * gu[f](i);
        b(2 * ci + 1) += w * s * gv[f](i);
        for (int j = 0; j < 3; ++j)
        {
          const Index cj = cut.CornerVertices[3 * f + j];
          const double uu = gu[f](i) * gu[f](j), vv = gv[f](i) * gv[f](j);
          hTriplets.emplace_back(2 * ci, 2 * cj, w * (s * uu + vv));
          hTriplets.emplace_back(2 * ci + 1, 2 * cj + 1, w * (uu + s * vv));
        }
      }
    }
    SparseMatrix h(n, n);
    h.setFromTriplets(hTriplets.begin(), hTriplets.end());
    const SparseMatrix k = SparseMatrix(p.transpose() * h * p);
    MixedIntegerOptions rounding;
    rounding.Round = options.Integer;
    rounding.BatchDistance = options.BatchDistance;
    return SolveMixedInteger(k, p.transpose() * b, integers, rounding);
  };
  // The Jacobian in the frame's basis, [∂_U u ∂_V u; ∂_U v ∂_V v] h, of face f under x.
  auto jacobian = [&](const Eigen::VectorXd& x, Index f)
  {
    Eigen::Vector3d u, v;
    for (int i = 0; i < 3; ++i)
    {
      const Index c = cut.CornerVertices[3 * f + i];
      u(i) = x(2 * c);
      v(i) = x(2 * c + 1);
    }
    return (Eigen::Matrix2d() << gu[f].dot(u), gv[f].dot(u), gu[f].dot(v), gv[f].dot(v)).finished();
  };
  // Stiffening (after MIQ, but local): while faces flip, the faces around them weigh more, and
  // the map is solved again. (Stiffening every distorted face, as MIQ does, shrank the map on the
  // default surface: 5434 quads became 4500 in two rounds.)
  std::vector<double> weights(mesh.NumFaces(), 1.0);
  MixedIntegerResult solution = solve(weights);
  Eigen::VectorXd x = p * solution.Solution;
  int stiffening = 0;
  for (; stiffening < options.StiffeningIterations; ++stiffening)
  {
    // The flipped faces and the faces within two rings of them.
    std::vector<char> near(mesh.NumFaces(), 0);
    bool flipped = false;
    for (Index f = 0; f < mesh.NumFaces(); ++f)
    {
      near[f] = !(jacobian(x, f).determinant() > kCollapsedDeterminant);
      flipped = flipped || near[f];
    }
    if (!flipped)
    {
      break;
    }
    for (int ring = 0; ring < 2; ++ring)
    {
      std::vector<char> grown = near;
      for (Index f = 0; f < mesh.NumFaces(); ++f)
      {
        for (int i = 0; i < 3 && near[f]; ++i)
        {
          const Index g = mesh.FaceNeighbor(f, i);
          if (g != kInvalidIndex)
          {
            grown[g] = 1;
          }
        }
      }
      near.swap(grown);
    }
    for (Index f = 0; f < mesh.NumFaces(); ++f)
    {
      if (near[f])
      {
        const double distortion = (jacobian(x, f) - Eigen::Matrix2d::Identity()).squaredNorm();
        weights[f] += std::min(options.StiffeningFactor * distortion, 4 * weights[f]);
      }
    }
    solution = solve(weights);
    x = p * solution.Solution;
  }
  // The energy unweighted.
  auto energy = [&](const Eigen::VectorXd& y)
  {
    double sum = 0;
    for (Index f = 0; f < mesh.NumFaces(); ++f)
    {
      sum += areas[f] * (jacobian(y, f) - Eigen::Matrix2d::Identity()).squaredNorm();
    }
    return sum / totalArea;
  };

  SeamlessParameterization result;
  result.NumUnknowns = m;
  result.NumIntegerUnknowns = static_cast<Index>(integers.size());
  result.RoundingSteps = solution.Steps;
  result.StiffeningRounds = stiffening;
  result.ContinuousEnergy = energy(p * solution.Continuous);
  result.Energy = energy(x);
  result.Coordinates.resize(2, nc);
  for (Index c = 0; c < nc; ++c)
  {
    result.Coordinates.col(c) = Eigen::Vector2d(x(2 * c), x(2 * c + 1));
  }
  for (Index a = 0; a < na; ++a)
  {
    result.Translations.emplace_back(x(translation(a, 0)), x(translation(a, 1)));
  }
  for (const SeamEnd& end : ends)
  {
    const Eigen::Vector2d residual =
      result.Coordinates.col(end.Right) -
      RotateQuarters(result.Coordinates.col(end.Left), end.Matching) - result.Translations[end.Arc];
    result.MaxSeamResidual = std::max(result.MaxSeamResidual, residual.cwiseAbs().maxCoeff());
  }
  auto integerResidual = [&](double value)
  {
    result.MaxIntegerResidual =
      std::max(result.MaxIntegerResidual, std::abs(value - std::round(value)));
  };
  for (Index c = 0; c < nc; ++c)
  {
    if (topology.QuarterIndices[cut.Sources[c]] != 0)
    {
      integerResidual(x(2 * c));
      integerResidual(x(2 * c + 1));
    }
  }
  for (Index i = firstTranslation; i < n; ++i)
  {
    integerResidual(x(i));
  }
  result.Determinants.resize(mesh.NumFaces());
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    result.Determinants[f] = jacobian(x, f).determinant();
    result.NumFlippedFaces += !(result.Determinants[f] > kCollapsedDeterminant);
  }
  return result;
}

} // namespace pqmesh
