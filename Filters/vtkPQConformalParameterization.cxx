#include "vtkPQConformalParameterization.h"

#include "vtkPQArrayNames.h"

#include "vtkPQErrorCode.h"
#include "vtkPQFilterSupport.h"

#include "Fields/ConformalParameterization.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace names = pqmesh::names;

vtkStandardNewMacro(vtkPQConformalParameterization);

namespace
{

/// The map's arrays and figures on `output` (the input's shallow copy), the plane as its points
/// with `outputPlane`.
void StoreMap(const pqmesh::ConformalParameterizationResult& result, vtkPolyData* input,
  bool outputPlane, vtkPolyData* output)
{
  using namespace pqmesh::convert;
  output->ShallowCopy(input);
  const vtkIdType n = input->GetNumberOfPoints();
  const vtkIdType faces = input->GetNumberOfPolys();
  auto coordinates = NewDoubleArray(names::ConformalCoordinates, 2, n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    coordinates->SetTuple(v, result.Coordinates.col(v).data());
  }
  output->GetPointData()->AddArray(coordinates);
  auto angle = NewDoubleArray(names::AngleDistortion, 1, faces);
  auto area = NewDoubleArray(names::AreaDistortion, 1, faces);
  for (vtkIdType f = 0; f < faces; ++f)
  {
    angle->SetValue(f, result.AngleDistortion[static_cast<std::size_t>(f)]);
    area->SetValue(f, result.AreaDistortion[static_cast<std::size_t>(f)]);
  }
  output->GetCellData()->AddArray(angle);
  output->GetCellData()->AddArray(area);
  if (outputPlane)
  {
    // The surface's points move to point data; the points become the plane's.
    auto surface = vtkSmartPointer<vtkDoubleArray>::New();
    surface->DeepCopy(input->GetPoints()->GetData());
    surface->SetName(names::SurfacePoints);
    output->GetPointData()->AddArray(surface);
    auto plane = vtkSmartPointer<vtkPoints>::New();
    plane->SetDataTypeToDouble();
    plane->SetNumberOfPoints(n);
    for (vtkIdType v = 0; v < n; ++v)
    {
      plane->SetPoint(v, result.Coordinates(0, v), result.Coordinates(1, v), 0.0);
    }
    output->SetPoints(plane);
    output->GetPointData()->RemoveArray(names::Normals); // the surface's, not the plane's
  }
  vtkFieldData* fd = output->GetFieldData();
  AddFieldValue(fd, names::MeanAngleDistortion, result.MeanAngleDistortion);
  AddFieldValue(fd, names::MaximumAngleDistortion, result.MaximumAngleDistortion);
  AddFieldValue(fd, names::MeanLogAreaDistortion, result.MeanLogAreaDistortion);
  AddFieldCount(fd, names::NumberOfFlippedFaces, result.NumFlippedFaces);
  AddFieldValue(fd, names::ConformalEigenvalue, result.Eigenvalue);
  AddFieldCount(fd, names::ConformalIterations, result.Iterations);
}

} // namespace

int vtkPQConformalParameterization::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->SetErrorCode(vtkErrorCode::NoError);

  pqmesh::ConformalParameterizationResult result;
  std::string message;
  this->UpdateProgress(0.0);
  if (const unsigned long code = pqmesh::convert::RunCore(
        [&]
        {
          pqmesh::ConformalParameterizationOptions options;
          options.Tolerance = this->Tolerance;
          options.MaximumIterations = this->MaximumIterations;
          result = pqmesh::ComputeConformalParameterization(
            *pqmesh::convert::SharedTriangleMesh(input), options);
        },
        message))
  {
    PQMESH_FAIL(code, message);
  }

  StoreMap(result, input, this->OutputPlane != 0, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPQConformalParameterization::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputPlane: " << (this->OutputPlane ? "On" : "Off") << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
}
