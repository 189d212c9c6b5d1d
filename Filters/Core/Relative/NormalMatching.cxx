#include "Relative/NormalMatching.h"

#include "Support/Parallel.h"

#include <deque>

namespace pqmesh
{

Index MatchNormalByWalk(const TriangleMesh& sphere, const Points& sphereNormals,
  const Eigen::Vector3d& n, Index start, int* steps)
{
  Index current = start;
  double best = sphereNormals.col(current).dot(n);
  int moved = 0;
  for (;;)
  {
    // The neighbour with the largest inner product; the walk stops where none is larger. (The
    // thesis also excludes the neighbours already seen; they cannot be larger than the current
    // vertex, which was larger than all of them, so the check is implicit.)
    Index next = current;
    for (const Index u : sphere.VertexNeighbors(current))
    {
      const double value = sphereNormals.col(u).dot(n);
      if (value > best)
      {
        best = value;
        next = u;
      }
    }
    if (next == current)
    {
      break;
    }
    current = next;
    ++moved;
  }
  if (steps)
  {
    *steps = moved;
  }
  return current;
}

std::vector<Index> MatchNormalsByWalk(const TriangleMesh& surface, const Points& surfaceNormals,
  const TriangleMesh& sphere, const Points& sphereNormals)
{
  const Index n = surface.NumVertices();
  std::vector<Index> matches(static_cast<std::size_t>(n), kInvalidIndex);
  std::deque<std::pair<Index, Index>> queue; // (vertex of S, start vertex of R)
  for (Index seed = 0; seed < n; ++seed)
  {
    if (matches[static_cast<std::size_t>(seed)] != kInvalidIndex)
    {
      continue;
    }
    queue.emplace_back(seed, 0);
    matches[static_cast<std::size_t>(seed)] = 0; // queued
    while (!queue.empty())
    {
      const auto [v, start] = queue.front();
      queue.pop_front();
      const Index w = MatchNormalByWalk(sphere, sphereNormals, surfaceNormals.col(v), start);
      matches[static_cast<std::size_t>(v)] = w;
      for (const Index u : surface.VertexNeighbors(v))
      {
        if (matches[static_cast<std::size_t>(u)] == kInvalidIndex)
        {
          matches[static_cast<std::size_t>(u)] = 0;
          queue.emplace_back(u, w);
        }
      }
    }
  }
  return matches;
}

std::vector<Index> MatchNormalsByIndex(
  const Points& surfaceNormals, const PointIndex& sphereNormals)
{
  std::vector<Index> matches(static_cast<std::size_t>(surfaceNormals.cols()));
  ParallelFor(static_cast<Index>(surfaceNormals.cols()),
    [&](Index begin, Index end)
    {
      for (Index v = begin; v < end; ++v)
      {
        matches[static_cast<std::size_t>(v)] = sphereNormals.Nearest(surfaceNormals.col(v)).Id;
      }
    });
  return matches;
}

} // namespace pqmesh
