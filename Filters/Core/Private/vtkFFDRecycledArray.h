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
 * ParaView representation, a Python variable) keeps the old values, and the filter fills another
 * array instead.
 *
 * A local update (vtkFFDLocalSurfaceUpdate, vtkFFDLocalPlacement) rewrites only some values and
 * needs the others as they were handed out: GetWithLastValues() gives the same array when no
 * one else holds it, and nothing when someone changed it after the filter sealed it (Seal(),
 * once its output holds it: its modification time moved on since), when it was not sealed (the
 * update failed) or when it has another shape.
 *
 * When someone holds the last array, it is double-buffered: the array handed out before it (the
 * spare) is reused once its holder has let go of it, brought up to date by copying only the
 * values that changed since it was handed out, which the local updates name (the `rewritten`
 * sets); a spare whose changes are not known, or that someone modified, is copied whole. So a
 * drag in ParaView, whose representation keeps the last output until the next one replaces it,
 * copies the points the last two drag events moved rather than every point. Only when the spare
 * is held too does the update copy the whole array into a new one. The cost is memory: once a
 * holder has let go of the last but one array, the filter keeps it, so a held output costs two
 * arrays instead of one.
 */

#ifndef vtkFFDRecycledArray_h
#define vtkFFDRecycledArray_h

#include "vtkFFDChangedIds.h"

#include "vtkDoubleArray.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cstring>
#include <utility>

class vtkFFDRecycledArray
{
public:
  /** An array of `tuples` x `components` doubles (contents undefined), named `name` if given. */
  vtkDoubleArray* Get(vtkIdType tuples, int components, const char* name = nullptr)
  {
    if (!this->Array || IsHeld(this->Array))
    {
      this->UseSpareOrNew(tuples, components);
    }
    this->Array->SetNumberOfComponents(components);
    this->Array->SetNumberOfTuples(tuples);
    this->SpareIsStale = true;
    return this->HandOut(name);
  }

  /** The output holds the array now, filled: from here on a change of it is someone else's. */
  void Seal() { this->SealedTime = this->Array ? this->Array->GetMTime() : 0; }

  /**
   * The array last handed out, with its values, for an update that rewrites the tuples of
   * `rewritten` (all of them: unknown, null): itself when nothing else holds it, else the spare
   * brought up to date, else a copy; null when there is none of `tuples` x `components`, or it
   * was not sealed, or it was modified since.
   */
  vtkDoubleArray* GetWithLastValues(vtkIdType tuples, int components,
    const vtkFFDChangedIds* rewritten = nullptr, const char* name = nullptr)
  {
    if (!this->Array || this->Array->GetMTime() != this->SealedTime ||
      this->Array->GetNumberOfTuples() != tuples ||
      this->Array->GetNumberOfComponents() != components)
    {
      return nullptr;
    }
    if (IsHeld(this->Array))
    {
      this->SwapInUpToDateSpare();
    }
    // The spare (if any) now differs from the array in its stale tuples and in those rewritten.
    if (!rewritten || rewritten->GetSize() != tuples)
    {
      this->SpareIsStale = true;
    }
    else if (!this->SpareIsStale)
    {
      this->SpareStale.Merge(*rewritten);
    }
    return this->HandOut(name);
  }

private:
  static bool IsHeld(vtkDoubleArray* array) { return array->GetReferenceCount() > 1; }

  /** The spare when no one holds it (its values undefined), else a new array; the array handed
   * out last becomes the spare. */
  void UseSpareOrNew(vtkIdType tuples, int components)
  {
    if (!this->Spare || IsHeld(this->Spare))
    {
      this->Spare = vtkSmartPointer<vtkDoubleArray>::New();
    }
    this->SwapWithSpare(tuples, components);
  }

  /** The held array gives way to the spare, made equal to it, or to a new copy of it. */
  void SwapInUpToDateSpare()
  {
    const vtkIdType tuples = this->Array->GetNumberOfTuples();
    const int components = this->Array->GetNumberOfComponents();
    const bool spareKnown = this->Spare && !IsHeld(this->Spare) && !this->SpareIsStale &&
      this->Spare->GetMTime() == this->SpareSealedTime &&
      this->Spare->GetNumberOfTuples() == tuples &&
      this->Spare->GetNumberOfComponents() == components;
    if (spareKnown)
    {
      this->CopyStaleTuples(components);
    }
    else
    {
      if (!this->Spare || IsHeld(this->Spare))
      {
        this->Spare = vtkSmartPointer<vtkDoubleArray>::New();
      }
      this->Spare->DeepCopy(this->Array);
    }
    this->SwapWithSpare(tuples, components);
  }

  /** Copies the array's values of the spare's stale tuples into the spare. */
  void CopyStaleTuples(int components)
  {
    const double* from = this->Array->GetPointer(0);
    double* to = this->Spare->GetPointer(0);
    this->SpareStale.ForEachRun(
      [&](vtkIdType first, vtkIdType last)
      {
        const std::size_t at = static_cast<std::size_t>(components) * first;
        const std::size_t count = static_cast<std::size_t>(components) * (last - first);
        std::memcpy(to + at, from + at, count * sizeof(double));
      });
  }

  /** The spare becomes the array; the array, equal to it so far, becomes the spare. */
  void SwapWithSpare(vtkIdType tuples, int components)
  {
    std::swap(this->Array, this->Spare);
    this->SpareSealedTime = this->SealedTime;
    this->SpareIsStale = !this->Spare || this->Spare->GetNumberOfTuples() != tuples ||
      this->Spare->GetNumberOfComponents() != components;
    this->SpareStale.Reset(this->SpareIsStale ? 0 : tuples);
  }

  vtkDoubleArray* HandOut(const char* name)
  {
    this->Array->SetName(name);
    this->Array->Modified();
    this->SealedTime = 0;
    return this->Array;
  }

  vtkSmartPointer<vtkDoubleArray> Array;
  vtkMTimeType SealedTime = 0;
  // The array handed out before: where its values differ from Array's (all: SpareIsStale).
  vtkSmartPointer<vtkDoubleArray> Spare;
  vtkMTimeType SpareSealedTime = 0;
  vtkFFDChangedIds SpareStale;
  bool SpareIsStale = true;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDRecycledArray.h
