// Our curvature estimators next to CGAL's Monge_via_jet_fitting (Cazals & Pouget) on the same
// irregular meshes of the analytic surfaces of TestCurvatureAccuracy.cxx: error statistics
// measured by the same code (CurvatureErrors.h) and single-threaded times. Prints markdown
// tables for Documentation/curvature.md.
//
//   PQMeshCurvaturePeer [--vertices N] [--threads N] [--repeat N]
//
// --vertices: mesh size (default 25000, as the accuracy tests); --threads: threads of our
// estimators (default 1, CGAL's loop is single-threaded whatever this says); --repeat: runs per
// estimator, the fastest is reported (default 3).
//
// Sign convention: CGAL's Monge form z = (k1 x^2 + k2 y^2) / 2 + ... is a height along the
// normal, so a sphere with outward normals has k1 = k2 = -1/r there, the opposite of ours
// (Documentation/conventions.md: +1/r). After comply_wrt_given_normal() with our vertex normal, our
// k1 is minus CGAL's minimal curvature, along CGAL's minimal direction. The program checks this on
// a sphere and a cylinder before measuring anything.
#include "AnalyticSurfaces.h"
#include "Curvature/CurvatureEstimation.h"
#include "Curvature/CurvatureField.h"
#include "CurvatureErrors.h"
#include "Mesh/TriangleMesh.h"
#include "Mesh/VertexNormals.h"
#include "Support/Parallel.h"

#include "CgalJetCurvature.h"

#include <CGAL/version.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace pqmesh
{
namespace
{

struct Settings
{
  int Vertices = 25000;
  int Threads = 1;
  int Repeat = 3;
  /// Only the multi-scale settings on the ellipsoid, at noise 0 to 0.3h (curvature.md's table).
  bool NoiseSweep = false;
  /// Only the estimators whose name contains this (all when empty).
  std::string Only;
};

[[noreturn]] void Fail(const std::string& message)
{
  std::cerr << "PQMeshCurvaturePeer: " << message << "\n";
  std::exit(1);
}

Settings ParseArguments(int argc, char** argv)
{
  Settings settings;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&]() -> int
    {
      if (i + 1 >= argc)
      {
        Fail("missing value after " + arg);
      }
      try
      {
        return std::stoi(argv[++i]);
      }
      catch (const std::exception&)
      {
        Fail("not a number after " + arg + ": " + argv[i]);
      }
    };
    if (arg == "--vertices")
    {
      settings.Vertices = value();
    }
    else if (arg == "--threads")
    {
      settings.Threads = value();
    }
    else if (arg == "--repeat")
    {
      settings.Repeat = value();
    }
    else if (arg == "--noise-sweep")
    {
      settings.NoiseSweep = true;
    }
    else if (arg == "--only" && i + 1 < argc)
    {
      settings.Only = argv[++i];
    }
    else if (arg == "--help" || arg == "-h")
    {
      std::cout << "usage: " << argv[0]
                << " [--vertices N] [--threads N] [--repeat N] [--noise-sweep] [--only TEXT]\n";
      std::exit(0);
    }
    else
    {
      Fail("unknown option " + arg + " (try --help)");
    }
  }
  if (settings.Vertices < 500 || settings.Threads < 0 || settings.Repeat < 1)
  {
    Fail("need --vertices >= 500, --threads >= 0, --repeat >= 1");
  }
  return settings;
}

double Median(std::vector<double> values)
{
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// The sign convention and the order of k1, k2 of the conversion above, on a sphere (both +1/r
// with outward normals) and a cylinder (k1 = +1/r around the axis, k2 = 0 along it).
void CheckConvention()
{
  const double radius = 2.0;
  const auto sphere = testing::MakeSphere(radius);
  const GeneratedMesh sphereMesh = sphere->Mesh(3000, 7);
  const TriangleMesh mesh(sphereMesh.Coordinates, sphereMesh.Faces);
  const CurvatureField field = CgalJetCurvature(mesh, 2, 2);
  std::vector<double> k1, k2;
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    if (field.Valid[v])
    {
      k1.push_back(field.Curvatures(0, v));
      k2.push_back(field.Curvatures(1, v));
    }
  }
  if (k1.size() != static_cast<std::size_t>(mesh.NumVertices()) ||
      std::abs(Median(k1) * radius - 1) > 0.05 || std::abs(Median(k2) * radius - 1) > 0.05)
  {
    Fail("sign convention check failed: CGAL's curvatures on a sphere of radius 2 with outward "
         "normals are (median) k1 = " +
         std::to_string(k1.empty() ? 0.0 : Median(k1)) +
         ", k2 = " + std::to_string(k2.empty() ? 0.0 : Median(k2)) + " after conversion, not +0.5");
  }
  const auto cylinder = testing::MakeCylinder(1.0, 4.0);
  const GeneratedMesh cylinderMesh = cylinder->Mesh(3000, 7);
  const TriangleMesh open(cylinderMesh.Coordinates, cylinderMesh.Faces);
  const testing::CurvatureErrorReport report =
    testing::MeasureCurvatureErrors(open, CgalJetCurvature(open, 2, 2), *cylinder);
  if (report.Interior.MedianK > 0.05 || report.Interior.MedianAngle > 5)
  {
    Fail("order check failed: CGAL's k1 on a cylinder is not the curvature around the axis "
         "after conversion (median e_k " +
         std::to_string(100 * report.Interior.MedianK) + "%, median angle " +
         std::to_string(report.Interior.MedianAngle) + " deg)");
  }
}

struct Estimator
{
  std::string Name;
  std::function<CurvatureField(const TriangleMesh&)> Run;
};

Estimator Ours(const std::string& name, const CurvatureOptions& options)
{
  return { name, [options](const TriangleMesh& mesh) { return EstimateCurvature(mesh, options); } };
}

Estimator Cgal(int rings, int degree)
{
  return { "CGAL jet " + std::to_string(rings) +
             "-ring, d_fitting = d_monge = " + std::to_string(degree),
    [rings, degree](const TriangleMesh& mesh) { return CgalJetCurvature(mesh, rings, degree); } };
}

CurvatureOptions Jet(int degree, int rings)
{
  CurvatureOptions options;
  options.Jet.Degree = degree;
  options.Jet.Rings = rings;
  return options;
}

CurvatureOptions FaceTensors()
{
  CurvatureOptions options;
  options.Method = CurvatureMethod::FaceTensors;
  return options;
}

CurvatureOptions Integral(
  double radiusFactor, int degree = 3, int smoothing = 0, int scales = 1, int frameDegree = 0)
{
  CurvatureOptions options;
  options.Method = CurvatureMethod::IntegralInvariants;
  options.Integral.RadiusFactor = radiusFactor;
  options.Integral.PatchDegree = degree;
  options.Integral.FrameDegree = frameDegree;
  options.Integral.Scales = scales;
  options.SmoothingIterations = smoothing;
  return options;
}

std::string Fixed(double value, int decimals)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

struct Case
{
  std::string Name;
  std::shared_ptr<testing::AnalyticSurface> Surface;
  double Sigma = 0; // normal noise in mean edge lengths
  std::vector<Estimator> Estimators;
};

void RunCase(const Case& c, const Settings& settings)
{
  GeneratedMesh generated = c.Surface->Mesh(settings.Vertices, 7);
  if (c.Sigma > 0)
  {
    testing::AddNormalNoise(generated, *c.Surface, c.Sigma, 3);
  }
  const TriangleMesh mesh(generated.Coordinates, generated.Faces);
  const bool open = !mesh.IsClosed();

  std::cout << "### " << c.Name << "\n\n";
  std::cout << mesh.NumVertices() << " vertices, " << mesh.NumFaces() << " faces, mean edge length "
            << Fixed(mesh.MeanEdgeLength(), 4);
  if (c.Sigma > 0)
  {
    std::cout << ", normal noise sigma " << Fixed(c.Sigma, 2) << " mean edge lengths";
  }
  std::cout << ".";
  std::size_t interiorCount = 0;
  std::cout.flush();

  struct Row
  {
    std::string Name;
    testing::CurvatureErrorReport Report;
    double Milliseconds;
  };
  std::vector<Row> rows;
  for (const Estimator& estimator : c.Estimators)
  {
    if (estimator.Name.find(settings.Only) == std::string::npos)
    {
      continue;
    }
    double best = 1e300;
    CurvatureField field;
    for (int r = 0; r < settings.Repeat; ++r)
    {
      const auto start = std::chrono::steady_clock::now();
      field = estimator.Run(mesh);
      const auto stop = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double, std::milli>(stop - start).count());
    }
    const testing::CurvatureErrorReport report =
      testing::MeasureCurvatureErrors(mesh, field, *c.Surface);
    interiorCount = report.Interior.Count + report.Interior.Invalid;
    rows.push_back({ estimator.Name, report, best });
  }
  if (open)
  {
    std::cout << " Statistics over the " << interiorCount
              << " interior vertices (farther than 3 mean edge lengths from the boundary); "
                 "the last two columns before the times are the other vertices'.";
  }
  std::cout << "\n\n";

  std::cout << "| estimator | median e_k % | p95 e_k % | median angle ° | p95 angle ° |";
  if (open)
  {
    std::cout << " boundary median e_k % | boundary p95 e_k % |";
  }
  std::cout << " invalid | time ms | µs/vertex |\n";
  std::cout << "|---|--:|--:|--:|--:|" << (open ? "--:|--:|" : "") << "--:|--:|--:|\n";
  for (const Row& row : rows)
  {
    const testing::CurvatureErrorStats& in = row.Report.Interior;
    const testing::CurvatureErrorStats& bd = row.Report.Boundary;
    std::cout << "| " << row.Name << " | " << Fixed(100 * in.MedianK, 2) << " | "
              << Fixed(100 * in.P95K, 2) << " | " << Fixed(in.MedianAngle, 2) << " | "
              << Fixed(in.P95Angle, 2) << " | ";
    if (open)
    {
      std::cout << Fixed(100 * bd.MedianK, 2) << " | " << Fixed(100 * bd.P95K, 2) << " | ";
    }
    std::cout << (in.Invalid + bd.Invalid) << " | " << Fixed(row.Milliseconds, 1) << " | "
              << Fixed(1000 * row.Milliseconds / mesh.NumVertices(), 2) << " |\n";
  }
  std::cout << "\n";
  std::cout.flush();
}

int Main(int argc, char** argv)
{
  const Settings settings = ParseArguments(argc, argv);
  SetThreadCount(settings.Threads);

  std::cout << "## Curvature estimators: pqmesh and CGAL Monge_via_jet_fitting\n\n";
  std::cout << "Command: `";
  for (int i = 0; i < argc; ++i)
  {
    const std::string arg = argv[i];
    std::cout << (i > 0 ? " " : "") << (i == 0 ? arg.substr(arg.find_last_of('/') + 1) : arg);
  }
  std::cout << "` (--vertices " << settings.Vertices << " --threads " << settings.Threads
            << " --repeat " << settings.Repeat << "). CGAL " << CGAL_VERSION_STR
            << ", Simple_cartesian<double>, Eigen SVD.\n\n";
  std::cout << "Times: fastest of " << settings.Repeat << " run(s), ours on "
            << (settings.Threads == 0 ? std::string("all") : std::to_string(settings.Threads))
            << " thread(s), CGAL on 1; both include the vertex normals and the neighbourhood "
               "search. e_k = (|k1'-k1| + |k2'-k2|) / (|k1| + |k2|); angles between e1' and the "
               "exact e1 where |k1 - k2| > 0.1 (|k1| + |k2|). Meshes: seed 7, noise seed 3.\n\n";

  CheckConvention();
  std::cout << "Sign convention checked: after comply_wrt_given_normal() with our outward "
               "normals, CGAL gives k = -1/r on a sphere; ours = minus CGAL's, with CGAL's "
               "minimal direction as our e1.\n\n";

  const std::vector<Estimator> clean = {
    Ours("ours jet (degree 3, 2 rings, default)", Jet(3, 2)),
    Ours("ours face tensors", FaceTensors()),
    Ours("ours integral invariants (default: cubic, radius 3h)", Integral(3)),
    Ours("ours integral invariants, multi-scale (quartic, 5 radii from 6h)", Integral(6, 4, 0, 5)),
    Cgal(2, 2),
    Cgal(2, 3),
  };
  // Our settings for the noise level (Documentation/curvature.md's table).
  auto noisy = [&clean](double radiusFactor, int smoothing)
  {
    std::vector<Estimator> estimators = clean;
    estimators.push_back(Ours(
      "ours integral invariants, quartic, radius " + Fixed(radiusFactor, 0) + "h" +
        (smoothing > 0 ? ", " + std::to_string(smoothing) + " smoothing steps" : std::string()),
      Integral(radiusFactor, 4, smoothing)));
    estimators.push_back(Ours("ours jet degree 2, 10 rings", Jet(2, 10)));
    estimators.push_back(Cgal(5, 2));
    estimators.push_back(Cgal(5, 3));
    estimators.push_back(Cgal(10, 2));
    return estimators;
  };

  const std::shared_ptr<testing::AnalyticSurface> ellipsoid = testing::MakeEllipsoid(3, 2, 1);
  std::vector<Case> cases;
  if (settings.NoiseSweep)
  {
    const std::vector<Estimator> multiScale = {
      Ours(
        "ours integral invariants, multi-scale (quartic, 5 radii from 6h)", Integral(6, 4, 0, 5)),
      Ours("ours integral invariants, multi-scale (quartic, cubic frame, 5 radii from 6h)",
        Integral(6, 4, 0, 5, 3)),
      Ours("ours integral invariants, multi-scale (cubic, 6 radii from 3h)", Integral(3, 3, 0, 6)),
    };
    for (const double sigma : { 0.0, 0.05, 0.1, 0.2, 0.3 })
    {
      cases.push_back(
        { "ellipsoid 3, 2, 1, noise sigma " + Fixed(sigma, 2), ellipsoid, sigma, multiScale });
    }
  }
  else
  {
    cases = {
      { "ellipsoid 3, 2, 1", ellipsoid, 0, clean },
      { "torus R = 2, r = 0.75", testing::MakeTorus(2.0, 0.75), 0, clean },
      { "saddle R = 1, extent 1", testing::MakeSaddle(1.0, 1.0), 0, clean },
      { "height field (two Gaussian bumps)", testing::MakeTwoBumps(), 0, clean },
      { "ellipsoid 3, 2, 1, noise sigma 0.1", ellipsoid, 0.1, noisy(12, 2) },
      { "ellipsoid 3, 2, 1, noise sigma 0.3", ellipsoid, 0.3, noisy(14, 0) },
    };
  }
  const auto start = std::chrono::steady_clock::now();
  for (const Case& c : cases)
  {
    RunCase(c, settings);
  }
  const auto stop = std::chrono::steady_clock::now();
  std::cout << "Total " << Fixed(std::chrono::duration<double>(stop - start).count(), 1) << " s.\n";
  return 0;
}

} // namespace
} // namespace pqmesh

int main(int argc, char** argv)
{
  try
  {
    return pqmesh::Main(argc, argv);
  }
  catch (const std::exception& error)
  {
    std::cerr << "PQMeshCurvaturePeer: " << error.what() << "\n";
    return 1;
  }
}
