// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDOwnedFilterMessages
 * @brief   Errors and warnings of the filters a filter runs internally (private helper).
 *
 * vtkFFDFreeFormDeformation runs its own vtkFFDControlSurface, vtkFFDBind and vtkFFDDeform. Their
 * messages must reach the user once, from the filter the user made, saying which of its inputs
 * they concern. Watch() observes an owned filter and its executive: the filter's errors and
 * warnings are kept, text only (VTK's "ERROR: In file, line" header and the object description
 * removed), under the name of the input they concern; the executive's own "returned failure"
 * errors repeat them and are dropped. Nothing reaches VTK's output window. Clear() before each
 * run; FirstError() and Warnings() after.
 */

#ifndef vtkFFDOwnedFilterMessages_h
#define vtkFFDOwnedFilterMessages_h

#include "vtkCommand.h"

#include <map>
#include <string>
#include <vector>

class vtkAlgorithm;

class vtkFFDOwnedFilterMessages : public vtkCommand
{
public:
  static vtkFFDOwnedFilterMessages* New();
  vtkBaseTypeMacro(vtkFFDOwnedFilterMessages, vtkCommand);

  /** Collect the messages of `filter`, each prefixed by `subject` (e.g. "the Control Mesh"). */
  void Watch(vtkAlgorithm* filter, const std::string& subject);

  void Clear();
  /** "subject: text" of the first error since Clear(), or "" when there was none. */
  const std::string& FirstError() const { return this->Error; }
  /** "subject: text" of every warning since Clear(). */
  const std::vector<std::string>& Warnings() const { return this->WarningTexts; }

  void Execute(vtkObject* caller, unsigned long event, void* callData) override;

  /** The text of a message VTK's vtkErrorMacro or vtkWarningMacro formatted. */
  static std::string MessageText(const char* message);

protected:
  vtkFFDOwnedFilterMessages() = default;
  ~vtkFFDOwnedFilterMessages() override = default;

private:
  vtkFFDOwnedFilterMessages(const vtkFFDOwnedFilterMessages&) = delete;
  void operator=(const vtkFFDOwnedFilterMessages&) = delete;

  std::map<vtkObject*, std::string> Subjects;
  std::string Error;
  std::vector<std::string> WarningTexts;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDOwnedFilterMessages.h
