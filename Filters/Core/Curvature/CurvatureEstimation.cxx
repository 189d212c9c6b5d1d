#include "Curvature/CurvatureEstimation.h"

#include "Curvature/CurvatureSmoothing.h"
#include "Curvature/FaceTensorCurvature.h"
#include "Mesh/VertexNormals.h"

namespace pqmesh
{

const char* ToString(CurvatureMethod method)
{
  switch (method)
  {
    case CurvatureMethod::JetFit:
      return "jet";
    case CurvatureMethod::FaceTensors:
      return "face";
    case CurvatureMethod::IntegralInvariants:
      return "ii";
  }
  return "unknown";
}

bool ParseCurvatureMethod(const std::string& text, CurvatureMethod& method)
{
  for (CurvatureMethod m :
    { CurvatureMethod::JetFit, CurvatureMethod::FaceTensors, CurvatureMethod::IntegralInvariants })
  {
    if (text == ToString(m))
    {
      method = m;
      return true;
    }
  }
  return false;
}

CurvatureField EstimateCurvature(const TriangleMesh& mesh, const CurvatureOptions& options)
{
  if (options.SmoothingIterations < 0)
  {
    throw InputError("the number of smoothing iterations cannot be negative");
  }
  if (options.Jet.Degree < 2 || options.Jet.Degree > 3 || options.Jet.Rings < 1)
  {
    throw InputError("the jet fit needs degree 2 or 3 and at least one ring");
  }
  const Points normals = ComputeVertexNormals(mesh);
  CurvatureField field;
  switch (options.Method)
  {
    case CurvatureMethod::JetFit:
    {
      JetFitOptions jet = options.Jet;
      jet.Progress = options.Progress;
      field = EstimateCurvatureByJetFit(mesh, normals, jet);
      break;
    }
    case CurvatureMethod::FaceTensors:
    {
      FaceTensorOptions face;
      face.Progress = options.Progress;
      field = EstimateCurvatureByFaceTensors(mesh, normals, face);
      break;
    }
    case CurvatureMethod::IntegralInvariants:
    {
      IntegralInvariantOptions integral = options.Integral;
      integral.Progress = options.Progress;
      field = EstimateCurvatureByIntegralInvariants(mesh, normals, integral);
      break;
    }
  }
  // A component too small to have a shape (a lone triangle, a sliver) has no curvature to speak
  // of, whatever an estimator makes of its few points.
  for (Index v = 0; v < mesh.NumVertices(); ++v)
  {
    const Index component = mesh.VertexComponent(v);
    if (component != kInvalidIndex && mesh.Component(component).NumVertices < kMinComponentVertices)
    {
      field.SetInvalid(v, normals.col(v));
    }
  }
  SmoothCurvatureField(mesh, field, options.SmoothingIterations);
  return field;
}

} // namespace pqmesh
