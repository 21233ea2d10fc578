// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDAdaptiveRefine
 * @brief   Deform a bound object and refine it where the deformation is finer than its mesh.
 *
 * The paper's second open problem (section 5): a multiresolution edit can sculpt detail finer
 * than the object's own mesh, and a coarse object then shows a few moved vertices and flat
 * facets. vtkFFDAdaptiveRefine is vtkFFDDeform with resampling: it moves the object with the
 * surface of the moved control mesh and splits the object's triangles, polygons and lines
 * where the deformation bends them more than a tolerance, so the output follows the deformed
 * shape without subdividing the whole object.
 *
 * Ports: 0, the bound object (the output of vtkFFDBind, or a file saved from it: the binding
 * arrays and `FFDSignature`); 1 (SetSurfaceConnection), the surface of the moved control mesh,
 * as for vtkFFDDeform; 2 (SetRestSurfaceConnection), the surface the object was bound to (the
 * surface vtkFFDBind had on its port 1), which new points are bound to. Output: the deformed,
 * refined object, of the input's type (vtkPolyData or vtkUnstructuredGrid cells are refined;
 * other point sets are only deformed).
 *
 * The rule: an edge (a, b) is split where the deformed position of its rest midpoint is
 * farther than `Tolerance` times the diagonal of the object's bounds from the midpoint of its
 * deformed ends, recursively, until no edge is, or up to `MaximumLevel` splits of an input edge.
 * A triangle is also split where the deformed position of its rest centroid is that far from
 * the centroid of its deformed corners: inside a triangle whose edge midpoints each pass, a bend
 * can stray up to 4/3 of the tolerance at the centroid.
 * A triangle is split 1-to-4 at its edge midpoints; a polygon is first split into a fan from
 * its first corner (by connectivity, as everywhere in SubdivisionFFD); a line or polyline gets
 * the midpoints of its segments. Splits are conforming: an edge's midpoint is one point for
 * every cell that shares the edge, a neighbour that is not refined gets it too (a triangle
 * with split edges is written as 2, 3 or 4 triangles, a polygon with the point in its
 * boundary, a line as a polyline), no edge of a leaf triangle is split twice, and every new
 * cell keeps its parent's orientation. So no crack, no T-junction, no non-manifold edge is made.
 *
 * New points are bound like every other point: at their rest position (the mean of the rest
 * positions of their edge's ends), by a vtkFFDBind on the rest surface with the object's rule
 * (nearest, or blended with the object's MaximumAnchors and the BlendWidth vtkFFDBind stored in
 * the field data as `FFDBlendWidth`), which writes the same binding arrays. The output carries
 * them, the interpolated point arrays (the mean of the two ends), each new cell's parent's cell
 * arrays and the object's field data, so it can be saved and deformed later by vtkFFDDeform
 * with its new points. Identity, rigid motions and parts of the object the edit leaves alone
 * have a deformed midpoint at the midpoint of the deformed ends (to rounding): nothing is
 * refined there.
 *
 * Refinement is kept between updates: after another edit of the control mesh, the filter
 * starts from the cells it wrote last and refines further only where the new deformation
 * needs it; points bound once are never bound again (NumberOfBoundPoints counts the bindings).
 * With `Coarsen` on, each update starts from the input's cells instead (the kept bindings are
 * reused), so the output is refined exactly where the current deformation needs it and never
 * below the input mesh. A new input object or rest surface starts everything anew.
 *
 * Cells other than triangles, polygons (quads included) and lines pass through unchanged:
 * triangle strips, 3D cells, cells with a repeated point; a warning says how many of each
 * kind, and their edges are never split (no crack against them). Vertex cells pass through
 * silently: they have no edge.
 *
 * Properties (defaults): `Tolerance` (1e-3, a fraction of the diagonal of the object's bounds
 * at rest, > 0), `MaximumLevel` (4, 0 to 10: the most times an input edge is halved),
 * `Coarsen` (off). A bad Tolerance or MaximumLevel, a rest surface whose `FFDSignature`
 * differs from the object's, an object cell whose point ids are out of range, object points
 * with NaN or infinite coordinates and a stored `FFDBlendWidth` that is not one finite number
 * (0 or more) are errors with an empty output, as are the errors of
 * vtkFFDDeform (the binding arrays, the moved surface) and of vtkFFDBind (the rest surface).
 *
 * Example (`bind` the vtkFFDBind of the object, `surface` its vtkFFDControlSurface, `moved`
 * the vtkFFDControlSurface of the moved control mesh):
 *
 * @code
 * vtkNew< vtkFFDAdaptiveRefine > refine;
 * refine->SetInputConnection(bind->GetOutputPort());
 * refine->SetSurfaceConnection(moved->GetOutputPort());
 * refine->SetRestSurfaceConnection(surface->GetOutputPort());
 * refine->SetTolerance(1e-3);
 * refine->Update(); // the deformed object, refined where the edit bends it
 * @endcode
 *
 * @sa vtkFFDDeform vtkFFDBind vtkFFDControlSurface
 */

#ifndef vtkFFDAdaptiveRefine_h
#define vtkFFDAdaptiveRefine_h

#include "SubdivisionFFDFiltersModule.h" // for export macro
#include "vtkFFDSurfaceInputAlgorithm.h"

#include <memory> // for std::unique_ptr

class SUBDIVISIONFFDFILTERS_EXPORT vtkFFDAdaptiveRefine : public vtkFFDSurfaceInputAlgorithm
{
public:
  static vtkFFDAdaptiveRefine* New();
  vtkTypeMacro(vtkFFDAdaptiveRefine, vtkFFDSurfaceInputAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The surface the object was bound to (port 2): the output of the vtkFFDControlSurface on
   * the rest control mesh, the one vtkFFDBind had on its port 1. New points are bound to it.
   */
  void SetRestSurfaceConnection(vtkAlgorithmOutput* output);
  void SetRestSurfaceData(vtkPolyData* surface);
  ///@}

  ///@{
  /**
   * How far the deformed midpoint of an edge may lie from the midpoint of its deformed ends,
   * as a fraction of the diagonal of the object's bounds at rest. Must be positive and finite
   * (an error otherwise). Default 1e-3.
   */
  vtkSetMacro(Tolerance, double);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * The most times an input edge is halved, 0 (no refinement) to 10 (an error otherwise): a
   * triangle becomes at most 4^MaximumLevel triangles. Default 4.
   */
  vtkSetMacro(MaximumLevel, int);
  vtkGetMacro(MaximumLevel, int);
  ///@}

  ///@{
  /**
   * When on, every update refines the input's cells anew, so regions an earlier edit refined
   * and the current one leaves flat go back to the input mesh (bindings are kept and reused).
   * Off (default): refinement is only ever added, the output of an edit keeps every point of
   * the one before.
   */
  vtkSetMacro(Coarsen, bool);
  vtkGetMacro(Coarsen, bool);
  vtkBooleanMacro(Coarsen, bool);
  ///@}

  /**
   * How many new points this filter has bound since its input object or rest surface last
   * changed. Tests use it to show that a later edit binds only the points it adds.
   */
  vtkGetMacro(NumberOfBoundPoints, vtkIdType);

protected:
  vtkFFDAdaptiveRefine();
  ~vtkFFDAdaptiveRefine() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int ComputeInputUpdateExtent(
    vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Tolerance = 1e-3;
  int MaximumLevel = 4;
  bool Coarsen = false;
  vtkIdType NumberOfBoundPoints = 0;

private:
  vtkFFDAdaptiveRefine(const vtkFFDAdaptiveRefine&) = delete;
  void operator=(const vtkFFDAdaptiveRefine&) = delete;

  bool CheckSettings();
  bool CheckInputs(vtkPointSet* object, vtkPolyData* restSurface);
  bool PrepareCells(vtkPointSet* object, vtkPolyData* restSurface);
  bool DeformKnownPoints(vtkPointSet* object, vtkPolyData* movedSurface);
  bool BindPendingPoints(vtkPolyData* restSurface, vtkPolyData* movedSurface);
  bool Refine(vtkPointSet* object, vtkPolyData* restSurface, vtkPolyData* movedSurface);
  void WriteOutput(vtkPointSet* object, vtkPointSet* output);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
