// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDMoveControlPoints
 * @brief   Move chosen control vertices by a translation, with an optional smooth falloff.
 *
 * The editing step of a free-form deformation: the input is a control mesh (any vtkPolyData),
 * the output the same mesh with some points moved, ready for vtkFFDControlSurface and
 * vtkFFDDeform. Connectivity, every point, cell and field array pass through unchanged; only
 * the point coordinates are new (double precision).
 *
 * The chosen points are the points a selection on the optional second input picks
 * (SetSelectionConnection: ParaView's point selection, copied into the filter's Selection input,
 * or any vtkSelection: ids, a frustum, locations, values, points of selected cells) together
 * with the ids in PointIds. They move by the displacement
 *
 *     D = Translation + (HandlePosition - HandleOrigin).
 *
 * Translation is the plain way, for scripts. HandlePosition and HandleOrigin are for a dragged
 * 3D handle: the handle starts where HandlePosition equals HandleOrigin (D = Translation) and
 * the chosen points follow it by exactly the distance it was dragged. ChosenCenter, the
 * centroid of the chosen points at rest (computed on every update), is where the handle
 * belongs: in ParaView the proxy FFDMoveControlPoints binds HandlePosition to an interactive
 * handle in the render view, and the panel moves HandleOrigin to ChosenCenter and
 * HandlePosition to ChosenCenter + (HandlePosition - HandleOrigin) after an update that chose
 * other points, so the handle sits at the chosen points and nothing jumps; dragging it then
 * deforms the object live. A script does the same by setting both to ChosenCenter.
 *
 * With FalloffRadius r > 0, the other points move too: a point at distance d (Euclidean, rest
 * positions) from the nearest chosen point moves by D * w(d / r), with w(t) = (1 - t^2)^2 for
 * t < 1 and 0 beyond. w is 1 with zero slope at t = 0 and 0 with zero slope at t = 1, so the
 * moved mesh is continuous with a continuous first derivative across the edge of the region
 * (C1). With r = 0 (default) only the chosen points move.
 *
 * Inputs and properties, with defaults:
 * - port 1, Selection (optional, none): a vtkSelection of points or cells of the control mesh,
 *   evaluated on the whole control mesh (its ids are those of the mesh on port 0, piece 0);
 * - PointIds (empty): more control point ids to move (AddPointId, SetPointIds,
 *   RemoveAllPointIds). Repeated ids count once. With no ids and no selection the mesh passes
 *   unchanged.
 * - Translation (0, 0, 0), HandlePosition (0, 0, 0), HandleOrigin (0, 0, 0).
 * - FalloffRadius (0): the radius of the smooth falloff, in the units of the mesh.
 *
 * Errors, each with an empty output: a point id outside 0..N-1 (the id and N are named), a
 * NaN or infinite displacement (which of the three vectors), a negative or NaN FalloffRadius, a
 * selection of other elements than points or cells (rows, edges, ...) or one VTK cannot
 * evaluate (its error is passed on).
 * An empty input gives an empty output and no error.
 *
 * Example (C++; `ids` a vtkSelectionSource of point indices, or list them with AddPointId):
 * @code
 * vtkNew<vtkFFDMoveControlPoints> move;
 * move->SetInputConnection(controlMesh->GetOutputPort());
 * move->SetSelectionConnection(ids->GetOutputPort());
 * move->AddPointId(7);
 * move->SetTranslation(0.0, 0.0, 0.5);
 * move->SetFalloffRadius(1.5);
 * movedSurface->SetInputConnection(move->GetOutputPort()); // a vtkFFDControlSurface
 * @endcode
 *
 * @sa vtkFFDControlSurface vtkFFDDeform
 */

#ifndef vtkFFDMoveControlPoints_h
#define vtkFFDMoveControlPoints_h

#include "SubdivisionFFDFiltersModule.h" // for export macro
#include "vtkNew.h"                      // for vtkNew
#include "vtkPolyDataAlgorithm.h"

#include <vector> // for std::vector

class vtkIdList;
class vtkSelection;

class SUBDIVISIONFFDFILTERS_EXPORT vtkFFDMoveControlPoints : public vtkPolyDataAlgorithm
{
public:
  static vtkFFDMoveControlPoints* New();
  vtkTypeMacro(vtkFFDMoveControlPoints, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The ids of the control points to move (default: none). SetPointIds copies the list.
   * GetPointIds returns the filter's own list: call Modified() after changing it directly.
   */
  void AddPointId(vtkIdType id);
  void SetPointIds(vtkIdList* ids);
  void RemoveAllPointIds();
  vtkIdList* GetPointIds();
  vtkIdType GetNumberOfPointIds();
  ///@}

  ///@{
  /**
   * Port 1 (optional): a selection of the control points to move, added to PointIds.
   */
  void SetSelectionConnection(vtkAlgorithmOutput* output);
  void SetSelectionData(vtkSelection* selection);
  ///@}

  ///@{
  /**
   * The translation of the chosen points (default 0, 0, 0).
   */
  vtkSetVector3Macro(Translation, double);
  vtkGetVector3Macro(Translation, double);
  ///@}

  ///@{
  /**
   * A dragged handle (defaults 0, 0, 0 both): the chosen points move by HandlePosition -
   * HandleOrigin in addition to Translation. Set both to where the handle starts.
   */
  vtkSetVector3Macro(HandlePosition, double);
  vtkGetVector3Macro(HandlePosition, double);
  vtkSetVector3Macro(HandleOrigin, double);
  vtkGetVector3Macro(HandleOrigin, double);
  ///@}

  ///@{
  /**
   * Radius of the smooth falloff around the chosen points (default 0: only they move).
   * Negative or NaN values are reported as errors when the filter runs.
   */
  vtkSetMacro(FalloffRadius, double);
  vtkGetMacro(FalloffRadius, double);
  ///@}

  /**
   * The displacement of the chosen points: Translation + HandlePosition - HandleOrigin.
   */
  void GetDisplacement(double displacement[3]);

  /**
   * The centroid of the chosen points at rest (repeated ids once), as of the last update;
   * (0, 0, 0) before the first update or without chosen points.
   */
  vtkGetVector3Macro(ChosenCenter, double);

  /**
   * How many points were chosen (selected or listed, each once) in the last update.
   */
  vtkGetMacro(NumberOfChosenPoints, vtkIdType);

  /**
   * The falloff weight w(t) = (1 - t^2)^2 for 0 <= t < 1, 0 for t >= 1.
   */
  static double FalloffWeight(double t);

protected:
  vtkFFDMoveControlPoints();
  ~vtkFFDMoveControlPoints() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /** Whether the vectors are finite and FalloffRadius a finite number, 0 or more (else an
   * error). */
  bool CheckSettings();
  /**
   * Mark the chosen points of `input` in `chosen` (the selected ones, then PointIds) and list
   * them, each once, in `ids`. False, with an error, for a bad selection or an id out of range.
   */
  bool ChoosePoints(vtkPolyData* input, vtkSelection* selection, std::vector<char>& chosen,
    std::vector<vtkIdType>& ids);
  /** Move the chosen points of `xyz` and, within FalloffRadius of them, their neighbours. */
  void MovePoints(double* xyz, vtkIdType n, const std::vector<char>& chosen,
    const std::vector<vtkIdType>& ids, const double displacement[3]);

  vtkNew<vtkIdList> PointIds;
  double Translation[3] = { 0.0, 0.0, 0.0 };
  double HandlePosition[3] = { 0.0, 0.0, 0.0 };
  double HandleOrigin[3] = { 0.0, 0.0, 0.0 };
  double FalloffRadius = 0.0;
  double ChosenCenter[3] = { 0.0, 0.0, 0.0 };
  vtkIdType NumberOfChosenPoints = 0;

private:
  vtkFFDMoveControlPoints(const vtkFFDMoveControlPoints&) = delete;
  void operator=(const vtkFFDMoveControlPoints&) = delete;
};

#endif
