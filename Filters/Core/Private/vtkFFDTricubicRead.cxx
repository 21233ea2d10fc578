// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDTricubicRead.h"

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

/// A node's three values and a zero: one vector register of the x86-64-v3 clone (AVX2), two
/// of the baseline one (GCC's and Clang's vector extension).
typedef double Values __attribute__((vector_size(4 * sizeof(double))));

/// The read of every point, the three values of a node at once.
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
      double w[3][4];
      for (int a = 0; a < 3; ++a)
      {
        double t;
        cell[a] = Cell((p[a] - lattice.Origin[a]) * inverse, lattice.Dimensions[a], t);
        Basis(t, w[a]);
      }
      Values u = { 0.0, 0.0, 0.0, 0.0 };
      const Values* base =
        this->Field + ((cell[0] - 1) + strideJ * (cell[1] - 1) + strideK * (cell[2] - 1));
      for (int c = 0; c < 4; ++c)
      {
        for (int b = 0; b < 4; ++b)
        {
          const Values* row = base + strideJ * b + strideK * c;
          const Values r =
            w[0][0] * row[0] + w[0][1] * row[1] + w[0][2] * row[2] + w[0][3] * row[3];
          u += (w[1][b] * w[2][c]) * r;
        }
      }
      double* out = this->Moved + 3 * i;
      if (this->AddRest)
      {
        out[0] = p[0] + u[0];
        out[1] = p[1] + u[1];
        out[2] = p[2] + u[2];
      }
      else
      {
        out[0] = u[0];
        out[1] = u[1];
        out[2] = u[2];
      }
    }
  }
};

/// `field` (3 a node) as Values.
std::vector<Values> Padded(const vtkFFDVolumeLattice& lattice, const double* field)
{
  std::vector<Values> padded(lattice.GetNumberOfNodes());
  for (vtkIdType n = 0; n < lattice.GetNumberOfNodes(); ++n)
  {
    padded[n] = Values{ field[3 * n], field[3 * n + 1], field[3 * n + 2], 0.0 };
  }
  return padded;
}
}

void vtkFFDTricubicRead::Move(const vtkFFDVolumeLattice& lattice, const double* displacement,
  const double* rest, vtkIdType count, double* moved)
{
  const std::vector<Values> padded = Padded(lattice, displacement);
  ReadPoints read{ &lattice, padded.data(), rest, moved, true };
  vtkFFDThreading::For(0, count, read);
}

void vtkFFDTricubicRead::Read(const vtkFFDVolumeLattice& lattice, const double* field,
  const double* at, vtkIdType count, double* values)
{
  const std::vector<Values> padded = Padded(lattice, field);
  ReadPoints read{ &lattice, padded.data(), at, values, false };
  vtkFFDThreading::For(0, count, read);
}
