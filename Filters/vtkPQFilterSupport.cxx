#include "vtkPQFilterSupport.h"

#include "vtkPQMeshValidator.h"
#include "vtkPQMessageCollector.h"

#include <vtkAlgorithm.h>
#include <vtkDataObject.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <thread>

namespace pqmesh
{
namespace convert
{

void SetFieldArrayDefaults(vtkAlgorithm* filter, int count)
{
  for (int k = 0; k < count && k < kNumberOfFieldArrays; ++k)
  {
    filter->SetInputArrayToProcess(
      k, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, FieldArrayName(static_cast<FieldArray>(k)));
  }
}

ProgressCallback ToProgressCallback(vtkAlgorithm* filter, double offset, double scale)
{
  const std::thread::id caller = std::this_thread::get_id();
  return [filter, caller, offset, scale](double fraction)
  {
    if (std::this_thread::get_id() == caller)
    {
      filter->UpdateProgress(offset + scale * fraction);
    }
    return !filter->GetAbortExecute();
  };
}

vtkSmartPointer<vtkPolyData> ValidateSurface(
  vtkAlgorithm* filter, vtkPolyData* input, unsigned long& errorCode)
{
  errorCode = vtkErrorCode::NoError;
  // The same checks as vtkPQMeshValidator, by running one: its errors become the filter's.
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(input);
  auto validator = vtkSmartPointer<vtkPQMeshValidator>::New();
  auto messages = vtkSmartPointer<vtkPQMessageCollector>::New();
  messages->Watch(validator);
  validator->SetInputData(copy);
  validator->Update();
  for (int i = 0; i < messages->GetNumberOfWarnings(); ++i)
  {
    vtkWarningWithObjectMacro(filter, << messages->GetWarning(i));
  }
  if (validator->GetErrorCode() != vtkErrorCode::NoError || messages->GetNumberOfErrors() > 0)
  {
    vtkErrorWithObjectMacro(filter, << messages->GetErrorText());
    errorCode = validator->GetErrorCode() != vtkErrorCode::NoError
                  ? validator->GetErrorCode()
                  : static_cast<unsigned long>(vtkPQErrorCode::BadInputError);
    return nullptr;
  }
  return validator->GetOutput();
}

} // namespace convert
} // namespace pqmesh
