#include "vtkPQCurvatureLineTracer.h"

#include "vtkPQArrayNames.h"
#include "vtkPQErrorCode.h"
#include "vtkPQFilterSupport.h"

#include "Lines/LineNetwork.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPolyData.h>

#include <string>

namespace names = pqmesh::names;

vtkStandardNewMacro(vtkPQCurvatureLineTracer);

static_assert(vtkPQCurvatureLineTracer::AUTOMATIC == int(pqmesh::FieldChoice::Automatic) &&
                vtkPQCurvatureLineTracer::RELATIVE == int(pqmesh::FieldChoice::Relative),
  "Field is pqmesh::FieldChoice");
static_assert(vtkPQCurvatureLineTracer::SURFACE == int(pqmesh::Domain::Surface) &&
                vtkPQCurvatureLineTracer::CONFORMAL == int(pqmesh::Domain::Conformal),
  "Domain is pqmesh::Domain");
static_assert(vtkPQCurvatureLineTracer::SMOOTH == int(pqmesh::DirectionField::Smooth),
  "DirectionField is pqmesh::DirectionField");

namespace
{

/// The surface with what the lines were traced on (the filter's output 1).
void StoreSurface(vtkPolyData* input, const pqmesh::LineNetworkResult& result, vtkPolyData* out)
{
  out->ShallowCopy(input);
  vtkPointData* pd = out->GetPointData();
  if (result.Network.Domain == pqmesh::Domain::Conformal && result.Network.MapSolved)
  {
    pd->AddArray(
      pqmesh::convert::ToVTKArray(result.Network.Parameters, names::ConformalCoordinates));
  }
  if (result.Directions != pqmesh::DirectionField::Smooth)
  {
    return;
  }
  const pqmesh::ConjugateLineFieldResult& pair = result.Pair;
  pd->AddArray(pqmesh::convert::ToVTKArray(pair.Field.Directions1, names::LineDirection1));
  pd->AddArray(pqmesh::convert::ToVTKArray(pair.Field.Directions2, names::LineDirection2));
  pd->AddArray(
    pqmesh::convert::ToVTKArray(Eigen::Map<const Eigen::RowVectorXd>(pair.Smooth.Magnitudes.data(),
                                  static_cast<Eigen::Index>(pair.Smooth.Magnitudes.size())),
      names::LineFieldMagnitude));
  pd->AddArray(pqmesh::convert::ToVTKIntArray(pair.Field.Valid, names::LineFieldValid));
}

/// The network's summary in the lines' field data.
void StoreSummary(const pqmesh::LineNetworkResult& result, vtkFieldData* fd)
{
  using namespace pqmesh::convert;
  const pqmesh::LineTracingResult& lines = result.Network;
  AddFieldString(fd, names::LineField, result.IsRelative ? "relative" : "classical");
  AddFieldCount(fd, names::NumberOfFamily1Lines, lines.NumLines[0]);
  AddFieldCount(fd, names::NumberOfFamily2Lines, lines.NumLines[1]);
  AddFieldCount(fd, names::NumberOfRejectedLines, lines.NumRejected);
  AddFieldValue(fd, names::UncoveredFraction1, lines.UncoveredFraction[0]);
  AddFieldValue(fd, names::UncoveredFraction2, lines.UncoveredFraction[1]);
  AddFieldValue(fd, names::Epsilon, lines.Epsilon);
  AddFieldValue(fd, names::FlatCurvature, lines.FlatCurvature);
  AddFieldValue(fd, names::MaximumLength, lines.MaximumLength);
  AddFieldValue(fd, names::MedianSpacing, lines.MedianSpacing);
  const bool smooth = result.Directions == pqmesh::DirectionField::Smooth;
  AddFieldString(fd, names::DirectionField, smooth ? "smooth" : "tensor");
  const bool inPlane = lines.Domain == pqmesh::Domain::Conformal;
  AddFieldString(fd, names::Domain, pqmesh::ToString(lines.Domain));
  if (inPlane)
  {
    AddFieldValue(fd, names::MeanAngleDistortion, lines.MeanAngleDistortion);
    AddFieldCount(fd, names::NumberOfSteps, lines.NumSteps);
    AddFieldCount(fd, names::NumberOfRejectedSteps, lines.NumRejectedSteps);
  }
  if (smooth)
  {
    const pqmesh::ConjugateLineFieldResult& pair = result.Pair;
    AddFieldValue(fd, names::FieldEnergy, pair.Smooth.Energy);
    AddFieldCount(fd, names::NumberOfFieldSingularities,
      static_cast<long long>(pair.Smooth.SingularFaces.size()));
    AddFieldValue(fd, names::FieldIndexSum, pair.Smooth.IndexSum);
    AddFieldValue(fd, names::MinimumPairAngle, pair.MinimumPairAngle);
    AddFieldValue(fd, names::MedianPairAngle, pair.MedianPairAngle);
    AddFieldCount(fd, names::NumberOfDegeneratePairs, pair.NumDegeneratePairs);
  }
}

/// The Core options the filter's settings make.
pqmesh::LineNetworkOptions NetworkOptions(vtkPQCurvatureLineTracer* f)
{
  pqmesh::LineNetworkOptions options;
  options.Directions = static_cast<pqmesh::DirectionField>(f->GetDirectionField());
  options.Pair.Smooth.Alignment = f->GetFieldAlignment();
  options.Pair.Smooth.AlignToBoundary = f->GetFieldBoundaryAlignment() != 0;
  pqmesh::LineTracingOptions& tracing = options.Tracing;
  tracing.Integration = f->GetIntegration() == vtkPQCurvatureLineTracer::FACE_SEGMENTS
                          ? pqmesh::LineIntegration::FaceSegments
                          : pqmesh::LineIntegration::RungeKutta;
  tracing.Domain = static_cast<pqmesh::Domain>(f->GetDomain());
  tracing.DomainTolerance = f->GetDomainTolerance();
  tracing.Initial = f->GetInitialSeeds() == vtkPQCurvatureLineTracer::ANISOTROPIC
                      ? pqmesh::InitialSeeds::Anisotropic
                      : pqmesh::InitialSeeds::Separatrices;
  tracing.Epsilon = f->GetEpsilon();
  tracing.FlatCurvature = f->GetFlatCurvature();
  tracing.Spacing = f->GetSpacing();
  tracing.StopFactor = f->GetStopFactor();
  tracing.FillFactor = f->GetFillFactor();
  tracing.MinimumLengthFactor = f->GetMinimumLengthFactor();
  tracing.MaximumLength = f->GetMaximumLength();
  tracing.IsotropyThreshold = f->GetIsotropyThreshold();
  tracing.StepFactor = f->GetStepFactor();
  tracing.Families = f->GetFamilies();
  tracing.MaximumLines = f->GetMaximumLines();
  return options;
}

} // namespace

vtkPQCurvatureLineTracer::vtkPQCurvatureLineTracer()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(3);
  pqmesh::convert::SetFieldArrayDefaults(this);
}

int vtkPQCurvatureLineTracer::FillInputPortInformation(int port, vtkInformation* info)
{
  if (!this->Superclass::FillInputPortInformation(port, info))
  {
    return 0;
  }
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

void vtkPQCurvatureLineTracer::SetUmbilicsConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(2, output);
}

void vtkPQCurvatureLineTracer::SetUmbilicsData(vtkDataObject* umbilics)
{
  this->SetInputData(2, umbilics);
}

void vtkPQCurvatureLineTracer::SetSeedsConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkPQCurvatureLineTracer::SetSeedsData(vtkDataObject* seeds)
{
  this->SetInputData(1, seeds);
}

int vtkPQCurvatureLineTracer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPointSet* seedInput = vtkPointSet::GetData(inputVector[1]);
  vtkPointSet* umbilicInput = vtkPointSet::GetData(inputVector[2]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* surfaceOutput = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* singularityOutput = vtkPolyData::GetData(outputVector, 2);
  surfaceOutput->Initialize();
  singularityOutput->Initialize();
  this->SetErrorCode(vtkErrorCode::NoError);
  const pqmesh::convert::FieldArrays arrays = pqmesh::convert::FetchFieldArrays(
    [&](int k) { return this->GetInputArrayToProcess(k, inputVector); });
  pqmesh::StageFields fields;
  std::string message;
  if (!pqmesh::convert::ToStageFields(
        input, arrays, static_cast<pqmesh::FieldChoice>(this->Field), fields, message))
  {
    PQMESH_FAIL(vtkPQErrorCode::BadInputError, message);
  }
  pqmesh::LineNetworkResult result;
  if (const unsigned long code = pqmesh::convert::RunCore(
        [&]
        {
          const auto mesh = pqmesh::convert::SharedTriangleMesh(input);
          const std::vector<pqmesh::Umbilic> given =
            pqmesh::convert::ToUmbilics(umbilicInput, *mesh);
          const std::optional<Eigen::Matrix2Xd> map = pqmesh::convert::ToConformalMap(input);
          result = pqmesh::ComputeLineNetwork(*mesh, fields, umbilicInput ? &given : nullptr,
            pqmesh::convert::ToUserSeeds(seedInput), NetworkOptions(this),
            pqmesh::convert::ToProgressCallback(this), map ? &*map : nullptr);
        },
        message))
  {
    PQMESH_FAIL(code, message);
  }
  for (const std::string& warning : result.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  pqmesh::convert::ToVTKLines(result.Network.Lines, output);
  StoreSummary(result, output->GetFieldData());
  StoreSurface(input, result, surfaceOutput);
  if (result.Directions == pqmesh::DirectionField::Smooth)
  {
    pqmesh::convert::ToUmbilicPoints(result.Umbilics, singularityOutput);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPQCurvatureLineTracer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* fields[] = { "AUTOMATIC", "CLASSICAL", "RELATIVE" };
  os << indent << "Field: " << fields[this->Field] << "\n";
  os << indent << "DirectionField: " << (this->DirectionField == SMOOTH ? "SMOOTH" : "TENSOR")
     << "\n";
  os << indent << "FieldAlignment: " << this->FieldAlignment << "\n";
  os << indent << "FieldBoundaryAlignment: " << (this->FieldBoundaryAlignment ? "On" : "Off")
     << "\n";
  os << indent
     << "Integration: " << (this->Integration == FACE_SEGMENTS ? "FACE_SEGMENTS" : "RUNGE_KUTTA")
     << "\n";
  const char* domains[] = { "AUTOMATIC_DOMAIN", "SURFACE", "CONFORMAL" };
  os << indent << "Domain: " << domains[this->Domain] << "\n";
  os << indent << "DomainTolerance: " << this->DomainTolerance << "\n";
  os << indent
     << "InitialSeeds: " << (this->InitialSeeds == ANISOTROPIC ? "ANISOTROPIC" : "SEPARATRICES")
     << "\n";
  os << indent << "Epsilon: " << this->Epsilon << "\n";
  os << indent << "FlatCurvature: " << this->FlatCurvature << "\n";
  os << indent << "Spacing: " << this->Spacing << "\n";
  os << indent << "StopFactor: " << this->StopFactor << "\n";
  os << indent << "FillFactor: " << this->FillFactor << "\n";
  os << indent << "MinimumLengthFactor: " << this->MinimumLengthFactor << "\n";
  os << indent << "MaximumLength: " << this->MaximumLength << "\n";
  os << indent << "IsotropyThreshold: " << this->IsotropyThreshold << "\n";
  os << indent << "StepFactor: " << this->StepFactor << "\n";
  os << indent << "Families: " << this->Families << "\n";
  os << indent << "MaximumLines: " << this->MaximumLines << "\n";
}
