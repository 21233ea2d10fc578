// SPDX-License-Identifier: BSD-3-Clause
// The control-mesh tools (paper 3.1, figures 4, 5a, 7, 8) give valid control meshes: manifold,
// consistently and outwardly oriented, closed where they should be, with the expected Euler
// characteristic (2 for box, sphere, cylinder, a capped sweep, a revolved generatrix with two
// poles; 0 for a revolved closed generatrix, an open tube, a swept closed path), the asked-for
// bounds, and they subdivide with Loop and Catmull-Clark. Every mesh is checked by
// vtkFFDCheckControlMesh and, independently, by CGAL and vtkFeatureEdges (FFDTestControlMeshes.h).

#include "FFDTestControlMeshes.h"

#include "vtkCellData.h"
#include "vtkFFDExtrudeFaces.h"
#include "vtkFFDPrimitiveControlMesh.h"
#include "vtkFFDRevolutionControlMesh.h"
#include "vtkFFDSweepControlMesh.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkSphereSource.h"

namespace
{
using ffdtest::Check;
using ffdtest::CheckControlMesh;
using ffdtest::Circle;
using ffdtest::MakePolyline;
using Points = std::vector<std::array<double, 3>>;

vtkSmartPointer<vtkPolyData> Run(vtkPolyDataAlgorithm* tool, const std::string& name)
{
  vtkNew<ffdtest::MessageObserver> observer;
  observer->Watch(tool);
  const int status = tool->GetExecutive()->Update();
  Check(status == 1 && observer->Errors.empty(), name + ": Update succeeds");
  if (!observer->Errors.empty())
  {
    std::cout << observer->Errors << std::endl;
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(tool->GetOutput());
  return copy;
}

bool TestPrimitives()
{
  bool ok = true;
  // Explicit bounds, no input: used exactly.
  const double box[6] = { 0.0, 2.0, -1.0, 1.0, 0.0, 3.0 };
  vtkNew<vtkFFDPrimitiveControlMesh> primitive;
  primitive->SetBounds(box[0], box[1], box[2], box[3], box[4], box[5]);
  primitive->SetResolution(3, 2, 4);
  auto mesh = Run(primitive, "box 3x2x4");
  ok &= CheckControlMesh(mesh, "box 3x2x4", true, 2, box, 0.0);
  ok &= Check(mesh->GetNumberOfPolys() == 2 * (3 * 2 + 2 * 4 + 3 * 4), "box 3x2x4: 52 quads");

  primitive->SetShapeToCylinder();
  primitive->SetCircumferentialResolution(10);
  primitive->SetAxialResolution(3);
  for (int axis = 0; axis < 3; ++axis)
  {
    primitive->SetAxis(axis);
    const std::string name = "cylinder about axis " + std::to_string(axis);
    mesh = Run(primitive, name);
    ok &= CheckControlMesh(mesh, name, true, 2, box, 1e-12);
    ok &= Check(mesh->GetNumberOfPolys() == 10 * 3 + 2 * 10, name + ": 30 quads and 20 triangles");
  }

  // Sized to an input: its bounds plus Margin times the diagonal on every side.
  vtkNew<vtkSphereSource> object;
  object->SetCenter(1.0, 2.0, 3.0);
  object->SetRadius(1.5);
  object->SetThetaResolution(24);
  object->SetPhiResolution(12);
  object->Update();
  double target[6];
  object->GetOutput()->GetBounds(target);
  const double diagonal = ffdtest::Diagonal(object->GetOutput());
  for (int k = 0; k < 3; ++k)
  {
    target[2 * k] -= 0.1 * diagonal;
    target[2 * k + 1] += 0.1 * diagonal;
  }
  vtkNew<vtkFFDPrimitiveControlMesh> fitted;
  fitted->SetInputConnection(object->GetOutputPort());
  fitted->SetMargin(0.1);
  for (int shape : { vtkFFDPrimitiveControlMesh::BOX, vtkFFDPrimitiveControlMesh::SPHERE,
         vtkFFDPrimitiveControlMesh::CYLINDER })
  {
    fitted->SetShape(shape);
    fitted->SetLongitudeResolution(7); // odd: the scaling still meets the bounds
    fitted->SetLatitudeResolution(5);
    fitted->SetAxis(0);
    const std::string name =
      std::string("fitted ") + (shape == 0 ? "box" : (shape == 1 ? "sphere 7x5" : "cylinder"));
    mesh = Run(fitted, name);
    ok &= CheckControlMesh(mesh, name, true, 2, target, 1e-12);
  }
  ok &= Check(mesh->GetNumberOfPolys() == 8 * 2 + 2 * 8, "fitted cylinder: default 8 x 2");
  fitted->SetShapeToSphere();
  mesh = Run(fitted, "fitted sphere");
  ok &= Check(mesh->GetNumberOfPolys() == 7 * 3 + 2 * 7 && mesh->GetNumberOfPoints() == 7 * 4 + 2,
    "fitted sphere 7x5: 21 quads, 14 pole triangles, 30 points");
  return ok;
}

bool TestRevolution()
{
  bool ok = true;
  const double pi = vtkMath::Pi();
  // A half circle in the xz plane from pole to pole: a sphere of radius 1.
  auto meridian =
    MakePolyline(Circle(7, 1.0, { 0, 0, 0 }, { 0, 0, -1 }, { 1, 0, 0 }, 0.0, pi, true));
  vtkNew<vtkFFDRevolutionControlMesh> revolve;
  revolve->SetInputData(meridian);
  revolve->SetResolution(8);
  auto mesh = Run(revolve, "revolved half circle");
  const double unit[6] = { -1, 1, -1, 1, -1, 1 };
  ok &= CheckControlMesh(mesh, "revolved half circle", true, 2, unit, 1e-12);
  ok &= Check(mesh->GetNumberOfPoints() == 5 * 8 + 2, "revolved half circle: 2 shared pole points");
  ok &= Check(
    mesh->GetNumberOfPolys() == 4 * 8 + 2 * 8, "revolved half circle: 32 quads, 16 triangles");

  // The same generatrix walked the other way: still outward.
  auto reversed =
    MakePolyline(Circle(7, 1.0, { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 0 }, 0.0, pi, true));
  revolve->SetInputData(reversed);
  ok &= CheckControlMesh(
    Run(revolve, "reversed"), "generatrix walked top to bottom", true, 2, unit, 1e-12);

  // A tilted axis through (1, 2, 3): the pole points lie on it.
  const std::array<double, 3> origin = { 1, 2, 3 };
  std::array<double, 3> axis = { 1, 1, 1 }, side = { 1, -1, 0 };
  vtkMath::Normalize(axis.data());
  vtkMath::Normalize(side.data());
  Points tilted;
  for (int i = 0; i <= 6; ++i)
  {
    const double angle = pi * i / 6;
    const double radius = 1.0 + 0.3 * std::sin(3 * angle), h = -std::cos(angle) * 2.0;
    std::array<double, 3> p;
    for (int k = 0; k < 3; ++k)
    {
      p[k] =
        origin[k] + h * axis[k] + (i == 0 || i == 6 ? 0.0 : radius * std::sin(angle)) * side[k];
    }
    tilted.push_back(p);
  }
  // Pole ends off the axis by less than the tolerance are snapped onto it.
  tilted.front()[0] += 1e-6;
  revolve->SetInputData(MakePolyline(tilted));
  revolve->SetAxisPoint(origin.data());
  revolve->SetAxisDirection(2, 2, 2);
  revolve->SetResolution(6);
  mesh = Run(revolve, "tilted axis");
  ok &= CheckControlMesh(mesh, "tilted axis", true, 2);
  double worst = 0.0;
  for (vtkIdType pole : { vtkIdType(0), mesh->GetNumberOfPoints() - 1 })
  {
    double p[3], d[3];
    mesh->GetPoint(pole, p);
    vtkMath::Subtract(p, origin.data(), d);
    double cross[3];
    vtkMath::Cross(d, axis.data(), cross);
    worst = std::max(worst, vtkMath::Norm(cross));
  }
  ok &= Check(
    worst < 1e-12, "tilted axis: the pole points are on the axis (" + ffdtest::Format(worst) + ")");

  // A closed generatrix: a torus-like ring.
  revolve->SetAxisPoint(0, 0, 0);
  revolve->SetAxisDirection(0, 0, 1);
  revolve->SetResolution(10);
  revolve->SetInputData(MakePolyline(Circle(6, 0.5, { 2, 0, 0 }, { 1, 0, 0 }, { 0, 0, 1 }), true));
  mesh = Run(revolve, "ring");
  const double ring[6] = { -2.5, 2.5, -2.5 * std::sin(0.4 * pi), 2.5 * std::sin(0.4 * pi),
    -0.5 * std::sin(pi / 3), 0.5 * std::sin(pi / 3) };
  ok &= CheckControlMesh(mesh, "ring (closed generatrix)", true, 0, ring, 1e-12);
  // Walked the other way: still outward.
  auto backwards = Circle(6, 0.5, { 2, 0, 0 }, { 1, 0, 0 }, { 0, 0, 1 });
  std::reverse(backwards.begin(), backwards.end());
  revolve->SetInputData(MakePolyline(backwards, true));
  ok &= CheckControlMesh(
    Run(revolve, "ring reversed"), "ring walked the other way", true, 0, ring, 1e-12);

  // Ends off the axis: an open tube, two boundary circles.
  revolve->SetInputData(MakePolyline({ { 1, 0, 0 }, { 1.2, 0, 1 }, { 1, 0, 2 } }));
  revolve->SetResolution(8);
  mesh = Run(revolve, "tube");
  ok &= CheckControlMesh(mesh, "open tube", false, 0);
  ok &= Check(ffdtest::CountFeatureEdges(mesh, true) == 16, "open tube: 2 x 8 boundary edges");

  // A partial turn with poles: a disk-like shell with the two cut sides open.
  revolve->SetInputData(meridian);
  revolve->SetAngle(180.0);
  revolve->SetResolution(4);
  mesh = Run(revolve, "half turn");
  const double half[6] = { -1, 1, 0, 1, -1, 1 };
  ok &= CheckControlMesh(mesh, "half turn", false, 1, half, 1e-12);
  return ok;
}

bool TestSweep()
{
  bool ok = true;
  // A square profile at the origin in the xy plane, swept up a straight path: a box.
  auto square =
    MakePolyline({ { 0.5, 0.5, 0 }, { -0.5, 0.5, 0 }, { -0.5, -0.5, 0 }, { 0.5, -0.5, 0 } }, true);
  vtkNew<vtkFFDSweepControlMesh> sweep;
  sweep->SetInputData(square);
  sweep->SetPathData(MakePolyline({ { 0, 0, 0 }, { 0, 0, 1 }, { 0, 0, 2 } }));
  auto mesh = Run(sweep, "straight sweep");
  const double prism[6] = { -0.5, 0.5, -0.5, 0.5, 0, 2 };
  ok &= CheckControlMesh(mesh, "capped straight sweep", true, 2, prism, 1e-12);
  ok &= Check(
    mesh->GetNumberOfPolys() == 2 * 4 + 2 * 4, "capped straight sweep: 8 quads, 8 cap triangles");
  // The same profile walked clockwise: still outward.
  sweep->SetInputData(
    MakePolyline({ { 0.5, -0.5, 0 }, { -0.5, -0.5, 0 }, { -0.5, 0.5, 0 }, { 0.5, 0.5, 0 } }, true));
  ok &= CheckControlMesh(Run(sweep, "clockwise"), "clockwise profile", true, 2, prism, 1e-12);

  // A circle swept along a bent path (a teapot-handle arc), capped and open.
  Points arc = Circle(9, 1.0, { 0, 0, 0 }, { 0, 0, -1 }, { 1, 0, 0 }, 0.0, vtkMath::Pi(), true);
  auto profile = MakePolyline(Circle(8, 0.2, { 5, 5, 5 }, { 0, 1, 0 }, { 0, 0, 1 }), true);
  sweep->SetInputData(profile);
  sweep->SetPathData(MakePolyline(arc));
  mesh = Run(sweep, "handle");
  ok &= CheckControlMesh(mesh, "capped handle", true, 2);
  sweep->CappingOff();
  mesh = Run(sweep, "open handle");
  ok &= CheckControlMesh(mesh, "open handle", false, 0);
  ok &= Check(ffdtest::CountFeatureEdges(mesh, true) == 16, "open handle: 2 x 8 boundary edges");
  sweep->CappingOn();

  // Every copy of the profile lies in the plane normal to the tangent, at the profile's size.
  vtkPolyData* frames = sweep->GetOutput(1);
  auto* tangents = frames->GetPointData()->GetArray("Tangent");
  double worstPlane = 0.0, worstRadius = 0.0;
  for (vtkIdType k = 0; k < frames->GetNumberOfPoints(); ++k)
  {
    double x[3], t[3];
    frames->GetPoint(k, x);
    tangents->GetTuple(k, t);
    for (vtkIdType i = 0; i < 8; ++i)
    {
      double q[3], d[3];
      mesh->GetPoint(k * 8 + i, q);
      vtkMath::Subtract(q, x, d);
      worstPlane = std::max(worstPlane, std::abs(vtkMath::Dot(d, t)));
      worstRadius = std::max(worstRadius, std::abs(vtkMath::Norm(d) - 0.2));
    }
  }
  ok &= Check(frames->GetNumberOfPoints() == 9 && worstPlane < 1e-12 && worstRadius < 1e-12,
    "handle: each profile copy is normal to the tangent at its path point (" +
      ffdtest::Format(worstPlane) + ") and keeps its size (" + ffdtest::Format(worstRadius) + ")");

  // A closed path (a (2, 3) torus knot): a closed ring, capping ignored.
  Points knot;
  for (int i = 0; i < 60; ++i)
  {
    const double t = 2.0 * vtkMath::Pi() * i / 60;
    const double r = 2.0 + std::cos(3 * t);
    knot.push_back({ r * std::cos(2 * t), r * std::sin(2 * t), std::sin(3 * t) });
  }
  sweep->SetInputData(MakePolyline(Circle(6, 0.3), true));
  sweep->SetPathData(MakePolyline(knot, true));
  mesh = Run(sweep, "knot");
  ok &= CheckControlMesh(mesh, "swept torus knot", true, 0);
  ok &= Check(mesh->GetNumberOfPolys() == 60 * 6, "swept torus knot: 360 quads, no caps");
  return ok;
}

bool TestExtrusion()
{
  bool ok = true;
  vtkNew<vtkFFDPrimitiveControlMesh> box;
  box->SetResolution(2, 2, 2); // cells 4 to 7 lie on x = +1, 2 x 2
  box->Update();
  vtkNew<vtkFFDExtrudeFaces> extrude;
  extrude->SetInputConnection(box->GetOutputPort());
  extrude->AddFaceId(4);
  extrude->SetDistance(0.5);
  extrude->SetNumberOfSegments(2);
  auto mesh = Run(extrude, "one face");
  const double longer[6] = { -1, 1.5, -1, 1, -1, 1 };
  ok &= CheckControlMesh(mesh, "one face extruded in 2 segments", true, 2, longer, 1e-12);
  ok &= Check(mesh->GetNumberOfPolys() == 24 + 4 * 2 && mesh->GetNumberOfPoints() == 26 + 4 * 2,
    "one face extruded: 8 side quads, 8 new points");

  // Two faces sharing an edge: one region, 6 border edges.
  extrude->AddFaceId(5);
  mesh = Run(extrude, "two faces");
  ok &= CheckControlMesh(mesh, "two adjacent faces", true, 2, longer, 1e-12);
  ok &= Check(mesh->GetNumberOfPolys() == 24 + 6 * 2, "two adjacent faces: 12 side quads");

  // Two faces touching only at a vertex, (1, 1, 0), on the sides x = +1 (cell 7) and y = +1
  // (cell 13): each keeps its own copy of it, moved along its own normal.
  vtkNew<vtkIdList> diagonal;
  diagonal->InsertNextId(7);
  diagonal->InsertNextId(13);
  extrude->SetFaceIds(diagonal);
  extrude->SetNumberOfSegments(1);
  mesh = Run(extrude, "faces at a vertex");
  const double wider[6] = { -1, 1.5, -1, 1.5, -1, 1 };
  ok &= CheckControlMesh(mesh, "faces meeting at a vertex", true, 2, wider, 1e-12);
  ok &= Check(mesh->GetNumberOfPoints() == 26 + 8, "faces meeting at a vertex: 8 new points");

  // Every face: the whole box moves out along the averaged normals, nothing is added.
  extrude->RemoveAllFaceIds();
  for (vtkIdType f = 0; f < 24; ++f)
  {
    extrude->AddFaceId(f);
  }
  extrude->SetDistance(0.1);
  mesh = Run(extrude, "all faces");
  ok &= CheckControlMesh(mesh, "every face", true, 2);
  double p[3];
  mesh->GetPoint(11, p); // the centre of side x = +1 moves straight out
  ok &= Check(mesh->GetNumberOfPolys() == 24 && std::abs(p[0] - 1.1) < 1e-12,
    "every face: 24 faces, the centre of a side moved by the distance");

  // A given direction, faces chosen by a cell array.
  vtkNew<vtkIntArray> chosen;
  chosen->SetName("Chosen");
  chosen->SetNumberOfTuples(24);
  chosen->FillValue(0);
  chosen->SetValue(20, 1); // on z = +1
  chosen->SetValue(21, 1);
  auto marked = vtkSmartPointer<vtkPolyData>::New();
  marked->DeepCopy(box->GetOutput());
  marked->GetCellData()->AddArray(chosen);
  extrude->SetInputData(marked);
  extrude->RemoveAllFaceIds();
  extrude->SetSelectionArrayName("Chosen");
  extrude->SetDirectionModeToDirection();
  extrude->SetDirection(0, 0, 3);
  extrude->SetDistance(0.75);
  mesh = Run(extrude, "by array");
  const double taller[6] = { -1, 1, -1, 1, -1, 1.75 };
  ok &= CheckControlMesh(mesh, "faces chosen by array, along +z", true, 2, taller, 1e-12);
  ok &= Check(mesh->GetCellData()->GetArray("Chosen") &&
      mesh->GetCellData()->GetArray("Chosen")->GetNumberOfTuples() == mesh->GetNumberOfCells() &&
      mesh->GetCellData()->GetArray("Chosen")->GetComponent(24, 0) == 1,
    "faces chosen by array: cell data copied to the side walls");

  // A pole triangle of a sphere (figure 7), and a face on the boundary of an open mesh.
  vtkNew<vtkFFDPrimitiveControlMesh> sphere;
  sphere->SetShapeToSphere();
  vtkNew<vtkFFDExtrudeFaces> fromSphere;
  fromSphere->SetInputConnection(sphere->GetOutputPort());
  fromSphere->AddFaceId(0);
  fromSphere->AddFaceId(5);
  fromSphere->SetNumberOfSegments(3);
  ok &=
    CheckControlMesh(Run(fromSphere, "sphere faces"), "sphere faces extruded (figure 7)", true, 2);

  vtkNew<vtkFFDRevolutionControlMesh> tube;
  tube->SetInputData(MakePolyline({ { 1, 0, 0 }, { 1, 0, 1 }, { 1, 0, 2 } }));
  vtkNew<vtkFFDExtrudeFaces> fromTube;
  fromTube->SetInputConnection(tube->GetOutputPort());
  fromTube->AddFaceId(0); // touches the boundary circle at z = 0
  mesh = Run(fromTube, "tube face");
  ok &= CheckControlMesh(mesh, "open tube face extruded", false, 0);
  return ok;
}
}

int TestFFDControlMeshTools(int, char*[])
{
  bool ok = TestPrimitives();
  ok &= TestRevolution();
  ok &= TestSweep();
  ok &= TestExtrusion();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
