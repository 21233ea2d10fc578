// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDAdaptiveRefine.h"

#include "vtkFFDBind.h"
#include "vtkFFDBindingArrays.h"
#include "vtkFFDBindingKind.h"
#include "vtkFFDDeform.h"
#include "vtkFFDRefinementForest.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWeakPointer.h"

#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkFFDAdaptiveRefine);

namespace
{
/// Collects the errors of the inner vtkFFDBind and vtkFFDDeform, to report them as this
/// filter's own.
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    // The executive adds a generic line after the filter's own message.
    if (text.find("returned failure for request") == std::string::npos)
    {
      this->Errors += (this->Errors.empty() ? "" : "; ") + text;
    }
  }
  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
  }
  std::string Errors;
};

/// What an input cell becomes: a tree of the forest, or itself.
struct InputCell
{
  enum Kind
  {
    TRIANGLE,
    POLYGON,
    POLYLINE,
    FIXED
  };
  vtkIdType Cell;  // id in the input
  Kind What;       // how it is refined
  vtkIdType Index; // in the forest (TRIANGLE, POLYGON, POLYLINE)
  int Type;        // its VTK type
  int Array;       // for vtkPolyData: 0 verts, 1 lines, 2 polys, 3 strips
};

/// Output cells, with the input cell each one comes from.
struct CellList
{
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;
  std::vector<int> Types;
  std::vector<vtkIdType> Origins;
  void Add(int type, const vtkIdType* ids, vtkIdType count, vtkIdType origin)
  {
    this->Connectivity.insert(this->Connectivity.end(), ids, ids + count);
    this->Offsets.push_back(static_cast<vtkIdType>(this->Connectivity.size()));
    this->Types.push_back(type);
    this->Origins.push_back(origin);
  }
};

bool HasRepeatedPoint(const vtkIdType* ids, vtkIdType count, bool consecutiveOnly)
{
  for (vtkIdType i = 0; i < count; ++i)
  {
    for (vtkIdType j = i + 1; j < count; ++j)
    {
      if (ids[i] == ids[j] && (!consecutiveOnly || j == i + 1))
      {
        return true;
      }
    }
  }
  return false;
}

/// The refinable kind of a cell of `type` with these points, or FIXED.
InputCell::Kind KindOf(int type, const vtkIdType* ids, vtkIdType count)
{
  switch (type)
  {
    case VTK_TRIANGLE:
      return count == 3 && !HasRepeatedPoint(ids, count, false) ? InputCell::TRIANGLE
                                                                : InputCell::FIXED;
    case VTK_QUAD:
    case VTK_POLYGON:
      return count >= 3 && !HasRepeatedPoint(ids, count, false)
        ? (count == 3 ? InputCell::TRIANGLE : InputCell::POLYGON)
        : InputCell::FIXED;
    case VTK_LINE:
    case VTK_POLY_LINE:
      return count >= 2 && !HasRepeatedPoint(ids, count, true) ? InputCell::POLYLINE
                                                               : InputCell::FIXED;
    default:
      return InputCell::FIXED;
  }
}

bool HasEdges(int type)
{
  return type != VTK_EMPTY_CELL && type != VTK_VERTEX && type != VTK_POLY_VERTEX;
}

/**
 * Tuple `i` of `array` set to the mean of tuples `p` and `q` (integers rounded to the nearest;
 * arrays that are not numbers take `p`'s value).
 */
void SetToMean(vtkAbstractArray* array, vtkIdType i, vtkIdType p, vtkIdType q)
{
  auto* numbers = vtkDataArray::SafeDownCast(array);
  if (!numbers)
  {
    array->SetTuple(i, p, array);
    return;
  }
  const int components = numbers->GetNumberOfComponents();
  const bool integral = numbers->GetDataType() != VTK_FLOAT && numbers->GetDataType() != VTK_DOUBLE;
  for (int c = 0; c < components; ++c)
  {
    const double mean = 0.5 * (numbers->GetComponent(p, c) + numbers->GetComponent(q, c));
    numbers->SetComponent(i, c, integral ? std::round(mean) : mean);
  }
}

/// "the control surface on port 1" in a surface check, said of the rest surface instead.
std::string OnRestPort(std::string problem)
{
  const std::string from = "control surface on port 1", to = "rest surface on port 2";
  for (std::size_t at = problem.find(from); at != std::string::npos; at = problem.find(from))
  {
    problem.replace(at, from.size(), to);
  }
  return problem;
}
}

struct vtkFFDAdaptiveRefine::vtkInternals
{
  vtkFFDRefinementForest Forest;
  /// The point arrays of every point of the forest: the object's, then the new points'.
  vtkNew<vtkPointData> PointData;
  /// Deformed positions of every bound point, 3 per point.
  std::vector<double> Deformed;
  std::vector<InputCell> Cells;
  std::string Signature;

  // What the kept points and cells were made from.
  vtkWeakPointer<vtkPointSet> Object;
  vtkWeakPointer<vtkPolyData> RestSurface;
  vtkMTimeType ObjectTime = 0;
  vtkMTimeType RestSurfaceTime = 0;

  // The new points are bound and deformed by the filters every other point went through.
  vtkNew<vtkFFDBind> Binder;
  vtkNew<vtkFFDDeform> NewPointDeformer;
  vtkNew<vtkFFDDeform> KnownPointDeformer;
  vtkNew<ErrorCollector> Errors;
  const double DefaultBlendWidth = this->Binder->GetBlendWidth();

  vtkInternals()
  {
    this->NewPointDeformer->SetInputConnection(this->Binder->GetOutputPort());
    this->Errors->Watch(this->Binder);
    this->Errors->Watch(this->NewPointDeformer);
    this->Errors->Watch(this->KnownPointDeformer);
  }

  bool Holds(vtkPointSet* object, vtkPolyData* restSurface) const
  {
    return this->Object == object && this->ObjectTime == object->GetMTime() &&
      this->RestSurface == restSurface && this->RestSurfaceTime == restSurface->GetMTime();
  }

  /// The kept points and cells are not to be trusted (after a failure).
  void Forget() { this->Object = nullptr; }

  /// New points get the binding rule of `object`'s points: nearest, or blended with the same
  /// number of anchors and BlendWidth (which vtkFFDBind stores with the binding).
  void BindLikeObject(vtkPointSet* object)
  {
    vtkFFDBindingArrays::KindArrays blended;
    if (vtkFFDBindingKind::Find(object) != vtkFFDBindingKind::BLENDED ||
      !vtkFFDBindingArrays::GetKindArrays(object, vtkFFDBindingKind::BLENDED, blended).empty())
    {
      this->Binder->SetBindingModeToNearest();
      return;
    }
    this->Binder->SetBindingModeToBlended();
    this->Binder->SetMaximumAnchors(blended.Anchors);
    this->Binder->SetBlendWidth(
      vtkFFDBindingArrays::GetBlendWidth(object, this->DefaultBlendWidth));
  }

  /// The forest's points as a point set with their arrays, for the deformation filters.
  vtkSmartPointer<vtkPolyData> PointsAsData(vtkIdType first, vtkIdType last)
  {
    vtkNew<vtkDoubleArray> coordinates;
    coordinates->SetNumberOfComponents(3);
    coordinates->SetNumberOfTuples(last - first);
    vtkDoubleArray* rest = this->Forest.GetRestPoints();
    std::copy(rest->GetPointer(3 * first), rest->GetPointer(3 * last), coordinates->GetPointer(0));
    vtkNew<vtkPoints> points;
    points->SetData(coordinates);
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    vtkFFDBindingArrays::SetSignature(data, this->Signature);
    return data;
  }
};

vtkFFDAdaptiveRefine::vtkFFDAdaptiveRefine()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(3);
}

vtkFFDAdaptiveRefine::~vtkFFDAdaptiveRefine() = default;

void vtkFFDAdaptiveRefine::SetRestSurfaceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(2, output);
}

void vtkFFDAdaptiveRefine::SetRestSurfaceData(vtkPolyData* surface)
{
  this->SetInputData(2, surface);
}

int vtkFFDAdaptiveRefine::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    // Required, but checked in RequestData: a missing one is then an error with an empty output.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkFFDAdaptiveRefine::ComputeInputUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  this->Superclass::ComputeInputUpdateExtent(request, inputVector, outputVector);
  // The whole rest surface, like the moved one.
  vtkInformation* rest = inputVector[2]->GetInformationObject(0);
  if (rest)
  {
    rest->Set(SDDP::UPDATE_PIECE_NUMBER(), 0);
    rest->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), 1);
    rest->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

bool vtkFFDAdaptiveRefine::CheckSettings()
{
  if (!(this->Tolerance > 0.0) || !std::isfinite(this->Tolerance))
  {
    vtkErrorMacro("Tolerance is " << this->Tolerance << "; it must be a positive, finite "
                                  << "fraction of the object's diagonal (default 1e-3)");
    return false;
  }
  if (this->MaximumLevel < 0 || this->MaximumLevel > 10)
  {
    vtkErrorMacro(
      "MaximumLevel is " << this->MaximumLevel << "; it must be between 0 (no refinement) and 10");
    return false;
  }
  return true;
}

bool vtkFFDAdaptiveRefine::CheckInputs(vtkPointSet* object, vtkPolyData* restSurface)
{
  // An object without any binding is read as a nearest one, whose check names the first array
  // missing.
  const int kind =
    std::max(static_cast<int>(vtkFFDBindingKind::NEAREST), vtkFFDBindingKind::Find(object));
  if (vtkFFDBindingKind::IsLimit(kind))
  {
    vtkErrorMacro("the object carries a "
      << (vtkFFDBindingKind::IsBlended(kind) ? "blended binding with limit anchors"
                                             : "limit binding")
      << " ('" << vtkFFDBindingKind::GetArrayName(kind, 0)
      << "'), which adaptive refinement does not refine yet; bind it with Limit off");
    return false;
  }
  vtkFFDBindingArrays::KindArrays arrays;
  std::string unbound = vtkFFDBindingArrays::GetKindArrays(object, kind, arrays);
  if (unbound.empty() && vtkFFDBindingKind::IsBlended(kind))
  {
    unbound = vtkFFDBindingArrays::CheckBlendWidth(object);
  }
  if (!unbound.empty())
  {
    vtkErrorMacro(<< unbound);
    return false;
  }
  if (!restSurface)
  {
    vtkErrorMacro("no rest surface is connected to port 2 (SetRestSurfaceConnection): the surface "
                  "the object was bound to, which new points are bound to");
    return false;
  }
  const std::string problem = vtkFFDBindingArrays::CheckSurface(restSurface);
  if (!problem.empty())
  {
    vtkErrorMacro(<< OnRestPort(problem));
    return false;
  }
  const std::string bound = vtkFFDBindingArrays::GetSignature(object);
  const std::string rest = vtkFFDBindingArrays::GetSignature(restSurface);
  if (bound != rest)
  {
    vtkErrorMacro("the rest surface on port 2 is not the one the object was bound to: the object "
                  "was bound to '"
      << (bound.empty() ? "(no FFDSignature)" : bound) << "' but the rest surface is '" << rest
      << "'; connect the surface vtkFFDBind had on its port 1");
    return false;
  }
  const vtkIdType badPoint = vtkFFDBindingArrays::FirstNonFinite(object->GetPoints()->GetData());
  if (badPoint >= 0)
  {
    vtkErrorMacro("point " << badPoint << " of the object has a NaN or infinite coordinate");
    return false;
  }
  return true;
}

namespace
{
/// Reads the input's cells into `forest` and `cells`; returns the first bad cell or -1.
class CellReader
{
public:
  CellReader(vtkPointSet* object, vtkFFDRefinementForest& forest, std::vector<InputCell>& cells)
    : Object(object)
    , Forest(forest)
    , Cells(cells)
  {
  }

  /// False, with the message in Problem, for a cell with a point id out of range.
  bool Read()
  {
    if (auto* poly = vtkPolyData::SafeDownCast(this->Object))
    {
      vtkCellArray* arrays[4] = { poly->GetVerts(), poly->GetLines(), poly->GetPolys(),
        poly->GetStrips() };
      const int types[4] = { VTK_POLY_VERTEX, VTK_POLY_LINE, VTK_POLYGON, VTK_TRIANGLE_STRIP };
      vtkIdType id = 0;
      for (int a = 0; a < 4; ++a)
      {
        vtkIdType count;
        const vtkIdType* ids;
        for (arrays[a]->InitTraversal(); arrays[a]->GetNextCell(count, ids); ++id)
        {
          const int type = a == 1 && count == 2 ? VTK_LINE : types[a];
          if (!this->Add(id, type, ids, count, a))
          {
            return false;
          }
        }
      }
    }
    else if (auto* grid = vtkUnstructuredGrid::SafeDownCast(this->Object))
    {
      for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      {
        vtkIdType count;
        const vtkIdType* ids;
        grid->GetCellPoints(c, count, ids);
        if (!this->Add(c, grid->GetCellType(c), ids, count, 0))
        {
          return false;
        }
      }
    }
    return true;
  }

  std::string Problem;
  /// Cells passed through unrefined although they have edges, by kind.
  std::map<std::string, vtkIdType> Unrefined;

private:
  bool Add(vtkIdType id, int type, const vtkIdType* ids, vtkIdType count, int array)
  {
    const vtkIdType points = this->Object->GetNumberOfPoints();
    for (vtkIdType k = 0; k < count; ++k)
    {
      if (ids[k] < 0 || ids[k] >= points)
      {
        std::ostringstream why;
        why << "cell " << id << " of the object refers to point id " << ids[k] << ", outside its "
            << points << " points";
        this->Problem = why.str();
        return false;
      }
    }
    InputCell cell{ id, KindOf(type, ids, count), -1, type, array };
    switch (cell.What)
    {
      case InputCell::TRIANGLE:
        cell.Index = this->Forest.AddTriangle(ids[0], ids[1], ids[2]);
        break;
      case InputCell::POLYGON:
        cell.Index = this->Forest.AddPolygon(ids, count);
        break;
      case InputCell::POLYLINE:
        cell.Index = this->Forest.AddPolyline(ids, count);
        break;
      default:
        this->Freeze(id, type, ids, count);
        break;
    }
    this->Cells.push_back(cell);
    return true;
  }

  /// A cell that passes through: none of its edges may be split.
  void Freeze(vtkIdType id, int type, const vtkIdType* ids, vtkIdType count)
  {
    if (!HasEdges(type) || count < 2)
    {
      return;
    }
    const bool linear = type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON ||
      type == VTK_LINE || type == VTK_POLY_LINE;
    this->Unrefined[linear ? std::string("degenerate (a repeated point)")
                           : std::string(vtkCellTypes::GetClassNameFromTypeId(type))]++;
    if (linear || type == VTK_TRIANGLE_STRIP)
    {
      const bool closed = type != VTK_LINE && type != VTK_POLY_LINE && type != VTK_TRIANGLE_STRIP;
      for (vtkIdType k = 0; k + 1 < count || (closed && k < count); ++k)
      {
        this->Forest.FreezeEdge(ids[k], ids[(k + 1) % count]);
        if (type == VTK_TRIANGLE_STRIP && k + 2 < count)
        {
          this->Forest.FreezeEdge(ids[k], ids[k + 2]);
        }
      }
      return;
    }
    this->Object->GetCell(id, this->Cell);
    for (int e = 0; e < this->Cell->GetNumberOfEdges(); ++e)
    {
      vtkIdList* edge = this->Cell->GetEdge(e)->GetPointIds();
      this->Forest.FreezeEdge(edge->GetId(0), edge->GetId(1));
    }
  }

  vtkPointSet* Object;
  vtkFFDRefinementForest& Forest;
  std::vector<InputCell>& Cells;
  vtkNew<vtkGenericCell> Cell;
};
}

bool vtkFFDAdaptiveRefine::PrepareCells(vtkPointSet* object, vtkPolyData* restSurface)
{
  vtkInternals& internals = *this->Internals;
  const bool fresh = !internals.Holds(object, restSurface);
  if (fresh)
  {
    vtkNew<vtkDoubleArray> rest;
    rest->DeepCopy(object->GetPoints()->GetData());
    internals.Forest.ResetPoints(rest);
    internals.PointData->DeepCopy(object->GetPointData());
    internals.Signature = vtkFFDBindingArrays::GetSignature(object);
    internals.BindLikeObject(object);
    this->NumberOfBoundPoints = 0;
  }
  else if (!this->Coarsen && this->MaximumLevel >= internals.Forest.GetMaximumLevel())
  {
    internals.Forest.SetMaximumLevel(this->MaximumLevel); // refine on from the kept cells
    return true;
  }
  internals.Forest.ResetCells(this->MaximumLevel);
  internals.Cells.clear();
  CellReader reader(object, internals.Forest, internals.Cells);
  if (!reader.Read())
  {
    vtkErrorMacro(<< reader.Problem);
    return false;
  }
  const bool refinable =
    vtkPolyData::SafeDownCast(object) || vtkUnstructuredGrid::SafeDownCast(object);
  if (fresh && !refinable && object->GetNumberOfCells() > 0)
  {
    vtkWarningMacro(<< object->GetNumberOfCells() << " cells of this " << object->GetClassName()
                    << " pass through unrefined: only the cells of vtkPolyData and "
                    << "vtkUnstructuredGrid are refined");
  }
  if (fresh && !reader.Unrefined.empty())
  {
    std::ostringstream text;
    vtkIdType total = 0;
    for (const auto& kind : reader.Unrefined)
    {
      text << (total ? ", " : "") << kind.second << " " << kind.first;
      total += kind.second;
    }
    vtkWarningMacro(<< total << " cells pass through unrefined (only triangles, polygons and "
                    << "lines are refined; their edges are left whole): " << text.str());
  }
  internals.Object = object;
  internals.ObjectTime = object->GetMTime();
  internals.RestSurface = restSurface;
  internals.RestSurfaceTime = restSurface->GetMTime();
  return true;
}

bool vtkFFDAdaptiveRefine::DeformKnownPoints(vtkPointSet* object, vtkPolyData* movedSurface)
{
  vtkInternals& internals = *this->Internals;
  // Every point bound so far, input points first, deformed by vtkFFDDeform.
  auto known = internals.PointsAsData(0, internals.Forest.GetNumberOfPoints());
  known->GetPointData()->ShallowCopy(internals.PointData);
  known->GetFieldData()->PassData(object->GetFieldData());
  internals.KnownPointDeformer->SetInputData(known);
  internals.KnownPointDeformer->SetSurfaceData(movedSurface);
  internals.Errors->Errors.clear();
  internals.KnownPointDeformer->Update();
  if (!internals.Errors->Errors.empty())
  {
    vtkErrorMacro(<< internals.Errors->Errors);
    return false;
  }
  vtkDataArray* moved = internals.KnownPointDeformer->GetOutput()->GetPoints()->GetData();
  internals.Deformed.resize(3 * moved->GetNumberOfTuples());
  for (vtkIdType i = 0; i < moved->GetNumberOfTuples(); ++i)
  {
    moved->GetTuple(i, &internals.Deformed[3 * i]);
  }
  return true;
}

bool vtkFFDAdaptiveRefine::BindPendingPoints(vtkPolyData* restSurface, vtkPolyData* movedSurface)
{
  vtkInternals& internals = *this->Internals;
  const vtkIdType first = internals.Forest.GetFirstPendingPoint();
  const vtkIdType last = internals.Forest.GetNumberOfPoints();
  if (first == last)
  {
    return true;
  }
  internals.Binder->SetInputData(internals.PointsAsData(first, last));
  internals.Binder->SetSurfaceData(restSurface);
  internals.NewPointDeformer->SetSurfaceData(movedSurface);
  internals.Errors->Errors.clear();
  internals.NewPointDeformer->Update();
  if (!internals.Errors->Errors.empty())
  {
    vtkErrorMacro("binding the new points failed: " << internals.Errors->Errors);
    return false;
  }
  // Point arrays: the mean of the edge's ends, then the binding vtkFFDBind wrote.
  vtkPointData* data = internals.PointData;
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = data->GetAbstractArray(a);
    array->Resize(last); // SetNumberOfTuples alone would not keep the values when it grows
    array->SetNumberOfTuples(last);
    for (vtkIdType i = first; i < last; ++i)
    {
      vtkIdType p, q;
      internals.Forest.GetParents(i, p, q);
      SetToMean(array, i, p, q);
    }
  }
  vtkPointData* binding = internals.Binder->GetOutput()->GetPointData();
  for (int a = 0; a < binding->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* source = binding->GetAbstractArray(a);
    vtkAbstractArray* target = data->GetAbstractArray(source->GetName());
    if (!target || target->GetNumberOfComponents() != source->GetNumberOfComponents())
    {
      vtkErrorMacro("the object has no point array '" << source->GetName() << "' with "
                                                      << source->GetNumberOfComponents()
                                                      << " components, which vtkFFDBind writes");
      return false;
    }
    target->InsertTuples(first, last - first, 0, source);
  }
  vtkDataArray* moved = internals.NewPointDeformer->GetOutput()->GetPoints()->GetData();
  internals.Deformed.resize(3 * last);
  for (vtkIdType i = first; i < last; ++i)
  {
    moved->GetTuple(i - first, &internals.Deformed[3 * i]);
  }
  internals.Forest.MarkPointsBound();
  this->NumberOfBoundPoints += last - first;
  return true;
}

bool vtkFFDAdaptiveRefine::Refine(
  vtkPointSet* object, vtkPolyData* restSurface, vtkPolyData* movedSurface)
{
  vtkInternals& internals = *this->Internals;
  double bounds[6];
  object->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double tolerance = this->Tolerance * diagonal;
  internals.Forest.ForgetTests(); // a new deformation: every leaf is tested again
  // Each pass refines the cells with a bad edge once; a cell cannot be refined more than
  // MaximumLevel times (and a polygon is first split into its fan), so the passes end.
  for (int pass = 0;; ++pass)
  {
    internals.Forest.MakeTestMidpoints();
    if (!this->BindPendingPoints(restSurface, movedSurface))
    {
      return false;
    }
    this->UpdateProgress(std::min(0.9, 0.9 * (pass + 1) / (this->MaximumLevel + 2.0)));
    if (internals.Forest.RefinePass(internals.Deformed.data(), tolerance) == 0)
    {
      break;
    }
  }
  return this->BindPendingPoints(restSurface, movedSurface);
}

void vtkFFDAdaptiveRefine::WriteOutput(vtkPointSet* object, vtkPointSet* output)
{
  vtkInternals& internals = *this->Internals;
  const vtkFFDRefinementForest& forest = internals.Forest;
  auto* poly = vtkPolyData::SafeDownCast(object);
  // Output cells with forest point ids, one list per cell array of a vtkPolyData.
  CellList lists[4];
  for (const InputCell& cell : internals.Cells)
  {
    CellList& list = lists[poly ? cell.Array : 0];
    auto emit = [&](int type, const vtkIdType* ids, vtkIdType count)
    { list.Add(type, ids, count, cell.Cell); };
    switch (cell.What)
    {
      case InputCell::TRIANGLE:
        forest.WriteTriangle(cell.Index, emit);
        break;
      case InputCell::POLYGON:
        forest.WritePolygon(cell.Index, cell.Type, emit);
        break;
      case InputCell::POLYLINE:
        forest.WritePolyline(cell.Index, cell.Type, emit);
        break;
      default:
      {
        vtkNew<vtkIdList> ids;
        auto* grid = vtkUnstructuredGrid::SafeDownCast(object);
        if (grid && cell.Type == VTK_POLYHEDRON)
        {
          grid->GetFaceStream(cell.Cell, ids); // faces count, then each face's size and ids
          list.Add(cell.Type, ids->GetPointer(0), ids->GetNumberOfIds(), cell.Cell);
        }
        else
        {
          object->GetCellPoints(cell.Cell, ids);
          list.Add(cell.Type, ids->GetPointer(0), ids->GetNumberOfIds(), cell.Cell);
        }
        break;
      }
    }
  }

  // Points: the input's with their ids, then the new points the cells use, in forest order.
  const vtkIdType inputPoints = forest.GetNumberOfInputPoints();
  std::vector<vtkIdType> newId(forest.GetNumberOfPoints(), -1);
  for (const CellList& list : lists)
  {
    for (std::size_t c = 0; c < list.Types.size(); ++c)
    {
      if (list.Types[c] == VTK_POLYHEDRON)
      {
        continue; // input points only
      }
      for (vtkIdType k = list.Offsets[c]; k < list.Offsets[c + 1]; ++k)
      {
        newId[list.Connectivity[k]] = 0;
      }
    }
  }
  vtkNew<vtkIdList> fromIds;
  for (vtkIdType i = 0; i < forest.GetNumberOfPoints(); ++i)
  {
    if (i < inputPoints || newId[i] == 0)
    {
      newId[i] = fromIds->GetNumberOfIds();
      fromIds->InsertNextId(i);
    }
  }
  const vtkIdType total = fromIds->GetNumberOfIds();
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(total);
  for (vtkIdType j = 0; j < total; ++j)
  {
    coordinates->SetTypedTuple(j, &internals.Deformed[3 * fromIds->GetId(j)]);
  }
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  output->SetPoints(points);
  vtkPointData* outPoints = output->GetPointData();
  outPoints->CopyAllocate(internals.PointData, total);
  vtkNew<vtkIdList> toIds;
  toIds->SetNumberOfIds(total);
  std::iota(toIds->begin(), toIds->end(), 0);
  outPoints->CopyData(internals.PointData, fromIds, toIds);
  output->GetFieldData()->PassData(object->GetFieldData());

  // Cells, renumbered, each with its input cell's arrays.
  std::vector<vtkIdType> origins;
  auto makeCells = [&](CellList& list)
  {
    for (std::size_t c = 0; c < list.Types.size(); ++c)
    {
      if (list.Types[c] != VTK_POLYHEDRON)
      {
        for (vtkIdType k = list.Offsets[c]; k < list.Offsets[c + 1]; ++k)
        {
          list.Connectivity[k] = newId[list.Connectivity[k]];
        }
      }
    }
    origins.insert(origins.end(), list.Origins.begin(), list.Origins.end());
  };
  auto asCellArray = [](const CellList& list)
  {
    vtkNew<vtkCellArray> cells;
    for (std::size_t c = 0; c < list.Types.size(); ++c)
    {
      cells->InsertNextCell(
        list.Offsets[c + 1] - list.Offsets[c], &list.Connectivity[list.Offsets[c]]);
    }
    return vtkSmartPointer<vtkCellArray>(cells.Get());
  };
  if (auto* outPoly = vtkPolyData::SafeDownCast(output))
  {
    for (CellList& list : lists)
    {
      makeCells(list);
    }
    outPoly->SetVerts(asCellArray(lists[0]));
    outPoly->SetLines(asCellArray(lists[1]));
    outPoly->SetPolys(asCellArray(lists[2]));
    outPoly->SetStrips(asCellArray(lists[3]));
  }
  else if (auto* outGrid = vtkUnstructuredGrid::SafeDownCast(output))
  {
    makeCells(lists[0]);
    outGrid->Allocate(static_cast<vtkIdType>(lists[0].Types.size()));
    for (std::size_t c = 0; c < lists[0].Types.size(); ++c)
    {
      outGrid->InsertNextCell(lists[0].Types[c], lists[0].Offsets[c + 1] - lists[0].Offsets[c],
        &lists[0].Connectivity[lists[0].Offsets[c]]);
    }
  }
  vtkCellData* outCells = output->GetCellData();
  outCells->CopyAllocate(object->GetCellData(), static_cast<vtkIdType>(origins.size()));
  for (std::size_t c = 0; c < origins.size(); ++c)
  {
    outCells->CopyData(object->GetCellData(), origins[c], static_cast<vtkIdType>(c));
  }
}

int vtkFFDAdaptiveRefine::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* object = vtkPointSet::GetData(inputVector[0]);
  vtkPolyData* movedSurface = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* restSurface = vtkPolyData::GetData(inputVector[2]);
  vtkPointSet* output = vtkPointSet::GetData(outputVector);
  output->Initialize();
  if (!this->CheckSettings())
  {
    return 0;
  }
  if (object->GetNumberOfPoints() == 0)
  {
    output->ShallowCopy(object);
    return 1;
  }
  if (!this->CheckInputs(object, restSurface))
  {
    return 0;
  }
  if (!this->PrepareCells(object, restSurface) || !this->DeformKnownPoints(object, movedSurface) ||
    !this->Refine(object, restSurface, movedSurface))
  {
    this->Internals->Forget();
    return 0;
  }
  if (vtkPolyData::SafeDownCast(object) || vtkUnstructuredGrid::SafeDownCast(object))
  {
    this->WriteOutput(object, output);
  }
  else
  {
    // No cells to add to (a structured grid, a plain point set): deformed only.
    output->ShallowCopy(object);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(object->GetNumberOfPoints());
    for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
    {
      points->SetPoint(i, &this->Internals->Deformed[3 * i]);
    }
    output->SetPoints(points);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkFFDAdaptiveRefine::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaximumLevel: " << this->MaximumLevel << "\n";
  os << indent << "Coarsen: " << (this->Coarsen ? "On" : "Off") << "\n";
  os << indent << "NumberOfBoundPoints: " << this->NumberOfBoundPoints << "\n";
}
