// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDSurfaceLocator.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkFFDThreading.h"
#include "vtkMath.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace
{
/// Farthest distance from the surface's centre, in each axis, at which a point or a surface
/// vertex is searched: squared distances and float coordinates stay well inside their ranges.
constexpr double MaximumExtent = 1e30;

/// Set when the process exits. vtkFFDBind keeps its last locator, and ParaView destroys its
/// filters during the exit, after Embree's own static objects (its mutexes): releasing a scene
/// then aborts the process. Locators destroyed after this is set leave their scenes to the exit.
std::atomic<bool> ProcessExiting{ false };

void MarkProcessExiting()
{
  ProcessExiting = true;
}

/// One Embree device for the process: making one starts a thread pool, which costs more than
/// binding a small object. Each locator holds a reference; this one is never released. The exit
/// handler is registered after Embree's static objects exist, so it runs before they are gone.
RTCDevice SharedDevice()
{
  static RTCDevice device = []
  {
    RTCDevice created = rtcNewDevice(nullptr);
    std::atexit(MarkProcessExiting);
    return created;
  }();
  return device;
}

/**
 * Closest point of triangle (a, b, c) to p, as barycentric weights of a, b, c (Voronoi regions
 * of the corners, edges and face, in the manner of Ericson's Real-Time Collision Detection).
 */
void ClosestOnTriangle(
  const double p[3], const double a[3], const double b[3], const double c[3], double weights[3])
{
  double ab[3], ac[3], ap[3];
  for (int i = 0; i < 3; ++i)
  {
    ab[i] = b[i] - a[i];
    ac[i] = c[i] - a[i];
    ap[i] = p[i] - a[i];
  }
  const double d1 = vtkMath::Dot(ab, ap), d2 = vtkMath::Dot(ac, ap);
  auto set = [&](double wa, double wb, double wc)
  {
    weights[0] = wa;
    weights[1] = wb;
    weights[2] = wc;
  };
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return set(1.0, 0.0, 0.0);
  }
  double bp[3] = { p[0] - b[0], p[1] - b[1], p[2] - b[2] };
  const double d3 = vtkMath::Dot(ab, bp), d4 = vtkMath::Dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return set(0.0, 1.0, 0.0);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double t = d1 / (d1 - d3);
    return set(1.0 - t, t, 0.0);
  }
  double cp[3] = { p[0] - c[0], p[1] - c[1], p[2] - c[2] };
  const double d5 = vtkMath::Dot(ab, cp), d6 = vtkMath::Dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return set(0.0, 0.0, 1.0);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double t = d2 / (d2 - d6);
    return set(1.0 - t, 0.0, t);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return set(0.0, 1.0 - t, t);
  }
  const double denominator = 1.0 / (va + vb + vc);
  const double v = vb * denominator, w = vc * denominator;
  set(1.0 - v - w, v, w);
}
}

/// The state of one query, passed to Embree's callback.
struct vtkFFDSurfaceLocator::Query
{
  const vtkFFDSurfaceLocator* Locator;
  double Point[3];
  Nearest Best;
};

vtkFFDSurfaceLocator::vtkFFDSurfaceLocator() = default;

vtkFFDSurfaceLocator::~vtkFFDSurfaceLocator()
{
  if (ProcessExiting)
  {
    return; // Embree may be gone already (see ProcessExiting); the exit frees the memory
  }
  if (this->Scene)
  {
    rtcReleaseScene(this->Scene);
  }
  if (this->Device)
  {
    rtcReleaseDevice(this->Device);
  }
}

bool vtkFFDSurfaceLocator::Build(vtkPolyData* surface)
{
  // The gate before Embree, which reads whatever the indices point at and builds nothing
  // sensible from NaN: every check is made here, whatever the caller checked already.
  std::ostringstream why;
  const vtkIdType numberOfPoints = surface->GetNumberOfPoints();
  this->Points.resize(3 * numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double* p = &this->Points[3 * i];
    surface->GetPoints()->GetData()->GetTuple(i, p);
    if (!vtkMath::IsFinite(p[0]) || !vtkMath::IsFinite(p[1]) || !vtkMath::IsFinite(p[2]))
    {
      why << "surface point " << i << " has a NaN or infinite coordinate";
      this->ErrorMessage = why.str();
      return false;
    }
  }
  this->Triangles.clear();
  vtkCellArray* polys = surface->GetPolys();
  const vtkIdType cells = polys ? polys->GetNumberOfCells() : 0;
  if (cells == 0 || cells > static_cast<vtkIdType>(std::numeric_limits<unsigned int>::max()) ||
    numberOfPoints > static_cast<vtkIdType>(std::numeric_limits<unsigned int>::max()))
  {
    why << "the surface has " << cells << " triangles and " << numberOfPoints
        << " points; Embree needs at least one triangle and at most 2^32 of each";
    this->ErrorMessage = why.str();
    return false;
  }
  this->Triangles.reserve(3 * cells);
  auto iter = vtk::TakeSmartPointer(polys->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    iter->GetCurrentCell(size, ids);
    const bool inRange = std::all_of(
      ids, ids + size, [numberOfPoints](vtkIdType id) { return id >= 0 && id < numberOfPoints; });
    if (size != 3 || !inRange)
    {
      why << "surface cell " << iter->GetCurrentCellId()
          << (size != 3 ? " is not a triangle" : " refers to a point id out of range");
      this->ErrorMessage = why.str();
      return false;
    }
    this->Triangles.insert(this->Triangles.end(), ids, ids + 3);
  }
  const vtkIdType numberOfTriangles = static_cast<vtkIdType>(this->Triangles.size() / 3);

  double bounds[6];
  surface->GetPoints()->GetBounds(bounds);
  double extent = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    this->Center[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
    extent = std::max(extent, bounds[2 * i + 1] - bounds[2 * i]);
  }
  // Float rounding of recentred coordinates is below 2^-23 of the extent; pad well above it.
  this->RadiusPadding = 1e-5 * extent + std::numeric_limits<double>::min();
  if (!(extent < MaximumExtent))
  {
    why << "the surface spans " << extent << ", more than the single precision of Embree "
        << "can search (" << MaximumExtent << ")";
    this->ErrorMessage = why.str();
    return false;
  }

  this->Device = SharedDevice();
  if (this->Device)
  {
    rtcRetainDevice(this->Device);
  }
  if (!this->Device)
  {
    this->ErrorMessage = "Embree could not create a device";
    return false;
  }
  this->Scene = rtcNewScene(this->Device);
  RTCGeometry geometry = rtcNewGeometry(this->Device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree pads the buffers it allocates itself, as its SIMD loads need.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
    RTC_FORMAT_FLOAT3, 3 * sizeof(float), static_cast<size_t>(numberOfPoints)));
  auto* indices =
    static_cast<unsigned int*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0,
      RTC_FORMAT_UINT3, 3 * sizeof(unsigned int), static_cast<size_t>(numberOfTriangles)));
  if (!vertices || !indices)
  {
    rtcReleaseGeometry(geometry);
    this->ErrorMessage = "Embree could not allocate the surface buffers";
    return false;
  }
  for (vtkIdType i = 0; i < 3 * numberOfPoints; ++i)
  {
    vertices[i] = static_cast<float>(this->Points[i] - this->Center[i % 3]);
  }
  this->HasArea.resize(numberOfTriangles);
  for (vtkIdType t = 0; t < numberOfTriangles; ++t)
  {
    const vtkIdType* corner = &this->Triangles[3 * t];
    double e1[3], e2[3], normal[3];
    for (int i = 0; i < 3; ++i)
    {
      indices[3 * t + i] = static_cast<unsigned int>(corner[i]);
      e1[i] = this->Points[3 * corner[1] + i] - this->Points[3 * corner[0] + i];
      e2[i] = this->Points[3 * corner[2] + i] - this->Points[3 * corner[0] + i];
    }
    vtkMath::Cross(e1, e2, normal);
    this->HasArea[t] = vtkMath::Norm(normal) > 0.0;
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(this->Scene, geometry);
  rtcReleaseGeometry(geometry);
  // Embree builds on TBB: as many threads as the filters' loops get.
  vtkFFDThreading::Run([this] { rtcCommitScene(this->Scene); });
  if (rtcGetDeviceError(this->Device) != RTC_ERROR_NONE)
  {
    this->ErrorMessage = "Embree failed to build the search structure of the surface";
    return false;
  }

  return true;
}

bool vtkFFDSurfaceLocator::VisitTriangle(RTCPointQueryFunctionArguments* args)
{
  auto* query = static_cast<Query*>(args->userPtr);
  const vtkFFDSurfaceLocator* self = query->Locator;
  const vtkIdType t = static_cast<vtkIdType>(args->primID);
  if (!self->HasArea[t])
  {
    return false;
  }
  double weights[3];
  const double distance2 = self->Distance2ToTriangle(query->Point, t, weights);
  Nearest& best = query->Best;
  if (best.Triangle >= 0 &&
    (distance2 > best.Distance2 || (distance2 == best.Distance2 && t > best.Triangle)))
  {
    return false;
  }
  best.Triangle = t;
  best.Weights[0] = weights[0];
  best.Weights[1] = weights[1];
  best.Distance2 = distance2;
  args->query->radius = self->PaddedRadius(distance2);
  return true;
}

float vtkFFDSurfaceLocator::PaddedRadius(double distance2) const
{
  // Relative padding for the float rounding of the query point and radius, absolute padding
  // for that of the scene.
  return static_cast<float>((std::sqrt(distance2) + this->RadiusPadding) * (1.0 + 1e-5));
}

double vtkFFDSurfaceLocator::Distance2ToTriangle(
  const double p[3], vtkIdType t, double weights[3]) const
{
  const vtkIdType* corner = this->GetTriangle(t);
  const double *a = this->GetPoint(corner[0]), *b = this->GetPoint(corner[1]),
               *c = this->GetPoint(corner[2]);
  ClosestOnTriangle(p, a, b, c, weights);
  double distance2 = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const double q = weights[0] * a[i] + weights[1] * b[i] + weights[2] * c[i];
    distance2 += (p[i] - q) * (p[i] - q);
  }
  return distance2;
}

bool vtkFFDSurfaceLocator::FindNearest(const double p[3], vtkIdType hint, Nearest& nearest) const
{
  // A point Embree cannot place in single precision (or NaN) is refused, never guessed at.
  if (!this->InReach(p))
  {
    nearest = Nearest();
    return false;
  }
  // Any surface point bounds the distance to the surface: the hint triangle (the answer for a
  // nearby point) usually bounds it tightly. The answer does not depend on the bound: every
  // triangle within it is visited and ties go to the lowest id.
  const bool useHint =
    hint >= 0 && hint < static_cast<vtkIdType>(this->HasArea.size()) && this->HasArea[hint];
  double weights[3];
  const float radius = useHint ? this->PaddedRadius(this->Distance2ToTriangle(p, hint, weights))
                               : std::numeric_limits<float>::infinity();
  return this->Search(p, radius, nearest) ||
    (useHint && this->Search(p, std::numeric_limits<float>::infinity(), nearest));
}

bool vtkFFDSurfaceLocator::Search(const double p[3], float radius, Nearest& nearest) const
{
  Query query{ this, { p[0], p[1], p[2] }, Nearest() };
  this->PointQuery(p, radius, &vtkFFDSurfaceLocator::VisitTriangle, &query);
  nearest = query.Best;
  return nearest.Triangle >= 0 && vtkMath::IsFinite(nearest.Distance2) &&
    vtkMath::IsFinite(nearest.Weights[0]) && vtkMath::IsFinite(nearest.Weights[1]);
}

/// The state of one FindWithin() query, passed to Embree's callback.
struct vtkFFDSurfaceLocator::Gather
{
  const vtkFFDSurfaceLocator* Locator;
  double Point[3];
  double Radius2;
  std::vector<Nearest>* Found;
};

bool vtkFFDSurfaceLocator::GatherTriangle(RTCPointQueryFunctionArguments* args)
{
  auto* gather = static_cast<Gather*>(args->userPtr);
  const vtkFFDSurfaceLocator* self = gather->Locator;
  const vtkIdType t = static_cast<vtkIdType>(args->primID);
  if (!self->HasArea[t])
  {
    return false;
  }
  double weights[3];
  const double distance2 = self->Distance2ToTriangle(gather->Point, t, weights);
  if (distance2 <= gather->Radius2)
  {
    Nearest found;
    found.Triangle = t;
    found.Weights[0] = weights[0];
    found.Weights[1] = weights[1];
    found.Distance2 = distance2;
    gather->Found->push_back(found);
  }
  return false;
}

void vtkFFDSurfaceLocator::FindWithin(
  const double p[3], double radius, std::vector<Nearest>& found) const
{
  if (!this->InReach(p))
  {
    return;
  }
  Gather gather{ this, { p[0], p[1], p[2] }, radius * radius, &found };
  this->PointQuery(
    p, this->PaddedRadius(radius * radius), &vtkFFDSurfaceLocator::GatherTriangle, &gather);
}

/// The state of one VisitWithin() query, passed to Embree's callback.
struct vtkFFDSurfaceLocator::Narrowing
{
  const vtkFFDSurfaceLocator* Locator;
  Visitor* Caller;
  double Radius;
};

bool vtkFFDSurfaceLocator::NarrowTriangle(RTCPointQueryFunctionArguments* args)
{
  auto* narrowing = static_cast<Narrowing*>(args->userPtr);
  const vtkIdType t = static_cast<vtkIdType>(args->primID);
  if (!narrowing->Locator->HasArea[t])
  {
    return false;
  }
  const double radius = narrowing->Caller->Visit(t);
  if (!(radius < narrowing->Radius))
  {
    return false;
  }
  narrowing->Radius = radius;
  args->query->radius = narrowing->Locator->PaddedRadius(radius * radius);
  return true;
}

void vtkFFDSurfaceLocator::VisitWithin(const double p[3], double radius, Visitor& visitor) const
{
  if (!this->InReach(p))
  {
    return;
  }
  Narrowing narrowing{ this, &visitor, radius };
  this->PointQuery(
    p, this->PaddedRadius(radius * radius), &vtkFFDSurfaceLocator::NarrowTriangle, &narrowing);
}

bool vtkFFDSurfaceLocator::InReach(const double p[3]) const
{
  for (int i = 0; i < 3; ++i)
  {
    if (!(std::abs(p[i] - this->Center[i]) < MaximumExtent))
    {
      return false;
    }
  }
  return true;
}

void vtkFFDSurfaceLocator::PointQuery(
  const double p[3], float radius, TriangleCallback callback, void* state) const
{
  RTCPointQuery embreeQuery;
  embreeQuery.x = static_cast<float>(p[0] - this->Center[0]);
  embreeQuery.y = static_cast<float>(p[1] - this->Center[1]);
  embreeQuery.z = static_cast<float>(p[2] - this->Center[2]);
  embreeQuery.time = 0.0f;
  embreeQuery.radius = radius;
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(this->Scene, &embreeQuery, &context, callback, state);
}
