// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDPrimitiveControlMesh
 * @brief   A box, sphere or cylinder control mesh sized to an object's bounds.
 *
 * The simplest control meshes of the paper (section 3.1, figure 4): primitives whose size comes
 * from the bounding box of the object and whose segments the user chooses. They suit global
 * deformations; vtkFFDExtrudeFaces, vtkFFDRevolutionControlMesh and vtkFFDSweepControlMesh
 * follow an object more closely.
 *
 * The optional input (any vtkDataSet or composite data set: the object to deform) gives the
 * bounds, grown on every side by `Margin` times the length of the bounds diagonal. Without an
 * input, `Bounds` is used as given (no margin). An empty input gives an empty output.
 *
 * The output is always a valid control mesh: closed, outward, shared points, every edge in two
 * faces, and its bounds are exactly the target bounds.
 * - Box: an XResolution x YResolution x ZResolution lattice of quads on the six sides
 *   (`Resolution`, default 2 2 2). Euler characteristic 2.
 * - Sphere: a latitude-longitude (UV) sphere about `Axis`: LongitudeResolution quads around
 *   (default 8), LatitudeResolution rows from pole to pole (default 4); the two pole rows are
 *   triangle fans to one pole vertex each, the rest are quads. The points lie on an ellipsoid,
 *   scaled per axis so that the mesh's bounds are the target bounds.
 * - Cylinder: about `Axis`, CircumferentialResolution quads around (default 8) and
 *   AxialResolution rows along (default 2); each end is a fan of triangles to a centre vertex.
 *   Points scaled per axis like the sphere.
 * Quads keep Catmull-Clark regular; Loop splits them by connectivity.
 *
 * Bad settings (a resolution below its minimum, bounds with a negative, zero or non-finite
 * extent) are errors that leave the output empty.
 *
 * Example (Python):
 * @code
 * box = vtkFFDPrimitiveControlMesh()
 * box.SetInputData(obj)           # or box.SetBounds(-1, 1, -1, 1, -1, 1)
 * box.SetShapeToBox()
 * box.SetResolution(3, 3, 2)
 * box.SetMargin(0.05)
 * box.Update()
 * @endcode
 *
 * @sa vtkFFDControlSurface vtkFFDCheckControlMesh vtkFFDExtrudeFaces
 */

#ifndef vtkFFDPrimitiveControlMesh_h
#define vtkFFDPrimitiveControlMesh_h

#include "SubdivisionFFDControlMeshModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class SUBDIVISIONFFDCONTROLMESH_EXPORT vtkFFDPrimitiveControlMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkFFDPrimitiveControlMesh* New();
  vtkTypeMacro(vtkFFDPrimitiveControlMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ShapeType
  {
    BOX = 0,
    SPHERE = 1,
    CYLINDER = 2
  };

  ///@{
  /** The primitive: BOX (default), SPHERE or CYLINDER. */
  vtkSetClampMacro(Shape, int, BOX, CYLINDER);
  vtkGetMacro(Shape, int);
  void SetShapeToBox() { this->SetShape(BOX); }
  void SetShapeToSphere() { this->SetShape(SPHERE); }
  void SetShapeToCylinder() { this->SetShape(CYLINDER); }
  ///@}

  ///@{
  /** Target bounds (xmin, xmax, ymin, ymax, zmin, zmax) when there is no input; default the
   * cube [-1, 1]^3. */
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);
  ///@}

  ///@{
  /** Growth of the input's bounds on every side, relative to their diagonal (default 0.05). */
  vtkSetMacro(Margin, double);
  vtkGetMacro(Margin, double);
  ///@}

  ///@{
  /** Box: quads along x, y and z, each at least 1 (default 2 2 2). */
  vtkSetVector3Macro(Resolution, int);
  vtkGetVector3Macro(Resolution, int);
  ///@}

  ///@{
  /** Sphere: quads around the axis (at least 3, default 8) and rows from pole to pole (at
   * least 2, default 4). */
  vtkSetMacro(LongitudeResolution, int);
  vtkGetMacro(LongitudeResolution, int);
  vtkSetMacro(LatitudeResolution, int);
  vtkGetMacro(LatitudeResolution, int);
  ///@}

  ///@{
  /** Cylinder: quads around the axis (at least 3, default 8) and rows along it (at least 1,
   * default 2). */
  vtkSetMacro(CircumferentialResolution, int);
  vtkGetMacro(CircumferentialResolution, int);
  vtkSetMacro(AxialResolution, int);
  vtkGetMacro(AxialResolution, int);
  ///@}

  ///@{
  /** Axis of the sphere's poles and of the cylinder: 0 = x, 1 = y, 2 = z (default). */
  vtkSetClampMacro(Axis, int, 0, 2);
  vtkGetMacro(Axis, int);
  ///@}

protected:
  vtkFFDPrimitiveControlMesh();
  ~vtkFFDPrimitiveControlMesh() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Shape = BOX;
  double Bounds[6] = { -1.0, 1.0, -1.0, 1.0, -1.0, 1.0 };
  double Margin = 0.05;
  int Resolution[3] = { 2, 2, 2 };
  int LongitudeResolution = 8;
  int LatitudeResolution = 4;
  int CircumferentialResolution = 8;
  int AxialResolution = 2;
  int Axis = 2;

private:
  vtkFFDPrimitiveControlMesh(const vtkFFDPrimitiveControlMesh&) = delete;
  void operator=(const vtkFFDPrimitiveControlMesh&) = delete;
};

#endif
