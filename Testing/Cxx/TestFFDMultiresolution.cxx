// SPDX-License-Identifier: BSD-3-Clause
// Multiresolution editing (paper section 3.5) and the influence region (paper figures 12, 15, 22).
// What is checked, and why:
// 1. The refined control mesh. vtkFFDControlSurface with OutputTriangles off and Level 1 gives
//    the next-level polygons of the scheme; used as a control mesh C1, its surface at level L-1
//    must be the surface of C0 at level L (the schemes are applied level by level), or rebinding
//    after a refinement would change the shape. Point sets (the orderings may differ) to 1e-12
//    and equal triangle counts, L = 2, 3, 4, for Loop, Catmull-Clark and Doo-Sabin (and Modified
//    Butterfly, which is refined level by level too), on closed meshes with extraordinary
//    vertices (the cube, a 2x2-per-side box, an icosahedron) and on open ones: the cube without
//    its top face (a smooth rim with no vertex in a single face, so the "edge and corner" rule
//    tags no corner in C0 and none appears in C1) and a non-planar 3x3 quad patch, whose corners
//    are each in a single face and so tagged sharp (the child of such a corner is again in a
//    single face of C1, so the tag carries over; that the level-3 surface of C0 and the level-2
//    surface of C1 both interpolate those corners is checked too). With Limit (Loop and
//    Catmull-Clark) both are the exact limit surface of the same control, so C1 at level L-1
//    with Limit must equal C0 at level L with Limit, to 1e-12 as well.
// 2. FFDInfluence is a derivative. For object points on the surface itself (the vertices and the
//    triangle centroids of the level-3 surface; with Limit, whose binding is on the exact limit
//    surface, only the vertices, which are limit points) the local coordinates are zero, so a
//    move s of control vertex k moves the point by exactly influence x s (subdivision is linear).
//    Each of x, y, z is stepped by h = 1e-6 in turn and all three components of the motion
//    (against the deformation with the unmoved control mesh, so the binding's own rounding
//    cancels) must equal influence x step to 1e-9 x h. Every scheme, Loop and Catmull-Clark also
//    with Limit, a 2x2 box, three control vertices (a corner of valence 3, extraordinary for the
//    quad schemes; an edge midpoint and a face centre). The residual is rounding only: one ulp
//    of coordinates near 1 divided by h is 2.2e-10, and about 4e-10 was measured at writing.
// 3. The influence region of a control vertex shrinks with each refinement (paper figure 22):
//    C0 sphere-like (icosahedron for Loop and Butterfly, cube for Catmull-Clark and Doo-Sabin),
//    C1, C2, C3 each the refinement of the previous; a dense, uniform (Fibonacci) sphere of points
//    bound to the level-3 surface of each; in each C_l the control vertex nearest to a fixed
//    direction near +z. The number of points with FFDInfluence above rounding (> 1e-15) must at
//    least halve at each step for the approximating schemes, and all of them must be > 1e-12 (no
//    numerical tail); Butterfly (wider support, negative weights, figure 12) is printed only.
//    Values of +-1e-19 or so appear where an anchor lies on an edge (1 - b0 - b1 rounds to either
//    side of 0, depending on the last bits of the surface points): the rounding of a zero, so
//    not counted.
// 4. Rebinding after refinement is an identity: an object deformed with a non-rigid edit of C0,
//    bound to C1' = refine(moved C0) at level L-1 and deformed with C1' unchanged stays where it
//    was, to 1e-9 x diagonal. Then a local edit of one C1' vertex: every point with FFDInfluence
//    > 0 must move, and every point anchored in a triangle none of whose corners nor corner
//    normals changed must stay bitwise where the identity put it. Points with FFDInfluence = 0
//    can still move, so they are counted and printed, not forbidden: the frame U = v2 - v1,
//    V = v3 - v1 uses all three corners whatever the barycentric weights (an anchor on the edge
//    opposite a moved corner), and the vertex normals W follow the surface one ring beyond the
//    moved vertices (points off the surface, w != 0). The influence is the weight of the anchor
//    q only (the SPEC's definition), so the region a vertex moves is the influence region plus
//    that rim; this test checks that the rim is all there is.
// 5. Errors, with a MessageObserver: InfluenceControlPoint >= the control point count (both
//    numbers named, empty output); a surface without the stencil arrays with InfluenceControlPoint
//    set (the arrays named, empty output); the same surface with InfluenceControlPoint = -1 binds.

#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"

#include <cstdlib>
#include <functional>

namespace
{
/// Influences this small are the rounding of a zero weight (section 3).
constexpr double RoundingOfZero = 1e-15;
/// The output of vtkFFDControlSurface, detached from its pipeline; any error is a failure.
vtkSmartPointer<vtkPolyData> Surface(
  vtkPolyData* control, const ffdtest::Setting& setting, int level, bool triangles = true)
{
  vtkNew<ffdtest::MessageObserver> observer;
  vtkNew<vtkFFDControlSurface> surface;
  observer->Watch(surface);
  surface->SetInputData(control);
  surface->SetScheme(setting.Scheme);
  surface->SetLimit(setting.Limit);
  surface->SetLevel(level);
  surface->SetOutputTriangles(triangles);
  surface->Update();
  if (!observer->Errors.empty())
  {
    std::cout << "FAILED: " << setting.Name() << " level " << level
              << " reported: " << observer->Errors << std::endl;
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(surface->GetOutput());
  return result;
}

/// The refined control mesh: level 1 of the scheme, polygons not triangulated.
vtkSmartPointer<vtkPolyData> Refine(vtkPolyData* control, int scheme)
{
  auto refined = Surface(control, { scheme, false }, 1, false);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(refined->GetPoints());
  mesh->SetPolys(refined->GetPolys());
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(mesh);
  return result;
}

/// Bind `object` to `surface`, writing the influence of control point k (-1: none).
vtkSmartPointer<vtkPointSet> Bind(vtkPointSet* object, vtkPolyData* surface, vtkIdType k)
{
  vtkNew<ffdtest::MessageObserver> observer;
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: its influence is linear to rounding
  observer->Watch(bind);
  bind->SetInputData(object);
  bind->SetSurfaceData(surface);
  bind->SetInfluenceControlPoint(k);
  bind->Update();
  if (!observer->Errors.empty())
  {
    std::cout << "FAILED: binding reported: " << observer->Errors << std::endl;
  }
  vtkSmartPointer<vtkPointSet> result;
  result.TakeReference(bind->GetOutput()->NewInstance());
  result->DeepCopy(bind->GetOutput());
  return result;
}

vtkSmartPointer<vtkPointSet> Deform(vtkPointSet* bound, vtkPolyData* surface)
{
  vtkNew<ffdtest::MessageObserver> observer;
  vtkNew<vtkFFDDeform> deform;
  observer->Watch(deform);
  deform->SetInputData(bound);
  deform->SetSurfaceData(surface);
  deform->Update();
  if (!observer->Errors.empty())
  {
    std::cout << "FAILED: deformation reported: " << observer->Errors << std::endl;
  }
  vtkSmartPointer<vtkPointSet> result;
  result.TakeReference(deform->GetOutput()->NewInstance());
  result->DeepCopy(deform->GetOutput());
  return result;
}

/// A copy of `mesh` with the points moved by `move`.
vtkSmartPointer<vtkPolyData> Moved(
  vtkPolyData* mesh, const std::function<void(vtkIdType, double[3])>& move)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(mesh);
  for (vtkIdType i = 0; i < result->GetNumberOfPoints(); ++i)
  {
    double p[3];
    result->GetPoint(i, p);
    move(i, p);
    result->GetPoints()->SetPoint(i, p);
  }
  return result;
}

/// The cube without its z = +1 face (an open box: a rim of 4 boundary edges).
vtkSmartPointer<vtkPolyData> MakeOpenCube()
{
  auto cube = ffdtest::MakeCube();
  vtkNew<vtkCellArray> polys;
  for (vtkIdType c = 0; c < cube->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    cube->GetCellPoints(c, npts, ids);
    bool top = true;
    for (vtkIdType k = 0; k < npts; ++k)
    {
      top = top && cube->GetPoint(ids[k])[2] > 0.0;
    }
    if (!top)
    {
      polys->InsertNextCell(npts, ids);
    }
  }
  cube->SetPolys(polys);
  return cube;
}

/// The point of `mesh` nearest to `target` (lowest id on ties).
vtkIdType NearestPoint(vtkPointSet* mesh, const double target[3])
{
  vtkIdType best = -1;
  double bestDistance = VTK_DOUBLE_MAX;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    const double d = vtkMath::Distance2BetweenPoints(mesh->GetPoint(i), target);
    if (d < bestDistance)
    {
      bestDistance = d;
      best = i;
    }
  }
  return best;
}

/// The point of `mesh` whose direction from the origin is nearest to `direction` (unit).
vtkIdType NearestInDirection(vtkPointSet* mesh, const double direction[3])
{
  vtkIdType best = -1;
  double bestCosine = -2.0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    const double cosine = vtkMath::Dot(p, direction) / vtkMath::Norm(p);
    if (cosine > bestCosine)
    {
      bestCosine = cosine;
      best = i;
    }
  }
  return best;
}

/// n points spread uniformly on a sphere (Fibonacci lattice), without cells.
vtkSmartPointer<vtkPolyData> MakeFibonacciSphere(int n, double radius)
{
  std::vector<double> xyz;
  const double golden = vtkMath::Pi() * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(1.0 - z * z);
    xyz.insert(xyz.end(),
      { radius * r * std::cos(golden * i), radius * r * std::sin(golden * i), radius * z });
  }
  return ffdtest::MakePolyData(xyz, {});
}

/// The first message of an observer's text, without VTK's "ERROR: In file, line" header (which
/// would read as a failure to ctest).
std::string Said(const std::string& errors)
{
  const std::size_t start = errors.find("): ");
  if (start == std::string::npos)
  {
    return "(nothing)";
  }
  const std::size_t end = errors.find('\n', start);
  return "\"" + errors.substr(start + 3, end == std::string::npos ? end : end - start - 3) + "\"";
}

/// An open, non-planar patch of n x n quads over [-1, 1]^2: its four corners are each in a single
/// face (corner tags of the "edge and corner" rule for Loop and Catmull-Clark).
vtkSmartPointer<vtkPolyData> MakeOpenPatch(int n)
{
  std::vector<double> xyz;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
      xyz.insert(xyz.end(), { x, y, 0.3 * (x * x - y * y) + 0.2 * x * y * y });
    }
  }
  std::vector<std::vector<vtkIdType>> faces;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i;
      faces.push_back({ a, a + 1, a + n + 2, a + n + 1 });
    }
  }
  return ffdtest::MakePolyData(xyz, faces);
}

std::string PointText(vtkPointSet* mesh, vtkIdType i)
{
  double p[3];
  mesh->GetPoint(i, p);
  std::ostringstream text;
  text << std::fixed << std::setprecision(3) << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return text.str();
}

// ---- 1. The refined control mesh ---------------------------------------------------------

bool CheckRefinedControl(const std::string& name, vtkPolyData* control, int scheme)
{
  bool ok = true;
  auto refined = Refine(control, scheme);
  const std::string what = std::string(vtkFFDControlSurface::GetSchemeName(scheme)) + ", " + name;
  std::cout << what << ": C0 has " << control->GetNumberOfPoints() << " points and "
            << control->GetNumberOfPolys() << " polygons, C1 " << refined->GetNumberOfPoints()
            << " points and " << refined->GetNumberOfPolys() << " polygons" << std::endl;
  std::vector<bool> limits = { false };
  if (scheme == vtkFFDControlSurface::LOOP || scheme == vtkFFDControlSurface::CATMULL_CLARK)
  {
    limits.push_back(true);
  }
  for (bool limit : limits)
  {
    for (int level = 2; level <= 4; ++level)
    {
      auto original = Surface(control, { scheme, limit }, level);
      auto fromRefined = Surface(refined, { scheme, limit }, level - 1);
      const double distance = ffdtest::PointSetDistance(original, fromRefined);
      ok &= ffdtest::Check(
        original->GetNumberOfPolys() == fromRefined->GetNumberOfPolys() && distance <= 1e-12,
        what + (limit ? ", Limit" : "") + ": C0 at level " + std::to_string(level) + " (" +
          std::to_string(original->GetNumberOfPoints()) + " points, " +
          std::to_string(original->GetNumberOfPolys()) + " triangles) vs C1 at level " +
          std::to_string(level - 1) + " (" + std::to_string(fromRefined->GetNumberOfPoints()) +
          " points, " + std::to_string(fromRefined->GetNumberOfPolys()) +
          " triangles): point-set distance " + ffdtest::Format(distance) + " (tolerance 1e-12)");
    }
  }
  return ok;
}

// ---- 2. FFDInfluence as a finite difference ------------------------------------------------

bool CheckFiniteDifference(const ffdtest::Setting& setting)
{
  bool ok = true;
  auto control = ffdtest::MakeBox(2);
  auto surface = Surface(control, setting, 3);
  // The object: the surface's vertices and (but with Limit: off the limit surface) triangle
  // centroids.
  std::vector<double> xyz;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    const double* p = surface->GetPoint(i);
    xyz.insert(xyz.end(), p, p + 3);
  }
  for (vtkIdType c = 0; c < (setting.Limit ? 0 : surface->GetNumberOfCells()); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    surface->GetCellPoints(c, npts, ids);
    double centroid[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType k = 0; k < npts; ++k)
    {
      const double* p = surface->GetPoint(ids[k]);
      for (int j = 0; j < 3; ++j)
      {
        centroid[j] += p[j] / npts;
      }
    }
    xyz.insert(xyz.end(), centroid, centroid + 3);
  }
  auto object = ffdtest::MakePolyData(xyz, {});
  const double h = 1e-6;
  const double corner[3] = { 1, 1, 1 }, edge[3] = { 0, -1, 1 }, face[3] = { 0, 0, -1 };
  for (const double* where : { corner, edge, face })
  {
    const vtkIdType k = NearestPoint(control, where);
    auto bound = Bind(object, surface, k);
    vtkDataArray* influence = bound->GetPointData()->GetArray("FFDInfluence");
    if (!influence)
    {
      ok &= ffdtest::Check(false, setting.Name() + ": no FFDInfluence array");
      continue;
    }
    auto identity = Deform(bound, surface);
    double worst = 0.0, largest = 0.0;
    vtkIdType nonzero = 0;
    for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
    {
      largest = std::max(largest, std::abs(influence->GetComponent(i, 0)));
      nonzero += influence->GetComponent(i, 0) != 0.0 ? 1 : 0;
    }
    for (int axis = 0; axis < 3; ++axis)
    {
      auto movedControl = Moved(control,
        [&](vtkIdType i, double p[3])
        {
          if (i == k)
          {
            p[axis] += h;
          }
        });
      auto deformed = Deform(bound, Surface(movedControl, setting, 3));
      for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
      {
        double a[3], b[3];
        identity->GetPoint(i, a);
        deformed->GetPoint(i, b);
        for (int c = 0; c < 3; ++c)
        {
          const double expected = c == axis ? influence->GetComponent(i, 0) : 0.0;
          worst = std::max(worst, std::abs((b[c] - a[c]) / h - expected));
        }
      }
    }
    ok &= ffdtest::Check(worst <= 1e-9,
      setting.Name() + ", 2x2 box, control vertex " + std::to_string(k) + " " +
        PointText(control, k) + ": " + std::to_string(object->GetNumberOfPoints()) +
        " points on the level-3 surface, " + std::to_string(nonzero) +
        " with nonzero influence (largest " + ffdtest::Format(largest) +
        "); largest |motion / h - influence x step / h| over x, y, z steps of " +
        ffdtest::Format(h) + ": " + ffdtest::Format(worst) + " (tolerance 1e-9)");
    ok &= ffdtest::Check(nonzero > 0 && nonzero < object->GetNumberOfPoints(),
      setting.Name() + ", control vertex " + std::to_string(k) +
        ": the influence is nonzero on part of the surface only");
  }
  return ok;
}

// ---- 3. The influence region shrinks with refinement ---------------------------------------

bool CheckRegionShrinks(const std::string& name, vtkPolyData* c0, int scheme, bool assert)
{
  bool ok = true;
  const ffdtest::Setting setting{ scheme, false };
  // A uniform sphere of object points at the mean radius of C0's level-3 surface.
  auto s0 = Surface(c0, setting, 3);
  double radius = 0.0;
  for (vtkIdType i = 0; i < s0->GetNumberOfPoints(); ++i)
  {
    radius += vtkMath::Norm(s0->GetPoint(i)) / s0->GetNumberOfPoints();
  }
  auto object = MakeFibonacciSphere(100000, radius);
  double direction[3] = { 0.1, 0.2, 1.0 };
  vtkMath::Normalize(direction);
  std::cout << setting.Name() << ", " << name << ": influence regions of the control vertex nearest"
            << " to the direction (0.1, 0.2, 1), " << object->GetNumberOfPoints()
            << " object points on a sphere of radius " << ffdtest::Format(radius)
            << ", level-3 surfaces" << (assert ? "" : " (printed only)") << std::endl;
  vtkSmartPointer<vtkPolyData> control = c0;
  vtkIdType previous = -1;
  for (int l = 0; l <= 3; ++l)
  {
    if (l > 0)
    {
      control = Refine(control, scheme);
    }
    const vtkIdType k = NearestInDirection(control, direction);
    auto bound = Bind(object, Surface(control, setting, 3), k);
    vtkDataArray* influence = bound->GetPointData()->GetArray("FFDInfluence");
    vtkIdType positive = 0, aboveTail = 0, nonzero = 0;
    double smallest = 0.0;
    for (vtkIdType i = 0; influence && i < bound->GetNumberOfPoints(); ++i)
    {
      const double value = influence->GetComponent(i, 0);
      positive += value > RoundingOfZero ? 1 : 0;
      aboveTail += value > 1e-12 ? 1 : 0;
      nonzero += std::abs(value) > 1e-12 ? 1 : 0;
      smallest = std::min(smallest, value);
    }
    std::ostringstream text;
    text << "  C" << l << ": " << control->GetNumberOfPoints() << " control points, vertex " << k
         << " " << PointText(control, k) << ": " << positive << " points with influence > 1e-15, "
         << aboveTail << " > 1e-12, " << nonzero << " with |influence| > 1e-12 (smallest "
         << ffdtest::Format(smallest) << ")";
    if (previous >= 0)
    {
      text << ", ratio to C" << l - 1 << " "
           << ffdtest::Format(static_cast<double>(positive) / std::max<vtkIdType>(previous, 1));
    }
    if (assert)
    {
      ok &= ffdtest::Check(
        positive > 0 && aboveTail == positive && (previous < 0 || 2 * positive <= previous),
        text.str() + (previous < 0 ? "" : " (must be <= 0.5)"));
    }
    else
    {
      std::cout << text.str() << std::endl;
    }
    previous = positive;
  }
  return ok;
}

// ---- 4. Rebinding after refinement ---------------------------------------------------------

bool CheckRebinding(int scheme)
{
  bool ok = true;
  const int level = 3;
  const ffdtest::Setting setting{ scheme, false };
  const std::string name = setting.Name();
  auto c0 = ffdtest::MakeBox(2);
  auto object = ffdtest::MakePointShells({ 0.3, 0.7, 0.95, 1.2 }, 2000, 1.0);
  // A non-rigid edit of C0: a bend, a taper and a shear.
  auto moved0 = Moved(c0,
    [](vtkIdType, double p[3])
    {
      const double x = p[0], y = p[1], z = p[2];
      p[0] = x + 0.3 * z * z;
      p[1] = y * (1.0 + 0.2 * x);
      p[2] = z + 0.1 * x * y;
    });
  auto deformed =
    Deform(Bind(object, Surface(c0, setting, level), -1), Surface(moved0, setting, level));
  const double diagonal = ffdtest::Diagonal(deformed);

  auto c1 = Refine(moved0, scheme);
  auto s1 = Surface(c1, setting, level - 1);
  double target[3] = { 1.0, 1.0, 1.0 };
  const vtkIdType k = NearestInDirection(c1, target);
  auto rebound = Bind(deformed, s1, k);
  auto identity = Deform(rebound, s1);
  const double identityError = ffdtest::MaxDistance(identity, deformed);
  ok &= ffdtest::Check(identityError <= 1e-9 * diagonal,
    name + ": the deformed object (" + std::to_string(deformed->GetNumberOfPoints()) +
      " points) rebound to the refined moved control (" + std::to_string(c1->GetNumberOfPoints()) +
      " points) at level " + std::to_string(level - 1) +
      " and deformed with it unchanged moves by " + ffdtest::Format(identityError) +
      " (tolerance 1e-9 x diagonal = " + ffdtest::Format(1e-9 * diagonal) + ")");

  // A local edit of vertex k of C1' (near the corner (1, 1, 1), valence 3 for the quad schemes).
  auto edited = Moved(c1,
    [&](vtkIdType i, double p[3])
    {
      if (i == k)
      {
        p[0] += 0.1;
        p[1] -= 0.05;
        p[2] += 0.08;
      }
    });
  auto editedSurface = Surface(edited, setting, level - 1);
  auto result = Deform(rebound, editedSurface);
  vtkDataArray* influence = rebound->GetPointData()->GetArray("FFDInfluence");
  auto* triangle = vtkIdTypeArray::SafeDownCast(rebound->GetPointData()->GetArray("FFDTriangle"));
  if (!influence || !triangle)
  {
    return ffdtest::Check(false, name + ": the rebound object lacks FFDInfluence or FFDTriangle");
  }
  // Triangles whose corners or corner normals changed (bitwise).
  vtkDataArray* n0 = s1->GetPointData()->GetArray("Normals");
  vtkDataArray* n1 = editedSurface->GetPointData()->GetArray("Normals");
  std::vector<bool> touched(s1->GetNumberOfCells(), false);
  for (vtkIdType t = 0; t < s1->GetNumberOfCells(); ++t)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    s1->GetCellPoints(t, npts, ids);
    for (vtkIdType c = 0; c < npts; ++c)
    {
      double a[3], b[3], na[3], nb[3];
      s1->GetPoint(ids[c], a);
      editedSurface->GetPoint(ids[c], b);
      n0->GetTuple(ids[c], na);
      n1->GetTuple(ids[c], nb);
      touched[t] = touched[t] || a[0] != b[0] || a[1] != b[1] || a[2] != b[2] || na[0] != nb[0] ||
        na[1] != nb[1] || na[2] != nb[2];
    }
  }
  vtkIdType inRegion = 0, inRegionStill = 0, outside = 0, outsideMoved = 0, rim = 0;
  vtkIdType untouchedMoved = 0;
  for (vtkIdType i = 0; i < result->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    identity->GetPoint(i, a);
    result->GetPoint(i, b);
    const bool still = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    if (influence->GetComponent(i, 0) > 0.0)
    {
      ++inRegion;
      inRegionStill += still ? 1 : 0;
    }
    else
    {
      ++outside;
      outsideMoved += still ? 0 : 1;
      rim += !still && touched[triangle->GetValue(i)] ? 1 : 0;
    }
    untouchedMoved += !still && !touched[triangle->GetValue(i)] ? 1 : 0;
  }
  ok &= ffdtest::Check(inRegion > 0 && inRegionStill == 0,
    name + ": local edit of C1' vertex " + std::to_string(k) + " " + PointText(c1, k) + ": " +
      std::to_string(inRegion) + " points with FFDInfluence > 0, " + std::to_string(inRegionStill) +
      " of them did not move (must be 0)");
  ok &= ffdtest::Check(untouchedMoved == 0 && outside > 0,
    name + ": " + std::to_string(outside) + " points with FFDInfluence = 0, " +
      std::to_string(outsideMoved - rim) +
      " of them moved while anchored in a triangle with no changed corner or normal (must be 0); " +
      std::to_string(untouchedMoved) + " moved points in all anchored there (must be 0)");
  std::cout << "        " << name << ": " << outsideMoved << " points with FFDInfluence = 0 moved "
            << "(" << rim << " of them anchored in a triangle with a changed corner or normal: the"
            << " frame and normal rim of the influence region, see the comment at the top)"
            << std::endl;
  return ok;
}

// ---- 5. Errors -----------------------------------------------------------------------------

bool CheckErrors()
{
  bool ok = true;
  auto control = ffdtest::MakeBox(2);
  const vtkIdType count = control->GetNumberOfPoints();
  auto surface = Surface(control, { vtkFFDControlSurface::LOOP, false }, 2);
  auto object = ffdtest::MakePointShells({ 0.5, 1.0 }, 200, 1.0);

  vtkNew<ffdtest::MessageObserver> observer;
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: its influence is linear to rounding
  observer->Watch(bind);
  bind->SetInputData(object);
  bind->SetSurfaceData(surface);
  bind->SetInfluenceControlPoint(count);
  bind->Update();
  const std::string countText = std::to_string(count);
  ok &= ffdtest::Check(observer->ErrorSays("InfluenceControlPoint is " + countText) &&
      observer->ErrorSays("has " + countText + " points") &&
      bind->GetOutput()->GetNumberOfPoints() == 0,
    "InfluenceControlPoint = " + countText + " with " + countText +
      " control points: error naming both numbers, empty output (" +
      std::to_string(bind->GetOutput()->GetNumberOfPoints()) +
      " points); said: " + Said(observer->Errors));

  auto stripped = vtkSmartPointer<vtkPolyData>::New();
  stripped->DeepCopy(surface);
  stripped->GetFieldData()->RemoveArray("FFDStencilOffsets");
  observer->Clear();
  bind->SetSurfaceData(stripped);
  bind->SetInfluenceControlPoint(0);
  bind->Update();
  ok &= ffdtest::Check(observer->ErrorSays("FFDStencilOffsets") &&
      observer->ErrorSays("FFDStencilWeights") && bind->GetOutput()->GetNumberOfPoints() == 0,
    "InfluenceControlPoint = 0 with a surface without FFDStencilOffsets: error naming the stencil "
    "arrays, empty output (" +
      std::to_string(bind->GetOutput()->GetNumberOfPoints()) +
      " points); said: " + Said(observer->Errors));

  observer->Clear();
  bind->SetInfluenceControlPoint(-1);
  bind->Update();
  vtkPointData* pd = bind->GetOutput()->GetPointData();
  ok &= ffdtest::Check(observer->Errors.empty() &&
      bind->GetOutput()->GetNumberOfPoints() == object->GetNumberOfPoints() &&
      pd->GetArray("FFDTriangle") && !pd->GetArray("FFDInfluence"),
    "InfluenceControlPoint = -1 with the same surface: binds " +
      std::to_string(bind->GetOutput()->GetNumberOfPoints()) + " of " +
      std::to_string(object->GetNumberOfPoints()) + " points, no error, no FFDInfluence");
  return ok;
}
}

int TestFFDMultiresolution(int, char*[])
{
  bool ok = true;
  const int loop = vtkFFDControlSurface::LOOP, cc = vtkFFDControlSurface::CATMULL_CLARK,
            ds = vtkFFDControlSurface::DOO_SABIN,
            butterfly = vtkFFDControlSurface::MODIFIED_BUTTERFLY;

  std::cout << "-- 1. Refined control mesh: C1 at level L-1 = C0 at level L" << std::endl;
  auto cube = ffdtest::MakeCube();
  auto box = ffdtest::MakeBox(2);
  auto icosahedron = ffdtest::MakeIcosahedron();
  auto openCube = MakeOpenCube();
  auto patch = MakeOpenPatch(3);
  for (int scheme : { loop, cc, ds, butterfly })
  {
    ok &= CheckRefinedControl("cube", cube, scheme);
    ok &= CheckRefinedControl("2x2 box", box, scheme);
    ok &= CheckRefinedControl("open cube", openCube, scheme);
    ok &= CheckRefinedControl("open 3x3 patch", patch, scheme);
  }
  // The patch's corners in a single face are sharp corners (the "edge and corner" rule): the
  // level-3 surfaces of C0 and of C1 both pass through them. Loop splits each quad into the fan
  // (a, b, c), (a, c, d), so only the patch corners (1, -1) and (-1, 1) are in a single triangle.
  for (int scheme : { loop, cc })
  {
    std::vector<double> xyz;
    for (vtkIdType i : { 0, 3, 12, 15 })
    {
      if (scheme == cc || i == 3 || i == 12)
      {
        const double* p = patch->GetPoint(i);
        xyz.insert(xyz.end(), p, p + 3);
      }
    }
    auto corners = ffdtest::MakePolyData(xyz, {});
    const double d0 = ffdtest::OneSidedPointDistance(corners, Surface(patch, { scheme, false }, 3));
    const double d1 =
      ffdtest::OneSidedPointDistance(corners, Surface(Refine(patch, scheme), { scheme, false }, 2));
    ok &= ffdtest::Check(d0 <= 1e-12 && d1 <= 1e-12,
      std::string(vtkFFDControlSurface::GetSchemeName(scheme)) + ", open 3x3 patch: the " +
        std::to_string(corners->GetNumberOfPoints()) +
        " corners in a single face stay on the surface: distance " + ffdtest::Format(d0) +
        " from C0 level 3, " + ffdtest::Format(d1) + " from C1 level 2 (tolerance 1e-12)");
  }
  ok &= CheckRefinedControl("icosahedron", icosahedron, loop);
  ok &= CheckRefinedControl("icosahedron", icosahedron, butterfly);

  std::cout << "-- 2. FFDInfluence = finite difference on the surface" << std::endl;
  for (const ffdtest::Setting& setting : std::vector<ffdtest::Setting>{ { loop, false },
         { cc, false }, { ds, false }, { butterfly, false }, { loop, true }, { cc, true } })
  {
    ok &= CheckFiniteDifference(setting);
  }

  std::cout << "-- 3. Influence region per refinement level (paper figure 22)" << std::endl;
  ok &= CheckRegionShrinks("icosahedron", icosahedron, loop, true);
  ok &= CheckRegionShrinks("cube", cube, cc, true);
  ok &= CheckRegionShrinks("cube", cube, ds, true);
  ok &= CheckRegionShrinks("icosahedron", icosahedron, butterfly, false);

  std::cout << "-- 4. Rebinding after refinement" << std::endl;
  for (int scheme : { loop, cc, ds, butterfly })
  {
    ok &= CheckRebinding(scheme);
  }

  std::cout << "-- 5. Errors" << std::endl;
  ok &= CheckErrors();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
