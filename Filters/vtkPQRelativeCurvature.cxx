#include "vtkPQRelativeCurvature.h"

#include "vtkPQCoreConversion.h"
#include "vtkPQErrorCode.h"
#include "vtkPQRelativeSphere.h"

#include "Relative/RelativeCurvature.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkStandardNewMacro(vtkPQRelativeCurvature);
vtkCxxSetObjectMacro(vtkPQRelativeCurvature, RelativeSphere, vtkPQRelativeSphere);

vtkPQRelativeCurvature::~vtkPQRelativeCurvature()
{
  this->SetRelativeSphere(nullptr);
}

vtkMTimeType vtkPQRelativeCurvature::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->RelativeSphere)
  {
    time = std::max(time, this->RelativeSphere->GetMTime());
  }
  return time;
}

int vtkPQRelativeCurvature::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  pqmesh::CurvatureField field;
  if (!pqmesh::convert::ToCurvatureField(input, field))
  {
    vtkErrorMacro(<< "the input has no curvature tensor (point arrays Normals, "
                     "PrincipalCurvatures, PrincipalDirection1, PrincipalDirection2): run "
                     "vtkPQCurvatureTensor first");
    this->SetErrorCode(vtkPQErrorCode::BadInputError);
    return 0;
  }
  const pqmesh::Index n = field.NumVertices();

  pqmesh::RelativeCurvatureField relative;
  pqmesh::RelativeSphereSurvey survey;
  std::string description = "sphere 1";
  std::string message;
  if (const unsigned long code = pqmesh::convert::RunCore(
        [&]
        {
          auto unit = vtkSmartPointer<vtkPQRelativeSphere>::New();
          vtkPQRelativeSphere* sphere = this->RelativeSphere ? this->RelativeSphere : unit.Get();
          description = sphere->Describe();
          const std::unique_ptr<pqmesh::RelativeSphere> core = sphere->Build();
          survey = pqmesh::SurveyRelativeSphere(*core, 5000);
          relative = pqmesh::ComputeRelativeCurvature(
            field, *core, pqmesh::convert::ToProgressCallback(this));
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

  output->ShallowCopy(input);
  vtkPointData* out = output->GetPointData();
  out->AddArray(pqmesh::convert::ToVTKArray(relative.Curvatures, "RelativeCurvatures"));
  out->AddArray(pqmesh::convert::ToVTKArray(relative.Directions1, "RelativeDirection1"));
  out->AddArray(pqmesh::convert::ToVTKArray(relative.Directions2, "RelativeDirection2"));
  out->AddArray(pqmesh::convert::ToVTKArray(relative.GaussImage, "RelativeGaussImage"));
  out->AddArray(pqmesh::convert::ToVTKArray(
    Eigen::Map<const Eigen::RowVectorXd>(relative.Angles.data(), n), "RelativeAngle"));
  out->AddArray(pqmesh::convert::ToVTKIntArray(relative.Valid, "RelativeValid"));

  double smallest = 90;
  for (pqmesh::Index v = 0; v < n; ++v)
  {
    if (relative.Valid[v])
    {
      smallest = std::min(smallest, relative.Angles[v]);
    }
  }
  vtkFieldData* fd = output->GetFieldData();
  pqmesh::convert::AddFieldString(fd, "RelativeSphere", description);
  auto nonConvex = vtkSmartPointer<vtkIntArray>::New();
  nonConvex->SetName("NumberOfNonConvexNormals");
  nonConvex->InsertNextValue(static_cast<int>(relative.NumNonConvex));
  fd->AddArray(nonConvex);
  auto angle = vtkSmartPointer<vtkDoubleArray>::New();
  angle->SetName("SmallestRelativeAngle");
  angle->InsertNextValue(smallest);
  fd->AddArray(angle);
  auto bound = vtkSmartPointer<vtkDoubleArray>::New();
  bound->SetName("MinimumAngleBound");
  bound->InsertNextValue(survey.MinimumAngleBound);
  fd->AddArray(bound);
  auto radius = vtkSmartPointer<vtkDoubleArray>::New();
  radius->SetName("MinimumPrincipalRadius");
  radius->InsertNextValue(survey.MinimumRadius);
  fd->AddArray(radius);
  auto ratio = vtkSmartPointer<vtkDoubleArray>::New();
  ratio->SetName("MaximumRadiusRatio");
  ratio->InsertNextValue(survey.MaximumRatio);
  fd->AddArray(ratio);
  if (relative.NumNonConvex > 0)
  {
    vtkWarningMacro(<< "the relative sphere (" << description << ") is not strictly convex at "
                    << relative.NumNonConvex << " of the surface's " << n
                    << " normals: those vertices have no relative curvature (RelativeValid 0)"
                    << " (a spherical-harmonic R: raise its degree, thesis 6.2)");
  }
  else if (!(survey.MinimumRadius > 0))
  {
    const Eigen::Vector3d& where = survey.MinimumRadiusNormal;
    vtkWarningMacro(<< "the relative sphere (" << description
                    << ") is not strictly convex: principal radius " << survey.MinimumRadius
                    << " at the normal (" << where.x() << ", " << where.y() << ", " << where.z()
                    << "), where the surface has no normal");
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPQRelativeCurvature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RelativeSphere: "
     << (this->RelativeSphere ? this->RelativeSphere->Describe() : std::string("(unit sphere)"))
     << "\n";
}
