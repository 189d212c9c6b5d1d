#include "vtkPQCurvatureLineTracer.h"

#include "vtkPQCoreConversion.h"
#include "vtkPQErrorCode.h"

#include "Fields/ConjugateLineField.h"
#include "Lines/CurvatureLineTracing.h"
#include "Mesh/TriangleGeometry.h"
#include "Umbilics/UmbilicDetection.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkPQCurvatureLineTracer);

vtkPQCurvatureLineTracer::vtkPQCurvatureLineTracer()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(3);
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
  vtkPolyData* fieldOutput = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* singularityOutput = vtkPolyData::GetData(outputVector, 2);
  fieldOutput->Initialize();
  singularityOutput->Initialize();
  this->SetErrorCode(vtkErrorCode::NoError);
  const bool smooth = this->DirectionField == SMOOTH;

  pqmesh::convert::StageFields fields;
  std::string defect;
  if (!pqmesh::convert::ToStageFields(input, this->Field, fields, defect))
  {
    vtkErrorMacro(<< defect);
    this->SetErrorCode(vtkPQErrorCode::BadInputError);
    return 0;
  }
  const bool relative = fields.IsRelative;
  const double unit = fields.Unit;
  const pqmesh::CurvatureField& classical = fields.Classical;
  const pqmesh::CurvatureField& field = fields.Field();

  std::vector<pqmesh::UserSeed> seeds;
  if (seedInput && seedInput->GetPoints())
  {
    vtkDataArray* family = seedInput->GetPointData()->GetArray("Family");
    for (vtkIdType i = 0; i < seedInput->GetNumberOfPoints(); ++i)
    {
      double p[3];
      seedInput->GetPoint(i, p);
      pqmesh::UserSeed seed;
      seed.Position = Eigen::Vector3d(p[0], p[1], p[2]);
      if (family && family->GetNumberOfTuples() == seedInput->GetNumberOfPoints())
      {
        const double value = family->GetComponent(i, 0);
        seed.Family = value == 1 || value == 2 ? static_cast<int>(value) : 0;
      }
      seeds.push_back(seed);
    }
  }

  pqmesh::LineTracingOptions options;
  options.Integration = this->Integration == FACE_SEGMENTS ? pqmesh::LineIntegration::FaceSegments
                                                           : pqmesh::LineIntegration::RungeKutta;
  options.Domain =
    this->Domain == CONFORMAL ? pqmesh::LineDomain::Conformal : pqmesh::LineDomain::Surface;
  options.DomainTolerance = this->DomainTolerance;
  options.Initial = this->InitialSeeds == ANISOTROPIC ? pqmesh::InitialSeeds::Anisotropic
                                                      : pqmesh::InitialSeeds::Separatrices;
  options.Epsilon = this->Epsilon;
  options.FlatCurvature = this->FlatCurvature;
  options.Spacing = this->Spacing;
  options.StopFactor = this->StopFactor;
  options.FillFactor = this->FillFactor;
  options.MinimumLengthFactor = this->MinimumLengthFactor;
  options.MaximumLength = this->MaximumLength;
  options.IsotropyThreshold = this->IsotropyThreshold;
  options.StepFactor = this->StepFactor;
  options.Families = this->Families;
  options.MaximumLines = this->MaximumLines;

  pqmesh::LineTracingResult result;
  pqmesh::ConjugateLineFieldResult pair;
  std::vector<pqmesh::Umbilic> umbilics;
  std::string message;
  vtkSmartPointer<vtkDoubleArray> conformal;
  if (const unsigned long code = pqmesh::convert::RunCore(
        [&]
        {
          const pqmesh::TriangleMesh mesh = pqmesh::convert::ToTriangleMesh(input);
          const pqmesh::CurvatureField* lines = &field;
          double lineUnit = unit;
          if (smooth)
          {
            pqmesh::ConjugateLineFieldOptions pairOptions;
            pairOptions.Smooth.Alignment = this->FieldAlignment;
            pairOptions.Smooth.AlignToBoundary = this->FieldBoundaryAlignment != 0;
            pairOptions.CurvatureUnit = unit;
            pair = pqmesh::ComputeConjugateLineField(mesh, field, classical, pairOptions);
            lines = &pair.Field;
            // The pair's ±1 are numbers, not curvatures: a unit of 1/100 of the diagonal makes
            // the isotropy floor κ0 = unit / diagonal the same 0.01 at any scale.
            lineUnit = 0.01 * mesh.BoundingBox().diagonal().norm();
          }
          this->UpdateProgress(0.05);
          const pqmesh::PrincipalFieldView view{ lines->Normals, lines->Curvatures,
            lines->Directions1, lines->Directions2, lines->Valid, lineUnit };
          const pqmesh::PrincipalFieldView surface{ classical.Normals, classical.Curvatures,
            classical.Directions1, classical.Directions2, classical.Valid };
          if (smooth && umbilicInput && umbilicInput->GetPointData()->GetArray("Manual"))
          {
            vtkDataArray* manual = umbilicInput->GetPointData()->GetArray("Manual");
            for (vtkIdType i = 0; i < manual->GetNumberOfTuples(); ++i)
            {
              if (manual->GetComponent(i, 0) != 0)
              {
                vtkWarningMacro(<< "DirectionField SMOOTH: the manual umbilics of input 2 are "
                                   "not used (the smooth field's singularities seed the lines)");
                break;
              }
            }
          }
          if (umbilicInput && !smooth)
          {
            std::string defect;
            umbilics = pqmesh::convert::ToUmbilics(umbilicInput, mesh, defect);
            if (!defect.empty())
            {
              throw pqmesh::InputError(defect);
            }
          }
          else
          {
            umbilics = pqmesh::DetectUmbilics(
              mesh, view, {}, {}, pqmesh::convert::ToProgressCallback(this, 0.05, 0.05))
                         .Umbilics;
          }
          result = pqmesh::TraceCurvatureLines(mesh, view, surface, umbilics, options, seeds,
            pqmesh::convert::ToProgressCallback(this, 0.1, 0.9));
          if (result.Domain == pqmesh::LineDomain::Conformal)
          {
            // Each point's (u, v), from its face's corners.
            conformal = pqmesh::convert::NewDoubleArray("ConformalCoordinates", 2, 0);
            for (const pqmesh::TracedLine& line : result.Lines)
            {
              for (std::size_t i = 0; i < line.Points.size(); ++i)
              {
                const pqmesh::Face& face = mesh.GetFace(line.Faces[i]);
                const Eigen::Vector3d w = pqmesh::ClosestPointBarycentric(
                  line.Points[i], mesh.Point(face[0]), mesh.Point(face[1]), mesh.Point(face[2]));
                const Eigen::Vector2d uv = w[0] * result.Parameters.col(face[0]) +
                                           w[1] * result.Parameters.col(face[1]) +
                                           w[2] * result.Parameters.col(face[2]);
                conformal->InsertNextTuple(uv.data());
              }
            }
          }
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

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto faceId = pqmesh::convert::NewIntArray("FaceId");
  auto family = pqmesh::convert::NewIntArray("Family");
  auto level = pqmesh::convert::NewIntArray("Level");
  auto termination = pqmesh::convert::NewIntArray("Termination");
  auto startTermination = pqmesh::convert::NewIntArray("StartTermination");
  auto closed = pqmesh::convert::NewIntArray("Closed");
  auto seedType = pqmesh::convert::NewIntArray("SeedType");
  auto length = pqmesh::convert::NewDoubleArray("Length", 1, 0);
  std::vector<vtkIdType> ids;
  for (const pqmesh::TracedLine& line : result.Lines)
  {
    ids.clear();
    for (std::size_t i = 0; i < line.Points.size(); ++i)
    {
      ids.push_back(points->InsertNextPoint(line.Points[i].data()));
      faceId->InsertNextValue(static_cast<int>(line.Faces[i]));
    }
    if (line.Closed)
    {
      ids.push_back(ids.front());
    }
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    family->InsertNextValue(line.Family);
    level->InsertNextValue(line.Level);
    termination->InsertNextValue(line.EndTermination);
    startTermination->InsertNextValue(line.StartTermination);
    closed->InsertNextValue(line.Closed ? 1 : 0);
    seedType->InsertNextValue(line.Seed);
    length->InsertNextValue(line.Length);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(faceId);
  if (conformal)
  {
    output->GetPointData()->AddArray(conformal);
  }
  vtkCellData* cd = output->GetCellData();
  for (vtkDataArray* array : std::initializer_list<vtkDataArray*>{
         family, level, termination, startTermination, closed, seedType, length })
  {
    cd->AddArray(array);
  }
  vtkFieldData* fd = output->GetFieldData();
  pqmesh::convert::AddFieldString(fd, "LineField", relative ? "relative" : "classical");
  pqmesh::convert::AddFieldCount(fd, "NumberOfFamily1Lines", result.NumLines[0]);
  pqmesh::convert::AddFieldCount(fd, "NumberOfFamily2Lines", result.NumLines[1]);
  pqmesh::convert::AddFieldCount(fd, "NumberOfRejectedLines", result.NumRejected);
  pqmesh::convert::AddFieldValue(fd, "UncoveredFraction1", result.UncoveredFraction[0]);
  pqmesh::convert::AddFieldValue(fd, "UncoveredFraction2", result.UncoveredFraction[1]);
  pqmesh::convert::AddFieldValue(fd, "Epsilon", result.Epsilon);
  pqmesh::convert::AddFieldValue(fd, "FlatCurvature", result.FlatCurvature);
  pqmesh::convert::AddFieldValue(fd, "MaximumLength", result.MaximumLength);
  pqmesh::convert::AddFieldValue(fd, "MedianSpacing", result.MedianSpacing);
  pqmesh::convert::AddFieldString(fd, "DirectionField", smooth ? "smooth" : "tensor");
  const bool inPlane = result.Domain == pqmesh::LineDomain::Conformal;
  pqmesh::convert::AddFieldString(fd, "Domain", inPlane ? "conformal" : "surface");
  if (inPlane)
  {
    pqmesh::convert::AddFieldValue(fd, "MeanAngleDistortion", result.MeanAngleDistortion);
    pqmesh::convert::AddFieldCount(fd, "NumberOfSteps", result.NumSteps);
    pqmesh::convert::AddFieldCount(fd, "NumberOfRejectedSteps", result.NumRejectedSteps);
  }
  if (!result.DomainFallback.empty())
  {
    vtkWarningMacro(<< "Domain CONFORMAL: " << result.DomainFallback
                    << "; the lines are traced on the mesh");
  }
  if (smooth)
  {
    pqmesh::convert::AddFieldValue(fd, "FieldEnergy", pair.Smooth.Energy);
    pqmesh::convert::AddFieldCount(
      fd, "NumberOfFieldSingularities", static_cast<long long>(pair.Smooth.SingularFaces.size()));
    pqmesh::convert::AddFieldValue(fd, "FieldIndexSum", pair.Smooth.IndexSum);
    pqmesh::convert::AddFieldValue(fd, "MinimumPairAngle", pair.MinimumPairAngle);
    pqmesh::convert::AddFieldValue(fd, "MedianPairAngle", pair.MedianPairAngle);
    pqmesh::convert::AddFieldCount(fd, "NumberOfDegeneratePairs", pair.NumDegeneratePairs);

    fieldOutput->ShallowCopy(input);
    const vtkIdType n = input->GetNumberOfPoints();
    auto d1 = pqmesh::convert::NewDoubleArray("LineDirection1", 3, n);
    auto d2 = pqmesh::convert::NewDoubleArray("LineDirection2", 3, n);
    auto magnitude = pqmesh::convert::NewDoubleArray("LineFieldMagnitude", 1, n);
    auto valid = pqmesh::convert::NewIntArray("LineFieldValid", n);
    for (vtkIdType v = 0; v < n; ++v)
    {
      d1->SetTuple(v, pair.Field.Directions1.col(v).data());
      d2->SetTuple(v, pair.Field.Directions2.col(v).data());
      magnitude->SetValue(v, pair.Smooth.Magnitudes[static_cast<std::size_t>(v)]);
      valid->SetValue(v, pair.Field.Valid[static_cast<std::size_t>(v)]);
    }
    vtkPointData* pd = fieldOutput->GetPointData();
    for (vtkDataArray* array : std::initializer_list<vtkDataArray*>{ d1, d2, magnitude, valid })
    {
      pd->AddArray(array);
    }
    pqmesh::convert::ToUmbilicPoints(umbilics, singularityOutput);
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
  os << indent << "Domain: " << (this->Domain == CONFORMAL ? "CONFORMAL" : "SURFACE") << "\n";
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
