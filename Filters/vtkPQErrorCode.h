/**
 * @class   vtkPQErrorCode
 * @brief   error codes pqmesh's filters set on failure, next to vtkErrorCode's
 *
 * A filter that fails sets its error code (vtkAlgorithm::GetErrorCode()) to one of these or to
 * one of vtkErrorCode's (a reader that cannot find its file: vtkErrorCode::FileNotFoundError).
 * The `pqmesh` program maps them to its exit codes: bad input 3, numerical failure 4.
 */
#ifndef vtkPQErrorCode_h
#define vtkPQErrorCode_h

#include "PQMeshFiltersModule.h" // For export macro
#include "vtkErrorCode.h"

class PQMESHFILTERS_EXPORT vtkPQErrorCode
{
public:
  enum ErrorIds
  {
    /// The input mesh has a defect pqmesh cannot work with (see vtkPQMeshValidator).
    BadInputError = vtkErrorCode::UserError + 1,
    /// A computation failed numerically (e.g. a relative sphere that is not strictly convex).
    NumericalError = vtkErrorCode::UserError + 2,
    /// The filter was aborted (SetAbortExecute) before it finished.
    CancelledError = vtkErrorCode::UserError + 3,
  };

  /// A name for vtkErrorCode's codes and ours.
  static const char* GetStringFromErrorCode(unsigned long code);
  /// Whether the code means the input cannot be used: not for success, numerical failure,
  /// cancellation, or failures of the machine (vtkErrorCode::UnknownError, OutOfDiskSpaceError).
  static bool IsBadInput(unsigned long code);
};

#endif
