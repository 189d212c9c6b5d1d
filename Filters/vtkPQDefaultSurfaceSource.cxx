#include "vtkPQDefaultSurfaceSource.h"

#include "vtkPQFilterSupport.h"

#include "DefaultSurface.h"

#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPQDefaultSurfaceSource);

vtkPQDefaultSurfaceSource::vtkPQDefaultSurfaceSource()
{
  this->SetNumberOfInputPorts(0);
}

int vtkPQDefaultSurfaceSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  pqmesh::DefaultSurfaceOptions options;
  options.EdgeLength = this->EdgeLength;
  options.Seed = this->Seed;
  const pqmesh::GeneratedMesh mesh = pqmesh::MakeDefaultSurface(options);
  output->SetPoints(pqmesh::convert::ToVTKPoints(mesh.Coordinates));
  output->SetPolys(pqmesh::convert::ToVTKCells(mesh.Faces));
  return 1;
}

void vtkPQDefaultSurfaceSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EdgeLength: " << this->EdgeLength << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
