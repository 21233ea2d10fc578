// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDHarmonicField
 * @brief   The harmonic extension of a displacement field into the deep nodes of a volume
 *          lattice: multigrid levels built once a lattice, one solve an update (private).
 *
 * The deep nodes of a vtkFFDVolumeLattice (inside the control surface, beyond its band) take
 * the displacement that makes the 7-point discrete Laplacian vanish there, the other nodes'
 * displacements fixed. That is the linear system L u = b over the deep nodes, L symmetric
 * positive definite (6 on the diagonal, -1 for each deep neighbour), b the sum of the fixed
 * neighbours' displacements. Factorize() builds the levels of a geometric multigrid for L
 * (vtkFFDGridMultigrid) once for a lattice and mask; Solve() then fills the deep nodes for each
 * new set of fixed ones by multigrid-preconditioned conjugate gradients from zero, to a relative
 * residual of 1e-8, so the result depends on the update's input alone. (Direct sparse Cholesky
 * factorizations took 1.3 to 29 s to build for 41,600 unknowns on a 2-core machine, and
 * incomplete-Cholesky conjugate gradients about 115 iterations; see
 * Documentation/binding-modes.md.)
 *
 * A linear field stays linear (the discrete Laplacian of a linear field is zero), which is
 * what keeps rigid motions exact: Solve() iterates only on what the fixed nodes add to their
 * least-squares affine fit and adds the fit back, so the iteration's tolerance applies to that
 * remainder, not to a displacement that may be a million units. A zero field stays zero.
 */

#ifndef vtkFFDHarmonicField_h
#define vtkFFDHarmonicField_h

#include "vtkType.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

class vtkFFDVolumeLattice;

class vtkFFDHarmonicField
{
public:
  vtkFFDHarmonicField();
  ~vtkFFDHarmonicField();
  vtkFFDHarmonicField(const vtkFFDHarmonicField&) = delete;
  vtkFFDHarmonicField& operator=(const vtkFFDHarmonicField&) = delete;

  /**
   * Factor the Laplacian of the nodes where `deep` (one byte a node) is 1. The problem, or ""
   * on success (a deep node on the lattice's border, a failed factorization).
   */
  std::string Factorize(const vtkFFDVolumeLattice& lattice, const unsigned char* deep);

  /** Deep nodes, in node order. */
  vtkIdType GetNumberOfUnknowns() const;

  /**
   * Overwrite the deep nodes of `displacement` (3 a node) with the harmonic extension. The
   * problem, or "" on success.
   */
  std::string Solve(double* displacement);

private:
  /** Least-squares affine fit of the fixed nodes' displacement (rows: x, y, z, 1). */
  Eigen::Matrix<double, 4, 3> FitAffine(const double* displacement) const;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDHarmonicField.h
