// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDDooSabinRefinement
 * @brief   One step of Doo-Sabin subdivision as a stencil over the parent points (private).
 *
 * Every corner i of an n-sided face gets a new point sum_j a_ij v_j with
 * a_ii = (n + 5) / (4n) and a_ij = (3 + 2 cos(2 pi (i - j) / n)) / (4n) (Doo and Sabin 1978,
 * the weights of CGAL's DooSabin_mask_3). The new faces are: one per face (its corners' points,
 * same orientation), one quad per interior edge, one polygon per interior vertex (the points of
 * the faces around it). Boundary edges and boundary vertices make no new face, so an open
 * control mesh gives a surface that ends at the shrunk copies of its boundary faces; the rule
 * for faces is the same everywhere.
 */

#ifndef vtkFFDDooSabinRefinement_h
#define vtkFFDDooSabinRefinement_h

struct vtkFFDPolygons;
class vtkFFDSparseRows;

namespace vtkFFDDooSabinRefinement
{
/** Refine `parent` once: `child` faces, and `step`, the child points over the parent points. */
void Refine(const vtkFFDPolygons& parent, vtkFFDPolygons& child, vtkFFDSparseRows& step);
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDDooSabinRefinement.h
