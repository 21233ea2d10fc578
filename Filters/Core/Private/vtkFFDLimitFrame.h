// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDLimitFrame
 * @brief   The orthonormal frame of the limit surface at a ptex point (private helper).
 *
 * A limit binding stores a point in the frame of its nearest limit point q: E1 the unit first
 * limit tangent (d/ds), N the unit limit normal (Ds x Dt), E2 = N x E1. The frame is
 * orthonormal, so it moves rigidly with a rigid motion of the control mesh and gives every point
 * back to rounding when nothing moves. The binding builds it here (Set(), ToLocal()); the
 * deformation places a point in it without building it (Place(), the same point to rounding,
 * in fewer steps). Set() refuses a frame whose tangents are (nearly) parallel or vanish; a moved
 * control mesh can make them so (control points collapsed onto one another), and there
 * SetDegenerate() gives the deformation a finite frame all the same: E1 along the tangent that
 * does not vanish (else x), N perpendicular to it.
 */
#ifndef vtkFFDLimitFrame_h
#define vtkFFDLimitFrame_h

#include "vtkFFDLimitPatches.h"

#include <algorithm>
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

  /**
   * ToWorld() of the frame Set() would build at `sample`, in fewer steps (what a deformation
   * runs for every point): p = q + (a / |Ds|) Ds + (b / (|Ds| |n|)) n x Ds + (c / |n|) n, with
   * n = Ds x Dt, so the square roots only scale three numbers. The same point as Set() and
   * ToWorld() to rounding; false, and `p` untouched, where Set() refuses.
   */
  static bool Place(const vtkFFDLimitPatches::Sample& sample, const double local[3], double p[3])
  {
    const double* ds = sample.Ds;
    const double* dt = sample.Dt;
    const double n[3] = { ds[1] * dt[2] - ds[2] * dt[1], ds[2] * dt[0] - ds[0] * dt[2],
      ds[0] * dt[1] - ds[1] * dt[0] };
    const double nds[3] = { n[1] * ds[2] - n[2] * ds[1], n[2] * ds[0] - n[0] * ds[2],
      n[0] * ds[1] - n[1] * ds[0] };
    const double ds2 = ds[0] * ds[0] + ds[1] * ds[1] + ds[2] * ds[2];
    const double dt2 = dt[0] * dt[0] + dt[1] * dt[1] + dt[2] * dt[2];
    const double n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (!(n2 > 1e-24 * ds2 * dt2) || !(ds2 > 0.0))
    {
      return false;
    }
    const double nLength = std::sqrt(n2), sLength = std::sqrt(ds2);
    const double inverse = 1.0 / (nLength * sLength);
    const double a = local[0] * nLength * inverse;
    const double b = local[1] * inverse;
    const double c = local[2] * sLength * inverse;
    for (int i = 0; i < 3; ++i)
    {
      p[i] = sample.P[i] + a * ds[i] + b * nds[i] + c * n[i];
    }
    return true;
  }

  /** The frame where Set() refuses: some orthonormal frame at q, the same for the same sample. */
  void SetDegenerate(const vtkFFDLimitPatches::Sample& sample)
  {
    const double* ds = sample.Ds;
    const double* dt = sample.Dt;
    const double ds2 = ds[0] * ds[0] + ds[1] * ds[1] + ds[2] * ds[2];
    const double dt2 = dt[0] * dt[0] + dt[1] * dt[1] + dt[2] * dt[2];
    const double* along = ds2 >= dt2 ? ds : dt;
    const double along2 = std::max(ds2, dt2);
    const bool finite = along2 > 0.0 && std::isfinite(along2);
    const double scale = finite ? 1.0 / std::sqrt(along2) : 0.0;
    for (int i = 0; i < 3; ++i)
    {
      this->Q[i] = sample.P[i];
      this->E1[i] = finite ? along[i] * scale : (i == 0 ? 1.0 : 0.0);
    }
    // N: E1 crossed with the axis it is least along, made unit.
    int axis = 0;
    for (int i = 1; i < 3; ++i)
    {
      axis = std::abs(this->E1[i]) < std::abs(this->E1[axis]) ? i : axis;
    }
    double other[3] = { 0.0, 0.0, 0.0 };
    other[axis] = 1.0;
    double n[3] = { this->E1[1] * other[2] - this->E1[2] * other[1],
      this->E1[2] * other[0] - this->E1[0] * other[2],
      this->E1[0] * other[1] - this->E1[1] * other[0] };
    const double nScale = 1.0 / std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int i = 0; i < 3; ++i)
    {
      this->N[i] = n[i] * nScale;
    }
    this->E2[0] = this->N[1] * this->E1[2] - this->N[2] * this->E1[1];
    this->E2[1] = this->N[2] * this->E1[0] - this->N[0] * this->E1[2];
    this->E2[2] = this->N[0] * this->E1[1] - this->N[1] * this->E1[0];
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
