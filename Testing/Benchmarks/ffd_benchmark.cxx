// SPDX-License-Identifier: BSD-3-Clause
// ffd_benchmark: speed and memory of SubdivisionFFD against VTK's vtkDeformPointSet (SPEC
// section 4), measured in one run on the same object and the same control mesh.
//
// Usage:
//   ffd_benchmark [--quick] [--case a|b|c|bunny|refine|tears|drag|limit|all[,...]] [--threads 1,2]
//                 [--updates N]
//                 [--dps-cap SECONDS] [--dps-mem GB] [--data DIR] [--help]
//
//   --quick      small sizes (a smoke run of every case, a few seconds; what ctest runs)
//   --case       which cases to run, comma separated (default all):
//                a      the paper's table 1 shape: a ~16k-point sphere in a 44-vertex closed box
//                       of quads (3 x 3 x 2 divisions), levels 1-4, Loop, CatmullClark, DooSabin,
//                       ModifiedButterfly, and Limit on for Loop and CatmullClark
//                b      ~1M points (a dense sphere plus 10k points far away, at 10x the object
//                       size, and 10k on the box's medial axis: its centre and diagonals) in a
//                       98-vertex box, Loop and CatmullClark level 3; then subsets of 50k points
//                       (surface only, far only, medial only, a random-order cloud) for the
//                       per-point cost of each kind of point
//                c      a 100k-point sphere in boxes of about 100, 2,000 and 20,000 vertices,
//                       Loop level 2
//                refine vtkFFDAdaptiveRefine: a 362-point sphere and the spot cow
//                       (DIR/spot.obj) under a multiresolution bump, against the uniform split
//                       reaching the same distance to a fine reference (ffd_benchmark_refine.cxx)
//                tears  the largest and 99.9th-percentile edge stretch of the spot
//                       edit (FFDTestTears.h) at L0, L1, L2 for nearest and blended binding, and
//                       blended over BlendWidth 1, 2, 3 and MaximumAnchors 8, 16, 24: anchors,
//                       bytes per point, bind and deform time
//                blendcost  the cost side of that frontier: case b's 1M points and box, Loop
//                       level 3, nearest and blended over the same BlendWidth and MaximumAnchors
//                limit  case b's object, Loop and Catmull-Clark level 3, the facet
//                       binding (Limit off) beside the limit binding (Limit on: nearest point on
//                       the exact limit surface), same run; b runs these rows too
//                b, c and bunny also run blended binding (Loop; rows b:blend, c:blend,
//                       bunny:blend, with Catmull-Clark too for the bunny)
//                bunny  the 35,947-vertex Stanford bunny (DIR/stanford-bunny.obj) in a 98-vertex
//                       box cage (4 divisions per edge, margin 5% of the diagonal), the cage
//                       stretched up, against Blender's Surface Deform figures (80 ms bind, 4.5 ms
//                       update)
//                drag   local updates: case b's object at 1M and 5M points in its
//                       98-vertex box, Loop and CatmullClark level 3, through 5 rounds of 10
//                       updates of each edit: every vertex moved (the full update), a drag of one
//                       vertex (a corner, edge, face point: one a round, further out at each
//                       update), a drag of the 10 vertices nearest to it, and the one-vertex drag
//                       while a reference to the last output's points is held (a ParaView
//                       representation does: the update copies the array first)
//   --threads    thread counts to run every measurement with (default 1,2): VTK's SMP backend
//                STDThread (or VTK_SMP_BACKEND_IN_USE's) with that many threads, which both our
//                filters and vtkDeformPointSet follow
//   --updates    control-point moves timed per configuration (default 20)
//   --dps-cap    skip vtkDeformPointSet where its bind plus deforms would take longer than this
//                (default 120 s); the skipped figures are estimated from a run on a subsample
//                of the object and printed with '~'
//   --dps-mem    skip it too where its weights would need more than this (default 4 GB)
//   --data       the directory of stanford-bunny.obj (default the project's ../shared/data)
//
// What is timed (std::chrono::steady_clock around Update(), milliseconds, medians):
//   build     first execution of the control surface for the rest control mesh (stencil table
//             and first refinement: the part of binding that depends on the control mesh only)
//   bind1     the first vtkFFDBind execution on that surface: builds the closest-point
//             structure (Embree's BVH) of the surface, then binds
//   bind      vtkFFDBind re-executed on that surface after the object was marked modified
//             (median of 3 to 11): the BVH is kept while the surface is unchanged, so this is
//             the binding alone (an unmodified object keeps its binding)
//   surf upd  vtkFFDControlSurface of the moved control mesh after every control point moved
//             (a whole-mesh edit: the full update, on the cached stencil table; the drag case
//             times local updates, when a few control points move)
//   deform    vtkFFDDeform after that surface update
//   upd total surf upd + deform of the same update (the moves run in rounds of --updates; a
//             round whose median exceeds twice its minimum was disturbed by other load, so up to
//             3 rounds run and the lowest median is kept; likewise for the floor)
//   floor     a plain threaded loop over the same bytes as the deform: reads FFDTriangle,
//             FFDBarycentric, FFDLocal and the points and normals of the three surface vertices
//             they index, writes 24 bytes per point (q' + w n', no frame); def/floor = deform /
//             floor. stream: a contiguous read of the 48 binding bytes and write of 24 per point
//   DPS bind  vtkDeformPointSet's first update (InitializeWeightsOn), on the triangulated
//             control mesh; DPS def its later updates after moving the control points
//   bind x    DPS bind / (build + bind): how many times faster our whole bind is
//   def x     DPS def / upd total: how many times faster our whole update is
//   B/pt      bytes per object point of the binding (FFDTriangle + FFDBarycentric + FFDLocal)
//             and of vtkDeformPointSet's weights (measured when it ran, else 8 x control points)
// The drag table: surf ms, deform, total (medians), placed = vtkFFDDeform's
// NumberOfPlacedPoints (median, then min-max), x full = the full update's median total / this
// edit's, ns/placed = deform time per placed point (median); below each, the first local update
// (it builds the binding's anchor index), a least-squares fit of the local updates' total time
// against the points placed, and a bitwise comparison of the last output with a fresh full update.
// A closing section checks the speed targets (SPEC section 4, local updates) against the figures.

#include "FFDTestTears.h"
#include "ffd_benchmark_refine.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDeformPointSet.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

template <typename F>
double TimeMs(F&& f)
{
  const auto start = Clock::now();
  f();
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return NAN;
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// Collects error messages of the filters (so they do not print as ERROR: lines).
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    if (this->Errors.empty() && data)
    {
      this->Errors = static_cast<const char*>(data);
    }
  }
  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
  }
  std::string Errors;
};

/// vtkDeformPointSet with its weight array readable, to measure its memory.
class BenchDeformPointSet : public vtkDeformPointSet
{
public:
  static BenchDeformPointSet* New()
  {
    auto* result = new BenchDeformPointSet;
    result->InitializeObjectBase();
    return result;
  }
  double WeightBytes() const
  {
    return this->Weights ? 8.0 * static_cast<double>(this->Weights->GetNumberOfValues()) : 0.0;
  }
};

// ------------------------------------------------------------------------------------------
// Geometry

/// A closed box of quads, outward, with (nx, ny, nz) divisions over [lo, hi].
vtkSmartPointer<vtkPolyData> MakeBox(const int n[3], const double lo[3], const double hi[3])
{
  const int sx = n[0] + 1, sy = n[1] + 1, sz = n[2] + 1;
  std::vector<vtkIdType> id(static_cast<std::size_t>(sx) * sy * sz, -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  auto index = [&](int i, int j, int k)
  {
    vtkIdType& slot = id[(static_cast<std::size_t>(k) * sy + j) * sx + i];
    if (slot < 0)
    {
      slot = points->InsertNextPoint(lo[0] + (hi[0] - lo[0]) * i / n[0],
        lo[1] + (hi[1] - lo[1]) * j / n[1], lo[2] + (hi[2] - lo[2]) * k / n[2]);
    }
    return slot;
  };
  const double centre[3] = { 0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2]) };
  vtkNew<vtkCellArray> polys;
  for (int axis = 0; axis < 3; ++axis)
  {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side)
    {
      for (int a = 0; a < n[a1]; ++a)
      {
        for (int b = 0; b < n[a2]; ++b)
        {
          const int da[4] = { 0, 1, 1, 0 }, db[4] = { 0, 0, 1, 1 };
          vtkIdType quad[4];
          for (int c = 0; c < 4; ++c)
          {
            int ijk[3];
            ijk[axis] = side * n[axis];
            ijk[a1] = a + da[c];
            ijk[a2] = b + db[c];
            quad[c] = index(ijk[0], ijk[1], ijk[2]);
          }
          // Outward: the normal of (0,1,2) must point away from the centre.
          double p0[3], p1[3], p2[3], u[3], v[3], normal[3], out[3];
          points->GetPoint(quad[0], p0);
          points->GetPoint(quad[1], p1);
          points->GetPoint(quad[2], p2);
          for (int k = 0; k < 3; ++k)
          {
            u[k] = p1[k] - p0[k];
            v[k] = p2[k] - p0[k];
            out[k] = p0[k] - centre[k];
          }
          vtkMath::Cross(u, v, normal);
          if (vtkMath::Dot(normal, out) < 0)
          {
            std::swap(quad[1], quad[3]);
          }
          polys->InsertNextCell(4, quad);
        }
      }
    }
  }
  auto box = vtkSmartPointer<vtkPolyData>::New();
  box->SetPoints(points);
  box->SetPolys(polys);
  return box;
}

/// A cube box of n divisions per edge with half-size `half` around the origin (6n^2 + 2 points).
vtkSmartPointer<vtkPolyData> MakeCubeBox(int n, double half)
{
  const int divisions[3] = { n, n, n };
  const double lo[3] = { -half, -half, -half }, hi[3] = { half, half, half };
  return MakeBox(divisions, lo, hi);
}

/// A unit sphere (double points, triangles) of theta x phi resolution.
vtkSmartPointer<vtkPolyData> MakeSphere(int theta, int phi)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  auto object = vtkSmartPointer<vtkPolyData>::New();
  object->SetPoints(sphere->GetOutput()->GetPoints());
  object->SetPolys(sphere->GetOutput()->GetPolys());
  return object;
}

/// A sphere with about `count` points.
vtkSmartPointer<vtkPolyData> MakeSphereWithPoints(vtkIdType count)
{
  const int resolution = std::max(8, static_cast<int>(std::ceil(std::sqrt(double(count)))));
  return MakeSphere(resolution, resolution);
}

/// Points only, no cells.
vtkSmartPointer<vtkPolyData> MakeCloud(const std::vector<double>& xyz)
{
  vtkNew<vtkDoubleArray> data;
  data->SetNumberOfComponents(3);
  data->SetNumberOfTuples(static_cast<vtkIdType>(xyz.size() / 3));
  std::copy(xyz.begin(), xyz.end(), data->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(data);
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

/// Points far away: random directions at 10x the object's size (radius 1) from the centre.
std::vector<double> FarPoints(vtkIdType count, vtkMinimalStandardRandomSequence* random)
{
  std::vector<double> xyz;
  for (vtkIdType i = 0; i < count; ++i)
  {
    double d[3];
    for (double& c : d)
    {
      c = random->GetNextRangeValue(-1.0, 1.0);
    }
    vtkMath::Normalize(d);
    const double r = 20.0 * random->GetNextRangeValue(0.9, 1.1); // 10 x the diameter
    xyz.insert(xyz.end(), { r * d[0], r * d[1], r * d[2] });
  }
  return xyz;
}

/// Points on the medial axis of the cube box [-half, half]^3: 1% at the centre exactly, the
/// rest on the four diagonals from the centre to the corners (up to 95% of the way).
std::vector<double> MedialPoints(vtkIdType count, double half)
{
  std::vector<double> xyz;
  const vtkIdType atCentre = std::max<vtkIdType>(1, count / 100);
  for (vtkIdType i = 0; i < atCentre; ++i)
  {
    xyz.insert(xyz.end(), { 0.0, 0.0, 0.0 });
  }
  const double corners[8][3] = { { 1, 1, 1 }, { -1, -1, -1 }, { 1, -1, 1 }, { -1, 1, -1 },
    { -1, 1, 1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, -1, 1 } };
  const vtkIdType rest = count - atCentre;
  for (vtkIdType i = 0; i < rest; ++i)
  {
    const double* c = corners[i % 8];
    const double t =
      0.95 * half * static_cast<double>(i / 8 + 1) / static_cast<double>(rest / 8 + 1);
    xyz.insert(xyz.end(), { t * c[0], t * c[1], t * c[2] });
  }
  return xyz;
}

/// Uniform random points in [-half, half]^3, in random order.
std::vector<double> CloudPoints(vtkIdType count, double half, vtkMinimalStandardRandomSequence* r)
{
  std::vector<double> xyz;
  for (vtkIdType i = 0; i < 3 * count; ++i)
  {
    xyz.push_back(r->GetNextRangeValue(-half, half));
  }
  return xyz;
}

std::vector<double> PointsOf(vtkPointSet* data)
{
  std::vector<double> xyz(3 * data->GetNumberOfPoints());
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    data->GetPoint(i, &xyz[3 * i]);
  }
  return xyz;
}

/// `object` plus extra points (no cells for them).
vtkSmartPointer<vtkPolyData> WithExtraPoints(vtkPolyData* object, const std::vector<double>& xyz)
{
  std::vector<double> all = PointsOf(object);
  all.insert(all.end(), xyz.begin(), xyz.end());
  auto result = MakeCloud(all);
  result->SetPolys(object->GetPolys());
  return result;
}

/// Every k-th point, as a cloud of about `count` points.
vtkSmartPointer<vtkPolyData> Subsample(vtkPointSet* object, vtkIdType count)
{
  const vtkIdType n = object->GetNumberOfPoints();
  const double stride = static_cast<double>(n) / static_cast<double>(count);
  std::vector<double> xyz;
  for (vtkIdType k = 0; k < count; ++k)
  {
    double p[3];
    object->GetPoint(std::min<vtkIdType>(n - 1, static_cast<vtkIdType>(k * stride)), p);
    xyz.insert(xyz.end(), p, p + 3);
  }
  return MakeCloud(xyz);
}

vtkSmartPointer<vtkPolyData> Triangulated(vtkPolyData* mesh)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(mesh);
  triangles->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(triangles->GetOutput());
  return result;
}

double Diagonal(vtkDataSet* data)
{
  double b[6];
  data->GetBounds(b);
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

/// Case b's object: `sphere` plus `extra` points far away and `extra` on the medial axis of the
/// cube box [-half, half]^3.
vtkSmartPointer<vtkPolyData> CaseBObject(
  vtkPolyData* sphere, vtkIdType extra, double half, vtkMinimalStandardRandomSequence* random)
{
  std::vector<double> extraPoints = FarPoints(extra, random);
  const std::vector<double> medial = MedialPoints(extra, half);
  extraPoints.insert(extraPoints.end(), medial.begin(), medial.end());
  return WithExtraPoints(sphere, extraPoints);
}

/// The edit of update number `step`: every control point moves (a whole-mesh edit, the full
/// update), scaled by 1 + `amount` and back about a point away from the mesh, so that none stays.
struct ScaleMover
{
  double Origin[3];
  double Amount;
  ScaleMover(vtkPolyData* rest, double amount)
    : Amount(amount)
  {
    double b[6];
    rest->GetBounds(b);
    for (int c = 0; c < 3; ++c)
    {
      this->Origin[c] = 2.0 * b[2 * c] - b[2 * c + 1];
    }
  }
  void operator()(vtkPolyData* control, int step) const
  {
    vtkPoints* points = control->GetPoints();
    const double scale = (step % 2 == 0) ? 1.0 + this->Amount : 1.0 / (1.0 + this->Amount);
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      for (int c = 0; c < 3; ++c)
      {
        p[c] = this->Origin[c] + scale * (p[c] - this->Origin[c]);
      }
      points->SetPoint(i, p);
    }
    points->Modified();
    control->Modified();
  }
};

/// The bunny's edit: the cage stretched up from below its bottom (the top moves most, every
/// point moves), then back.
struct TopMover
{
  double Bottom;
  double Top;
  double Amount;
  void operator()(vtkPolyData* control, int step) const
  {
    vtkPoints* points = control->GetPoints();
    const double below = this->Bottom - (this->Top - this->Bottom);
    const double height = this->Top - below;
    const double scale =
      (step % 2 == 0) ? 1.0 + this->Amount / height : 1.0 / (1.0 + this->Amount / height);
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      p[2] = below + scale * (p[2] - below);
      points->SetPoint(i, p);
    }
    points->Modified();
    control->Modified();
  }
};

using Mover = std::function<void(vtkPolyData*, int)>;

// ------------------------------------------------------------------------------------------
// Measurements

struct Config
{
  std::string Case;
  int Scheme = vtkFFDControlSurface::LOOP;
  int Level = 3;
  bool Limit = false;
  bool WithDPS = true;
  bool Blended = false;    // vtkFFDBind::SetBindingModeToBlended
  double BlendWidth = 0.0; // 0: vtkFFDBind's default
  int MaximumAnchors = 0;  // 0: vtkFFDBind's default
};

struct DPSFigures
{
  bool Measured = false;  // a real run on the whole object
  bool Estimated = false; // figures extrapolated from a subsample
  double Bind = NAN, Deform = NAN, BytesPerPoint = NAN;
  std::string Note;
};

struct Row
{
  Config Setup;
  int Threads = 1;
  vtkIdType Points = 0, ControlPoints = 0, Triangles = 0;
  double Build = NAN, FirstBind = NAN, Bind = NAN, SurfaceUpdate = NAN, Deform = NAN,
         UpdateTotal = NAN;
  double Floor = NAN, Stream = NAN, BytesPerPoint = NAN;
  double IdentityError = NAN;
  DPSFigures DPS;
  std::string Skipped;
};

struct Options
{
  bool Quick = false;
  std::vector<std::string> Cases;
  std::vector<int> Threads = { 1, 2 };
  int Updates = 20;
  double DPSCapSeconds = 120.0;
  double DPSMemoryGB = 4.0;
  std::string DataDir = SUBDIVFFD_DATA_DIR;
};

std::string SchemeLabel(const Config& c)
{
  std::string name = vtkFFDControlSurface::GetSchemeName(c.Scheme);
  if (name == "CatmullClark")
  {
    name = "CatClark";
  }
  else if (name == "ModifiedButterfly")
  {
    name = "Butterfly";
  }
  name = c.Limit ? name + "+lim" : name;
  return c.Blended ? name + "+blend" : name;
}

/// Flat copies of the moved surface for the floor loops.
struct FlatSurface
{
  std::vector<vtkIdType> Corners;
  std::vector<double> Points, Normals;
  explicit FlatSurface(vtkPolyData* surface)
  {
    vtkCellArray* polys = surface->GetPolys();
    this->Corners.reserve(3 * polys->GetNumberOfCells());
    vtkIdType npts;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    {
      this->Corners.insert(this->Corners.end(), ids, ids + 3);
    }
    this->Points = PointsOf(surface);
    vtkDataArray* normals = surface->GetPointData()->GetArray("Normals");
    this->Normals.resize(3 * surface->GetNumberOfPoints());
    for (vtkIdType i = 0; normals && i < surface->GetNumberOfPoints(); ++i)
    {
      normals->GetTuple(i, &this->Normals[3 * i]);
    }
  }
};

/// `body(first, last)` over [0, n) on TBB's threads, as the filters' loops run.
template <typename Body>
void ParallelFor(vtkIdType n, Body&& body)
{
  tbb::parallel_for(tbb::blocked_range<vtkIdType>(0, n, 16384),
    [&body](const tbb::blocked_range<vtkIdType>& range) { body(range.begin(), range.end()); });
}

/// The memory floor: a pass over the bytes the deform reads and writes, no frame arithmetic.
double GatherFloorMs(const FlatSurface& surface, const vtkIdType* triangle,
  const double* barycentric, const double* local, double* out, vtkIdType n)
{
  const vtkIdType* corners = surface.Corners.data();
  const double* p = surface.Points.data();
  const double* nn = surface.Normals.data();
  return TimeMs(
    [&]
    {
      ParallelFor(n,
        [&](vtkIdType first, vtkIdType last)
        {
          for (vtkIdType i = first; i < last; ++i)
          {
            const vtkIdType* c = corners + 3 * triangle[i];
            const double a = barycentric[2 * i], b = barycentric[2 * i + 1], g = 1.0 - a - b;
            const double* l = local + 3 * i;
            for (int k = 0; k < 3; ++k)
            {
              const double q = a * p[3 * c[0] + k] + b * p[3 * c[1] + k] + g * p[3 * c[2] + k];
              const double w = a * nn[3 * c[0] + k] + b * nn[3 * c[1] + k] + g * nn[3 * c[2] + k];
              out[3 * i + k] = q + l[k] * w;
            }
          }
        });
    });
}

/// A contiguous read of the 48 binding bytes per point and a write of 24.
double StreamFloorMs(const vtkIdType* triangle, const double* barycentric, const double* local,
  double* out, vtkIdType n)
{
  return TimeMs(
    [&]
    {
      ParallelFor(n,
        [&](vtkIdType first, vtkIdType last)
        {
          for (vtkIdType i = first; i < last; ++i)
          {
            const double s =
              static_cast<double>(triangle[i]) + barycentric[2 * i] + barycentric[2 * i + 1];
            out[3 * i] = local[3 * i] + s;
            out[3 * i + 1] = local[3 * i + 1] + s;
            out[3 * i + 2] = local[3 * i + 2] + s;
          }
        });
    });
}

/// vtkDeformPointSet on `object` with `control` (triangles): bind once (or a few times when
/// cheap), then `repeats` deforms after moving a control point.
struct DPSRun
{
  double Bind = NAN, Deform = NAN, WeightBytes = 0.0;
  std::string Errors;
};

DPSRun RunDPS(
  vtkPolyData* object, vtkPolyData* controlIn, const Mover& move, int repeats, int bindRepeats)
{
  DPSRun run;
  vtkNew<vtkPolyData> control;
  control->DeepCopy(controlIn);
  vtkNew<BenchDeformPointSet> dps;
  vtkNew<ErrorCollector> errors;
  errors->Watch(dps);
  dps->SetInputData(object);
  dps->SetControlMeshData(control);
  std::vector<double> binds;
  for (int r = 0; r < bindRepeats; ++r)
  {
    dps->InitializeWeightsOn();
    dps->Modified();
    binds.push_back(TimeMs([&] { dps->Update(); }));
  }
  run.Bind = Median(binds);
  run.WeightBytes = dps->WeightBytes();
  std::vector<double> deforms;
  for (int r = 0; r < repeats; ++r)
  {
    move(control, r);
    deforms.push_back(TimeMs([&] { dps->Update(); }));
  }
  run.Deform = Median(deforms);
  run.Errors = errors->Errors;
  return run;
}

DPSFigures MeasureDPS(
  vtkPolyData* object, vtkPolyData* quadControl, const Mover& move, const Options& options)
{
  DPSFigures figures;
  auto control = Triangulated(quadControl);
  const vtkIdType n = object->GetNumberOfPoints();
  const vtkIdType m = control->GetNumberOfPoints();
  const vtkIdType triangles = control->GetNumberOfCells();
  // A probe on a subsample (about 2e7 point-triangle pairs at most) for the estimate.
  const vtkIdType sampleSize = std::min<vtkIdType>(n,
    std::max<vtkIdType>(
      100, std::min<vtkIdType>(2000, 20000000 / std::max<vtkIdType>(1, triangles))));
  double estBind, estDeform;
  if (sampleSize < n)
  {
    auto sample = Subsample(object, sampleSize);
    DPSRun probe = RunDPS(sample, control, move, 3, 1);
    if (!probe.Errors.empty())
    {
      figures.Note = "vtkDeformPointSet failed: " + probe.Errors;
      return figures;
    }
    const double scale = static_cast<double>(n) / static_cast<double>(sampleSize);
    estBind = probe.Bind * scale;
    estDeform = probe.Deform * scale;
  }
  else
  {
    estBind = estDeform = 0.0;
  }
  const double estBytes = 8.0 * static_cast<double>(m) * static_cast<double>(n);
  int repeats = options.Quick ? 3 : options.Updates;
  if (estDeform > 0)
  {
    // Keep the deforms to a fifth of the cap.
    repeats =
      std::max(3, std::min(repeats, static_cast<int>(0.2e3 * options.DPSCapSeconds / estDeform)));
  }
  const double estTotalS = 1e-3 * (estBind + repeats * estDeform);
  if (estTotalS > options.DPSCapSeconds || estBytes > options.DPSMemoryGB * 1e9)
  {
    figures.Estimated = true;
    figures.Bind = estBind;
    figures.Deform = estDeform;
    figures.BytesPerPoint = 8.0 * static_cast<double>(m);
    std::ostringstream note;
    note << "vtkDeformPointSet skipped on " << n << " points x " << m << " control points: est. "
         << std::fixed << std::setprecision(0) << estTotalS << " s (cap " << options.DPSCapSeconds
         << " s), weights " << std::setprecision(2) << estBytes / 1e9 << " GB (cap "
         << options.DPSMemoryGB << " GB); estimate from a " << sampleSize << "-point subsample";
    figures.Note = note.str();
    return figures;
  }
  const int bindRepeats = estBind < 300.0 ? 3 : 1;
  DPSRun full = RunDPS(object, control, move, repeats, bindRepeats);
  if (!full.Errors.empty())
  {
    figures.Note = "vtkDeformPointSet failed: " + full.Errors;
    return figures;
  }
  figures.Measured = true;
  figures.Bind = full.Bind;
  figures.Deform = full.Deform;
  figures.BytesPerPoint = full.WeightBytes / static_cast<double>(n);
  return figures;
}

double BindingBytes(vtkPointSet* bound)
{
  double bytes = 0.0;
  for (const char* name :
    { "FFDTriangle", "FFDBarycentric", "FFDLocal", "FFDBlendTriangle", "FFDBlendBarycentric",
      "FFDBlendLocal", "FFDBlendWeight", "FFDLimitPatch", "FFDLimitParameter", "FFDLimitLocal" })
  {
    vtkDataArray* array = bound->GetPointData()->GetArray(name);
    if (array)
    {
      bytes += static_cast<double>(array->GetNumberOfValues()) * array->GetDataTypeSize();
    }
  }
  return bytes;
}

/// One configuration at one thread count: our pipeline, timed.
Row MeasureOurs(const Config& setup, int threads, vtkPolyData* object, vtkPolyData* restControl,
  const Mover& move, const Options& options)
{
  Row row;
  row.Setup = setup;
  row.Threads = threads;
  row.Points = object->GetNumberOfPoints();
  row.ControlPoints = restControl->GetNumberOfPoints();

  vtkNew<vtkPolyData> rest, moved;
  rest->DeepCopy(restControl);
  moved->DeepCopy(restControl);
  vtkNew<vtkFFDControlSurface> surfaceA, surfaceB;
  for (auto* surface : { surfaceA.Get(), surfaceB.Get() })
  {
    surface->SetScheme(setup.Scheme);
    surface->SetLevel(setup.Level);
    surface->SetLimit(setup.Limit);
  }
  surfaceA->SetInputData(rest);
  surfaceB->SetInputData(moved);
  vtkNew<vtkFFDBind> bind;
  bind->SetInputData(object);
  bind->SetSurfaceConnection(surfaceA->GetOutputPort());
  if (setup.Blended)
  {
    bind->SetBindingModeToBlended();
    if (setup.BlendWidth > 0.0)
    {
      bind->SetBlendWidth(setup.BlendWidth);
    }
    if (setup.MaximumAnchors > 0)
    {
      bind->SetMaximumAnchors(setup.MaximumAnchors);
    }
  }
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(surfaceB->GetOutputPort());
  vtkNew<ErrorCollector> errors;
  for (vtkAlgorithm* a :
    { static_cast<vtkAlgorithm*>(surfaceA.Get()), static_cast<vtkAlgorithm*>(surfaceB.Get()),
      static_cast<vtkAlgorithm*>(bind.Get()), static_cast<vtkAlgorithm*>(deform.Get()) })
  {
    errors->Watch(a);
  }

  row.Build = TimeMs([&] { surfaceA->Update(); });
  if (!errors->Errors.empty())
  {
    row.Skipped = errors->Errors;
    return row;
  }
  row.Triangles = surfaceA->GetOutput()->GetNumberOfPolys();

  // Bind: first run, then repeats as time allows.
  std::vector<double> binds{ TimeMs([&] { bind->Update(); }) };
  if (!errors->Errors.empty())
  {
    row.Skipped = errors->Errors;
    return row;
  }
  const int bindRuns =
    binds[0] < 100.0 ? 11 : (binds[0] < 1000.0 ? 5 : (binds[0] < 10000.0 ? 3 : 1));
  for (int r = 1; r < bindRuns; ++r)
  {
    // A modified object binds anew (a re-run on unchanged inputs keeps the last binding).
    object->Modified();
    binds.push_back(TimeMs([&] { bind->Update(); }));
  }
  row.FirstBind = binds[0];
  row.Bind = Median(binds);
  vtkPointSet* bound = vtkPointSet::SafeDownCast(bind->GetOutputDataObject(0));
  row.BytesPerPoint = BindingBytes(bound) / static_cast<double>(row.Points);

  // First deform with the unmoved control mesh: topology build of B, and the identity check.
  deform->Update();
  if (!errors->Errors.empty())
  {
    row.Skipped = errors->Errors;
    return row;
  }
  {
    vtkPointSet* output = vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0));
    double worst = 0.0;
    const vtkIdType stride = std::max<vtkIdType>(1, row.Points / 10000);
    for (vtkIdType i = 0; i < row.Points; i += stride)
    {
      double p[3], q[3];
      object->GetPoint(i, p);
      output->GetPoint(i, q);
      worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
    }
    row.IdentityError = worst / Diagonal(object);
  }

  // Rounds of `Updates` moves; on a shared machine a round whose median is over twice its
  // minimum was disturbed, so up to 3 rounds run and the one with the lowest median counts.
  for (int round = 0; round < 3; ++round)
  {
    std::vector<double> surfaceTimes, deformTimes, totals;
    for (int step = 0; step < options.Updates; ++step)
    {
      move(moved, step);
      const double s = TimeMs([&] { surfaceB->Update(); });
      const double d = TimeMs([&] { deform->Update(); });
      surfaceTimes.push_back(s);
      deformTimes.push_back(d);
      totals.push_back(s + d);
    }
    if (!errors->Errors.empty())
    {
      row.Skipped = errors->Errors;
      return row;
    }
    const double total = Median(totals);
    if (std::isnan(row.UpdateTotal) || total < row.UpdateTotal)
    {
      row.SurfaceUpdate = Median(surfaceTimes);
      row.Deform = Median(deformTimes);
      row.UpdateTotal = total;
    }
    if (total <= 2.0 * *std::min_element(totals.begin(), totals.end()))
    {
      break;
    }
  }

  // The floors, on the same binding arrays and the moved surface.
  FlatSurface flat(surfaceB->GetOutput());
  auto* triangle = vtkIdTypeArray::SafeDownCast(bound->GetPointData()->GetArray("FFDTriangle"));
  auto* barycentric =
    vtkDoubleArray::SafeDownCast(bound->GetPointData()->GetArray("FFDBarycentric"));
  auto* local = vtkDoubleArray::SafeDownCast(bound->GetPointData()->GetArray("FFDLocal"));
  if (triangle && barycentric && local)
  {
    std::vector<double> out(3 * row.Points);
    std::vector<double> floors, streams;
    const int floorRuns = std::max(5, std::min(options.Updates, 20));
    for (int r = 0; r < floorRuns; ++r)
    {
      floors.push_back(GatherFloorMs(flat, triangle->GetPointer(0), barycentric->GetPointer(0),
        local->GetPointer(0), out.data(), row.Points));
      streams.push_back(StreamFloorMs(triangle->GetPointer(0), barycentric->GetPointer(0),
        local->GetPointer(0), out.data(), row.Points));
    }
    row.Floor = Median(floors);
    row.Stream = Median(streams);
    // The same guard against a disturbed round as for the updates.
    for (int round = 1;
         round < 3 && row.Floor > 2.0 * *std::min_element(floors.begin(), floors.end()); ++round)
    {
      floors.clear();
      for (int r = 0; r < floorRuns; ++r)
      {
        floors.push_back(GatherFloorMs(flat, triangle->GetPointer(0), barycentric->GetPointer(0),
          local->GetPointer(0), out.data(), row.Points));
      }
      row.Floor = std::min(row.Floor, Median(floors));
    }
  }
  return row;
}

// ------------------------------------------------------------------------------------------
// Output

std::string Fmt(double value, bool estimated = false)
{
  if (std::isnan(value))
  {
    return "-";
  }
  std::ostringstream text;
  if (estimated)
  {
    text << "~";
  }
  const double a = std::abs(value);
  text << std::fixed << std::setprecision(a < 1.0 ? 3 : (a < 100.0 ? 2 : (a < 10000.0 ? 1 : 0)))
       << value;
  return text.str();
}

const std::vector<std::pair<std::string, int>> Columns = { { "case", -9 }, { "scheme", -13 },
  { "L", 2 }, { "points", 8 }, { "ctrl", 6 }, { "tris", 8 }, { "thr", 3 }, { "build ms", 9 },
  { "bind1 ms", 9 }, { "bind ms", 9 }, { "ns/pt", 6 }, { "surf upd", 9 }, { "deform", 8 },
  { "upd total", 9 }, { "floor", 8 }, { "stream", 7 }, { "def/flr", 7 }, { "DPS bind", 10 },
  { "DPS def", 9 }, { "bind x", 7 }, { "def x", 7 }, { "B/pt", 4 }, { "DPS B/pt", 9 } };

void PrintCells(const std::vector<std::string>& cells)
{
  std::ostringstream line;
  for (std::size_t k = 0; k < cells.size(); ++k)
  {
    const int width = Columns[k].second;
    if (width < 0)
    {
      line << std::left << std::setw(-width) << cells[k];
    }
    else
    {
      line << std::right << std::setw(width) << cells[k];
    }
    line << (k + 1 < cells.size() ? " " : "");
  }
  std::cout << line.str() << std::endl;
}

void PrintHeader()
{
  std::vector<std::string> cells;
  std::size_t width = 0;
  for (const auto& column : Columns)
  {
    cells.push_back(column.first);
    width += std::abs(column.second) + 1;
  }
  PrintCells(cells);
  std::cout << std::string(width - 1, '-') << std::endl;
}

void PrintRow(const Row& row)
{
  std::vector<std::string> cells = { row.Setup.Case, SchemeLabel(row.Setup),
    std::to_string(row.Setup.Level), std::to_string(row.Points),
    std::to_string(row.ControlPoints) };
  if (!row.Skipped.empty())
  {
    std::string message = row.Skipped;
    std::replace(message.begin(), message.end(), '\n', ' ');
    if (message.size() > 110)
    {
      message = message.substr(0, 107) + "...";
    }
    std::cout << std::left << std::setw(9) << row.Setup.Case << " " << std::setw(13)
              << SchemeLabel(row.Setup) << " " << std::right << std::setw(2) << row.Setup.Level
              << "  thr " << row.Threads << "  SKIPPED: " << message << std::endl;
    return;
  }
  const DPSFigures& d = row.DPS;
  const bool haveDPS = d.Measured || d.Estimated;
  const double bindX = haveDPS ? d.Bind / (row.Build + row.Bind) : NAN;
  const double defX = haveDPS ? d.Deform / row.UpdateTotal : NAN;
  cells.insert(cells.end(),
    { std::to_string(row.Triangles), std::to_string(row.Threads), Fmt(row.Build),
      Fmt(row.FirstBind), Fmt(row.Bind), Fmt(1e6 * row.Bind / static_cast<double>(row.Points)),
      Fmt(row.SurfaceUpdate), Fmt(row.Deform), Fmt(row.UpdateTotal), Fmt(row.Floor),
      Fmt(row.Stream), Fmt(row.Deform / row.Floor), haveDPS ? Fmt(d.Bind, d.Estimated) : "-",
      haveDPS ? Fmt(d.Deform, d.Estimated) : "-", haveDPS ? Fmt(bindX, d.Estimated) : "-",
      haveDPS ? Fmt(defX, d.Estimated) : "-", Fmt(row.BytesPerPoint),
      haveDPS ? Fmt(d.BytesPerPoint, d.Estimated) : "-" });
  PrintCells(cells);
  if (row.IdentityError > 1e-9)
  {
    std::cout << "          note: the unmoved control mesh moved the object by "
              << row.IdentityError << " of its diagonal" << std::endl;
  }
}

// ------------------------------------------------------------------------------------------
// The drag case: local updates against the full update of the same run

/// The edits of the drag case. Each changes the moved control mesh (no update is a cache hit).
struct DragEdits
{
  vtkPolyData* Rest;
  std::vector<vtkIdType> Handles; // the dragged vertices: a corner, edge and face points

  /// Every control point moves: a scaling by 1 +- 1e-3 about a point outside the mesh.
  static void Whole(vtkPolyData* moved, int step)
  {
    vtkPoints* points = moved->GetPoints();
    const double scale = step % 2 ? 1.0 / 1.001 : 1.001;
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      points->SetPoint(
        i, -5.0 + scale * (p[0] + 5.0), -4.0 + scale * (p[1] + 4.0), -3.0 + scale * (p[2] + 3.0));
    }
  }

  /// The dragged vertex of drag event `step` and where it is: each handle is dragged for ten
  /// events, a little further out each time, then the next one.
  void One(vtkPolyData* moved, int step) const
  {
    const vtkIdType handle = this->Handles[(step / 10) % this->Handles.size()];
    this->Translate(moved, { handle }, step);
  }

  /// The 10 control points nearest to the dragged vertex move with it (a falloff drag).
  void Ten(vtkPolyData* moved, int step) const
  {
    const vtkIdType handle = this->Handles[(step / 10) % this->Handles.size()];
    double h[3];
    this->Rest->GetPoint(handle, h);
    this->Translate(moved, this->Nearest(h, 10), step);
  }

  void Translate(vtkPolyData* moved, const std::vector<vtkIdType>& ids, int step) const
  {
    const double along = 0.002 * (step % 10 + 1);
    for (vtkIdType id : ids)
    {
      double p[3];
      this->Rest->GetPoint(id, p);
      moved->GetPoints()->SetPoint(id, p[0] + along, p[1] + 0.5 * along, p[2] - along);
    }
  }

  /// The `count` control points nearest to `h`.
  std::vector<vtkIdType> Nearest(const double h[3], std::size_t count) const
  {
    std::vector<std::pair<double, vtkIdType>> byDistance;
    for (vtkIdType i = 0; i < this->Rest->GetNumberOfPoints(); ++i)
    {
      double p[3];
      this->Rest->GetPoint(i, p);
      byDistance.emplace_back(vtkMath::Distance2BetweenPoints(p, h), i);
    }
    std::sort(byDistance.begin(), byDistance.end());
    std::vector<vtkIdType> ids;
    for (std::size_t k = 0; k < count && k < byDistance.size(); ++k)
    {
      ids.push_back(byDistance[k].second);
    }
    return ids;
  }
};

/// The figures of one kind of edit over its updates.
struct DragSeries
{
  std::string Edit;
  std::vector<double> Surface, Deform, Total, Placed, Updated;
  void Add(double surface, double deform, vtkIdType placed, vtkIdType updated)
  {
    this->Surface.push_back(surface);
    this->Deform.push_back(deform);
    this->Total.push_back(surface + deform);
    this->Placed.push_back(static_cast<double>(placed));
    this->Updated.push_back(static_cast<double>(updated));
  }
};

struct DragRow
{
  Config Setup;
  int Threads = 1;
  vtkIdType Points = 0, SurfaceVertices = 0;
  double FirstLocal = NAN; // the first local update: builds the binding's anchor index
  std::vector<DragSeries> Series;
  bool Bitwise = false;
  std::string Skipped;
};

/// Whether two point sets hold the same point doubles, bit for bit.
bool SamePointBits(vtkPointSet* a, vtkPointSet* b)
{
  auto* x = vtkDoubleArray::SafeDownCast(a->GetPoints()->GetData());
  auto* y = vtkDoubleArray::SafeDownCast(b->GetPoints()->GetData());
  return x && y && x->GetNumberOfValues() == y->GetNumberOfValues() &&
    std::equal(x->GetPointer(0), x->GetPointer(0) + x->GetNumberOfValues(), y->GetPointer(0),
      [](double u, double v) { return std::memcmp(&u, &v, sizeof(double)) == 0; });
}

/// One configuration of the drag case at one thread count: rounds of 10 whole-mesh edits, 10
/// drag events of one vertex, 10 of ten vertices and 10 of one vertex with the last output held
/// (as a ParaView representation holds it), the dragged vertex changing each round.
DragRow MeasureDrag(
  const Config& setup, int threads, vtkPolyData* object, const DragEdits& edits, int rounds)
{
  DragRow row;
  row.Setup = setup;
  row.Threads = threads;
  row.Points = object->GetNumberOfPoints();
  vtkNew<vtkPolyData> rest, moved;
  rest->DeepCopy(edits.Rest);
  moved->DeepCopy(edits.Rest);
  vtkNew<vtkFFDControlSurface> surfaceA, surfaceB;
  for (auto* surface : { surfaceA.Get(), surfaceB.Get() })
  {
    surface->SetScheme(setup.Scheme);
    surface->SetLevel(setup.Level);
    surface->SetLimit(setup.Limit);
  }
  surfaceA->SetInputData(rest);
  surfaceB->SetInputData(moved);
  vtkNew<vtkFFDBind> bind;
  bind->SetInputData(object);
  bind->SetSurfaceConnection(surfaceA->GetOutputPort());
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(surfaceB->GetOutputPort());
  vtkNew<ErrorCollector> errors;
  for (vtkAlgorithm* a :
    { static_cast<vtkAlgorithm*>(surfaceA.Get()), static_cast<vtkAlgorithm*>(surfaceB.Get()),
      static_cast<vtkAlgorithm*>(bind.Get()), static_cast<vtkAlgorithm*>(deform.Get()) })
  {
    errors->Watch(a);
  }
  deform->Update();
  if (!errors->Errors.empty())
  {
    row.Skipped = errors->Errors;
    return row;
  }
  row.SurfaceVertices = surfaceB->GetOutput()->GetNumberOfPoints();

  auto update = [&](DragSeries* series)
  {
    moved->GetPoints()->Modified();
    moved->Modified();
    const double s = TimeMs([&] { surfaceB->Update(); });
    const double d = TimeMs([&] { deform->Update(); });
    if (surfaceB->GetNumberOfUpdatedVertices() == 0 && row.Skipped.empty())
    {
      row.Skipped = "an edit changed no surface vertex (a cache hit)";
    }
    if (series)
    {
      series->Add(s, d, deform->GetNumberOfPlacedPoints(), surfaceB->GetNumberOfUpdatedVertices());
    }
    return s + d;
  };
  edits.One(moved, 0);
  row.FirstLocal = update(nullptr);

  DragSeries whole{ "every vertex (full)" }, one{ "1 vertex" }, ten{ "10 vertices" },
    held{ "1 vertex, held" };
  for (int round = 0; round < rounds; ++round)
  {
    for (int k = 0; k < 10; ++k)
    {
      DragEdits::Whole(moved, 10 * round + k);
      update(&whole);
    }
    for (int k = 0; k < 10; ++k)
    {
      edits.One(moved, 10 * round + k);
      update(&one);
    }
    for (int k = 0; k < 10; ++k)
    {
      edits.Ten(moved, 10 * round + k);
      update(&ten);
    }
    for (int k = 0; k < 10; ++k)
    {
      // A reference to the last output's points, as a downstream holder keeps it.
      vtkSmartPointer<vtkDataArray> kept =
        vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0))->GetPoints()->GetData();
      edits.One(moved, 10 * round + k);
      update(&held);
    }
  }
  row.Series = { whole, one, ten, held };
  if (!errors->Errors.empty())
  {
    row.Skipped = errors->Errors;
    return row;
  }

  // The last output against a fresh, full evaluation of the same moved control mesh.
  vtkNew<vtkPolyData> movedCopy;
  movedCopy->DeepCopy(moved);
  vtkNew<vtkFFDControlSurface> fresh;
  fresh->SetScheme(setup.Scheme);
  fresh->SetLevel(setup.Level);
  fresh->SetLimit(setup.Limit);
  fresh->SetInputData(movedCopy);
  vtkSmartPointer<vtkDataObject> bound;
  bound.TakeReference(bind->GetOutputDataObject(0)->NewInstance());
  bound->ShallowCopy(bind->GetOutputDataObject(0));
  vtkNew<vtkFFDDeform> freshDeform;
  freshDeform->SetInputData(bound);
  freshDeform->SetSurfaceConnection(fresh->GetOutputPort());
  freshDeform->Update();
  row.Bitwise = SamePointBits(vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0)),
    vtkPointSet::SafeDownCast(freshDeform->GetOutputDataObject(0)));
  return row;
}

/// Least squares y = a + b x.
std::pair<double, double> FitLine(const std::vector<double>& x, const std::vector<double>& y)
{
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
  {
    sx += x[k];
    sy += y[k];
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
  }
  const double d = n * sxx - sx * sx;
  const double b = d != 0.0 ? (n * sxy - sx * sy) / d : NAN;
  return { (sy - b * sx) / n, b };
}

const std::vector<std::pair<std::string, int>> DragColumns = { { "case", -5 }, { "scheme", -9 },
  { "L", 2 }, { "points", 8 }, { "thr", 3 }, { "edit", -20 }, { "surf ms", 8 }, { "deform", 8 },
  { "total", 8 }, { "placed", 8 }, { "min-max placed", 17 }, { "x full", 7 }, { "ns/placed", 9 } };

void PrintDragCells(const std::vector<std::string>& cells)
{
  std::ostringstream line;
  for (std::size_t k = 0; k < cells.size(); ++k)
  {
    const int width = DragColumns[k].second;
    line << (width < 0 ? std::left : std::right) << std::setw(std::abs(width)) << cells[k]
         << (k + 1 < cells.size() ? " " : "");
  }
  std::cout << line.str() << std::endl;
}

void PrintDragHeader()
{
  std::vector<std::string> cells;
  std::size_t width = 0;
  for (const auto& column : DragColumns)
  {
    cells.push_back(column.first);
    width += std::abs(column.second) + 1;
  }
  PrintDragCells(cells);
  std::cout << std::string(width - 1, '-') << std::endl;
}

void PrintDragRow(const DragRow& row)
{
  if (!row.Skipped.empty())
  {
    std::cout << "drag  " << SchemeLabel(row.Setup) << " L" << row.Setup.Level << " thr "
              << row.Threads << "  SKIPPED: " << row.Skipped << std::endl;
    return;
  }
  const double full = Median(row.Series[0].Total);
  for (const DragSeries& s : row.Series)
  {
    const auto range = std::minmax_element(s.Placed.begin(), s.Placed.end());
    const double total = Median(s.Total);
    std::vector<double> perPoint;
    for (std::size_t k = 0; k < s.Total.size(); ++k)
    {
      perPoint.push_back(s.Placed[k] > 0 ? 1e6 * s.Deform[k] / s.Placed[k] : NAN);
    }
    PrintDragCells({ "drag", SchemeLabel(row.Setup), std::to_string(row.Setup.Level),
      std::to_string(row.Points), std::to_string(row.Threads), s.Edit, Fmt(Median(s.Surface)),
      Fmt(Median(s.Deform)), Fmt(total), Fmt(Median(s.Placed)),
      Fmt(*range.first) + "-" + Fmt(*range.second), Fmt(full / total), Fmt(Median(perPoint)) });
  }
  // Local edits: time against points placed.
  std::vector<double> placed, total;
  for (std::size_t k = 1; k < 3; ++k)
  {
    placed.insert(placed.end(), row.Series[k].Placed.begin(), row.Series[k].Placed.end());
    total.insert(total.end(), row.Series[k].Total.begin(), row.Series[k].Total.end());
  }
  const auto fit = FitLine(placed, total);
  std::cout << "      first local update (builds the anchor index) " << Fmt(row.FirstLocal)
            << " ms; 1- and 10-vertex updates fit " << Fmt(1e3 * fit.first) << " us + "
            << Fmt(1e6 * fit.second) << " ns x placed; last output "
            << (row.Bitwise ? "bitwise equal to" : "DIFFERS from") << " a fresh full update"
            << std::endl;
}

// ------------------------------------------------------------------------------------------
// The cases

struct Benchmark
{
  Options Opts;
  std::vector<Row> Rows;
  std::vector<DragRow> DragRows;
  std::vector<std::string> Notes;
  int Failures = 0;

  /// Our filters and vtkDeformPointSet thread as VTK's SMP backend says: the benchmark is the
  /// application that chooses it (STDThread unless VTK_SMP_BACKEND_IN_USE names one) and its
  /// thread count. The memory floor's own TBB loop gets as many through a tbb::global_control.
  std::unique_ptr<tbb::global_control> ThreadLimit;
  void SetThreads(int threads)
  {
    if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
    {
      vtkSMPTools::SetBackend("STDThread");
    }
    vtkSMPTools::Initialize(threads);
    this->ThreadLimit =
      std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  }

  /// Run `configs` on one object and control mesh, at every thread count, with
  /// vtkDeformPointSet measured once per thread count (it does not depend on the scheme).
  void Run(const std::vector<Config>& configs, vtkPolyData* object, vtkPolyData* control,
    const Mover& move)
  {
    for (int threads : this->Opts.Threads)
    {
      this->SetThreads(threads);
      DPSFigures dps;
      bool dpsDone = false;
      for (const Config& config : configs)
      {
        Row row = MeasureOurs(config, threads, object, control, move, this->Opts);
        if (!row.Skipped.empty())
        {
          const bool notYet = row.Skipped.find("not implemented") != std::string::npos;
          if (!notYet)
          {
            ++this->Failures;
          }
        }
        else if (config.WithDPS)
        {
          if (!dpsDone)
          {
            dps = MeasureDPS(object, control, move, this->Opts);
            dpsDone = true;
            if (!dps.Note.empty())
            {
              this->Notes.push_back(
                config.Case + ", " + std::to_string(threads) + " thread(s): " + dps.Note);
              std::cout << "          (" << dps.Note << ")" << std::endl;
            }
          }
          row.DPS = dps;
        }
        PrintRow(row);
        this->Rows.push_back(row);
      }
    }
  }

  void CaseA()
  {
    const vtkIdType points = this->Opts.Quick ? 1000 : 16000;
    auto object = MakeSphereWithPoints(points);
    // 44 control points: a box of 3 x 3 x 2 quads.
    const int divisions[3] = { 3, 3, 2 };
    const double lo[3] = { -1.3, -1.3, -1.3 }, hi[3] = { 1.3, 1.3, 1.3 };
    auto control = MakeBox(divisions, lo, hi);
    std::cout << "\n(a) paper's table 1 shape: sphere of " << object->GetNumberOfPoints()
              << " points in a box of " << control->GetNumberOfPoints() << " points, "
              << control->GetNumberOfCells() << " quads" << std::endl;
    PrintHeader();
    std::vector<Config> configs;
    const int maxLevel = this->Opts.Quick ? 2 : 4;
    for (int scheme : { vtkFFDControlSurface::LOOP, vtkFFDControlSurface::CATMULL_CLARK,
           vtkFFDControlSurface::DOO_SABIN, vtkFFDControlSurface::MODIFIED_BUTTERFLY })
    {
      for (bool limit : { false, true })
      {
        if (limit && scheme != vtkFFDControlSurface::LOOP &&
          scheme != vtkFFDControlSurface::CATMULL_CLARK)
        {
          continue;
        }
        for (int level = 1; level <= maxLevel; ++level)
        {
          configs.push_back({ "a", scheme, level, limit, true });
        }
      }
    }
    this->Run(configs, object, control, ScaleMover(control, 0.02));
  }

  /// Case b's object and box.
  struct CaseBScene
  {
    vtkSmartPointer<vtkPolyData> Control;
    vtkSmartPointer<vtkPolyData> Sphere;
    vtkSmartPointer<vtkPolyData> Object;
  };
  CaseBScene MakeCaseB(vtkIdType extra, double half, vtkMinimalStandardRandomSequence* random)
  {
    CaseBScene scene;
    scene.Control = MakeCubeBox(4, half); // 98 points
    scene.Sphere = MakeSphereWithPoints(this->Opts.Quick ? 10000 : 1000000);
    scene.Object = CaseBObject(scene.Sphere, extra, half, random);
    return scene;
  }

  /// The limit binding beside the facet binding, case b's object.
  void CaseLimit()
  {
    vtkNew<vtkMinimalStandardRandomSequence> random;
    random->SetSeed(8);
    const CaseBScene scene = this->MakeCaseB(this->Opts.Quick ? 200 : 10000, 1.3, random);
    std::cout << "\n(limit) case b's " << scene.Object->GetNumberOfPoints()
              << " points: facet binding (Limit off) and limit binding (Limit on)" << std::endl;
    PrintHeader();
    this->Run({ { "b:facet", vtkFFDControlSurface::LOOP, 3, false, false },
                { "b:limit", vtkFFDControlSurface::LOOP, 3, true, false },
                { "b:facet", vtkFFDControlSurface::CATMULL_CLARK, 3, false, false },
                { "b:limit", vtkFFDControlSurface::CATMULL_CLARK, 3, true, false } },
      scene.Object, scene.Control, ScaleMover(scene.Control, 0.02));
  }

  void CaseB()
  {
    const bool quick = this->Opts.Quick;
    const vtkIdType extra = quick ? 200 : 10000;
    const double half = 1.3;
    vtkNew<vtkMinimalStandardRandomSequence> random;
    random->SetSeed(8);
    const CaseBScene scene = this->MakeCaseB(extra, half, random);
    const auto& control = scene.Control;
    const auto& sphere = scene.Sphere;
    const auto& object = scene.Object;
    std::cout << "\n(b) " << object->GetNumberOfPoints() << " points (a sphere of "
              << sphere->GetNumberOfPoints() << ", " << extra << " at 10x the object size, "
              << extra << " on the medial axis: centre and diagonals) in a box of "
              << control->GetNumberOfPoints() << " points" << std::endl;
    PrintHeader();
    this->Run({ { "b", vtkFFDControlSurface::LOOP, 3, false, true },
                { "b", vtkFFDControlSurface::CATMULL_CLARK, 3, false, true },
                { "b:limit", vtkFFDControlSurface::LOOP, 3, true, false },
                { "b:limit", vtkFFDControlSurface::CATMULL_CLARK, 3, true, false },
                { "b:blend", vtkFFDControlSurface::LOOP, 3, false, true, true } },
      object, control, ScaleMover(control, 0.02));

    // Subsets: the bind cost per kind of point.
    const vtkIdType subset = quick ? 2000 : 50000;
    std::cout << "\n(b) subsets of " << subset
              << " points, for the bind cost per point of each kind (Loop level 3)" << std::endl;
    PrintHeader();
    const std::pair<std::string, vtkSmartPointer<vtkPolyData>> subsets[] = {
      { "b:surface", Subsample(sphere, subset) }, { "b:far", MakeCloud(FarPoints(subset, random)) },
      { "b:medial", MakeCloud(MedialPoints(subset, half)) },
      { "b:cloud", MakeCloud(CloudPoints(subset, half, random)) }
    };
    for (const auto& s : subsets)
    {
      this->Run({ { s.first, vtkFFDControlSurface::LOOP, 3, false, false } }, s.second, control,
        ScaleMover(control, 0.02));
    }
  }

  /// The cost side of blended binding's frontier: case b's object and box, Loop
  /// level 3, nearest and blended over BlendWidth 1, 2, 3 and MaximumAnchors 8, 16, 24, in one
  /// run (the stretch side is case tears). No vtkDeformPointSet.
  void CaseBlendCost()
  {
    const double half = 1.3;
    auto control = MakeCubeBox(4, half);
    vtkNew<vtkMinimalStandardRandomSequence> random;
    random->SetSeed(8);
    auto sphere = MakeSphereWithPoints(this->Opts.Quick ? 10000 : 1000000);
    auto object = CaseBObject(sphere, this->Opts.Quick ? 200 : 10000, half, random);
    std::cout << "\n(blendcost) case b's " << object->GetNumberOfPoints()
              << " points in its box of " << control->GetNumberOfPoints()
              << " points, Loop level 3, blended rows b:w<BlendWidth>K<MaximumAnchors>"
              << std::endl;
    PrintHeader();
    std::vector<Config> configs = { { "b", vtkFFDControlSurface::LOOP, 3, false, false } };
    vtkNew<vtkFFDBind> defaults;
    for (double width : { 1.0, 2.0, 3.0 })
    {
      for (int anchors : { 8, 16, 24 })
      {
        std::ostringstream name;
        name << "b:w" << width << "K" << anchors;
        if (width == defaults->GetBlendWidth() && anchors == defaults->GetMaximumAnchors())
        {
          name.str("b:blend"); // the row the summary reads
        }
        configs.push_back(
          { name.str(), vtkFFDControlSurface::LOOP, 3, false, false, true, width, anchors });
      }
    }
    this->Run(configs, object, control, ScaleMover(control, 0.02));

    // Memory: binding bytes per point in boxes of 98, 1,946 and 20,186 control
    // points, Loop level 2 as in case c, on a small sphere (the bytes do not depend on it).
    auto small = MakeSphereWithPoints(this->Opts.Quick ? 200 : 1000);
    std::cout << "\n(blendcost) bytes per point: a sphere of " << small->GetNumberOfPoints()
              << " points in boxes of growing size (Loop level 2)" << std::endl;
    PrintHeader();
    for (int n : { 4, 18, 58 })
    {
      auto box = MakeCubeBox(n, half);
      this->Run({ { "mem:blend", vtkFFDControlSurface::LOOP, 2, false, false, true } }, small, box,
        ScaleMover(box, 0.1 / n));
    }
  }

  void CaseC()
  {
    const bool quick = this->Opts.Quick;
    auto object = MakeSphereWithPoints(quick ? 5000 : 100000);
    std::cout << "\n(c) sphere of " << object->GetNumberOfPoints()
              << " points in boxes of growing size (Loop level 2)" << std::endl;
    PrintHeader();
    // 6 n^2 + 2 points: n = 4 -> 98, 18 -> 1946, 58 -> 20186.
    const std::vector<int> sizes =
      quick ? std::vector<int>{ 2, 4, 8 } : std::vector<int>{ 4, 18, 58 };
    for (int n : sizes)
    {
      auto control = MakeCubeBox(n, 1.3);
      this->Run({ { "c", vtkFFDControlSurface::LOOP, 2, false, true },
                  { "c:blend", vtkFFDControlSurface::LOOP, 2, false, false, true } },
        object, control, ScaleMover(control, 0.1 / n));
    }
  }

  /// Local updates: drags of one and of ten control vertices of case b's box, on case
  /// b's object at 1M and 5M points, against whole-mesh edits (full updates) of the same run.
  void CaseDrag()
  {
    const bool quick = this->Opts.Quick;
    const double half = 1.3;
    auto control = MakeCubeBox(4, half);
    // The dragged vertices: a corner (valence 3), an edge point, a face centre, two face points.
    DragEdits edits{ control, {} };
    const double at[5][3] = { { 1, 1, 1 }, { 1, 1, 0 }, { 1, 0, 0 }, { 0.5, -0.5, 1 },
      { -1, 0.5, 0 } };
    for (const auto& p : at)
    {
      const double target[3] = { half * p[0], half * p[1], half * p[2] };
      edits.Handles.push_back(edits.Nearest(target, 1)[0]);
    }
    const int rounds = quick ? 1 : 5;
    const std::vector<vtkIdType> sizes =
      quick ? std::vector<vtkIdType>{ 20000, 80000 } : std::vector<vtkIdType>{ 1000000, 5000000 };
    for (vtkIdType size : sizes)
    {
      vtkNew<vtkMinimalStandardRandomSequence> random;
      random->SetSeed(8);
      const vtkIdType extra = quick ? 200 : 10000;
      auto object = CaseBObject(MakeSphereWithPoints(size), extra, half, random);
      std::cout << "\n(drag) " << object->GetNumberOfPoints() << " points (case b's object) in the "
                << control->GetNumberOfPoints() << "-point box; " << 10 * rounds
                << " updates of each edit" << std::endl;
      PrintDragHeader();
      for (int threads : this->Opts.Threads)
      {
        this->SetThreads(threads);
        for (int scheme : { vtkFFDControlSurface::LOOP, vtkFFDControlSurface::CATMULL_CLARK })
        {
          DragRow row =
            MeasureDrag({ "drag", scheme, 3, false, false }, threads, object, edits, rounds);
          if (!row.Skipped.empty() || !row.Bitwise)
          {
            ++this->Failures;
          }
          PrintDragRow(row);
          this->DragRows.push_back(row);
        }
      }
    }
  }

  void CaseBunny()
  {
    const std::string file = this->Opts.DataDir + "/stanford-bunny.obj";
    struct stat info;
    if (stat(file.c_str(), &info) != 0)
    {
      std::cout << "\n(bunny) skipped: " << file << " is absent" << std::endl;
      return;
    }
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(file.c_str());
    vtkNew<vtkCleanPolyData> clean;
    clean->SetInputConnection(reader->GetOutputPort());
    clean->Update();
    auto object = vtkSmartPointer<vtkPolyData>::New();
    object->DeepCopy(clean->GetOutput());
    if (this->Opts.Quick)
    {
      object = Subsample(object, 3000);
    }
    double b[6];
    object->GetBounds(b);
    const double margin = 0.05 * Diagonal(object);
    const int divisions[3] = { 4, 4, 4 };
    const double lo[3] = { b[0] - margin, b[2] - margin, b[4] - margin };
    const double hi[3] = { b[1] + margin, b[3] + margin, b[5] + margin };
    auto control = MakeBox(divisions, lo, hi);
    std::cout << "\n(bunny) Stanford bunny, " << object->GetNumberOfPoints()
              << " points, in a box cage of " << control->GetNumberOfPoints()
              << " points (margin 5% of the diagonal); the cage top moves" << std::endl;
    PrintHeader();
    std::vector<Config> configs;
    for (int scheme : { vtkFFDControlSurface::LOOP, vtkFFDControlSurface::CATMULL_CLARK })
    {
      for (int level = 1; level <= 3; ++level)
      {
        configs.push_back({ "bunny", scheme, level, false, true });
      }
      configs.push_back({ "bunny:blend", scheme, 3, false, true, true });
    }
    this->Run(configs, object, control, TopMover{ lo[2], hi[2], 0.1 * (hi[2] - lo[2]) });
  }

  /// A dragged vertex of case b's box costs the points it moves.
  void DragSummary(int threads)
  {
    auto verdict = [](bool ok) { return ok ? "MET    " : "NOT MET"; };
    std::map<std::string, std::vector<const DragRow*>> byScheme;
    for (const DragRow& r : this->DragRows)
    {
      if (r.Skipped.empty() && r.Threads == threads)
      {
        byScheme[SchemeLabel(r.Setup)].push_back(&r);
      }
    }
    for (const auto& scheme : byScheme)
    {
      for (const DragRow* r : scheme.second)
      {
        const double full = Median(r->Series[0].Total);
        const double one = Median(r->Series[1].Total);
        const double target = r->Points >= 4000000 ? 5.0 : 1.0;
        const bool sized = r->Points >= 1000000;
        std::cout << (sized ? verdict(one <= target) : "n/a    ") << " (drag) " << r->Points
                  << " points, " << scheme.first << " L3, " << threads
                  << " thr: one vertex dragged " << Fmt(one) << " ms <= " << Fmt(target)
                  << " ms (full update " << Fmt(full) << " ms, x" << Fmt(full / one) << "; placed "
                  << Fmt(Median(r->Series[1].Placed)) << " points)" << std::endl;
      }
      if (scheme.second.size() >= 2)
      {
        // The same edits on a larger object: the time per placed point and the fixed part.
        std::ostringstream fits;
        std::vector<std::pair<double, double>> lines;
        for (const DragRow* r : scheme.second)
        {
          std::vector<double> placed, total;
          for (std::size_t k = 1; k < 3; ++k)
          {
            placed.insert(placed.end(), r->Series[k].Placed.begin(), r->Series[k].Placed.end());
            total.insert(total.end(), r->Series[k].Total.begin(), r->Series[k].Total.end());
          }
          lines.push_back(FitLine(placed, total));
          fits << " " << r->Points << " points: " << Fmt(1e3 * lines.back().first) << " us + "
               << Fmt(1e6 * lines.back().second) << " ns x placed;";
        }
        const double slopes = lines.back().second / lines.front().second;
        const double fixed = lines.back().first - lines.front().first;
        std::cout << verdict(slopes <= 1.5 && fixed <= 0.2) << " (drag) " << scheme.first << ", "
                  << threads
                  << " thr: the update grows with the points placed, not with the object "
                     "(slopes x"
                  << Fmt(slopes) << " <= 1.5, fixed part +" << Fmt(fixed)
                  << " ms <= 0.2):" << fits.str() << std::endl;
      }
    }
  }

  /// The tear measurement (FFDTestTears.h), and the frontier of blended binding:
  /// largest and 99.9th-percentile edge stretch against anchors, bytes, bind and update time.
  void CaseTears()
  {
    auto object = ffdtears::LoadSpot(this->Opts.DataDir);
    if (!object)
    {
      std::cout << "\n(tears) skipped: its figures are spot's" << std::endl;
      return;
    }
    const std::string name = "spot";
    if (this->Opts.Quick)
    {
      object = ffdtears::Refined(object, 0);
    }
    auto control = ffdtears::MakeBox(object);
    auto rest = ffdtears::Surface(control);
    auto moved = ffdtears::Surface(ffdtears::IssueEdit(control, ffdtears::Diagonal(object)));
    const int threads = *std::max_element(this->Opts.Threads.begin(), this->Opts.Threads.end());
    this->SetThreads(threads);
    std::cout << "\n(tears) " << name << " in a box of " << control->GetNumberOfPoints()
              << " control points, Loop level 3, the edit of ffd_band_blend_study.py (ties by "
                 "point id), "
              << threads
              << " thread(s); L1, L2 = the object split 1-to-4 once, "
                 "twice"
              << std::endl;
    std::cout << std::left << std::setw(24) << "binding" << std::right << std::setw(4) << "L"
              << std::setw(8) << "points" << std::setw(9) << "max" << std::setw(9) << "99.9%"
              << std::setw(9) << "anchors" << std::setw(7) << "B/pt" << std::setw(10)
              << "bind us/pt" << std::setw(11) << "deform ms" << std::endl;
    struct Setting
    {
      int Mode;
      double Width;
      int Anchors;
    };
    vtkNew<vtkFFDBind> defaults;
    std::vector<Setting> settings = { { vtkFFDBind::NEAREST, 0.0, 1 },
      { vtkFFDBind::BLENDED, defaults->GetBlendWidth(), defaults->GetMaximumAnchors() } };
    if (!this->Opts.Quick)
    {
      for (double width : { 1.0, 2.0, 3.0 })
      {
        for (int anchors : { 8, 16, 24 })
        {
          if (width != defaults->GetBlendWidth() || anchors != defaults->GetMaximumAnchors())
          {
            settings.push_back({ vtkFFDBind::BLENDED, width, anchors });
          }
        }
      }
    }
    const int levels = this->Opts.Quick ? 1 : 3;
    std::vector<vtkSmartPointer<vtkPolyData>> objects;
    for (int level = 0; level < levels; ++level)
    {
      objects.push_back(ffdtears::Refined(object, level));
    }
    for (const Setting& setting : settings)
    {
      std::ostringstream label;
      label << (setting.Mode == vtkFFDBind::NEAREST ? "nearest" : "blended");
      if (setting.Mode == vtkFFDBind::BLENDED)
      {
        label << " w " << setting.Width << " K " << setting.Anchors;
      }
      for (int level = 0; level < levels; ++level)
      {
        const ffdtears::Figures f = ffdtears::Measure(
          objects[level], rest, moved, setting.Mode, setting.Width, setting.Anchors);
        const vtkIdType n = objects[level]->GetNumberOfPoints();
        std::cout << std::left << std::setw(24) << label.str() << std::right << std::setw(4)
                  << level << std::setw(8) << n << std::setw(9) << Fmt(f.MaxStretch) << std::setw(9)
                  << Fmt(f.P999Stretch) << std::setw(9) << Fmt(f.AnchorsPerPoint) << std::setw(7)
                  << Fmt(f.BytesPerPoint) << std::setw(10)
                  << Fmt(1000.0 * f.BindMs / static_cast<double>(n)) << std::setw(11)
                  << Fmt(f.UpdateMs) << std::endl;
      }
    }
  }

  void Summary()
  {
    std::cout << "\nSpeed targets (from the rows above; 'n/a' where a case did not run)"
              << std::endl;
    auto rows = [&](const std::string& name, int threads)
    {
      std::vector<const Row*> result;
      for (const Row& row : this->Rows)
      {
        if (row.Setup.Case == name && row.Threads == threads && row.Skipped.empty())
        {
          result.push_back(&row);
        }
      }
      return result;
    };
    auto verdict = [](bool ok) { return ok ? "MET    " : "NOT MET"; };
    const int maxThreads = *std::max_element(this->Opts.Threads.begin(), this->Opts.Threads.end());
    const int minThreads = *std::min_element(this->Opts.Threads.begin(), this->Opts.Threads.end());

    // (a) level 4 update under 1 ms on one core.
    {
      std::ostringstream line;
      double worst = 0.0;
      int count = 0;
      for (const Row* r : rows("a", 1))
      {
        if (r->Setup.Level == 4)
        {
          worst = std::max(worst, r->UpdateTotal);
          line << " " << SchemeLabel(r->Setup) << " " << Fmt(r->UpdateTotal);
          ++count;
        }
      }
      if (count)
      {
        std::cout << verdict(worst < 1.0)
                  << " (a) one update at level 4, 1 thread, < 1 ms:" << line.str() << " ms"
                  << std::endl;
      }
      else
      {
        std::cout << "n/a     (a) level 4 at 1 thread did not run" << std::endl;
      }
    }
    // (b) deform within 2x of the floor; bind < 2 s on 2 cores; 50x / 13x over DPS.
    std::vector<const Row*> caseB;
    for (int threads : this->Opts.Threads)
    {
      for (const Row* r : rows("b", threads))
      {
        caseB.push_back(r);
      }
    }
    for (const Row* r : caseB)
    {
      const std::string what = " (b) " + SchemeLabel(r->Setup) + " L" +
        std::to_string(r->Setup.Level) + ", " + std::to_string(r->Threads) + " thr: ";
      std::cout << verdict(r->Deform <= 2.0 * r->Floor) << what << "deform " << Fmt(r->Deform)
                << " ms <= 2 x floor " << Fmt(r->Floor) << " ms (ratio "
                << Fmt(r->Deform / r->Floor) << ")" << std::endl;
      std::cout << verdict(r->Build + r->Bind < 2000.0) << what
                << "build + bind (target on 2 cores) " << Fmt(r->Build + r->Bind) << " ms < 2000 ms"
                << std::endl;
      if (r->DPS.Measured || r->DPS.Estimated)
      {
        const std::string est = r->DPS.Estimated ? " (DPS estimated)" : "";
        const double defX = r->DPS.Deform / r->UpdateTotal;
        const double bindX = r->DPS.Bind / (r->Build + r->Bind);
        std::cout << verdict(defX >= 50.0) << what << "DPS deform / our update " << Fmt(defX)
                  << "x >= 50x" << est << std::endl;
        std::cout << verdict(bindX >= 13.0) << what << "DPS bind / our build + bind " << Fmt(bindX)
                  << "x >= 13x" << est << std::endl;
      }
    }
    // Memory per point independent of the control mesh size; (c) bind growth.
    {
      const auto c = rows("c", maxThreads);
      if (c.size() >= 2)
      {
        bool constant = true;
        std::ostringstream bytes, dps, growth;
        for (const Row* r : c)
        {
          constant &= r->BytesPerPoint == c.front()->BytesPerPoint;
          bytes << " " << r->ControlPoints << ": " << Fmt(r->BytesPerPoint);
          dps << " " << r->ControlPoints << ": " << Fmt(r->DPS.BytesPerPoint, r->DPS.Estimated);
        }
        std::cout << verdict(constant) << " binding bytes/point vs control size:" << bytes.str()
                  << " (vtkDeformPointSet:" << dps.str() << ")" << std::endl;
        const Row* first = c.front();
        bool logLike = true;
        for (const Row* r : c)
        {
          const double ratio = (r->Build + r->Bind) / (first->Build + first->Bind);
          const double bindOnly = r->Bind / first->Bind;
          const double logRatio =
            std::log(double(r->ControlPoints)) / std::log(double(first->ControlPoints));
          const double sizeRatio = double(r->ControlPoints) / double(first->ControlPoints);
          growth << "\n          " << first->ControlPoints << " -> " << r->ControlPoints
                 << " control points (x" << Fmt(sizeRatio) << ", log x" << Fmt(logRatio)
                 << "): bind x" << Fmt(bindOnly) << ", first bind (builds the BVH) x"
                 << Fmt(r->FirstBind / first->FirstBind) << ", build + bind x" << Fmt(ratio);
          // "about log": allow 2x the log ratio.
          logLike &= bindOnly <= 2.0 * logRatio;
        }
        std::cout << verdict(logLike)
                  << " (c) bind (vtkFFDBind) grows no faster than ~log(control size), "
                  << maxThreads << " thr:" << growth.str() << std::endl;
      }
    }
    // Blender on the bunny.
    for (int threads : { minThreads, maxThreads })
    {
      for (const Row* r : rows("bunny", threads))
      {
        const double bind = r->Build + r->Bind;
        std::cout << verdict(bind <= 40.0 && r->UpdateTotal <= 0.9) << " bunny "
                  << SchemeLabel(r->Setup) << " L" << r->Setup.Level << ", " << threads
                  << " thr: build + bind " << Fmt(bind) << " ms (Blender 80, target <= 40, x"
                  << Fmt(80.0 / bind) << " faster), update " << Fmt(r->UpdateTotal)
                  << " ms (Blender 4.5, target <= 0.9, x" << Fmt(4.5 / r->UpdateTotal) << " faster)"
                  << std::endl;
      }
      if (minThreads == maxThreads)
      {
        break;
      }
    }
    // Blended binding's cost and memory.
    std::cout << "\nTargets of blended binding (default settings)" << std::endl;
    for (const Row* r : rows("b:blend", maxThreads))
    {
      const double bind = r->Build + r->Bind;
      std::cout << verdict(bind <= 2000.0) << " (b) " << r->Points << " points, " << maxThreads
                << " thr: blended build + bind " << Fmt(bind) << " ms (target <= 2000)"
                << std::endl;
      std::cout << verdict(r->UpdateTotal <= 100.0) << " (b) blended update " << Fmt(r->UpdateTotal)
                << " ms (target <= 100; Blender Surface Deform 292, vtkDeformPointSet "
                << Fmt(r->DPS.Deform, r->DPS.Estimated) << " here)" << std::endl;
    }
    for (const Row* r : rows("bunny:blend", maxThreads))
    {
      std::cout << verdict(r->UpdateTotal <= 4.5) << " bunny " << SchemeLabel(r->Setup) << " L"
                << r->Setup.Level << ", " << maxThreads << " thr: blended update "
                << Fmt(r->UpdateTotal) << " ms (target <= 4.5, Surface Deform's)" << std::endl;
    }
    {
      std::ostringstream sizes;
      std::vector<double> bytes;
      for (const Row* r : rows("c:blend", maxThreads))
      {
        bytes.push_back(r->BytesPerPoint);
        sizes << " " << r->ControlPoints << " ctrl: " << Fmt(r->BytesPerPoint) << " B/pt";
      }
      for (const Row* r : rows("mem:blend", maxThreads))
      {
        bytes.push_back(r->BytesPerPoint);
        sizes << " " << r->ControlPoints << " ctrl: " << Fmt(r->BytesPerPoint) << " B/pt";
      }
      if (!bytes.empty())
      {
        const bool same = *std::min_element(bytes.begin(), bytes.end()) ==
          *std::max_element(bytes.begin(), bytes.end());
        std::cout << verdict(same)
                  << " (c, blendcost) blended bytes per point the same at every control size:"
                  << sizes.str() << std::endl;
      }
    }
    for (const std::string& note : this->Notes)
    {
      std::cout << "note: " << note << std::endl;
    }
  }
};

std::vector<std::string> Split(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ','))
  {
    if (!part.empty())
    {
      parts.push_back(part);
    }
  }
  return parts;
}

void PrintUsage()
{
  std::cout
    << "ffd_benchmark: SubdivisionFFD against vtkDeformPointSet\n"
       "  ffd_benchmark [--quick] [--case a|b|c|bunny|refine|tears|drag|all[,...]]\n"
       "                [--threads 1,2]\n"
       "                [--updates N] [--dps-cap SECONDS] [--dps-mem GB] [--data DIR]\n"
       "  --quick     small sizes (the ctest smoke run)\n"
       "  --case      a: ~16k points, 44-vertex box, levels 1-4, every scheme (+Limit)\n"
       "              b: ~1M points incl. far and medial-axis points, 98-vertex box, level 3\n"
       "              c: 100k points, boxes of ~100, 2,000, 20,000 vertices, Loop level 2\n"
       "              bunny: Stanford bunny in a 98-vertex cage vs Blender's 80 ms / 4.5 ms\n"
       "              refine: vtkFFDAdaptiveRefine on a sphere and spot vs a uniform split\n"
       "              tears: edge stretch of nearest and blended binding, and the\n"
       "              blended frontier over BlendWidth and MaximumAnchors\n"
       "              blendcost: bind and update time of that frontier on case b's 1M points\n"
       "  b, c and bunny also run blended binding (rows b:blend, c:blend, bunny:blend)\n"
       "              drag: local updates, 1 and 10 vertices dragged, 1M and 5M points\n"
       "  --threads   thread counts (default 1,2) of VTK's SMP backend: STDThread unless\n"
       "              VTK_SMP_BACKEND_IN_USE names one; our filters follow it\n"
       "  --updates   control-point moves timed per configuration (default 20)\n"
       "  --dps-cap   skip vtkDeformPointSet above this many seconds (default 120), estimate\n"
       "  --dps-mem   skip it above this many GB of weights (default 4)\n"
       "  --data      directory of stanford-bunny.obj (default " SUBDIVFFD_DATA_DIR ")\n"
       "Columns (ms are medians): build = first control-surface execution, bind1 = first\n"
       "vtkFFDBind (builds the surface's BVH), bind = vtkFFDBind of a modified object (BVH kept),\n"
       "surf upd / deform / upd total = one update after every control point moved, floor = plain\n"
       "pass over the deform's bytes, stream = contiguous 48 B read + 24 B write per point,\n"
       "DPS = vtkDeformPointSet (~ = estimated from a subsample, not run), bind x = DPS bind /\n"
       "(build + bind), def x = DPS def / upd total, B/pt = binding bytes per point.\n";
}
}

int main(int argc, char* argv[])
{
  Options options;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << "missing value after " << arg << std::endl;
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h")
    {
      PrintUsage();
      return 0;
    }
    else if (arg == "--quick")
    {
      options.Quick = true;
    }
    else if (arg == "--case")
    {
      for (const std::string& c : Split(value()))
      {
        options.Cases.push_back(c);
      }
    }
    else if (arg == "--threads")
    {
      options.Threads.clear();
      for (const std::string& t : Split(value()))
      {
        options.Threads.push_back(std::max(1, std::atoi(t.c_str())));
      }
    }
    else if (arg == "--updates")
    {
      options.Updates = std::max(1, std::atoi(value().c_str()));
    }
    else if (arg == "--dps-cap")
    {
      options.DPSCapSeconds = std::atof(value().c_str());
    }
    else if (arg == "--dps-mem")
    {
      options.DPSMemoryGB = std::atof(value().c_str());
    }
    else if (arg == "--data")
    {
      options.DataDir = value();
    }
    else
    {
      std::cerr << "unknown option " << arg << " (see --help)" << std::endl;
      return 2;
    }
  }
  if (options.Threads.empty())
  {
    options.Threads = { 1, 2 };
  }
  if (options.Cases.empty() ||
    std::find(options.Cases.begin(), options.Cases.end(), "all") != options.Cases.end())
  {
    options.Cases = { "a", "b", "c", "bunny", "refine", "tears", "blendcost", "drag" };
  }
  if (options.Quick)
  {
    options.Updates = std::min(options.Updates, 5);
  }

  std::cout << "ffd_benchmark" << (options.Quick ? " --quick" : "")
            << ": our filters and vtkDeformPointSet on VTK's SMP backend "
            << (std::getenv("VTK_SMP_BACKEND_IN_USE") ? vtkSMPTools::GetBackend() : "STDThread")
            << " (our loops on TBB's pool with as many threads), thread counts";
  std::ostringstream dispatch;
  for (int t : options.Threads)
  {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, t);
    std::cout << " " << t;
    // The fixed cost of one threaded loop: a floor under every threaded loop of a
    // sub-millisecond update.
    std::vector<double> calls;
    std::vector<double> sink(1000, 0.0);
    for (int r = 0; r < 200; ++r)
    {
      calls.push_back(TimeMs(
        [&]
        {
          tbb::parallel_for(tbb::blocked_range<vtkIdType>(0, 1000, 100),
            [&](const tbb::blocked_range<vtkIdType>& range)
            {
              for (vtkIdType i = range.begin(); i < range.end(); ++i)
              {
                sink[i] += 1.0;
              }
            });
        }));
    }
    dispatch << " " << t << " thr " << Fmt(1e3 * Median(calls)) << " us;";
  }
  std::cout << ", " << options.Updates << " updates per configuration" << std::endl;
  std::cout << "one tbb::parallel_for over 1000 items (median of 200):" << dispatch.str()
            << std::endl;

  Benchmark benchmark;
  benchmark.Opts = options;
  // Cases that do not go through every thread count run on the largest.
  benchmark.SetThreads(*std::max_element(options.Threads.begin(), options.Threads.end()));
  for (const std::string& c : options.Cases)
  {
    if (c == "a")
    {
      benchmark.CaseA();
    }
    else if (c == "b")
    {
      benchmark.CaseB();
    }
    else if (c == "limit")
    {
      benchmark.CaseLimit();
    }
    else if (c == "c")
    {
      benchmark.CaseC();
    }
    else if (c == "bunny")
    {
      benchmark.CaseBunny();
    }
    else if (c == "refine")
    {
      RunRefineCase(options.DataDir, options.Quick);
    }
    else if (c == "tears")
    {
      benchmark.CaseTears();
    }
    else if (c == "blendcost")
    {
      benchmark.CaseBlendCost();
    }
    else if (c == "drag")
    {
      benchmark.CaseDrag();
    }
    else
    {
      std::cerr << "unknown case " << c << " (a, b, c, bunny, refine, tears, blendcost, drag, all)"
                << std::endl;
      return 2;
    }
  }
  benchmark.Summary();
  if (benchmark.Failures > 0)
  {
    std::cout << "ERROR: " << benchmark.Failures << " configuration(s) failed (see SKIPPED)"
              << std::endl;
    return 1;
  }
  return 0;
}
