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
 *
 * A local update (vtkFFDLocalSurfaceUpdate, vtkFFDLocalPlacement) rewrites only some values and
 * needs the others as they were handed out: GetWithLastValues() gives the same array when no
 * one else holds it, else a copy of it, and nothing when someone changed it after the filter
 * sealed it (Seal(), once its output holds it: its modification time moved on since), when it
 * was not sealed (the update failed) or when it has another shape.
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
    return this->HandOut();
  }

  /** The output holds the array now, filled: from here on a change of it is someone else's. */
  void Seal() { this->SealedTime = this->Array ? this->Array->GetMTime() : 0; }

  /**
   * The array last handed out, with its values, for an update that rewrites some of them: itself
   * when nothing else holds it, else a copy; null when there is none of `tuples` x `components`,
   * or it was not sealed, or it was modified since.
   */
  vtkDoubleArray* GetWithLastValues(vtkIdType tuples, int components, const char* name = nullptr)
  {
    if (!this->Array || this->Array->GetMTime() != this->SealedTime ||
      this->Array->GetNumberOfTuples() != tuples ||
      this->Array->GetNumberOfComponents() != components)
    {
      return nullptr;
    }
    if (this->Array->GetReferenceCount() > 1)
    {
      auto copy = vtkSmartPointer<vtkDoubleArray>::New();
      copy->DeepCopy(this->Array);
      this->Array = copy;
    }
    this->Array->SetName(name);
    return this->HandOut();
  }

private:
  vtkDoubleArray* HandOut()
  {
    this->Array->Modified();
    this->SealedTime = 0;
    return this->Array;
  }

  vtkSmartPointer<vtkDoubleArray> Array;
  vtkMTimeType SealedTime = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDRecycledArray.h
