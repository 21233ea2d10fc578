// SPDX-License-Identifier: BSD-3-Clause
// Checks every bad-input case of SPEC section 3 that vtkFFDControlSurface, vtkFFDBind and
// vtkFFDDeform meet. Each error case runs the filter on a good input first, then on the bad one,
// and asserts that Update fails, that the error text names the problem (with the offending id or
// counts where the message gives them) and that the output was emptied (no stale data leaks).
// Messages are caught by a MessageObserver on the filter and its executive, so no "ERROR:" line
// is printed. The accepted cases (lines and vertices in the control mesh, quads given to Loop,
// unused points, an inconsistent but orientable orientation, an empty object, a far object,
// tiny and huge coordinates) must give no error and the expected output.

#include "FFDTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#if defined(__linux__)
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace
{
using ffdtest::Check;
using ffdtest::MessageObserver;

using Words = std::vector<std::string>;

using ffdtest::IsEmpty;

std::string SignatureOf(vtkDataObject* data)
{
  auto* array =
    vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("FFDSignature"));
  return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : "";
}

std::string Text(vtkIdType value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

/// Update `filter` and check it fails, its error contains every one of `words` and its output
/// is empty.
bool ExpectError(
  vtkAlgorithm* filter, MessageObserver* observer, const Words& words, const std::string& what)
{
  observer->Clear();
  const int status = filter->GetExecutive()->Update();
  bool ok = Check(status == 0, what + ": Update returns failure");
  ok &= Check(!observer->Errors.empty(), what + ": an error is reported");
  for (const std::string& word : words)
  {
    ok &= Check(observer->ErrorSays(word), what + ": the error says '" + word + "'");
  }
  ok &= Check(IsEmpty(filter->GetOutputDataObject(0)), what + ": the output is empty");
  if (!ok)
  {
    std::cout << "  the errors were: " << observer->Errors << std::endl;
  }
  return ok;
}

/// Update `filter` and check it succeeds without error (and with a non-empty output unless
/// `empty` is asked for).
bool ExpectSuccess(
  vtkAlgorithm* filter, MessageObserver* observer, const std::string& what, bool empty = false)
{
  observer->Clear();
  const int status = filter->GetExecutive()->Update();
  bool ok = Check(status == 1 && observer->Errors.empty(), what + ": Update succeeds");
  ok &= Check(IsEmpty(filter->GetOutputDataObject(0)) == empty,
    what + (empty ? ": the output is empty" : ": the output is not empty"));
  if (!ok)
  {
    std::cout << "  the errors were: " << observer->Errors << std::endl;
  }
  return ok;
}

/// A copy of `mesh` with `extra` appended to its polygons.
vtkSmartPointer<vtkPolyData> WithFaces(
  vtkPolyData* mesh, const std::vector<std::vector<vtkIdType>>& extra)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(mesh);
  for (const auto& face : extra)
  {
    copy->GetPolys()->InsertNextCell(static_cast<vtkIdType>(face.size()), face.data());
  }
  return copy;
}

/// A closed Moebius strip of `n` quads (or 2n triangles): the last quad joins the first with a
/// half twist.
vtkSmartPointer<vtkPolyData> MakeMoebiusStrip(int n, bool triangles)
{
  std::vector<double> xyz;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2.0 * vtkMath::Pi() * i / n;
    const double radial[3] = { std::cos(t), std::sin(t), 0.0 };
    for (double side : { 0.3, -0.3 })
    {
      for (int c = 0; c < 3; ++c)
      {
        const double direction = std::cos(t / 2) * radial[c] + (c == 2 ? std::sin(t / 2) : 0.0);
        xyz.push_back(2.0 * radial[c] + side * direction);
      }
    }
  }
  std::vector<std::vector<vtkIdType>> faces;
  for (vtkIdType i = 0; i + 1 < n; ++i)
  {
    faces.push_back({ 2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1 });
  }
  const vtkIdType last = n - 1;
  faces.push_back({ 2 * last, 1, 0, 2 * last + 1 }); // the twist: top joins bottom
  if (triangles)
  {
    std::vector<std::vector<vtkIdType>> split;
    for (const auto& q : faces)
    {
      split.push_back({ q[0], q[1], q[2] });
      split.push_back({ q[0], q[2], q[3] });
    }
    faces = split;
  }
  return ffdtest::MakePolyData(xyz, faces);
}

/// Run a control surface on the cube, then on `bad`: the second run must fail with `words`.
bool ControlMeshRejected(vtkPolyData* bad, const Words& words, const std::string& what)
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDControlSurface> surface;
  surface->SetLevel(2);
  observer->Watch(surface);
  surface->SetInputData(ffdtest::MakeCube());
  bool ok = ExpectSuccess(surface, observer, what + " (good run first)");
  surface->SetInputData(bad);
  return ExpectError(surface, observer, words, what) && ok;
}

/// The surface of `control`, copied out of its pipeline; null (and a failed check) on error.
vtkSmartPointer<vtkPolyData> MakeSurface(
  vtkPolyData* control, int level, int scheme = vtkFFDControlSurface::LOOP, bool triangles = true)
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDControlSurface> filter;
  observer->Watch(filter);
  filter->SetInputData(control);
  filter->SetScheme(scheme);
  filter->SetLevel(level);
  filter->SetOutputTriangles(triangles);
  if (!filter->GetExecutive()->Update() || !observer->Errors.empty())
  {
    Check(false, "control surface of a good mesh: " + observer->Errors);
    return nullptr;
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(filter->GetOutput());
  return surface;
}

/// `object` bound to `surface` (a copy out of the pipeline); null on error.
vtkSmartPointer<vtkPointSet> BindTo(vtkPointSet* object, vtkPolyData* surface)
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: its arrays are the ones tampered with here
  observer->Watch(bind);
  bind->SetInputData(object);
  bind->SetSurfaceData(surface);
  if (!surface || !bind->GetExecutive()->Update() || !observer->Errors.empty())
  {
    Check(false, "binding a good object: " + observer->Errors);
    return nullptr;
  }
  vtkSmartPointer<vtkPointSet> bound;
  bound.TakeReference(vtkPointSet::SafeDownCast(bind->GetOutputDataObject(0)->NewInstance()));
  bound->DeepCopy(bind->GetOutputDataObject(0));
  return bound;
}

/// `bound` deformed by `surface` (a copy out of the pipeline); null on error.
vtkSmartPointer<vtkPointSet> DeformWith(vtkPointSet* bound, vtkPolyData* surface)
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDDeform> deform;
  observer->Watch(deform);
  deform->SetInputData(bound);
  deform->SetSurfaceData(surface);
  if (!bound || !surface || !deform->GetExecutive()->Update() || !observer->Errors.empty())
  {
    Check(false, "deforming a good object: " + observer->Errors);
    return nullptr;
  }
  vtkSmartPointer<vtkPointSet> moved;
  moved.TakeReference(vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0)->NewInstance()));
  moved->DeepCopy(deform->GetOutputDataObject(0));
  return moved;
}

/// A copy of `data` with every point mapped to scale * p + offset.
template <typename DataType>
vtkSmartPointer<DataType> Transformed(DataType* data, double scale, const double offset[3])
{
  auto copy = vtkSmartPointer<DataType>::New();
  copy->DeepCopy(data);
  for (vtkIdType i = 0; i < copy->GetNumberOfPoints(); ++i)
  {
    double p[3];
    copy->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
    {
      p[c] = scale * p[c] + offset[c];
    }
    copy->GetPoints()->SetPoint(i, p);
  }
  return copy;
}

/// Bind `object` to the surface of `control` and deform it by the same surface: no motion,
/// within `tolerance`.
bool IdentityHolds(
  vtkPointSet* object, vtkPolyData* control, int level, double tolerance, const std::string& what)
{
  auto surface = MakeSurface(control, level);
  auto bound = BindTo(object, surface);
  auto moved = DeformWith(bound, surface);
  if (!moved)
  {
    return Check(false, what + ": bind and deform run");
  }
  const double error = ffdtest::MaxDistance(object, moved);
  std::ostringstream text;
  text << what << ": identity deform moves points by " << error << " <= " << tolerance;
  return Check(error <= tolerance, text.str());
}

// ---------------------------------------------------------------------------------------------
// vtkFFDControlSurface: errors

bool TestControlWithoutPolygons()
{
  auto pointsOnly = vtkSmartPointer<vtkPolyData>::New();
  pointsOnly->SetPoints(ffdtest::MakeCube()->GetPoints());
  auto vertsOnly = vtkSmartPointer<vtkPolyData>::New();
  vertsOnly->SetPoints(ffdtest::MakeCube()->GetPoints());
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < 8; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  vertsOnly->SetVerts(verts);
  bool ok = ControlMeshRejected(pointsOnly, { "no polygons" }, "control mesh of points only");
  ok &= ControlMeshRejected(vertsOnly, { "no polygons" }, "control mesh of vertex cells only");
  vtkNew<vtkPolyData> empty;
  ok &= ControlMeshRejected(empty, { "no polygons" }, "entirely empty control mesh");
  return ok;
}

bool TestControlFaceFaults()
{
  bool ok = ControlMeshRejected(ffdtest::CubeWithFace(2, { 0, 1, 99, 4 }),
    { "control face 2", "point id 99", "has 8 points" }, "face with point id 99 of 8");
  ok &= ControlMeshRejected(ffdtest::CubeWithFace(1, { 4, -1, 7, 6 }),
    { "control face 1", "point id -1", "has 8 points" }, "face with point id -1");
  ok &= ControlMeshRejected(ffdtest::CubeWithFace(3, { 2, 6, 6, 3 }),
    { "control face 3", "repeats point 6" }, "face with a repeated vertex");
  ok &= ControlMeshRejected(WithFaces(ffdtest::MakeCube(), { { 0, 7 } }),
    { "control face 6", "has 2 points" }, "face with 2 points");
  return ok;
}

bool TestControlNonFinite()
{
  auto withNaN = ffdtest::MakeCube();
  withNaN->GetPoints()->SetPoint(5, 1.0, std::numeric_limits<double>::quiet_NaN(), 1.0);
  auto withInf = ffdtest::MakeCube();
  withInf->GetPoints()->SetPoint(7, 1.0, 1.0, std::numeric_limits<double>::infinity());
  bool ok = ControlMeshRejected(
    withNaN, { "control point 5", "non-finite" }, "control point with a NaN coordinate");
  ok &= ControlMeshRejected(
    withInf, { "control point 7", "non-finite" }, "control point with a +Inf coordinate");
  return ok;
}

bool TestControlNonManifold()
{
  // A fin on the cube edge (0, 1), which faces 0 and 2 already share.
  auto finned = ffdtest::MakeCube();
  finned->GetPoints()->InsertNextPoint(0.0, -2.0, -2.0);
  finned = WithFaces(finned, { { 0, 1, 8 } });
  bool ok = ControlMeshRejected(
    finned, { "control edge (0, 1)", "3 faces (0, 2, 6)" }, "non-manifold edge with three faces");

  // Two triangles that share only vertex 0.
  auto fans = ffdtest::MakePolyData(
    { 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0 }, { { 0, 1, 2 }, { 0, 3, 4 } });
  ok &= ControlMeshRejected(
    fans, { "control point 0", "2 separate fans", "bow-tie" }, "two triangles joined at a vertex");

  // Two closed tetrahedra that share only vertex 0.
  auto tetrahedra =
    ffdtest::MakePolyData({ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1 },
      { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 }, { 0, 4, 5 }, { 0, 6, 4 }, { 0, 5, 6 },
        { 4, 6, 5 } });
  ok &= ControlMeshRejected(tetrahedra, { "control point 0", "2 separate fans", "bow-tie" },
    "two tetrahedra joined at a vertex");
  return ok;
}

bool TestControlNonOrientable()
{
  bool ok = ControlMeshRejected(MakeMoebiusStrip(8, false),
    { "cannot be oriented consistently", "Moebius" }, "Moebius strip of quads");
  ok &= ControlMeshRejected(MakeMoebiusStrip(8, true),
    { "cannot be oriented consistently", "Moebius" }, "Moebius strip of triangles");
  return ok;
}

/// While alive, caps the address space of this process (Linux) at its current size plus
/// `headroom` bytes, so a filter that allocates what it should have refused fails with
/// std::bad_alloc instead of exhausting the memory of a shared machine.
class AddressSpaceCap
{
public:
  explicit AddressSpaceCap(double headroom)
  {
#if defined(__linux__)
    std::ifstream statm("/proc/self/statm");
    long long pages = 0;
    if (statm >> pages && getrlimit(RLIMIT_AS, &this->Saved) == 0)
    {
      rlimit capped = this->Saved;
      const auto wanted = static_cast<rlim_t>(
        static_cast<double>(pages) * static_cast<double>(sysconf(_SC_PAGESIZE)) + headroom);
      if (capped.rlim_cur == RLIM_INFINITY || capped.rlim_cur > wanted)
      {
        capped.rlim_cur = wanted;
      }
      this->Active = setrlimit(RLIMIT_AS, &capped) == 0;
    }
#else
    (void)headroom;
#endif
  }
  ~AddressSpaceCap()
  {
#if defined(__linux__)
    if (this->Active)
    {
      setrlimit(RLIMIT_AS, &this->Saved);
    }
#endif
  }
  AddressSpaceCap(const AddressSpaceCap&) = delete;
  AddressSpaceCap& operator=(const AddressSpaceCap&) = delete;
  bool IsActive() const
  {
    return this->Active;
  }

private:
  bool Active = false;
#if defined(__linux__)
  rlimit Saved{};
#endif
};

/// The number that follows `before` in `text`, or -1.
double NumberAfter(const std::string& text, const std::string& before)
{
  const std::size_t at = text.find(before);
  if (at == std::string::npos)
  {
    return -1.0;
  }
  std::istringstream stream(text.substr(at + before.size()));
  double value = -1.0;
  return stream >> value ? value : -1.0;
}

/// When the refusal gives the memory it needs and the memory available, the first must exceed
/// the second (otherwise the message contradicts itself).
bool RefusalIsCoherent(const std::string& errors, const std::string& what)
{
  const double need = NumberAfter(errors, "need about ");
  const double available = NumberAfter(errors, "more than the ");
  if (need < 0.0 || available < 0.0)
  {
    return true;
  }
  std::ostringstream text;
  text << what << ": the stated need (" << need << " MiB) exceeds the stated available memory ("
       << available << " MiB)";
  return Check(need > available, text.str());
}

/// ExpectError for a level too large, also checking the refusal is quick; an allocation failure
/// (the filter tried to refine instead of refusing) is reported as a failed check.
bool ExpectRefusal(
  vtkAlgorithm* surface, MessageObserver* observer, const Words& words, const std::string& what)
{
  const auto start = std::chrono::steady_clock::now();
  bool ok = false;
  try
  {
    ok = ExpectError(surface, observer, words, what);
  }
  catch (const std::bad_alloc&)
  {
    return Check(false, what + ": refused before allocating (it ran out of memory instead)");
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream text;
  text << what << ": refused in " << seconds << " s (< 5 s: nothing was refined)";
  ok &= Check(seconds < 5.0, text.str());
  return RefusalIsCoherent(observer->Errors, what) && ok;
}

bool TestControlTooLarge()
{
  const AddressSpaceCap cap(1.5 * 1024 * 1024 * 1024);
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDControlSurface> surface;
  observer->Watch(surface);
  surface->SetInputData(ffdtest::MakeRegularTorus(200, 100));
  surface->SetLevel(1);
  bool ok = ExpectSuccess(surface, observer, "Loop torus of 40000 triangles at level 1");
  surface->SetLevel(10);
  ok &= ExpectRefusal(surface, observer,
    { "level 10", "more than OpenSubdiv can index", "choose a lower level" },
    "Loop torus of 40000 triangles at level 10 (4e10 triangles, more than an int counts)");
  if (!cap.IsActive())
  {
    std::cout << "skipped: a level that fits an int but not memory (no address-space cap here)"
              << std::endl;
    return ok;
  }

  // Fewer triangles than an int counts (8e8), but about 380 GB by the filter's own estimate.
  vtkNew<vtkFFDControlSurface> box;
  observer->Watch(box);
  box->SetInputData(ffdtest::MakeBox(8));
  box->SetSchemeToCatmullClark();
  box->SetLevel(1);
  ok &= ExpectSuccess(box, observer, "Catmull-Clark box of 384 quads at level 1");
  box->SetLevel(10);
  ok &= ExpectRefusal(box, observer, { "level 10", "MiB available", "choose a lower level" },
    "Catmull-Clark box of 384 quads at level 10 (8e8 triangles)");
  return ok;
}

/// Limit is defined for Loop and Catmull-Clark only: with the other schemes it is an error that
/// names the scheme, and the output is emptied.
bool TestControlLimitScheme()
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDControlSurface> surface;
  surface->SetLevel(2);
  observer->Watch(surface);
  surface->SetInputData(ffdtest::MakeCube());
  surface->LimitOn();
  bool ok = ExpectSuccess(surface, observer, "Loop with Limit");
  surface->SetSchemeToDooSabin();
  ok &= ExpectError(
    surface, observer, { "DooSabin", "applies to Loop and CatmullClark" }, "Doo-Sabin with Limit");
  surface->SetSchemeToCatmullClark();
  ok &= ExpectSuccess(surface, observer, "Catmull-Clark with Limit");
  surface->SetSchemeToModifiedButterfly();
  ok &= ExpectError(surface, observer, { "ModifiedButterfly", "applies to Loop and CatmullClark" },
    "Modified Butterfly with Limit");
  surface->LimitOff();
  ok &= ExpectSuccess(surface, observer, "Modified Butterfly without Limit");
  return ok;
}

// ---------------------------------------------------------------------------------------------
// vtkFFDControlSurface: accepted input

/// Run a control surface on `control` and check it succeeds with `warning` (if not empty) in
/// its warnings; returns a copy of the output, or null.
vtkSmartPointer<vtkPolyData> AcceptedSurface(
  vtkPolyData* control, const std::string& warning, const std::string& what, int level = 2)
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDControlSurface> filter;
  observer->Watch(filter);
  filter->SetInputData(control);
  filter->SetLevel(level);
  bool ok = ExpectSuccess(filter, observer, what);
  if (!warning.empty())
  {
    ok &= Check(observer->Warnings.find(warning) != std::string::npos,
      what + ": the warning says '" + warning + "'");
    if (!ok)
    {
      std::cout << "  the warnings were: " << observer->Warnings << std::endl;
    }
  }
  if (!ok)
  {
    return nullptr;
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(filter->GetOutput());
  return surface;
}

double MaxNormalDifference(vtkPolyData* a, vtkPolyData* b)
{
  vtkDataArray* na = a->GetPointData()->GetArray("Normals");
  vtkDataArray* nb = b->GetPointData()->GetArray("Normals");
  if (!na || !nb || na->GetNumberOfTuples() != nb->GetNumberOfTuples())
  {
    return VTK_DOUBLE_MAX;
  }
  double worst = 0.0;
  for (vtkIdType i = 0; i < na->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(na->GetComponent(i, c) - nb->GetComponent(i, c)));
    }
  }
  return worst;
}

/// `got` has the points, normals and number of triangles of `expected`, to 1e-12.
bool SameSurface(vtkPolyData* got, vtkPolyData* expected, const std::string& what)
{
  if (!got || !expected)
  {
    return Check(false, what + ": both surfaces exist");
  }
  bool ok = Check(got->GetNumberOfPolys() == expected->GetNumberOfPolys() &&
      got->GetNumberOfPoints() == expected->GetNumberOfPoints(),
    what + ": same numbers of points and triangles");
  ok &= Check(ffdtest::MaxDistance(got, expected) <= 1e-12, what + ": same points (1e-12)");
  ok &= Check(MaxNormalDifference(got, expected) <= 1e-12, what + ": same normals (1e-12)");
  return ok;
}

bool TestControlLinesAndVertices()
{
  auto mixed = ffdtest::MakeCube();
  vtkNew<vtkCellArray> lines, verts;
  const vtkIdType line[3] = { 0, 7, 3 };
  lines->InsertNextCell(3, line);
  for (vtkIdType v : { 2, 5 })
  {
    verts->InsertNextCell(1, &v);
  }
  mixed->SetLines(lines);
  mixed->SetVerts(verts);
  auto got = AcceptedSurface(mixed, "ignoring 3 vertices, lines", "cube with 1 line, 2 verts");
  auto expected = AcceptedSurface(ffdtest::MakeCube(), "", "plain cube");
  return SameSurface(got, expected, "lines and vertices change nothing");
}

bool TestControlQuadsToLoop()
{
  // The quads of the cube, split by hand into fans from their first vertex.
  auto cube = ffdtest::MakeCube();
  vtkNew<vtkCellArray> triangles;
  for (vtkIdType f = 0; f < cube->GetNumberOfPolys(); ++f)
  {
    vtkNew<vtkIdList> q;
    cube->GetCellPoints(f, q);
    const vtkIdType first[3] = { q->GetId(0), q->GetId(1), q->GetId(2) };
    const vtkIdType second[3] = { q->GetId(0), q->GetId(2), q->GetId(3) };
    triangles->InsertNextCell(3, first);
    triangles->InsertNextCell(3, second);
  }
  auto split = vtkSmartPointer<vtkPolyData>::New();
  split->SetPoints(cube->GetPoints());
  split->SetPolys(triangles);
  auto got = AcceptedSurface(cube, "", "quads given to Loop");
  bool ok =
    Check(got && got->GetNumberOfPolys() == 12 * 16 && got->GetPolys()->IsHomogeneous() == 3,
      "quads given to Loop: 12 * 4^2 triangles");
  ok &= SameSurface(got, AcceptedSurface(split, "", "cube split by hand"),
    "Loop on quads equals Loop on their fans");
  return ok;
}

/// The cube with unused points inserted at ids 0, 5 and 10 (its faces renumbered).
vtkSmartPointer<vtkPolyData> CubeWithUnusedPoints()
{
  auto cube = ffdtest::MakeCube();
  const std::vector<vtkIdType> unused = { 0, 5, 10 };
  std::vector<vtkIdType> newId(8);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType old = 0; points->GetNumberOfPoints() < 11;)
  {
    if (std::find(unused.begin(), unused.end(), points->GetNumberOfPoints()) != unused.end())
    {
      points->InsertNextPoint(50.0, -70.0, 30.0 + points->GetNumberOfPoints());
      continue;
    }
    newId[old] = points->InsertNextPoint(cube->GetPoint(old));
    ++old;
  }
  vtkNew<vtkCellArray> polys;
  for (vtkIdType f = 0; f < cube->GetNumberOfPolys(); ++f)
  {
    vtkNew<vtkIdList> ids;
    cube->GetCellPoints(f, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      ids->SetId(k, newId[ids->GetId(k)]);
    }
    polys->InsertNextCell(ids);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

bool TestControlUnusedPoints()
{
  auto withUnused = CubeWithUnusedPoints();
  auto got = AcceptedSurface(withUnused, "", "cube with 3 unused points");
  auto expected = AcceptedSurface(ffdtest::MakeCube(), "", "plain cube");
  if (!got || !expected)
  {
    return false;
  }
  bool ok = Check(got->GetNumberOfPoints() == expected->GetNumberOfPoints() &&
      got->GetNumberOfPolys() == expected->GetNumberOfPolys(),
    "unused points: same numbers of surface points and triangles");
  double a[6], b[6];
  got->GetPoints()->GetBounds(a);
  expected->GetPoints()->GetBounds(b);
  double worst = 0.0;
  for (int i = 0; i < 6; ++i)
  {
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  ok &= Check(worst <= 1e-12, "unused points: same bounds of all surface points (1e-12)");
  auto object = ffdtest::MakePointShells({ 0.5, 1.0, 1.5 }, 200, 1.0);
  const double tolerance = 1e-9 * ffdtest::Diagonal(object);
  ok &= IdentityHolds(object, withUnused, 2, tolerance, "unused points, level 2");
  ok &= IdentityHolds(object, withUnused, 0, tolerance, "unused points, level 0");
  return ok;
}

bool TestControlFlippedFace()
{
  // Face 3 of the cube, { 2, 6, 7, 3 }, given reversed: the filter flips it back exactly.
  auto flipped = ffdtest::CubeWithFace(3, { 3, 7, 6, 2 });
  auto got = AcceptedSurface(flipped, "flipped 1 control faces", "cube with face 3 flipped");
  auto expected = AcceptedSurface(ffdtest::MakeCube(), "", "plain cube");
  return SameSurface(got, expected, "a flipped face is turned back");
}

// ---------------------------------------------------------------------------------------------
// vtkFFDBind

/// Bind a good object to a good surface, then run `change` and check the bind fails with
/// `words`.
bool BindRejected(
  const std::function<void(vtkFFDBind*)>& change, const Words& words, const std::string& what)
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: its arrays are the ones tampered with here
  observer->Watch(bind);
  bind->SetInputData(ffdtest::MakePointShells({ 0.5, 1.5 }, 50, 1.0));
  bind->SetSurfaceData(MakeSurface(ffdtest::MakeCube(), 2));
  bool ok = ExpectSuccess(bind, observer, what + " (good run first)");
  change(bind);
  return ExpectError(bind, observer, words, what) && ok;
}

bool TestBindErrors()
{
  auto withNaN = ffdtest::MakePointShells({ 0.5, 1.5 }, 50, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  withNaN->GetPoints()->SetPoint(3, nan, 0.0, 0.0);
  withNaN->GetPoints()->SetPoint(10, 0.0, 0.0, -std::numeric_limits<double>::infinity());
  withNaN->GetPoints()->SetPoint(42, 0.0, nan, 0.0);
  bool ok = BindRejected([&](vtkFFDBind* bind) { bind->SetInputData(withNaN); },
    { "3 object points", "the first is point 3" }, "object with NaN and infinite points");

  auto noNormals = MakeSurface(ffdtest::MakeCube(), 2);
  noNormals->GetPointData()->RemoveArray("Normals");
  ok &= BindRejected([&](vtkFFDBind* bind) { bind->SetSurfaceData(noNormals); }, { "'Normals'" },
    "surface without Normals");

  auto noSignature = MakeSurface(ffdtest::MakeCube(), 2);
  noSignature->GetFieldData()->RemoveArray("FFDSignature");
  ok &= BindRejected([&](vtkFFDBind* bind) { bind->SetSurfaceData(noSignature); },
    { "'FFDSignature'" }, "surface without FFDSignature");

  auto quads = MakeSurface(ffdtest::MakeCube(), 2, vtkFFDControlSurface::CATMULL_CLARK, false);
  ok &= Check(quads && quads->GetPolys()->IsHomogeneous() == 4, "Catmull-Clark polygons are quads");
  ok &= BindRejected([&](vtkFFDBind* bind) { bind->SetSurfaceData(quads); },
    { "not triangles", "OutputTriangles" }, "surface of quads (OutputTriangles off)");
  return ok;
}

bool TestBindEmptyObject()
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: its arrays are the ones tampered with here
  vtkNew<vtkFFDDeform> deform;
  observer->Watch(bind);
  observer->Watch(deform);
  auto surface = MakeSurface(ffdtest::MakeCube(), 2);
  bind->SetSurfaceData(surface);
  deform->SetSurfaceData(surface);
  deform->SetInputConnection(bind->GetOutputPort());
  bind->SetInputData(ffdtest::MakePointShells({ 1.0 }, 20, 1.0));
  bool ok = ExpectSuccess(deform, observer, "bind and deform a point cloud first");

  vtkNew<vtkPolyData> noPoints;
  vtkNew<vtkPoints> zero;
  noPoints->SetPoints(zero);
  bind->SetInputData(noPoints);
  ok &= ExpectSuccess(bind, observer, "bind an object of 0 points", true);
  ok &= ExpectSuccess(deform, observer, "deform an object of 0 points", true);
  vtkNew<vtkPolyData> bare;
  bind->SetInputData(bare);
  ok &= ExpectSuccess(deform, observer, "bind and deform a vtkPolyData without points", true);
  vtkNew<vtkUnstructuredGrid> grid;
  bind->SetInputData(grid);
  ok &= ExpectSuccess(deform, observer, "bind and deform an empty vtkUnstructuredGrid", true);
  ok &= Check(observer->Warnings.empty(), "an empty object gives no warning");
  return ok;
}

bool TestBindFarObject()
{
  // The object, as large as the control cube, 1000 cube diagonals away from it. Tolerance:
  // 1e-9 of (the object's diagonal + its distance to the surface).
  auto control = ffdtest::MakeCube();
  const double size = ffdtest::Diagonal(control);
  const double offset[3] = { 1e3 * size, 0.3 * size, -0.2 * size };
  auto object = Transformed(ffdtest::MakePointShells({ 0.5, 1.0 }, 100, 1.0).Get(), 1.0, offset);
  const double tolerance = 1e-9 * (ffdtest::Diagonal(object) + vtkMath::Norm(offset));
  bool ok = IdentityHolds(object, control, 3, tolerance, "object 1e3 sizes away");

  // A rigid translation of the control mesh translates the far object (same tolerance).
  const double shift[3] = { 0.25, -0.5, 0.75 };
  auto surface = MakeSurface(control, 3);
  auto moved =
    DeformWith(BindTo(object, surface), MakeSurface(Transformed(control.Get(), 1.0, shift), 3));
  if (!moved)
  {
    return Check(false, "object 1e3 sizes away: deformed by a translated control mesh");
  }
  const double error = ffdtest::MaxDistance(Transformed(object.Get(), 1.0, shift), moved);
  std::ostringstream text;
  text << "object 1e3 sizes away follows a translation of the control mesh: error " << error
       << " <= " << tolerance;
  return Check(error <= tolerance, text.str()) && ok;
}

bool TestBindAnyScale()
{
  // The whole scene scaled: identity within 1e-9 of the object's diagonal.
  const double zero[3] = { 0.0, 0.0, 0.0 };
  bool ok = true;
  for (double scale : { 1e-6, 1e6 })
  {
    auto control = Transformed(ffdtest::MakeBox(2).Get(), scale, zero);
    auto object =
      Transformed(ffdtest::MakePointShells({ 0.3, 0.9, 1.2, 2.0 }, 100, 1.0).Get(), scale, zero);
    std::ostringstream what;
    what << "scene scaled by " << scale;
    ok &= IdentityHolds(object, control, 3, 1e-9 * ffdtest::Diagonal(object), what.str());
  }
  return ok;
}

// ---------------------------------------------------------------------------------------------
// vtkFFDDeform

struct BoundCube
{
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPointSet> Bound;
};

BoundCube MakeBoundCube(int level = 2)
{
  BoundCube scene;
  scene.Surface = MakeSurface(ffdtest::MakeCube(), level);
  scene.Bound = BindTo(ffdtest::MakePointShells({ 0.5, 1.5 }, 50, 1.0), scene.Surface);
  return scene;
}

/// A copy of `bound` after `change`.
vtkSmartPointer<vtkPointSet> Edited(
  vtkPointSet* bound, const std::function<void(vtkPointData*)>& change)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(bound);
  change(copy->GetPointData());
  return copy;
}

/// Deform a good bound object first, then `bad` with `surface` (the good one when null): the
/// second run must fail with `words`.
bool DeformRejected(const BoundCube& scene, vtkPointSet* bad, vtkPolyData* surface,
  const Words& words, const std::string& what)
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDDeform> deform;
  observer->Watch(deform);
  deform->SetInputData(scene.Bound);
  deform->SetSurfaceData(scene.Surface);
  bool ok = ExpectSuccess(deform, observer, what + " (good run first)");
  deform->SetInputData(bad);
  deform->SetSurfaceData(surface ? surface : scene.Surface.Get());
  return ExpectError(deform, observer, words, what) && ok;
}

bool TestDeformArrayErrors()
{
  const BoundCube scene = MakeBoundCube();
  if (!scene.Bound)
  {
    return false;
  }
  const vtkIdType n = scene.Bound->GetNumberOfPoints();
  bool ok = true;
  for (const char* name : { "FFDTriangle", "FFDBarycentric", "FFDLocal" })
  {
    auto missing = Edited(scene.Bound, [&](vtkPointData* pd) { pd->RemoveArray(name); });
    ok &= DeformRejected(scene, missing, nullptr, { std::string("no point array '") + name + "'" },
      std::string("object without ") + name);
  }

  auto short_ = Edited(scene.Bound,
    [&](vtkPointData* pd)
    {
      vtkNew<vtkDoubleArray> local;
      local->DeepCopy(pd->GetArray("FFDLocal"));
      local->SetNumberOfTuples(n - 1);
      pd->AddArray(local);
    });
  ok &= DeformRejected(scene, short_, nullptr,
    { "'FFDLocal' has " + Text(n - 1) + " tuples", "has " + Text(n) + " points" },
    "FFDLocal with one tuple too few");

  auto wide = Edited(scene.Bound,
    [&](vtkPointData* pd)
    {
      vtkNew<vtkDoubleArray> barycentric;
      barycentric->SetName("FFDBarycentric");
      barycentric->SetNumberOfComponents(3);
      barycentric->SetNumberOfTuples(n);
      barycentric->Fill(0.25);
      pd->AddArray(barycentric);
    });
  ok &= DeformRejected(scene, wide, nullptr, { "'FFDBarycentric' has 3 components, expected 2" },
    "FFDBarycentric with 3 components");

  const vtkIdType triangles = scene.Surface->GetNumberOfPolys();
  auto outside = Edited(scene.Bound,
    [&](vtkPointData* pd)
    {
      auto* ids = vtkIdTypeArray::SafeDownCast(pd->GetArray("FFDTriangle"));
      for (vtkIdType i : { 0, 7, 19, 33 })
      {
        ids->SetValue(i, triangles + i);
      }
      ids->SetValue(50, -1);
    });
  ok &= DeformRejected(scene, outside, nullptr,
    { "5 points of 'FFDTriangle'", Text(triangles) + " triangles" },
    "FFDTriangle with 5 ids out of range");
  return ok;
}

bool TestDeformSignatureMismatch()
{
  const BoundCube scene = MakeBoundCube(2);
  auto level3 = MakeSurface(ffdtest::MakeCube(), 3);
  // Same 8 points, face 0 starting at another vertex: another connectivity, another fan.
  auto rotated = MakeSurface(ffdtest::CubeWithFace(0, { 2, 3, 1, 0 }), 2);
  if (!scene.Bound || !level3 || !rotated)
  {
    return false;
  }
  const std::string bound = SignatureOf(scene.Bound);
  bool ok = Check(!bound.empty() && bound == SignatureOf(scene.Surface),
    "the bound object carries its surface's signature: " + bound);
  for (vtkPolyData* surface : { level3.Get(), rotated.Get() })
  {
    const std::string other = SignatureOf(surface);
    ok &= Check(!other.empty() && other != bound, "the other surface's signature: " + other);
    ok &= DeformRejected(scene, scene.Bound, surface, { "does not match", bound, other },
      "deform with the surface '" + other + "'");
  }
  return ok;
}

bool TestDeformEmptyObject()
{
  const BoundCube scene = MakeBoundCube();
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDDeform> deform;
  observer->Watch(deform);
  deform->SetInputData(scene.Bound);
  deform->SetSurfaceData(scene.Surface);
  bool ok = ExpectSuccess(deform, observer, "deform a bound object first");
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkPoints> zero;
  empty->SetPoints(zero);
  deform->SetInputData(empty);
  ok &= ExpectSuccess(deform, observer, "deform an empty object (no binding arrays)", true);
  return ok;
}
}

int TestFFDBadInput(int, char*[])
{
  bool ok = true;
  ok &= TestControlWithoutPolygons();
  ok &= TestControlFaceFaults();
  ok &= TestControlNonFinite();
  ok &= TestControlNonManifold();
  ok &= TestControlNonOrientable();
  ok &= TestControlTooLarge();
  ok &= TestControlLimitScheme();
  ok &= TestControlLinesAndVertices();
  ok &= TestControlQuadsToLoop();
  ok &= TestControlUnusedPoints();
  ok &= TestControlFlippedFace();
  ok &= TestBindErrors();
  ok &= TestBindEmptyObject();
  ok &= TestBindFarObject();
  ok &= TestBindAnyScale();
  ok &= TestDeformArrayErrors();
  ok &= TestDeformSignatureMismatch();
  ok &= TestDeformEmptyObject();
  std::cout << (ok ? "TestFFDBadInput passed" : "TestFFDBadInput FAILED") << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
