#include "vtkPQErrorCode.h"

const char* vtkPQErrorCode::GetStringFromErrorCode(unsigned long code)
{
  switch (code)
  {
    case BadInputError:
      return "BadInputError";
    case NumericalError:
      return "NumericalError";
    case CancelledError:
      return "CancelledError";
    default:
      return vtkErrorCode::GetStringFromErrorCode(code);
  }
}

bool vtkPQErrorCode::IsBadInput(unsigned long code)
{
  return code != vtkErrorCode::NoError && code != NumericalError && code != CancelledError;
}
