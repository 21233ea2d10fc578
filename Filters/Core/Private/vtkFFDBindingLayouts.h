// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDBindingLayouts
 * @brief   The table behind vtkFFDBindingKind: each binding kind's point arrays (private).
 *
 * One row a kind, in vtkFFDBindingKind's order: its name, whether its anchors are limit patches
 * and whether it blends weighted anchors, and its point arrays (the anchors first) with their
 * components per anchor slot. The table is constexpr, so that the array-name constants of
 * vtkFFDBindingArrays are initialized from it before any code runs: the names are written here
 * and nowhere else in C++, and the Python package reads them through vtkFFDBindingKind.
 */

#ifndef vtkFFDBindingLayouts_h
#define vtkFFDBindingLayouts_h

#include "vtkFFDBindingKind.h"

namespace vtkFFDBindingLayouts
{
struct Layout
{
  const char* Name;
  bool Limit;
  bool Blended;
  int NumberOfArrays;
  const char* Arrays[4];
  int ComponentsPerAnchor[4];
};

inline constexpr Layout Rows[vtkFFDBindingKind::NUMBER_OF_KINDS] = {
  { "Nearest", false, false, 3, { "FFDTriangle", "FFDBarycentric", "FFDLocal", nullptr },
    { 1, 2, 3, 0 } },
  { "NearestLimit", true, false, 3,
    { "FFDLimitPatch", "FFDLimitParameter", "FFDLimitLocal", nullptr }, { 1, 2, 3, 0 } },
  { "Blended", false, true, 4,
    { "FFDBlendTriangle", "FFDBlendBarycentric", "FFDBlendLocal", "FFDBlendWeight" },
    { 1, 2, 3, 1 } },
  { "BlendedLimit", true, true, 4,
    { "FFDBlendLimitPatch", "FFDBlendLimitParameter", "FFDBlendLimitLocal", "FFDBlendLimitWeight" },
    { 1, 2, 3, 1 } },
  { "Volume", false, false, 1, { "FFDVolumeRest", nullptr, nullptr, nullptr }, { 3, 0, 0, 0 } },
};

/** The row of `kind`, or nullptr when it is out of range. */
inline const Layout* Row(int kind)
{
  return kind >= 0 && kind < vtkFFDBindingKind::NUMBER_OF_KINDS ? &Rows[kind] : nullptr;
}
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDBindingLayouts.h
