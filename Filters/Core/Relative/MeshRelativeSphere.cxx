#include "Relative/MeshRelativeSphere.h"

#include "Mesh/PointIndex.h"
#include "Support/Error.h"

#include <Eigen/LU>

#include <sstream>
#include <vector>

namespace pqmesh
{
namespace
{

std::string Where(const Eigen::Vector3d& p)
{
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

class MeshR : public RelativeSphere
{
public:
  MeshR(const TriangleMesh& mesh, const CurvatureField& field)
    : Faces(mesh.GetFaces())
    , Positions(mesh.GetPoints())
    , Normals(field.Normals)
    , NormalIndex(field.Normals)
    , NumVertices(mesh.NumVertices())
  {
    VertexFaces.reserve(static_cast<std::size_t>(mesh.NumVertices()));
    for (Index v = 0; v < mesh.NumVertices(); ++v)
    {
      const Span<Index> around = mesh.VertexFaces(v);
      VertexFaces.emplace_back(around.begin(), around.end());
      Maps.push_back(
        field.Directions1.col(v) * field.Directions1.col(v).transpose() / field.Curvatures(0, v) +
        field.Directions2.col(v) * field.Directions2.col(v).transpose() / field.Curvatures(1, v));
    }
    Inverses.reserve(Faces.size());
    for (const Face& face : Faces)
    {
      Eigen::Matrix3d corners;
      corners << Normals.col(face[0]), Normals.col(face[1]), Normals.col(face[2]);
      Inverses.push_back(corners.inverse());
    }
  }
  std::string Describe() const override
  {
    return "mesh of " + std::to_string(NumVertices) + " vertices";
  }

protected:
  SupportSample EvaluateLocal(const Eigen::Vector3d& m) const override
  {
    const Index nearest = NormalIndex.Nearest(m).Id;
    Eigen::Vector3d point = Positions.col(nearest);
    Eigen::Matrix3d map = Maps[static_cast<std::size_t>(nearest)];
    for (const Index f : VertexFaces[static_cast<std::size_t>(nearest)])
    {
      const Eigen::Vector3d weights = Inverses[static_cast<std::size_t>(f)] * m;
      const double sum = weights.sum();
      if (sum > 0 && weights.minCoeff() >= -1e-12 * sum)
      {
        const Eigen::Vector3d lambda = weights / sum;
        const Face& face = Faces[static_cast<std::size_t>(f)];
        point.setZero();
        map.setZero();
        for (int i = 0; i < 3; ++i)
        {
          point += lambda(i) * Positions.col(face[static_cast<std::size_t>(i)]);
          map += lambda(i) * Maps[static_cast<std::size_t>(face[static_cast<std::size_t>(i)])];
        }
        break;
      }
    }
    const Eigen::Matrix3d tangent = Eigen::Matrix3d::Identity() - m * m.transpose();
    SupportSample sample;
    sample.Value = point.dot(m);
    sample.Point = point;
    sample.InverseWeingarten = tangent * map * tangent;
    return sample;
  }

private:
  std::vector<Face> Faces;
  Points Positions;
  Points Normals;
  PointIndex NormalIndex;
  Index NumVertices;
  std::vector<std::vector<Index>> VertexFaces;
  std::vector<Eigen::Matrix3d> Maps;     ///< dν⁻¹ at each vertex
  std::vector<Eigen::Matrix3d> Inverses; ///< per face: the inverse of [n_a n_b n_c]
};

double EnclosedVolume(const TriangleMesh& mesh)
{
  double volume = 0;
  for (const Face& face : mesh.GetFaces())
  {
    volume += mesh.Point(face[0]).dot(mesh.Point(face[1]).cross(mesh.Point(face[2]))) / 6;
  }
  return volume;
}

} // namespace

std::unique_ptr<RelativeSphere> MakeMeshRelativeSphere(
  const TriangleMesh& input, const CurvatureOptions& options)
{
  if (input.NumFaces() == 0 || !input.IsClosed() || input.NumComponents() != 1)
  {
    throw InputError("a relative sphere mesh must be one closed surface (this one has " +
                     std::to_string(input.BoundaryLoops().size()) + " boundary loops and " +
                     std::to_string(input.NumComponents()) + " components)");
  }
  std::unique_ptr<TriangleMesh> flipped;
  if (EnclosedVolume(input) < 0)
  {
    std::vector<Face> faces = input.GetFaces();
    for (Face& face : faces)
    {
      std::swap(face[1], face[2]);
    }
    flipped = std::make_unique<TriangleMesh>(input.GetPoints(), std::move(faces));
  }
  const TriangleMesh& mesh = flipped ? *flipped : input;
  const CurvatureField field = EstimateCurvature(mesh, options);

  std::size_t flat = 0;
  Index firstFlat = kInvalidIndex;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    if (!field.Valid[v] || !(field.Curvatures(1, v) > 0))
    {
      flat += 1;
      firstFlat = firstFlat == kInvalidIndex ? v : firstFlat;
    }
  }
  if (flat > 0)
  {
    throw NumericalError(
      "the relative sphere mesh is not strictly convex: " + std::to_string(flat) +
      " vertices have a principal curvature ≤ 0 or none (first: vertex " +
      std::to_string(firstFlat) + " at " + Where(mesh.Point(firstFlat)) +
      ", k2 = " + std::to_string(field.Curvatures(1, firstFlat)) + ")");
  }
  std::size_t folded = 0;
  Index firstFolded = kInvalidIndex;
  for (Index f = 0; f < mesh.NumFaces(); ++f)
  {
    const Face& face = mesh.GetFace(f);
    Eigen::Matrix3d corners;
    corners << field.Normals.col(face[0]), field.Normals.col(face[1]), field.Normals.col(face[2]);
    if (!(corners.determinant() > 0))
    {
      folded += 1;
      firstFolded = firstFolded == kInvalidIndex ? f : firstFolded;
    }
  }
  if (folded > 0)
  {
    throw NumericalError(
      "the relative sphere mesh's normals are not unique (R is not convex): the Gauss images of " +
      std::to_string(folded) + " faces fold over (first: face " + std::to_string(firstFolded) +
      " at " + Where(mesh.Point(mesh.GetFace(firstFolded)[0])) + ")");
  }
  return std::make_unique<MeshR>(mesh, field);
}

} // namespace pqmesh
