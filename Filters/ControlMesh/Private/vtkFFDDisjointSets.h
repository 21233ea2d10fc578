// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDDisjointSets
 * @brief   The smallest union-find, over the integers 0 .. size - 1 (private helper).
 *
 * Groups corners of faces around a vertex into fans (vtkFFDControlMeshTopology's bow-tie check,
 * vtkFFDExtrudeFaces's copies of a border vertex). Find() halves paths; the root of a set is
 * its smallest member, so the grouping does not depend on the order of the unions.
 */

#ifndef vtkFFDDisjointSets_h
#define vtkFFDDisjointSets_h

#include <algorithm>
#include <numeric>
#include <vector>

struct vtkFFDDisjointSets
{
  std::vector<int> Parent;

  explicit vtkFFDDisjointSets(int size)
    : Parent(size)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }

  int Find(int i)
  {
    while (this->Parent[i] != i)
    {
      i = this->Parent[i] = this->Parent[this->Parent[i]];
    }
    return i;
  }

  /** Join the sets of `a` and `b`; false when they were one set already. */
  bool Unite(int a, int b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a == b)
    {
      return false;
    }
    this->Parent[std::max(a, b)] = std::min(a, b);
    return true;
  }
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDDisjointSets.h
