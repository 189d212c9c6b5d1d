// What the vtkPQ* filters share besides the conversions (vtkPQConversion.h): running a Core
// computation with the filter's progress and error codes, the validation a stage runs on its
// input, the defaults of the tensor arrays a stage reads. Private to Filters.
#ifndef vtkPQFilterSupport_h
#define vtkPQFilterSupport_h

#include "vtkPQConversion.h"
#include "vtkPQErrorCode.h"

#include "Support/Error.h"
#include "Support/Progress.h"

#include <string>

class vtkAlgorithm;

namespace pqmesh
{
namespace convert
{

/// Selects the DESIGN names as `filter`'s input arrays 0 .. `count` - 1 (point data of port 0).
void SetFieldArrayDefaults(vtkAlgorithm* filter, int count = kNumberOfFieldArrays);

/// Makes `mesh` the one SharedTriangleMesh gives for `surface`'s points and polygons (the
/// validator's, built with its own options, for its output).
void ShareTriangleMesh(vtkPolyData* surface, std::shared_ptr<const TriangleMesh> mesh);

/// The core's progress callback for `filter`: reports offset + scale × fraction through
/// UpdateProgress, from the calling thread only (the core calls it from its workers, VTK
/// observers expect the thread that runs the filter), and stops the core when the filter's
/// AbortExecute is set.
ProgressCallback ToProgressCallback(vtkAlgorithm* filter, double offset = 0, double scale = 1);

/// `input` checked and triangulated by a vtkPQMeshValidator, whose warnings become `filter`'s
/// warnings. Null when it fails: its errors are then reported as `filter`'s and `errorCode`
/// says why (for the filter to set).
vtkSmartPointer<vtkPolyData> ValidateSurface(
  vtkAlgorithm* filter, vtkPolyData* input, unsigned long& errorCode);

/// Runs a stage's core computation `work` and maps the core's typed errors to the filter's
/// error code: 0 when it succeeds, vtkPQErrorCode::CancelledError when the progress callback
/// stopped it, vtkPQErrorCode::BadInputError with `message` set for an InputError,
/// vtkPQErrorCode::NumericalError with `message` set for a NumericalError. Other exceptions
/// propagate.
template<class Work>
unsigned long RunCore(Work&& work, std::string& message)
{
  try
  {
    work();
    return 0;
  }
  catch (const CancelledError&)
  {
    return vtkPQErrorCode::CancelledError;
  }
  catch (const InputError& error)
  {
    message = error.what();
    return vtkPQErrorCode::BadInputError;
  }
  catch (const NumericalError& error)
  {
    message = error.what();
    return vtkPQErrorCode::NumericalError;
  }
}

/// The arrays 0 .. `count` - 1 a filter's `fetch(k)` gives: its GetInputArrayToProcess(k,
/// inputVector), which is protected, so the filter passes a lambda.
template<class Fetch>
FieldArrays FetchFieldArrays(Fetch&& fetch, int count = kNumberOfFieldArrays)
{
  FieldArrays arrays{};
  for (int k = 0; k < count && k < kNumberOfFieldArrays; ++k)
  {
    arrays[static_cast<std::size_t>(k)] = fetch(k);
  }
  return arrays;
}

} // namespace convert
} // namespace pqmesh

/// In a filter's RequestData: reports a failure, `message` (if not empty) as its error and `code`
/// as its error code, and returns 0.
#define PQMESH_FAIL(code, message)                                                                 \
  do                                                                                               \
  {                                                                                                \
    const std::string pqmeshFailure_(message);                                                     \
    if (!pqmeshFailure_.empty())                                                                   \
    {                                                                                              \
      vtkErrorMacro(<< pqmeshFailure_);                                                            \
    }                                                                                              \
    this->SetErrorCode(code);                                                                      \
    return 0;                                                                                      \
  } while (false)

#endif
