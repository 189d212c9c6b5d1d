// Small helpers shared by the VTK-layer tests.
#pragma once

#include "vtkPQMeshReader.h"
#include "vtkPQMeshValidator.h"
#include "vtkPQMessageCollector.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace pqmesh
{
namespace testing
{

/// The first value of the field-data array `name`, or -1 when there is none.
inline double FieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetComponent(0, 0) : -1;
}

/// What happened when a file went through vtkPQMeshReader and vtkPQMeshValidator.
struct Outcome
{
  bool Read = false;                    ///< the reader succeeded
  bool Valid = false;                   ///< the validator succeeded
  unsigned long Code = 0;               ///< the failing filter's error code
  std::string Error;                    ///< the failing filter's error text
  vtkSmartPointer<vtkPolyData> Mesh;    ///< the read mesh (when Read)
  vtkSmartPointer<vtkPolyData> Surface; ///< the validated surface (when Valid)
  std::string FirstIssue;               ///< the validator's first issue name
};

inline Outcome ReadAndValidate(const std::string& path)
{
  Outcome outcome;
  vtkNew<vtkPQMeshReader> reader;
  vtkNew<vtkPQMessageCollector> readerMessages;
  readerMessages->Watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0 || readerMessages->GetNumberOfErrors() > 0)
  {
    outcome.Code = reader->GetErrorCode();
    outcome.Error = readerMessages->GetErrorText();
    return outcome;
  }
  outcome.Read = true;
  outcome.Mesh = reader->GetOutput();
  vtkNew<vtkPQMeshValidator> validator;
  vtkNew<vtkPQMessageCollector> validatorMessages;
  validatorMessages->Watch(validator);
  validator->SetInputData(outcome.Mesh);
  validator->Update();
  if (validator->GetNumberOfIssues() > 0)
  {
    outcome.FirstIssue = validator->GetIssueName(0);
  }
  if (validator->GetErrorCode() != 0 || validatorMessages->GetNumberOfErrors() > 0)
  {
    outcome.Code = validator->GetErrorCode();
    outcome.Error = validatorMessages->GetErrorText();
    return outcome;
  }
  outcome.Valid = true;
  outcome.Surface = validator->GetOutput();
  return outcome;
}

} // namespace testing
} // namespace pqmesh
