#include "vtkPQRelativeCurvature.h"

#include "vtkPQArrayNames.h"
#include "vtkPQErrorCode.h"
#include "vtkPQFilterSupport.h"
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

namespace names = pqmesh::names;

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

namespace
{

/// Stage 2's arrays and summary on `output` (the input's shallow copy).
void StoreRelativeField(const pqmesh::RelativeCurvatureField& relative,
  const pqmesh::RelativeSphereSurvey& survey, const std::string& description, vtkPolyData* output)
{
  using namespace pqmesh::convert;
  const pqmesh::Index n = static_cast<pqmesh::Index>(relative.Valid.size());
  vtkPointData* out = output->GetPointData();
  out->AddArray(ToVTKArray(relative.Curvatures, names::RelativeCurvatures));
  out->AddArray(ToVTKArray(relative.Directions1, names::RelativeDirection1));
  out->AddArray(ToVTKArray(relative.Directions2, names::RelativeDirection2));
  out->AddArray(ToVTKArray(relative.GaussImage, names::RelativeGaussImage));
  out->AddArray(ToVTKArray(
    Eigen::Map<const Eigen::RowVectorXd>(relative.Angles.data(), n), names::RelativeAngle));
  out->AddArray(ToVTKIntArray(relative.Valid, names::RelativeValid));
  double smallest = 90;
  for (pqmesh::Index v = 0; v < n; ++v)
  {
    if (relative.Valid[v])
    {
      smallest = std::min(smallest, relative.Angles[v]);
    }
  }
  vtkFieldData* fd = output->GetFieldData();
  AddFieldString(fd, names::RelativeSphere, description);
  AddFieldCount(fd, names::NumberOfNonConvexNormals, static_cast<long long>(relative.NumNonConvex));
  AddFieldValue(fd, names::SmallestRelativeAngle, smallest);
  AddFieldValue(fd, names::MinimumAngleBound, survey.MinimumAngleBound);
  AddFieldValue(fd, names::MinimumPrincipalRadius, survey.MinimumRadius);
  AddFieldValue(fd, names::MaximumRadiusRatio, survey.MaximumRatio);
}

} // namespace

vtkPQRelativeCurvature::vtkPQRelativeCurvature()
{
  pqmesh::convert::SetFieldArrayDefaults(this, pqmesh::convert::kRelativeCurvaturesArray);
}

int vtkPQRelativeCurvature::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->SetErrorCode(vtkErrorCode::NoError);
  const pqmesh::convert::FieldArrays arrays = pqmesh::convert::FetchFieldArrays([&](int k)
    { return this->GetInputArrayToProcess(k, inputVector); },
    pqmesh::convert::kRelativeCurvaturesArray);
  pqmesh::CurvatureField field;
  std::string message;
  if (!pqmesh::convert::ToCurvatureField(input, arrays, field, message))
  {
    PQMESH_FAIL(vtkPQErrorCode::BadInputError, message);
  }
  pqmesh::RelativeCurvatureField relative;
  pqmesh::RelativeSphereSurvey survey;
  std::string description = "sphere 1";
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
    PQMESH_FAIL(code, message);
  }
  output->ShallowCopy(input);
  StoreRelativeField(relative, survey, description, output);
  if (relative.NumNonConvex > 0)
  {
    vtkWarningMacro(<< "the relative sphere (" << description << ") is not strictly convex at "
                    << relative.NumNonConvex << " of the surface's " << field.NumVertices()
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
