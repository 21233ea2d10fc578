// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDSparseRows
 * @brief   Rows of weights over source points: a sparse matrix in compressed rows (private).
 *
 * Subdivision is linear: every refined point is a weighted sum of coarser points. A refinement
 * step is a vtkFFDSparseRows over the parent level's points, and a positions-only edit applies
 * the steps one after the other (Apply, threaded by vtkFFDThreading). Compose() chains steps into
 * one table over the control points: the stencil table a surface carries for the influence of a
 * control point.
 */

#ifndef vtkFFDSparseRows_h
#define vtkFFDSparseRows_h

#include "vtkType.h"

#include <vector>

class vtkFFDSparseRows
{
public:
  vtkFFDSparseRows() { this->Clear(); }

  void Clear();
  /** Start a new row; AddWeight() then adds entries to it. */
  void BeginRow() { this->Offsets.push_back(this->Offsets.back()); }
  void AddWeight(vtkIdType source, double weight);
  /** A whole row of one entry: the point itself. */
  void AddIdentityRow(vtkIdType source);

  vtkIdType GetNumberOfRows() const { return static_cast<vtkIdType>(this->Offsets.size()) - 1; }
  vtkIdType GetRowBegin(vtkIdType row) const { return this->Offsets[row]; }
  vtkIdType GetRowEnd(vtkIdType row) const { return this->Offsets[row + 1]; }
  vtkIdType GetIndex(vtkIdType entry) const { return this->Indices[entry]; }
  double GetWeight(vtkIdType entry) const { return this->Weights[entry]; }
  vtkIdType GetNumberOfEntries() const { return static_cast<vtkIdType>(this->Indices.size()); }
  /** Row r's entries are GetOffsets()[r] .. GetOffsets()[r + 1] - 1 of GetIndices(). */
  const vtkIdType* GetOffsets() const { return this->Offsets.data(); }
  const vtkIdType* GetIndices() const { return this->Indices.data(); }

  /**
   * this = step x coarse: rows of `step` are over the rows of `coarse`; the result's rows are
   * over `coarse`'s sources. Entries of one row that name the same source are merged, in
   * ascending source order, so the result does not depend on how the step listed them.
   */
  void Compose(const vtkFFDSparseRows& step, const vtkFFDSparseRows& coarse);

  /** out[3 * row + c] = sum of weight * in[3 * source + c], for 3-component points. */
  void Apply(const double* in, double* out) const;
  /** The same for rows first .. last - 1 only, in the calling thread (a local update). */
  void ApplyRange(const double* in, double* out, vtkIdType first, vtkIdType last) const;

private:
  std::vector<vtkIdType> Offsets;
  std::vector<vtkIdType> Indices;
  std::vector<double> Weights;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDSparseRows.h
