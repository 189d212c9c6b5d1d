// Our umbilic detection next to CGAL's (CGAL/Umbilics.h, Cazals & Pouget: a vertex where
// |k1 − k2| is smallest over a patch, kept if the direction field turns around the patch's
// contour) on the same irregular ellipsoid meshes with the same tensor fields: counts, types
// and the distance from each of the four analytic umbilics to the nearest detection. Prints a
// markdown table for Documentation/umbilics.md.
//
//   PQMeshUmbilicPeer [--vertices N] [--patch S]
//
// --vertices: mesh size (default 20000); --patch: CGAL's patch size in one-ring sizes (default
// 2, as CGAL's example program). Fields: our jet fit (the default estimator) and CGAL's jet fit
// (Monge_via_jet_fitting, 2 rings, degree 2: CGAL's example setting) on the clean mesh, our
// integral invariants (curvature.md's setting for noise) on a mesh with normal noise of 0.1
// mean edge lengths. Both detectors see the same field in every row.
#include "AnalyticSurfaces.h"
#include "CgalJetCurvature.h"
#include "Curvature/CurvatureEstimation.h"
#include "UmbilicReport.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Umbilics.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace pqmesh
{
namespace
{

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = Mesh::Vertex_index;

[[noreturn]] void Fail(const std::string& message)
{
  std::cerr << "PQMeshUmbilicPeer: " << message << "\n";
  std::exit(1);
}

struct Detection
{
  std::vector<Eigen::Vector3d> Positions;
  int Plus = 0, Minus = 0, Other = 0; // wedges (elliptic), trisectors (hyperbolic), other
  double Seconds = 0;
};

// Distances (in mean edge lengths) from each known umbilic to the nearest detection: worst and
// mean; and the detections farther than 3 h from every known one.
struct Errors
{
  double Worst = 0, Mean = 0;
  int Spurious = 0;
};

Errors Measure(const std::vector<Eigen::Vector3d>& found,
  const std::vector<testing::KnownUmbilic>& truth, double h)
{
  Errors errors;
  for (const testing::KnownUmbilic& known : truth)
  {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : found)
    {
      nearest = std::min(nearest, (p - known.Position).norm());
    }
    errors.Worst = std::max(errors.Worst, nearest / h);
    errors.Mean += nearest / h / static_cast<double>(truth.size());
  }
  for (const Eigen::Vector3d& p : found)
  {
    bool near = false;
    for (const testing::KnownUmbilic& known : truth)
    {
      near = near || (p - known.Position).norm() <= 3 * h;
    }
    errors.Spurious += near ? 0 : 1;
  }
  return errors;
}

Detection Ours(const TriangleMesh& mesh, const CurvatureField& field)
{
  const auto start = std::chrono::steady_clock::now();
  const UmbilicResult result = testing::Detect(mesh, field);
  Detection d;
  d.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const Umbilic& u : result.Umbilics)
  {
    d.Positions.push_back(u.Position);
    d.Plus += u.Type == kWedge;
    d.Minus += u.Type == kTrisector;
    d.Other += u.Type == kNotGeneric;
  }
  return d;
}

Detection Cgal(const TriangleMesh& mesh, const CurvatureField& field, double patch)
{
  Mesh m;
  std::vector<VertexIndex> vertices;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Eigen::Vector3d p = mesh.Point(v);
    vertices.push_back(m.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z())));
  }
  for (const Face& f : mesh.GetFaces())
  {
    m.add_face(vertices[f[0]], vertices[f[1]], vertices[f[2]]);
  }
  auto k1 = m.add_property_map<VertexIndex, double>("v:k1", 0).first;
  auto k2 = m.add_property_map<VertexIndex, double>("v:k2", 0).first;
  auto d1 = m.add_property_map<VertexIndex, Kernel::Vector_3>("v:d1").first;
  auto d2 = m.add_property_map<VertexIndex, Kernel::Vector_3>("v:d2").first;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Eigen::Vector3d e1 = field.Directions1.col(v), e2 = field.Directions2.col(v);
    k1[vertices[v]] = field.Curvatures(0, v);
    k2[vertices[v]] = field.Curvatures(1, v);
    d1[vertices[v]] = Kernel::Vector_3(e1.x(), e1.y(), e1.z());
    d2[vertices[v]] = Kernel::Vector_3(e2.x(), e2.y(), e2.z());
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<CGAL::Umbilic<Mesh>*> found;
  CGAL::compute_umbilics(m, k1, k2, d1, d2, std::back_inserter(found), patch);
  Detection d;
  d.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (CGAL::Umbilic<Mesh>* u : found)
  {
    const Kernel::Point_3 p = m.point(u->vertex());
    d.Positions.emplace_back(p.x(), p.y(), p.z());
    d.Plus += u->umbilic_type() == CGAL::ELLIPTIC_UMBILIC;
    d.Minus += u->umbilic_type() == CGAL::HYPERBOLIC_UMBILIC;
    d.Other += u->umbilic_type() == CGAL::NON_GENERIC_UMBILIC;
    delete u;
  }
  return d;
}

void Row(const std::string& mesh, const std::string& field, const std::string& detector,
  const Detection& d, const Errors& e)
{
  std::cout << "| " << mesh << " | " << field << " | " << detector << " | " << d.Positions.size()
            << " (" << d.Plus << " / " << d.Minus << " / " << d.Other << ") | " << std::fixed
            << std::setprecision(2) << e.Mean << " | " << e.Worst << " | " << e.Spurious << " | "
            << std::setprecision(1) << 1000 * d.Seconds << " |\n";
  std::cout.unsetf(std::ios::fixed);
}

} // namespace
} // namespace pqmesh

int main(int argc, char** argv)
{
  using namespace pqmesh;
  int vertices = 20000;
  double patch = 2;
  bool check = false; // assert what Documentation/umbilics.md says of the clean rows
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--check")
    {
      check = true;
    }
    else if ((arg == "--vertices" || arg == "--patch") && i + 1 < argc)
    {
      const double value = std::atof(argv[++i]);
      if (arg == "--vertices")
      {
        vertices = static_cast<int>(value);
      }
      else
      {
        patch = value;
      }
    }
    else if (arg == "--help" || arg == "-h")
    {
      std::cout << "usage: " << argv[0] << " [--vertices N] [--patch S] [--check]\n";
      return 0;
    }
    else
    {
      Fail("unknown option " + arg + " (try --help)");
    }
  }
  if (vertices < 500 || !(patch >= 1))
  {
    Fail("need --vertices >= 500 and --patch >= 1");
  }
  const auto surface = testing::MakeEllipsoid(3, 2, 1);
  const std::vector<testing::KnownUmbilic> truth = surface->Umbilics();
  std::cout << "Ellipsoid (3, 2, 1), " << vertices
            << " vertices, irregular; counts as total (wedges or elliptic / trisectors or "
               "hyperbolic / other); errors in mean edge lengths h; spurious: detections farther "
               "than 3 h from the four analytic umbilics; CGAL patch size "
            << patch << ".\n\n";
  std::cout << "| mesh | tensor field | detector | umbilics | mean error | worst error | "
               "spurious | ms |\n|---|---|---|---|---|---|---|---|\n";
  const GeneratedMesh clean = surface->Mesh(vertices, 3);
  GeneratedMesh noisy = clean;
  testing::AddNormalNoise(noisy, *surface, 0.1, 7);
  CurvatureOptions ii;
  ii.Method = CurvatureMethod::IntegralInvariants;
  ii.Integral.PatchDegree = 4;
  ii.Integral.RadiusFactor = 12;
  ii.SmoothingIterations = 2;
  struct Case
  {
    std::string Mesh, Field;
    const GeneratedMesh* Generated;
    std::function<CurvatureField(const TriangleMesh&)> Estimate;
  };
  const std::vector<Case> cases = {
    { "clean", "ours, jet fit", &clean,
      [](const TriangleMesh& m) { return EstimateCurvature(m); } },
    { "clean", "CGAL jet fit (2 rings, degree 2)", &clean,
      [](const TriangleMesh& m) { return CgalJetCurvature(m, 2, 2); } },
    { "noise 0.1 h", "CGAL jet fit (2 rings, degree 2)", &noisy,
      [](const TriangleMesh& m) { return CgalJetCurvature(m, 2, 2); } },
    { "noise 0.1 h", "ours, integral invariants (12 h, quartic, 2 smoothing steps)", &noisy,
      [&ii](const TriangleMesh& m) { return EstimateCurvature(m, ii); } },
  };
  int failures = 0;
  for (const Case& c : cases)
  {
    const TriangleMesh mesh(c.Generated->Coordinates, c.Generated->Faces);
    const double h = mesh.MeanEdgeLength();
    const CurvatureField field = c.Estimate(mesh);
    const Detection ours = Ours(mesh, field);
    const Errors ourErrors = Measure(ours.Positions, truth, h);
    Row(c.Mesh, c.Field, "pqmesh", ours, ourErrors);
    const Detection cgal = Cgal(mesh, field, patch);
    const Errors cgalErrors = Measure(cgal.Positions, truth, h);
    Row(c.Mesh, c.Field, "CGAL", cgal, cgalErrors);
    // umbilics.md: on a clean mesh both find the four, pqmesh's positions 3.6-6x closer
    // (measured at 20000 vertices; asserted at 3x).
    if (check && c.Mesh == "clean" &&
        (ours.Positions.size() != 4 || cgal.Positions.size() != 4 ||
          !(3 * ourErrors.Mean <= cgalErrors.Mean)))
    {
      std::cerr << "check failed: " << c.Field << ": pqmesh " << ours.Positions.size()
                << " umbilics, mean error " << ourErrors.Mean << " h; CGAL "
                << cgal.Positions.size() << ", " << cgalErrors.Mean << " h\n";
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
