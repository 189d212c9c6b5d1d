#include "vtkPQCurvatureTensor.h"

#include "vtkPQCoreConversion.h"
#include "vtkPQErrorCode.h"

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

vtkStandardNewMacro(vtkPQCurvatureTensor);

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

  pqmesh::CurvatureOptions options;
  options.Method = this->Method == FACE_TENSORS ? pqmesh::CurvatureMethod::FaceTensors
                   : this->Method == INTEGRAL_INVARIANTS
                     ? pqmesh::CurvatureMethod::IntegralInvariants
                     : pqmesh::CurvatureMethod::JetFit;
  options.Jet.Degree = this->JetDegree;
  options.Jet.Rings = this->JetRings;
  options.Integral.Radius = this->Radius;
  options.Integral.RadiusFactor = this->RadiusFactor;
  options.Integral.Domain = this->IntegralInvariantDomain == BALL
                              ? pqmesh::IntegralInvariantDomain::Ball
                              : pqmesh::IntegralInvariantDomain::Patch;
  options.Integral.PatchDegree = this->PatchDegree;
  options.Integral.Scales = this->Scales;
  options.Integral.ScaleRatio = this->ScaleRatio;
  options.Integral.ConfidenceFactor = this->ScaleConfidence;
  options.SmoothingIterations = this->SmoothingIterations;
  options.Progress = pqmesh::convert::ToProgressCallback(this, 0.05, 0.9);

  pqmesh::CurvatureField field;
  std::string message;
  if (const unsigned long code = pqmesh::convert::RunCore(
        [&]
        {
          const pqmesh::TriangleMesh mesh = pqmesh::convert::ToTriangleMesh(surface);
          field = pqmesh::EstimateCurvature(mesh, options);
        },
        message))
  {
    if (!message.empty())
    {
      vtkErrorMacro(<< message);
    }
    this->SetErrorCode(code);
    return 0;
  }

  output->ShallowCopy(surface);
  vtkPointData* pd = output->GetPointData();
  pd->SetNormals(pqmesh::convert::ToVTKArray(field.Normals, "Normals"));
  pd->AddArray(pqmesh::convert::ToVTKArray(field.Curvatures, "PrincipalCurvatures"));
  pd->AddArray(pqmesh::convert::ToVTKArray(field.Directions1, "PrincipalDirection1"));
  pd->AddArray(pqmesh::convert::ToVTKArray(field.Directions2, "PrincipalDirection2"));
  Eigen::MatrixXd tensor(6, field.NumVertices());
  for (pqmesh::Index v = 0; v < field.NumVertices(); ++v)
  {
    const Eigen::Matrix3d t = field.Tensor(v);
    tensor.col(v) << t(0, 0), t(1, 1), t(2, 2), t(0, 1), t(1, 2), t(0, 2);
  }
  pd->AddArray(pqmesh::convert::ToVTKArray(tensor, "CurvatureTensor"));
  pd->AddArray(pqmesh::convert::ToVTKIntArray(field.Valid, "CurvatureValid"));
  pd->AddArray(pqmesh::convert::ToVTKIntArray(field.Flags, "CurvatureFlags"));
  pd->AddArray(pqmesh::convert::ToVTKArray(
    Eigen::Map<const Eigen::RowVectorXd>(field.Diagnostic.data(), field.NumVertices()),
    "CurvatureDiagnostic"));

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
  pqmesh::convert::AddFieldString(fd, "CurvatureMethod", pqmesh::ToString(options.Method));
  auto rangeArray = vtkSmartPointer<vtkDoubleArray>::New();
  rangeArray->SetName("CurvatureRange");
  for (double value : range)
  {
    rangeArray->InsertNextValue(value);
  }
  fd->AddArray(rangeArray);
  auto invalidArray = vtkSmartPointer<vtkIntArray>::New();
  invalidArray->SetName("NumberOfInvalidCurvatures");
  invalidArray->InsertNextValue(invalid);
  fd->AddArray(invalidArray);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPQCurvatureTensor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* methods[] = { "JET_FIT", "FACE_TENSORS", "INTEGRAL_INVARIANTS" };
  os << indent << "Method: " << methods[this->Method] << "\n";
  os << indent << "JetDegree: " << this->JetDegree << "\n";
  os << indent << "JetRings: " << this->JetRings << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
  os << indent
     << "IntegralInvariantDomain: " << (this->IntegralInvariantDomain == BALL ? "BALL" : "PATCH")
     << "\n";
  os << indent << "PatchDegree: " << this->PatchDegree << "\n";
  os << indent << "Scales: " << this->Scales << "\n";
  os << indent << "ScaleRatio: " << this->ScaleRatio << "\n";
  os << indent << "ScaleConfidence: " << this->ScaleConfidence << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
}
