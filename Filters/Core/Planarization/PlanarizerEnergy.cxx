// Stage 6: the planarizer set up, its objective and constraints with their derivatives.
#include "Planarization/Planarizer.h"

#include "Mesh/PolygonQuality.h"
#include "Support/Error.h"
#include "Support/Parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <string>

namespace pqmesh
{
namespace planarization
{

Planarizer::Planarizer(const PolygonMesh& mesh, const TriangleMesh& reference, Problem problem,
  const PlanarizationOptions& options)
  : Options(options)
  , Mesh(mesh)
  , Setup(std::move(problem))
  , Projector(reference)
{
  const Index nv = mesh.NumPoints();
  FreeIndex.assign(static_cast<std::size_t>(nv), kInvalidIndex);
  for (Index v = 0; v < nv; ++v)
  {
    if (!Setup.Fixed[static_cast<std::size_t>(v)])
    {
      FreeIndex[static_cast<std::size_t>(v)] = static_cast<Index>(FreeVertices.size());
      FreeVertices.push_back(v);
    }
  }
  const double edge = MeanEdgeLength(mesh.Coordinates, UniqueEdges(mesh.Polygons));
  if (!(edge > 0))
  {
    throw InputError("the mesh to planarize has edges of zero length only");
  }
  InvLength2 = 1.0 / (edge * edge);
  // The anchor is relative to each vertex's shortest edge: a vertex may not slide onto its
  // neighbour, which would satisfy every constraint by collapsing an edge.
  std::vector<double> shortest(static_cast<std::size_t>(nv), edge);
  for (Index f = 0; f < mesh.NumPolygons(); ++f)
  {
    const Span<Index> c = mesh.Polygons.Row(f);
    for (std::size_t i = 0; i < c.size(); ++i)
    {
      const Index a = c[i];
      const Index b = c[(i + 1) % c.size()];
      const double length = (mesh.Coordinates.col(a) - mesh.Coordinates.col(b)).norm();
      shortest[static_cast<std::size_t>(a)] =
        std::min(shortest[static_cast<std::size_t>(a)], length);
      shortest[static_cast<std::size_t>(b)] =
        std::min(shortest[static_cast<std::size_t>(b)], length);
    }
  }
  AnchorScale.resize(FreeVertices.size());
  for (std::size_t i = 0; i < FreeVertices.size(); ++i)
  {
    const double length =
      std::max(shortest[static_cast<std::size_t>(FreeVertices[i])], 1e-3 * edge);
    AnchorScale[i] = 1.0 / (length * length);
  }
  // Couplings between free vertices: within faces and within fairness triples.
  std::vector<std::array<Index, 2>> couplings;
  for (Index f = 0; f < mesh.NumPolygons(); ++f)
  {
    const Span<Index> c = mesh.Polygons.Row(f);
    for (std::size_t a = 0; a < c.size(); ++a)
    {
      for (std::size_t b = a + 1; b < c.size(); ++b)
      {
        AddCoupling(couplings, c[a], c[b]);
      }
    }
  }
  for (const auto& t : Setup.Triples)
  {
    AddCoupling(couplings, t[0], t[1]);
    AddCoupling(couplings, t[0], t[2]);
    AddCoupling(couplings, t[1], t[2]);
  }
  // A constraint whose corners are all fixed cannot be met or missed by moving anything: it
  // is left out, and so are faces without a free corner from the convergence test.
  Setup.Constraints.erase(std::remove_if(Setup.Constraints.begin(), Setup.Constraints.end(),
                            [this](const Constraint& c)
                            {
                              return std::all_of(c.Corners.begin(), c.Corners.end(),
                                [this](Index v)
                                { return FreeIndex[static_cast<std::size_t>(v)] < 0; });
                            }),
    Setup.Constraints.end());
  Movable.assign(static_cast<std::size_t>(mesh.NumPolygons()), 0);
  for (Index f = 0; f < mesh.NumPolygons(); ++f)
  {
    for (const Index v : mesh.Polygons.Row(f))
    {
      Movable[static_cast<std::size_t>(f)] |= FreeIndex[static_cast<std::size_t>(v)] >= 0;
    }
  }
  ConstraintFree.resize(Setup.Constraints.size());
  for (std::size_t k = 0; k < Setup.Constraints.size(); ++k)
  {
    for (int a = 0; a < 4; ++a)
    {
      ConstraintFree[k][static_cast<std::size_t>(a)] =
        FreeIndex[static_cast<std::size_t>(Setup.Constraints[k].Corners[a])];
    }
  }
  System = std::make_unique<SymmetricSystem>(static_cast<Index>(FreeVertices.size()), couplings);
  Values.resize(Setup.Constraints.size());
  Scales.resize(Setup.Constraints.size());
  // The faces' orientation is the input's (Newell's normal): a normal taken from the iterate
  // would flip with a face that folds over, and its corners would look convex again.
  TurnNormals.resize(Setup.Corners.size(), Vector3::Zero());
  TurnWeights.assign(Setup.Corners.size(), Options.ConvexityWeight);
  CosineLimits.assign(Setup.Corners.size(), 2.0);
  AngleWeights.assign(Setup.Corners.size(), Options.ConvexityWeight);
  ConvexInInput.assign(static_cast<std::size_t>(mesh.NumPolygons()), 1);
  EdgeFloors.resize(Setup.Corners.size());
  for (std::size_t k = 0; k < Setup.Corners.size(); ++k)
  {
    EdgeFloors[k] = kShortestEdge * (mesh.Coordinates.col(Setup.Corners[k].Corners[2]) -
                                      mesh.Coordinates.col(Setup.Corners[k].Corners[1]))
                                      .norm();
    const Vector3 normal =
      PolygonNormal(mesh.Coordinates, mesh.Polygons.Row(Setup.Corners[k].Face));
    TurnNormals[k] = normal.norm() > 0 ? Vector3(normal.normalized()) : Vector3::Zero();
    // Only corners that are convex (or straight) in the input are guarded: unfolding a face
    // the input has folded is a repair this stage cannot make, and the penalty of trying
    // would dominate the energy.
    // A corner that cannot move is not guarded either; if it is reflex at all, its face's
    // defect cannot be removed.
    const auto& c = Setup.Corners[k].Corners;
    const Vector3 u = mesh.Coordinates.col(c[1]) - mesh.Coordinates.col(c[0]);
    const Vector3 w = mesh.Coordinates.col(c[2]) - mesh.Coordinates.col(c[1]);
    const double cross = TurnNormals[k].dot(u.cross(w));
    const bool movable = FreeIndex[static_cast<std::size_t>(c[0])] >= 0 ||
                         FreeIndex[static_cast<std::size_t>(c[1])] >= 0 ||
                         FreeIndex[static_cast<std::size_t>(c[2])] >= 0;
    // Straight means nearly going on: a corner that turns back on itself is no T-junction.
    const bool reflex =
      cross < -kStraightCornerSine * u.norm() * w.norm() || (cross < 0 && !(u.dot(w) > 0));
    const bool triangle = mesh.Polygons.Row(Setup.Corners[k].Face).size() == 3;
    if (reflex || !movable || triangle)
    {
      TurnNormals[k].setZero();
    }
    if (triangle)
    {
      EdgeFloors[k] = 0; // planar whatever it does: only its angles are guarded
    }
    if (movable && Options.MinimumCornerAngle > 0 && Options.ConvexityWeight > 0 && u.norm() > 0 &&
        w.norm() > 0)
    {
      // The angle between the corner's edges back to its neighbours; a corner the input has
      // sharper than the limit keeps its own.
      const double input = -u.dot(w) / (u.norm() * w.norm());
      CosineLimits[k] =
        std::max(std::cos(Options.MinimumCornerAngle * M_PI / 180), std::min(1.0, input));
    }
    if (reflex || (!movable && cross < 0) || !(normal.norm() > 0))
    {
      ConvexInInput[static_cast<std::size_t>(Setup.Corners[k].Face)] = 0;
    }
  }
  // A face through one vertex twice has no convex shape: its defect is left as it comes.
  for (Index f = 0; f < mesh.NumPolygons(); ++f)
  {
    std::vector<Index> corners(mesh.Polygons.Row(f).begin(), mesh.Polygons.Row(f).end());
    std::sort(corners.begin(), corners.end());
    if (std::adjacent_find(corners.begin(), corners.end()) != corners.end())
    {
      ConvexInInput[static_cast<std::size_t>(f)] = 0;
    }
  }
}

void Planarizer::AddCoupling(std::vector<std::array<Index, 2>>& couplings, Index a, Index b) const
{
  const Index i = FreeIndex[static_cast<std::size_t>(a)];
  const Index j = FreeIndex[static_cast<std::size_t>(b)];
  if (i >= 0 && j >= 0)
  {
    couplings.push_back({ i, j });
  }
}

void Planarizer::EvaluateConstraints(const Points& x)
{
  ParallelFor(static_cast<Index>(Setup.Constraints.size()),
    [&](Index begin, Index end)
    {
      for (Index k = begin; k < end; ++k)
      {
        const std::size_t sk = static_cast<std::size_t>(k);
        const auto corners = CornersOf(x, sk);
        if (Options.Constraint == PlanarityConstraint::AngleSum)
        {
          EvaluateAngleSum(corners, Values[sk]);
        }
        else if (Scales[sk] > 0)
        {
          EvaluateDiagonal(corners, Scales[sk], Values[sk]);
        }
        else
        {
          // Parallel diagonals: planar whatever they do.
          Values[sk].Value = 0.0;
          for (auto& g : Values[sk].Gradient)
          {
            g.setZero();
          }
        }
      }
    });
}

std::array<double, 2> Planarizer::Objective(const Points& x) const
{
  double close = 0;
  for (std::size_t i = 0; i < FreeVertices.size(); ++i)
  {
    const double d = Feet[i].Normal.dot(x.col(FreeVertices[i]) - Feet[i].Point);
    close += d * d;
  }
  double fair = 0;
  for (const auto& t : Setup.Triples)
  {
    fair += (x.col(t[0]) - 2 * x.col(t[1]) + x.col(t[2])).squaredNorm();
  }
  double anchor = 0;
  for (std::size_t i = 0; i < FreeVertices.size(); ++i)
  {
    const Index v = FreeVertices[i];
    anchor += AnchorScale[i] * (x.col(v) - Mesh.Coordinates.col(v)).squaredNorm();
  }
  double reflex = 0;
  for (std::size_t k = 0; k < Setup.Corners.size(); ++k)
  {
    reflex += TurnWeights[k] * std::pow(std::min(0.0, Turn(x, k, nullptr)), 2) +
              Options.ConvexityWeight * std::pow(std::min(0.0, Shortfall(x, k, nullptr)), 2) +
              AngleWeights[k] * std::pow(std::max(0.0, AngleExcess(x, k, nullptr)), 2);
  }
  return { 0.5 * Options.CloseWeight * close * InvLength2,
    0.5 * Options.FairWeight * fair * InvLength2 + 0.5 * Options.AnchorWeight * anchor +
      0.5 * reflex };
}

double Planarizer::Turn(const Points& x, std::size_t k, std::array<Vector3, 3>* gradient) const
{
  if (TurnNormals[k].squaredNorm() == 0)
  {
    if (gradient)
    {
      gradient->fill(Vector3::Zero());
    }
    return 0.0;
  }
  const auto& c = Setup.Corners[k].Corners;
  return CornerTurn(x.col(c[0]), x.col(c[1]), x.col(c[2]), TurnNormals[k], gradient);
}

double Planarizer::AngleExcess(
  const Points& x, std::size_t k, std::array<Vector3, 3>* gradient) const
{
  const auto& c = Setup.Corners[k].Corners;
  const Vector3 a = x.col(c[0]) - x.col(c[1]);
  const Vector3 b = x.col(c[2]) - x.col(c[1]);
  const double la = a.norm(), lb = b.norm();
  if (CosineLimits[k] > 1 || !(la > 0) || !(lb > 0))
  {
    if (gradient)
    {
      gradient->fill(Vector3::Zero());
    }
    return -1.0;
  }
  const double cosine = a.dot(b) / (la * lb);
  if (gradient)
  {
    (*gradient)[0] = b / (la * lb) - cosine * a / (la * la);
    (*gradient)[2] = a / (la * lb) - cosine * b / (lb * lb);
    (*gradient)[1] = -(*gradient)[0] - (*gradient)[2];
  }
  return cosine - CosineLimits[k];
}

double Planarizer::Shortfall(const Points& x, std::size_t k, std::array<Vector3, 3>* gradient) const
{
  const auto& c = Setup.Corners[k].Corners;
  const Vector3 w = x.col(c[2]) - x.col(c[1]);
  const double length = w.norm();
  const double floor = EdgeFloors[k];
  if (gradient)
  {
    (*gradient)[0].setZero();
    (*gradient)[2] = length > 0 && floor > 0 ? Vector3(w / (length * floor)) : Vector3::Zero();
    (*gradient)[1] = -(*gradient)[2];
  }
  return floor > 0 ? (length - floor) / floor : 0.0;
}

void Planarizer::AddGuardOuter(std::size_t k, double weight, const std::array<Vector3, 3>& dr)
{
  for (int a = 0; a < 3; ++a)
  {
    const Index i = FreeIndex[static_cast<std::size_t>(Setup.Corners[k].Corners[a])];
    for (int b = 0; b <= a && i >= 0; ++b)
    {
      const Index j = FreeIndex[static_cast<std::size_t>(Setup.Corners[k].Corners[b])];
      if (j >= 0)
      {
        System->AddBlock(i, j, weight * dr[a] * dr[b].transpose());
      }
    }
  }
}

Eigen::VectorXd Planarizer::ObjectiveGradient(const Points& x) const
{
  Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * static_cast<Index>(FreeVertices.size()));
  const double wc = Options.CloseWeight * InvLength2;
  for (std::size_t i = 0; i < FreeVertices.size(); ++i)
  {
    const double d = Feet[i].Normal.dot(x.col(FreeVertices[i]) - Feet[i].Point);
    g.segment<3>(3 * static_cast<Index>(i)) +=
      wc * d * Feet[i].Normal + Options.AnchorWeight * AnchorScale[i] *
                                  (x.col(FreeVertices[i]) - Mesh.Coordinates.col(FreeVertices[i]));
  }
  for (std::size_t k = 0; k < Setup.Corners.size(); ++k)
  {
    std::array<Vector3, 3> dt;
    const double turn = Turn(x, k, &dt);
    for (int a = 0; a < 3 && turn < 0; ++a)
    {
      const Index j = FreeIndex[static_cast<std::size_t>(Setup.Corners[k].Corners[a])];
      if (j >= 0)
      {
        g.segment<3>(3 * j) += TurnWeights[k] * turn * dt[a];
      }
    }
    const double shortfall = Shortfall(x, k, &dt);
    for (int a = 1; a < 3 && shortfall < 0; ++a)
    {
      const Index j = FreeIndex[static_cast<std::size_t>(Setup.Corners[k].Corners[a])];
      if (j >= 0)
      {
        g.segment<3>(3 * j) += Options.ConvexityWeight * shortfall * dt[a];
      }
    }
    const double excess = AngleExcess(x, k, &dt);
    for (int a = 0; a < 3 && excess > 0; ++a)
    {
      const Index j = FreeIndex[static_cast<std::size_t>(Setup.Corners[k].Corners[a])];
      if (j >= 0)
      {
        g.segment<3>(3 * j) += AngleWeights[k] * excess * dt[a];
      }
    }
  }
  const double wf = Options.FairWeight * InvLength2;
  constexpr double kCoefficient[3] = { 1, -2, 1 };
  for (const auto& t : Setup.Triples)
  {
    const Vector3 r = x.col(t[0]) - 2 * x.col(t[1]) + x.col(t[2]);
    for (int a = 0; a < 3; ++a)
    {
      const Index j = FreeIndex[static_cast<std::size_t>(t[a])];
      if (j >= 0)
      {
        g.segment<3>(3 * j) += wf * kCoefficient[a] * r;
      }
    }
  }
  return g;
}

void Planarizer::AssembleObjectiveHessian(const Points& x)
{
  System->Zero();
  // Gauss–Newton for the reflex corners, on those that are reflex or nearly so (a step
  // would otherwise not see the hinge coming).
  for (std::size_t k = 0; k < Setup.Corners.size(); ++k)
  {
    std::array<Vector3, 3> dt;
    const double turn = TurnNormals[k].squaredNorm() > 0 ? Turn(x, k, &dt) : 1.0;
    if (turn <= 0.05)
    {
      // The stiffened weight only where the penalty acts; ahead of the hinge the initial.
      AddGuardOuter(k, turn <= 0 ? TurnWeights[k] : Options.ConvexityWeight, dt);
    }
    if (Shortfall(x, k, &dt) <= 0.05)
    {
      AddGuardOuter(k, Options.ConvexityWeight, dt);
    }
    if (AngleExcess(x, k, &dt) >= -0.05)
    {
      AddGuardOuter(k, AngleWeights[k], dt);
    }
  }
  const double wc = Options.CloseWeight * InvLength2;
  for (std::size_t i = 0; i < FreeVertices.size(); ++i)
  {
    System->AddBlock(static_cast<Index>(i), static_cast<Index>(i),
      wc * Feet[i].Normal * Feet[i].Normal.transpose() +
        Options.AnchorWeight * AnchorScale[i] * Matrix3::Identity());
  }
  const double wf = Options.FairWeight * InvLength2;
  constexpr double kCoefficient[3] = { 1, -2, 1 };
  for (const auto& t : Setup.Triples)
  {
    for (int a = 0; a < 3; ++a)
    {
      const Index i = FreeIndex[static_cast<std::size_t>(t[a])];
      for (int b = 0; b <= a; ++b)
      {
        const Index j = FreeIndex[static_cast<std::size_t>(t[b])];
        if (i < 0 || j < 0)
        {
          continue;
        }
        const double w = wf * kCoefficient[a] * kCoefficient[b];
        // A diagonal entry appears once per (a, a); an off-diagonal one once for (a, b).
        System->AddBlock(i, j, w * Matrix3::Identity());
      }
    }
  }
}

void Planarizer::AddConstraintGradient(Eigen::VectorXd& g, int k, double factor) const
{
  for (int a = 0; a < 4; ++a)
  {
    const Index j = ConstraintFree[static_cast<std::size_t>(k)][static_cast<std::size_t>(a)];
    if (j >= 0)
    {
      g.segment<3>(3 * j) += factor * Values[static_cast<std::size_t>(k)].Gradient[a];
    }
  }
}

void Planarizer::AddConstraintOuter(std::size_t k, double rho)
{
  for (int a = 0; a < 4; ++a)
  {
    const Index i = ConstraintFree[k][static_cast<std::size_t>(a)];
    for (int b = 0; b <= a && i >= 0; ++b)
    {
      const Index j = ConstraintFree[k][static_cast<std::size_t>(b)];
      if (j >= 0)
      {
        System->AddBlock(i, j, rho * Values[k].Gradient[a] * Values[k].Gradient[b].transpose());
      }
    }
  }
}

void Planarizer::AddConstraintHessian(const Points& x, std::size_t k, double multiplier)
{
  if (multiplier == 0.0 || !(Scales[k] > 0))
  {
    return;
  }
  const CornerHessian hessian = DiagonalHessian(CornersOf(x, k), Scales[k]);
  for (int a = 0; a < 4; ++a)
  {
    const Index i = ConstraintFree[k][static_cast<std::size_t>(a)];
    for (int b = 0; b <= a && i >= 0; ++b)
    {
      const Index j = ConstraintFree[k][static_cast<std::size_t>(b)];
      if (j >= 0)
      {
        System->AddBlock(i, j, multiplier * hessian[a][b]);
      }
    }
  }
}

double Planarizer::ConstraintNorm(const Points& x, bool squared)
{
  EvaluateConstraints(x);
  double sum = 0;
  for (const auto& v : Values)
  {
    sum += squared ? v.Value * v.Value : std::abs(v.Value);
  }
  return sum;
}

} // namespace planarization
} // namespace pqmesh
