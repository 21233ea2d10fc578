// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDOwnedFilterMessages.h"

#include "vtkAlgorithm.h"
#include "vtkExecutive.h"

vtkFFDOwnedFilterMessages* vtkFFDOwnedFilterMessages::New()
{
  return new vtkFFDOwnedFilterMessages;
}

void vtkFFDOwnedFilterMessages::Watch(vtkAlgorithm* filter, const std::string& subject)
{
  this->Subjects[filter] = subject;
  filter->AddObserver(vtkCommand::ErrorEvent, this);
  filter->AddObserver(vtkCommand::WarningEvent, this);
  // The executive says again that the filter failed: observed so that it stays silent.
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
  filter->GetExecutive()->AddObserver(vtkCommand::WarningEvent, this);
}

void vtkFFDOwnedFilterMessages::Clear()
{
  this->Error.clear();
  this->WarningTexts.clear();
}

void vtkFFDOwnedFilterMessages::Execute(vtkObject* caller, unsigned long event, void* callData)
{
  const auto subject = this->Subjects.find(caller);
  if (subject == this->Subjects.end())
  {
    return; // an executive's repetition
  }
  const std::string text = subject->second + ": " + MessageText(static_cast<const char*>(callData));
  if (event == vtkCommand::ErrorEvent)
  {
    if (this->Error.empty())
    {
      this->Error = text;
    }
  }
  else
  {
    this->WarningTexts.push_back(text);
  }
}

std::string vtkFFDOwnedFilterMessages::MessageText(const char* message)
{
  std::string text = message ? message : "";
  // "ERROR: In <file>, line <n>\n<class> (<address>): <text>\n\n", "Warning: In ..." alike.
  const std::size_t header = text.find('\n');
  const bool located = text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0;
  if (located && header != std::string::npos)
  {
    text.erase(0, header + 1);
    const std::size_t description = text.find("): ");
    if (description != std::string::npos)
    {
      text.erase(0, description + 3);
    }
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text;
}
