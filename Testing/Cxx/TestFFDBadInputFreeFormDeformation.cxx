// SPDX-License-Identifier: BSD-3-Clause
// Bad input of vtkFFDFreeFormDeformation, the one-step filter (SPEC section 3). Each case first
// runs on good input (a non-empty output), then on the bad one, and asserts that the update
// fails, that the one error names the input it concerns and the problem (with the ids or counts
// the message gives), that no owned filter printed anything, and that the output is empty. Then
// the input is repaired and the filter must work again. Warnings of the owned filters (lines in
// the control mesh) are passed on, naming the input. Accepted: an empty object.

#include "FFDTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkFFDFreeFormDeformation.h"
#include "vtkIdList.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
using ffdtest::Check;
using Words = std::vector<std::string>;

struct Scene
{
  vtkSmartPointer<vtkPolyData> Object;
  vtkSmartPointer<vtkPolyData> Control;
  vtkSmartPointer<vtkPolyData> Moved;
  vtkNew<vtkFFDFreeFormDeformation> Filter;
  vtkNew<ffdtest::MessageObserver> Observer;

  Scene()
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(0.5);
    sphere->Update();
    this->Object = vtkSmartPointer<vtkPolyData>::New();
    this->Object->DeepCopy(sphere->GetOutput());
    this->Control = ffdtest::MakeBox(1);
    this->Moved = vtkSmartPointer<vtkPolyData>::New();
    this->Moved->DeepCopy(this->Control);
    this->Moved->GetPoints()->SetPoint(0, -1.2, -1.1, -1.3);
    this->Filter->SetInputData(this->Object);
    this->Filter->SetControlMeshData(this->Control);
    this->Filter->SetMovedControlMeshData(this->Moved);
    this->Filter->SetLevel(2);
    this->Observer->Watch(this->Filter);
  }

  int Update()
  {
    this->Observer->Clear();
    return this->Filter->GetExecutive()->Update();
  }

  vtkIdType OutputPoints() { return this->Filter->GetOutput()->GetNumberOfPoints(); }
};

/// A copy of `mesh` changed by `change`.
vtkSmartPointer<vtkPolyData> Changed(
  vtkPolyData* mesh, const std::function<void(vtkPolyData*)>& change)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(mesh);
  change(copy);
  return copy;
}

/// Run `scene` with input `port` replaced by `bad`: one error with every one of `words`, empty
/// output; then with the good input again: a result.
bool ExpectError(Scene& scene, int port, vtkPolyData* bad, const Words& words,
  const std::string& what, const std::function<void()>& settings = {})
{
  bool ok = Check(scene.Update() == 1 && scene.OutputPoints() > 0, what + ": good input works");
  vtkPolyData* good = vtkPolyData::SafeDownCast(scene.Filter->GetInputDataObject(port, 0));
  scene.Filter->SetInputData(port, bad);
  if (settings)
  {
    settings();
  }
  ok &= Check(scene.Update() == 0, what + ": Update returns failure");
  for (const std::string& word : words)
  {
    ok &= Check(scene.Observer->ErrorSays(word), what + ": the error says '" + word + "'");
  }
  ok &= Check(scene.Observer->Errors.find("vtkFFDFreeFormDeformation") != std::string::npos &&
      scene.Observer->Errors.find("vtkFFDControlSurface") == std::string::npos &&
      scene.Observer->Errors.find("vtkFFDBind ") == std::string::npos,
    what + ": the error comes from vtkFFDFreeFormDeformation alone");
  ok &= Check(scene.OutputPoints() == 0, what + ": the output is empty");
  if (!ok)
  {
    std::cout << "  the errors were: " << scene.Observer->Errors << std::endl;
  }
  scene.Filter->SetInputData(port, good);
  return ok;
}

bool TestMovedMeshMismatch(Scene& scene)
{
  bool ok = true;
  auto extraPoint = Changed(
    scene.Moved, [](vtkPolyData* mesh) { mesh->GetPoints()->InsertNextPoint(0.0, 0.0, 3.0); });
  ok &= ExpectError(scene, 2, extraPoint,
    { "the Moved Control Mesh has 9 points and the Control Mesh 8", "same points, same faces" },
    "a moved mesh with one more point");
  auto otherFaces = Changed(scene.Moved,
    [](vtkPolyData* mesh)
    {
      vtkNew<vtkCellArray> polys;
      vtkIdType n;
      const vtkIdType* ids;
      for (mesh->GetPolys()->InitTraversal(); mesh->GetPolys()->GetNextCell(n, ids);)
      {
        // Every face starts at its second corner: the same surface, another connectivity.
        std::vector<vtkIdType> rotated(ids + 1, ids + n);
        rotated.push_back(ids[0]);
        polys->InsertNextCell(n, rotated.data());
      }
      mesh->SetPolys(polys);
    });
  ok &= ExpectError(scene, 2, otherFaces,
    { "the Moved Control Mesh has other faces than the Control Mesh", "signatures" },
    "a moved mesh with its faces renumbered");
  return ok;
}

bool TestControlMeshFaults(Scene& scene)
{
  bool ok = true;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto noPolygons = Changed(
    scene.Control, [](vtkPolyData* mesh) { mesh->SetPolys(vtkSmartPointer<vtkCellArray>::New()); });
  ok &= ExpectError(scene, 1, noPolygons, { "the Control Mesh: " }, "a control mesh of no faces");
  auto nonManifold = Changed(scene.Control,
    [](vtkPolyData* mesh)
    {
      // The first face again: each of its edges is then in three faces.
      vtkNew<vtkIdList> face;
      mesh->GetCellPoints(0, face);
      mesh->GetPolys()->InsertNextCell(face);
    });
  ok &= ExpectError(scene, 1, nonManifold, { "the Control Mesh: ", "is shared by 3 faces" },
    "a control mesh with a face twice");
  auto nanControl =
    Changed(scene.Control, [nan](vtkPolyData* mesh) { mesh->GetPoints()->SetPoint(3, nan, 0, 0); });
  ok &= ExpectError(
    scene, 1, nanControl, { "the Control Mesh: ", "control point 3" }, "a NaN control point");
  auto nanMoved =
    Changed(scene.Moved, [nan](vtkPolyData* mesh) { mesh->GetPoints()->SetPoint(5, 0, nan, 0); });
  ok &= ExpectError(scene, 2, nanMoved, { "the Moved Control Mesh: ", "control point 5" },
    "a NaN moved control point");
  return ok;
}

bool TestObjectFaults(Scene& scene)
{
  const double inf = std::numeric_limits<double>::infinity();
  auto infinite =
    Changed(scene.Object, [inf](vtkPolyData* mesh) { mesh->GetPoints()->SetPoint(7, inf, 0, 0); });
  return ExpectError(
    scene, 0, infinite, { "the Object: ", "first is point 7" }, "an infinite object point");
}

bool TestSettingFaults(Scene& scene)
{
  bool ok = ExpectError(scene, 1, scene.Control,
    { "Limit (exact limit positions and normals) applies to Loop and Catmull-Clark, not to "
      "DooSabin" },
    "Limit with Doo-Sabin",
    [&scene]()
    {
      scene.Filter->SetSchemeToDooSabin();
      scene.Filter->LimitOn();
    });
  scene.Filter->LimitOff();
  scene.Filter->SetSchemeToLoop();
  ok &= Check(scene.Update() == 1 && scene.OutputPoints() > 0, "Limit off again: a result");
  return ok;
}

bool TestWarningsPassedOn(Scene& scene)
{
  auto withLine = Changed(scene.Control,
    [](vtkPolyData* mesh)
    {
      vtkNew<vtkCellArray> lines;
      const vtkIdType line[2] = { 0, 1 };
      lines->InsertNextCell(2, line);
      mesh->SetLines(lines);
    });
  scene.Filter->SetControlMeshData(withLine);
  const int status = scene.Update();
  const bool ok = Check(status == 1 && scene.OutputPoints() > 0 &&
      scene.Observer->Warnings.find("vtkFFDFreeFormDeformation") != std::string::npos &&
      scene.Observer->Warnings.find("the Control Mesh: ") != std::string::npos,
    "a line in the control mesh: a result and the warning, naming the Control Mesh");
  if (!ok)
  {
    std::cout << "  the warnings were: " << scene.Observer->Warnings << std::endl;
  }
  scene.Filter->SetControlMeshData(scene.Control);
  return ok;
}

bool TestEmptyObjectAccepted(Scene& scene)
{
  vtkNew<vtkPolyData> empty;
  scene.Filter->SetInputData(empty);
  const int status = scene.Update();
  const bool ok = Check(status == 1 && scene.Observer->Errors.empty() && scene.OutputPoints() == 0,
    "an empty object: empty output, no error");
  scene.Filter->SetInputData(scene.Object);
  return ok;
}
}

int TestFFDBadInputFreeFormDeformation(int, char*[])
{
  bool ok = true;
  Scene scene;
  ok &= TestMovedMeshMismatch(scene);
  ok &= TestControlMeshFaults(scene);
  ok &= TestObjectFaults(scene);
  ok &= TestSettingFaults(scene);
  ok &= TestWarningsPassedOn(scene);
  ok &= TestEmptyObjectAccepted(scene);
  ok &= Check(scene.Update() == 1 && scene.OutputPoints() > 0, "good input works at the end");
  return ok ? 0 : 1;
}
