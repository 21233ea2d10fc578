// SPDX-License-Identifier: BSD-3-Clause
// Blended binding with limit anchors (issue 20, the blended mode): with Limit on, Loop and
// Catmull-Clark, the blended binding's anchors are exact limit points.
// - The binding is the blended limit one (FFDBlendLimitPatch, FFDBlendLimitParameter,
//   FFDBlendLimitLocal, FFDBlendLimitWeight: 56 bytes an anchor, no FFDBlendTriangle).
// - Identity (1e-9 of the diagonal) and rigid motion (1e-7, also 1000 diagonals from the
//   origin) on control meshes with extraordinary vertices: the icosahedron (valence 5, closed),
//   the box without its top (valence 3, open), a pentagonal prism (pentagons: Catmull-Clark
//   n-gons of 5 ptex faces, Loop fans).
// - Continuity (Cxx.TestFFDBlendedLimit.SharedData, skipped without spot): the tear measure of
//   TestFFDBlendedBinding (FFDTestTears.h) with Limit on, Loop level 3: the largest stretch at L0,
//   L1, L2 within 10 % of the facet anchors' (Limit off), and its growth from L0 to L2 within 5 %
//   of theirs; near the pentagons of the prism, where the ptex maps of n-gons and fans meet,
//   within 1.25x of facet anchors' at L1 and L3.
// - The segment of issue 20 (TestFFDLimitBinding), blended: largest |p''|, turns and kinks
//   (runs of samples with |p''| > 5) for limit and facet anchors, printed. The blend's own kinks
//   (weights, chord feet) dominate the largest |p''| for both; the assertions are what was
//   measured: limit anchors no worse (1.25x) at the default BlendWidth and with no more kinks,
//   and at BlendWidth 0.05 at most half the facet anchors' kinks and a smooth bend between them
//   where facet anchors are piecewise straight.
// - FFDInfluence of a blended limit binding: over all control points the influences sum to 1.

#include "FFDTestSegment.h"
#include "FFDTestTears.h"
#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkTesting.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

namespace
{
using ffdtest::Check;
using ffdtest::Format;

using ffdsegment::Top;

using ffdtest::Transformed;

/// `object` bound blended to `control`'s surface and deformed with `moved`'s.
vtkSmartPointer<vtkPointSet> Blended(vtkPolyData* control, vtkPolyData* moved, vtkPointSet* object,
  int scheme, bool limit, int level, vtkSmartPointer<vtkPointSet>* bound = nullptr,
  double width = -1.0)
{
  const ffdtest::Setting setting{ scheme, limit };
  auto rest = ffdtest::MakeSurface(control, setting, level);
  auto after = ffdtest::MakeSurface(moved, setting, level);
  vtkNew<vtkFFDBind> bind;
  bind->SetInputData(object);
  bind->SetSurfaceConnection(rest->GetOutputPort());
  bind->SetBindingModeToBlended();
  if (width >= 0.0)
  {
    bind->SetBlendWidth(width);
  }
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(after->GetOutputPort());
  deform->Update();
  if (bound)
  {
    *bound = bind->GetOutput();
  }
  return deform->GetOutput();
}

/// The box of 3 x 3 quads a side without its top face: open, valence 3 at its corners.
vtkSmartPointer<vtkPolyData> OpenBox()
{
  auto box = ffdtest::MakeBox(3, Top);
  vtkNew<vtkCellArray> kept;
  for (vtkIdType c = 0; c < box->GetNumberOfCells(); ++c)
  {
    double z = 0.0, p[3];
    vtkIdType npts;
    const vtkIdType* ids;
    box->GetCellPoints(c, npts, ids);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      box->GetPoint(ids[k], p);
      z += p[2] / npts;
    }
    if (z < Top - 1e-9)
    {
      kept->InsertNextCell(npts, ids);
    }
  }
  box->SetPolys(kept);
  return box;
}

/// A closed pentagonal prism: two pentagons and five quads.
vtkSmartPointer<vtkPolyData> PentagonalPrism()
{
  std::vector<double> xyz;
  for (int level = 0; level < 2; ++level)
  {
    for (int k = 0; k < 5; ++k)
    {
      const double angle = 2.0 * vtkMath::Pi() * k / 5.0;
      xyz.insert(xyz.end(), { 1.2 * std::cos(angle), 1.2 * std::sin(angle), level ? 1.0 : -1.0 });
    }
  }
  std::vector<std::vector<vtkIdType>> faces = { { 4, 3, 2, 1, 0 }, { 5, 6, 7, 8, 9 } };
  for (vtkIdType k = 0; k < 5; ++k)
  {
    faces.push_back({ k, (k + 1) % 5, 5 + (k + 1) % 5, 5 + k });
  }
  return ffdtest::MakePolyData(xyz, faces);
}

/// Bytes a point of the binding's FFD point arrays, and whether they are the limit ones.
int BindingBytes(vtkPointSet* bound, bool& limitArrays)
{
  vtkPointData* pd = bound->GetPointData();
  limitArrays = pd->GetArray("FFDBlendLimitPatch") && pd->GetArray("FFDBlendLimitParameter") &&
    pd->GetArray("FFDBlendLimitLocal") && pd->GetArray("FFDBlendLimitWeight") &&
    !pd->GetArray("FFDBlendTriangle") && !pd->GetArray("FFDLimitPatch") &&
    bound->GetFieldData()->GetAbstractArray("FFDLimitSignature");
  int bytes = 0;
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (array && array->GetName() && std::string(array->GetName()).rfind("FFD", 0) == 0)
    {
      bytes += array->GetNumberOfComponents() * array->GetDataTypeSize();
    }
  }
  return bytes;
}

bool TestIdentityAndRigid()
{
  struct Mesh
  {
    const char* Name;
    vtkSmartPointer<vtkPolyData> Control;
  };
  const Mesh meshes[] = { { "icosahedron", ffdtest::MakeIcosahedron() }, { "open box", OpenBox() },
    { "pentagonal prism", PentagonalPrism() } };
  vtkNew<vtkTransform> motion;
  motion->Translate(3.0, -1.0, 2.0);
  motion->RotateWXYZ(37.0, 1.0, 2.0, 3.0);
  bool ok = true;
  for (const Mesh& mesh : meshes)
  {
    auto object = ffdtest::MakePointShells({ 0.2, 0.5, 0.9, 1.3, 4.0 }, 200, 1.0);
    const double diagonal = ffdtest::Diagonal(object);
    vtkNew<vtkTransform> far;
    far->Translate(1000.0 * diagonal, -700.0 * diagonal, 400.0 * diagonal);
    far->RotateWXYZ(-61.0, 3.0, -1.0, 2.0);
    for (int scheme : { vtkFFDControlSurface::LOOP, vtkFFDControlSurface::CATMULL_CLARK })
    {
      const ffdtest::Setting setting{ scheme, true };
      const std::string name = std::string(mesh.Name) + " " + setting.Name() + ", blended";
      vtkSmartPointer<vtkPointSet> bound;
      const double identity =
        ffdtest::MaxDistance(
          object, Blended(mesh.Control, mesh.Control, object, scheme, true, 2, &bound)) /
        diagonal;
      bool limitArrays = false;
      const int bytes = BindingBytes(bound, limitArrays);
      vtkNew<vtkFFDBind> defaults;
      ok &= Check(limitArrays && bytes == 56 * defaults->GetMaximumAnchors(),
        name + ": limit anchors, " + std::to_string(bytes / defaults->GetMaximumAnchors()) +
          " bytes an anchor");
      double rigid[2];
      vtkTransform* motions[2] = { motion, far };
      for (int m = 0; m < 2; ++m)
      {
        const vtkSmartPointer<vtkPointSet> moved = Transformed(mesh.Control, motions[m]);
        rigid[m] =
          ffdtest::MaxDistance(Transformed(object, motions[m]),
            Blended(mesh.Control, vtkPolyData::SafeDownCast(moved), object, scheme, true, 2)) /
          diagonal;
      }
      ok &= Check(identity < 1e-9, name + ": identity error / diagonal " + Format(identity));
      ok &= Check(rigid[0] < 1e-7 && rigid[1] < 1e-7,
        name + ": rigid-motion error / diagonal " + Format(rigid[0]) + ", " + Format(rigid[1]) +
          " 1000 diagonals from the origin");
    }
  }
  return ok;
}

/// FFDInfluence of a blended limit binding: the weight of each control point in the blend of the
/// point's limit anchors; over all control points they sum to 1 (subdivision is affine).
bool TestInfluence()
{
  auto control = PentagonalPrism();
  auto object = ffdtest::MakePointShells({ 0.4, 0.9, 1.5 }, 100, 1.0);
  auto surface =
    ffdtest::MakeSurface(control, ffdtest::Setting{ vtkFFDControlSurface::CATMULL_CLARK, true }, 2);
  vtkNew<vtkFFDBind> bind;
  bind->SetInputData(object);
  bind->SetSurfaceConnection(surface->GetOutputPort());
  bind->SetBindingModeToBlended();
  std::vector<double> sum(object->GetNumberOfPoints(), 0.0);
  double lowest = 0.0;
  for (vtkIdType k = 0; k < control->GetNumberOfPoints(); ++k)
  {
    bind->SetInfluenceControlPoint(k);
    bind->Update();
    vtkDataArray* influence = bind->GetOutput()->GetPointData()->GetArray("FFDInfluence");
    if (!influence || influence->GetNumberOfTuples() != object->GetNumberOfPoints())
    {
      return Check(false,
        "blended limit binding: FFDInfluence of control point " + std::to_string(k) +
          " covers every point");
    }
    for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
    {
      sum[i] += influence->GetComponent(i, 0);
      lowest = std::min(lowest, influence->GetComponent(i, 0));
    }
  }
  double worst = 0.0;
  for (double total : sum)
  {
    worst = std::max(worst, std::abs(total - 1.0));
  }
  return Check(worst < 1e-12 && bind->GetNumberOfBindings() == 1,
    "blended limit binding: the influences of the " + std::to_string(control->GetNumberOfPoints()) +
      " control points sum to 1 within " + Format(worst) + " (lowest " + Format(lowest) +
      "), from one binding");
}

/// The tear measure on spot with limit anchors beside facet anchors; VTK_SKIP_RETURN_CODE when
/// spot is absent.
int TearCases()
{
  auto object = ffdtears::LoadSpot(SUBDIVFFD_DATA_DIR);
  if (!object)
  {
    return VTK_SKIP_RETURN_CODE;
  }
  const std::string name = "spot";
  auto control = ffdtears::MakeBox(object);
  auto moved = ffdtears::IssueEdit(control, ffdtears::Diagonal(object));
  const ffdtest::Setting facetSetting{ vtkFFDControlSurface::LOOP, false };
  const ffdtest::Setting limitSetting{ vtkFFDControlSurface::LOOP, true };
  // Facet anchors (Limit off) and limit anchors: the surfaces' outputs, kept.
  vtkSmartPointer<vtkPolyData> rest[2], after[2];
  for (int k = 0; k < 2; ++k)
  {
    const ffdtest::Setting& setting = k ? limitSetting : facetSetting;
    rest[k] = vtkSmartPointer<vtkPolyData>::New();
    rest[k]->ShallowCopy(ffdtest::MakeSurface(control, setting, 3)->GetOutput());
    after[k] = vtkSmartPointer<vtkPolyData>::New();
    after[k]->ShallowCopy(ffdtest::MakeSurface(moved, setting, 3)->GetOutput());
  }
  std::cout << name << " in a box of " << control->GetNumberOfPoints()
            << " control points, Loop level 3, blended, the study's edit" << std::endl;
  vtkNew<vtkFFDBind> defaults;
  ffdtears::Figures figures[2][3];
  for (int level = 0; level < 3; ++level)
  {
    auto refined = ffdtears::Refined(object, level);
    for (int k = 0; k < 2; ++k)
    {
      figures[k][level] = ffdtears::Measure(refined, rest[k], after[k], vtkFFDBind::BLENDED,
        defaults->GetBlendWidth(), defaults->GetMaximumAnchors());
      std::cout << "  L" << level << " (" << refined->GetNumberOfPoints() << " points) "
                << (k ? "limit anchors" : "facet anchors") << ": max stretch "
                << figures[k][level].MaxStretch << ", 99.9th percentile "
                << figures[k][level].P999Stretch << ", " << figures[k][level].BytesPerPoint
                << " bytes per point; bind " << figures[k][level].BindMs << " ms, update "
                << figures[k][level].UpdateMs << " ms (informative, not checked)" << std::endl;
    }
  }
  bool ok = true;
  for (int level = 0; level < 3; ++level)
  {
    ok &= Check(figures[1][level].MaxStretch <= 1.1 * figures[0][level].MaxStretch,
      "L" + std::to_string(level) + ": largest stretch with limit anchors " +
        Format(figures[1][level].MaxStretch) + " within 10 % of facet anchors' " +
        Format(figures[0][level].MaxStretch));
  }
  const double growth[2] = { figures[0][2].MaxStretch / figures[0][0].MaxStretch,
    figures[1][2].MaxStretch / figures[1][0].MaxStretch };
  ok &= Check(growth[1] <= 1.05 * growth[0] && growth[1] <= 1.3,
    "limit anchors tear no more than facet anchors: largest stretch grows " + Format(growth[1]) +
      "x from L0 to L2 (facet anchors " + Format(growth[0]) + "x; at most 5 % more, and 1.3x)");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

/// Where the anchors' ptex maps meet: a sphere near the pentagons of the prism, the top pentagon
/// twisted and one corner raised; the largest edge stretch at L1 and L3 (the sphere split 1-to-4
/// once and three times) with limit anchors against facet anchors (Limit off), Loop (pentagons
/// as fans) and Catmull-Clark (pentagons as 5 ptex quads). Both grow with refinement here (the
/// blend's own steep transitions near the raised corner, measured about 2x from L1 to L3 for
/// either kind of anchor), so the check is the comparison: a wrong ptex map would tear the limit
/// anchors alone.
bool TestPentagonContinuity()
{
  auto prism = PentagonalPrism();
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(prism);
  for (vtkIdType i = 5; i < 10; ++i)
  {
    double p[3];
    moved->GetPoint(i, p);
    const double angle = vtkMath::RadiansFromDegrees(25.0);
    const double x = std::cos(angle) * p[0] - std::sin(angle) * p[1];
    const double y = std::sin(angle) * p[0] + std::cos(angle) * p[1];
    moved->GetPoints()->SetPoint(i, x, y, p[2] + (i == 5 ? 0.3 : 0.0));
  }
  vtkNew<vtkSphereSource> source;
  source->SetRadius(0.75);
  source->SetCenter(0.1, 0.0, 0.1);
  source->SetThetaResolution(24);
  source->SetPhiResolution(24);
  source->Update();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source->GetOutputPort());
  triangles->Update();
  vtkPolyData* sphere = triangles->GetOutput();
  bool ok = true;
  vtkNew<vtkFFDBind> defaults;
  for (int scheme : { vtkFFDControlSurface::LOOP, vtkFFDControlSurface::CATMULL_CLARK })
  {
    double largest[2][2]; // [facet, limit][L1, L3]
    for (int k = 0; k < 2; ++k)
    {
      const ffdtest::Setting setting{ scheme, k == 1 };
      auto rest = vtkSmartPointer<vtkPolyData>::New();
      rest->ShallowCopy(ffdtest::MakeSurface(prism, setting, 2)->GetOutput());
      auto after = vtkSmartPointer<vtkPolyData>::New();
      after->ShallowCopy(ffdtest::MakeSurface(moved, setting, 2)->GetOutput());
      for (int level = 0; level < 2; ++level)
      {
        largest[k][level] = ffdtears::Measure(ffdtears::Refined(sphere, 1 + 2 * level), rest, after,
          vtkFFDBind::BLENDED, defaults->GetBlendWidth(), defaults->GetMaximumAnchors())
                              .MaxStretch;
      }
    }
    const std::string name = ffdtest::Setting{ scheme, true }.Name();
    std::cout << "  pentagonal prism " << name
              << " level 2, blended: largest stretch facet anchors " << largest[0][0] << " (L1), "
              << largest[0][1] << " (L3); limit anchors " << largest[1][0] << ", " << largest[1][1]
              << std::endl;
    ok &= Check(largest[1][0] <= 1.25 * largest[0][0] && largest[1][1] <= 1.25 * largest[0][1],
      "pentagonal prism " + name + ": largest stretch with limit anchors " + Format(largest[1][0]) +
        " (L1), " + Format(largest[1][1]) + " (L3), within 1.25x of facet anchors' " +
        Format(largest[0][0]) + ", " + Format(largest[0][1]));
  }
  return ok;
}

using ffdsegment::Bent;
using ffdsegment::Measure;
using ffdsegment::Segment;
using ffdsegment::Smoothness;

bool TestSegment()
{
  auto box = ffdtest::MakeBox(4, Top);
  auto bent = Bent(box);
  auto print = [](const char* name, const Smoothness& s, const Smoothness& fine)
  {
    std::cout << "  " << name << ": largest |p''| " << s.SecondDifference << " (x"
              << fine.SecondDifference / s.SecondDifference
              << " at 4x finer sampling), largest turn " << s.LargestTurn << " deg, median turn "
              << s.MedianTurn << " deg (ratio " << s.LargestTurn / s.MedianTurn
              << "); |p''| median " << s.MedianSecondDifference << ", 90th percentile "
              << s.P90SecondDifference << ", " << s.Kinks << " kinks (runs of |p''| > "
              << ffdsegment::KinkLevel << "; " << fine.Kinks << " at 4x finer sampling)\n";
  };
  // The default BlendWidth (2), and a narrow one (0.05) where the anchors come from the top's
  // sheet alone, so that the anchors' own kinks are not hidden by the blend's.
  vtkNew<vtkFFDBind> defaults;
  const double widths[2] = { defaults->GetBlendWidth(), 0.05 };
  Smoothness limit[2][2], facet[2][2];
  const int samples[2] = { 4000, 16000 };
  for (int w = 0; w < 2; ++w)
  {
    for (int r = 0; r < 2; ++r)
    {
      auto segment = Segment(samples[r]);
      const double spacing = ffdsegment::Spacing(samples[r]);
      limit[w][r] = Measure(Blended(box, bent, segment, vtkFFDControlSurface::CATMULL_CLARK, true,
                              3, nullptr, widths[w]),
        spacing);
      facet[w][r] = Measure(Blended(box, bent, segment, vtkFFDControlSurface::CATMULL_CLARK, false,
                              3, nullptr, widths[w]),
        spacing);
    }
    std::cout << "Segment of issue 20 (4,000 and 16,000 samples, Catmull-Clark level 3), blended, "
              << "BlendWidth " << widths[w] << ":\n";
    print("limit anchors", limit[w][0], limit[w][1]);
    print("facet anchors (Limit off)", facet[w][0], facet[w][1]);
  }
  // Measured: the blend's own kinks (its weights and the chord feet, the same for both kinds of
  // anchor) set the largest |p''| and turn: limit anchors do not lower them, they remove the
  // level's facet kinks between them.
  bool ok = Check(limit[0][0].SecondDifference <= 1.25 * facet[0][0].SecondDifference,
    "BlendWidth 2: largest |p''| with limit anchors " + Format(limit[0][0].SecondDifference) +
      " within 1.25x facet anchors' " + Format(facet[0][0].SecondDifference));
  ok &= Check(limit[0][0].Kinks <= facet[0][0].Kinks,
    "BlendWidth 2: " + std::to_string(limit[0][0].Kinks) + " kinks with limit anchors, " +
      std::to_string(facet[0][0].Kinks) + " with facet anchors");
  ok &= Check(2 * limit[1][0].Kinks <= facet[1][0].Kinks,
    "BlendWidth 0.05: " + std::to_string(limit[1][0].Kinks) +
      " kinks with limit anchors, at most half the facet anchors' " +
      std::to_string(facet[1][0].Kinks));
  ok &= Check(limit[1][0].MedianSecondDifference >= 0.3 &&
      limit[1][0].MedianSecondDifference <= 1.2 && facet[1][0].MedianSecondDifference < 1e-3,
    "BlendWidth 0.05: between kinks limit anchors bend smoothly (median |p''| " +
      Format(limit[1][0].MedianSecondDifference) + ", 0.3 to 1.2), facet anchors are straight (" +
      Format(facet[1][0].MedianSecondDifference) + ")");
  return ok;
}
}

int TestFFDBlendedLimit(int argc, char* argv[])
{
  if (ffdtest::SharedDataCases(argc, argv))
  {
    return TearCases();
  }
  bool ok = TestIdentityAndRigid();
  ok &= TestSegment();
  ok &= TestPentagonContinuity();
  ok &= TestInfluence();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
