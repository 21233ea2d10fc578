// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDButterflyRefinement
 * @brief   One step of modified Butterfly subdivision as a stencil over the parent points.
 *
 * Interpolating: parent points stay, and every edge of the triangles gets a new point (each
 * triangle splits into four). The rules are those of Zorin, Schroeder and Sweldens (1996), as
 * VTK's vtkButterflySubdivisionFilter applies them:
 * - an interior edge whose ends both touch 6 triangles: the 8-point butterfly
 *   (1/2, 1/2 for the ends, 1/8 for the two opposite points, -1/16 for the four wings);
 * - one end e touching k != 6 triangles: 3/4 for e and, around e from the other end, the
 *   weights (1/4 + cos(2 pi j / k) + cos(4 pi j / k) / 2) / k for k >= 5, (3/8, 0, -1/8, 0) for
 *   k = 4, (5/12, -1/12, -1/12) for k = 3; both ends extraordinary: the mean of both stencils;
 * - a boundary edge: the four-point rule (-1/16, 9/16, 9/16, -1/16) along the boundary;
 * - an interior edge whose ring walk meets the boundary: the butterfly, with a missing wing point
 *   replaced by the opposite point of the other triangle (VTK's convention).
 * Every rule's weights sum to one, so rigid motions of the control mesh move the surface rigidly.
 * The input must be triangles.
 */

#ifndef vtkFFDButterflyRefinement_h
#define vtkFFDButterflyRefinement_h

struct vtkFFDPolygons;
class vtkFFDSparseRows;

namespace vtkFFDButterflyRefinement
{
/** Refine the triangles `parent` once: `child` triangles and the child points over the parent's. */
void Refine(const vtkFFDPolygons& parent, vtkFFDPolygons& child, vtkFFDSparseRows& step);
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDButterflyRefinement.h
