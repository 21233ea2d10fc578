// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDLocalFrame.h"

#include "vtkMath.h"

#include <cmath>

void vtkFFDLocalFrame::TriangleNormal(double normal[3], double& length2) const
{
  vtkMath::Cross(this->U, this->V, normal);
  length2 = vtkMath::Dot(normal, normal);
}

bool vtkFFDLocalFrame::ToLocal(const double p[3], double local[3]) const
{
  double d[3] = { p[0] - this->Q[0], p[1] - this->Q[1], p[2] - this->Q[2] };
  double uxv[3], vxw[3], wxu[3];
  vtkMath::Cross(this->U, this->V, uxv);
  vtkMath::Cross(this->V, this->W, vxw);
  vtkMath::Cross(this->W, this->U, wxu);
  const double det = vtkMath::Dot(this->W, uxv);
  // |det| / |U x V| is the cosine between W and the triangle's normal.
  const double area2 = vtkMath::Norm(uxv);
  if (!(area2 > 0.0) || !(std::abs(det) > 1e-8 * area2))
  {
    return false;
  }
  local[0] = vtkMath::Dot(d, vxw) / det;
  local[1] = vtkMath::Dot(d, wxu) / det;
  local[2] = vtkMath::Dot(d, uxv) / det;
  return true;
}
