// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDLimitFrame
 * @brief   The orthonormal frame of the limit surface at a ptex point (private helper).
 *
 * A limit binding stores a point in the frame of its nearest limit point q: E1 the unit first
 * limit tangent (d/ds), N the unit limit normal (Ds x Dt), E2 = N x E1. The frame is
 * orthonormal, so it moves rigidly with a rigid motion of the control mesh and gives every point
 * back to rounding when nothing moves; both binding and deformation build it here, by the same
 * arithmetic. Set() refuses a frame whose tangents are (nearly) parallel or vanish.
 */
#ifndef vtkFFDLimitFrame_h
#define vtkFFDLimitFrame_h

#include "vtkFFDLimitPatches.h"

#include <cmath>

struct vtkFFDLimitFrame
{
  double Q[3];
  double E1[3];
  double E2[3];
  double N[3];

  /** The frame at `sample`; false where the tangents do not span a plane. */
  bool Set(const vtkFFDLimitPatches::Sample& sample)
  {
    const double* ds = sample.Ds;
    const double* dt = sample.Dt;
    double n[3] = { ds[1] * dt[2] - ds[2] * dt[1], ds[2] * dt[0] - ds[0] * dt[2],
      ds[0] * dt[1] - ds[1] * dt[0] };
    const double ds2 = ds[0] * ds[0] + ds[1] * ds[1] + ds[2] * ds[2];
    const double dt2 = dt[0] * dt[0] + dt[1] * dt[1] + dt[2] * dt[2];
    const double n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (!(n2 > 1e-24 * ds2 * dt2) || !(ds2 > 0.0))
    {
      return false;
    }
    const double nScale = 1.0 / std::sqrt(n2);
    const double sScale = 1.0 / std::sqrt(ds2);
    for (int i = 0; i < 3; ++i)
    {
      this->Q[i] = sample.P[i];
      this->N[i] = n[i] * nScale;
      this->E1[i] = ds[i] * sScale;
    }
    this->E2[0] = this->N[1] * this->E1[2] - this->N[2] * this->E1[1];
    this->E2[1] = this->N[2] * this->E1[0] - this->N[0] * this->E1[2];
    this->E2[2] = this->N[0] * this->E1[1] - this->N[1] * this->E1[0];
    return true;
  }

  /** (p - q) in the frame. */
  void ToLocal(const double p[3], double local[3]) const
  {
    const double d[3] = { p[0] - this->Q[0], p[1] - this->Q[1], p[2] - this->Q[2] };
    local[0] = d[0] * this->E1[0] + d[1] * this->E1[1] + d[2] * this->E1[2];
    local[1] = d[0] * this->E2[0] + d[1] * this->E2[1] + d[2] * this->E2[2];
    local[2] = d[0] * this->N[0] + d[1] * this->N[1] + d[2] * this->N[2];
  }

  /** p = q + a E1 + b E2 + c N. */
  void ToWorld(const double local[3], double p[3]) const
  {
    for (int i = 0; i < 3; ++i)
    {
      p[i] = this->Q[i] + local[0] * this->E1[i] + local[1] * this->E2[i] + local[2] * this->N[i];
    }
  }
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDLimitFrame.h
