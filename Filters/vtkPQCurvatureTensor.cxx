#include "vtkPQCurvatureTensor.h"

#include "vtkPQArrayNames.h"
#include "vtkPQErrorCode.h"
#include "vtkPQFilterSupport.h"

#include "Curvature/CurvatureEstimation.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <limits>

namespace names = pqmesh::names;

vtkStandardNewMacro(vtkPQCurvatureTensor);

static_assert(
  vtkPQCurvatureTensor::INTEGRAL_INVARIANTS == int(pqmesh::CurvatureMethod::IntegralInvariants) &&
    vtkPQCurvatureTensor::AUTOMATIC == int(pqmesh::CurvatureMethod::Automatic) &&
    vtkPQCurvatureTensor::BALL == int(pqmesh::IntegralInvariantDomain::Ball),
  "the curvature filter's enums are Core's");

namespace
{

/// The Core options the filter's settings make.
pqmesh::CurvatureOptions CurvatureOptionsOf(vtkPQCurvatureTensor* f)
{
  pqmesh::CurvatureOptions options;
  options.Method = static_cast<pqmesh::CurvatureMethod>(f->GetMethod());
  options.Jet.Degree = f->GetJetDegree();
  options.Jet.Rings = f->GetJetRings();
  options.Integral.Radius = f->GetRadius();
  options.Integral.RadiusFactor = f->GetRadiusFactor();
  options.Integral.Domain =
    static_cast<pqmesh::IntegralInvariantDomain>(f->GetIntegralInvariantDomain());
  options.Integral.PatchDegree = f->GetPatchDegree();
  options.Integral.FrameDegree = f->GetFrameDegree();
  options.Integral.Scales = f->GetScales();
  options.Integral.ScaleRatio = f->GetScaleRatio();
  options.Integral.ConfidenceFactor = f->GetScaleConfidence();
  options.SmoothingIterations = f->GetSmoothingIterations();
  return options;
}

/// Stage 1's arrays and summary on `output` (the validated surface's shallow copy).
void StoreCurvature(
  const pqmesh::CurvatureField& field, const pqmesh::CurvatureChoice& choice, vtkPolyData* output)
{
  using namespace pqmesh::convert;
  vtkPointData* pd = output->GetPointData();
  pd->SetNormals(ToVTKArray(field.Normals, names::Normals));
  pd->AddArray(ToVTKArray(field.Curvatures, names::PrincipalCurvatures));
  pd->AddArray(ToVTKArray(field.Directions1, names::PrincipalDirection1));
  pd->AddArray(ToVTKArray(field.Directions2, names::PrincipalDirection2));
  Eigen::MatrixXd tensor(6, field.NumVertices());
  for (pqmesh::Index v = 0; v < field.NumVertices(); ++v)
  {
    const Eigen::Matrix3d t = field.Tensor(v);
    tensor.col(v) << t(0, 0), t(1, 1), t(2, 2), t(0, 1), t(1, 2), t(0, 2);
  }
  pd->AddArray(ToVTKArray(tensor, names::CurvatureTensor));
  pd->AddArray(ToVTKIntArray(field.Valid, names::CurvatureValid));
  pd->AddArray(ToVTKIntArray(field.Flags, names::CurvatureFlags));
  pd->AddArray(
    ToVTKArray(Eigen::Map<const Eigen::RowVectorXd>(field.Diagnostic.data(), field.NumVertices()),
      names::CurvatureDiagnostic));

  // Summary in field data.
  double range[4] = { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };
  int invalid = 0;
  for (pqmesh::Index v = 0; v < field.NumVertices(); ++v)
  {
    if (!field.Valid[v])
    {
      ++invalid;
      continue;
    }
    range[0] = std::min(range[0], field.Curvatures(0, v));
    range[1] = std::max(range[1], field.Curvatures(0, v));
    range[2] = std::min(range[2], field.Curvatures(1, v));
    range[3] = std::max(range[3], field.Curvatures(1, v));
  }
  if (invalid == field.NumVertices())
  {
    std::fill(range, range + 4, 0.0);
  }
  vtkFieldData* fd = output->GetFieldData();
  AddFieldString(fd, names::CurvatureMethod, pqmesh::ToString(choice.Options.Method));
  AddFieldValue(fd, names::NoiseLevel, choice.Noise.Level);
  AddFieldValue(fd, names::CurvatureScale, choice.Scale);
  AddFieldString(fd, names::CurvatureChoice, pqmesh::ToString(choice.Reason));
  auto rangeArray = vtkSmartPointer<vtkDoubleArray>::New();
  rangeArray->SetName(names::CurvatureRange);
  for (double value : range)
  {
    rangeArray->InsertNextValue(value);
  }
  fd->AddArray(rangeArray);
  auto invalidArray = vtkSmartPointer<vtkIntArray>::New();
  invalidArray->SetName(names::NumberOfInvalidCurvatures);
  invalidArray->InsertNextValue(invalid);
  fd->AddArray(invalidArray);
}

} // namespace

int vtkPQCurvatureTensor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  unsigned long validation = vtkErrorCode::NoError;
  const vtkSmartPointer<vtkPolyData> surface =
    pqmesh::convert::ValidateSurface(this, input, validation);
  if (!surface)
  {
    this->SetErrorCode(validation);
    return 0;
  }
  this->UpdateProgress(0.05);
  pqmesh::CurvatureOptions options = CurvatureOptionsOf(this);
  options.Progress = pqmesh::convert::ToProgressCallback(this, 0.05, 0.9);
  pqmesh::CurvatureField field;
  pqmesh::CurvatureChoice choice;
  std::string message;
  if (const unsigned long code = pqmesh::convert::RunCore(
        [&]
        {
          field = pqmesh::EstimateCurvature(
            *pqmesh::convert::SharedTriangleMesh(surface), options, &choice);
        },
        message))
  {
    PQMESH_FAIL(code, message);
  }
  output->ShallowCopy(surface);
  StoreCurvature(field, choice, output);
  const std::size_t valid = field.NumValid();
  const std::size_t points = static_cast<std::size_t>(surface->GetNumberOfPoints());
  if (points > 0 && 2 * valid < points)
  {
    // Exit 0 with no usable estimate would look like a result: say it loudly.
    vtkWarningMacro(<< (valid == 0 ? std::string("no vertex has a")
                                   : std::to_string(points - valid) + " of " +
                                       std::to_string(points) + " vertices have no")
                    << " valid curvature estimate (CurvatureValid = 0)"
                    << (choice.Options.Method == pqmesh::CurvatureMethod::IntegralInvariants
                           ? ": the integral-invariant radius may be larger than the surface "
                             "(RadiusFactor, Radius)"
                           : ": too few neighbours (a mesh this small or this coarse?)"));
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPQCurvatureTensor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* methods[] = { "JET_FIT", "FACE_TENSORS", "INTEGRAL_INVARIANTS", "AUTOMATIC" };
  os << indent << "Method: " << methods[this->Method] << "\n";
  os << indent << "JetDegree: " << this->JetDegree << "\n";
  os << indent << "JetRings: " << this->JetRings << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
  os << indent
     << "IntegralInvariantDomain: " << (this->IntegralInvariantDomain == BALL ? "BALL" : "PATCH")
     << "\n";
  os << indent << "PatchDegree: " << this->PatchDegree << "\n";
  os << indent << "FrameDegree: " << this->FrameDegree << "\n";
  os << indent << "Scales: " << this->Scales << "\n";
  os << indent << "ScaleRatio: " << this->ScaleRatio << "\n";
  os << indent << "ScaleConfidence: " << this->ScaleConfidence << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
}
