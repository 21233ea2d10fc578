// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDTricubicRead.h"

#include "vtkFFDLocalFrame.h"
#include "vtkFFDThreading.h"
#include "vtkFFDVolumeLattice.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
/// The four uniform cubic B-spline weights at `t` in the cell (nodes -1, 0, 1, 2).
inline void Basis(double t, double w[4])
{
  const double s = 1.0 - t;
  const double t2 = t * t;
  constexpr double sixth = 1.0 / 6.0;
  w[0] = s * s * s * sixth;
  w[1] = (3.0 * t2 * t - 6.0 * t2 + 4.0) * sixth;
  w[2] = (-3.0 * t2 * t + 3.0 * t2 + 3.0 * t + 1.0) * sixth;
  w[3] = t2 * t * sixth;
}

/// The derivatives of the four weights of Basis with respect to `t`.
inline void BasisDerivative(double t, double d[4])
{
  const double s = 1.0 - t;
  d[0] = -0.5 * s * s;
  d[1] = (1.5 * t - 2.0) * t;
  d[2] = (-1.5 * t + 1.0) * t + 0.5;
  d[3] = 0.5 * t * t;
}

/// The cell of coordinate `g` (in spacings) along an axis of `nodes` nodes, kept where its four
/// nodes exist (a NaN goes to the first: its point is refused after the read), the position
/// `t` in it, clamped to the cell, and in `beyond` how far `g` lies past that cell (0 inside).
inline int Cell(double g, int nodes, double& t, double& beyond)
{
  const double low = std::floor(g);
  const double last = nodes - 3;
  const int cell = static_cast<int>(low >= 1.0 ? (low <= last ? low : last) : 1.0);
  const double offset = g - cell;
  t = offset < 0.0 ? 0.0 : (offset > 1.0 ? 1.0 : offset);
  beyond = offset - t;
  return cell;
}

/// A node's three values and a zero: one vector register of the x86-64-v3 clone (AVX2), two
/// of the baseline one (GCC's and Clang's vector extension). Aligned to 16 bytes in both clones:
/// the baseline's std::vector gives no more, and the AVX2 clone must not assume 32.
typedef double Values __attribute__((vector_size(4 * sizeof(double)), aligned(16)));

/// Adds to `u` `scale` times the tensor-product sum of the 4 x 4 x 4 node values from `base`
/// with the weights of each axis.
FFD_ALWAYS_INLINE void Accumulate(const Values* base, vtkIdType strideJ, vtkIdType strideK,
  const double* x, const double* y, const double* z, double scale, Values& u)
{
  Values sum = { 0.0, 0.0, 0.0, 0.0 };
  for (int c = 0; c < 4; ++c)
  {
    for (int b = 0; b < 4; ++b)
    {
      const Values* row = base + strideJ * b + strideK * c;
      const Values r = x[0] * row[0] + x[1] * row[1] + x[2] * row[2] + x[3] * row[3];
      sum += (y[b] * z[c]) * r;
    }
  }
  u += scale * sum;
}

/// The read of every point, the three values of a node at once. A point beyond the lattice's
/// cells reads the spline at the nearest point of the cells plus its derivative times the
/// distance past them: the first-order Taylor continuation, exact for a linear field, C1 at the
/// cells' boundary and growing only linearly away from it.
struct ReadPoints
{
  const vtkFFDVolumeLattice* Lattice;
  const Values* Field;
  const double* Rest;
  double* Moved;
  bool AddRest; // out = rest + u, else out = u

  FFD_HEAVY_LOOP void operator()(vtkIdType first, vtkIdType last) const
  {
    const vtkFFDVolumeLattice& lattice = *this->Lattice;
    const vtkIdType strideJ = lattice.Dimensions[0];
    const vtkIdType strideK = strideJ * lattice.Dimensions[1];
    const double inverse = 1.0 / lattice.Spacing;
    for (vtkIdType i = first; i < last; ++i)
    {
      const double* p = this->Rest + 3 * i;
      int cell[3];
      double t[3], beyond[3], w[3][4];
      for (int a = 0; a < 3; ++a)
      {
        cell[a] =
          Cell((p[a] - lattice.Origin[a]) * inverse, lattice.Dimensions[a], t[a], beyond[a]);
        Basis(t[a], w[a]);
      }
      const Values* base =
        this->Field + ((cell[0] - 1) + strideJ * (cell[1] - 1) + strideK * (cell[2] - 1));
      Values u = { 0.0, 0.0, 0.0, 0.0 };
      Accumulate(base, strideJ, strideK, w[0], w[1], w[2], 1.0, u);
      for (int a = 0; a < 3; ++a)
      {
        if (beyond[a] != 0.0)
        {
          double d[3][4];
          std::copy(&w[0][0], &w[0][0] + 12, &d[0][0]);
          BasisDerivative(t[a], d[a]);
          Accumulate(base, strideJ, strideK, d[0], d[1], d[2], beyond[a], u);
        }
      }
      double* out = this->Moved + 3 * i;
      const double* add = this->AddRest ? p : Zero;
      out[0] = add[0] + u[0];
      out[1] = add[1] + u[1];
      out[2] = add[2] + u[2];
    }
  }

  static constexpr double Zero[3] = { 0.0, 0.0, 0.0 };
};

/// `field` (3 a node) with a zero after each node's three values: the storage of Values.
std::vector<double> Padded(const vtkFFDVolumeLattice& lattice, const double* field)
{
  std::vector<double> padded(4 * lattice.GetNumberOfNodes(), 0.0);
  for (vtkIdType n = 0; n < lattice.GetNumberOfNodes(); ++n)
  {
    std::copy(field + 3 * n, field + 3 * n + 3, padded.data() + 4 * n);
  }
  return padded;
}
}

void vtkFFDTricubicRead::Move(const vtkFFDVolumeLattice& lattice, const double* displacement,
  const double* rest, vtkIdType count, double* moved)
{
  const std::vector<double> padded = Padded(lattice, displacement);
  ReadPoints read{ &lattice, reinterpret_cast<const Values*>(padded.data()), rest, moved, true };
  vtkFFDThreading::For(0, count, read);
}

void vtkFFDTricubicRead::Read(const vtkFFDVolumeLattice& lattice, const double* field,
  const double* at, vtkIdType count, double* values)
{
  const std::vector<double> padded = Padded(lattice, field);
  ReadPoints read{ &lattice, reinterpret_cast<const Values*>(padded.data()), at, values, false };
  vtkFFDThreading::For(0, count, read);
}
