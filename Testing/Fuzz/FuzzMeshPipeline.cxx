// libFuzzer target: mesh validation and construction from arbitrary arrays, then, on the meshes
// that are accepted, the stages that work on them (normals, curvature, umbilics, line tracing,
// quad extraction, planarization).
// The bytes are read as: a vertex count (1 byte, up to 48), that many points as raw doubles
// (NaN, infinities and huge values included), then faces as triples of 1-byte indices (out of
// range when they exceed the count). A rejected mesh must be a MeshDefectError / InputError; an
// accepted one must go through every stage with finite results.
#include "Curvature/CurvatureEstimation.h"
#include "Lines/CurvatureLineTracing.h"
#include "Mesh/MeshValidation.h"
#include "Mesh/TriangleMesh.h"
#include "Mesh/VertexNormals.h"
#include "Planarization/Planarization.h"
#include "Quads/QuadExtraction.h"
#include "Support/Error.h"
#include "Umbilics/UmbilicDetection.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace
{

void Require(bool condition)
{
  if (!condition)
  {
    __builtin_trap();
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
  {
    return 0;
  }
  const std::size_t vertices = std::min<std::size_t>(data[0], 48);
  std::size_t at = 1;
  if (size < at + 24 * vertices)
  {
    return 0;
  }
  pqmesh::Points points(3, static_cast<Eigen::Index>(vertices));
  if (vertices > 0)
  {
    std::memcpy(points.data(), data + at, 24 * vertices);
  }
  at += 24 * vertices;
  std::vector<pqmesh::Face> faces;
  for (; at + 3 <= size && faces.size() < 96; at += 3)
  {
    faces.push_back({ data[at], data[at + 1], data[at + 2] });
  }
  try
  {
    pqmesh::ValidateMesh(points, faces); // on its own too: it must not throw for a bad mesh
    const pqmesh::TriangleMesh mesh(points, faces);
    const pqmesh::Points normals = pqmesh::ComputeVertexNormals(mesh);
    Require(normals.allFinite());

    const pqmesh::CurvatureField field = pqmesh::EstimateCurvature(mesh);
    Require(field.Curvatures.allFinite() && field.Directions1.allFinite() &&
            field.Directions2.allFinite() && field.Normals.allFinite());
    const pqmesh::PrincipalFieldView view{ field.Normals, field.Curvatures, field.Directions1,
      field.Directions2, field.Valid };
    const pqmesh::UmbilicResult umbilics = pqmesh::DetectUmbilics(mesh, view);
    for (const pqmesh::Umbilic& u : umbilics.Umbilics)
    {
      Require(u.Position.allFinite() && u.Face >= 0 && u.Face < mesh.NumFaces());
    }
    pqmesh::LineTracingOptions options;
    options.MaximumLines = 16;
    const pqmesh::LineTracingResult lines =
      pqmesh::TraceCurvatureLines(mesh, view, view, umbilics.Umbilics, options);
    for (const pqmesh::TracedLine& line : lines.Lines)
    {
      Require(line.Points.size() == line.Faces.size() && std::isfinite(line.Length));
      for (std::size_t i = 0; i < line.Points.size(); ++i)
      {
        Require(
          line.Points[i].allFinite() && line.Faces[i] >= 0 && line.Faces[i] < mesh.NumFaces());
      }
    }
    // Stage 5 on that network, kept and split: finite, valid corner indices, one quality
    // value per face.
    for (const bool split : { false, true })
    {
      pqmesh::QuadExtractionOptions quadOptions;
      quadOptions.SplitPolygons = split;
      const pqmesh::QuadExtractionResult quads =
        pqmesh::ExtractQuadMesh(mesh, lines.Lines, umbilics.Umbilics, quadOptions);
      Require(quads.Mesh.Coordinates.allFinite());
      for (pqmesh::Index c : quads.Mesh.Polygons.Values)
      {
        Require(c >= 0 && c < quads.Mesh.NumPoints());
      }
      Require(quads.Quality.Planarity.size() == static_cast<std::size_t>(quads.Mesh.NumPolygons()));
      for (double value : quads.Quality.Planarity)
      {
        Require(std::isfinite(value));
      }
      if (quads.Mesh.NumPolygons() == 0)
      {
        continue;
      }
      // A few iterations: what matters here is finite output (or a typed error), not
      // convergence. A numerical failure on a degenerate mesh is allowed.
      pqmesh::PlanarizationOptions planarOptions;
      planarOptions.MaxIterations = 3;
      try
      {
        const pqmesh::PlanarizationResult pq =
          pqmesh::PlanarizeMesh(quads.Mesh, mesh, quads.Lines, planarOptions);
        Require(pq.Mesh.Coordinates.allFinite());
        for (double value : pq.Closeness)
        {
          Require(std::isfinite(value));
        }
      }
      catch (const pqmesh::NumericalError&)
      {
      }
    }
  }
  catch (const pqmesh::InputError&)
  {
  }
  return 0;
}
