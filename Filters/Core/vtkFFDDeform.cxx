// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDDeform.h"

#include "vtkFFDAvailableMemory.h"
#include "vtkFFDBindingArrays.h"
#include "vtkFFDBindingKind.h"
#include "vtkFFDBlendedDeformation.h"
#include "vtkFFDBlendedLimit.h"
#include "vtkFFDCheckedTriangles.h"
#include "vtkFFDCheckedWeights.h"
#include "vtkFFDLimitFrame.h"
#include "vtkFFDLimitPatches.h"
#include "vtkFFDLocalFrame.h"
#include "vtkFFDLocalPlacement.h"
#include "vtkFFDRecycledArray.h"
#include "vtkFFDThreading.h"
#include "vtkFFDVolumeDeformation.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkFFDDeform);

vtkFFDDeform::vtkFFDDeform()
  : MovedPoints(new vtkFFDRecycledArray)
  , LocalPlacement(new vtkFFDLocalPlacement)
  , CheckedTriangles(new vtkFFDCheckedTriangles)
  , CheckedWeights(new vtkFFDCheckedWeights)
  , LimitPatches(new vtkFFDLimitPatches)
{
}

vtkFFDDeform::~vtkFFDDeform() = default;

namespace
{
/// Adds a thread's count of problem points to a shared total, touching the atomic only when
/// there is something to count: a local update runs a loop once per run of points, from
/// several threads.
void AddCount(std::atomic<vtkIdType>& total, vtkIdType count)
{
  if (count)
  {
    total += count;
  }
}

/// Shares `array` when it already holds doubles, else a double copy of it.
vtkSmartPointer<vtkDoubleArray> AsDoubles(vtkDataArray* array)
{
  if (auto* doubles = vtkDoubleArray::SafeDownCast(array))
  {
    return doubles;
  }
  auto copy = vtkSmartPointer<vtkDoubleArray>::New();
  copy->DeepCopy(array);
  return copy;
}

/// The moved surface as flat arrays: three corners per triangle, points and normals. The
/// surface's own arrays are read in place when they have these types (as vtkFFDControlSurface
/// makes them), so an update copies nothing.
struct MovedSurface
{
  vtkSmartPointer<vtkDoubleArray> Points;
  vtkSmartPointer<vtkDoubleArray> Normals;
  const vtkIdType* Corners = nullptr;
  vtkIdType NumberOfTriangles = 0;

  explicit MovedSurface(vtkPolyData* surface)
    : Points(AsDoubles(surface->GetPoints()->GetData()))
    , Normals(AsDoubles(surface->GetPointData()->GetArray(vtkFFDBindingArrays::NormalsName)))
  {
    // The cells are all triangles (checked): triangle t's corners are connectivity 3t .. 3t+2.
    vtkCellArray* triangles = surface->GetPolys();
    this->NumberOfTriangles = triangles->GetNumberOfCells();
    this->Corners = SharedCorners(triangles);
    if (!this->Corners)
    {
      this->CornerCopy = vtkSmartPointer<vtkIdTypeArray>::New();
      this->CornerCopy->DeepCopy(triangles->GetConnectivityArray());
      this->Corners = this->CornerCopy->GetPointer(0);
    }
  }

  vtkIdType GetNumberOfTriangles() const { return this->NumberOfTriangles; }

private:
  /// The connectivity itself when it is stored with vtkIdType's width, else null.
  static const vtkIdType* SharedCorners(vtkCellArray* triangles)
  {
#ifdef VTK_USE_64BIT_IDS
    return triangles->IsStorage64Bit() ? triangles->GetConnectivityArray64()->GetPointer(0)
                                       : nullptr;
#else
    return triangles->IsStorage64Bit() ? nullptr
                                       : triangles->GetConnectivityArray32()->GetPointer(0);
#endif
  }

  vtkSmartPointer<vtkIdTypeArray> CornerCopy;
};

/// Moves a range of points: p' = q' + uU' + vV' + wW' (the paper's eqs. 5-8).
struct MovePoints
{
  // The surface's arrays as plain pointers, taken once: a local update calls operator() for
  // every run of points, thousands of times an update.
  const double* Points;
  const double* Normals;
  const vtkIdType* Corners;
  vtkIdType NumberOfTriangles;
  const vtkIdType* Triangle;
  const double* Barycentric;
  const double* Local;
  double* Moved;
  std::atomic<vtkIdType> BadTriangles{ 0 };
  std::atomic<vtkIdType> NonFinite{ 0 }; // points moved to NaN or infinity (bad binding values)

  MovePoints(const MovedSurface& surface, const vtkIdType* triangle, const double* barycentric,
    const double* local, double* moved)
    : Points(surface.Points->GetPointer(0))
    , Normals(surface.Normals->GetPointer(0))
    , Corners(surface.Corners)
    , NumberOfTriangles(surface.GetNumberOfTriangles())
    , Triangle(triangle)
    , Barycentric(barycentric)
    , Local(local)
    , Moved(moved)
  {
  }

  FFD_HEAVY_LOOP void operator()(vtkIdType first, vtkIdType last)
  {
    // Everything in locals: the compiler cannot know that writing `moved` leaves this functor's
    // members alone, and would reload them for every point.
    const double* points = this->Points;
    const double* normals = this->Normals;
    const vtkIdType* corners = this->Corners;
    const vtkIdType triangles = this->NumberOfTriangles;
    const vtkIdType* triangle = this->Triangle;
    const double* barycentric = this->Barycentric;
    const double* local = this->Local;
    double* moved = this->Moved;
    vtkIdType badTriangles = 0;
    vtkIdType nonFinite = 0;
    // Neighbouring points mostly share their triangle: its corners are looked up when it changes.
    vtkIdType current = -1;
    const double *v1 = nullptr, *v2 = nullptr, *v3 = nullptr;
    const double *n1 = nullptr, *n2 = nullptr, *n3 = nullptr;
    for (vtkIdType i = first; i < last; ++i)
    {
      const vtkIdType t = triangle[i];
      if (t != current)
      {
        if (t < 0 || t >= triangles)
        {
          ++badTriangles;
          continue;
        }
        const vtkIdType* corner = corners + 3 * t;
        v1 = points + 3 * corner[0];
        v2 = points + 3 * corner[1];
        v3 = points + 3 * corner[2];
        n1 = normals + 3 * corner[0];
        n2 = normals + 3 * corner[1];
        n3 = normals + 3 * corner[2];
        current = t;
      }
      double* p = moved + 3 * i;
      vtkFFDLocalFrame::Place(
        v1, v2, v3, n1, n2, n3, barycentric[2 * i], barycentric[2 * i + 1], local + 3 * i, p);
      if (!std::isfinite(p[0] + p[1] + p[2]))
      {
        ++nonFinite;
      }
    }
    AddCount(this->BadTriangles, badTriangles);
    AddCount(this->NonFinite, nonFinite);
  }
};

/// The problems the limit loops count, totalled over threads: patch ids outside the surface's
/// patches, parameters not finite or far outside their patch, points moved to NaN or infinity.
struct LimitTotals
{
  std::atomic<vtkIdType> BadPatches{ 0 };
  std::atomic<vtkIdType> BadParameters{ 0 };
  std::atomic<vtkIdType> NonFinite{ 0 };

  void Add(vtkIdType badPatches, vtkIdType badParameters, vtkIdType nonFinite)
  {
    AddCount(this->BadPatches, badPatches);
    AddCount(this->BadParameters, badParameters);
    AddCount(this->NonFinite, nonFinite);
  }
};

/// Moves a range of limit-bound points: the limit frame at (patch, s, t) of the moved patch
/// points, p' = q' + a E1' + b E2' + c N'.
struct MoveLimitPoints
{
  const vtkFFDLimitPatches& Patches;
  const double* PatchPoints;
  const vtkIdType* Patch;
  const double* Parameter;
  const double* Local;
  double* Moved;
  LimitTotals Totals;

  FFD_HEAVY_LOOP void operator()(vtkIdType first, vtkIdType last)
  {
    const int patches = this->Patches.GetNumberOfPatches();
    vtkIdType badPatches = 0, badParameters = 0, nonFinite = 0;
    for (vtkIdType i = first; i < last; ++i)
    {
      const vtkIdType patch = this->Patch[i];
      const double s = this->Parameter[2 * i], t = this->Parameter[2 * i + 1];
      if (patch < 0 || patch >= patches)
      {
        ++badPatches;
        continue;
      }
      if (!vtkFFDLimitPatches::IsStoredParameter(s, t))
      {
        ++badParameters;
        continue;
      }
      vtkFFDLimitPatches::Sample sample;
      this->Patches.Evaluate(this->PatchPoints, static_cast<int>(patch), s, t, sample, false);
      double* p = this->Moved + 3 * i;
      if (!vtkFFDLimitFrame::Place(sample, this->Local + 3 * i, p))
      {
        vtkFFDLimitFrame frame;
        frame.SetDegenerate(sample);
        frame.ToWorld(this->Local + 3 * i, p);
      }
      if (!std::isfinite(p[0] + p[1] + p[2]))
      {
        ++nonFinite;
      }
    }
    this->Totals.Add(badPatches, badParameters, nonFinite);
  }
};

/// Moves a range of points with blended limit anchors (vtkFFDBlendedLimit); counts problems.
struct MoveBlendedLimitPoints
{
  const vtkFFDBlendedLimit& Limit;
  const double* PatchPoints;
  const double* Frames;
  vtkFFDBlendedLimit::Binding Bound;
  double* Moved;
  LimitTotals Totals;

  void operator()(vtkIdType first, vtkIdType last)
  {
    vtkFFDBlendedLimit::Problems problems;
    this->Limit.MoveRange(
      this->PatchPoints, this->Frames, this->Bound, first, last, this->Moved, problems);
    this->Totals.Add(problems.BadPatches, problems.BadParameters, problems.NonFinite);
  }
};

/// What the limit loops counted, as the error to report (empty when nothing): patch ids
/// outside the `patches` of the surface, parameters not a patch's, non-finite results (from
/// the values `values` names).
std::string LimitProblems(const LimitTotals& totals, int patches, const char* patchName,
  const char* parameterName, const std::string& values)
{
  std::ostringstream problem;
  if (totals.BadPatches > 0)
  {
    problem << totals.BadPatches << " points of '" << patchName
            << "' name a patch outside the limit surface's " << patches << " patches";
  }
  else if (totals.BadParameters > 0)
  {
    problem << totals.BadParameters << " points of '" << parameterName
            << "' hold parameters (s, t) that are not finite or outside their patch";
  }
  else if (totals.NonFinite > 0)
  {
    problem << totals.NonFinite << " points would move to NaN or infinite positions: their "
            << values << " values are not finite or too large";
  }
  return problem.str();
}

/// `values` as an id array (what vtkFFDLocalPlacement remembers as the anchors' connectivity).
vtkSmartPointer<vtkIdTypeArray> AsIdArray(const std::vector<vtkIdType>& values)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}

/// What a local update compares and indexes: the surface's vertices and triangles,
vtkFFDLocalPlacement::Surface MakeLocalSurface(const MovedSurface& moved, vtkPolyData* surface)
{
  vtkFFDLocalPlacement::Surface local;
  local.Points = moved.Points->GetPointer(0);
  local.Normals = moved.Normals->GetPointer(0);
  local.NumberOfVertices = moved.Points->GetNumberOfTuples();
  local.AnchorVertices = moved.Corners;
  local.VerticesPerAnchor = 3;
  local.NumberOfAnchors = moved.GetNumberOfTriangles();
  local.Connectivity = surface->GetPolys()->GetConnectivityArray();
  return local;
}

/// or, for a limit binding, the patch points and those each anchor reads (`vertices` from
/// `offsets[a]` for anchor a: a patch, or a patch with its face's frame corners);
vtkFFDLocalPlacement::Surface LimitLocalSurface(const std::vector<double>& patchPoints,
  vtkIdType numberOfPatchPoints, vtkIdTypeArray* vertices, const std::vector<vtkIdType>& offsets)
{
  vtkFFDLocalPlacement::Surface local;
  local.Points = patchPoints.data();
  local.Normals = patchPoints.data();
  local.NumberOfVertices = numberOfPatchPoints;
  local.AnchorVertices = vertices->GetPointer(0);
  local.AnchorVertexOffsets = offsets.data();
  local.NumberOfAnchors = static_cast<vtkIdType>(offsets.size()) - 1;
  local.Connectivity = vertices;
  return local;
}

/// and the binding: `anchorsPerPoint` anchors a point, placed from the object's arrays `names`
/// (another of them, or one modified, is another binding).
vtkFFDLocalPlacement::Binding MakeLocalBinding(
  vtkPointSet* object, const vtkFFDBindingArrays::KindArrays& binding)
{
  vtkFFDLocalPlacement::Binding local;
  local.Anchors = binding.Anchor->GetPointer(0);
  local.AnchorsPerPoint = binding.Anchors;
  local.NumberOfPoints = object->GetNumberOfPoints();
  for (int a = 0; a < vtkFFDBindingKind::GetNumberOfArrays(binding.Kind); ++a)
  {
    local.Arrays.push_back(
      object->GetPointData()->GetArray(vtkFFDBindingKind::GetArrayName(binding.Kind, a)));
  }
  return local;
}
}

namespace
{
/// Moves the points of a blended binding (vtkFFDBlendedDeformation), all of them or, in a local
/// update, the runs of points vtkFFDLocalPlacement hands over; counts the problems as the
/// nearest loop does.
struct BlendedMove
{
  std::vector<double> Frames;
  std::vector<vtkIdType> TrianglePatch;
  std::vector<vtkIdType> AnchorVertices;
  vtkFFDBlendedDeformation::Surface On;
  vtkFFDBlendedDeformation::Binding Bound;
  double* Moved = nullptr;
  std::atomic<vtkIdType> BadTriangles{ 0 };
  std::atomic<vtkIdType> NonFinite{ 0 };

  BlendedMove(
    vtkPolyData* input, const MovedSurface& surface, const vtkFFDBindingArrays::KindArrays& arrays)
  {
    vtkFFDBlendedDeformation::PatchFrames(input, this->Frames, this->TrianglePatch);
    this->On = { surface.Points->GetPointer(0), surface.Corners, surface.GetNumberOfTriangles(),
      this->TrianglePatch.data(), this->Frames.data() };
    this->Bound = { arrays.Anchors, arrays.Anchor->GetPointer(0), arrays.Parameter->GetPointer(0),
      arrays.Local->GetPointer(0), arrays.Weight->GetPointer(0) };
  }

  void MoveAll(vtkIdType count)
  {
    const vtkFFDBlendedDeformation::Problems problems =
      vtkFFDBlendedDeformation::Move(this->On, this->Bound, count, this->Moved);
    this->BadTriangles = problems.BadTriangles;
    this->NonFinite = problems.NonFinite;
  }

  /** One run of a local update's points (called from several threads). */
  void operator()(vtkIdType first, vtkIdType last)
  {
    vtkFFDBlendedDeformation::Problems problems;
    vtkFFDBlendedDeformation::MoveRange(this->On, this->Bound, first, last, this->Moved, problems);
    AddCount(this->BadTriangles, problems.BadTriangles);
    AddCount(this->NonFinite, problems.NonFinite);
  }

  /** What a local update compares and indexes: each triangle reads six surface points. */
  vtkFFDLocalPlacement::Surface LocalSurface(const MovedSurface& moved, vtkPolyData* surface)
  {
    vtkFFDBlendedDeformation::AnchorVertices(
      surface, moved.Corners, this->TrianglePatch, this->AnchorVertices);
    vtkFFDLocalPlacement::Surface local = MakeLocalSurface(moved, surface);
    local.AnchorVertices = this->AnchorVertices.data();
    local.VerticesPerAnchor = 6;
    return local;
  }
};

}

int vtkFFDDeform::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* object = vtkPointSet::GetData(inputVector[0]);
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[1]);
  vtkPointSet* output = vtkPointSet::GetData(outputVector);
  output->Initialize();
  this->NumberOfPlacedPoints = 0;

  const vtkIdType numberOfPoints = object->GetNumberOfPoints();
  if (numberOfPoints == 0)
  {
    output->ShallowCopy(object);
    return 1;
  }
  // An object without any binding is read as a nearest one, whose check then names the first
  // array missing.
  const int kind =
    std::max(static_cast<int>(vtkFFDBindingKind::NEAREST), vtkFFDBindingKind::Find(object));
  if (kind == vtkFFDBindingKind::VOLUME)
  {
    const bool moved = this->DeformInVolume(object, surface, output);
    if (!moved)
    {
      this->LocalPlacement->End(false);
    }
    return moved ? 1 : 0;
  }
  if (vtkFFDBindingKind::IsLimit(kind))
  {
    const bool moved = vtkFFDBindingKind::IsBlended(kind)
      ? this->DeformBlendedOnLimit(object, surface, output)
      : this->DeformOnLimit(object, surface, output);
    if (!moved)
    {
      this->LocalPlacement->End(false);
    }
    return moved ? 1 : 0;
  }
  vtkFFDBindingArrays::KindArrays binding;
  const bool isBlended = vtkFFDBindingKind::IsBlended(kind);
  std::string problem =
    vtkFFDBindingArrays::CheckSurface(surface, !this->CheckedTriangles->Holds(surface));
  if (problem.empty())
  {
    problem = vtkFFDBindingArrays::GetKindArrays(object, kind, binding, this->CheckedWeights.get());
  }
  if (problem.empty() && isBlended)
  {
    problem = vtkFFDBindingArrays::CheckPatches(surface);
  }
  if (!problem.empty())
  {
    this->CheckedTriangles->Forget();
    vtkErrorMacro(<< problem);
    return 0;
  }
  this->CheckedTriangles->Remember(surface);
  const std::string bound = vtkFFDBindingArrays::GetSignature(object);
  const std::string moved = vtkFFDBindingArrays::GetSignature(surface);
  if (bound != moved)
  {
    vtkErrorMacro(
      "the surface signature on port 1 does not match the binding: the object was bound to '"
      << (bound.empty() ? "(no FFDSignature)" : bound) << "' but the surface is '" << moved
      << "'; the moved control mesh needs the same connectivity, scheme and level");
    return 0;
  }

  MovedSurface movedSurface(surface);
  // Local update (paper section 3.4): when only some anchor triangles moved, the last output
  // with only their points placed again.
  std::unique_ptr<BlendedMove> blendedMove =
    isBlended ? std::make_unique<BlendedMove>(surface, movedSurface, binding) : nullptr;
  vtkDoubleArray* movedPoints =
    this->LocalPlacement->Begin(isBlended ? blendedMove->LocalSurface(movedSurface, surface)
                                          : MakeLocalSurface(movedSurface, surface),
      MakeLocalBinding(object, binding), *this->MovedPoints);
  const bool local = movedPoints != nullptr;
  if (!local)
  {
    movedPoints = this->MovedPoints->Get(numberOfPoints, 3);
  }
  MovePoints move(movedSurface, binding.Anchor->GetPointer(0), binding.Parameter->GetPointer(0),
    binding.Local->GetPointer(0), movedPoints->GetPointer(0));
  if (isBlended)
  {
    blendedMove->Moved = movedPoints->GetPointer(0);
    if (local)
    {
      this->NumberOfPlacedPoints = this->LocalPlacement->PlaceChanged(*blendedMove);
    }
    else
    {
      blendedMove->MoveAll(numberOfPoints);
      this->NumberOfPlacedPoints = numberOfPoints;
    }
    move.BadTriangles = blendedMove->BadTriangles.load();
    move.NonFinite = blendedMove->NonFinite.load();
  }
  else if (local)
  {
    this->NumberOfPlacedPoints = this->LocalPlacement->PlaceChanged(move);
  }
  else
  {
    // One loop, no progress blocks: a million points move in a few milliseconds. A point takes
    // about 10 ns, so threads pay off from some 65,000 points: the bunny's 35,000 move faster
    // in the calling thread.
    vtkFFDThreading::For(0, numberOfPoints, move, 4 * vtkFFDThreading::Grain);
    this->NumberOfPlacedPoints = numberOfPoints;
  }
  this->UpdateProgress(1.0);
  if (move.BadTriangles > 0)
  {
    vtkErrorMacro(<< move.BadTriangles << " points of '" << vtkFFDBindingKind::GetArrayName(kind, 0)
                  << "' name a triangle outside the surface's "
                  << movedSurface.GetNumberOfTriangles() << " triangles");
    return 0;
  }
  if (move.NonFinite > 0)
  {
    vtkErrorMacro(<< move.NonFinite << " points would move to NaN or infinite positions: their '"
                  << vtkFFDBindingKind::GetArrayName(kind, 1) << "' or '"
                  << vtkFFDBindingKind::GetArrayName(kind, 2)
                  << "' values are not finite or too large");
    return 0;
  }

  this->HandOut(object, movedPoints, output);
  return 1;
}

vtkDoubleArray* vtkFFDDeform::PrepareLimitPatches(vtkPointSet* object, vtkPolyData* surface)
{
  namespace names = vtkFFDBindingArrays;
  names::LimitSurface limit;
  const std::string problem = names::GetLimitSurface(surface, limit);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return nullptr;
  }
  const std::string signature = names::GetSignature(surface);
  if (signature != this->LimitPatchesSignature)
  {
    this->LimitPatchesSignature.clear();
    this->BlendedLimit.reset();
    if (!this->LimitPatches->Build(limit, vtkFFDAvailableMemory::Bytes()))
    {
      vtkErrorMacro(<< this->LimitPatches->Error());
      return nullptr;
    }
    this->LimitPatchesSignature = signature;
    std::vector<vtkIdType> vertices;
    this->LimitPatches->GetPatchVertices(this->LimitPatchOffsets, vertices);
    this->LimitPatchVertices = AsIdArray(vertices);
  }
  const std::string bound = names::GetSignature(object);
  const std::string boundPatches = names::GetFieldString(object, names::LimitSignatureName);
  const std::string movedPatches = this->LimitPatches->GetDescription();
  if (bound != signature || boundPatches != movedPatches)
  {
    vtkErrorMacro("the limit surface on port 1 does not match the limit binding: the object was "
                  "bound to '"
      << (bound.empty() ? "(no FFDSignature)" : bound) << "' with '"
      << (boundPatches.empty() ? std::string("(no ") + names::LimitSignatureName + ")"
                               : boundPatches)
      << "' but the surface is '" << signature << "' with '" << movedPatches
      << "'; the moved control mesh needs the same connectivity, scheme and level");
    return nullptr;
  }
  return limit.ControlPoints;
}

bool vtkFFDDeform::DeformOnLimit(vtkPointSet* object, vtkPolyData* surface, vtkPointSet* output)
{
  namespace names = vtkFFDBindingArrays;
  names::KindArrays binding;
  const std::string problem =
    names::GetKindArrays(object, vtkFFDBindingKind::NEAREST_LIMIT, binding);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  vtkDoubleArray* controlPoints = this->PrepareLimitPatches(object, surface);
  if (!controlPoints)
  {
    return false;
  }
  std::vector<double> patchPoints;
  this->LimitPatches->EvaluatePatchPoints(controlPoints->GetPointer(0), patchPoints);
  const vtkIdType numberOfPoints = object->GetNumberOfPoints();
  // Local update: only the points whose patch reads a changed patch point are placed again.
  const vtkFFDLocalPlacement::Surface patches =
    LimitLocalSurface(patchPoints, this->LimitPatches->GetNumberOfPatchPoints(),
      this->LimitPatchVertices, this->LimitPatchOffsets);
  vtkDoubleArray* movedPoints =
    this->LocalPlacement->Begin(patches, MakeLocalBinding(object, binding), *this->MovedPoints);
  const bool placeChanged = movedPoints != nullptr;
  if (!placeChanged)
  {
    movedPoints = this->MovedPoints->Get(numberOfPoints, 3);
  }
  MoveLimitPoints move{ *this->LimitPatches, patchPoints.data(), binding.Anchor->GetPointer(0),
    binding.Parameter->GetPointer(0), binding.Local->GetPointer(0), movedPoints->GetPointer(0) };
  if (placeChanged)
  {
    this->NumberOfPlacedPoints = this->LocalPlacement->PlaceChanged(move);
  }
  else
  {
    vtkFFDThreading::For(0, numberOfPoints, move);
    this->NumberOfPlacedPoints = numberOfPoints;
  }
  this->UpdateProgress(1.0);
  const std::string moveProblem =
    LimitProblems(move.Totals, this->LimitPatches->GetNumberOfPatches(), names::LimitPatchName,
      names::LimitParameterName, std::string("'") + names::LimitLocalName + "'");
  if (!moveProblem.empty())
  {
    vtkErrorMacro(<< moveProblem);
    return false;
  }
  this->HandOut(object, movedPoints, output);
  return true;
}

bool vtkFFDDeform::DeformBlendedOnLimit(
  vtkPointSet* object, vtkPolyData* surface, vtkPointSet* output)
{
  namespace names = vtkFFDBindingArrays;
  names::KindArrays binding;
  const std::string problem = names::GetKindArrays(
    object, vtkFFDBindingKind::BLENDED_LIMIT, binding, this->CheckedWeights.get());
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  vtkDoubleArray* controlPoints = this->PrepareLimitPatches(object, surface);
  if (!controlPoints)
  {
    return false;
  }
  if (!this->BlendedLimit)
  {
    this->BlendedLimit.reset(new vtkFFDBlendedLimit);
    this->BlendedLimit->Build(*this->LimitPatches);
    std::vector<vtkIdType> vertices;
    this->BlendedLimit->AnchorVertices(this->BlendedLimitOffsets, vertices);
    this->BlendedLimitVertices = AsIdArray(vertices);
  }

  std::vector<double> patchPoints, frames;
  this->LimitPatches->EvaluatePatchPoints(controlPoints->GetPointer(0), patchPoints);
  this->BlendedLimit->Frames(patchPoints.data(), frames);
  const vtkIdType numberOfPoints = object->GetNumberOfPoints();
  // Local update: only the points one of whose anchors reads a changed patch point.
  const vtkFFDLocalPlacement::Surface patches =
    LimitLocalSurface(patchPoints, this->LimitPatches->GetNumberOfPatchPoints(),
      this->BlendedLimitVertices, this->BlendedLimitOffsets);
  vtkDoubleArray* movedPoints =
    this->LocalPlacement->Begin(patches, MakeLocalBinding(object, binding), *this->MovedPoints);
  const bool placeChanged = movedPoints != nullptr;
  if (!placeChanged)
  {
    movedPoints = this->MovedPoints->Get(numberOfPoints, 3);
  }
  MoveBlendedLimitPoints move{ *this->BlendedLimit, patchPoints.data(), frames.data(),
    { binding.Anchors, binding.Anchor->GetPointer(0), binding.Parameter->GetPointer(0),
      binding.Local->GetPointer(0), binding.Weight->GetPointer(0) },
    movedPoints->GetPointer(0) };
  if (placeChanged)
  {
    this->NumberOfPlacedPoints = this->LocalPlacement->PlaceChanged(move);
  }
  else
  {
    // A point costs about K limit evaluations: small chunks balance the threads.
    vtkFFDThreading::For(0, numberOfPoints, move,
      std::max<vtkIdType>(64, vtkFFDThreading::Grain / (4 * std::max(1, binding.Anchors))));
    this->NumberOfPlacedPoints = numberOfPoints;
  }
  this->UpdateProgress(1.0);
  const std::string moveProblem =
    LimitProblems(move.Totals, this->LimitPatches->GetNumberOfPatches(), names::BlendLimitPatchName,
      names::BlendLimitParameterName,
      std::string("'") + names::BlendLimitLocalName + "' or '" + names::BlendLimitWeightName + "'");
  if (!moveProblem.empty())
  {
    vtkErrorMacro(<< moveProblem);
    return false;
  }
  this->HandOut(object, movedPoints, output);
  return true;
}

bool vtkFFDDeform::DeformInVolume(vtkPointSet* object, vtkPolyData* surface, vtkPointSet* output)
{
  const vtkIdType numberOfPoints = object->GetNumberOfPoints();
  if (!this->Volume)
  {
    // Made on first use: it owns a vtkFFDDeform of its own.
    this->Volume = std::make_unique<vtkFFDVolumeDeformation>();
  }
  vtkDoubleArray* movedPoints = this->MovedPoints->Get(numberOfPoints, 3);
  const std::string problem = this->Volume->Move(object, surface, movedPoints->GetPointer(0));
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  this->NumberOfPlacedPoints = numberOfPoints;
  this->UpdateProgress(1.0);
  this->HandOut(object, movedPoints, output);
  return true;
}

void vtkFFDDeform::HandOut(vtkPointSet* object, vtkDoubleArray* movedPoints, vtkPointSet* output)
{
  output->ShallowCopy(object);
  vtkNew<vtkPoints> points;
  points->SetData(movedPoints);
  output->SetPoints(points);
  this->MovedPoints->Seal();
  this->LocalPlacement->End(true);
}

void vtkFFDDeform::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPlacedPoints: " << this->NumberOfPlacedPoints << "\n";
}
