// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDSelectedPoints
 * @brief   The control points a vtkSelection picks out of a control mesh (private helper).
 *
 * vtkFFDMoveControlPoints moves the points of a selection, such as the one ParaView makes with
 * Select Points On: ids, a frustum, locations, values, several of them combined by an
 * expression, inverted. VTK's vtkExtractSelection evaluates any of them on the mesh (here with
 * PreserveTopology, which marks the selected points or cells in an insidedness array); the
 * points of selected cells count as selected. The selection is evaluated on a copy: the
 * extraction removes the nodes of other processes from the selection it is given.
 */

#ifndef vtkFFDSelectedPoints_h
#define vtkFFDSelectedPoints_h

#include <string>
#include <vector>

class vtkPolyData;
class vtkSelection;

namespace vtkFFDSelectedPoints
{
/**
 * Mark with 1 in `chosen` (one entry per point of `mesh`) the points `selection` picks.
 * Returns "" on success, otherwise the message for vtkErrorMacro (a selection of elements other
 * than points or cells, or one VTK cannot evaluate).
 */
std::string Mark(vtkPolyData* mesh, vtkSelection* selection, std::vector<char>& chosen);
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDSelectedPoints.h
