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
  switch (code)
  {
    case vtkErrorCode::NoError:
    case vtkErrorCode::UnknownError:        // out of memory, for one
    case vtkErrorCode::OutOfDiskSpaceError: // the machine, not the input
    case NumericalError:
    case CancelledError:
      return false;
    default:
      return true;
  }
}
