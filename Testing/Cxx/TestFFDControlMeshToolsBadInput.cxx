// SPDX-License-Identifier: BSD-3-Clause
// Bad input to the control-mesh tools: each case first runs the tool on good input, then on the
// bad one, and checks that Update fails, that the error (caught by an observer) names the
// problem, and that the output is empty. Empty input is not an error: empty output.

#include "FFDTestControlMeshes.h"

#include "vtkFFDExtrudeFaces.h"
#include "vtkFFDPrimitiveControlMesh.h"
#include "vtkFFDRevolutionControlMesh.h"
#include "vtkFFDSweepControlMesh.h"
#include "vtkPlaneSource.h"

#include <functional>
#include <limits>

namespace
{
using ffdtest::Check;
using ffdtest::Circle;
using ffdtest::MakePolyline;
using ffdtest::MessageObserver;
using Words = std::vector<std::string>;

bool Empty(vtkAlgorithm* tool)
{
  auto* output = vtkPolyData::SafeDownCast(tool->GetOutputDataObject(0));
  return output && output->GetNumberOfPoints() == 0 && output->GetNumberOfCells() == 0;
}

/// Good settings first (success, output not empty), then `spoil`, then an error naming
/// `words` and an empty output; `restore` undoes `spoil`.
bool Case(vtkAlgorithm* tool, const std::string& what, const std::function<void()>& spoil,
  const std::function<void()>& restore, const Words& words)
{
  vtkNew<MessageObserver> observer;
  observer->Watch(tool);
  bool ok = Check(tool->GetExecutive()->Update() == 1 && observer->Errors.empty() && !Empty(tool),
    what + ": the good input works first");
  spoil();
  observer->Clear();
  ok &= Check(tool->GetExecutive()->Update() == 0, what + ": Update fails");
  for (const std::string& word : words)
  {
    ok &= Check(observer->ErrorSays(word), what + ": the error says '" + word + "'");
  }
  ok &= Check(Empty(tool), what + ": the output is empty");
  if (!ok)
  {
    std::cout << "  errors: " << observer->Errors << std::endl;
  }
  restore();
  tool->RemoveAllObservers();
  tool->GetExecutive()->RemoveAllObservers();
  return ok;
}

const double NaN = std::numeric_limits<double>::quiet_NaN();

bool TestPrimitive()
{
  bool ok = true;
  vtkNew<vtkFFDPrimitiveControlMesh> tool;
  auto none = [] {};
  ok &= Case(
    tool, "box resolution 0", [&] { tool->SetResolution(2, 0, 2); },
    [&] { tool->SetResolution(2, 2, 2); }, { "box resolution", "(2, 0, 2)", "at least 1" });
  tool->SetShapeToSphere();
  ok &= Case(
    tool, "sphere latitude 1", [&] { tool->SetLatitudeResolution(1); },
    [&] { tool->SetLatitudeResolution(4); }, { "sphere resolutions", "at least 3 and 2" });
  tool->SetShapeToCylinder();
  ok &= Case(
    tool, "cylinder around 2", [&] { tool->SetCircumferentialResolution(2); },
    [&] { tool->SetCircumferentialResolution(8); }, { "cylinder resolutions", "2 (around)" });
  ok &= Case(
    tool, "inverted bounds", [&] { tool->SetBounds(0, 1, 1, 0, 0, 1); },
    [&] { tool->SetBounds(-1, 1, -1, 1, -1, 1); }, { "bounds along y", "[1, 0]" });
  ok &= Case(
    tool, "NaN bounds", [&] { tool->SetBounds(0, 1, 0, 1, NaN, 1); },
    [&] { tool->SetBounds(-1, 1, -1, 1, -1, 1); }, { "bounds along z", "finite" });
  // A flat object without margin: zero extent.
  vtkNew<vtkPlaneSource> plane;
  tool->SetInputConnection(plane->GetOutputPort());
  ok &= Case(
    tool, "flat object, no margin", [&] { tool->SetMargin(0.0); }, [&] { tool->SetMargin(0.05); },
    { "bounds along z", "Margin > 0" });
  ok &= Case(
    tool, "negative margin", [&] { tool->SetMargin(-1.0); }, [&] { tool->SetMargin(0.05); },
    { "Margin is -1" });
  (void)none;
  return ok;
}

bool TestRevolution()
{
  bool ok = true;
  const double pi = vtkMath::Pi();
  auto good = MakePolyline(Circle(5, 1.0, { 0, 0, 0 }, { 0, 0, -1 }, { 1, 0, 0 }, 0.0, pi, true));
  vtkNew<vtkFFDRevolutionControlMesh> tool;
  tool->SetInputData(good);
  auto restoreInput = [&] { tool->SetInputData(good); };
  ok &= Case(tool, "generatrix of 1 point",
    [&] {
      tool->SetInputData(MakePolyline({ { 1, 0, 0 } }));
    },
    restoreInput, { "generatrix has 1 distinct points", "at least 2" });
  ok &= Case(
    tool, "zero sections", [&] { tool->SetResolution(0); }, [&] { tool->SetResolution(8); },
    { "Resolution is 0", "at least 3" });
  ok &= Case(
    tool, "two sections, full turn", [&] { tool->SetResolution(2); },
    [&] { tool->SetResolution(8); }, { "Resolution is 2" });
  ok &= Case(
    tool, "angle 400", [&] { tool->SetAngle(400); }, [&] { tool->SetAngle(360); },
    { "Angle is 400", "(0, 360]" });
  ok &= Case(
    tool, "zero axis", [&] { tool->SetAxisDirection(0, 0, 0); },
    [&] { tool->SetAxisDirection(0, 0, 1); }, { "non-zero direction" });
  ok &= Case(tool, "NaN point",
    [&] {
      tool->SetInputData(MakePolyline({ { 0, 0, -1 }, { 1, NaN, 0 }, { 0, 0, 1 } }));
    },
    restoreInput, { "point 1 of the generatrix", "non-finite" });
  ok &= Case(tool, "interior point on the axis",
    [&] {
      tool->SetInputData(MakePolyline({ { 1, 0, -1 }, { 0, 0, 0 }, { 1, 0, 1 } }));
    },
    restoreInput, { "point 1 of the generatrix lies on the axis", "pinch" });
  ok &= Case(tool, "closed generatrix on the axis",
    [&] {
      tool->SetInputData(MakePolyline({ { 1, 0, 0 }, { 2, 0, 0 }, { 0, 0, 1 } }, true));
    },
    restoreInput, { "point 2 of the closed generatrix lies on the axis" });
  ok &= Case(tool, "same circle",
    [&] {
      tool->SetInputData(MakePolyline({ { 0, 0, -1 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }));
    },
    restoreInput, { "points 1 and 2", "same circle" });
  ok &= Case(tool, "repeated point",
    [&] {
      tool->SetInputData(MakePolyline({ { 0, 0, -1 }, { 1, 0, 0 }, { 1, 0, 0 }, { 0, 0, 1 } }));
    },
    restoreInput, { "points 1 and 2 of the generatrix coincide" });
  ok &= Case(tool, "two polylines",
    [&]
    {
      auto two = MakePolyline({ { 1, 0, 0 }, { 1, 0, 1 } });
      const vtkIdType more[2] = { two->GetPoints()->InsertNextPoint(2, 0, 0),
        two->GetPoints()->InsertNextPoint(2, 0, 1) };
      two->GetLines()->InsertNextCell(2, more);
      tool->SetInputData(two);
    },
    restoreInput, { "must be one polyline", "2 line cells", "2 separate polylines" });
  return ok;
}

bool TestSweep()
{
  bool ok = true;
  auto profile = MakePolyline(Circle(6, 0.3), true);
  auto path = MakePolyline({ { 0, 0, 0 }, { 0, 0, 1 }, { 0.5, 0, 2 } });
  vtkNew<vtkFFDSweepControlMesh> tool;
  tool->SetInputData(profile);
  tool->SetPathData(path);
  auto restore = [&]
  {
    tool->SetInputData(profile);
    tool->SetPathData(path);
  };
  ok &= Case(tool, "open profile", [&] { tool->SetInputData(MakePolyline(Circle(6, 0.3))); },
    restore, { "profile is an open polyline" });
  ok &= Case(tool, "non-planar profile",
    [&]
    {
      auto bent = Circle(6, 0.3);
      bent[2][2] = 0.1;
      tool->SetInputData(MakePolyline(bent, true));
    },
    restore, { "profile is not planar", "point 2" });
  ok &= Case(tool, "profile of 2 points",
    [&] {
      tool->SetInputData(MakePolyline({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 0, 0 } }));
    },
    restore, { "profile" });
  ok &= Case(tool, "path of 1 point",
    [&] {
      tool->SetPathData(MakePolyline({ { 0, 0, 0 } }));
    },
    restore, { "path has 1 distinct points" });
  ok &= Case(tool, "path turning back",
    [&] {
      tool->SetPathData(MakePolyline({ { 0, 0, 0 }, { 0, 0, 1 }, { 0, 0, 0.5 } }));
    },
    restore, { "turns back on itself at point 1" });
  ok &= Case(tool, "NaN path",
    [&] {
      tool->SetPathData(MakePolyline({ { 0, 0, 0 }, { 0, NaN, 1 } }));
    },
    restore, { "point 1 of the path", "non-finite" });
  ok &= Case(tool, "star-shaped cap",
    [&]
    {
      // An L-shaped profile: its centre is outside one notch's view, so the fan folds.
      tool->SetInputData(MakePolyline(
        { { 0, 0, 0 }, { 3, 0, 0 }, { 3, 0.2, 0 }, { 0.2, 0.2, 0 }, { 0.2, 3, 0 }, { 0, 3, 0 } },
        true));
    },
    restore, { "cap fan would fold", "Capping off" });
  return ok;
}

bool TestExtrusion()
{
  bool ok = true;
  vtkNew<vtkFFDPrimitiveControlMesh> box;
  box->Update();
  vtkNew<vtkFFDExtrudeFaces> tool;
  tool->SetInputConnection(box->GetOutputPort());
  tool->AddFaceId(4);
  ok &= Case(
    tool, "face id out of range", [&] { tool->AddFaceId(99); },
    [&]
    {
      tool->RemoveAllFaceIds();
      tool->AddFaceId(4);
    },
    { "face id 99 is out of range", "24 cells" });
  ok &= Case(
    tool, "zero distance", [&] { tool->SetDistance(0.0); }, [&] { tool->SetDistance(0.5); },
    { "Distance is 0" });
  ok &= Case(
    tool, "NaN distance", [&] { tool->SetDistance(NaN); }, [&] { tool->SetDistance(0.5); },
    { "Distance is nan" });
  ok &= Case(
    tool, "zero segments", [&] { tool->SetNumberOfSegments(0); },
    [&] { tool->SetNumberOfSegments(1); }, { "NumberOfSegments is 0" });
  ok &= Case(
    tool, "zero direction",
    [&]
    {
      tool->SetDirectionModeToDirection();
      tool->SetDirection(0, 0, 0);
    },
    [&] { tool->SetDirectionModeToNormal(); }, { "Direction is (0, 0, 0)" });
  ok &= Case(
    tool, "direction along a border edge",
    [&]
    {
      tool->SetDirectionModeToDirection();
      tool->SetDirection(0, 1, 0); // face 4 lies in the plane x = 1: its walls would be flat
    },
    [&] { tool->SetDirectionModeToNormal(); }, { "degenerate faces" });
  ok &= Case(
    tool, "missing selection array", [&] { tool->SetSelectionArrayName("Nope"); },
    [&] { tool->SetSelectionArrayName(nullptr); }, { "no cell array named \"Nope\"" });
  ok &= Case(
    tool, "faces touching at a vertex, same motion",
    [&]
    {
      tool->AddFaceId(7); // faces 4 and 7 meet at the centre of the side x = +1
    },
    [&]
    {
      tool->RemoveAllFaceIds();
      tool->AddFaceId(4);
    },
    { "duplicate points", "touch only at point" });
  ok &= Case(
    tool, "invalid input",
    [&]
    {
      auto bad = vtkSmartPointer<vtkPolyData>::New();
      bad->DeepCopy(box->GetOutput());
      const vtkIdType fin[3] = { 0, 1, 25 };
      bad->GetPolys()->InsertNextCell(3, fin); // a third face on edge (0, 1)
      tool->SetInputData(bad);
    },
    [&] { tool->SetInputConnection(box->GetOutputPort()); },
    { "not a valid control mesh", "non-manifold" });
  return ok;
}

bool TestEmptyInput()
{
  bool ok = true;
  auto empty = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkFFDPrimitiveControlMesh> primitive;
  primitive->SetInputData(empty);
  vtkNew<vtkFFDRevolutionControlMesh> revolve;
  revolve->SetInputData(empty);
  vtkNew<vtkFFDSweepControlMesh> sweep;
  sweep->SetInputData(empty);
  sweep->SetPathData(empty);
  vtkNew<vtkFFDExtrudeFaces> extrude;
  extrude->SetInputData(empty);
  for (vtkAlgorithm* tool :
    std::initializer_list<vtkAlgorithm*>{ primitive, revolve, sweep, extrude })
  {
    vtkNew<MessageObserver> observer;
    observer->Watch(tool);
    ok &= Check(tool->GetExecutive()->Update() == 1 && observer->Errors.empty() && Empty(tool),
      std::string(tool->GetClassName()) + ": empty input gives an empty output, no error");
  }
  return ok;
}
}

int TestFFDControlMeshToolsBadInput(int, char*[])
{
  bool ok = TestPrimitive();
  ok &= TestRevolution();
  ok &= TestSweep();
  ok &= TestExtrusion();
  ok &= TestEmptyInput();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
