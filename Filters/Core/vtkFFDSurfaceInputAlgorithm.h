// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDSurfaceInputAlgorithm
 * @brief   A point-set filter with a control surface on its second input (port 1).
 *
 * The common base of vtkFFDBind and vtkFFDDeform: port 0 is any vtkPointSet (the object), port 1
 * the vtkPolyData output of vtkFFDControlSurface, set with SetSurfaceConnection (the VTK way of
 * vtkProbeFilter's SetSourceConnection). Whatever piece of the object a process works on, the
 * surface port asks for the whole surface (piece 0 of 1, no ghost levels), so under MPI every
 * rank binds and deforms its points against the same, complete surface.
 *
 * Time: either input may vary in time (a control mesh read as a file series, an animated
 * source). The output reports the union of both inputs' TIME_STEPS and TIME_RANGE, so a
 * deformation driven by a time-varying control mesh of a static object is itself time-varying
 * and ParaView's animation plays it. The requested UPDATE_TIME_STEP goes upstream on both
 * ports, and the output's DATA_TIME_STEP is the one of whichever input has one (port 0 first).
 *
 * It is abstract: use vtkFFDBind or vtkFFDDeform. Inputs, not properties, are its interface:
 * - port 0 (`SetInputConnection`, `SetInputData`; ParaView's `Input`): the object, any
 *   vtkPointSet (vtkPolyData, vtkUnstructuredGrid, vtkStructuredGrid, vtkPointSet, ...);
 *   vtkImageData and vtkRectilinearGrid are not point sets (cast them first);
 * - port 1 (`SetSurfaceConnection`, `SetSurfaceData`; ParaView's `Surface`): the triangulated
 *   output of vtkFFDControlSurface, with its `Normals` and field data. No default: both ports
 *   are required.
 *
 * Example:
 *
 * @code
 * vtkNew< vtkFFDBind > bind;                                // a vtkFFDSurfaceInputAlgorithm
 * bind->SetInputConnection(reader->GetOutputPort());        // port 0: the object
 * bind->SetSurfaceConnection(surface->GetOutputPort());     // port 1: a vtkFFDControlSurface
 * @endcode
 *
 * @sa vtkFFDBind vtkFFDDeform vtkFFDControlSurface
 */

#ifndef vtkFFDSurfaceInputAlgorithm_h
#define vtkFFDSurfaceInputAlgorithm_h

#include "SubdivisionFFDFiltersModule.h" // for export macro
#include "vtkPointSetAlgorithm.h"

class vtkPolyData;

class SUBDIVISIONFFDFILTERS_EXPORT vtkFFDSurfaceInputAlgorithm : public vtkPointSetAlgorithm
{
public:
  vtkAbstractTypeMacro(vtkFFDSurfaceInputAlgorithm, vtkPointSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The control surface (output of vtkFFDControlSurface) on port 1.
   */
  void SetSurfaceConnection(vtkAlgorithmOutput* output);
  void SetSurfaceData(vtkPolyData* surface);
  ///@}

protected:
  vtkFFDSurfaceInputAlgorithm();
  ~vtkFFDSurfaceInputAlgorithm() override = default;

  /** A vtkFFDEmptyOnFailurePipeline: a failed update empties the outputs. */
  vtkExecutive* CreateDefaultExecutive() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int ExecuteInformation(
    vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*) override;
  int ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int ComputeInputUpdateExtent(
    vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*) override;

private:
  vtkFFDSurfaceInputAlgorithm(const vtkFFDSurfaceInputAlgorithm&) = delete;
  void operator=(const vtkFFDSurfaceInputAlgorithm&) = delete;
};

#endif
