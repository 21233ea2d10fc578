// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDSweepControlMesh
 * @brief   A control mesh made by sweeping a closed planar profile along a path.
 *
 * The sweeping mesh of the paper (section 3.1; the teapot handle of figure 8): a closed, planar
 * profile polyline (input port 0) is carried along a path polyline (input port 1, see
 * SetPathConnection) by rotation-minimizing frames, and consecutive copies are joined by quads.
 *
 * Frames: the tangent at a path point bisects the directions of its two segments (the segment
 * direction at an open end). The normal is carried from point to point by the double reflection
 * method of Wang, Juttler, Zheng and Liu (ACM Transactions on Graphics 27(1), 2008): reflect
 * the frame in the plane bisecting the segment, then in the plane that takes the reflected
 * tangent to the next tangent. It does not twist about the tangent, unlike the Frenet frame,
 * which spins with the torsion and flips at inflections. On a closed path the frame that comes
 * back to the start differs from the first by a rotation about the tangent; that residual angle
 * is spread over the path in proportion to arc length, so the ring closes without a jump.
 *
 * Placement: the profile's plane (through its vertex centroid, normal by Newell's formula) is
 * turned by the smallest rotation onto the plane normal to the path's first tangent, the
 * centroid on the first path point; each later copy keeps its coordinates in the moving frame.
 * A profile drawn at the start of the path, across it, thus keeps its orientation there.
 *
 * `Capping` (default on) closes an open path's ends with fans of triangles from the profile's
 * copy to its centre (on the path's end point): a closed mesh of Euler characteristic 2. A
 * closed path gives a closed ring (Euler characteristic 0) and ignores Capping. Faces are
 * oriented outward; points are shared.
 *
 * Output port 1 holds the path with the frames as point arrays `Tangent`, `Normal` and
 * `Binormal` (unit vectors, Binormal = Tangent x Normal): the frames the profile was placed in.
 * ComputeRotationMinimizingFrames() gives the same frames for any points.
 *
 * Errors (empty output): a profile or path that is not one polyline, a profile that is open,
 * has fewer than 3 points or is not planar (a point farther than PlanarityTolerance times its
 * size from its plane), a cap fan that would fold (the profile is not star-shaped about its
 * centre), a path with fewer than 2 points (3 when closed) or that turns back on itself,
 * non-finite coordinates, consecutive points that coincide.
 *
 * Example (Python):
 * @code
 * sweep = vtkFFDSweepControlMesh()
 * sweep.SetInputData(profile)      # a closed polyline, e.g. a circle of 8 points
 * sweep.SetPathData(path)          # a polyline, e.g. the arc of a teapot handle
 * sweep.CappingOn()
 * sweep.Update()
 * frames = sweep.GetOutput(1)      # the path with Tangent, Normal, Binormal
 * @endcode
 *
 * @sa vtkFFDRevolutionControlMesh vtkTubeFilter vtkFFDCheckControlMesh
 */

#ifndef vtkFFDSweepControlMesh_h
#define vtkFFDSweepControlMesh_h

#include "SubdivisionFFDControlMeshModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkDoubleArray;
class vtkPoints;

class SUBDIVISIONFFDCONTROLMESH_EXPORT vtkFFDSweepControlMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkFFDSweepControlMesh* New();
  vtkTypeMacro(vtkFFDSweepControlMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The path (input port 1): a polyline, open or closed. */
  void SetPathConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetPathData(vtkDataObject* path) { this->SetInputData(1, path); }
  ///@}

  ///@{
  /** Close the ends of an open path with fans of triangles (default on). */
  vtkSetMacro(Capping, bool);
  vtkGetMacro(Capping, bool);
  vtkBooleanMacro(Capping, bool);
  ///@}

  ///@{
  /** Largest distance of a profile point from the profile's plane, relative to the profile's
   * size, the largest distance between two of its points (default 1e-3). */
  vtkSetMacro(PlanarityTolerance, double);
  vtkGetMacro(PlanarityTolerance, double);
  ///@}

  /**
   * Rotation-minimizing frames along the polyline through `path` (closed: the last point joins
   * the first), by double reflection, with the closing twist of a closed path spread over it as
   * in the filter. The first normal is `initialNormal` made perpendicular to the first tangent
   * (any perpendicular when it is zero or along the tangent). Fills the three arrays with one
   * unit 3-vector per point. Returns false when the path has fewer than 2 points (3 closed),
   * coincident consecutive points, or turns back on itself.
   */
  static bool ComputeRotationMinimizingFrames(vtkPoints* path, bool closed,
    const double initialNormal[3], vtkDoubleArray* tangents, vtkDoubleArray* normals,
    vtkDoubleArray* binormals);

protected:
  vtkFFDSweepControlMesh();
  ~vtkFFDSweepControlMesh() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool Capping = true;
  double PlanarityTolerance = 1e-3;

private:
  vtkFFDSweepControlMesh(const vtkFFDSweepControlMesh&) = delete;
  void operator=(const vtkFFDSweepControlMesh&) = delete;
};

#endif
