// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDFreeFormDeformation
 * @brief   The whole free-form deformation in one filter: object, control mesh, moved mesh.
 *
 * The one-step form of the pipeline
 *
 *     control mesh       -> vtkFFDControlSurface -> vtkFFDBind (object)
 *     moved control mesh -> vtkFFDControlSurface -> vtkFFDDeform
 *
 * for users who want the deformed object and nothing in between: port 0 is the object (any
 * vtkPointSet), port 1 the control mesh it is bound to (SetControlMeshConnection), port 2 the
 * same mesh with moved points (SetMovedControlMeshConnection, e.g. vtkFFDMoveControlPoints'
 * output). Scheme, Level and Limit are set once and apply to both control surfaces, so the two
 * can never disagree. The output is the object with the moved points: its cells, point, cell
 * and field arrays pass through unchanged, and none of the binding arrays is added (use the
 * three filters to keep or save a binding). BindingMode and the settings of the blended and
 * volume modes go to the owned vtkFFDBind.
 *
 * The filter owns the four filters of the pipeline and runs them internally. The binding is
 * kept while the object, the control mesh and the settings are unchanged: moving the control
 * points (a new port-2 input) re-runs only the moved control surface and the deformation, and
 * the result equals the three filters' bitwise. NumberOfBindings counts the bindings made.
 * Under MPI the object may be split across ranks; ports 1 and 2 ask for the whole control
 * meshes (piece 0 of 1) on every rank. Time steps of the three inputs are merged, as in
 * vtkFFDBind and vtkFFDDeform.
 *
 * Errors, each with an empty output: Limit with Doo-Sabin or Modified Butterfly; a moved control
 * mesh with another number of points than the control mesh (both counts are given) or other
 * faces (both signatures are given); every error of the owned filters (a control mesh that is
 * not a valid control mesh, NaN coordinates in the object or a control mesh, a level too big
 * for memory, ...), reported by this filter with the input it concerns ("the Control Mesh:
 * ...", "the Object: ...", "the Moved Control Mesh: ..."). Warnings of the owned filters
 * (lines in a control mesh, faces flipped) are passed on the same way. An empty object gives
 * an empty output and no error.
 *
 * Example (C++; in ParaView the proxy FFDFreeFormDeformation, in Python the same class):
 * @code
 * vtkNew<vtkFFDMoveControlPoints> move;   // the edit: two control points lifted
 * move->SetInputConnection(control->GetOutputPort());
 * move->AddPointId(2);
 * move->AddPointId(6);
 * move->SetTranslation(0.0, 0.3, 0.0);
 * vtkNew<vtkFFDFreeFormDeformation> ffd;
 * ffd->SetInputConnection(object->GetOutputPort());
 * ffd->SetControlMeshConnection(control->GetOutputPort());
 * ffd->SetMovedControlMeshConnection(move->GetOutputPort());
 * ffd->SetSchemeToCatmullClark();
 * ffd->Update();                           // bind and deform; later edits only deform
 * @endcode
 *
 * @sa vtkFFDControlSurface vtkFFDBind vtkFFDDeform vtkFFDMoveControlPoints
 */

#ifndef vtkFFDFreeFormDeformation_h
#define vtkFFDFreeFormDeformation_h

#include "SubdivisionFFDFiltersModule.h" // for export macro
#include "vtkFFDBind.h"                  // for the binding modes
#include "vtkFFDControlSurface.h"        // for the scheme values
#include "vtkPointSetAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkPolyData;

class SUBDIVISIONFFDFILTERS_EXPORT vtkFFDFreeFormDeformation : public vtkPointSetAlgorithm
{
public:
  static vtkFFDFreeFormDeformation* New();
  vtkTypeMacro(vtkFFDFreeFormDeformation, vtkPointSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Port 1: the control mesh the object is bound to (a vtkPolyData of polygons).
   */
  void SetControlMeshConnection(vtkAlgorithmOutput* output);
  void SetControlMeshData(vtkPolyData* controlMesh);
  ///@}

  ///@{
  /**
   * Port 2: the moved control mesh, the control mesh with the same faces and moved points.
   */
  void SetMovedControlMeshConnection(vtkAlgorithmOutput* output);
  void SetMovedControlMeshData(vtkPolyData* movedControlMesh);
  ///@}

  ///@{
  /**
   * The subdivision scheme of both control surfaces: vtkFFDControlSurface::LOOP (default),
   * CATMULL_CLARK, DOO_SABIN or MODIFIED_BUTTERFLY.
   */
  vtkSetClampMacro(
    Scheme, int, vtkFFDControlSurface::LOOP, vtkFFDControlSurface::MODIFIED_BUTTERFLY);
  vtkGetMacro(Scheme, int);
  void SetSchemeToLoop() { this->SetScheme(vtkFFDControlSurface::LOOP); }
  void SetSchemeToCatmullClark() { this->SetScheme(vtkFFDControlSurface::CATMULL_CLARK); }
  void SetSchemeToDooSabin() { this->SetScheme(vtkFFDControlSurface::DOO_SABIN); }
  void SetSchemeToModifiedButterfly() { this->SetScheme(vtkFFDControlSurface::MODIFIED_BUTTERFLY); }
  ///@}

  ///@{
  /**
   * The subdivision level of both control surfaces, 0 to 10 (default 3).
   */
  vtkSetClampMacro(Level, int, 0, 10);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /**
   * Exact limit positions and normals for both control surfaces (default off; Loop and
   * Catmull-Clark only, see vtkFFDControlSurface).
   */
  vtkSetMacro(Limit, bool);
  vtkGetMacro(Limit, bool);
  vtkBooleanMacro(Limit, bool);
  ///@}

  ///@{
  /**
   * How the object is bound (vtkFFDBind::VOLUME, the default, NEAREST or BLENDED) and the
   * settings of those modes; see vtkFFDBind. Changing one binds the object again.
   */
  vtkSetClampMacro(BindingMode, int, vtkFFDBind::NEAREST, vtkFFDBind::VOLUME);
  vtkGetMacro(BindingMode, int);
  vtkSetClampMacro(BlendWidth, double, 0.0, 100.0);
  vtkGetMacro(BlendWidth, double);
  vtkSetClampMacro(MaximumAnchors, int, 1, 64);
  vtkGetMacro(MaximumAnchors, int);
  vtkSetClampMacro(VolumeResolution, int, 8, 512);
  vtkGetMacro(VolumeResolution, int);
  vtkSetClampMacro(VolumeBand, double, 0.5, 16.0);
  vtkGetMacro(VolumeBand, double);
  ///@}

  /**
   * How many times the owned vtkFFDBind has bound the object. Moving only the control points
   * of port 2 leaves it unchanged.
   */
  vtkIdType GetNumberOfBindings();

protected:
  vtkFFDFreeFormDeformation();
  ~vtkFFDFreeFormDeformation() override;

  vtkExecutive* CreateDefaultExecutive() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int ExecuteInformation(
    vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*) override;
  int ComputeInputUpdateExtent(
    vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*) override;
  int ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Scheme = vtkFFDControlSurface::LOOP;
  int Level = 3;
  bool Limit = false;
  int BindingMode = vtkFFDBind::VOLUME;
  double BlendWidth = 2.0;
  int MaximumAnchors = 24;
  int VolumeResolution = 40;
  double VolumeBand = 1.5;

private:
  vtkFFDFreeFormDeformation(const vtkFFDFreeFormDeformation&) = delete;
  void operator=(const vtkFFDFreeFormDeformation&) = delete;

  void ConfigureOwnedFilters();
  bool CheckSettings();
  bool CheckMovedPointCount(vtkPolyData* control, vtkPolyData* moved);
  bool RunOwnedFilter(vtkAlgorithm* filter);
  bool RunOwnedPipeline();

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
