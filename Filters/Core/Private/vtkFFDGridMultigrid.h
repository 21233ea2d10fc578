// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDGridMultigrid
 * @brief   Conjugate gradients preconditioned by a geometric multigrid V-cycle, for the 7-point
 *          Laplacian on the masked nodes of a regular grid, three fields at once (private).
 *
 * The harmonic extension of a volume binding (vtkFFDHarmonicField) solves L x = b on the deep
 * nodes of a grid, the other nodes fixed at zero (their values are in b), L = 6 on the
 * diagonal and -1 for each neighbour. Sparse direct factorizations of L are slow to build in
 * three dimensions (seconds for forty thousand unknowns on two cores) and incomplete Cholesky
 * needs a hundred iterations; a multigrid cycle costs a few sweeps over the grid and makes
 * conjugate gradients converge in a handful of iterations whatever the resolution.
 *
 * Levels halve the grid (coarse node I is fine node 2I, deep when that one is and it is not on
 * the coarse border) until few unknowns are left, which Eigen's SimplicialLDLT factors once.
 * The cycle is symmetric, as conjugate gradients need: red-black Gauss-Seidel before the coarse
 * correction, black-red after; trilinear prolongation P, restriction P^T / 2 (the Galerkin
 * scale of the 7-point stencil in three dimensions). Everything runs in the calling thread, in
 * a fixed order, so a solve is bit for bit repeatable.
 */

#ifndef vtkFFDGridMultigrid_h
#define vtkFFDGridMultigrid_h

#include "vtkType.h"

#include <memory>
#include <string>
#include <vector>

class vtkFFDGridMultigrid
{
public:
  vtkFFDGridMultigrid();
  ~vtkFFDGridMultigrid();
  vtkFFDGridMultigrid(const vtkFFDGridMultigrid&) = delete;
  vtkFFDGridMultigrid& operator=(const vtkFFDGridMultigrid&) = delete;

  /**
   * Set up the levels for a grid of `dimensions` nodes (i fastest) whose unknowns are the
   * nodes where `deep` is 1 (none on the grid's border). The problem, or "".
   */
  std::string Build(const int dimensions[3], const unsigned char* deep);

  /**
   * Solve L x = b: `b` and `x` hold 3 values a grid node (zero off the deep nodes); `x` is
   * overwritten, from zero, until each field's residual is at most `tolerance` times its
   * right-hand side. The iterations used, or -1 when `maxIterations` did not reach it.
   */
  int Solve(const double* b, double* x, double tolerance, int maxIterations);

private:
  struct Level;
  void Cycle(size_t level);
  std::vector<std::unique_ptr<Level>> Levels;
  struct Coarsest;
  std::unique_ptr<Coarsest> Direct;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDGridMultigrid.h
