#include "Curvature/FaceTensorCurvature.h"

#include "Support/Parallel.h"

#include <Eigen/Geometry>

namespace pqmesh
{

std::array<double, 3> CornerAreas(const TriangleMesh& mesh, Index f)
{
  const Face& t = mesh.GetFace(f);
  const Eigen::Vector3d p[3] = { mesh.Point(t[0]), mesh.Point(t[1]), mesh.Point(t[2]) };
  const double area = mesh.FaceArea(f);
  std::array<double, 3> corner{};
  double dots[3];
  for (int i = 0; i < 3; ++i)
  {
    dots[i] = (p[(i + 1) % 3] - p[i]).dot(p[(i + 2) % 3] - p[i]);
  }
  for (int i = 0; i < 3; ++i)
  {
    if (dots[i] < 0)
    {
      // Obtuse at corner i.
      corner[i] = area / 2;
      corner[(i + 1) % 3] = corner[(i + 2) % 3] = area / 4;
      return corner;
    }
  }
  if (!(area > 0))
  {
    return corner;
  }
  // Voronoi: (|e|^2 cot) / 8 for the two edges at the corner.
  for (int i = 0; i < 3; ++i)
  {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double cotJ = dots[j] / (2 * area);
    const double cotK = dots[k] / (2 * area);
    corner[i] = ((p[k] - p[i]).squaredNorm() * cotJ + (p[j] - p[i]).squaredNorm() * cotK) / 8;
  }
  return corner;
}

CurvatureField EstimateCurvatureByFaceTensors(
  const TriangleMesh& mesh, const Points& vertexNormals, const FaceTensorOptions& options)
{
  const Index numFaces = mesh.NumFaces();
  const Index n = mesh.NumVertices();
  // Per face: its frame (u, v, normal) and second fundamental form [a b; b c] in it.
  std::vector<Eigen::Matrix3d> frames(numFaces);
  std::vector<Eigen::Vector3d> tensors(numFaces);
  std::vector<std::array<double, 3>> areas(numFaces);
  ParallelProgress progress(options.Progress, static_cast<std::size_t>(numFaces + n));
  ParallelFor(numFaces,
    [&](Index begin, Index end)
    {
      for (Index f = begin; f < end; ++f)
      {
        const Face& t = mesh.GetFace(f);
        const Eigen::Vector3d normal = mesh.FaceNormal(f);
        const Eigen::Vector3d u = (mesh.Point(t[1]) - mesh.Point(t[0])).normalized();
        const Eigen::Vector3d v = normal.cross(u);
        frames[f] << u, v, normal;
        // dn(e) = Δn along each edge: two equations per edge for (a, b, c).
        Eigen::Matrix3d normalMatrix = Eigen::Matrix3d::Zero();
        Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
        for (int i = 0; i < 3; ++i)
        {
          const Eigen::Vector3d e = mesh.Point(t[(i + 2) % 3]) - mesh.Point(t[(i + 1) % 3]);
          const Eigen::Vector3d dn =
            vertexNormals.col(t[(i + 2) % 3]) - vertexNormals.col(t[(i + 1) % 3]);
          const double eu = e.dot(u), ev = e.dot(v);
          // [eu ev 0; 0 eu ev] (a b c)^T = (dn.u, dn.v)
          const Eigen::Vector3d row1(eu, ev, 0), row2(0, eu, ev);
          normalMatrix += row1 * row1.transpose() + row2 * row2.transpose();
          rhs += row1 * dn.dot(u) + row2 * dn.dot(v);
        }
        tensors[f] = normalMatrix.ldlt().solve(rhs);
        if (!tensors[f].allFinite())
        {
          tensors[f].setZero();
        }
        areas[f] = CornerAreas(mesh, f);
      }
      progress.Advance(static_cast<std::size_t>(end - begin));
    });

  CurvatureField field(n);
  ParallelFor(n,
    [&](Index begin, Index end)
    {
      for (Index vertex = begin; vertex < end && !progress.Cancelled(); ++vertex)
      {
        const Eigen::Vector3d normal = vertexNormals.col(vertex);
        if (!mesh.IsReferenced(vertex) || !(normal.squaredNorm() > 0.5))
        {
          field.SetInvalid(vertex, normal);
          continue;
        }
        Eigen::Vector3d t1, t2;
        TangentFrame(normal, t1, t2);
        Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
        double weight = 0;
        for (Index f : mesh.VertexFaces(vertex))
        {
          const Face& t = mesh.GetFace(f);
          const int corner = CornerOf(t, vertex);
          const double w = areas[f][corner];
          // Rotate the face frame so that its normal becomes the vertex normal, then express the
          // face's tensor in the vertex frame.
          const Eigen::Matrix3d rotation =
            Eigen::Quaterniond::FromTwoVectors(frames[f].col(2), normal).toRotationMatrix();
          const Eigen::Vector3d u = rotation * frames[f].col(0);
          const Eigen::Vector3d v = rotation * frames[f].col(1);
          Eigen::Matrix2d change;
          change << u.dot(t1), v.dot(t1), u.dot(t2), v.dot(t2);
          Eigen::Matrix2d face;
          face << tensors[f](0), tensors[f](1), tensors[f](1), tensors[f](2);
          sum += w * change * face * change.transpose();
          weight += w;
        }
        if (!(weight > 0))
        {
          field.SetInvalid(vertex, normal);
          continue;
        }
        sum /= weight;
        Eigen::Matrix<double, 3, 2> tangent;
        tangent << t1, t2;
        field.SetFromShapeOperator(vertex, normal, tangent * sum * tangent.transpose());
        field.Diagnostic[vertex] = weight;
        field.Flags[vertex] = mesh.IsBoundaryVertex(vertex) ? kBoundaryVertex : 0;
      }
      progress.Advance(static_cast<std::size_t>(end - begin));
    });
  progress.Finish();
  return field;
}

} // namespace pqmesh
