// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDAutoControlMesh
 * @brief   A coarse closed control mesh around any object: CGAL alpha wrap plus simplification.
 *
 * vtkFFDAutoControlMesh builds a control mesh for free-form deformation automatically. The
 * paper (Feng et al. 2005, section 3.1, figure 6) derives one from a Reeb graph, which needs a
 * manifold object; here the object may be anything with points: a surface in several pieces,
 * an open or non-manifold mesh, a triangle soup, a volume mesh, a point cloud (the Utah teapot,
 * four open pieces, is the paper's example of an object that defeats level-of-detail methods).
 *
 * Two CGAL 5.5 steps:
 * 1. Alpha wrapping (CGAL::alpha_wrap_3): a watertight, 2-manifold, outward-oriented,
 *    intersection-free triangle surface that strictly encloses the object at about `Offset`
 *    from it; cavities and gaps narrower than about `Alpha` are not entered, so separate pieces
 *    closer than that are wrapped as one. The object's polygons (of polydata, of the 2D cells
 *    and of the faces of 3D cells of any dataset) are wrapped as triangles; every point that
 *    belongs to no polygon (vertices, lines, points without cells) is wrapped as a point.
 * 2. Edge-collapse simplification (CGAL::Surface_mesh_simplification::edge_collapse) until the
 *    mesh has at most `TargetVertexCount` vertices, with Garland-Heckbert plane quadrics (or
 *    Lindstrom-Turk when CGAL was built without Eigen) and a filter that refuses collapses
 *    folding a triangle over. Edge collapses keep the topology: the result stays closed and
 *    manifold, with the genus and components of the wrap.
 *
 * `Alpha` = RelativeAlpha x the diagonal of the object's bounding box, `Offset` =
 * RelativeOffset x that diagonal. The result is checked (closed, manifold, no degenerate
 * triangle, no self-intersection, oriented outward). If the wrap cannot be simplified to the
 * target (each handle and each component needs vertices) or the result is invalid, the wrap is
 * retried with a doubled alpha, up to `MaximumAttempts` times (also while the wrap has several
 * components, when `SingleComponent` is on); a self-intersecting result is
 * output with a warning only when no attempt gives a clean one. Because simplification cuts
 * corners, the coarse mesh no longer strictly encloses the object: `GetObjectDistance()` is the
 * largest distance from an object point to the output surface and
 * `GetNumberOfPointsOutside()` the count of object points outside its volume.
 *
 * The output is a triangle mesh with shared double-precision points, ready for
 * vtkFFDControlSurface (use Loop, or Catmull-Clark on the triangles).
 *
 * Errors (vtkErrorMacro, empty output): TargetVertexCount below 4 (no closed mesh has fewer
 * vertices), NaN or infinite coordinates (the point id), no attempt giving a valid mesh within
 * the vertex count. An input without points gives an empty output and no error.
 *
 * Example:
 * @code{.cpp}
 * vtkNew<vtkFFDAutoControlMesh> control;
 * control->SetInputConnection(teapotReader->GetOutputPort());
 * control->SetTargetVertexCount(150);
 * vtkNew<vtkFFDControlSurface> surface;
 * surface->SetInputConnection(control->GetOutputPort());
 * surface->SetLevel(2);
 * @endcode
 *
 * @sa vtkFFDBooleanUnion vtkFFDControlSurface vtkFFDBind
 */

#ifndef vtkFFDAutoControlMesh_h
#define vtkFFDAutoControlMesh_h

#include "SubdivisionFFDControlMeshCGALModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class SUBDIVISIONFFDCONTROLMESHCGAL_EXPORT vtkFFDAutoControlMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkFFDAutoControlMesh* New();
  vtkTypeMacro(vtkFFDAutoControlMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The largest number of vertices of the control mesh. Default is 200. Below 4 is an error.
   */
  vtkSetMacro(TargetVertexCount, vtkIdType);
  vtkGetMacro(TargetVertexCount, vtkIdType);
  ///@}

  ///@{
  /**
   * Alpha of the wrap as a fraction of the object's bounding-box diagonal, 0.001 to 10: gaps
   * and holes narrower than about alpha are closed over. Default is 0.05. Smaller values follow
   * the object more closely but wrap more slowly and may keep handles the target vertex count
   * cannot afford.
   */
  vtkSetClampMacro(RelativeAlpha, double, 0.001, 10.0);
  vtkGetMacro(RelativeAlpha, double);
  ///@}

  ///@{
  /**
   * Distance of the wrap from the object as a fraction of the bounding-box diagonal, 0.0001 to
   * 1. Default is 0.02.
   */
  vtkSetClampMacro(RelativeOffset, double, 0.0001, 1.0);
  vtkGetMacro(RelativeOffset, double);
  ///@}

  ///@{
  /**
   * How many wraps to try, each with twice the alpha of the last, before giving up, 1 to 10.
   * Default is 4.
   */
  vtkSetClampMacro(MaximumAttempts, int, 1, 10);
  vtkGetMacro(MaximumAttempts, int);
  ///@}

  ///@{
  /**
   * When on, retry (doubling alpha) until the wrap is one connected surface, so that separate
   * pieces of the object share one control mesh and move together. When off (default), pieces
   * farther apart than about alpha get control meshes of their own (components of the output).
   * Sparse point clouds need an alpha above their point spacing, or this option.
   */
  vtkSetMacro(SingleComponent, bool);
  vtkGetMacro(SingleComponent, bool);
  vtkBooleanMacro(SingleComponent, bool);
  ///@}

  ///@{
  /**
   * About the last output: the absolute alpha of the wrap kept, the number of wraps computed,
   * the vertex count of the wrap before simplification, the largest distance from an object
   * point to the output surface, the number of object points outside the output's volume.
   */
  vtkGetMacro(AlphaUsed, double);
  vtkGetMacro(NumberOfAttempts, int);
  vtkGetMacro(WrapVertexCount, vtkIdType);
  vtkGetMacro(ObjectDistance, double);
  vtkGetMacro(NumberOfPointsOutside, vtkIdType);
  ///@}

protected:
  vtkFFDAutoControlMesh();
  ~vtkFFDAutoControlMesh() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType TargetVertexCount = 200;
  double RelativeAlpha = 0.05;
  double RelativeOffset = 0.02;
  int MaximumAttempts = 4;
  bool SingleComponent = false;

  double AlphaUsed = 0.0;
  int NumberOfAttempts = 0;
  vtkIdType WrapVertexCount = 0;
  double ObjectDistance = 0.0;
  vtkIdType NumberOfPointsOutside = 0;

private:
  vtkFFDAutoControlMesh(const vtkFFDAutoControlMesh&) = delete;
  void operator=(const vtkFFDAutoControlMesh&) = delete;
};

#endif
