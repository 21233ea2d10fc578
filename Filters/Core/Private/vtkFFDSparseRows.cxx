// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDSparseRows.h"

#include "vtkFFDThreading.h"

#include <algorithm>
#include <utility>

void vtkFFDSparseRows::Clear()
{
  this->Offsets.assign(1, 0);
  this->Indices.clear();
  this->Weights.clear();
}

void vtkFFDSparseRows::AddWeight(vtkIdType source, double weight)
{
  this->Indices.push_back(source);
  this->Weights.push_back(weight);
  ++this->Offsets.back();
}

void vtkFFDSparseRows::AddIdentityRow(vtkIdType source)
{
  this->BeginRow();
  this->AddWeight(source, 1.0);
}

void vtkFFDSparseRows::Compose(const vtkFFDSparseRows& step, const vtkFFDSparseRows& coarse)
{
  this->Clear();
  std::vector<std::pair<vtkIdType, double>> row;
  for (vtkIdType r = 0; r < step.GetNumberOfRows(); ++r)
  {
    row.clear();
    for (vtkIdType e = step.GetRowBegin(r); e < step.GetRowEnd(r); ++e)
    {
      const vtkIdType parent = step.GetIndex(e);
      const double w = step.GetWeight(e);
      for (vtkIdType k = coarse.GetRowBegin(parent); k < coarse.GetRowEnd(parent); ++k)
      {
        row.emplace_back(coarse.GetIndex(k), w * coarse.GetWeight(k));
      }
    }
    std::stable_sort(row.begin(), row.end(),
      [](const std::pair<vtkIdType, double>& a, const std::pair<vtkIdType, double>& b)
      { return a.first < b.first; });
    this->BeginRow();
    for (std::size_t i = 0; i < row.size();)
    {
      double sum = 0.0;
      std::size_t j = i;
      for (; j < row.size() && row[j].first == row[i].first; ++j)
      {
        sum += row[j].second;
      }
      if (sum != 0.0)
      {
        this->AddWeight(row[i].first, sum);
      }
      i = j;
    }
  }
}

namespace
{
/// Rows first .. last - 1 of the product (vtkFFDSparseRows::Apply).
FFD_HEAVY_LOOP void ApplyRows(const vtkIdType* offsets, const vtkIdType* indices,
  const double* weights, const double* in, double* out, vtkIdType first, vtkIdType last)
{
  for (vtkIdType r = first; r < last; ++r)
  {
    double sum[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType e = offsets[r]; e < offsets[r + 1]; ++e)
    {
      const double w = weights[e];
      const double* p = in + 3 * indices[e];
      sum[0] += w * p[0];
      sum[1] += w * p[1];
      sum[2] += w * p[2];
    }
    out[3 * r] = sum[0];
    out[3 * r + 1] = sum[1];
    out[3 * r + 2] = sum[2];
  }
}
}

void vtkFFDSparseRows::Apply(const double* in, double* out) const
{
  vtkFFDThreading::For(0, this->GetNumberOfRows(),
    [&](vtkIdType first, vtkIdType last) { this->ApplyRange(in, out, first, last); });
}

void vtkFFDSparseRows::ApplyRange(
  const double* in, double* out, vtkIdType first, vtkIdType last) const
{
  ApplyRows(this->Offsets.data(), this->Indices.data(), this->Weights.data(), in, out, first, last);
}
