// Stage 5 in a conformal parameter plane: the network carried into the plane, extracted there,
// the mesh carried back onto the surface.
#include "Quads/QuadExtraction.h"

#include "Mesh/TriangleGeometry.h"
#include "Quads/QuadNetwork.h"
#include "Support/Error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <tuple>

namespace pqmesh
{

using quads::Angle;
using quads::LinePoint;
using quads::NumSegments;
using quads::ValidateLines;
using quads::WidenedChord;

QuadExtractionResult ExtractQuadMeshInPlane(const TriangleMesh& mesh,
  const Eigen::Matrix2Xd& parameters, const std::vector<TracedLine>& lines,
  const std::vector<Umbilic>& umbilics, const QuadExtractionOptions& options,
  const ProgressCallback& progress)
{
  if (parameters.cols() != mesh.NumVertices() || !parameters.allFinite())
  {
    throw InputError("quad extraction in the plane: the parameters do not have one finite (u, v) "
                     "per vertex");
  }
  Points flat = Points::Zero(3, mesh.NumVertices());
  flat.topRows(2) = parameters;
  const auto barycentric = [](const TriangleMesh& m, Index f, const Eigen::Vector3d& p)
  {
    const Face& face = m.GetFace(f);
    return ClosestPointBarycentric(p, m.Point(face[0]), m.Point(face[1]), m.Point(face[2]));
  };
  const auto carry = [](const TriangleMesh& to, Index f, const Eigen::Vector3d& w)
  {
    const Face& face = to.GetFace(f);
    return Eigen::Vector3d(
      w[0] * to.Point(face[0]) + w[1] * to.Point(face[1]) + w[2] * to.Point(face[2]));
  };
  ValidateLines(mesh, lines); // on the surface: carried into the plane, any point is on its face
  // One orientation for all faces: a folded map would put two parts of the surface on one point.
  Index positive = 0, negative = 0;
  for (const Face& face : mesh.GetFaces())
  {
    const Eigen::Vector2d e1 = parameters.col(face[1]) - parameters.col(face[0]);
    const Eigen::Vector2d e2 = parameters.col(face[2]) - parameters.col(face[0]);
    const double area = e1.x() * e2.y() - e1.y() * e2.x();
    positive += area > 0;
    negative += area < 0;
  }
  if (positive != mesh.NumFaces() && negative != mesh.NumFaces())
  {
    throw PlaneDomainError("quad extraction in the plane: the map folds or degenerates " +
                           std::to_string(mesh.NumFaces() - std::max(positive, negative)) + " of " +
                           std::to_string(mesh.NumFaces()) + " faces");
  }
  std::unique_ptr<TriangleMesh> planeMesh;
  try
  {
    // The surface's faces as they are: same indices, same corner order.
    planeMesh = std::make_unique<TriangleMesh>(flat, mesh.GetFaces());
  }
  catch (const InputError& e)
  {
    throw PlaneDomainError(std::string("quad extraction in the plane: the map's image is not a "
                                       "valid mesh (") +
                           e.what() + ")");
  }
  const TriangleMesh& plane = *planeMesh;
  std::vector<TracedLine> planeLines = lines;
  for (TracedLine& line : planeLines)
  {
    for (std::size_t i = 0; i < line.Points.size() && !line.Faces.empty(); ++i)
    {
      const Index f = line.Faces[std::min(i, line.Faces.size() - 1)];
      if (f < 0 || f >= mesh.NumFaces())
      {
        break; // ExtractQuadMesh names the defect
      }
      line.Points[i] = carry(plane, f, barycentric(mesh, f, line.Points[i]));
    }
  }
  std::vector<Umbilic> planeUmbilics = umbilics;
  for (Umbilic& u : planeUmbilics)
  {
    if (u.Face >= 0 && u.Face < mesh.NumFaces())
    {
      u.Position = carry(plane, u.Face, barycentric(mesh, u.Face, u.Position));
    }
  }
  QuadExtractionResult result =
    ExtractQuadMeshOnSurface(plane, planeLines, planeUmbilics, options, progress);
  for (Index v = 0; v < result.Mesh.Coordinates.cols(); ++v)
  {
    const Index f = result.SurfaceFaces[static_cast<std::size_t>(v)];
    result.Mesh.Coordinates.col(v) =
      carry(mesh, f, barycentric(plane, f, result.Mesh.Coordinates.col(v)));
  }
  // The crossing angles on the surface, as ExtractQuadMesh measures them: between the two lines'
  // chords over about an edge around their segments in the vertex's face (the segment nearest
  // the vertex).
  const double edgeLength = mesh.MeanEdgeLength();
  const auto direction = [&](Index lineId, Index f, const Eigen::Vector3d& p)
  {
    const TracedLine& line = lines[static_cast<std::size_t>(lineId)];
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t best = 0;
    for (std::size_t k = 0; k < NumSegments(line); ++k)
    {
      if (line.Faces[std::min(k, line.Faces.size() - 1)] != f)
      {
        continue;
      }
      const Eigen::Vector3d a = LinePoint(line, k), d = LinePoint(line, k + 1) - a;
      const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
      const double distance = (a + t * d - p).norm();
      if (distance < nearest)
      {
        nearest = distance;
        best = k;
      }
    }
    return std::isfinite(nearest) ? WidenedChord(line, best, edgeLength)
                                  : Eigen::Vector3d(Eigen::Vector3d::Zero());
  };
  std::vector<double> angles;
  for (Index v = 0; v < result.Mesh.Coordinates.cols(); ++v)
  {
    const std::size_t i = static_cast<std::size_t>(v);
    const std::array<Index, 2>& through = result.Lines[i];
    if ((result.Kinds[i] != kVertexCrossing && result.Kinds[i] != kVertexEnd) || through[0] < 0 ||
        through[1] < 0)
    {
      continue;
    }
    const Eigen::Vector3d p = result.Mesh.Coordinates.col(v);
    const Eigen::Vector3d d1 = direction(through[0], result.SurfaceFaces[i], p);
    const Eigen::Vector3d d2 = direction(through[1], result.SurfaceFaces[i], p);
    if (d1.squaredNorm() > 0 && d2.squaredNorm() > 0)
    {
      const double angle = Angle(d1, d2);
      angles.push_back(std::min(angle, M_PI - angle) * 180.0 / M_PI);
    }
  }
  std::sort(angles.begin(), angles.end());
  result.MinimumCrossingAngle = angles.empty() ? 0.0 : angles.front();
  result.MedianCrossingAngle = angles.empty() ? 0.0 : angles[angles.size() / 2];
  result.Quality = MeasurePolygonMesh(result.Mesh);
  result.SurfaceArea = mesh.TotalArea();
  result.SurfaceEulerCharacteristic = mesh.EulerCharacteristic();
  result.SurfaceBoundaryLoops = static_cast<Index>(mesh.BoundaryLoops().size());
  result.Domain = Domain::Conformal;
  return result;
}

} // namespace pqmesh
