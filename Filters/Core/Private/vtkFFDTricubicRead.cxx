// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDTricubicRead.h"

#include "vtkFFDThreading.h"
#include "vtkFFDVolumeLattice.h"

#include <algorithm>
#include <cmath>

namespace
{
/// The four uniform cubic B-spline weights at `t` in the cell (nodes -1, 0, 1, 2).
inline void Basis(double t, double w[4])
{
  const double s = 1.0 - t;
  const double t2 = t * t;
  w[0] = s * s * s / 6.0;
  w[1] = (3.0 * t2 * t - 6.0 * t2 + 4.0) / 6.0;
  w[2] = (-3.0 * t2 * t + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
  w[3] = t2 * t / 6.0;
}

/// The cell of coordinate `g` (in spacings) along an axis of `nodes` nodes, kept where its four
/// nodes exist (a NaN goes to the first: its point is refused after the read), and the
/// position `t` in it.
inline int Cell(double g, int nodes, double& t)
{
  const double low = std::floor(g);
  const double last = nodes - 3;
  const int cell = static_cast<int>(low >= 1.0 ? (low <= last ? low : last) : 1.0);
  t = g - cell;
  return cell;
}

struct ReadPoints
{
  const vtkFFDVolumeLattice* Lattice;
  const double* Displacement;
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
      double w[3][4];
      for (int a = 0; a < 3; ++a)
      {
        double t;
        cell[a] = Cell((p[a] - lattice.Origin[a]) * inverse, lattice.Dimensions[a], t);
        Basis(t, w[a]);
      }
      double u[3] = { 0.0, 0.0, 0.0 };
      const double* base = this->Displacement +
        3 * ((cell[0] - 1) + strideJ * (cell[1] - 1) + strideK * (cell[2] - 1));
      for (int c = 0; c < 4; ++c)
      {
        for (int b = 0; b < 4; ++b)
        {
          const double* row = base + 3 * (strideJ * b + strideK * c);
          const double wbc = w[1][b] * w[2][c];
          double r[3] = { 0.0, 0.0, 0.0 };
          for (int a = 0; a < 4; ++a)
          {
            r[0] += w[0][a] * row[3 * a];
            r[1] += w[0][a] * row[3 * a + 1];
            r[2] += w[0][a] * row[3 * a + 2];
          }
          u[0] += wbc * r[0];
          u[1] += wbc * r[1];
          u[2] += wbc * r[2];
        }
      }
      double* out = this->Moved + 3 * i;
      const double keep = this->AddRest ? 1.0 : 0.0;
      out[0] = keep * p[0] + u[0];
      out[1] = keep * p[1] + u[1];
      out[2] = keep * p[2] + u[2];
    }
  }
};
}

void vtkFFDTricubicRead::Move(const vtkFFDVolumeLattice& lattice, const double* displacement,
  const double* rest, vtkIdType count, double* moved)
{
  ReadPoints read{ &lattice, displacement, rest, moved, true };
  vtkFFDThreading::For(0, count, read);
}

void vtkFFDTricubicRead::Read(const vtkFFDVolumeLattice& lattice, const double* field,
  const double* at, vtkIdType count, double* values)
{
  ReadPoints read{ &lattice, field, at, values, false };
  vtkFFDThreading::For(0, count, read);
}
