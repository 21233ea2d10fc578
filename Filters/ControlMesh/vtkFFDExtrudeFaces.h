// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDExtrudeFaces
 * @brief   Extrudes chosen faces of a control mesh, adding side faces so it stays manifold.
 *
 * Face extrusion of the paper (section 3.1, figure 7; the teapot spout of figure 8): the chosen
 * faces move along their normal or a given direction, and every edge on the border of the
 * chosen region grows a wall of `NumberOfSegments` quads joining the old position to the new
 * one, so a control mesh can reach into a part of the object (an arm, a spout).
 *
 * Faces are chosen by cell id (AddFaceId, SetFaceIds) and/or by a cell array
 * (SelectionArrayName: faces where its first component is non-zero). Ids are cell ids of the
 * input; the input must be a valid control mesh (see vtkFFDCheckControlMesh).
 *
 * Motion (`Distance`, default 0.5, may be negative):
 * - DirectionMode NORMAL (default): each vertex moves along the average of the area-weighted
 *   normals of the chosen faces around it; faces that touch only at a vertex are separate
 *   regions, each with its own copy of that vertex.
 * - DirectionMode DIRECTION: every vertex moves along `Direction` (normalized).
 * Vertices inside the region just move (their point ids stay); vertices on its border are
 * copied once per segment (new points after the input's). Point data is copied to the new
 * points, cell data of a chosen face to its side walls. The output holds the input's polygons
 * (in input order, so face ids keep their meaning when the input holds only polygons) and then
 * the side quads; vertex and line cells are dropped.
 *
 * Errors (empty output): a face id out of range or not a polygon, a missing selection array,
 * an input that is not a valid control mesh, a zero or non-finite Distance or Direction,
 * NumberOfSegments below 1, normals that cancel at a vertex, or side faces that would be
 * degenerate (a direction along a border edge). No chosen face passes the polygons through.
 *
 * Example (Python):
 * @code
 * extrude = vtkFFDExtrudeFaces()
 * extrude.SetInputConnection(sphere_control.GetOutputPort())
 * extrude.AddFaceId(5)
 * extrude.SetDistance(0.4)
 * extrude.SetNumberOfSegments(2)
 * extrude.Update()
 * @endcode
 *
 * @sa vtkLinearExtrusionFilter vtkFFDPrimitiveControlMesh vtkFFDCheckControlMesh
 */

#ifndef vtkFFDExtrudeFaces_h
#define vtkFFDExtrudeFaces_h

#include "SubdivisionFFDControlMeshModule.h" // for export macro
#include "vtkNew.h"                          // for vtkNew
#include "vtkPolyDataAlgorithm.h"

class vtkIdList;

class SUBDIVISIONFFDCONTROLMESH_EXPORT vtkFFDExtrudeFaces : public vtkPolyDataAlgorithm
{
public:
  static vtkFFDExtrudeFaces* New();
  vtkTypeMacro(vtkFFDExtrudeFaces, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Cell ids of the faces to extrude (none by default). */
  void AddFaceId(vtkIdType id);
  void SetFaceIds(vtkIdList* ids);
  void RemoveAllFaceIds();
  vtkIdList* GetFaceIds() { return this->FaceIds; }
  ///@}

  ///@{
  /** A cell array choosing faces where it is non-zero (default none). */
  vtkSetStringMacro(SelectionArrayName);
  vtkGetStringMacro(SelectionArrayName);
  ///@}

  enum DirectionModes
  {
    NORMAL = 0,
    DIRECTION = 1
  };

  ///@{
  /** NORMAL (default): along the averaged normals of the region; DIRECTION: along Direction. */
  vtkSetClampMacro(DirectionMode, int, NORMAL, DIRECTION);
  vtkGetMacro(DirectionMode, int);
  void SetDirectionModeToNormal() { this->SetDirectionMode(NORMAL); }
  void SetDirectionModeToDirection() { this->SetDirectionMode(DIRECTION); }
  ///@}

  ///@{
  /** The direction of DIRECTION mode (default +z), normalized before use. */
  vtkSetVector3Macro(Direction, double);
  vtkGetVector3Macro(Direction, double);
  ///@}

  ///@{
  /** How far the faces move (default 0.5; negative goes the other way). */
  vtkSetMacro(Distance, double);
  vtkGetMacro(Distance, double);
  ///@}

  ///@{
  /** Quads across each side wall (default 1). */
  vtkSetMacro(NumberOfSegments, int);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkFFDExtrudeFaces();
  ~vtkFFDExtrudeFaces() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkNew<vtkIdList> FaceIds;
  char* SelectionArrayName = nullptr;
  int DirectionMode = NORMAL;
  double Direction[3] = { 0.0, 0.0, 1.0 };
  double Distance = 0.5;
  int NumberOfSegments = 1;

private:
  vtkFFDExtrudeFaces(const vtkFFDExtrudeFaces&) = delete;
  void operator=(const vtkFFDExtrudeFaces&) = delete;
};

#endif
