// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDRevolutionControlMesh
 * @brief   A control mesh made by revolving a generatrix polyline about an axis.
 *
 * The revolution mesh of the paper (section 3.1, figure 5a; the teapot body and lid of figure
 * 8): the input's polyline (the generatrix) is copied `Resolution` times about the axis through
 * `AxisPoint` along `AxisDirection`, and consecutive copies are joined by quads.
 *
 * - An end of the generatrix within `PoleTolerance` (relative to the generatrix's bounds
 *   diagonal) of the axis is a pole: it becomes one vertex on the axis, joined to the next ring
 *   by a fan of triangles. Both ends on the axis give a closed, sphere-like mesh (Euler
 *   characteristic 2).
 * - Ends away from the axis leave boundary circles: an open tube, or a cup with one pole.
 * - A closed generatrix (its last point id repeats the first, or its last point lies on the
 *   first) gives a closed ring, torus-like (Euler characteristic 0).
 * - `Angle` below 360 degrees revolves only that far, in Resolution steps, leaving the two cut
 *   sides open.
 *
 * Faces are oriented outward: by enclosed volume when the result is closed, else away from the
 * axis. Points are shared; the generatrix need not be planar (each point turns about the axis).
 * Several line cells are joined into one polyline first.
 *
 * Errors (empty output): no polyline or several, fewer than 2 points, non-finite coordinates,
 * a zero or non-finite axis direction, Resolution below 1 (below 3 for a full turn), Angle
 * outside (0, 360], an interior generatrix point (or any point of a closed one) on the axis,
 * consecutive points on the same circle about the axis, both ends at the same pole.
 *
 * Example (Python):
 * @code
 * revolve = vtkFFDRevolutionControlMesh()
 * revolve.SetInputData(generatrix)   # one polyline, ends on the z axis for a closed mesh
 * revolve.SetAxisPoint(0, 0, 0)
 * revolve.SetAxisDirection(0, 0, 1)
 * revolve.SetResolution(8)
 * revolve.Update()
 * @endcode
 *
 * @sa vtkRotationalExtrusionFilter vtkFFDSweepControlMesh vtkFFDCheckControlMesh
 */

#ifndef vtkFFDRevolutionControlMesh_h
#define vtkFFDRevolutionControlMesh_h

#include "SubdivisionFFDControlMeshModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class SUBDIVISIONFFDCONTROLMESH_EXPORT vtkFFDRevolutionControlMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkFFDRevolutionControlMesh* New();
  vtkTypeMacro(vtkFFDRevolutionControlMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** A point of the axis (default the origin) and its direction (default +z). */
  vtkSetVector3Macro(AxisPoint, double);
  vtkGetVector3Macro(AxisPoint, double);
  vtkSetVector3Macro(AxisDirection, double);
  vtkGetVector3Macro(AxisDirection, double);
  ///@}

  ///@{
  /** Number of sections (copies of the generatrix joined by faces), default 8. */
  vtkSetMacro(Resolution, int);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /** Angle of revolution in degrees, in (0, 360] (default 360: a full turn). */
  vtkSetMacro(Angle, double);
  vtkGetMacro(Angle, double);
  ///@}

  ///@{
  /** Distance from the axis, relative to the generatrix's bounds diagonal, within which an end
   * point is a pole (default 1e-3). */
  vtkSetMacro(PoleTolerance, double);
  vtkGetMacro(PoleTolerance, double);
  ///@}

protected:
  vtkFFDRevolutionControlMesh() = default;
  ~vtkFFDRevolutionControlMesh() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double AxisPoint[3] = { 0.0, 0.0, 0.0 };
  double AxisDirection[3] = { 0.0, 0.0, 1.0 };
  int Resolution = 8;
  double Angle = 360.0;
  double PoleTolerance = 1e-3;

private:
  vtkFFDRevolutionControlMesh(const vtkFFDRevolutionControlMesh&) = delete;
  void operator=(const vtkFFDRevolutionControlMesh&) = delete;
};

#endif
