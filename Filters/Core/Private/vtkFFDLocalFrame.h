// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDLocalFrame
 * @brief   The affine frame (q, U, V, W) at a point of a surface triangle (private helper).
 *
 * The paper's eqs. 1-3 and 5-7 in one place, so binding and deformation build the frame by the
 * same arithmetic and an unmoved control mesh gives back every point to rounding. For triangle
 * (v1, v2, v3) with vertex normals (n1, n2, n3) and barycentric (uq, vq):
 * q = uq v1 + vq v2 + (1 - uq - vq) v3, U = v2 - v1, V = v3 - v1, W = nq / |nq| where nq
 * interpolates the normals the same way. Where nq vanishes (opposite vertex normals), W is the
 * triangle's own unit normal.
 */

#ifndef vtkFFDLocalFrame_h
#define vtkFFDLocalFrame_h

#include <cmath> // for std::sqrt

// Place() must inline into the deformation loop's clones for newer processors (FFD_HEAVY_LOOP
// in vtkFFDThreading.h): GCC inlines a plain inline function only into code built for its own
// target.
#if defined(__GNUC__)
#define FFD_ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define FFD_ALWAYS_INLINE inline
#endif

struct vtkFFDLocalFrame
{
  double Q[3];
  double U[3];
  double V[3];
  double W[3];

  /**
   * Build the frame from the triangle's corners and vertex normals. Inline: the deformation
   * loop calls it once per point and most of its time is this arithmetic.
   */
  void Set(const double* v1, const double* v2, const double* v3, const double* n1, const double* n2,
    const double* n3, double uq, double vq)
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
    double length2 = nq[0] * nq[0] + nq[1] * nq[1] + nq[2] * nq[2];
    if (!(length2 > 0.0))
    {
      this->TriangleNormal(nq, length2);
    }
    const double scale = length2 > 0.0 ? 1.0 / std::sqrt(length2) : 0.0;
    for (int i = 0; i < 3; ++i)
    {
      this->W[i] = nq[i] * scale;
    }
  }

  /**
   * Set() then ToWorld() in one step with fewer operations, for the deformation loop: since
   * q, U and V are linear in the corners, p = (uq - u - v) v1 + (vq + u) v2 + (wq + v) v3 + w W,
   * and w / |nq| is one division. Equal to the two-step result to rounding.
   */
  FFD_ALWAYS_INLINE static void Place(const double* v1, const double* v2, const double* v3,
    const double* n1, const double* n2, const double* n3, double uq, double vq,
    const double local[3], double p[3])
  {
    const double wq = 1.0 - uq - vq;
    double nq[3];
    for (int i = 0; i < 3; ++i)
    {
      nq[i] = uq * n1[i] + vq * n2[i] + wq * n3[i];
    }
    const double length2 = nq[0] * nq[0] + nq[1] * nq[1] + nq[2] * nq[2];
    if (!(length2 > 0.0))
    {
      vtkFFDLocalFrame frame;
      frame.Set(v1, v2, v3, n1, n2, n3, uq, vq);
      frame.ToWorld(local, p);
      return;
    }
    const double a1 = uq - local[0] - local[1];
    const double a2 = vq + local[0];
    const double a3 = wq + local[1];
    const double along = local[2] / std::sqrt(length2);
    for (int i = 0; i < 3; ++i)
    {
      p[i] = a1 * v1[i] + a2 * v2[i] + a3 * v3[i] + along * nq[i];
    }
  }

  /** p = q + uU + vV + wW. */
  void ToWorld(const double local[3], double p[3]) const
  {
    for (int i = 0; i < 3; ++i)
    {
      p[i] = this->Q[i] + local[0] * this->U[i] + local[1] * this->V[i] + local[2] * this->W[i];
    }
  }

  /**
   * Solve p = q + uU + vV + wW for (u, v, w). Returns false when the frame is degenerate (W
   * nearly in the triangle's plane, or a triangle without area).
   */
  bool ToLocal(const double p[3], double local[3]) const;

private:
  /** U x V, where the interpolated normal vanishes (opposite vertex normals). */
  void TriangleNormal(double normal[3], double& length2) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDLocalFrame.h
