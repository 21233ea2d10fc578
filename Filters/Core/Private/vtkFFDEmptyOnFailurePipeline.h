// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDEmptyOnFailurePipeline
 * @brief   The executive of the three filters: a failed update empties their outputs (private).
 *
 * When a filter upstream fails, VTK's executive returns the failure without running the
 * filters below it, so their outputs keep the result of the last good update: after an error a
 * downstream vtkFFDDeform would still show the object deformed by the previous control mesh.
 * This executive (a vtkCompositeDataPipeline) empties the outputs of its algorithm whenever a
 * data request fails, its own or one upstream, so stale results never travel on. ParaView
 * gives its proxies its own executive, where the outputs of the filter that failed are empty
 * but those below it are not emptied.
 */

#ifndef vtkFFDEmptyOnFailurePipeline_h
#define vtkFFDEmptyOnFailurePipeline_h

#include "vtkCompositeDataPipeline.h"

class vtkFFDEmptyOnFailurePipeline : public vtkCompositeDataPipeline
{
public:
  static vtkFFDEmptyOnFailurePipeline* New();
  vtkTypeMacro(vtkFFDEmptyOnFailurePipeline, vtkCompositeDataPipeline);

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo) override;

protected:
  vtkFFDEmptyOnFailurePipeline() = default;
  ~vtkFFDEmptyOnFailurePipeline() override = default;

private:
  vtkFFDEmptyOnFailurePipeline(const vtkFFDEmptyOnFailurePipeline&) = delete;
  void operator=(const vtkFFDEmptyOnFailurePipeline&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDEmptyOnFailurePipeline.h
