/**
 * @class   vtkPQMessageCollector
 * @brief   collects the errors and warnings of VTK objects instead of printing them
 *
 * Attach it to a filter (and, through Watch(), to the filter's executive, which reports
 * pipeline failures) to read the messages back as text: for programs that report errors their
 * own way, and for tests that expect an error (VTK's test drivers fail any test that prints
 * "ERROR:"). Messages are stored without VTK's "vtkClassName (0x...): " prefix.
 *
 * @code
 * vtkNew<vtkPQMessageCollector> messages;
 * messages->Watch(validator);
 * validator->Update();
 * if (messages->GetNumberOfErrors() > 0) { std::cerr << messages->GetErrorText() << "\n"; }
 * @endcode
 */
#ifndef vtkPQMessageCollector_h
#define vtkPQMessageCollector_h

#include "PQMeshFiltersModule.h" // For export macro
#include "vtkCommand.h"

#include <string> // For the message accessors
#include <vector> // For the message lists

class vtkObject;

class PQMESHFILTERS_EXPORT vtkPQMessageCollector : public vtkCommand
{
public:
  static vtkPQMessageCollector* New();
  vtkTypeMacro(vtkPQMessageCollector, vtkCommand);

  /// Observes the errors and warnings of `object` and, for an algorithm, of its executive.
  /// Watching an object again changes nothing.
  void Watch(vtkObject* object);

  int GetNumberOfErrors() const { return static_cast<int>(this->Errors.size()); }
  std::string GetError(int i) const;
  int GetNumberOfWarnings() const { return static_cast<int>(this->Warnings.size()); }
  std::string GetWarning(int i) const;
  /// The errors joined by "; ", or "".
  std::string GetErrorText() const;
  /// A VTK message without its decoration: the "ERROR: In file, line N" line and the
  /// "vtkClassName (0x...): " prefix.
  static std::string StripDecoration(const char* text);

  /// Forgets the messages collected so far.
  void Clear();

  void Execute(vtkObject* caller, unsigned long eventId, void* callData) override;

protected:
  vtkPQMessageCollector() = default;
  ~vtkPQMessageCollector() override = default;

private:
  vtkPQMessageCollector(const vtkPQMessageCollector&) = delete;
  void operator=(const vtkPQMessageCollector&) = delete;

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

#endif
