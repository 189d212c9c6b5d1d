#include "Planarization.h"

#include "Error.h"
#include "Parallel.h"
#include "SurfaceLocator.h"
#include "VertexNormals.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <string>

namespace pqmesh
{
namespace
{

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
// Supernodal: the factorisation is the cost of an iteration, and CHOLMOD's is several times
// faster than Eigen's simplicial one on these matrices (planarization.md).
using SparseCholesky = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>;

/// The edges of faces of four or more corners are kept from shrinking below this fraction of
/// their input length (see Shortfall).
constexpr double kShortestEdge = 0.25;
/// Planar iterates without a tenth off the largest angle defect after which the run stops.
constexpr int kStalledSteps = 3;
/// The largest weight a reflex corner's penalty is raised to.
constexpr double kMaxTurnWeight = 1e12;

/// The KKT regularisation δ (constraints are dimensionless, the Hessian is in 1/L²).
constexpr double kDelta = 1e-7;

Matrix3 Cross(const Vector3& v)
{
  Matrix3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// A planarity constraint on four corners (a quad, or a sub-quad of an n-gon).
struct Constraint
{
  std::array<Index, 4> Corners;
};

/// A corner (a, t, b) of a face.
struct FaceCorner
{
  std::array<Index, 3> Corners;
  Index Face;
};

struct ConstraintValue
{
  double Value = 0;
  std::array<Vector3, 4> Gradient;
};

using CornerHessian = std::array<std::array<Matrix3, 4>, 4>;

// DiagonalDistance: c = (d1 × d2)·e / s with d1 = x2 − x0, d2 = x3 − x1, e = x1 − x0 and the
// scale s = |d1 × d2| · (|d1| + |d2|)/2 taken at `frozen`, so that c is a cubic polynomial of
// the coordinates and equals the signed Planarity where x = frozen.
constexpr int kLinear[3][4] = { { -1, 0, 1, 0 }, { 0, -1, 0, 1 }, { -1, 1, 0, 0 } };

double DiagonalScale(const std::array<Vector3, 4>& x)
{
  const Vector3 d1 = x[2] - x[0];
  const Vector3 d2 = x[3] - x[1];
  return d1.cross(d2).norm() * 0.5 * (d1.norm() + d2.norm());
}

void EvaluateDiagonal(const std::array<Vector3, 4>& x, double scale, ConstraintValue& out)
{
  const Vector3 d1 = x[2] - x[0];
  const Vector3 d2 = x[3] - x[1];
  const Vector3 e = x[1] - x[0];
  const double inv = 1.0 / scale;
  out.Value = d1.cross(d2).dot(e) * inv;
  const std::array<Vector3, 3> partial = { d2.cross(e) * inv, e.cross(d1) * inv,
    d1.cross(d2) * inv };
  for (int a = 0; a < 4; ++a)
  {
    out.Gradient[a] =
      kLinear[0][a] * partial[0] + kLinear[1][a] * partial[1] + kLinear[2][a] * partial[2];
  }
}

CornerHessian DiagonalHessian(const std::array<Vector3, 4>& x, double scale)
{
  const Vector3 d1 = x[2] - x[0];
  const Vector3 d2 = x[3] - x[1];
  const Vector3 e = x[1] - x[0];
  const double inv = 1.0 / scale;
  CornerHessian out;
  // Second derivatives in (d1, d2, e): the off-diagonal blocks of a triple product.
  std::array<std::array<Matrix3, 3>, 3> h;
  h[0][0] = h[1][1] = h[2][2] = Matrix3::Zero();
  h[0][1] = -Cross(e) * inv;
  h[0][2] = Cross(d2) * inv;
  h[1][2] = -Cross(d1) * inv;
  h[1][0] = h[0][1].transpose();
  h[2][0] = h[0][2].transpose();
  h[2][1] = h[1][2].transpose();
  for (int a = 0; a < 4; ++a)
  {
    for (int b = 0; b < 4; ++b)
    {
      Matrix3 block = Matrix3::Zero();
      for (int p = 0; p < 3; ++p)
      {
        for (int q = 0; q < 3; ++q)
        {
          const int coefficient = kLinear[p][a] * kLinear[q][b];
          if (coefficient != 0)
          {
            block += coefficient * h[p][q];
          }
        }
      }
      out[a][b] = block;
    }
  }
  return out;
}

// AngleSum: c = Σ α_i − 2π, α_i in [0, π] between the edges at corner i (4.27, 4.28).
void EvaluateAngleSum(const std::array<Vector3, 4>& x, ConstraintValue& out)
{
  out.Value = -2.0 * M_PI;
  for (auto& g : out.Gradient)
  {
    g.setZero();
  }
  for (int i = 0; i < 4; ++i)
  {
    const int prev = (i + 3) % 4;
    const int next = (i + 1) % 4;
    const Vector3 u = x[prev] - x[i];
    const Vector3 w = x[next] - x[i];
    const Vector3 n = u.cross(w);
    const double nn = n.norm();
    out.Value += std::atan2(nn, u.dot(w));
    if (nn == 0.0)
    {
      continue; // a straight or folded corner: no direction to move it by
    }
    const Vector3 unit = n / nn;
    // Turning u towards w closes the angle, turning w away from u opens it.
    const Vector3 du = -unit.cross(u) / u.squaredNorm();
    const Vector3 dw = unit.cross(w) / w.squaredNorm();
    out.Gradient[prev] += du;
    out.Gradient[next] += dw;
    out.Gradient[i] -= du + dw;
  }
}

// Convexity of a corner (a, t, b) of a face with normal n (frozen): s = n·(u × w) / (|u| |w|)
// with u = t − a, w = b − t, the sine of its turning angle, negative where it is reflex. It does
// not depend on the edges' lengths, so shortening an edge never looks like a repair; 0 (and no
// gradient) for a collapsed edge.
double CornerTurn(const Vector3& a, const Vector3& t, const Vector3& b, const Vector3& normal,
  std::array<Vector3, 3>* gradient)
{
  const Vector3 u = t - a;
  const Vector3 w = b - t;
  const double lu2 = u.squaredNorm();
  const double lw2 = w.squaredNorm();
  if (!(lu2 > 0 && lw2 > 0))
  {
    if (gradient)
    {
      gradient->fill(Vector3::Zero());
    }
    return 0.0;
  }
  const double scale = std::sqrt(lu2 * lw2);
  const double turn = normal.dot(u.cross(w)) / scale;
  if (gradient)
  {
    const Vector3 du = w.cross(normal) / scale - turn * u / lu2;
    const Vector3 dw = normal.cross(u) / scale - turn * w / lw2;
    (*gradient)[0] = -du;
    (*gradient)[1] = du - dw;
    (*gradient)[2] = dw;
  }
  return turn;
}

/// The lower triangle of a symmetric matrix with 3×3 blocks per free vertex, in Eigen's
/// compressed column format. The pattern is built once; values are written in place.
class SymmetricSystem
{
public:
  SymmetricSystem(Index numFree, const std::vector<std::array<Index, 2>>& couplings)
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

  void Zero() { std::fill_n(Matrix.valuePtr(), Matrix.nonZeros(), 0.0); }

  /// H_ij += block (and H_ji += blockᵀ, implied by symmetry).
  void AddBlock(Index i, Index j, const Matrix3& block)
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

/// Closest points on the reference with its interpolated normals; one locator per worker.
class ReferenceProjector
{
public:
  explicit ReferenceProjector(const TriangleMesh& reference)
    : Reference(reference)
    , Normals(ComputeVertexNormals(reference))
  {
  }

  struct Foot
  {
    Vector3 Point;
    Vector3 Normal;
    double Distance = 0;
  };

  void Project(const Points& x, const std::vector<Index>& vertices, std::vector<Foot>& feet)
  {
    feet.resize(vertices.size());
    ParallelFor(
      static_cast<Index>(vertices.size()),
      [&](Index begin, Index end)
      {
        std::unique_ptr<SurfaceLocator> locator = Acquire();
        for (Index i = begin; i < end; ++i)
        {
          const SurfacePoint p = locator->Locate(x.col(vertices[static_cast<std::size_t>(i)]));
          Foot& foot = feet[static_cast<std::size_t>(i)];
          const Face& face = Reference.GetFace(p.Face);
          Vector3 n = p.Barycentric[0] * Normals.col(face[0]) +
                      p.Barycentric[1] * Normals.col(face[1]) +
                      p.Barycentric[2] * Normals.col(face[2]);
          foot.Normal = n.norm() > 0 ? Vector3(n.normalized()) : Reference.FaceNormal(p.Face);
          foot.Point = p.Position;
          foot.Distance = p.Distance;
        }
        Release(std::move(locator));
      },
      256);
  }

private:
  std::unique_ptr<SurfaceLocator> Acquire()
  {
    {
      std::lock_guard<std::mutex> lock(PoolMutex);
      if (!Pool.empty())
      {
        auto locator = std::move(Pool.back());
        Pool.pop_back();
        return locator;
      }
    }
    return std::make_unique<SurfaceLocator>(Reference);
  }
  void Release(std::unique_ptr<SurfaceLocator> locator)
  {
    std::lock_guard<std::mutex> lock(PoolMutex);
    Pool.push_back(std::move(locator));
  }

  const TriangleMesh& Reference;
  Points Normals;
  std::mutex PoolMutex;
  std::vector<std::unique_ptr<SurfaceLocator>> Pool;
};

/// Directed boundary edges of a polygon mesh: those whose reverse no face has.
std::vector<std::array<Index, 2>> BoundaryEdges(const PolygonMesh& mesh)
{
  std::vector<std::array<Index, 2>> directed;
  for (Index f = 0; f < mesh.NumPolygons(); ++f)
  {
    const Span<Index> corners = mesh.Polygons.Row(f);
    for (std::size_t i = 0; i < corners.size(); ++i)
    {
      directed.push_back({ corners[i], corners[(i + 1) % corners.size()] });
    }
  }
  std::vector<std::array<Index, 2>> sorted = directed;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::array<Index, 2>> boundary;
  for (const auto& e : directed)
  {
    if (!std::binary_search(sorted.begin(), sorted.end(), std::array<Index, 2>{ e[1], e[0] }))
    {
      boundary.push_back(e);
    }
  }
  return boundary;
}

template<std::size_t N>
bool Distinct(std::array<Index, N> vertices)
{
  std::sort(vertices.begin(), vertices.end());
  return std::adjacent_find(vertices.begin(), vertices.end()) == vertices.end();
}

struct Problem
{
  std::vector<std::array<Index, 3>> Triples; ///< (v⁻, v, v⁺) of the fairness term
  std::vector<Constraint> Constraints;
  std::vector<FaceCorner> Corners;
  std::vector<char> Fixed;
};

void CheckInput(const PolygonMesh& mesh, const TriangleMesh& reference,
  const std::vector<std::array<Index, 2>>& lineIds, const PlanarizationOptions& options)
{
  const Index nv = mesh.NumPoints();
  if (reference.NumFaces() == 0)
  {
    throw InputError("the reference surface has no faces");
  }
  if (!mesh.Coordinates.allFinite())
  {
    throw InputError("the mesh to planarize has non-finite coordinates");
  }
  for (Index f = 0; f < mesh.NumPolygons(); ++f)
  {
    const Span<Index> corners = mesh.Polygons.Row(f);
    for (std::size_t i = 0; i < corners.size(); ++i)
    {
      if (corners[i] < 0 || corners[i] >= nv)
      {
        throw InputError("face " + std::to_string(f) + " has corner " + std::to_string(corners[i]) +
                         ", out of range (" + std::to_string(nv) + " points)");
      }
    }
    if (corners.size() < 3)
    {
      throw InputError("face " + std::to_string(f) + " has fewer than three corners");
    }
  }
  if (!lineIds.empty() && static_cast<Index>(lineIds.size()) != nv)
  {
    throw InputError("LineIds has " + std::to_string(lineIds.size()) + " entries for " +
                     std::to_string(nv) + " points");
  }
  if (!options.FixedMask.empty() && static_cast<Index>(options.FixedMask.size()) != nv)
  {
    throw InputError("the fixed-vertex mask has " + std::to_string(options.FixedMask.size()) +
                     " entries for " + std::to_string(nv) + " points");
  }
  if (!(options.CloseWeight >= 0) || !(options.FairWeight >= 0) || !(options.AnchorWeight >= 0) ||
      !std::isfinite(options.CloseWeight) || !std::isfinite(options.FairWeight) ||
      !std::isfinite(options.AnchorWeight))
  {
    throw InputError("planarization weights must be finite and non-negative");
  }
  if (!(options.ConvexityWeight >= 0) || !std::isfinite(options.ConvexityWeight))
  {
    throw InputError("the convexity weight must be finite and non-negative");
  }
  if (!(options.CornerAngle >= 0 && options.CornerAngle <= 180))
  {
    throw InputError("the corner angle must be in [0, 180] degrees");
  }
  if (!(options.Tolerance > 0) || !(options.ConstraintTolerance > 0))
  {
    throw InputError("planarization tolerances must be positive");
  }
  if (options.MaxIterations < 0)
  {
    throw InputError("the iteration limit must not be negative");
  }
}

Problem SetUp(const PolygonMesh& mesh, const std::vector<std::array<Index, 2>>& lineIds,
  const PlanarizationOptions& options)
{
  const Index nv = mesh.NumPoints();
  const Points& x = mesh.Coordinates;
  Problem problem;
  // Constraints: a quad, or every consecutive 4-tuple of an n-gon.
  for (Index f = 0; f < mesh.NumPolygons(); ++f)
  {
    const Span<Index> c = mesh.Polygons.Row(f);
    const std::size_t n = c.size();
    if (n < 4)
    {
      continue;
    }
    const std::size_t tuples = n == 4 ? 1 : n;
    for (std::size_t i = 0; i < tuples; ++i)
    {
      const std::array<Index, 4> tuple = { c[i], c[(i + 1) % n], c[(i + 2) % n], c[(i + 3) % n] };
      if (Distinct(tuple))
      {
        problem.Constraints.push_back({ tuple });
      } // else a polygon pinched at a vertex: that 4-tuple is planar by itself
    }
  }
  // Every corner of a polygon is a candidate for the convexity guard (the planarizer leaves out
  // those reflex in the input): planarity alone lets T-junctions fold into their faces.
  for (Index f = 0; f < mesh.NumPolygons(); ++f)
  {
    const Span<Index> c = mesh.Polygons.Row(f);
    const std::size_t n = c.size();
    for (std::size_t i = 0; i < n && n >= 4; ++i)
    {
      const std::array<Index, 3> corner = { c[(i + n - 1) % n], c[i], c[(i + 1) % n] };
      if (corner[0] != corner[2])
      {
        problem.Corners.push_back({ corner, f });
      }
    }
  }
  // Neighbours of each vertex, and which pairs of them share a face at the vertex.
  std::vector<std::vector<Index>> neighbors(static_cast<std::size_t>(nv));
  std::vector<std::vector<std::array<Index, 2>>> coFace(static_cast<std::size_t>(nv));
  for (Index f = 0; f < mesh.NumPolygons(); ++f)
  {
    const Span<Index> c = mesh.Polygons.Row(f);
    const std::size_t n = c.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const Index v = c[i];
      const Index prev = c[(i + n - 1) % n];
      const Index next = c[(i + 1) % n];
      neighbors[static_cast<std::size_t>(v)].push_back(prev);
      neighbors[static_cast<std::size_t>(v)].push_back(next);
      coFace[static_cast<std::size_t>(v)].push_back({ std::min(prev, next), std::max(prev, next) });
    }
  }
  for (auto& list : neighbors)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  // Boundary: each boundary vertex's incoming and outgoing boundary edge.
  const std::vector<std::array<Index, 2>> boundary = BoundaryEdges(mesh);
  std::vector<Index> boundaryNext(static_cast<std::size_t>(nv), kInvalidIndex);
  std::vector<Index> boundaryPrev(static_cast<std::size_t>(nv), kInvalidIndex);
  std::vector<int> boundaryDegree(static_cast<std::size_t>(nv), 0);
  std::vector<int> boundaryOut(static_cast<std::size_t>(nv), 0);
  for (const auto& e : boundary)
  {
    boundaryNext[static_cast<std::size_t>(e[0])] = e[1];
    boundaryPrev[static_cast<std::size_t>(e[1])] = e[0];
    ++boundaryDegree[static_cast<std::size_t>(e[0])];
    ++boundaryDegree[static_cast<std::size_t>(e[1])];
    ++boundaryOut[static_cast<std::size_t>(e[0])];
  }
  const double cornerCosine = std::cos(options.CornerAngle * M_PI / 180.0);
  auto boundaryTurnIsSmall = [&](Index v)
  {
    const Vector3 in = x.col(v) - x.col(boundaryPrev[static_cast<std::size_t>(v)]);
    const Vector3 out = x.col(boundaryNext[static_cast<std::size_t>(v)]) - x.col(v);
    const double norms = in.norm() * out.norm();
    return norms > 0 && in.dot(out) >= cornerCosine * norms;
  };
  for (Index v = 0; v < nv; ++v)
  {
    const std::size_t sv = static_cast<std::size_t>(v);
    // A vertex the boundary passes once has one edge in and one out; any other count (a
    // pinched or non-manifold input) gets no rows through it.
    if (boundaryDegree[sv] == 2 && boundaryOut[sv] != 1)
    {
      continue;
    }
    if (boundaryDegree[sv] == 2)
    {
      if (boundaryTurnIsSmall(v))
      {
        problem.Triples.push_back({ boundaryPrev[sv], v, boundaryNext[sv] });
      }
    }
    else if (boundaryDegree[sv] != 0)
    {
      continue; // a vertex the boundary passes twice: no rows through it
    }
    const std::vector<Index>& around = neighbors[sv];
    if (!lineIds.empty())
    {
      for (int family = 0; family < 2; ++family)
      {
        const Index line = lineIds[sv][static_cast<std::size_t>(family)];
        if (line == kInvalidIndex)
        {
          continue;
        }
        std::vector<Index> along;
        for (Index u : around)
        {
          if (lineIds[static_cast<std::size_t>(u)][static_cast<std::size_t>(family)] == line)
          {
            along.push_back(u);
          }
        }
        if (along.size() == 2 && !(boundaryDegree[sv] == 2 &&
                                   (along[0] == boundaryPrev[sv] || along[0] == boundaryNext[sv]) &&
                                   (along[1] == boundaryPrev[sv] || along[1] == boundaryNext[sv])))
        {
          problem.Triples.push_back({ along[0], v, along[1] });
        }
      }
    }
    else if (boundaryDegree[sv] == 0 && around.size() == 4)
    {
      // Rows and columns: at a regular vertex, the neighbours that share no face with v.
      std::vector<std::array<Index, 2>>& faces = coFace[sv];
      std::sort(faces.begin(), faces.end());
      for (std::size_t a = 0; a < 4; ++a)
      {
        for (std::size_t b = a + 1; b < 4; ++b)
        {
          const std::array<Index, 2> pair = { around[a], around[b] };
          if (!std::binary_search(faces.begin(), faces.end(), pair))
          {
            // Each of the two opposite pairs is found once.
            problem.Triples.push_back({ around[a], v, around[b] });
          }
        }
      }
    }
  }
  // Fixed vertices.
  problem.Fixed.assign(static_cast<std::size_t>(nv), 0);
  std::vector<char> used(static_cast<std::size_t>(nv), 0);
  for (Index v : mesh.Polygons.Values)
  {
    used[static_cast<std::size_t>(v)] = 1;
  }
  for (Index v = 0; v < nv; ++v)
  {
    const std::size_t sv = static_cast<std::size_t>(v);
    bool fixed = !used[sv] || (!options.FixedMask.empty() && options.FixedMask[sv] != 0);
    if (boundaryDegree[sv] != 0 && options.Fix == FixedVertices::Boundary)
    {
      fixed = true;
    }
    if (boundaryDegree[sv] != 0 && options.Fix == FixedVertices::Corners &&
        (boundaryDegree[sv] != 2 || boundaryOut[sv] != 1 || !boundaryTurnIsSmall(v)))
    {
      fixed = true;
    }
    problem.Fixed[sv] = fixed ? 1 : 0;
  }
  return problem;
}

/// The optimisation state shared by both solvers.
class Planarizer
{
public:
  Planarizer(const PolygonMesh& mesh, const TriangleMesh& reference, Problem problem,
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
    ConvexInInput.assign(static_cast<std::size_t>(mesh.NumPolygons()), 1);
    EdgeFloors.resize(Setup.Corners.size());
    for (std::size_t k = 0; k < Setup.Corners.size(); ++k)
    {
      EdgeFloors[k] = kShortestEdge * (mesh.Coordinates.col(Setup.Corners[k].Corners[2]) -
                                        mesh.Coordinates.col(Setup.Corners[k].Corners[1]))
                                        .norm();
      const Span<Index> face = mesh.Polygons.Row(Setup.Corners[k].Face);
      Vector3 normal = Vector3::Zero();
      for (std::size_t i = 0; i < face.size(); ++i)
      {
        normal +=
          mesh.Coordinates.col(face[i]).cross(mesh.Coordinates.col(face[(i + 1) % face.size()]));
      }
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
      if (reflex || !movable)
      {
        TurnNormals[k].setZero();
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

  PlanarizationResult Run(const ProgressCallback& progress)
  {
    PlanarizationResult result;
    Points x = Mesh.Coordinates;
    const Index numFree = static_cast<Index>(FreeVertices.size());
    const bool penalty = Options.Solver == PlanarizationSolver::Penalty;
    double rho = 10.0; // penalty weight
    double nu = 0.0;   // merit weight
    double mu = 1e-6;  // damping, in units of the closeness Hessian
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(static_cast<Index>(Setup.Constraints.size()));
    SparseCholesky solver;
    solver.cholmod().print = 0; // a failed factorisation is expected and handled: no messages
    // AMD only: as fast as METIS here (planarization.md) and its analysis is cheaper.
    solver.cholmod().nmethods = 1;
    solver.cholmod().method[0].ordering = CHOLMOD_AMD;
    bool analysed = false;
    double lastStep = 0;
    double smallestDefect = std::numeric_limits<double>::infinity(); // over planar iterates
    int stalled = 0; // planar iterates since the angle defect last fell by a tenth
    for (int iteration = 0;; ++iteration)
    {
      ReportProgress(
        progress, std::min(1.0, iteration / std::max(1.0, 1.0 * Options.MaxIterations)));
      Project(x);
      PlanarizationStep step = Measure(x);
      step.StepLength = lastStep;
      step.Weight = penalty ? rho : nu;
      result.History.push_back(step);
      result.Iterations = iteration;
      // DiagonalDistance constraints are the signed Planarity: Tolerance covers them. The
      // angle defect too: a planar face bent at a straight corner (a T-junction) has a tiny
      // Planarity but a defect of the order of the bend, which more steps remove.
      if (step.MaxPlanarity <= Options.Tolerance &&
          (Options.Constraint != PlanarityConstraint::AngleSum ||
            step.MaxConstraint <= Options.ConstraintTolerance))
      {
        // Without the convexity penalty nothing keeps a T-junction's corner from folding: the
        // stop is on planarity alone then, as the thesis' is.
        if (step.MaxAngleDefect <= Options.ConstraintTolerance || Options.ConvexityWeight == 0)
        {
          result.Converged = true;
          break;
        }
        if (StiffenReflexCorners(x))
        {
          stalled = 0;
        }
        else if (step.MaxAngleDefect < 0.9 * smallestDefect)
        {
          smallestDefect = step.MaxAngleDefect;
          stalled = 0;
        }
        else if (++stalled >= kStalledSteps)
        {
          break; // planar, but faces the input's net cannot keep convex (planarization.md)
        }
      }
      if (iteration >= Options.MaxIterations || numFree == 0)
      {
        break;
      }
      // Measure froze the scales and evaluated the constraints at x.
      const bool hessian = !penalty && Options.Constraint == PlanarityConstraint::DiagonalDistance;
      Eigen::VectorXd gradient = ObjectiveGradient(x);
      if (penalty)
      {
        const double before = Penalized(x, rho);
        for (int i = 0; i < static_cast<int>(Values.size()); ++i)
        {
          AddConstraintGradient(gradient, i, rho * Values[static_cast<std::size_t>(i)].Value);
        }
        bool accepted = false;
        for (int attempt = 0; attempt < 30 && !accepted; ++attempt)
        {
          EvaluateConstraints(x); // a rejected trial left its own values behind
          AssembleObjectiveHessian(x);
          for (std::size_t k = 0; k < Values.size(); ++k)
          {
            AddConstraintOuter(k, rho);
          }
          System->AddDiagonal(mu * InvLength2);
          if (!Factorize(solver, analysed))
          {
            mu = std::max(mu * 10.0, 1e-4);
            continue;
          }
          const Eigen::VectorXd h = -solver.solve(gradient);
          if (solver.info() != Eigen::Success)
          {
            throw NumericalError("planarization: the sparse solve failed");
          }
          Points trial = Apply(x, h, 1.0);
          if (h.allFinite() && Penalized(trial, rho) < before)
          {
            x = std::move(trial);
            accepted = true;
            mu = std::max(mu / 3.0, 1e-12);
          }
          else
          {
            mu *= 4.0;
          }
        }
        if (!accepted)
        {
          break; // stagnation: reported by Converged = false and the history
        }
        lastStep = 1.0;
        // Raise ρ when the step did not halve the violation.
        const double previous = step.MaxConstraint;
        EvaluateConstraints(x);
        double now = 0;
        for (const auto& value : Values)
        {
          now = std::max(now, std::abs(value.Value));
        }
        if (now > 0.5 * previous)
        {
          rho = std::min(rho * 10.0, 1e14);
        }
      }
      else
      {
        // Newton–KKT: [H Jᵀ; J −δI] [h; λ⁺] = [−∇f; −c]. With the regularisation δ the second
        // row gives λ⁺ = (J h + c) / δ, and the first becomes the positive definite system
        // (H + JᵀJ / δ) h = −∇f − Jᵀc / δ, which a Cholesky factorisation solves; it fails
        // exactly when the KKT matrix has the wrong inertia, and H is shifted until it does not.
        const Index m = static_cast<Index>(Values.size());
        const double inverseDelta = 1.0 / kDelta;
        Eigen::VectorXd rhs = -gradient;
        for (Index k = 0; k < m; ++k)
        {
          AddConstraintGradient(rhs, k, -inverseDelta * Values[static_cast<std::size_t>(k)].Value);
        }
        bool factorised = false;
        double shift = mu;
        for (int attempt = 0; attempt < 12 && !factorised; ++attempt)
        {
          AssembleObjectiveHessian(x);
          if (hessian)
          {
            for (std::size_t k = 0; k < Values.size(); ++k)
            {
              AddConstraintHessian(x, k, lambda[static_cast<Index>(k)]);
            }
          }
          System->AddDiagonal(shift * InvLength2);
          for (std::size_t k = 0; k < Values.size(); ++k)
          {
            AddConstraintOuter(k, inverseDelta);
          }
          factorised = Factorize(solver, analysed);
          if (!factorised)
          {
            shift = std::max(shift * 10.0, 1e-4);
          }
        }
        if (!factorised)
        {
          throw NumericalError("planarization: no shift of the Hessian makes the KKT system "
                               "factorisable (are some faces degenerate?)");
        }
        const Eigen::VectorXd h = solver.solve(rhs);
        if (solver.info() != Eigen::Success || !h.allFinite())
        {
          throw NumericalError("planarization: the KKT system is singular");
        }
        Eigen::VectorXd multipliers(m);
        for (Index k = 0; k < m; ++k)
        {
          double along = Values[static_cast<std::size_t>(k)].Value;
          for (int a = 0; a < 4; ++a)
          {
            const Index j =
              ConstraintFree[static_cast<std::size_t>(k)][static_cast<std::size_t>(a)];
            if (j >= 0)
            {
              along += Values[static_cast<std::size_t>(k)].Gradient[a].dot(h.segment<3>(3 * j));
            }
          }
          multipliers[k] = along * inverseDelta;
        }
        nu = std::max(nu, 1.5 * (m > 0 ? multipliers.cwiseAbs().maxCoeff() : 0.0) + 1e-3);
        const double before = Merit(x, nu);
        double length = 1.0;
        bool accepted = false;
        for (int attempt = 0; attempt < 20; ++attempt, length *= 0.5)
        {
          Points trial = Apply(x, h, length);
          if (Merit(trial, nu) < before)
          {
            x = std::move(trial);
            accepted = true;
            break;
          }
        }
        if (!accepted)
        {
          break;
        }
        lastStep = length;
        lambda += length * (multipliers - lambda);
        mu = shift > mu ? shift : std::max(mu / 3.0, 1e-12);
      }
    }
    ReportProgress(progress, 1.0);
    result.Mesh.Coordinates = x;
    result.Mesh.Polygons = Mesh.Polygons;
    result.Quality = MeasurePolygonMesh(result.Mesh);
    const Index nv = Mesh.NumPoints();
    result.Displacement.resize(static_cast<std::size_t>(nv));
    for (Index v = 0; v < nv; ++v)
    {
      result.Displacement[static_cast<std::size_t>(v)] =
        (x.col(v) - Mesh.Coordinates.col(v)).norm();
    }
    std::vector<Index> all(static_cast<std::size_t>(nv));
    std::iota(all.begin(), all.end(), 0);
    std::vector<ReferenceProjector::Foot> feet;
    Projector.Project(x, all, feet);
    result.Closeness.resize(feet.size());
    for (std::size_t v = 0; v < feet.size(); ++v)
    {
      result.Closeness[v] = feet[v].Distance;
    }
    result.NumFixed = nv - numFree;
    result.NumConstraints = static_cast<Index>(Setup.Constraints.size());
    result.NumFairnessTriples = static_cast<Index>(Setup.Triples.size());
    return result;
  }

private:
  void AddCoupling(std::vector<std::array<Index, 2>>& couplings, Index a, Index b) const
  {
    const Index i = FreeIndex[static_cast<std::size_t>(a)];
    const Index j = FreeIndex[static_cast<std::size_t>(b)];
    if (i >= 0 && j >= 0)
    {
      couplings.push_back({ i, j });
    }
  }

  /// False for a zero pivot (the caller shifts the Hessian and tries again).
  bool Factorize(SparseCholesky& solver, bool& analysed)
  {
    if (!analysed)
    {
      solver.analyzePattern(System->Matrix);
      analysed = true;
    }
    solver.factorize(System->Matrix);
    return solver.info() == Eigen::Success;
  }

  void Project(const Points& x) { Projector.Project(x, FreeVertices, Feet); }

  std::array<Vector3, 4> CornersOf(const Points& x, std::size_t k) const
  {
    const auto& c = Setup.Constraints[k].Corners;
    return { x.col(c[0]), x.col(c[1]), x.col(c[2]), x.col(c[3]) };
  }

  void FreezeScales(const Points& x)
  {
    for (std::size_t k = 0; k < Setup.Constraints.size(); ++k)
    {
      Scales[k] = DiagonalScale(CornersOf(x, k));
    }
  }

  void EvaluateConstraints(const Points& x)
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

  /// ½ wclose Σ ⟨v − p, n⟩² / L² and ½ wfair Σ ‖second difference‖² / L².
  std::array<double, 2> Objective(const Points& x) const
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
                Options.ConvexityWeight * std::pow(std::min(0.0, Shortfall(x, k, nullptr)), 2);
    }
    return { 0.5 * Options.CloseWeight * close * InvLength2,
      0.5 * Options.FairWeight * fair * InvLength2 + 0.5 * Options.AnchorWeight * anchor +
        0.5 * reflex };
  }

  /// The turn of guarded corner k (see CornerTurn); 0 for an unguarded one or a collapsed edge.
  double Turn(const Points& x, std::size_t k, std::array<Vector3, 3>* gradient) const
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

  /// How much shorter than kShortestEdge of its input length the edge (t, b) of corner k is,
  /// relative to that length; non-negative when it is not. Planarity alone is met by
  /// collapsing the short edge of a quad with a straight corner (its diagonals then meet), so
  /// the edges of guarded faces are kept from shrinking to nothing.
  double Shortfall(const Points& x, std::size_t k, std::array<Vector3, 3>* gradient) const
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

  /// Adds weight · ∇r ∇rᵀ of a guard r over the corner's vertices (Gauss–Newton).
  void AddGuardOuter(std::size_t k, double weight, const std::array<Vector3, 3>& dr)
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

  Eigen::VectorXd ObjectiveGradient(const Points& x) const
  {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * static_cast<Index>(FreeVertices.size()));
    const double wc = Options.CloseWeight * InvLength2;
    for (std::size_t i = 0; i < FreeVertices.size(); ++i)
    {
      const double d = Feet[i].Normal.dot(x.col(FreeVertices[i]) - Feet[i].Point);
      g.segment<3>(3 * static_cast<Index>(i)) +=
        wc * d * Feet[i].Normal +
        Options.AnchorWeight * AnchorScale[i] *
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

  void AssembleObjectiveHessian(const Points& x)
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

  void AddConstraintGradient(Eigen::VectorXd& g, int k, double factor) const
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

  /// ρ gᵀg over the constraint's free corners (Gauss–Newton).
  void AddConstraintOuter(std::size_t k, double rho)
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

  /// λ_k ∇²c_k of a DiagonalDistance constraint.
  void AddConstraintHessian(const Points& x, std::size_t k, double multiplier)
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

  Points Apply(const Points& x, const Eigen::VectorXd& h, double length) const
  {
    Points moved = x;
    for (std::size_t i = 0; i < FreeVertices.size(); ++i)
    {
      moved.col(FreeVertices[i]) += length * h.segment<3>(3 * static_cast<Index>(i));
    }
    return moved;
  }

  double ConstraintNorm(const Points& x, bool squared)
  {
    EvaluateConstraints(x);
    double sum = 0;
    for (const auto& v : Values)
    {
      sum += squared ? v.Value * v.Value : std::abs(v.Value);
    }
    return sum;
  }

  double Penalized(const Points& x, double rho)
  {
    const auto f = Objective(x);
    return f[0] + f[1] + 0.5 * rho * ConstraintNorm(x, true);
  }

  double Merit(const Points& x, double nu)
  {
    const auto f = Objective(x);
    return f[0] + f[1] + nu * ConstraintNorm(x, false);
  }

  /// A quadratic penalty leaves a corner reflex by about force / weight, and a planar face
  /// with a reflex corner keeps an angle defect of twice its turn: at a planar iterate, the
  /// weight of every reflex guarded corner of a face still over the angle-defect tolerance is
  /// raised a hundredfold (up to kMaxTurnWeight), so the penalty tends to the hard constraint
  /// where it is needed and nowhere else. False when nothing was raised.
  bool StiffenReflexCorners(const Points& x)
  {
    bool raised = false;
    std::vector<double> defects(static_cast<std::size_t>(Mesh.NumPolygons()), -1.0);
    for (std::size_t k = 0; k < Setup.Corners.size(); ++k)
    {
      const std::size_t face = static_cast<std::size_t>(Setup.Corners[k].Face);
      if (!(TurnWeights[k] > 0 && TurnWeights[k] < kMaxTurnWeight) || !ConvexInInput[face] ||
          !Movable[face] || !(Turn(x, k, nullptr) < 0))
      {
        continue;
      }
      if (defects[face] < 0)
      {
        defects[face] = std::abs(PolygonAngleDefect(x, Mesh.Polygons.Row(Setup.Corners[k].Face)));
      }
      if (defects[face] > Options.ConstraintTolerance)
      {
        TurnWeights[k] = std::min(100.0 * TurnWeights[k], kMaxTurnWeight);
        raised = true;
      }
    }
    return raised;
  }

  PlanarizationStep Measure(const Points& x)
  {
    PlanarizationStep step;
    FreezeScales(x);
    const auto f = Objective(x);
    step.Closeness = f[0];
    step.Fairness = f[1];
    double sum = 0;
    Index counted = 0;
    for (Index face = 0; face < Mesh.NumPolygons(); ++face)
    {
      const Span<Index> c = Mesh.Polygons.Row(face);
      if (c.size() < 4 || !Movable[static_cast<std::size_t>(face)])
      {
        continue;
      }
      const double p = PolygonPlanarity(x, c);
      step.MaxPlanarity = std::max(step.MaxPlanarity, p);
      sum += p;
      ++counted;
      if (ConvexInInput[static_cast<std::size_t>(face)])
      {
        step.MaxAngleDefect = std::max(step.MaxAngleDefect, std::abs(PolygonAngleDefect(x, c)));
      }
    }
    step.MeanPlanarity = counted > 0 ? sum / counted : 0.0;
    EvaluateConstraints(x); // with the scales frozen at x above: the step starts from these
    for (const auto& v : Values)
    {
      step.MaxConstraint = std::max(step.MaxConstraint, std::abs(v.Value));
    }
    return step;
  }

  const PlanarizationOptions& Options;
  const PolygonMesh& Mesh;
  Problem Setup;
  ReferenceProjector Projector;
  std::vector<Index> FreeVertices;
  std::vector<Index> FreeIndex;
  std::vector<std::array<Index, 4>> ConstraintFree;
  std::vector<char> Movable; ///< per face: has a free corner
  /// Per face: every corner convex or straight in the input (see TurnNormals).
  std::vector<char> ConvexInInput;
  std::unique_ptr<SymmetricSystem> System;
  std::vector<ConstraintValue> Values;
  std::vector<double> Scales;
  std::vector<Vector3> TurnNormals; ///< the guarded corners' frozen face normals (0: unguarded)
  std::vector<double> EdgeFloors;   ///< kShortestEdge of the input length of each corner's edge
  std::vector<double> TurnWeights;  ///< their convexity weights (see StiffenReflexCorners)
  std::vector<ReferenceProjector::Foot> Feet;
  double InvLength2 = 1;
  std::vector<double> AnchorScale; ///< 1 / (shortest edge)² per free vertex
};

} // namespace

double PlanarizationResult::MeanCloseness() const
{
  return Closeness.empty()
           ? 0.0
           : std::accumulate(Closeness.begin(), Closeness.end(), 0.0) / Closeness.size();
}

double PlanarizationResult::MaxCloseness() const
{
  return Closeness.empty() ? 0.0 : *std::max_element(Closeness.begin(), Closeness.end());
}

PlanarizationResult PlanarizeMesh(const PolygonMesh& mesh, const TriangleMesh& reference,
  const std::vector<std::array<Index, 2>>& lineIds, const PlanarizationOptions& options,
  const ProgressCallback& progress)
{
  CheckInput(mesh, reference, lineIds, options);
  if (mesh.NumPolygons() == 0)
  {
    // Nothing to planarize (stage 5 finds no faces where no lines cross, e.g. on a sphere).
    PlanarizationResult result;
    result.Mesh = mesh;
    result.Quality = MeasurePolygonMesh(mesh);
    result.Displacement.assign(static_cast<std::size_t>(mesh.NumPoints()), 0.0);
    ReferenceProjector projector(reference);
    std::vector<Index> all(static_cast<std::size_t>(mesh.NumPoints()));
    std::iota(all.begin(), all.end(), 0);
    std::vector<ReferenceProjector::Foot> feet;
    projector.Project(mesh.Coordinates, all, feet);
    for (const auto& foot : feet)
    {
      result.Closeness.push_back(foot.Distance);
    }
    result.History.push_back({});
    result.Converged = true;
    result.NumFixed = mesh.NumPoints();
    result.ReferenceDiagonal = reference.BoundingBox().diagonal().norm();
    return result;
  }
  // A corner repeated next to itself (an edge of length zero) is one corner to the optimiser;
  // the output keeps the faces as they came.
  PolygonMesh working;
  working.Coordinates = mesh.Coordinates;
  for (Index f = 0; f < mesh.NumPolygons(); ++f)
  {
    const Span<Index> c = mesh.Polygons.Row(f);
    const std::size_t before = working.Polygons.Values.size();
    for (std::size_t i = 0; i < c.size(); ++i)
    {
      if (c[i] != c[(i + 1) % c.size()])
      {
        working.Polygons.Values.push_back(c[i]);
      }
    }
    if (working.Polygons.Values.size() - before < 3)
    {
      working.Polygons.Values.resize(before); // nothing left to planarize
      continue;
    }
    working.Polygons.Offsets.push_back(static_cast<Index>(working.Polygons.Values.size()));
  }
  Planarizer planarizer(working, reference, SetUp(working, lineIds, options), options);
  PlanarizationResult result = planarizer.Run(progress);
  result.Mesh.Polygons = mesh.Polygons;
  result.Quality = MeasurePolygonMesh(result.Mesh);
  result.ReferenceDiagonal = reference.BoundingBox().diagonal().norm();
  return result;
}

} // namespace pqmesh
