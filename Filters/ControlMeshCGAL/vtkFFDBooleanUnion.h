// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDBooleanUnion
 * @brief   Union of two closed control meshes (CGAL corefinement): one closed manifold mesh.
 *
 * vtkFFDBooleanUnion combines two closed control meshes into one whose surface is the boundary
 * of the union of the two volumes. It is the Boolean step of the paper's control-mesh
 * construction (Feng et al. 2005, section 3.1, figure 8): build a control mesh for each part of
 * an object (a revolution mesh for the body of a teapot, a sweep for its handle), then unite
 * them into one manifold control mesh that follows the whole object.
 *
 * Each input (ports 0 and 1, vtkPolyData) must be a closed surface: polygons of any size whose
 * points are shared, every edge in exactly two faces, no self-intersection. Polygons are
 * triangulated first (CGAL's triangulate_faces), an inconsistent orientation is fixed and a
 * surface oriented inward is turned outward (with a warning). The union is computed with
 * CGAL 5.5's corefinement (Polygon_mesh_processing::corefine_and_compute_union) on a
 * Surface_mesh with exact constructions, so coplanar and nearly touching faces are handled
 * exactly; the result is then rounded to double coordinates.
 *
 * The output is a closed, 2-manifold, outward-oriented triangle mesh with shared points and no
 * degenerate triangle (checked after rounding). Disjoint inputs give one mesh of two
 * components.
 *
 * Corefinement splits every triangle crossed by the intersection curve, which leaves slivers
 * along the curve where it passes close to an input vertex or edge; a control mesh with
 * slivers subdivides into a surface with kinks. With `RemoveSlivers` on (default), needles
 * (edges shorter than a fifth of the median edge length of the triangulated inputs with an end
 * on the curve) are collapsed onto that end, shortest first, with CGAL's edge_collapse and a
 * filter against fold-overs, and caps (triangles with an angle above 160 degrees) are removed
 * by flipping their long edge when that improves both triangles. Nothing moves off the curve
 * or away from it, so the shape changes by at most the length of the collapsed edges. (A full
 * isotropic remeshing of the triangles near the curve was tried and rejected: on coarse
 * control meshes it flattens the faces next to the curve and lost 2 to 8 percent of the
 * volume.) If the cleaned mesh failed a check, the union with its slivers is output with a
 * warning.
 *
 * Errors (vtkErrorMacro naming the input, empty output): an input without polygons, with a
 * face repeating a point, with an edge in three or more faces or a bow-tie vertex, not closed
 * (the count of boundary edges), with non-finite coordinates (the point id), self-intersecting
 * (the number of intersecting triangle pairs), and a union that would not be manifold (inputs
 * touching along an edge or at a point). An empty input (no points) is not an error: the union
 * is then the other input, triangulated and checked (both empty: empty output). Lines and
 * vertices in an input are ignored with a warning.
 *
 * Example:
 * @code{.cpp}
 * vtkNew<vtkFFDBooleanUnion> uniteParts;
 * uniteParts->SetInputConnection(0, bodyControl->GetOutputPort());
 * uniteParts->SetInputConnection(1, handleControl->GetOutputPort());
 * vtkNew<vtkFFDControlSurface> surface;
 * surface->SetInputConnection(uniteParts->GetOutputPort());
 * @endcode
 *
 * @sa vtkFFDAutoControlMesh vtkFFDControlSurface vtkBooleanOperationPolyDataFilter
 */

#ifndef vtkFFDBooleanUnion_h
#define vtkFFDBooleanUnion_h

#include "SubdivisionFFDControlMeshCGALModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class SUBDIVISIONFFDCONTROLMESHCGAL_EXPORT vtkFFDBooleanUnion : public vtkPolyDataAlgorithm
{
public:
  static vtkFFDBooleanUnion* New();
  vtkTypeMacro(vtkFFDBooleanUnion, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Set the second closed mesh (port 1); port 0 (SetInputConnection) is the first.
   */
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSourceData(vtkPolyData* source) { this->SetInputData(1, source); }

  ///@{
  /**
   * Remove the slivers corefinement leaves along the intersection curve: needles (an edge
   * shorter than a fifth of the median input edge) collapsed onto their curve vertex, caps
   * (an angle above 160 degrees) flipped away. Default is on.
   */
  vtkSetMacro(RemoveSlivers, bool);
  vtkGetMacro(RemoveSlivers, bool);
  vtkBooleanMacro(RemoveSlivers, bool);
  ///@}

  /**
   * Number of edges of the last output on the intersection curve of the two inputs (0 when
   * they do not intersect).
   */
  vtkGetMacro(NumberOfIntersectionEdges, vtkIdType);

protected:
  vtkFFDBooleanUnion();
  ~vtkFFDBooleanUnion() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool RemoveSlivers = true;
  vtkIdType NumberOfIntersectionEdges = 0;

private:
  vtkFFDBooleanUnion(const vtkFFDBooleanUnion&) = delete;
  void operator=(const vtkFFDBooleanUnion&) = delete;
};

#endif
