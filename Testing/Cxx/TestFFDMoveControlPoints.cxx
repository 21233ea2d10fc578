// SPDX-License-Identifier: BSD-3-Clause
// vtkFFDMoveControlPoints: the chosen control points move by Translation + HandlePosition -
// HandleOrigin, exactly; without falloff nothing else moves (bitwise); with a falloff radius
// every point moves by the displacement times w(d / r), d its distance to the nearest chosen
// point at rest, w(t) = (1 - t^2)^2, checked against a brute-force distance to 1e-12; points
// beyond the radius stay bitwise; w is C1 (value and slope checked at 0 and 1). Connectivity
// and arrays pass through; repeated ids count once; ChosenCenter is their centroid. Bad input:
// an id out of range (named in the error), a NaN translation, handle or radius, a negative
// radius: error, empty output. An empty input is no error. Finally the edit feeds a
// deformation: moving one corner of a cube control mesh moves the bound object.
// The Selection input: point ids, a threshold on a point array, cell ids (their points), an
// inverted selection, each with PointIds added, choose exactly the expected points and give
// bitwise the output of the same points listed in PointIds (NumberOfChosenPoints and
// ChosenCenter too). Bad selections (of rows; with point and cell nodes mixed): named errors.

#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkFFDMoveControlPoints.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"
#include "vtkSelectionSource.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <limits>
#include <set>

namespace
{
using ffdtest::Check;
using ffdtest::Format;

/// A box control mesh with a point array and a cell array to check they pass through.
vtkSmartPointer<vtkPolyData> MakeControl()
{
  auto mesh = ffdtest::MakeBox(3);
  vtkNew<vtkIntArray> pointTag;
  pointTag->SetName("PointTag");
  vtkNew<vtkFloatArray> cellTag;
  cellTag->SetName("CellTag");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    pointTag->InsertNextValue(static_cast<int>(7 * i));
  }
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    cellTag->InsertNextValue(0.5f * static_cast<float>(c));
  }
  mesh->GetPointData()->AddArray(pointTag);
  mesh->GetCellData()->AddArray(cellTag);
  return mesh;
}

bool SameConnectivity(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    vtkIdType na, nb;
    const vtkIdType *ia, *ib;
    a->GetCellPoints(c, na, ia);
    b->GetCellPoints(c, nb, ib);
    if (na != nb || !std::equal(ia, ia + na, ib))
    {
      return false;
    }
  }
  return true;
}

double Distance(const double a[3], const double b[3])
{
  return std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
}

bool TestNoFalloff(vtkPolyData* control)
{
  bool ok = true;
  vtkNew<vtkFFDMoveControlPoints> move;
  move->SetInputData(control);
  move->Update();
  ok &= Check(ffdtest::MaxDistance(move->GetOutput(), control) == 0.0,
    "no chosen points: every point stays (bitwise)");

  const vtkIdType a = 0, b = 17;
  move->AddPointId(a);
  move->AddPointId(b);
  move->AddPointId(a); // repeated: counts once
  move->SetTranslation(0.25, -0.5, 1.0);
  move->SetHandleOrigin(1.0, 2.0, 3.0);
  move->SetHandlePosition(1.5, 2.0, 2.0); // adds (0.5, 0, -1)
  move->Update();
  vtkPolyData* out = move->GetOutput();
  double d[3];
  move->GetDisplacement(d);
  ok &= Check(d[0] == 0.75 && d[1] == -0.5 && d[2] == 0.0,
    "displacement = Translation + HandlePosition - HandleOrigin = (0.75, -0.5, 0)");
  bool exact = true, others = true;
  for (vtkIdType i = 0; i < control->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    control->GetPoint(i, p);
    out->GetPoint(i, q);
    if (i == a || i == b)
    {
      exact = exact && q[0] == p[0] + d[0] && q[1] == p[1] + d[1] && q[2] == p[2] + d[2];
    }
    else
    {
      others = others && q[0] == p[0] && q[1] == p[1] && q[2] == p[2];
    }
  }
  ok &= Check(exact, "chosen points move by the displacement, once each (bitwise)");
  ok &= Check(others, "without falloff no other point moves (bitwise)");
  ok &= Check(SameConnectivity(out, control), "connectivity unchanged");
  vtkDataArray* tag = out->GetPointData()->GetArray("PointTag");
  ok &= Check(tag && tag->GetTuple1(5) == 35.0 && out->GetCellData()->GetArray("CellTag"),
    "point and cell arrays pass through");
  ok &= Check(out->GetPoints()->GetDataType() == VTK_DOUBLE, "output points are double");

  double pa[3], pb[3], center[3];
  control->GetPoint(a, pa);
  control->GetPoint(b, pb);
  move->GetChosenCenter(center);
  ok &= Check(center[0] == 0.5 * (pa[0] + pb[0]) && center[1] == 0.5 * (pa[1] + pb[1]) &&
      center[2] == 0.5 * (pa[2] + pb[2]),
    "ChosenCenter is the centroid of the chosen points at rest (repeats once)");

  // A vtkIdList in, then all removed: back to the rest mesh.
  vtkNew<vtkIdList> ids;
  ids->InsertNextId(3);
  move->SetPointIds(ids);
  ok &= Check(move->GetNumberOfPointIds() == 1 && move->GetPointIds()->GetId(0) == 3,
    "SetPointIds copies the list");
  move->RemoveAllPointIds();
  move->Update();
  ok &= Check(ffdtest::MaxDistance(move->GetOutput(), control) == 0.0,
    "RemoveAllPointIds: every point back at rest");
  return ok;
}

bool TestFalloff(vtkPolyData* control)
{
  bool ok = true;
  const double radius = 1.3;
  const vtkIdType chosen[] = { 0, 9 };
  vtkNew<vtkFFDMoveControlPoints> move;
  move->SetInputData(control);
  for (vtkIdType id : chosen)
  {
    move->AddPointId(id);
  }
  move->SetTranslation(0.3, 0.2, -0.6);
  move->SetFalloffRadius(radius);
  move->Update();
  vtkPolyData* out = move->GetOutput();

  double worst = 0.0;
  vtkIdType inside = 0, outside = 0, partial = 0;
  bool outsideStays = true;
  for (vtkIdType i = 0; i < control->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    control->GetPoint(i, p);
    out->GetPoint(i, q);
    double d = std::numeric_limits<double>::max();
    for (vtkIdType id : chosen)
    {
      double c[3];
      control->GetPoint(id, c);
      d = std::min(d, Distance(p, c));
    }
    const double t = d / radius;
    const double w = t < 1.0 ? (1.0 - t * t) * (1.0 - t * t) : 0.0;
    if (t >= 1.0)
    {
      ++outside;
      outsideStays = outsideStays && q[0] == p[0] && q[1] == p[1] && q[2] == p[2];
      continue;
    }
    ++inside;
    partial += (w > 0.0 && w < 1.0) ? 1 : 0;
    const double expected[3] = { p[0] + 0.3 * w, p[1] + 0.2 * w, p[2] - 0.6 * w };
    worst = std::max(worst, Distance(q, expected));
  }
  ok &= Check(partial >= 4 && outside >= 4,
    "the radius leaves " + std::to_string(partial) + " points partly moved and " +
      std::to_string(outside) + " outside (need 4 each)");
  ok &= Check(worst <= 1e-12,
    "points within the radius move by translation x (1 - t^2)^2 (max error " + Format(worst) + ")");
  ok &= Check(outsideStays, "points beyond the radius stay (bitwise)");

  // The weight is smooth: 1 with zero slope at 0, 0 with zero slope at 1, 0 beyond.
  const double h = 1e-4;
  const double w0 = vtkFFDMoveControlPoints::FalloffWeight(0.0);
  const double slope0 = (vtkFFDMoveControlPoints::FalloffWeight(h) - w0) / h;
  const double w1 = vtkFFDMoveControlPoints::FalloffWeight(1.0);
  const double slope1 = (w1 - vtkFFDMoveControlPoints::FalloffWeight(1.0 - h)) / h;
  ok &= Check(w0 == 1.0 && w1 == 0.0 && vtkFFDMoveControlPoints::FalloffWeight(1.5) == 0.0,
    "w(0) = 1, w(1) = 0, w(1.5) = 0");
  ok &= Check(std::abs(slope0) < 1e-3 && std::abs(slope1) < 1e-3,
    "w has zero slope at 0 and at 1, C1 (one-sided slopes " + Format(slope0) + ", " +
      Format(slope1) + ")");
  double previous = 1.0;
  bool decreasing = true;
  for (int k = 1; k <= 100; ++k)
  {
    const double w = vtkFFDMoveControlPoints::FalloffWeight(k / 100.0);
    decreasing = decreasing && w <= previous;
    previous = w;
  }
  ok &= Check(decreasing, "w decreases from 1 to 0 on [0, 1]");
  return ok;
}

/// A selection of one node: `content` of `field` elements.
vtkSmartPointer<vtkSelectionSource> MakeSelection(int content, int field)
{
  auto source = vtkSmartPointer<vtkSelectionSource>::New();
  source->SetContentType(content);
  source->SetFieldType(field);
  return source;
}

/// The points `selection` (plus PointIds `extra`) chooses must be `expected`, and the output
/// must equal bitwise the one of `expected` listed in PointIds.
bool ChoosesExactly(vtkPolyData* control, vtkAlgorithm* selection, const std::set<vtkIdType>& extra,
  const std::set<vtkIdType>& expected, const std::string& what)
{
  vtkNew<vtkFFDMoveControlPoints> selected, listed;
  selected->SetInputData(control);
  selected->SetSelectionConnection(selection->GetOutputPort());
  for (vtkIdType id : extra)
  {
    selected->AddPointId(id);
  }
  listed->SetInputData(control);
  for (vtkIdType id : expected)
  {
    listed->AddPointId(id);
  }
  for (vtkFFDMoveControlPoints* move : { selected.Get(), listed.Get() })
  {
    move->SetTranslation(0.2, -0.4, 0.3);
    move->SetFalloffRadius(0.8);
    move->Update();
  }
  vtkPolyData* a = selected->GetOutput();
  vtkPolyData* b = listed->GetOutput();
  bool same = a->GetNumberOfPoints() == b->GetNumberOfPoints();
  for (vtkIdType i = 0; same && i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    same = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
  }
  double ca[3], cb[3];
  selected->GetChosenCenter(ca);
  listed->GetChosenCenter(cb);
  const bool centers = ca[0] == cb[0] && ca[1] == cb[1] && ca[2] == cb[2];
  return Check(selected->GetNumberOfChosenPoints() == static_cast<vtkIdType>(expected.size()) &&
      same && centers,
    what + ": " + std::to_string(selected->GetNumberOfChosenPoints()) + " points chosen (" +
      std::to_string(expected.size()) +
      " expected), output and ChosenCenter bitwise those of the same ids in PointIds");
}

bool TestSelection(vtkPolyData* control)
{
  bool ok = true;
  const vtkIdType n = control->GetNumberOfPoints();
  auto ids = MakeSelection(vtkSelectionNode::INDICES, vtkSelectionNode::POINT);
  ids->AddID(-1, 4);
  ids->AddID(-1, 11);
  ok &=
    ChoosesExactly(control, ids, { 4, 20 }, { 4, 11, 20 }, "point ids 4, 11 and PointIds 4, 20");

  // PointTag is 7 i: the threshold [70, 91] picks points 10 to 13.
  auto values = MakeSelection(vtkSelectionNode::THRESHOLDS, vtkSelectionNode::POINT);
  values->SetArrayName("PointTag");
  values->AddThreshold(70.0, 91.0);
  ok &= ChoosesExactly(control, values, {}, { 10, 11, 12, 13 }, "a threshold on PointTag");

  auto cells = MakeSelection(vtkSelectionNode::INDICES, vtkSelectionNode::CELL);
  cells->AddID(-1, 5);
  std::set<vtkIdType> corners;
  vtkNew<vtkIdList> face;
  control->GetCellPoints(5, face);
  for (vtkIdType k = 0; k < face->GetNumberOfIds(); ++k)
  {
    corners.insert(face->GetId(k));
  }
  ok &= ChoosesExactly(control, cells, {}, corners, "cell 5: its corners");

  auto inverse = MakeSelection(vtkSelectionNode::INDICES, vtkSelectionNode::POINT);
  inverse->AddID(-1, 0);
  inverse->SetInverse(1);
  std::set<vtkIdType> allButFirst;
  for (vtkIdType i = 1; i < n; ++i)
  {
    allButFirst.insert(i);
  }
  ok &= ChoosesExactly(control, inverse, {}, allButFirst, "point 0 inverted: every other point");

  auto nothing = MakeSelection(vtkSelectionNode::INDICES, vtkSelectionNode::POINT);
  vtkNew<vtkFFDMoveControlPoints> still;
  still->SetInputData(control);
  still->SetSelectionConnection(nothing->GetOutputPort());
  still->SetTranslation(1.0, 0.0, 0.0);
  still->Update();
  ok &= Check(still->GetNumberOfChosenPoints() == 0 &&
      ffdtest::MaxDistance(still->GetOutput(), control) == 0.0,
    "an empty selection chooses nothing: every point stays (bitwise)");
  return ok;
}

bool ExpectError(vtkFFDMoveControlPoints* move, const std::string& words, const std::string& what)
{
  vtkNew<ffdtest::MessageObserver> messages;
  messages->Watch(move);
  move->Modified();
  move->Update();
  const bool ok = Check(messages->ErrorSays(words) && move->GetOutput()->GetNumberOfPoints() == 0,
    what + ": error naming '" + words + "', empty output");
  if (!ok)
  {
    std::cout << "        errors were: " << messages->Errors << std::endl;
  }
  move->RemoveAllObservers();
  move->GetExecutive()->RemoveAllObservers();
  return ok;
}

bool TestBadInput(vtkPolyData* control)
{
  bool ok = true;
  const vtkIdType n = control->GetNumberOfPoints();
  vtkNew<vtkFFDMoveControlPoints> move;
  move->SetInputData(control);
  move->AddPointId(2);
  move->AddPointId(n);
  move->SetTranslation(0.0, 0.0, 1.0);
  ok &= ExpectError(move, "point id " + std::to_string(n), "an id equal to the point count");
  move->RemoveAllPointIds();
  move->AddPointId(-1);
  ok &= ExpectError(move, "point id -1", "a negative id");
  move->RemoveAllPointIds();
  move->AddPointId(2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  move->SetTranslation(0.0, nan, 1.0);
  ok &= ExpectError(move, "Translation", "a NaN translation");
  move->SetTranslation(0.0, 0.0, 1.0);
  move->SetHandlePosition(std::numeric_limits<double>::infinity(), 0.0, 0.0);
  ok &= ExpectError(move, "HandlePosition", "an infinite handle position");
  move->SetHandlePosition(0.0, 0.0, 0.0);
  move->SetFalloffRadius(-1.0);
  ok &= ExpectError(move, "FalloffRadius", "a negative falloff radius");
  move->SetFalloffRadius(nan);
  ok &= ExpectError(move, "FalloffRadius", "a NaN falloff radius");

  move->SetFalloffRadius(0.0);
  auto rows = MakeSelection(vtkSelectionNode::INDICES, vtkSelectionNode::ROW);
  rows->AddID(-1, 1);
  move->SetSelectionConnection(rows->GetOutputPort());
  ok &= ExpectError(move, "the Selection picks ROW elements (node 0): select points or cells",
    "a selection of rows");
  vtkNew<vtkSelection> mixed;
  for (int field : { vtkSelectionNode::POINT, vtkSelectionNode::CELL })
  {
    vtkNew<vtkSelectionNode> node;
    node->SetContentType(vtkSelectionNode::INDICES);
    node->SetFieldType(field);
    vtkNew<vtkIdTypeArray> list;
    list->InsertNextValue(1);
    node->SetSelectionList(list);
    mixed->AddNode(node);
  }
  move->SetSelectionData(mixed);
  ok &= ExpectError(move, "the Selection: Selection contains mismatched attribute types",
    "a selection of points and cells at once");
  move->SetSelectionConnection(nullptr);
  move->Update();
  ok &= Check(move->GetOutput()->GetNumberOfPoints() == n, "no selection again: a result");

  // Empty input: empty output, no error.
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkFFDMoveControlPoints> emptyMove;
  vtkNew<ffdtest::MessageObserver> messages;
  messages->Watch(emptyMove);
  emptyMove->SetInputData(empty);
  emptyMove->AddPointId(0);
  emptyMove->SetTranslation(1.0, 0.0, 0.0);
  emptyMove->Update();
  ok &= Check(messages->Errors.empty() && emptyMove->GetOutput()->GetNumberOfPoints() == 0,
    "an empty input gives an empty output and no error");
  return ok;
}

bool TestDrivesDeformation()
{
  auto cube = ffdtest::MakeCube();
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.6);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(24);
  vtkNew<vtkFFDControlSurface> surface;
  surface->SetInputData(cube);
  vtkNew<vtkFFDBind> bind;
  bind->SetInputConnection(sphere->GetOutputPort());
  bind->SetSurfaceConnection(surface->GetOutputPort());
  vtkNew<vtkFFDMoveControlPoints> move;
  move->SetInputData(cube);
  move->AddPointId(7); // corner (1, 1, 1)
  move->SetTranslation(0.8, 0.8, 0.8);
  vtkNew<vtkFFDControlSurface> movedSurface;
  movedSurface->SetInputConnection(move->GetOutputPort());
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(movedSurface->GetOutputPort());
  deform->Update();
  vtkPointSet* rest = sphere->GetOutput();
  vtkPointSet* moved = deform->GetOutput();
  double nearMove = 0.0, farMove = 0.0;
  for (vtkIdType i = 0; i < rest->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    rest->GetPoint(i, p);
    moved->GetPoint(i, q);
    const double m = Distance(p, q);
    if (p[0] + p[1] + p[2] > 0.6)
    {
      nearMove = std::max(nearMove, m);
    }
    else if (p[0] + p[1] + p[2] < -0.6)
    {
      farMove = std::max(farMove, m);
    }
  }
  return Check(nearMove > 0.05 && farMove < 0.5 * nearMove,
    "moving corner 7 moves the bound sphere near it (" + Format(nearMove) +
      ") more than twice as much as the far side (" + Format(farMove) + ")");
}
}

int TestFFDMoveControlPoints(int, char*[])
{
  auto control = MakeControl();
  bool ok = true;
  ok &= TestNoFalloff(control);
  ok &= TestFalloff(control);
  ok &= TestSelection(control);
  ok &= TestBadInput(control);
  ok &= TestDrivesDeformation();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
