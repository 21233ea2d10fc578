// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDTricubicRead
 * @brief   Points moved by a displacement field on a volume lattice, read by a uniform cubic
 *          B-spline whose coefficients are the node values (private).
 *
 * A point p reads the 4 x 4 x 4 nodes around its cell, weighted by the tensor product of the
 * uniform cubic B-spline basis at its position in the cell, and moves to p + u(p). The read is
 * C2 everywhere. With the node values as coefficients (a quasi-interpolant, no prefilter) it
 * reproduces linear fields exactly, so a rigid motion of the nodes moves the points rigidly,
 * and a zero field leaves every point bit for bit where it was. A point outside the lattice's
 * cells continues the field by its first-order Taylor expansion at the nearest point of the
 * cells: exact for a linear field, C1 across, growing only linearly with the distance.
 */

#ifndef vtkFFDTricubicRead_h
#define vtkFFDTricubicRead_h

#include "vtkType.h"

class vtkFFDVolumeLattice;

class vtkFFDTricubicRead
{
public:
  /**
   * Move `count` points `rest` (3 doubles each) by `displacement` (3 a node of `lattice`) into
   * `moved`, threaded on VTK's SMP backend's threads.
   */
  static void Move(const vtkFFDVolumeLattice& lattice, const double* displacement,
    const double* rest, vtkIdType count, double* moved);

  /** The field itself (3 a node) at `count` points `at` into `values` (3 a point). */
  static void Read(const vtkFFDVolumeLattice& lattice, const double* field, const double* at,
    vtkIdType count, double* values);
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDTricubicRead.h
