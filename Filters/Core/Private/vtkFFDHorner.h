// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkFFDHorner.h
 * @brief   Polynomials of points by Horner's rule, a point in one vector register (private).
 *
 * The regular limit patches (vtkFFDLimitPatches) are polynomials whose coefficients are points:
 * evaluating one at an object point is a few dozen multiply-adds on x, y and z at once. Here a
 * point is held as four lanes of doubles (x, y, z and whatever value follows them in memory,
 * which nothing uses; the caller's array must have one value after its last point), so the
 * compiler keeps it in one AVX register, or two SSE registers, with GCC's and Clang's vector
 * extension. Horner() gives a polynomial's value, its derivative and half its second
 * derivative in one pass, in the same order of operations wherever it is called.
 */
#ifndef vtkFFDHorner_h
#define vtkFFDHorner_h

#include <cstring>

namespace vtkFFDHorner
{
typedef double Lanes __attribute__((vector_size(4 * sizeof(double))));

/** Four values from `xyz`, the last one unused. */
__attribute__((always_inline)) inline void Load(const double* xyz, Lanes& lanes)
{
  std::memcpy(&lanes, xyz, sizeof(lanes));
}

/** xyz = scale * the first three lanes. */
__attribute__((always_inline)) inline void Store(const Lanes& lanes, double scale, double xyz[3])
{
  for (int i = 0; i < 3; ++i)
  {
    xyz[i] = scale * lanes[i];
  }
}

/** Coefficient k of a polynomial stored as points (3 values each) from `Start`. */
struct Stored
{
  const double* Start;
  __attribute__((always_inline)) void operator()(int k, Lanes& lanes) const
  {
    Load(this->Start + 3 * k, lanes);
  }
};

/** Coefficient k of a polynomial already in registers. */
struct Held
{
  const Lanes* Values;
  __attribute__((always_inline)) void operator()(int k, Lanes& lanes) const
  {
    lanes = this->Values[k];
  }
};

/**
 * The polynomial sum_k c(k) x^k of N terms and, up to Order (0, 1 or 2), its first derivative
 * and half its second.
 */
template <int N, int Order, class Coefficient>
__attribute__((always_inline)) inline void Horner(
  Coefficient c, double x, Lanes& value, Lanes& first, Lanes& halfSecond)
{
  c(N - 1, value);
  first = Lanes{};
  halfSecond = Lanes{};
  for (int k = N - 2; k >= 0; --k)
  {
    if (Order >= 2)
    {
      halfSecond = halfSecond * x + first;
    }
    if (Order >= 1)
    {
      first = first * x + value;
    }
    Lanes coefficient;
    c(k, coefficient);
    value = value * x + coefficient;
  }
}
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDHorner.h
