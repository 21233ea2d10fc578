// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDCheckedTriangles
 * @brief   Remembers the triangles of a surface that passed vtkFFDBindingArrays::CheckSurface.
 *
 * vtkFFDDeform checks its surface on every update, and the triangle part of that check (every
 * cell a triangle, every point id in range) reads the whole connectivity: at level 3 of a
 * 98-point box about a third of a millisecond, as much as a one-vertex drag places of a million
 * points. A drag moves points, not triangles, so the filter keeps which connectivity and offset
 * arrays (with their modification times) and how many points it checked last, and checks the
 * triangles again only when one of those changed; the values (finite points and normals) are
 * checked every time.
 */

#ifndef vtkFFDCheckedTriangles_h
#define vtkFFDCheckedTriangles_h

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkPolyData.h"
#include "vtkWeakPointer.h"

class vtkFFDCheckedTriangles
{
public:
  /** Whether `surface` has the triangles last remembered, unmodified, over as many points. */
  bool Holds(vtkPolyData* surface) const
  {
    vtkCellArray* polys = surface ? surface->GetPolys() : nullptr;
    return polys && this->Connectivity && this->Offsets &&
      polys->GetConnectivityArray() == this->Connectivity &&
      polys->GetOffsetsArray() == this->Offsets &&
      this->Connectivity->GetMTime() == this->ConnectivityTime &&
      this->Offsets->GetMTime() == this->OffsetsTime &&
      surface->GetNumberOfPoints() == this->NumberOfPoints;
  }

  /** `surface` passed the check. */
  void Remember(vtkPolyData* surface)
  {
    vtkCellArray* polys = surface->GetPolys();
    this->Connectivity = polys->GetConnectivityArray();
    this->Offsets = polys->GetOffsetsArray();
    this->ConnectivityTime = this->Connectivity->GetMTime();
    this->OffsetsTime = this->Offsets->GetMTime();
    this->NumberOfPoints = surface->GetNumberOfPoints();
  }

  void Forget() { this->Connectivity = nullptr; }

private:
  vtkWeakPointer<vtkDataArray> Connectivity;
  vtkWeakPointer<vtkDataArray> Offsets;
  vtkMTimeType ConnectivityTime = 0;
  vtkMTimeType OffsetsTime = 0;
  vtkIdType NumberOfPoints = -1;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDCheckedTriangles.h
