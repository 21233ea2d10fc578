#include "vtkFFDLocalFrame.h"

#include "vtkMath.h"

#include <cmath>

void vtkFFDLocalFrame::Set(const double* v1, const double* v2, const double* v3, const double* n1,
  const double* n2, const double* n3, double uq, double vq)
{
  const double wq = 1.0 - uq - vq;
  double nq[3];
  for (int i = 0; i < 3; ++i)
  {
    this->Q[i] = uq * v1[i] + vq * v2[i] + wq * v3[i];
    this->U[i] = v2[i] - v1[i];
    this->V[i] = v3[i] - v1[i];
    nq[i] = uq * n1[i] + vq * n2[i] + wq * n3[i];
  }
  double length = vtkMath::Norm(nq);
  if (!(length > 0.0))
  {
    vtkMath::Cross(this->U, this->V, nq);
    length = vtkMath::Norm(nq);
  }
  const double scale = length > 0.0 ? 1.0 / length : 0.0;
  for (int i = 0; i < 3; ++i)
  {
    this->W[i] = nq[i] * scale;
  }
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
