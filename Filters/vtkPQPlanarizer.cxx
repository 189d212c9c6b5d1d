#include "vtkPQPlanarizer.h"

#include "vtkPQArrayNames.h"
#include "vtkPQErrorCode.h"
#include "vtkPQFilterSupport.h"

#include "Planarization/Planarization.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <string>

namespace names = pqmesh::names;

vtkStandardNewMacro(vtkPQPlanarizer);

static_assert(vtkPQPlanarizer::PENALTY == int(pqmesh::PlanarizationSolver::Penalty) &&
                vtkPQPlanarizer::ANGLE_SUM == int(pqmesh::PlanarityConstraint::AngleSum) &&
                vtkPQPlanarizer::FIX_BOUNDARY == int(pqmesh::FixedVertices::Boundary),
  "the planarizer's enums are Core's");

vtkPQPlanarizer::vtkPQPlanarizer()
{
  this->SetNumberOfInputPorts(2);
}

int vtkPQPlanarizer::FillInputPortInformation(int port, vtkInformation* info)
{
  if (!this->Superclass::FillInputPortInformation(port, info))
  {
    return 0;
  }
  if (port == 1)
  {
    // Required, but checked in RequestData so that a missing reference is a BadInputError
    // with a message rather than a pipeline error.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

void vtkPQPlanarizer::SetReferenceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkPQPlanarizer::SetReferenceData(vtkDataObject* reference)
{
  this->SetInputData(1, reference);
}

namespace
{

/// The integer point array LineIds (2 components) as line pairs; empty when absent. Throws
/// InputError for non-integer values.
std::vector<std::array<pqmesh::Index, 2>> ToLineIds(vtkPolyData* mesh)
{
  std::vector<std::array<pqmesh::Index, 2>> ids;
  vtkDataArray* array = mesh->GetPointData()->GetArray(names::LineIds);
  if (!array)
  {
    return ids;
  }
  if (array->GetNumberOfComponents() != 2 ||
      array->GetNumberOfTuples() != mesh->GetNumberOfPoints())
  {
    throw pqmesh::InputError("the point array LineIds must have 2 components per point");
  }
  ids.resize(static_cast<std::size_t>(array->GetNumberOfTuples()));
  for (vtkIdType v = 0; v < array->GetNumberOfTuples(); ++v)
  {
    for (int c = 0; c < 2; ++c)
    {
      const double value = array->GetComponent(v, c);
      if (!(value >= -1 && value < 2e9 && value == std::floor(value)))
      {
        throw pqmesh::InputError("LineIds of point " + std::to_string(v) + " is " +
                                 std::to_string(value) + " (a line index or -1)");
      }
      ids[static_cast<std::size_t>(v)][static_cast<std::size_t>(c)] =
        static_cast<pqmesh::Index>(value);
    }
  }
  return ids;
}

void AddHistory(vtkFieldData* fd, const char* name,
  const std::vector<pqmesh::PlanarizationStep>& history, double pqmesh::PlanarizationStep::*member)
{
  auto array = pqmesh::convert::NewDoubleArray(name, 1, static_cast<vtkIdType>(history.size()));
  for (std::size_t i = 0; i < history.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), history[i].*member);
  }
  fd->AddArray(array);
}

/// The mesh to planarize (input 0: polygons only), with the vertices `fixedName` marks in
/// `fixedMask`; throws InputError naming the defect.
pqmesh::PolygonMesh ToPolygonMesh(
  vtkPolyData* input, const std::string& fixedName, std::vector<char>& fixedMask)
{
  if (input->GetNumberOfStrips() + input->GetNumberOfLines() + input->GetNumberOfVerts() > 0)
  {
    throw pqmesh::InputError("the mesh to planarize (input 0) has vertices, lines or "
                             "triangle strips: polygons only");
  }
  pqmesh::PolygonMesh mesh;
  mesh.Coordinates = pqmesh::convert::ToPoints(input->GetPoints());
  mesh.Polygons = pqmesh::convert::ToRows(input->GetPolys());
  if (vtkDataArray* fixed = input->GetPointData()->GetArray(fixedName.c_str()))
  {
    if (fixed->GetNumberOfTuples() != input->GetNumberOfPoints())
    {
      throw pqmesh::InputError("the point array " + fixedName + " has " +
                               std::to_string(fixed->GetNumberOfTuples()) + " values for " +
                               std::to_string(input->GetNumberOfPoints()) + " points");
    }
    fixedMask.resize(static_cast<std::size_t>(input->GetNumberOfPoints()));
    for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
    {
      fixedMask[static_cast<std::size_t>(v)] = fixed->GetComponent(v, 0) != 0;
    }
  }
  return mesh;
}

/// The PQ mesh: input 0's structure and arrays at the new positions, with the stage's arrays and
/// summary (the quad mesh's no longer apply).
void StorePQMesh(const pqmesh::PlanarizationResult& result, vtkPolyData* input, vtkPolyData* output)
{
  using namespace pqmesh::convert;
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  // The vertices moved: the faces they lay on and the normals there no longer apply.
  output->GetPointData()->RemoveArray(names::FaceId);
  output->GetPointData()->RemoveArray(names::Normals);
  output->GetCellData()->PassData(input->GetCellData());
  output->SetPoints(ToVTKPoints(result.Mesh.Coordinates));
  const vtkIdType nv = result.Mesh.NumPoints();
  auto displacement = NewDoubleArray(names::Displacement, 1, nv);
  auto closeness = NewDoubleArray(names::Closeness, 1, nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    displacement->SetValue(v, result.Displacement[static_cast<std::size_t>(v)]);
    closeness->SetValue(v, result.Closeness[static_cast<std::size_t>(v)]);
  }
  output->GetPointData()->AddArray(displacement);
  output->GetPointData()->AddArray(closeness);
  const pqmesh::PolygonMeshQuality& q = result.Quality;
  AddPolygonQualityArrays(output, q);

  vtkFieldData* fd = output->GetFieldData();
  fd->Initialize();
  AddFieldCount(fd, names::Converged, result.Converged ? 1 : 0);
  AddFieldCount(fd, names::Iterations, result.Iterations);
  AddFieldValue(fd, names::QuadFraction, q.QuadFraction);
  AddFieldValue(fd, names::MaxPlanarity, q.MaxPlanarity);
  AddFieldValue(fd, names::MeanPlanarity, q.MeanPlanarity);
  AddFieldValue(fd, names::MaxAbsAngleDefect, q.MaxAbsAngleDefect);
  AddFabricationFigures(fd, q);
  AddFieldValue(fd, names::MeanCloseness, result.MeanCloseness());
  AddFieldValue(fd, names::MaxCloseness, result.MaxCloseness());
  AddFieldValue(fd, names::ReferenceDiagonal, result.ReferenceDiagonal);
  AddFieldCount(fd, names::NumberOfFixedVertices, result.NumFixed);
  AddFieldCount(fd, names::NumberOfFrozenFaces, result.NumFrozenFaces);
  AddHistory(
    fd, names::HistoryMaxPlanarity, result.History, &pqmesh::PlanarizationStep::MaxPlanarity);
  AddHistory(
    fd, names::HistoryMeanPlanarity, result.History, &pqmesh::PlanarizationStep::MeanPlanarity);
  AddHistory(
    fd, names::HistoryMaxAngleDefect, result.History, &pqmesh::PlanarizationStep::MaxAngleDefect);
  AddHistory(fd, names::HistoryCloseness, result.History, &pqmesh::PlanarizationStep::Closeness);
  AddHistory(fd, names::HistoryFairness, result.History, &pqmesh::PlanarizationStep::Fairness);
}

std::string FrozenFacesWarning(const pqmesh::PlanarizationResult& result)
{
  return std::to_string(result.NumFrozenFaces) + " of " +
         std::to_string(result.Mesh.NumPolygons()) +
         " faces have every corner fixed and are not planar: nothing can change them" +
         (result.NumFixed == result.Mesh.NumPoints() ? " (every vertex is fixed: not converged)"
                                                     : " (Converged speaks of the other faces)");
}

} // namespace

int vtkPQPlanarizer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!reference)
  {
    vtkErrorMacro(<< "no reference surface (input 1): connect the surface the mesh approximates");
    this->SetErrorCode(vtkPQErrorCode::BadInputError);
    return 0;
  }
  // The reference is validated like any surface (and triangulated: a quad mesh may be its
  // own reference).
  unsigned long validation = vtkErrorCode::NoError;
  const vtkSmartPointer<vtkPolyData> surfaceData =
    pqmesh::convert::ValidateSurface(this, reference, validation);
  if (!surfaceData)
  {
    this->SetErrorCode(validation);
    return 0;
  }
  pqmesh::PlanarizationOptions options;
  options.Solver = static_cast<pqmesh::PlanarizationSolver>(this->Solver);
  options.Constraint = static_cast<pqmesh::PlanarityConstraint>(this->Constraint);
  options.CloseWeight = this->CloseWeight;
  options.FairWeight = this->FairWeight;
  options.AnchorWeight = this->AnchorWeight;
  options.ConvexityWeight = this->ConvexityWeight;
  options.MinimumCornerAngle = this->MinimumCornerAngle;
  options.Tolerance = this->Tolerance;
  options.ConstraintTolerance = this->ConstraintTolerance;
  options.MaxIterations = this->MaxIterations;
  options.Fix = static_cast<pqmesh::FixedVertices>(this->FixedVertices);
  options.CornerAngle = this->CornerAngle;
  pqmesh::PlanarizationResult result;
  std::string message;
  if (const unsigned long code = pqmesh::convert::RunCore(
        [&]
        {
          const pqmesh::PolygonMesh mesh =
            ToPolygonMesh(input, this->FixedArrayName, options.FixedMask);
          result = pqmesh::PlanarizeMesh(mesh, *pqmesh::convert::SharedTriangleMesh(surfaceData),
            this->UseLineIds ? ToLineIds(input) : std::vector<std::array<pqmesh::Index, 2>>{},
            options, pqmesh::convert::ToProgressCallback(this));
        },
        message))
  {
    PQMESH_FAIL(code, message);
  }
  StorePQMesh(result, input, output);
  if (result.NumFrozenFaces > 0)
  {
    vtkWarningMacro(<< FrozenFacesWarning(result));
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPQPlanarizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Solver: " << (this->Solver == PENALTY ? "Penalty" : "SQP") << "\n";
  os << indent
     << "Constraint: " << (this->Constraint == ANGLE_SUM ? "AngleSum" : "DiagonalDistance") << "\n";
  os << indent << "CloseWeight: " << this->CloseWeight << "\n";
  os << indent << "FairWeight: " << this->FairWeight << "\n";
  os << indent << "AnchorWeight: " << this->AnchorWeight << "\n";
  os << indent << "ConvexityWeight: " << this->ConvexityWeight << "\n";
  os << indent << "MinimumCornerAngle: " << this->MinimumCornerAngle << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "ConstraintTolerance: " << this->ConstraintTolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "FixedVertices: " << this->FixedVertices << "\n";
  os << indent << "CornerAngle: " << this->CornerAngle << "\n";
  os << indent << "FixedArrayName: " << this->FixedArrayName << "\n";
  os << indent << "UseLineIds: " << (this->UseLineIds ? "On" : "Off") << "\n";
}
