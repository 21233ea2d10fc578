// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDPipelineRequests
 * @brief   Time and piece requests of the filters with several inputs (private helper).
 *
 * vtkFFDBind and vtkFFDDeform (through vtkFFDSurfaceInputAlgorithm) and vtkFFDFreeFormDeformation
 * take the object on port 0 and control data (a surface, control meshes) on the other ports.
 * They answer the pipeline's requests alike:
 * - information: the output's TIME_STEPS and TIME_RANGE are the union of every input's, so a
 *   static object driven by a time-varying control mesh is itself time-varying;
 * - update extent: every port but 0 asks for the whole data (piece 0 of 1, no ghost levels),
 *   so under MPI every rank works against the same, complete control data; the time asked of
 *   the output is asked of every input;
 * - data: the output holds the DATA_TIME_STEP of the first input that has one.
 */

#ifndef vtkFFDPipelineRequests_h
#define vtkFFDPipelineRequests_h

class vtkInformationVector;

namespace vtkFFDPipelineRequests
{
/** Set the output's TIME_STEPS and TIME_RANGE to the union of the `ports` inputs'. */
void UnionOfInputTimes(
  vtkInformationVector** inputVector, int ports, vtkInformationVector* outputVector);

/** Ask ports 1 .. ports-1 for their whole data, and every port for the output's time. */
void RequestWholeControlData(
  vtkInformationVector** inputVector, int ports, vtkInformationVector* outputVector);

/** Copy the DATA_TIME_STEP of the first of the `ports` inputs that has one to the output. */
void CopyInputDataTime(
  vtkInformationVector** inputVector, int ports, vtkInformationVector* outputVector);
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDPipelineRequests.h
