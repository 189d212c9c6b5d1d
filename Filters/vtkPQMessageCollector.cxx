#include "vtkPQMessageCollector.h"

#include <vtkAlgorithm.h>
#include <vtkExecutive.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkPQMessageCollector);

void vtkPQMessageCollector::Watch(vtkObject* object)
{
  if (!object)
  {
    return;
  }
  auto observe = [this](vtkObject* watched)
  {
    for (unsigned long event : { vtkCommand::ErrorEvent, vtkCommand::WarningEvent })
    {
      if (!watched->HasObserver(event, this)) // watching twice would collect twice
      {
        watched->AddObserver(event, this);
      }
    }
  };
  observe(object);
  if (auto* algorithm = vtkAlgorithm::SafeDownCast(object))
  {
    observe(algorithm->GetExecutive());
  }
}

std::string vtkPQMessageCollector::StripDecoration(const char* text)
{
  std::string message = text ? text : "";
  // "ERROR: In /path/file.cxx, line 42\n" (and the warning forms) before the message proper.
  for (const char* lead : { "ERROR: In ", "Warning: In ", "Generic Warning: In " })
  {
    if (message.compare(0, std::char_traits<char>::length(lead), lead) == 0)
    {
      const std::size_t newline = message.find('\n');
      message = newline == std::string::npos ? "" : message.substr(newline + 1);
      break;
    }
  }
  // "vtkClassName (0x...): "
  const std::size_t prefix = message.find("): ");
  if (prefix != std::string::npos && prefix < 80 && message.compare(0, 3, "vtk") == 0)
  {
    message.erase(0, prefix + 3);
  }
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
  {
    message.pop_back();
  }
  return message;
}

void vtkPQMessageCollector::Execute(vtkObject*, unsigned long eventId, void* callData)
{
  const std::string text = StripDecoration(static_cast<const char*>(callData));
  // The executive's "Algorithm vtkX(0x...) returned failure for request: ..." repeats an error
  // the algorithm reported already, followed by a dump of the request.
  if (text.compare(0, 10, "Algorithm ") == 0 &&
      text.find("returned failure for request") != std::string::npos)
  {
    return;
  }
  (eventId == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
}

std::string vtkPQMessageCollector::GetError(int i) const
{
  return i >= 0 && i < this->GetNumberOfErrors() ? this->Errors[i] : "";
}

std::string vtkPQMessageCollector::GetWarning(int i) const
{
  return i >= 0 && i < this->GetNumberOfWarnings() ? this->Warnings[i] : "";
}

std::string vtkPQMessageCollector::GetErrorText() const
{
  std::string text;
  for (const std::string& error : this->Errors)
  {
    text += (text.empty() ? "" : "; ") + error;
  }
  return text;
}

void vtkPQMessageCollector::Clear()
{
  this->Errors.clear();
  this->Warnings.clear();
}
