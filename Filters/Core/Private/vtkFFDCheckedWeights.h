// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDCheckedWeights
 * @brief   Remembers the weights of a blended binding that passed their check.
 *
 * A blended binding's weights must be finite and non-negative and sum to 1 at every point
 * (vtkFFDBindingArrays::GetKindArrays), a check that reads all of them: on a million points
 * several milliseconds, far more than a one-vertex drag places. A drag changes the control
 * points, not the binding, so vtkFFDDeform keeps which anchor and weight arrays (with their
 * modification times) it checked last and checks them again only when one of them changed.
 */

#ifndef vtkFFDCheckedWeights_h
#define vtkFFDCheckedWeights_h

#include "vtkDataArray.h"
#include "vtkWeakPointer.h"

class vtkFFDCheckedWeights
{
public:
  /** Whether `anchors` and `weights` are the arrays last remembered, unmodified. */
  bool Holds(vtkDataArray* anchors, vtkDataArray* weights) const
  {
    return anchors && weights && this->Anchors == anchors && this->Weights == weights &&
      anchors->GetMTime() == this->AnchorsTime && weights->GetMTime() == this->WeightsTime;
  }

  /** `anchors` and `weights` passed the check. */
  void Remember(vtkDataArray* anchors, vtkDataArray* weights)
  {
    this->Anchors = anchors;
    this->Weights = weights;
    this->AnchorsTime = anchors->GetMTime();
    this->WeightsTime = weights->GetMTime();
  }

private:
  vtkWeakPointer<vtkDataArray> Anchors;
  vtkWeakPointer<vtkDataArray> Weights;
  vtkMTimeType AnchorsTime = 0;
  vtkMTimeType WeightsTime = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDCheckedWeights.h
