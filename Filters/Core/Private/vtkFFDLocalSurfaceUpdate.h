// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDLocalSurfaceUpdate
 * @brief   Re-evaluates only the part of a subdivision surface that moved control points reach
 *          (private helper of vtkFFDControlSurface).
 *
 * The paper's section 3.4: a control point influences a finite region of the subdivision
 * surface. Between two executions with the same stencils (same connectivity, scheme, level and
 * Limit), Update() compares the control points with those of the last evaluation, bit for bit,
 * and recomputes only what reads a changed value: level by level, the rows of each refinement
 * step of vtkFFDSubdivisionStencils that read a changed point of the level before (found
 * through the step's columns, kept once per topology); then the normals: without Limit the
 * cross products of the triangles around a changed vertex and the normals of their corners (one
 * ring further); with Limit the limit rows that read a changed last-level vertex, and the
 * average normal that replaces a vanishing limit normal where a neighbour moved. Each value is
 * computed by the same code, from the same inputs, as in a full evaluation
 * (vtkFFDSubdivisionStencils::Evaluate), so the result is bit for bit the same.
 *
 * It writes into the arrays the filter handed out last (vtkFFDRecycledArray::GetWithLastValues):
 * in place when nothing else holds them, otherwise into copies, so a downstream holder never
 * sees its data change. It declines (Update() returns false: evaluate everything, then
 * Remember()) when there is no last evaluation to build on, when an output array was changed by
 * someone else, and when more than half the control points moved.
 */

#ifndef vtkFFDLocalSurfaceUpdate_h
#define vtkFFDLocalSurfaceUpdate_h

#include "vtkFFDChangedIds.h"
#include "vtkType.h"

#include <vector>

class vtkDoubleArray;
class vtkFFDRecycledArray;
class vtkFFDSparseRows;
class vtkFFDSubdivisionStencils;

class vtkFFDLocalSurfaceUpdate
{
public:
  /** Forget the last evaluation: after new stencils or a failure. */
  void Reset();

  /** After a full evaluation of `stencils` from `controlPoints` (3 doubles each). */
  void Remember(const std::vector<double>& controlPoints);

  /**
   * Bring the last evaluation up to `controlPoints`. On success the output arrays are
   * GetPoints() and GetNormals() (from `points` and `normals`, the normals named
   * `normalsName`); false when a full evaluation is needed instead.
   */
  bool Update(const vtkFFDSubdivisionStencils& stencils, const std::vector<double>& controlPoints,
    vtkFFDRecycledArray& points, vtkFFDRecycledArray& normals, const char* normalsName);
  vtkDoubleArray* GetPoints() const { return this->Points; }
  vtkDoubleArray* GetNormals() const { return this->Normals; }
  /** Surface vertices whose point or normal the last Update() computed. */
  vtkIdType GetNumberOfUpdatedVertices() const { return this->NumberOfUpdatedVertices; }
  /**
   * Those vertices (after a successful Update()): the only ones whose values can differ from the
   * last evaluation's, so the only ones a check of the values needs to read.
   */
  const vtkFFDChangedIds& GetUpdatedVertices() const { return this->Updated; }

private:
  /** For each source point of some rows, the rows that read it (compressed rows). */
  struct Columns
  {
    std::vector<vtkIdType> Offsets;
    std::vector<vtkIdType> Rows;
    void Build(
      const vtkIdType* offsets, const vtkIdType* indices, vtkIdType rows, vtkIdType sources);
    /** Insert into `rows` every row reading a point of `sources`. */
    void InsertRows(const vtkFFDChangedIds& sources, vtkFFDChangedIds& rows) const;
  };

  bool FindChangedControlPoints(const std::vector<double>& controlPoints);
  void BuildColumns(const vtkFFDSubdivisionStencils& stencils);
  void RefineChanged(const vtkFFDSubdivisionStencils& stencils, const double* controlPoints);
  void UpdateAverageNormals(const vtkFFDSubdivisionStencils& stencils);
  void UpdateLimit(const vtkFFDSubdivisionStencils& stencils);

  bool Valid = false;
  std::vector<double> LastControlPoints;
  std::vector<Columns> StepColumns; // of each refinement step
  Columns LimitColumns;             // of the limit rows, with Limit
  // Changed[0]: the control points; Changed[k + 1]: the points step k wrote.
  std::vector<vtkFFDChangedIds> Changed;
  vtkFFDChangedIds Triangles;
  vtkFFDChangedIds Updated; // surface vertices computed anew, until the next Update()
  vtkFFDChangedIds Ring;    // with Limit: they and their neighbours
  vtkDoubleArray* Points = nullptr;
  vtkDoubleArray* Normals = nullptr;
  vtkIdType NumberOfUpdatedVertices = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDLocalSurfaceUpdate.h
