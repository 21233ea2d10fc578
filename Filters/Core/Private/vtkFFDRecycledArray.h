// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDRecycledArray
 * @brief   An output array a filter fills anew on every update, reused when no one else holds it.
 *
 * An interactive edit re-executes the surface and the deformation for every mouse move, and a
 * fresh array of a few hundred kilobytes per output costs its pages: the kernel zeroes each one
 * on first touch, which was a tenth of a level-4 update. The filter keeps the array it last
 * handed out; once its output has let go of it (after `Initialize()`), a reference count of one
 * means nothing downstream can see it change, so it is filled in place. Anyone who kept it (a
 * ParaView representation, a Python variable) keeps the old values, and the filter starts a new
 * array instead.
 */

#ifndef vtkFFDRecycledArray_h
#define vtkFFDRecycledArray_h

#include "vtkDoubleArray.h"
#include "vtkSmartPointer.h"

class vtkFFDRecycledArray
{
public:
  /** An array of `tuples` x `components` doubles (contents undefined), named `name` if given. */
  vtkDoubleArray* Get(vtkIdType tuples, int components, const char* name = nullptr)
  {
    if (!this->Array || this->Array->GetReferenceCount() > 1)
    {
      this->Array = vtkSmartPointer<vtkDoubleArray>::New();
    }
    this->Array->SetName(name);
    this->Array->SetNumberOfComponents(components);
    this->Array->SetNumberOfTuples(tuples);
    this->Array->Modified();
    return this->Array;
  }

private:
  vtkSmartPointer<vtkDoubleArray> Array;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDRecycledArray.h
