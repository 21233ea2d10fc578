// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDPolygons
 * @brief   The faces of one subdivision level: offsets into point ids (private helper).
 *
 * Face f has the point ids Points[Offsets[f]] .. Points[Offsets[f + 1] - 1], consistently
 * oriented; NumberOfPoints counts the level's points, used by a face or not.
 */

#ifndef vtkFFDPolygons_h
#define vtkFFDPolygons_h

#include "vtkType.h"

#include <vector>

struct vtkFFDPolygons
{
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Points;
  vtkIdType NumberOfPoints = 0;

  vtkIdType GetNumberOfFaces() const { return static_cast<vtkIdType>(this->Offsets.size()) - 1; }
  vtkIdType GetSize(vtkIdType f) const { return this->Offsets[f + 1] - this->Offsets[f]; }
  /** Point `k` of face `f`, k taken modulo the face's size. */
  vtkIdType GetCorner(vtkIdType f, vtkIdType k) const
  {
    const vtkIdType size = this->GetSize(f);
    return this->Points[this->Offsets[f] + ((k % size) + size) % size];
  }
  void AddFace(const std::vector<vtkIdType>& corners)
  {
    this->Points.insert(this->Points.end(), corners.begin(), corners.end());
    this->Offsets.push_back(static_cast<vtkIdType>(this->Points.size()));
  }
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDPolygons.h
