// SPDX-License-Identifier: BSD-3-Clause
// vtkFFDAdaptiveRefine (issue 18: the paper's sampling problem). What is checked, and why:
// 1. The "Show" figures: a 362-point sphere in a twice-refined box (98 control points,
//    Catmull-Clark level 2), the box point in the middle of the +x face pushed out by 15% of
//    the diagonal (a multiresolution bump). The largest distance from the deformation of a
//    fine reference (the sphere split uniformly 1-to-4 four times, 92,162 points; the benchmark
//    uses five) to the refined deformed mesh must be within Tolerance (1e-3 of the diagonal),
//    with at most a third of the points of the first uniform split that gets within it.
// 2. Nothing is refined where the deformation is rigid or absent: the unmoved control mesh
//    and a rotated and translated one give the input's points and cells, at the positions
//    vtkFFDDeform gives, bitwise; under the bump, no input cell is refined whose points and
//    whose neighbours' points do not move at all (and those are most of the sphere).
// 3. The output is a valid mesh: no boundary or non-manifold edge (vtkFeatureEdges) on the
//    closed sphere, no face crossing an edge in the direction of its neighbour (orientation);
//    on an open half-sphere, the output's boundary edges all lie on the input's boundary
//    (rest positions), so no crack was opened.
// 4. New points carry the binding of their rest position: the output taken back to rest with
//    the rest surface and bound by vtkFFDBind gives the same FFDTriangle and, to 1e-9, the same
//    FFDBarycentric and FFDLocal; the point array Linear = x + 2y + 3z (at rest) is exact on
//    the new points (interpolated); every output triangle lies in its InputCell at rest.
// 5. Saved and deformed later: the output written to a binary VTP string and read back,
//    deformed by vtkFFDDeform with the same moved surface, lands on the filter's points.
// 6. Kept between edits: a second bump elsewhere keeps every point of the first (Coarsen
//    off); repeating the first edit binds no point; with Coarsen on the unmoved control mesh
//    gives the input mesh back and the first edit the first output again, bitwise, still
//    without binding a point.
// 7. Cells that pass through: a triangle strip and a tetrahedron touching the bump pass
//    unchanged with a warning naming them, and none of their edges gets a point; a polyline
//    along the equator is refined with the triangles around it, each of its segments an edge
//    of an output triangle (no gap between lines and faces).

#include "FFDTestRefinement.h"
#include "FFDTestUtilities.h"

#include "vtkLine.h"
#include "vtkMath.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkTriangle.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <chrono>
#include <iostream>
#include <limits>

namespace
{
constexpr double Tolerance = 1e-3;
// The fine reference: the sphere split 1-to-4 this many times (92,162 points from 362).
constexpr int ReferenceSplits = 4;
const double XAxis[3] = { 1.0, 0.0, 0.0 };
const double YAxis[3] = { 0.0, 1.0, 0.0 };

double NowMs()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

/// The bound sphere, its control mesh and a refine filter, with the bump amount of section 1.
struct Setup
{
  vtkSmartPointer<vtkPolyData> Object = ffdrefine::MakeSphere(20, 20);
  vtkSmartPointer<vtkPolyData> Control = ffdrefine::MakeTwiceRefinedBox(this->Object);
  ffdrefine::Pipeline Pipe{ this->Object, this->Control, 2 };
  vtkSmartPointer<vtkFFDAdaptiveRefine> Refine = this->Pipe.MakeRefine();
  vtkNew<ffdtest::MessageObserver> Messages;

  Setup() { this->Messages->Watch(this->Refine); }

  vtkSmartPointer<vtkPolyData> Bump(const double direction[3], double amount = 0.15)
  {
    return ffdrefine::Bumped(this->Control, ffdrefine::FarthestAlong(this->Control, direction),
      direction, amount * ffdtest::Diagonal(this->Object));
  }

  /// The refined output for the moved control mesh `moved` (a detached copy).
  vtkSmartPointer<vtkPolyData> Run(vtkPolyData* moved)
  {
    this->Pipe.Moved->SetInputData(moved);
    this->Refine->Update();
    return ffdrefine::Copy(this->Refine->GetOutput());
  }

  /// `deformed` (an output of the refine filter) taken back to rest with the rest surface.
  vtkSmartPointer<vtkPolyData> AtRest(vtkPolyData* deformed)
  {
    vtkNew<vtkFFDDeform> deform;
    deform->SetInputData(deformed);
    deform->SetSurfaceConnection(this->Pipe.Rest->GetOutputPort());
    deform->Update();
    return ffdrefine::Copy(deform->GetOutput());
  }
};

bool SamePoints(vtkPointSet* a, vtkPointSet* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      return false;
    }
  }
  return true;
}

bool SameCells(vtkPolyData* a, vtkPolyData* b)
{
  vtkDataArray* ca = a->GetPolys()->GetConnectivityArray();
  vtkDataArray* cb = b->GetPolys()->GetConnectivityArray();
  if (ca->GetNumberOfTuples() != cb->GetNumberOfTuples() ||
    a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  for (vtkIdType i = 0; i < ca->GetNumberOfTuples(); ++i)
  {
    if (ca->GetComponent(i, 0) != cb->GetComponent(i, 0))
    {
      return false;
    }
  }
  return true;
}

bool TestShow()
{
  auto object = ffdrefine::MakeSphere(20, 20);
  const auto figures = ffdrefine::MeasureBump(object, 2, 0.15, Tolerance, ReferenceSplits, NowMs);
  std::cout << "sphere of " << figures.InputPoints << " points, bump of 0.15 x diagonal, "
            << "Tolerance " << Tolerance << ", reference: split " << ReferenceSplits << " times\n"
            << "  unrefined:          " << figures.InputPoints << " points, distance "
            << ffdtest::Format(figures.UnrefinedDistance) << "\n"
            << "  adaptive:           " << figures.AdaptivePoints << " points, distance "
            << ffdtest::Format(figures.AdaptiveDistance) << " (" << figures.BoundPoints
            << " points bound, " << figures.Milliseconds << " ms)\n"
            << "  uniform (level " << figures.UniformLevel << "): " << figures.UniformPoints
            << " points, distance " << ffdtest::Format(figures.UniformDistance) << "\n"
            << "  adaptive / uniform points: "
            << static_cast<double>(figures.AdaptivePoints) / figures.UniformPoints << std::endl;
  bool ok = ffdtest::Check(figures.UnrefinedDistance > Tolerance,
    "the bump is finer than the sphere (unrefined distance above the tolerance)");
  ok &= ffdtest::Check(
    figures.AdaptiveDistance <= Tolerance, "the refined sphere is within the tolerance");
  ok &=
    ffdtest::Check(figures.UniformLevel > 0 && 3 * figures.AdaptivePoints <= figures.UniformPoints,
      "at most a third of the points of the uniform split within the tolerance");
  return ok;
}

bool TestNothingRefined()
{
  Setup setup;
  bool ok = true;
  // Identity, and a rigid motion of the control mesh.
  vtkNew<vtkTransform> rigid;
  rigid->RotateWXYZ(30.0, 1.0, 2.0, 3.0);
  rigid->Translate(0.3, -0.2, 0.5);
  vtkNew<vtkTransformFilter> move;
  move->SetInputData(setup.Control);
  move->SetTransform(rigid);
  move->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  move->Update();
  auto rotated = ffdrefine::Copy(move->GetOutput());
  for (vtkPolyData* moved : { setup.Control.Get(), rotated.Get() })
  {
    auto refined = setup.Run(moved);
    auto deformed = setup.Pipe.Deform(setup.Object);
    const std::string what = moved == setup.Control ? "identity" : "rigid motion";
    ok &= ffdtest::Check(SamePoints(refined, deformed) && SameCells(refined, setup.Object),
      what + ": nothing refined, vtkFFDDeform's points bitwise");
  }
  // Far from the bump: the cells whose points and neighbours' points stay put (bitwise where the
  // unmoved control mesh puts them).
  setup.Pipe.Moved->SetInputData(setup.Control);
  auto unmoved = setup.Pipe.Deform(setup.Object);
  auto bumped = setup.Run(setup.Bump(XAxis));
  auto deformed = setup.Pipe.Deform(setup.Object);
  const vtkIdType n = setup.Object->GetNumberOfPoints();
  std::vector<char> moves(n, 0), nearMotion(n, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3], q[3];
    unmoved->GetPoint(i, p);
    deformed->GetPoint(i, q);
    moves[i] = p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
  }
  vtkCellArray* polys = setup.Object->GetPolys();
  vtkIdType count;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    const bool any = moves[ids[0]] || moves[ids[1]] || moves[ids[2]];
    for (vtkIdType k = 0; k < count && any; ++k)
    {
      nearMotion[ids[k]] = 1;
    }
  }
  std::vector<vtkIdType> children(setup.Object->GetNumberOfCells(), 0);
  auto* origin = vtkIdTypeArray::SafeDownCast(bumped->GetCellData()->GetArray("InputCell"));
  for (vtkIdType c = 0; c < bumped->GetNumberOfCells(); ++c)
  {
    ++children[origin->GetValue(c)];
  }
  vtkIdType far = 0, farRefined = 0, refined = 0, c = 0;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids); ++c)
  {
    const bool isFar = !nearMotion[ids[0]] && !nearMotion[ids[1]] && !nearMotion[ids[2]];
    far += isFar;
    farRefined += isFar && children[c] != 1;
    refined += children[c] != 1;
  }
  std::cout << "bump: " << refined << " of " << c << " input triangles refined; " << far
            << " far from the bump (no point of theirs or their neighbours moves), " << farRefined
            << " of those refined" << std::endl;
  ok &= ffdtest::Check(refined > 0 && farRefined == 0 && 2 * far > c,
    "far from the bump nothing is refined (and far is most of the sphere)");
  return ok;
}

/// Every output boundary edge lies on an input boundary edge (at rest): no new crack.
bool BoundaryOnInputBoundary(vtkPolyData* output, vtkPolyData* input)
{
  vtkNew<vtkFeatureEdges> inputEdges, outputEdges;
  for (vtkFeatureEdges* edges : { inputEdges.Get(), outputEdges.Get() })
  {
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->NonManifoldEdgesOff();
    edges->BoundaryEdgesOn();
  }
  inputEdges->SetInputData(input);
  outputEdges->SetInputData(output);
  inputEdges->Update();
  outputEdges->Update();
  vtkPolyData* in = inputEdges->GetOutput();
  vtkPolyData* out = outputEdges->GetOutput();
  vtkIdType count;
  const vtkIdType* ids;
  vtkCellArray* lines = out->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(count, ids);)
  {
    double a[3], b[3], middle[3];
    out->GetPoint(ids[0], a);
    out->GetPoint(ids[1], b);
    for (int k = 0; k < 3; ++k)
    {
      middle[k] = 0.5 * (a[k] + b[k]);
    }
    double best = VTK_DOUBLE_MAX;
    vtkIdType inCount;
    const vtkIdType* inIds;
    vtkCellArray* inLines = in->GetLines();
    for (inLines->InitTraversal(); inLines->GetNextCell(inCount, inIds);)
    {
      double p[3], q[3], t, closest[3];
      in->GetPoint(inIds[0], p);
      in->GetPoint(inIds[1], q);
      best = std::min(best, vtkLine::DistanceToLine(middle, p, q, t, closest));
    }
    if (best > 1e-20)
    {
      return false;
    }
  }
  return out->GetNumberOfLines() >= in->GetNumberOfLines();
}

bool TestValidMesh()
{
  Setup setup;
  auto refined = setup.Run(setup.Bump(XAxis));
  const auto counts = ffdrefine::OpenAndNonManifoldEdges(refined);
  bool ok = ffdtest::Check(counts.first == 0 && counts.second == 0,
    "closed sphere: no boundary and no non-manifold edge after refinement (" +
      std::to_string(counts.first) + ", " + std::to_string(counts.second) + ")");
  ok &= ffdtest::Check(
    ffdrefine::OrientationConflicts(refined) == 0, "closed sphere: consistent orientation");
  // An open half-sphere facing the bump: the boundary may be split, not opened.
  vtkNew<vtkSphereSource> half;
  half->SetThetaResolution(20);
  half->SetPhiResolution(20);
  half->SetStartTheta(-90.0);
  half->SetEndTheta(90.0);
  half->SetRadius(1.0);
  half->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  half->Update();
  vtkNew<vtkPolyData> open;
  open->SetPoints(half->GetOutput()->GetPoints());
  open->SetPolys(half->GetOutput()->GetPolys());
  ffdrefine::Pipeline pipe(open, setup.Control, 2);
  pipe.Moved->SetInputData(setup.Bump(XAxis));
  auto refine = pipe.MakeRefine();
  refine->Update();
  auto openRefined = ffdrefine::Copy(refine->GetOutput());
  vtkNew<vtkFFDDeform> back;
  back->SetInputData(openRefined);
  back->SetSurfaceConnection(pipe.Rest->GetOutputPort());
  back->Update();
  const auto openCounts = ffdrefine::OpenAndNonManifoldEdges(openRefined);
  const auto inputCounts = ffdrefine::OpenAndNonManifoldEdges(open);
  std::cout << "half-sphere: " << open->GetNumberOfPoints() << " -> "
            << openRefined->GetNumberOfPoints() << " points, boundary edges " << inputCounts.first
            << " -> " << openCounts.first << std::endl;
  ok &= ffdtest::Check(openRefined->GetNumberOfPoints() > open->GetNumberOfPoints() &&
      openCounts.second == 0 && ffdrefine::OrientationConflicts(openRefined) == 0 &&
      BoundaryOnInputBoundary(vtkPolyData::SafeDownCast(back->GetOutput()), open),
    "half-sphere: refined, no non-manifold edge, consistent, boundary edges on the input's");
  return ok;
}

bool TestBindingOfNewPoints()
{
  Setup setup;
  auto refined = setup.Run(setup.Bump(XAxis));
  auto rest = setup.AtRest(refined);
  vtkNew<vtkPolyData> points;
  points->SetPoints(rest->GetPoints());
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: adaptive refinement needs a facet binding
  bind->SetInputData(points);
  bind->SetSurfaceConnection(setup.Pipe.Rest->GetOutputPort());
  bind->Update();
  vtkPointData* expected = bind->GetOutput()->GetPointData();
  vtkPointData* got = refined->GetPointData();
  const vtkIdType first = setup.Object->GetNumberOfPoints();
  vtkPolyData* surface = setup.Pipe.Rest->GetOutput();
  // The distance from `p` to surface triangle `t`.
  auto distance = [surface](const double p[3], vtkIdType t)
  {
    vtkNew<vtkIdList> ids;
    surface->GetCellPoints(t, ids);
    vtkNew<vtkTriangle> triangle;
    for (int k = 0; k < 3; ++k)
    {
      triangle->GetPoints()->SetPoint(k, surface->GetPoint(ids->GetId(k)));
    }
    double closest[3], pcoords[3], weights[3], distance2;
    int sub;
    triangle->EvaluatePosition(p, closest, sub, pcoords, distance2, weights);
    return std::sqrt(distance2);
  };
  vtkIdType triangleMismatches = 0, ties = 0;
  double worst = 0.0, linearError = 0.0;
  for (vtkIdType i = first; i < refined->GetNumberOfPoints(); ++i)
  {
    const vtkIdType mine = static_cast<vtkIdType>(got->GetArray("FFDTriangle")->GetComponent(i, 0));
    const vtkIdType theirs =
      static_cast<vtkIdType>(expected->GetArray("FFDTriangle")->GetComponent(i, 0));
    if (mine != theirs)
    {
      // Taking the point back to rest rounds it: a tie between two triangles may go either way.
      const bool tie =
        std::abs(distance(rest->GetPoint(i), mine) - distance(rest->GetPoint(i), theirs)) < 1e-12;
      ties += tie;
      triangleMismatches += !tie;
      continue;
    }
    for (const char* name : { "FFDBarycentric", "FFDLocal" })
    {
      for (int c = 0; c < got->GetArray(name)->GetNumberOfComponents(); ++c)
      {
        worst = std::max(worst,
          std::abs(expected->GetArray(name)->GetComponent(i, c) -
            got->GetArray(name)->GetComponent(i, c)));
      }
    }
    double p[3];
    rest->GetPoint(i, p);
    linearError = std::max(linearError,
      std::abs(got->GetArray("Linear")->GetComponent(i, 0) - (p[0] + 2.0 * p[1] + 3.0 * p[2])));
  }
  std::cout << refined->GetNumberOfPoints() - first << " new points: " << triangleMismatches
            << " other triangles (and " << ties
            << " ties between two equally near), largest binding difference "
            << ffdtest::Format(worst) << ", largest Linear error " << ffdtest::Format(linearError)
            << std::endl;
  bool ok =
    ffdtest::Check(refined->GetNumberOfPoints() > first && triangleMismatches == 0 && worst < 1e-9,
      "new points are bound like vtkFFDBind binds their rest positions");
  ok &= ffdtest::Check(linearError < 1e-12, "point arrays are interpolated on new points");
  // Each output triangle lies in its input triangle at rest.
  auto* origin = vtkIdTypeArray::SafeDownCast(refined->GetCellData()->GetArray("InputCell"));
  double outside = 0.0;
  for (vtkIdType c = 0; c < rest->GetNumberOfCells(); ++c)
  {
    vtkNew<vtkIdList> ids, parent;
    rest->GetCellPoints(c, ids);
    setup.Object->GetCellPoints(origin->GetValue(c), parent);
    double a[3], b[3], d[3], normal[3];
    setup.Object->GetPoint(parent->GetId(0), a);
    setup.Object->GetPoint(parent->GetId(1), b);
    setup.Object->GetPoint(parent->GetId(2), d);
    vtkTriangle::ComputeNormal(a, b, d, normal);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3], closest[3], weights[3], distance2;
      int sub;
      double pcoords[3];
      rest->GetPoint(ids->GetId(k), p);
      vtkNew<vtkTriangle> triangle;
      triangle->GetPoints()->SetPoint(0, a);
      triangle->GetPoints()->SetPoint(1, b);
      triangle->GetPoints()->SetPoint(2, d);
      triangle->EvaluatePosition(p, closest, sub, pcoords, distance2, weights);
      outside = std::max(outside, std::sqrt(distance2));
    }
  }
  ok &= ffdtest::Check(outside < 1e-12,
    "every output triangle lies in its InputCell at rest (" + ffdtest::Format(outside) + ")");
  // Saved, read back and deformed by vtkFFDDeform: the same points.
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(refined);
  writer->SetDataModeToBinary();
  writer->WriteToOutputStringOn();
  writer->Write();
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetInputString(writer->GetOutputString());
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(reader->GetOutputPort());
  deform->SetSurfaceConnection(setup.Pipe.Moved->GetOutputPort());
  deform->Update();
  ok &= ffdtest::Check(SamePoints(vtkPointSet::SafeDownCast(deform->GetOutput()), refined),
    "saved and read back, vtkFFDDeform puts every point where the filter did");
  return ok;
}

bool TestKeptBetweenEdits()
{
  Setup setup;
  auto bumpX = setup.Bump(XAxis);
  auto first = setup.Run(bumpX);
  const vtkIdType boundFirst = setup.Refine->GetNumberOfBoundPoints();
  auto second = setup.Run(setup.Bump(YAxis));
  const vtkIdType boundSecond = setup.Refine->GetNumberOfBoundPoints();
  auto again = setup.Run(bumpX);
  std::cout << "edits: +x " << first->GetNumberOfPoints() << " points (" << boundFirst
            << " bound), then +y " << second->GetNumberOfPoints() << " (" << boundSecond
            << "), then +x again " << again->GetNumberOfPoints() << " ("
            << setup.Refine->GetNumberOfBoundPoints() << ")" << std::endl;
  bool ok = ffdtest::Check(second->GetNumberOfPoints() > first->GetNumberOfPoints() &&
      again->GetNumberOfPoints() == second->GetNumberOfPoints() &&
      setup.Refine->GetNumberOfBoundPoints() == boundSecond && boundSecond > boundFirst,
    "refinement is kept between edits; repeating an edit binds nothing");
  setup.Refine->CoarsenOn();
  auto identity = setup.Run(setup.Control);
  auto coarsened = setup.Run(bumpX);
  ok &= ffdtest::Check(identity->GetNumberOfPoints() == setup.Object->GetNumberOfPoints() &&
      SameCells(identity, setup.Object),
    "Coarsen: the unmoved control mesh gives the input mesh back");
  ok &= ffdtest::Check(SamePoints(coarsened, first) && SameCells(coarsened, first) &&
      setup.Refine->GetNumberOfBoundPoints() == boundSecond,
    "Coarsen: the first edit again gives the first output, bitwise, binding nothing");
  return ok;
}

bool TestPassThroughCells()
{
  Setup setup;
  auto object = ffdrefine::Copy(setup.Object);
  // A closed polyline along the ring of points nearest the equator (the sphere has no point at
  // z = 0) and a strip over the triangle facing the bump.
  double ringHeight = std::numeric_limits<double>::max();
  for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
  {
    const double z = object->GetPoint(i)[2];
    ringHeight = std::abs(z) < std::abs(ringHeight) ? z : ringHeight;
  }
  vtkNew<vtkIdList> equator;
  for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
  {
    if (std::abs(object->GetPoint(i)[2] - ringHeight) < 1e-12)
    {
      equator->InsertNextId(i);
    }
  }
  if (!ffdtest::Check(equator->GetNumberOfIds() > 2, "the sphere has a ring of points"))
  {
    return false;
  }
  equator->InsertNextId(equator->GetId(0));
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(equator);
  object->SetLines(lines);
  object->BuildCells(); // the cell ids below count the new lines first
  // The triangle nearest +x and its neighbour across its first edge, as one strip.
  vtkIdType nearest = 0;
  double best = -1.0;
  for (vtkIdType c = 0; c < object->GetNumberOfPolys(); ++c)
  {
    vtkNew<vtkIdList> ids;
    object->GetCellPoints(object->GetNumberOfLines() + c, ids);
    double sum = 0.0;
    for (vtkIdType k = 0; k < 3; ++k)
    {
      sum += object->GetPoint(ids->GetId(k))[0];
    }
    if (sum > best)
    {
      best = sum;
      nearest = c;
    }
  }
  vtkNew<vtkIdList> corners;
  object->GetCellPoints(object->GetNumberOfLines() + nearest, corners);
  const vtkIdType strip[3] = { corners->GetId(0), corners->GetId(1), corners->GetId(2) };
  vtkNew<vtkCellArray> strips;
  strips->InsertNextCell(3, strip);
  object->SetStrips(strips);
  object->BuildCells();
  object->GetCellData()->Initialize();
  ffdrefine::Pipeline pipe(object, setup.Control, 2);
  pipe.Moved->SetInputData(setup.Bump(XAxis));
  auto refine = pipe.MakeRefine();
  vtkNew<ffdtest::MessageObserver> messages;
  messages->Watch(refine);
  refine->Update();
  auto refined = ffdrefine::Copy(refine->GetOutput());
  bool ok = ffdtest::Check(messages->Warnings.find("1 vtkTriangleStrip") != std::string::npos,
    "the warning names the triangle strip: " + messages->Warnings);
  ok &= ffdtest::Check(refined->GetNumberOfStrips() == 1 &&
      refined->GetStrips()->GetConnectivityArray()->GetNumberOfTuples() == 3,
    "the strip passes through unchanged");
  // The edges of the strip are edges of output triangles: no point was put on them.
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  vtkIdType count;
  const vtkIdType* ids;
  vtkCellArray* polys = refined->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    for (vtkIdType k = 0; k < count; ++k)
    {
      edges.insert(
        { std::min(ids[k], ids[(k + 1) % count]), std::max(ids[k], ids[(k + 1) % count]) });
    }
  }
  bool stripEdgesWhole = true;
  for (int k = 0; k < 3; ++k)
  {
    stripEdgesWhole &= edges.count({ std::min(strip[k], strip[(k + 1) % 3]),
                         std::max(strip[k], strip[(k + 1) % 3]) }) > 0;
  }
  ok &= ffdtest::Check(stripEdgesWhole, "the strip's edges are left whole");
  vtkCellArray* outLines = refined->GetLines();
  bool lineOnFaces = true;
  vtkIdType linePoints = 0;
  for (outLines->InitTraversal(); outLines->GetNextCell(count, ids);)
  {
    linePoints = count;
    for (vtkIdType k = 0; k + 1 < count; ++k)
    {
      lineOnFaces &=
        edges.count({ std::min(ids[k], ids[k + 1]), std::max(ids[k], ids[k + 1]) }) > 0;
    }
  }
  std::cout << "equator polyline: " << equator->GetNumberOfIds() << " -> " << linePoints
            << " points" << std::endl;
  ok &= ffdtest::Check(linePoints > equator->GetNumberOfIds() && lineOnFaces,
    "the polyline is refined with the triangles, each segment an edge of one of them");

  // An unstructured grid: the sphere's triangles and a tetrahedron on four points near +x.
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(setup.Object->GetPoints());
  grid->Allocate(setup.Object->GetNumberOfCells() + 1);
  for (vtkIdType c = 0; c < setup.Object->GetNumberOfCells(); ++c)
  {
    vtkNew<vtkIdList> cellIds;
    setup.Object->GetCellPoints(c, cellIds);
    grid->InsertNextCell(VTK_TRIANGLE, cellIds);
  }
  const vtkIdType tetra[4] = { corners->GetId(0), corners->GetId(1), corners->GetId(2), 0 };
  grid->InsertNextCell(VTK_TETRA, 4, tetra);
  ffdrefine::Pipeline gridPipe(grid, setup.Control, 2);
  gridPipe.Moved->SetInputData(setup.Bump(XAxis));
  auto gridRefine = gridPipe.MakeRefine();
  messages->Clear();
  messages->Watch(gridRefine);
  gridRefine->Update();
  auto* gridOut = vtkUnstructuredGrid::SafeDownCast(gridRefine->GetOutput());
  vtkIdType tetras = 0;
  for (vtkIdType c = 0; c < gridOut->GetNumberOfCells(); ++c)
  {
    tetras += gridOut->GetCellType(c) == VTK_TETRA;
  }
  ok &= ffdtest::Check(messages->Warnings.find("1 vtkTetra") != std::string::npos && tetras == 1 &&
      gridOut->GetNumberOfPoints() > grid->GetNumberOfPoints() && messages->Errors.empty(),
    "unstructured grid: triangles refined, the tetrahedron passes with a warning: " +
      messages->Warnings);
  return ok;
}
}

/// A blended binding: new points are bound blended too, with the object's anchors and width.
bool TestBlendedObject()
{
  Setup setup;
  setup.Pipe.Bind->SetBindingModeToBlended();
  setup.Pipe.Bind->SetMaximumAnchors(12);
  setup.Pipe.Bind->SetBlendWidth(1.5);
  auto refined = setup.Run(setup.Bump(XAxis));
  const vtkIdType first = setup.Object->GetNumberOfPoints();
  vtkDataArray* anchors = refined->GetPointData()->GetArray("FFDBlendTriangle");
  bool ok = ffdtest::Check(refined->GetNumberOfPoints() > first && anchors &&
      anchors->GetNumberOfComponents() == 12 && !refined->GetPointData()->GetArray("FFDTriangle"),
    "blended: refined, the output keeps a blended binding of 12 anchors");
  if (!ok)
  {
    return false;
  }
  // The new points' rest positions bound afresh, blended (width 1.5, 12 anchors) and nearest,
  // and deformed: the refined points are where the blended binding puts them.
  auto rest = setup.AtRest(refined);
  double differences[2] = { 0.0, 0.0 };
  for (int blended = 0; blended < 2; ++blended)
  {
    vtkNew<vtkPolyData> points;
    points->SetPoints(rest->GetPoints());
    vtkNew<vtkFFDBind> bind;
    bind->SetBindingModeToNearest(); // the paper's rule: adaptive refinement needs a facet binding
    bind->SetInputData(points);
    bind->SetSurfaceConnection(setup.Pipe.Rest->GetOutputPort());
    if (blended)
    {
      bind->SetBindingModeToBlended();
      bind->SetMaximumAnchors(12);
      bind->SetBlendWidth(1.5);
    }
    vtkNew<vtkFFDDeform> deform;
    deform->SetInputConnection(bind->GetOutputPort());
    deform->SetSurfaceConnection(setup.Pipe.Moved->GetOutputPort());
    deform->Update();
    vtkPointSet* expected = vtkPointSet::SafeDownCast(deform->GetOutput());
    for (vtkIdType i = first; i < refined->GetNumberOfPoints(); ++i)
    {
      differences[blended] = std::max(differences[blended],
        std::sqrt(vtkMath::Distance2BetweenPoints(expected->GetPoint(i), refined->GetPoint(i))));
    }
  }
  const double diagonal = ffdtest::Diagonal(setup.Object);
  std::cout << "blended: " << refined->GetNumberOfPoints() - first
            << " new points, largest distance to a fresh blended binding "
            << ffdtest::Format(differences[1] / diagonal) << ", to a nearest one "
            << ffdtest::Format(differences[0] / diagonal) << " (x diagonal)" << std::endl;
  ok &= ffdtest::Check(differences[1] <= 1e-9 * diagonal && differences[0] > 1e-6 * diagonal,
    "blended: new points are bound blended, with the object's anchors and width");
  return ok;
}

int TestFFDAdaptiveRefine(int, char*[])
{
  bool ok = TestShow();
  ok &= TestNothingRefined();
  ok &= TestValidMesh();
  ok &= TestBindingOfNewPoints();
  ok &= TestKeptBetweenEdits();
  ok &= TestPassThroughCells();
  ok &= TestBlendedObject();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
