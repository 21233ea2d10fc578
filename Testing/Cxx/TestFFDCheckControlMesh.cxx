// SPDX-License-Identifier: BSD-3-Clause
// vtkFFDCheckControlMesh finds every fault of a control mesh at once, names the ids, flags them
// in arrays, and passes the mesh through; a valid mesh has no problem. Each faulty mesh below
// has one known fault built in, and the counts, ids and arrays must say exactly that.

#include "FFDTestControlMeshes.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"

#include <limits>

namespace
{
using ffdtest::Check;
using ffdtest::MakePolyData;

struct Expected
{
  bool Valid = true;
  bool Closed = true;
  vtkIdType Euler = 2;
  vtkIdType Boundary = 0, NonManifold = 0, BowTie = 0, Inconsistent = 0, Degenerate = 0,
            NonFinite = 0, Duplicate = 0, Inward = 0;
};

vtkSmartPointer<vtkFFDCheckControlMesh> Run(vtkPolyData* mesh)
{
  auto check = vtkSmartPointer<vtkFFDCheckControlMesh>::New();
  check->SetInputData(mesh);
  check->Update();
  return check;
}

bool Expect(vtkPolyData* mesh, const std::string& name, const Expected& e)
{
  auto check = Run(mesh);
  bool ok = Check(check->GetValid() == e.Valid, name + (e.Valid ? ": valid" : ": not valid"));
  ok &= Check(check->GetClosed() == e.Closed, name + (e.Closed ? ": closed" : ": open"));
  ok &= Check(check->GetEulerCharacteristic() == e.Euler,
    name + ": Euler characteristic " + std::to_string(check->GetEulerCharacteristic()));
  ok &= Check(check->GetNumberOfBoundaryEdges() == e.Boundary &&
      check->GetNumberOfNonManifoldEdges() == e.NonManifold &&
      check->GetNumberOfBowTieVertices() == e.BowTie &&
      check->GetNumberOfInconsistentFaces() == e.Inconsistent &&
      check->GetNumberOfDegenerateFaces() == e.Degenerate &&
      check->GetNumberOfNonFinitePoints() == e.NonFinite &&
      check->GetNumberOfDuplicatePoints() == e.Duplicate &&
      check->GetNumberOfInwardPieces() == e.Inward,
    name + ": the expected counts");
  ok &= Check(check->GetOutput()->GetNumberOfCells() == mesh->GetNumberOfCells() &&
      check->GetOutput()->GetNumberOfPoints() == mesh->GetNumberOfPoints(),
    name + ": the mesh passes through");
  if (!ok)
  {
    std::cout << check->GetReport();
  }
  return ok;
}

double Flag(vtkFFDCheckControlMesh* check, const char* name, vtkIdType id, bool cell)
{
  vtkDataArray* array = cell ? check->GetOutput()->GetCellData()->GetArray(name)
                             : check->GetOutput()->GetPointData()->GetArray(name);
  return array ? array->GetComponent(id, 0) : -1.0;
}

/// The cube with face `face` replaced by `points`.
vtkSmartPointer<vtkPolyData> CubeWith(vtkIdType face, const std::vector<vtkIdType>& points)
{
  auto cube = ffdtest::MakeCube();
  std::vector<std::vector<vtkIdType>> faces;
  for (vtkIdType f = 0; f < cube->GetNumberOfPolys(); ++f)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    cube->GetCellPoints(f, npts, ids);
    faces.emplace_back(ids, ids + npts);
  }
  faces[face] = points;
  std::vector<double> xyz;
  for (vtkIdType i = 0; i < cube->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cube->GetPoint(i, p);
    xyz.insert(xyz.end(), p, p + 3);
  }
  return MakePolyData(xyz, faces);
}
}

int TestFFDCheckControlMesh(int, char*[])
{
  bool ok = true;
  ok &= Expect(ffdtest::MakeCube(), "cube", {});
  ok &= Expect(ffdtest::MakeBox(3), "box 3x3x3", {});
  Expected torus;
  torus.Euler = 0;
  ok &= Expect(ffdtest::MakeQuadTorus(8, 6), "quad torus", torus);

  // One face reversed: flagged, the other five are the majority.
  auto flipped = CubeWith(2, { 4, 5, 1, 0 });
  Expected inconsistent;
  inconsistent.Valid = false;
  inconsistent.Inconsistent = 1;
  ok &= Expect(flipped, "cube with face 2 reversed", inconsistent);
  auto check = Run(flipped);
  ok &= Check(check->GetInconsistentFaces()->GetValue(0) == 2 &&
      Flag(check, "FFDInconsistent", 2, true) == 1 && Flag(check, "FFDInconsistent", 0, true) == 0,
    "cube with face 2 reversed: face 2 named and flagged");

  // Every face reversed: consistent, but inward.
  auto inward = ffdtest::MakeCube();
  inward->BuildCells();
  for (vtkIdType f = 0; f < inward->GetNumberOfCells(); ++f)
  {
    inward->ReverseCell(f);
  }
  Expected inwardPieces;
  inwardPieces.Valid = false;
  inwardPieces.Inward = 1;
  ok &= Expect(inward, "cube turned inside out", inwardPieces);
  ok &= Check(Run(inward)->GetInwardFaces()->GetNumberOfTuples() == 6 &&
      Flag(Run(inward), "FFDInward", 5, true) == 1,
    "cube turned inside out: its 6 faces flagged inward");

  // One face missing: open, a boundary of 4 edges, still valid.
  auto open =
    MakePolyData({ 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1 },
      { { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } });
  Expected cup;
  cup.Closed = false;
  cup.Euler = 1;
  cup.Boundary = 4;
  ok &= Expect(open, "cube without its bottom", cup);
  ok &= Check(
    Flag(Run(open), "FFDBoundary", 0, false) == 1 && Flag(Run(open), "FFDBoundary", 4, false) == 0,
    "cube without its bottom: bottom points flagged as boundary, top ones not");

  // Three triangles on one edge.
  auto fin = MakePolyData({ 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1 },
    { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
  check = Run(fin);
  ok &= Check(!check->GetValid() && check->GetNumberOfNonManifoldEdges() == 1 &&
      check->GetNonManifoldEdges()->GetTypedComponent(0, 0) == 0 &&
      check->GetNonManifoldEdges()->GetTypedComponent(0, 1) == 1 &&
      Flag(check, "FFDNonManifold", 2, true) == 1,
    "three faces on edge (0, 1): named as a point pair and flagged");
  ok &= Check(std::string(check->GetReport()).find("(0, 1)") != std::string::npos &&
      std::string(check->GetReport()).find("non-manifold") != std::string::npos,
    "three faces on edge (0, 1): the report names it");

  // Two triangles sharing only point 0.
  auto bowTie =
    MakePolyData({ 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0 }, { { 0, 1, 2 }, { 0, 3, 4 } });
  check = Run(bowTie);
  ok &= Check(!check->GetValid() && check->GetNumberOfBowTieVertices() == 1 &&
      check->GetBowTieVertices()->GetValue(0) == 0 && Flag(check, "FFDBowTie", 0, false) == 1,
    "two triangles meeting at point 0: a bow tie at 0");

  // Degenerate faces: a repeated point, a zero-area triangle, an id out of range.
  auto degenerate = MakePolyData({ 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0 },
    { { 0, 1, 3 }, { 0, 1, 1, 3 }, { 0, 1, 2 }, { 0, 1, 9 } });
  check = Run(degenerate);
  ok &= Check(!check->GetValid() && check->GetNumberOfDegenerateFaces() == 3 &&
      check->GetDegenerateFaces()->GetValue(0) == 1 &&
      check->GetDegenerateFaces()->GetValue(1) == 2 &&
      check->GetDegenerateFaces()->GetValue(2) == 3 && Flag(check, "FFDDegenerate", 0, true) == 0,
    "repeated point, zero area, id out of range: faces 1, 2, 3 degenerate, face 0 not");

  // A NaN coordinate, and an unshared copy of a point.
  auto nan = ffdtest::MakeCube();
  nan->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 1, 1);
  check = Run(nan);
  ok &= Check(!check->GetValid() && check->GetNumberOfNonFinitePoints() == 1 &&
      check->GetNonFinitePoints()->GetValue(0) == 3 && Flag(check, "FFDNonFinite", 3, false) == 1,
    "NaN at point 3: named and flagged");
  auto copied = CubeWith(5, { 1, 3, 7, 8 });
  copied->GetPoints()->InsertNextPoint(1, -1, 1); // a copy of point 5
  check = Run(copied);
  ok &= Check(!check->GetValid() && check->GetNumberOfDuplicatePoints() == 1 &&
      check->GetDuplicatePoints()->GetValue(0) == 8 && check->GetNumberOfBoundaryEdges() == 4,
    "a face using a copy of point 5: point 8 is a duplicate, 4 boundary edges");

  // No polygons.
  auto nothing = vtkSmartPointer<vtkPolyData>::New();
  nothing->SetPoints(ffdtest::MakeCube()->GetPoints());
  check = Run(nothing);
  ok &= Check(!check->GetValid() && check->GetNumberOfFaces() == 0 &&
      std::string(check->GetReport()).find("no polygons") != std::string::npos,
    "points only: not valid, 'no polygons'");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
