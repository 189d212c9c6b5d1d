#include "Planarization/PlanarizationProblem.h"

#include "Support/Error.h"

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
  if (!(options.MinimumCornerAngle >= PlanarizationOptions::MinimumCornerAngleRange.Min &&
        options.MinimumCornerAngle <= PlanarizationOptions::MinimumCornerAngleRange.Max))
  {
    throw InputError("the minimum corner angle must be in [0, 89] degrees");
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
  // those reflex in the input): planarity alone lets T-junctions fold into their faces. A
  // triangle's corners are guarded by the corner-angle guard only.
  for (Index f = 0; f < mesh.NumPolygons(); ++f)
  {
    const Span<Index> c = mesh.Polygons.Row(f);
    const std::size_t n = c.size();
    for (std::size_t i = 0; i < n && n >= 3; ++i)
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

} // namespace planarization
} // namespace pqmesh
