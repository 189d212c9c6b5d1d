#include "Planarization/Planarization.h"

#include "Mesh/PolygonQuality.h"
#include "Planarization/Planarizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <string>

namespace pqmesh
{

using planarization::Planarizer;
using planarization::ReferenceProjector;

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
  planarization::CheckInput(mesh, reference, lineIds, options);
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
  planarization::Problem problem = planarization::SetUp(working, lineIds, options);
  const std::vector<char> fixed = problem.Fixed;
  Planarizer planarizer(working, reference, std::move(problem), options);
  PlanarizationResult result = planarizer.Run(progress);
  result.Mesh.Polygons = mesh.Polygons;
  result.Quality = MeasurePolygonMesh(result.Mesh);
  // Faces that cannot change (every corner fixed) and are not planar: the convergence test
  // leaves them out, the result reports them; with no free vertex at all, nothing converged.
  for (Index f = 0; f < working.NumPolygons(); ++f)
  {
    const Span<Index> corners = working.Polygons.Row(f);
    if (std::all_of(corners.begin(), corners.end(),
          [&fixed](Index v) { return fixed[static_cast<std::size_t>(v)] != 0; }) &&
        PolygonPlanarity(result.Mesh.Coordinates, corners) > options.Tolerance)
    {
      ++result.NumFrozenFaces;
    }
  }
  if (result.NumFixed == working.NumPoints() && result.NumFrozenFaces > 0)
  {
    result.Converged = false;
  }
  result.ReferenceDiagonal = reference.BoundingBox().diagonal().norm();
  return result;
}

} // namespace pqmesh
