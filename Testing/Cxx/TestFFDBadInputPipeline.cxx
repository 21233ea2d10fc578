// SPDX-License-Identifier: BSD-3-Clause
// Every bad-input case of SPEC section 3, met by each of the three filters where it reaches
// them (TestFFDBadInput checks the messages of each filter on its own ports in detail):
// - every fault of a control mesh, given to vtkFFDControlSurface alone, to a vtkFFDBind below
//   it (the control mesh of the binding) and to a vtkFFDDeform below it (the moved control
//   mesh): each update fails, the error names the problem, and the output of every filter of
//   the pipeline is empty, although each had a good result from the update before;
// - every fault of a surface read from a file (port 1 of vtkFFDBind and vtkFFDDeform);
// - every fault of an object or of a bound object (port 0);
// - the accepted inputs (lines and vertices, quads for Loop, unused points, an empty object, a
//   far object, scales 1e-8 and 1e8) through the whole pipeline, with no error and the
//   identity holding.
// The numbers of cases are printed at the end.

#include "FFDTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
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

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
using ffdtest::Check;
using ffdtest::MessageObserver;
using Words = std::vector<std::string>;

int ErrorCases = 0;
int AcceptedCases = 0;

using ffdtest::IsEmpty;

bool Says(MessageObserver* observer, const Words& words, const std::string& what)
{
  bool ok = Check(!observer->Errors.empty(), what + ": an error is reported");
  for (const auto& word : words)
  {
    ok &= Check(observer->ErrorSays(word), what + ": the error says '" + word + "'");
  }
  if (!ok)
  {
    std::cout << "  the errors were: " << observer->Errors << std::endl;
  }
  return ok;
}

/// A control mesh with one fault, and the words its error must contain.
struct ControlFault
{
  std::string Name;
  std::function<vtkSmartPointer<vtkPolyData>()> Make;
  Words Message;
  int Level = 2;
};

vtkSmartPointer<vtkPolyData> CubeWith(const std::function<void(vtkPolyData*)>& change)
{
  auto cube = ffdtest::MakeCube();
  change(cube);
  return cube;
}

/// The cube with its 8 points and `faces` as its polygons.
vtkSmartPointer<vtkPolyData> CubePointsWith(const std::vector<std::vector<vtkIdType>>& faces)
{
  auto cube = ffdtest::MakeCube();
  vtkNew<vtkCellArray> polys;
  for (const auto& face : faces)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(face.size()), face.data());
  }
  cube->SetPolys(polys);
  return cube;
}

/// A Moebius strip of 6 quads.
vtkSmartPointer<vtkPolyData> Moebius()
{
  std::vector<double> xyz;
  const int n = 6;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2.0 * vtkMath::Pi() * i / n;
    for (double side : { 0.3, -0.3 })
    {
      xyz.push_back((2.0 + side * std::cos(t / 2)) * std::cos(t));
      xyz.push_back((2.0 + side * std::cos(t / 2)) * std::sin(t));
      xyz.push_back(side * std::sin(t / 2));
    }
  }
  std::vector<std::vector<vtkIdType>> faces;
  for (vtkIdType i = 0; i + 1 < n; ++i)
  {
    faces.push_back({ 2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1 });
  }
  faces.push_back({ 2 * (n - 1), 1, 0, 2 * (n - 1) + 1 });
  return ffdtest::MakePolyData(xyz, faces);
}

std::vector<ControlFault> ControlFaults()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<ControlFault> faults;
  faults.push_back({ "no polygons (points only)",
    []
    {
      auto mesh = vtkSmartPointer<vtkPolyData>::New();
      mesh->SetPoints(ffdtest::MakeCube()->GetPoints());
      return mesh;
    },
    { "no polygons" } });
  faults.push_back({ "no polygons (lines only)",
    []
    {
      auto mesh = vtkSmartPointer<vtkPolyData>::New();
      mesh->SetPoints(ffdtest::MakeCube()->GetPoints());
      vtkNew<vtkCellArray> lines;
      const vtkIdType line[2] = { 0, 1 };
      lines->InsertNextCell(2, line);
      mesh->SetLines(lines);
      return mesh;
    },
    { "no polygons" } });
  faults.push_back({ "non-manifold edge",
    []
    {
      return CubeWith(
        [](vtkPolyData* cube)
        {
          const vtkIdType fin = cube->GetPoints()->InsertNextPoint(0.0, -2.0, -2.0);
          const vtkIdType face[3] = { 0, 1, fin };
          cube->GetPolys()->InsertNextCell(3, face);
        });
    },
    { "control edge (0, 1)", "3 faces (0, 2, 6)" } });
  faults.push_back({ "bow-tie vertex",
    []
    {
      return ffdtest::MakePolyData(
        { 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0 }, { { 0, 1, 2 }, { 0, 3, 4 } });
    },
    { "control point 0", "bow-tie" } });
  faults.push_back({ "non-orientable (Moebius strip)", [] { return Moebius(); },
    { "cannot be oriented consistently" } });
  faults.push_back({ "face with a repeated vertex",
    [] {
      return ffdtest::CubeWithFace(3, { 2, 6, 6, 3 });
    },
    { "control face 3", "repeats point 6" } });
  faults.push_back({ "face with two points",
    [] {
      return CubePointsWith({ { 0, 2, 3, 1 }, { 4, 5 } });
    },
    { "control face 1", "has 2 points" } });
  faults.push_back({ "point id past the end",
    [] {
      return ffdtest::CubeWithFace(2, { 0, 1, 8, 4 });
    },
    { "control face 2", "point id 8", "has 8 points" } });
  faults.push_back({ "negative point id",
    [] {
      return ffdtest::CubeWithFace(4, { 0, 4, -7, 2 });
    },
    { "control face 4", "point id -7" } });
  faults.push_back({ "NaN coordinate",
    [nan] { return CubeWith([nan](vtkPolyData* c) { c->GetPoints()->SetPoint(6, 0, nan, 0); }); },
    { "control point 6", "non-finite" } });
  faults.push_back({ "infinite coordinate",
    [inf] { return CubeWith([inf](vtkPolyData* c) { c->GetPoints()->SetPoint(1, -inf, 0, 0); }); },
    { "control point 1", "non-finite" } });
  faults.push_back({ "coordinates too large to compute with",
    []
    { return CubeWith([](vtkPolyData* c) { c->GetPoints()->SetPoint(3, 1e200, 1e200, -1e200); }); },
    { "overflows", "too large" } });
  ControlFault tooFine{ "level too large for memory",
    [] { return ffdtest::MakeRegularTorus(200, 100); }, { "level 10", "choose a lower level" } };
  tooFine.Level = 10;
  faults.push_back(tooFine);
  return faults;
}

struct Pipeline
{
  vtkNew<MessageObserver> Observer;
  vtkNew<vtkFFDControlSurface> Surface;
  vtkNew<vtkFFDControlSurface> MovedSurface;
  vtkNew<vtkFFDBind> Bind;
  vtkNew<vtkFFDDeform> Deform;
  Pipeline()
  {
    // The paper's rule: its arrays are the ones tampered with here.
    this->Bind->SetBindingModeToNearest();
    for (vtkAlgorithm* filter : std::initializer_list<vtkAlgorithm*>{
           this->Surface, this->MovedSurface, this->Bind, this->Deform })
    {
      this->Observer->Watch(filter);
    }
    this->Bind->SetSurfaceConnection(this->Surface->GetOutputPort());
    this->Deform->SetInputConnection(this->Bind->GetOutputPort());
    this->Deform->SetSurfaceConnection(this->MovedSurface->GetOutputPort());
    this->Bind->SetInputData(ffdtest::MakePointShells({ 0.5, 1.0, 1.5 }, 40, 1.0));
  }
  /// Good inputs everywhere, updated: every output non-empty.
  bool Good(const std::string& what)
  {
    this->Surface->SetLevel(2);
    this->MovedSurface->SetLevel(2);
    this->Surface->SetInputData(ffdtest::MakeCube());
    auto moved = ffdtest::MakeCube();
    moved->GetPoints()->SetPoint(7, 1.3, 1.2, 1.1);
    this->MovedSurface->SetInputData(moved);
    this->Observer->Clear();
    const int status = this->Deform->GetExecutive()->Update();
    return Check(status == 1 && this->Observer->Errors.empty() &&
        !IsEmpty(this->Surface->GetOutput()) && !IsEmpty(this->Bind->GetOutputDataObject(0)) &&
        !IsEmpty(this->Deform->GetOutputDataObject(0)),
      what + ": the good pipeline runs first");
  }
};

bool TestControlFaults()
{
  bool ok = true;
  for (const ControlFault& fault : ControlFaults())
  {
    // 1. vtkFFDControlSurface alone.
    {
      Pipeline pipeline;
      ok &= pipeline.Good(fault.Name);
      pipeline.Surface->SetInputData(fault.Make());
      pipeline.Surface->SetLevel(fault.Level);
      pipeline.Observer->Clear();
      const std::string what = "vtkFFDControlSurface, " + fault.Name;
      ok &= Check(pipeline.Surface->GetExecutive()->Update() == 0, what + ": fails");
      ok &= Says(pipeline.Observer, fault.Message, what);
      ok &= Check(IsEmpty(pipeline.Surface->GetOutput()), what + ": the output is empty");
      ++ErrorCases;
    }
    // 2. vtkFFDBind below it: the control mesh the object is bound to.
    {
      Pipeline pipeline;
      ok &= pipeline.Good(fault.Name);
      pipeline.Surface->SetInputData(fault.Make());
      pipeline.Surface->SetLevel(fault.Level);
      pipeline.Observer->Clear();
      const std::string what = "vtkFFDBind below a control mesh with " + fault.Name;
      ok &= Check(pipeline.Bind->GetExecutive()->Update() == 0, what + ": fails");
      ok &= Says(pipeline.Observer, fault.Message, what);
      ok &= Check(IsEmpty(pipeline.Bind->GetOutputDataObject(0)),
        what + ": the output is empty (not the last binding)");
      ok &= Check(pipeline.Deform->GetExecutive()->Update() == 0 &&
          IsEmpty(pipeline.Deform->GetOutputDataObject(0)),
        what + ": the vtkFFDDeform below fails too, its output empty");
      ++ErrorCases;
    }
    // 3. vtkFFDDeform below it: the moved control mesh.
    {
      Pipeline pipeline;
      ok &= pipeline.Good(fault.Name);
      pipeline.MovedSurface->SetInputData(fault.Make());
      pipeline.MovedSurface->SetLevel(fault.Level);
      pipeline.Observer->Clear();
      const std::string what = "vtkFFDDeform by a moved control mesh with " + fault.Name;
      ok &= Check(pipeline.Deform->GetExecutive()->Update() == 0, what + ": fails");
      ok &= Says(pipeline.Observer, fault.Message, what);
      ok &= Check(IsEmpty(pipeline.Deform->GetOutputDataObject(0)),
        what + ": the output is empty (not the last deformation)");
      ok &= Check(
        !IsEmpty(pipeline.Bind->GetOutputDataObject(0)), what + ": the binding above is untouched");
      ++ErrorCases;
    }
  }
  return ok;
}

/// A good surface (a copy), changed by `change`, for port 1.
vtkSmartPointer<vtkPolyData> SurfaceWith(const std::function<void(vtkPolyData*)>& change)
{
  vtkNew<vtkFFDControlSurface> filter;
  filter->SetInputData(ffdtest::MakeCube());
  filter->SetLevel(2);
  filter->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(filter->GetOutput());
  change(surface);
  return surface;
}

bool TestSurfaceFaults()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct SurfaceFault
  {
    std::string Name;
    vtkSmartPointer<vtkPolyData> Surface;
    Words Message;
  };
  const std::vector<SurfaceFault> faults = {
    { "an empty surface", vtkSmartPointer<vtkPolyData>::New(), { "no triangles" } },
    { "a NaN surface point",
      SurfaceWith([nan](vtkPolyData* s) { s->GetPoints()->SetPoint(17, nan, 0, 0); }),
      { "point 17", "NaN or infinite coordinate" } },
    { "an infinite normal",
      SurfaceWith(
        [](vtkPolyData* s)
        {
          s->GetPointData()->GetArray("Normals")->SetComponent(
            5, 2, std::numeric_limits<double>::infinity());
        }),
      { "point 5", "'Normals'" } },
    { "a triangle with a point id out of range",
      SurfaceWith([](vtkPolyData* s)
        { s->GetPolys()->GetConnectivityArray()->SetComponent(3 * 9 + 1, 0, 1e6); }),
      { "triangle 9", "outside the surface's" } },
    { "a triangle with a negative point id",
      SurfaceWith(
        [](vtkPolyData* s) { s->GetPolys()->GetConnectivityArray()->SetComponent(3 * 4, 0, -2); }),
      { "triangle 4", "outside" } },
    { "no Normals", SurfaceWith([](vtkPolyData* s) { s->GetPointData()->RemoveArray("Normals"); }),
      { "'Normals'" } },
    { "no signature",
      SurfaceWith([](vtkPolyData* s) { s->GetFieldData()->RemoveArray("FFDSignature"); }),
      { "'FFDSignature'" } },
  };
  bool ok = true;
  for (const auto& fault : faults)
  {
    for (int filter = 0; filter < 2; ++filter)
    {
      Pipeline pipeline;
      ok &= pipeline.Good(fault.Name);
      vtkAlgorithm* algorithm = filter == 0 ? static_cast<vtkAlgorithm*>(pipeline.Bind)
                                            : static_cast<vtkAlgorithm*>(pipeline.Deform);
      if (filter == 0)
      {
        pipeline.Bind->SetSurfaceData(fault.Surface);
      }
      else
      {
        pipeline.Deform->SetSurfaceData(fault.Surface);
      }
      pipeline.Observer->Clear();
      const std::string what =
        std::string(filter == 0 ? "vtkFFDBind" : "vtkFFDDeform") + " given " + fault.Name;
      ok &= Check(algorithm->GetExecutive()->Update() == 0, what + ": fails");
      ok &= Says(pipeline.Observer, fault.Message, what);
      ok &= Check(IsEmpty(algorithm->GetOutputDataObject(0)), what + ": the output is empty");
      ++ErrorCases;
    }
  }
  return ok;
}

/// Triangles edited in place after a good update (vtkFFDDeform checks a surface's triangles
/// again only when its cell arrays changed): the edit, announced with Modified(), is refused.
bool TestTrianglesEditedInPlace()
{
  Pipeline pipeline;
  bool ok = pipeline.Good("triangles edited in place");
  auto surface = SurfaceWith([](vtkPolyData*) {});
  pipeline.Deform->SetSurfaceData(surface);
  const std::string what = "vtkFFDDeform, a triangle of its surface edited in place";
  ok &= Check(pipeline.Deform->GetExecutive()->Update() == 1, what + ": succeeds before");
  vtkDataArray* connectivity = surface->GetPolys()->GetConnectivityArray();
  connectivity->SetComponent(3 * 9 + 1, 0, 1e6);
  connectivity->Modified();
  surface->Modified();
  pipeline.Observer->Clear();
  ok &= Check(pipeline.Deform->GetExecutive()->Update() == 0, what + ": fails after");
  ok &= Says(pipeline.Observer, { "triangle 9", "outside the surface's" }, what);
  ok &= Check(IsEmpty(pipeline.Deform->GetOutputDataObject(0)), what + ": the output is empty");
  ++ErrorCases;
  return ok;
}

/// A bound object (a copy), changed by `change`.
vtkSmartPointer<vtkPointSet> BoundWith(
  Pipeline& pipeline, const std::function<void(vtkPointSet*)>& change)
{
  auto bound = vtkSmartPointer<vtkPolyData>::New();
  bound->DeepCopy(pipeline.Bind->GetOutputDataObject(0));
  change(bound);
  return bound;
}

bool TestObjectFaults()
{
  bool ok = true;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // vtkFFDBind: object points NaN or infinite; an influence point outside the control mesh.
  for (double bad : { nan, inf })
  {
    Pipeline pipeline;
    ok &= pipeline.Good("object with a non-finite point");
    auto object = ffdtest::MakePointShells({ 0.5, 1.0 }, 30, 1.0);
    object->GetPoints()->SetPoint(12, 0.0, bad, 0.0);
    pipeline.Bind->SetInputData(object);
    pipeline.Observer->Clear();
    const std::string what =
      std::string("vtkFFDBind, object point 12 ") + (bad != bad ? "NaN" : "infinite");
    ok &= Check(pipeline.Deform->GetExecutive()->Update() == 0, what + ": fails");
    ok &= Says(pipeline.Observer, { "1 object points", "the first is point 12" }, what);
    ok &= Check(IsEmpty(pipeline.Bind->GetOutputDataObject(0)) &&
        IsEmpty(pipeline.Deform->GetOutputDataObject(0)),
      what + ": the outputs of vtkFFDBind and vtkFFDDeform are empty");
    ++ErrorCases;
  }
  // Points Embree cannot place: beyond single precision around the surface, or a surface
  // without a triangle of any area (every control point in one place).
  {
    Pipeline pipeline;
    ok &= pipeline.Good("object point beyond single precision");
    auto object = ffdtest::MakePointShells({ 0.5, 1.0 }, 30, 1.0);
    object->GetPoints()->SetPoint(3, 1e35, 0.0, 0.0);
    pipeline.Bind->SetInputData(object);
    pipeline.Observer->Clear();
    const std::string what = "vtkFFDBind, object point 3 at 1e35";
    ok &= Check(pipeline.Bind->GetExecutive()->Update() == 0, what + ": fails");
    ok &= Says(
      pipeline.Observer, { "1 object points could not be bound", "the first is point 3" }, what);
    ok &= Check(IsEmpty(pipeline.Bind->GetOutputDataObject(0)), what + ": the output is empty");
    ++ErrorCases;
  }
  {
    Pipeline pipeline;
    ok &= pipeline.Good("a surface of zero area");
    auto collapsed = ffdtest::MakeCube();
    for (vtkIdType i = 0; i < collapsed->GetNumberOfPoints(); ++i)
    {
      collapsed->GetPoints()->SetPoint(i, 0.5, 0.5, 0.5);
    }
    pipeline.Surface->SetInputData(collapsed);
    pipeline.Observer->Clear();
    const std::string what = "vtkFFDBind to a surface of zero area";
    ok &= Check(pipeline.Bind->GetExecutive()->Update() == 0, what + ": fails");
    ok &= Says(pipeline.Observer, { "120 object points could not be bound" }, what);
    ok &= Check(IsEmpty(pipeline.Bind->GetOutputDataObject(0)), what + ": the output is empty");
    ++ErrorCases;
  }
  {
    Pipeline pipeline;
    ok &= pipeline.Good("influence point outside the control mesh");
    pipeline.Bind->SetInfluenceControlPoint(8);
    pipeline.Observer->Clear();
    const std::string what = "vtkFFDBind, InfluenceControlPoint 8 of 8";
    ok &= Check(pipeline.Bind->GetExecutive()->Update() == 0, what + ": fails");
    ok &= Says(pipeline.Observer, { "InfluenceControlPoint is 8", "has 8 points" }, what);
    ok &= Check(IsEmpty(pipeline.Bind->GetOutputDataObject(0)), what + ": the output is empty");
    ++ErrorCases;
  }

  // vtkFFDDeform: bound objects damaged the way a file can be.
  struct BoundFault
  {
    std::string Name;
    std::function<void(vtkPointSet*)> Change;
    Words Message;
  };
  const std::vector<BoundFault> faults = {
    { "no FFDTriangle", [](vtkPointSet* b) { b->GetPointData()->RemoveArray("FFDTriangle"); },
      { "no point array 'FFDTriangle'" } },
    { "no FFDBarycentric", [](vtkPointSet* b) { b->GetPointData()->RemoveArray("FFDBarycentric"); },
      { "no point array 'FFDBarycentric'" } },
    { "no FFDLocal", [](vtkPointSet* b) { b->GetPointData()->RemoveArray("FFDLocal"); },
      { "no point array 'FFDLocal'" } },
    { "FFDTriangle not covering every point",
      [](vtkPointSet* b) { b->GetPointData()->GetArray("FFDTriangle")->SetNumberOfTuples(100); },
      { "'FFDTriangle' has 100 tuples", "has 120 points" } },
    { "FFDLocal with 2 components",
      [](vtkPointSet* b)
      {
        vtkNew<vtkDoubleArray> local;
        local->SetName("FFDLocal");
        local->SetNumberOfComponents(2);
        local->SetNumberOfTuples(b->GetNumberOfPoints());
        local->Fill(0.0);
        b->GetPointData()->AddArray(local);
      },
      { "'FFDLocal' has 2 components, expected 3" } },
    { "FFDTriangle of floating-point numbers",
      [](vtkPointSet* b)
      {
        vtkNew<vtkDoubleArray> triangle;
        triangle->DeepCopy(b->GetPointData()->GetArray("FFDTriangle"));
        b->GetPointData()->AddArray(triangle);
      },
      { "'FFDTriangle' must hold integers" } },
    { "a triangle id past the surface",
      [](vtkPointSet* b) {
        vtkIdTypeArray::SafeDownCast(b->GetPointData()->GetArray("FFDTriangle"))
          ->SetValue(3, 1 << 20);
      },
      { "1 points of 'FFDTriangle'" } },
    { "a NaN in FFDLocal",
      [nan](vtkPointSet* b) { b->GetPointData()->GetArray("FFDLocal")->SetComponent(7, 1, nan); },
      { "1 points would move to NaN or infinite positions", "'FFDLocal'" } },
    { "an infinite FFDBarycentric",
      [inf](vtkPointSet* b)
      { b->GetPointData()->GetArray("FFDBarycentric")->SetComponent(9, 0, -inf); },
      { "1 points would move to NaN or infinite positions", "'FFDBarycentric'" } },
    { "no signature", [](vtkPointSet* b) { b->GetFieldData()->RemoveArray("FFDSignature"); },
      { "does not match", "(no FFDSignature)" } },
  };
  for (const auto& fault : faults)
  {
    Pipeline pipeline;
    ok &= pipeline.Good(fault.Name);
    pipeline.Deform->SetInputData(BoundWith(pipeline, fault.Change));
    pipeline.Observer->Clear();
    const std::string what = "vtkFFDDeform, bound object with " + fault.Name;
    ok &= Check(pipeline.Deform->GetExecutive()->Update() == 0, what + ": fails");
    ok &= Says(pipeline.Observer, fault.Message, what);
    ok &= Check(IsEmpty(pipeline.Deform->GetOutputDataObject(0)), what + ": the output is empty");
    ++ErrorCases;
  }

  // vtkFFDDeform: surfaces with another signature (level, scheme, connectivity, point count).
  struct OtherSurface
  {
    std::string Name;
    std::function<void(vtkFFDControlSurface*)> Change;
  };
  const std::vector<OtherSurface> others = {
    { "another level", [](vtkFFDControlSurface* s) { s->SetLevel(3); } },
    { "another scheme", [](vtkFFDControlSurface* s) { s->SetSchemeToCatmullClark(); } },
    { "Limit on", [](vtkFFDControlSurface* s) { s->LimitOn(); } },
    { "another connectivity",
      [](vtkFFDControlSurface* s) {
        s->SetInputData(ffdtest::CubeWithFace(0, { 2, 3, 1, 0 }));
      } },
    { "another point count",
      [](vtkFFDControlSurface* s)
      {
        auto cube = ffdtest::MakeCube();
        cube->GetPoints()->InsertNextPoint(5, 5, 5);
        s->SetInputData(cube);
      } },
  };
  for (const auto& other : others)
  {
    Pipeline pipeline;
    ok &= pipeline.Good(other.Name);
    const std::string bound = vtkStringArray::SafeDownCast(
      pipeline.Bind->GetOutputDataObject(0)->GetFieldData()->GetAbstractArray("FFDSignature"))
                                ->GetValue(0);
    other.Change(pipeline.MovedSurface);
    pipeline.Observer->Clear();
    const std::string what = "vtkFFDDeform by a surface of " + other.Name;
    ok &= Check(pipeline.Deform->GetExecutive()->Update() == 0, what + ": fails");
    ok &= Says(pipeline.Observer, { "does not match", bound }, what);
    ok &= Check(IsEmpty(pipeline.Deform->GetOutputDataObject(0)), what + ": the output is empty");
    ++ErrorCases;
  }
  return ok;
}

/// Bind `object` to `control` and deform by `control` itself through the whole pipeline: no
/// error, and no motion beyond `tolerance`.
bool AcceptedThroughPipeline(vtkPolyData* control, vtkPointSet* object, int scheme,
  double tolerance, const std::string& what, const std::string& warning = "")
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDControlSurface> surface;
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: its arrays are the ones tampered with here
  vtkNew<vtkFFDDeform> deform;
  for (vtkAlgorithm* filter : std::initializer_list<vtkAlgorithm*>{ surface, bind, deform })
  {
    observer->Watch(filter);
  }
  surface->SetInputData(control);
  surface->SetScheme(scheme);
  surface->SetLevel(2);
  bind->SetInputData(object);
  bind->SetSurfaceConnection(surface->GetOutputPort());
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(surface->GetOutputPort());
  const int status = deform->GetExecutive()->Update();
  bool ok = Check(status == 1 && observer->Errors.empty(), what + ": no error in the pipeline");
  if (!observer->Errors.empty())
  {
    std::cout << "  the errors were: " << observer->Errors << std::endl;
  }
  auto* moved = vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0));
  ok &= Check(
    moved->GetNumberOfPoints() == object->GetNumberOfPoints(), what + ": every point comes out");
  const double error = object->GetNumberOfPoints() > 0 ? ffdtest::MaxDistance(object, moved) : 0.0;
  ok &= Check(error <= tolerance,
    what + ": identity within " + ffdtest::Format(tolerance) + " (" + ffdtest::Format(error) + ")");
  if (!warning.empty())
  {
    ok &= Check(
      observer->Warnings.find(warning) != std::string::npos, what + ": warns '" + warning + "'");
  }
  ++AcceptedCases;
  return ok;
}

template <typename DataType>
vtkSmartPointer<DataType> Scaled(DataType* data, double scale, double shift = 0.0)
{
  auto copy = vtkSmartPointer<DataType>::New();
  copy->DeepCopy(data);
  for (vtkIdType i = 0; i < copy->GetNumberOfPoints(); ++i)
  {
    double p[3];
    copy->GetPoint(i, p);
    copy->GetPoints()->SetPoint(i, scale * p[0] + shift, scale * p[1], scale * p[2]);
  }
  return copy;
}

bool TestAccepted()
{
  auto object = ffdtest::MakePointShells({ 0.3, 0.8, 1.3 }, 60, 1.0);
  const double tolerance = 1e-9 * ffdtest::Diagonal(object);
  bool ok = true;
  auto mixed = ffdtest::MakeCube();
  vtkNew<vtkCellArray> lines, verts;
  const vtkIdType line[2] = { 0, 7 };
  lines->InsertNextCell(2, line);
  verts->InsertNextCell(1, line);
  mixed->SetLines(lines);
  mixed->SetVerts(verts);
  ok &= AcceptedThroughPipeline(mixed, object, vtkFFDControlSurface::LOOP, tolerance,
    "control mesh with a line and a vertex", "ignoring 2 vertices, lines");
  ok &= AcceptedThroughPipeline(
    ffdtest::MakeCube(), object, vtkFFDControlSurface::LOOP, tolerance, "quads given to Loop");
  ok &= AcceptedThroughPipeline(ffdtest::MakeCube(), object,
    vtkFFDControlSurface::MODIFIED_BUTTERFLY, tolerance, "quads given to Modified Butterfly");
  auto unused = ffdtest::MakeCube();
  unused->GetPoints()->InsertNextPoint(40, 40, 40);
  unused->GetPoints()->InsertNextPoint(std::numeric_limits<double>::max(), 0, 0);
  ok &= AcceptedThroughPipeline(unused, object, vtkFFDControlSurface::CATMULL_CLARK, tolerance,
    "unused control points (one of them huge)");
  vtkNew<vtkPolyData> empty;
  ok &= AcceptedThroughPipeline(
    ffdtest::MakeCube(), empty, vtkFFDControlSurface::LOOP, 0.0, "an empty object");
  vtkNew<vtkUnstructuredGrid> emptyGrid;
  ok &= AcceptedThroughPipeline(ffdtest::MakeCube(), emptyGrid, vtkFFDControlSurface::DOO_SABIN,
    0.0, "an empty unstructured grid");
  auto far = Scaled(object.Get(), 1.0, 1e4);
  ok &= AcceptedThroughPipeline(
    ffdtest::MakeCube(), far, vtkFFDControlSurface::LOOP, 1e-9 * 1e4, "an object 1e4 away");
  for (double scale : { 1e-8, 1e8 })
  {
    auto control = Scaled(ffdtest::MakeCube().Get(), scale);
    auto scaled = Scaled(object.Get(), scale);
    for (int scheme : { vtkFFDControlSurface::LOOP, vtkFFDControlSurface::CATMULL_CLARK,
           vtkFFDControlSurface::DOO_SABIN, vtkFFDControlSurface::MODIFIED_BUTTERFLY })
    {
      ok &= AcceptedThroughPipeline(control, scaled, scheme, 1e-9 * ffdtest::Diagonal(scaled),
        "scene scaled by " + ffdtest::Format(scale) + ", " +
          vtkFFDControlSurface::GetSchemeName(scheme));
    }
  }
  return ok;
}
}

/// Blended binding: a surface without its patch arrays (on either port), and blended bound
/// objects damaged the way a file can be.
bool TestBlendedFaults()
{
  bool ok = true;
  const auto withoutPatches = [](vtkPolyData* surface)
  { surface->GetCellData()->RemoveArray("FFDPatch"); };
  {
    Pipeline pipeline;
    pipeline.Bind->SetBindingModeToBlended();
    ok &= pipeline.Good("blended, a surface without FFDPatch");
    pipeline.Bind->SetSurfaceData(SurfaceWith(withoutPatches));
    pipeline.Observer->Clear();
    const std::string what = "blended vtkFFDBind, a surface without FFDPatch";
    ok &= Check(pipeline.Bind->GetExecutive()->Update() == 0, what + ": fails");
    ok &= Says(pipeline.Observer, { "blended binding needs the patch arrays", "'FFDPatch'" }, what);
    ok &= Check(IsEmpty(pipeline.Bind->GetOutputDataObject(0)), what + ": the output is empty");
    ++ErrorCases;
  }
  {
    Pipeline pipeline;
    pipeline.Bind->SetBindingModeToBlended();
    ok &= pipeline.Good("blended, a moved surface without FFDPatch");
    auto moved = vtkSmartPointer<vtkPolyData>::New();
    moved->DeepCopy(pipeline.MovedSurface->GetOutput());
    withoutPatches(moved);
    pipeline.Deform->SetSurfaceData(moved);
    pipeline.Observer->Clear();
    const std::string what = "vtkFFDDeform of a blended binding, a surface without FFDPatch";
    ok &= Check(pipeline.Deform->GetExecutive()->Update() == 0, what + ": fails");
    ok &= Says(pipeline.Observer, { "'FFDPatch'" }, what);
    ok &= Check(IsEmpty(pipeline.Deform->GetOutputDataObject(0)), what + ": the output is empty");
    ++ErrorCases;
  }
  struct BoundFault
  {
    std::string Name;
    std::function<void(vtkPointSet*)> Change;
    Words Message;
  };
  const std::vector<BoundFault> faults = {
    { "no FFDBlendWeight", [](vtkPointSet* b) { b->GetPointData()->RemoveArray("FFDBlendWeight"); },
      { "no point array 'FFDBlendWeight'" } },
    { "FFDBlendLocal with 3 components",
      [](vtkPointSet* b)
      {
        vtkNew<vtkDoubleArray> local;
        local->SetName("FFDBlendLocal");
        local->SetNumberOfComponents(3);
        local->SetNumberOfTuples(b->GetNumberOfPoints());
        local->Fill(0.0);
        b->GetPointData()->AddArray(local);
      },
      { "'FFDBlendLocal' has 3 components, expected 72" } },
    { "an FFDBlendTriangle outside the surface",
      [](vtkPointSet* b)
      { b->GetPointData()->GetArray("FFDBlendTriangle")->SetComponent(3, 0, 1e6); },
      { "1 points of 'FFDBlendTriangle' name a triangle outside" } },
    { "a NaN in FFDBlendWeight",
      [](vtkPointSet* b)
      {
        b->GetPointData()
          ->GetArray("FFDBlendWeight")
          ->SetComponent(5, 0, std::numeric_limits<double>::quiet_NaN());
      },
      { "'FFDBlendWeight' at point 5", "sum to 1" } },
    { "FFDBlendWeight tripled",
      [](vtkPointSet* b)
      {
        auto* weight = b->GetPointData()->GetArray("FFDBlendWeight");
        for (vtkIdType i = 0; i < weight->GetNumberOfValues(); ++i)
        {
          weight->SetVariantValue(i, 3.0 * weight->GetVariantValue(i).ToDouble());
        }
      },
      { "'FFDBlendWeight' at point 0", "must be finite and non-negative and sum to 1" } },
  };
  for (const auto& fault : faults)
  {
    Pipeline pipeline;
    pipeline.Bind->SetBindingModeToBlended();
    ok &= pipeline.Good(fault.Name);
    pipeline.Deform->SetInputData(BoundWith(pipeline, fault.Change));
    pipeline.Observer->Clear();
    const std::string what = "vtkFFDDeform, blended bound object with " + fault.Name;
    ok &= Check(pipeline.Deform->GetExecutive()->Update() == 0, what + ": fails");
    ok &= Says(pipeline.Observer, fault.Message, what);
    ok &= Check(IsEmpty(pipeline.Deform->GetOutputDataObject(0)), what + ": the output is empty");
    ++ErrorCases;
  }
  return ok;
}

int TestFFDBadInputPipeline(int, char*[])
{
  bool ok = TestControlFaults();
  ok &= TestSurfaceFaults();
  ok &= TestTrianglesEditedInPlace();
  ok &= TestObjectFaults();
  ok &= TestAccepted();
  ok &= TestBlendedFaults();
  std::cout << "bad-input cases: " << ErrorCases << " refused with an error and an empty output, "
            << AcceptedCases << " accepted without error" << std::endl;
  std::cout << (ok ? "TestFFDBadInputPipeline passed" : "TestFFDBadInputPipeline FAILED")
            << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
