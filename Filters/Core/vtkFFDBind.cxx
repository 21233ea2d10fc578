// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDBind.h"

#include "vtkFFDAvailableMemory.h"
#include "vtkFFDBindingArrays.h"
#include "vtkFFDBindingKind.h"
#include "vtkFFDBlendedBinding.h"
#include "vtkFFDBlendedLimit.h"
#include "vtkFFDLimitBinding.h"
#include "vtkFFDLimitPatches.h"
#include "vtkFFDLocalFrame.h"
#include "vtkFFDSurfaceLocator.h"
#include "vtkFFDThreading.h"
#include "vtkFFDVolumeBinding.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <vector>

vtkStandardNewMacro(vtkFFDBind);

namespace
{
/// Binds a range of object points; records the lowest point id it could not bind.
struct BindPoints
{
  const vtkIdType* Order; // the points, nearby points next to each other
  vtkDataArray* Coordinates;
  const vtkFFDSurfaceLocator* Locator;
  const double* Normals;
  vtkIdType* Triangle;
  double* Barycentric;
  double* Local;
  std::atomic<vtkIdType> FirstFailure{ VTK_ID_MAX };
  std::atomic<vtkIdType> Failures{ 0 };

  void operator()(vtkIdType first, vtkIdType last)
  {
    vtkIdType hint = -1; // the previous point's triangle, near in space
    for (vtkIdType k = first; k < last; ++k)
    {
      const vtkIdType i = this->Order[k];
      double p[3];
      this->Coordinates->GetTuple(i, p);
      if (this->BindPoint(i, p, hint))
      {
        hint = this->Triangle[i];
      }
      else
      {
        ++this->Failures;
        vtkIdType known = this->FirstFailure.load();
        while (i < known && !this->FirstFailure.compare_exchange_weak(known, i))
        {
        }
      }
    }
  }

  bool BindPoint(vtkIdType i, const double p[3], vtkIdType hint)
  {
    vtkFFDSurfaceLocator::Nearest nearest;
    if (!this->Locator->FindNearest(p, hint, nearest))
    {
      return false;
    }
    const vtkIdType* corner = this->Locator->GetTriangle(nearest.Triangle);
    vtkFFDLocalFrame frame;
    frame.Set(this->Locator->GetPoint(corner[0]), this->Locator->GetPoint(corner[1]),
      this->Locator->GetPoint(corner[2]), this->Normals + 3 * corner[0],
      this->Normals + 3 * corner[1], this->Normals + 3 * corner[2], nearest.Weights[0],
      nearest.Weights[1]);
    this->Triangle[i] = nearest.Triangle;
    this->Barycentric[2 * i] = nearest.Weights[0];
    this->Barycentric[2 * i + 1] = nearest.Weights[1];
    return frame.ToLocal(p, this->Local + 3 * i);
  }
};

/**
 * The point ids in the order of the cells of a grid over their bounds (about 8 points a cell),
 * cell by cell, by a counting sort. Neighbours in this order are near in space, whatever the
 * order of the input (a shuffled point cloud), so each point's nearest triangle is a tight
 * bound for the next point's search.
 */
std::vector<vtkIdType> SpatialOrder(vtkDataArray* coordinates)
{
  const vtkIdType n = coordinates->GetNumberOfTuples();
  double bounds[6];
  coordinates->GetRange(bounds, 0);
  coordinates->GetRange(bounds + 2, 1);
  coordinates->GetRange(bounds + 4, 2);
  const double cells = std::max(1.0, std::cbrt(static_cast<double>(n) / 8.0));
  vtkIdType divisions[3];
  double scale[3];
  for (int a = 0; a < 3; ++a)
  {
    divisions[a] = static_cast<vtkIdType>(std::min(1024.0, cells));
    const double extent = bounds[2 * a + 1] - bounds[2 * a];
    scale[a] = extent > 0.0 ? (divisions[a] - 1e-9) / extent : 0.0;
  }
  std::vector<vtkIdType> cellOf(n), start(divisions[0] * divisions[1] * divisions[2] + 1, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    coordinates->GetTuple(i, p);
    vtkIdType index[3];
    for (int a = 0; a < 3; ++a)
    {
      index[a] = std::min(divisions[a] - 1,
        std::max<vtkIdType>(0, static_cast<vtkIdType>((p[a] - bounds[2 * a]) * scale[a])));
    }
    // Rows along x alternate direction, so consecutive cells stay adjacent.
    const vtkIdType row = index[1] + divisions[1] * index[2];
    const vtkIdType x = row % 2 == 0 ? index[0] : divisions[0] - 1 - index[0];
    cellOf[i] = x + divisions[0] * row;
    ++start[cellOf[i] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<vtkIdType> order(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    order[start[cellOf[i]]++] = i;
  }
  return order;
}

/// Binds a range of object points to the limit surface; records the lowest failure.
struct BindLimitPoints
{
  const vtkIdType* Order;
  vtkDataArray* Coordinates;
  const vtkFFDLimitBinding* Binding;
  vtkIdType* Patch;
  double* Parameter;
  double* Local;
  std::atomic<vtkIdType> FirstFailure{ VTK_ID_MAX };
  std::atomic<vtkIdType> Failures{ 0 };

  void operator()(vtkIdType first, vtkIdType last)
  {
    vtkIdType hint = -1;
    for (vtkIdType k = first; k < last; ++k)
    {
      const vtkIdType i = this->Order[k];
      double p[3];
      this->Coordinates->GetTuple(i, p);
      vtkFFDLimitBinding::Bound bound;
      if (this->Binding->Bind(p, hint, bound))
      {
        this->Patch[i] = bound.Patch;
        this->Parameter[2 * i] = bound.S;
        this->Parameter[2 * i + 1] = bound.T;
        std::copy(bound.Local, bound.Local + 3, this->Local + 3 * i);
        continue;
      }
      ++this->Failures;
      vtkIdType known = this->FirstFailure.load();
      while (i < known && !this->FirstFailure.compare_exchange_weak(known, i))
      {
      }
    }
  }
};

/// How many segments a side the limit binding's tessellation of a ptex face has: about as many
/// triangles as the level's surface.
int SegmentsPerSide(vtkPolyData* surface, const vtkFFDLimitPatches& patches)
{
  const double perFace = static_cast<double>(surface->GetNumberOfPolys()) /
    std::max(1, patches.GetNumberOfPtexFaces()) / (patches.IsTriangular() ? 1.0 : 2.0);
  return std::max(2, std::min(64, static_cast<int>(std::lround(std::sqrt(perFace)))));
}

template <typename ArrayType>
vtkNew<ArrayType> MakeArray(const char* name, int components, vtkIdType tuples)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

/// The point arrays of binding kind `kind` for `tuples` points with `anchors` slots each (1 for
/// the nearest kinds), named and sized as vtkFFDBindingKind says, their values unset.
vtkFFDBindingArrays::KindArrays MakeKindArrays(int kind, int anchors, vtkIdType tuples)
{
  const auto components = [&](int a)
  { return vtkFFDBindingKind::GetComponentsPerAnchor(kind, a) * anchors; };
  const auto name = [&](int a) { return vtkFFDBindingKind::GetArrayName(kind, a); };
  vtkFFDBindingArrays::KindArrays arrays;
  arrays.Kind = kind;
  arrays.Anchors = anchors;
  arrays.Anchor = MakeArray<vtkIdTypeArray>(name(0), components(0), tuples).Get();
  arrays.Parameter = MakeArray<vtkDoubleArray>(name(1), components(1), tuples).Get();
  arrays.Local = MakeArray<vtkDoubleArray>(name(2), components(2), tuples).Get();
  if (vtkFFDBindingKind::IsBlended(kind))
  {
    arrays.Weight = MakeArray<vtkDoubleArray>(name(3), components(3), tuples).Get();
  }
  return arrays;
}
}

bool vtkFFDBind::CheckObjectPoints(vtkPointSet* object)
{
  vtkDataArray* coordinates = object->GetPoints()->GetData();
  vtkIdType bad = 0, first = -1;
  for (vtkIdType i = 0; i < coordinates->GetNumberOfTuples(); ++i)
  {
    double p[3];
    coordinates->GetTuple(i, p);
    if (!vtkMath::IsFinite(p[0]) || !vtkMath::IsFinite(p[1]) || !vtkMath::IsFinite(p[2]))
    {
      first = bad++ == 0 ? i : first;
    }
  }
  if (bad > 0)
  {
    vtkErrorMacro(<< bad << " object points have NaN or infinite coordinates (the first is point "
                  << first << "); nothing was bound");
    return false;
  }
  return true;
}

/// The last binding, kept so that a change of InfluenceControlPoint alone binds nothing anew.
struct vtkFFDBind::vtkInternals
{
  vtkFFDBindingArrays::KindArrays Bound; // of the kind the mode and the surface chose
  // What the arrays were made from: the same objects, unmodified since, and settings.
  vtkWeakPointer<vtkPointSet> Object;
  vtkWeakPointer<vtkPolyData> Surface;
  vtkMTimeType ObjectTime = 0;
  vtkMTimeType SurfaceTime = 0;
  int Mode = NEAREST;
  double Width = 0.0;
  int Anchors = 0;
  int Resolution = 0;
  double Band = 0.0;

  // The volume binding's grid and node binding (volume mode; made on first use, since it owns
  // a vtkFFDBind of its own).
  std::unique_ptr<vtkFFDVolumeBinding> Volume;

  // The blended binding's search structures for the last surface, kept like Locator below.
  std::unique_ptr<vtkFFDBlendedBinding> BlendedLocator;
  vtkWeakPointer<vtkPolyData> BlendedSurface;
  vtkMTimeType BlendedSurfaceTime = 0;

  // The limit patches of the last limit surface (by signature) and the binding structure of
  // that surface, kept like Locator below.
  vtkFFDLimitPatches LimitPatches;
  std::string LimitPatchesSignature;
  std::unique_ptr<vtkFFDLimitBinding> LimitBinding;
  // For blended limit anchors: the faces of those patches and the rest surface's patch points.
  std::unique_ptr<vtkFFDBlendedLimit> BlendedLimitFaces;
  std::vector<double> BlendedLimitPoints;
  vtkWeakPointer<vtkPolyData> LimitSurface;
  vtkMTimeType LimitSurfaceTime = 0;

  // The closest-point structure of the last surface, kept while that surface is unchanged, so
  // a new or modified object (a time series of objects, another object on the same control
  // mesh) does not build it again.
  std::unique_ptr<vtkFFDSurfaceLocator> Locator;
  vtkNew<vtkDoubleArray> Normals;
  vtkWeakPointer<vtkPolyData> LocatorSurface;
  vtkMTimeType LocatorSurfaceTime = 0;

  bool Holds(vtkPointSet* object, vtkPolyData* surface, const vtkFFDBind* bind) const
  {
    const bool sameSettings = this->Mode == bind->BindingMode &&
      (this->Mode == NEAREST ||
        (this->Mode == BLENDED && this->Width == bind->BlendWidth &&
          this->Anchors == bind->MaximumAnchors) ||
        (this->Mode == VOLUME && this->Resolution == bind->VolumeResolution &&
          this->Band == bind->VolumeBand));
    const bool bound = this->Bound.Anchor || this->Bound.Kind == vtkFFDBindingKind::VOLUME;
    return bound && sameSettings && this->Object == object && this->Surface == surface &&
      this->ObjectTime == object->GetMTime() && this->SurfaceTime == surface->GetMTime();
  }

  void Remember(vtkPointSet* object, vtkPolyData* surface, const vtkFFDBind* bind)
  {
    this->Object = object;
    this->Surface = surface;
    this->ObjectTime = object->GetMTime();
    this->SurfaceTime = surface->GetMTime();
    this->Mode = bind->BindingMode;
    this->Width = bind->BlendWidth;
    this->Anchors = bind->MaximumAnchors;
    this->Resolution = bind->VolumeResolution;
    this->Band = bind->VolumeBand;
  }

  bool HoldsLocator(vtkPolyData* surface) const
  {
    return this->Locator && this->LocatorSurface == surface &&
      this->LocatorSurfaceTime == surface->GetMTime();
  }
};

bool vtkFFDBind::AddInfluence(vtkPolyData* surface, vtkPointSet* output)
{
  vtkFFDBindingArrays::Stencils stencils;
  const std::string problem = vtkFFDBindingArrays::GetStencils(surface, stencils);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  const vtkIdType controlPoints = stencils.ControlPointCount->GetValue(0);
  const vtkIdType k = this->InfluenceControlPoint;
  if (k >= controlPoints)
  {
    vtkErrorMacro("InfluenceControlPoint is " << k << " but the control mesh has " << controlPoints
                                              << " points");
    return false;
  }
  // A nearest binding is one anchor of weight 1; a blended one K, ended by triangle -1.
  const vtkFFDBindingArrays::KindArrays& bound = this->Internals->Bound;
  const int anchors = bound.Anchors;
  const vtkIdType* triangle = bound.Anchor->GetPointer(0);
  const double* barycentric = bound.Parameter->GetPointer(0);
  const double* weight = bound.Weight ? bound.Weight->GetPointer(0) : nullptr;
  vtkCellArray* triangles = surface->GetPolys();
  const vtkIdType n = output->GetNumberOfPoints();
  auto influence = MakeArray<vtkDoubleArray>(vtkFFDBindingArrays::InfluenceName, 1, n);
  vtkFFDThreading::For(0, n,
    [&](vtkIdType first, vtkIdType last)
    {
      vtkNew<vtkIdList> corners;
      for (vtkIdType i = first; i < last; ++i)
      {
        double sum = 0.0;
        for (vtkIdType j = anchors * i; j < anchors * (i + 1) && triangle[j] >= 0; ++j)
        {
          triangles->GetCellAtId(triangle[j], corners);
          const double b0 = barycentric[2 * j], b1 = barycentric[2 * j + 1];
          sum += (weight ? weight[j] : 1.0) *
            (b0 * stencils.Weight(corners->GetId(0), k) +
              b1 * stencils.Weight(corners->GetId(1), k) +
              (1.0 - b0 - b1) * stencils.Weight(corners->GetId(2), k));
        }
        influence->SetValue(i, sum);
      }
    });
  output->GetPointData()->AddArray(influence);
  return true;
}

vtkFFDBind::vtkFFDBind()
  : Internals(new vtkInternals)
{
}

vtkFFDBind::~vtkFFDBind() = default;

bool vtkFFDBind::PrepareLocator(vtkPolyData* surface)
{
  vtkInternals& internals = *this->Internals;
  if (internals.HoldsLocator(surface))
  {
    return true;
  }
  internals.Locator.reset(new vtkFFDSurfaceLocator);
  internals.LocatorSurface = nullptr;
  if (!internals.Locator->Build(surface))
  {
    vtkErrorMacro(<< internals.Locator->Error());
    internals.Locator.reset();
    return false;
  }
  internals.Normals->DeepCopy(surface->GetPointData()->GetArray(vtkFFDBindingArrays::NormalsName));
  internals.LocatorSurface = surface;
  internals.LocatorSurfaceTime = surface->GetMTime();
  ++this->NumberOfLocatorBuilds;
  return true;
}

bool vtkFFDBind::PrepareBlended(vtkPolyData* surface)
{
  vtkInternals& internals = *this->Internals;
  if (internals.BlendedLocator && internals.BlendedSurface == surface &&
    internals.BlendedSurfaceTime == surface->GetMTime())
  {
    return true;
  }
  internals.BlendedSurface = nullptr;
  internals.BlendedLocator.reset(new vtkFFDBlendedBinding);
  if (!internals.BlendedLocator->Prepare(surface))
  {
    vtkErrorMacro(<< internals.BlendedLocator->Error());
    internals.BlendedLocator.reset();
    return false;
  }
  internals.BlendedSurface = surface;
  internals.BlendedSurfaceTime = surface->GetMTime();
  ++this->NumberOfLocatorBuilds;
  return true;
}

bool vtkFFDBind::BindBlended(vtkPointSet* object, vtkPolyData* surface)
{
  namespace names = vtkFFDBindingArrays;
  vtkInternals& internals = *this->Internals;
  const vtkIdType n = object->GetNumberOfPoints();
  const int k = this->MaximumAnchors;
  // On a limit surface the same slots hold limit anchors: patch, (s, t), local, weight.
  const bool limit = names::HasLimitSurface(surface);
  const vtkFFDBindingArrays::KindArrays arrays =
    MakeKindArrays(limit ? vtkFFDBindingKind::BLENDED_LIMIT : vtkFFDBindingKind::BLENDED, k, n);
  if (limit && !this->PrepareBlendedLimit(surface))
  {
    return false;
  }
  if (n > 0)
  {
    if (!this->PrepareBlended(surface))
    {
      return false;
    }
    if (limit &&
      !internals.BlendedLocator->UseLimit(
        *internals.BlendedLimitFaces, internals.BlendedLimitPoints.data()))
    {
      vtkErrorMacro(<< internals.BlendedLocator->Error());
      return false;
    }
    const vtkFFDBlendedBinding::Anchors all{ arrays.Anchor->GetPointer(0),
      arrays.Parameter->GetPointer(0), arrays.Local->GetPointer(0), arrays.Weight->GetPointer(0) };
    vtkIdType first = -1;
    const vtkIdType failures =
      internals.BlendedLocator->BindAll(this, object->GetPoints()->GetData(),
        SpatialOrder(object->GetPoints()->GetData()), this->BlendWidth, k, all, first);
    if (failures > 0)
    {
      vtkErrorMacro(<< failures << " object points could not be bound (the first is point " << first
                    << "): no anchor was found, or the surface normal lies in the "
                    << "plane of every anchor's triangle");
      return false;
    }
  }
  internals.Bound = arrays;
  return true;
}

vtkDoubleArray* vtkFFDBind::PrepareLimitPatches(vtkPolyData* surface)
{
  vtkInternals& internals = *this->Internals;
  vtkFFDBindingArrays::LimitSurface limit;
  const std::string problem = vtkFFDBindingArrays::GetLimitSurface(surface, limit);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return nullptr;
  }
  const std::string signature = vtkFFDBindingArrays::GetSignature(surface);
  if (signature != internals.LimitPatchesSignature)
  {
    internals.LimitPatchesSignature.clear();
    internals.BlendedLimitFaces.reset();
    if (!internals.LimitPatches.Build(limit, vtkFFDAvailableMemory::Bytes()))
    {
      vtkErrorMacro(<< internals.LimitPatches.Error());
      return nullptr;
    }
    internals.LimitPatchesSignature = signature;
  }
  return limit.ControlPoints;
}

bool vtkFFDBind::PrepareBlendedLimit(vtkPolyData* surface)
{
  vtkInternals& internals = *this->Internals;
  vtkDoubleArray* controlPoints = this->PrepareLimitPatches(surface);
  if (!controlPoints)
  {
    return false;
  }
  if (!internals.BlendedLimitFaces)
  {
    internals.BlendedLimitFaces.reset(new vtkFFDBlendedLimit);
    internals.BlendedLimitFaces->Build(internals.LimitPatches);
  }
  internals.LimitPatches.EvaluatePatchPoints(
    controlPoints->GetPointer(0), internals.BlendedLimitPoints);
  return true;
}

bool vtkFFDBind::PrepareLimit(vtkPolyData* surface)
{
  vtkInternals& internals = *this->Internals;
  if (internals.LimitBinding && internals.LimitSurface == surface &&
    internals.LimitSurfaceTime == surface->GetMTime())
  {
    return true;
  }
  internals.LimitSurface = nullptr;
  internals.LimitBinding.reset();
  vtkDoubleArray* controlPoints = this->PrepareLimitPatches(surface);
  if (!controlPoints)
  {
    return false;
  }
  std::unique_ptr<vtkFFDLimitBinding> binding(new vtkFFDLimitBinding);
  if (!binding->Prepare(internals.LimitPatches, controlPoints->GetPointer(0),
        SegmentsPerSide(surface, internals.LimitPatches)))
  {
    vtkErrorMacro(<< binding->Error());
    return false;
  }
  internals.LimitBinding = std::move(binding);
  internals.LimitSurface = surface;
  internals.LimitSurfaceTime = surface->GetMTime();
  ++this->NumberOfLocatorBuilds;
  return true;
}

bool vtkFFDBind::BindLimit(vtkPointSet* object, vtkPolyData* surface)
{
  vtkInternals& internals = *this->Internals;
  const vtkIdType n = object->GetNumberOfPoints();
  const vtkFFDBindingArrays::KindArrays arrays =
    MakeKindArrays(vtkFFDBindingKind::NEAREST_LIMIT, 1, n);
  if (!this->PrepareLimit(surface))
  {
    return false;
  }
  if (n > 0)
  {
    const std::vector<vtkIdType> order = SpatialOrder(object->GetPoints()->GetData());
    BindLimitPoints bind{ order.data(), object->GetPoints()->GetData(),
      internals.LimitBinding.get(), arrays.Anchor->GetPointer(0), arrays.Parameter->GetPointer(0),
      arrays.Local->GetPointer(0) };
    vtkFFDThreading::ForInBlocks(this, n, bind);
    if (bind.Failures > 0)
    {
      vtkErrorMacro(<< bind.Failures << " object points could not be bound to the limit surface "
                    << "(the first is point " << bind.FirstFailure
                    << "): no nearest point was found, or the limit tangents are parallel there");
      return false;
    }
  }
  internals.Bound = arrays;
  return true;
}

bool vtkFFDBind::AddLimitInfluence(vtkPointSet* output)
{
  const vtkInternals& internals = *this->Internals;
  const vtkFFDLimitPatches& patches = internals.LimitPatches;
  const vtkIdType k = this->InfluenceControlPoint;
  if (k >= patches.GetNumberOfControlPoints())
  {
    vtkErrorMacro("InfluenceControlPoint is " << k << " but the control mesh has "
                                              << patches.GetNumberOfControlPoints() << " points");
    return false;
  }
  // The weight of control point k at a limit point is the limit surface of the control
  // "points" (1, 0, 0) at k and 0 elsewhere, read in x.
  std::vector<double> unit(3 * patches.GetNumberOfControlPoints(), 0.0), patchPoints;
  unit[3 * k] = 1.0;
  patches.EvaluatePatchPoints(unit.data(), patchPoints);
  const vtkIdType n = output->GetNumberOfPoints();
  auto influence = MakeArray<vtkDoubleArray>(vtkFFDBindingArrays::InfluenceName, 1, n);
  // A limit binding is one anchor of weight 1; a blended one K, ended by patch -1.
  const vtkFFDBindingArrays::KindArrays& bound = internals.Bound;
  const int anchors = bound.Anchors;
  const vtkIdType* patch = bound.Anchor->GetPointer(0);
  const double* parameter = bound.Parameter->GetPointer(0);
  const double* weight = bound.Weight ? bound.Weight->GetPointer(0) : nullptr;
  vtkFFDThreading::For(0, n,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = first; i < last; ++i)
      {
        double sum = 0.0;
        for (vtkIdType j = anchors * i; j < anchors * (i + 1) && patch[j] >= 0; ++j)
        {
          vtkFFDLimitPatches::Sample sample;
          patches.Evaluate(patchPoints.data(), static_cast<int>(patch[j]), parameter[2 * j],
            parameter[2 * j + 1], sample, false);
          sum += (weight ? weight[j] : 1.0) * sample.P[0];
        }
        influence->SetValue(i, sum);
      }
    });
  output->GetPointData()->AddArray(influence);
  return true;
}

bool vtkFFDBind::BindObject(vtkPointSet* object, vtkPolyData* surface)
{
  vtkInternals& internals = *this->Internals;
  internals.Bound = vtkFFDBindingArrays::KindArrays();
  const vtkIdType numberOfPoints = object->GetNumberOfPoints();
  if (numberOfPoints > 0 && !this->CheckObjectPoints(object))
  {
    return false;
  }
  bool boundInVolume = false;
  if (this->BindingMode == VOLUME && numberOfPoints > 0 &&
    !this->BindVolume(surface, boundInVolume))
  {
    return false;
  }
  if (boundInVolume)
  {
    internals.Remember(object, surface, this);
    ++this->NumberOfBindings;
    return true;
  }
  if (this->BindingMode != BLENDED && vtkFFDBindingArrays::HasLimitSurface(surface))
  {
    if (!this->BindLimit(object, surface))
    {
      return false;
    }
    internals.Remember(object, surface, this);
    ++this->NumberOfBindings;
    return true;
  }
  if (this->BindingMode == BLENDED)
  {
    if (!this->BindBlended(object, surface))
    {
      return false;
    }
    internals.Remember(object, surface, this);
    ++this->NumberOfBindings;
    return true;
  }
  const vtkFFDBindingArrays::KindArrays arrays =
    MakeKindArrays(vtkFFDBindingKind::NEAREST, 1, numberOfPoints);
  if (numberOfPoints > 0)
  {
    if (!this->PrepareLocator(surface))
    {
      return false;
    }
    const std::vector<vtkIdType> order = SpatialOrder(object->GetPoints()->GetData());
    BindPoints bind{ order.data(), object->GetPoints()->GetData(), internals.Locator.get(),
      internals.Normals->GetPointer(0), arrays.Anchor->GetPointer(0),
      arrays.Parameter->GetPointer(0), arrays.Local->GetPointer(0) };
    vtkFFDThreading::ForInBlocks(this, numberOfPoints, bind);
    if (bind.Failures > 0)
    {
      vtkErrorMacro(<< bind.Failures << " object points could not be bound (the first is point "
                    << bind.FirstFailure << "): no nearest surface point was found, or the "
                    << "surface normal there lies in its triangle's plane");
      return false;
    }
  }
  internals.Bound = arrays;
  internals.Remember(object, surface, this);
  ++this->NumberOfBindings;
  return true;
}

bool vtkFFDBind::BindVolume(vtkPolyData* surface, bool& bound)
{
  bound = false;
  if (!vtkFFDVolumeBinding::IsClosed(surface))
  {
    vtkWarningMacro("the control surface is open (it has boundary edges), so it has no inside "
                    "to fill: the object is bound by the nearest rule instead of the volume");
    return true;
  }
  if (!this->PrepareLocator(surface))
  {
    return false;
  }
  if (!this->Internals->Volume)
  {
    this->Internals->Volume = std::make_unique<vtkFFDVolumeBinding>();
  }
  const std::string problem = this->Internals->Volume->Bind(
    surface, *this->Internals->Locator, this->VolumeResolution, this->VolumeBand, this);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  this->Internals->Bound.Kind = vtkFFDBindingKind::VOLUME;
  bound = true;
  return true;
}

int vtkFFDBind::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* object = vtkPointSet::GetData(inputVector[0]);
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[1]);
  vtkPointSet* output = vtkPointSet::GetData(outputVector);
  output->Initialize();

  const std::string surfaceProblem = vtkFFDBindingArrays::CheckSurface(surface);
  if (!surfaceProblem.empty())
  {
    vtkErrorMacro(<< surfaceProblem);
    return 0;
  }
  if (!this->Internals->Holds(object, surface, this) && !this->BindObject(object, surface))
  {
    return 0;
  }

  output->ShallowCopy(object);
  const vtkFFDBindingArrays::KindArrays& bound = this->Internals->Bound;
  // An object bound before (of any kind) carries its old binding: only the new one goes out.
  for (int kind = 0; kind < vtkFFDBindingKind::NUMBER_OF_KINDS; ++kind)
  {
    for (int a = 0; a < vtkFFDBindingKind::GetNumberOfArrays(kind); ++a)
    {
      output->GetPointData()->RemoveArray(vtkFFDBindingKind::GetArrayName(kind, a));
    }
  }
  vtkFFDVolumeBinding::Remove(output);
  if (bound.Kind == vtkFFDBindingKind::VOLUME)
  {
    this->Internals->Volume->Write(output);
  }
  for (int a = 0; bound.Kind != vtkFFDBindingKind::VOLUME &&
       a < vtkFFDBindingKind::GetNumberOfArrays(bound.Kind);
       ++a)
  {
    output->GetPointData()->AddArray(bound.Get(a));
  }
  if (vtkFFDBindingKind::IsBlended(bound.Kind))
  {
    vtkFFDBindingArrays::SetBlendWidth(output, this->BlendWidth);
  }
  if (vtkFFDBindingKind::IsLimit(bound.Kind))
  {
    vtkFFDBindingArrays::SetFieldString(output, vtkFFDBindingArrays::LimitSignatureName,
      this->Internals->LimitPatches.GetDescription());
  }
  vtkFFDBindingArrays::SetSignature(output, vtkFFDBindingArrays::GetSignature(surface));
  if (this->InfluenceControlPoint >= 0 && bound.Kind == vtkFFDBindingKind::VOLUME)
  {
    const std::string problem =
      this->Internals->Volume->AddInfluence(output, this->InfluenceControlPoint);
    if (!problem.empty())
    {
      vtkErrorMacro(<< problem);
      output->Initialize();
      return 0;
    }
    return 1;
  }
  const bool influence = this->InfluenceControlPoint >= 0 &&
    (vtkFFDBindingKind::IsLimit(bound.Kind) ? this->AddLimitInfluence(output)
                                            : this->AddInfluence(surface, output));
  if (this->InfluenceControlPoint >= 0 && !influence)
  {
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkFFDBind::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* modes[] = { "Nearest", "Blended", "Volume" };
  os << indent << "BindingMode: " << modes[this->BindingMode] << "\n";
  os << indent << "VolumeResolution: " << this->VolumeResolution << "\n";
  os << indent << "VolumeBand: " << this->VolumeBand << "\n";
  os << indent << "BlendWidth: " << this->BlendWidth << "\n";
  os << indent << "MaximumAnchors: " << this->MaximumAnchors << "\n";
  os << indent << "InfluenceControlPoint: " << this->InfluenceControlPoint << "\n";
  os << indent << "NumberOfBindings: " << this->NumberOfBindings << "\n";
  os << indent << "NumberOfLocatorBuilds: " << this->NumberOfLocatorBuilds << "\n";
}
