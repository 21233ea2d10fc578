// SPDX-License-Identifier: BSD-3-Clause
// vtkFFDBind's volume mode (issue 26): the loose-cage binding. For every scheme (Loop and
// Catmull-Clark also with Limit), on a box cage around point shells: identity within 1e-9 of the
// diagonal, a rigid motion within 1e-7 (near the origin and 1e6 away); on the bent segment of
// issue 20 (sampled at 4,000 and 16,000 points) the largest |p''| stays bounded and does not grow
// with finer sampling, where the nearest binding's kinks do; a saved and read binding deforms
// bit for bit like the original; an open control mesh is bound by the nearest rule with a
// warning; tampered grid arrays are refused by name with an empty output.

#include "FFDTestSegment.h"
#include "FFDTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFFDBind.h"
#include "vtkFFDBindingKind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkFFDFreeFormDeformation.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
using ffdtest::Check;

/// `object` bound in volume mode to `surface`, and a deform of it on port 1 `moved`.
struct VolumePipeline
{
  vtkNew<vtkFFDBind> Bind;
  vtkNew<vtkFFDDeform> Deform;

  VolumePipeline(vtkPointSet* object, vtkAlgorithm* surface, vtkAlgorithm* moved)
  {
    this->Bind->SetInputData(object);
    this->Bind->SetSurfaceConnection(surface->GetOutputPort());
    this->Bind->SetBindingModeToVolume();
    // Exactness, files and errors do not depend on the grid's resolution: a coarse grid keeps
    // the test short under the sanitizers. The smoothness case sets the default back.
    this->Bind->SetVolumeResolution(16);
    this->Deform->SetInputConnection(this->Bind->GetOutputPort());
    this->Deform->SetSurfaceConnection(moved->GetOutputPort());
  }
};

vtkSmartPointer<vtkPolyData> Moved(vtkPolyData* control, vtkTransform* motion)
{
  return vtkPolyData::SafeDownCast(ffdtest::Transformed(control, motion));
}

bool TestExactness(const ffdtest::Setting& setting)
{
  const std::string what = setting.Name();
  bool ok = true;
  for (const double offset : { 0.0, 1e6 })
  {
    vtkNew<vtkTransform> shift;
    shift->Translate(offset, -offset, offset);
    auto control = Moved(ffdtest::MakeBox(3), shift);
    auto object = ffdtest::Transformed(ffdtest::MakePointShells({ 0.3, 0.7 }, 80, 1.0), shift);
    auto surface = ffdtest::MakeSurface(control, setting, 2);
    vtkNew<vtkTransform> motion;
    motion->Translate(0.3, -0.2, 0.5);
    motion->RotateWXYZ(35.0, 1.0, 2.0, 0.5);
    auto movedControl = Moved(control, motion);
    auto moved = ffdtest::MakeSurface(movedControl, setting, 2);
    VolumePipeline pipeline(object, surface, surface);
    pipeline.Deform->Update();
    const double diagonal = ffdtest::Diagonal(object);
    const double identity = ffdtest::MaxDistance(pipeline.Deform->GetOutput(), object) / diagonal;
    ok &= Check(identity <= 1e-9,
      what + " offset " + ffdtest::Format(offset) + ": identity " + ffdtest::Format(identity));
    ok &= Check(vtkFFDBindingKind::Find(pipeline.Bind->GetOutput()) == vtkFFDBindingKind::VOLUME,
      what + ": the output is a volume binding");
    pipeline.Deform->SetSurfaceConnection(moved->GetOutputPort());
    pipeline.Deform->Update();
    auto expected = ffdtest::Transformed(object, motion);
    const double rigid = ffdtest::MaxDistance(pipeline.Deform->GetOutput(), expected) / diagonal;
    ok &= Check(rigid <= 1e-7,
      what + " offset " + ffdtest::Format(offset) + ": rigid motion " + ffdtest::Format(rigid));
  }
  return ok;
}

/// Largest |p''| of `curve` (samples `spacing` apart), bound in `mode` to the bent box.
double BentSecondDifference(int mode, vtkPolyData* curve, double spacing)
{
  const ffdtest::Setting setting{ vtkFFDControlSurface::CATMULL_CLARK, true };
  auto box = ffdtest::MakeBox(2, ffdsegment::Top);
  auto surface = ffdtest::MakeSurface(box, setting, 3);
  auto bent = ffdtest::MakeSurface(ffdsegment::Bent(box), setting, 3);
  VolumePipeline pipeline(curve, surface, bent);
  pipeline.Bind->SetBindingMode(mode);
  pipeline.Bind->SetVolumeResolution(40);
  pipeline.Deform->Update();
  return ffdsegment::Measure(pipeline.Deform->GetOutput(), spacing).SecondDifference;
}

/// Largest |p''| of the segment sampled at `samples`, bound in `mode` to the bent box.
double SegmentSecondDifference(int mode, int samples)
{
  return BentSecondDifference(mode, ffdsegment::Segment(samples), ffdsegment::Spacing(samples));
}

constexpr double RingRadius = 0.6;

/// Largest |p''| of a ring of `samples` points, radius RingRadius about the box's centre in the
/// xz-plane, bound in `mode` to the bent box. The ring crosses the box's medial planes x = z
/// and x = -z, where the nearest rule binds neighbouring points to different faces.
double RingSecondDifference(int mode, int samples)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < samples; ++i)
  {
    const double angle = 2.0 * vtkMath::Pi() * i / samples;
    points->InsertNextPoint(RingRadius * std::cos(angle), 0.0, RingRadius * std::sin(angle));
  }
  vtkNew<vtkPolyData> ring;
  ring->SetPoints(points);
  return BentSecondDifference(mode, ring, 2.0 * vtkMath::Pi() * RingRadius / samples);
}

bool TestSmoothness()
{
  const double coarse = SegmentSecondDifference(vtkFFDBind::VOLUME, 4000);
  const double fine = SegmentSecondDifference(vtkFFDBind::VOLUME, 16000);
  const double nearestFine = SegmentSecondDifference(vtkFFDBind::NEAREST, 16000);
  bool ok = Check(fine <= 1.2 * coarse,
    "segment: |p''| " + ffdtest::Format(coarse) + " at 4,000 samples, " + ffdtest::Format(fine) +
      " at 16,000 (growth at most 1.2)");
  ok &= Check(fine < 2.0, "segment: largest |p''| below 2 (" + ffdtest::Format(fine) + ")");
  ok &= Check(nearestFine > fine,
    "segment: the nearest binding's |p''| " + ffdtest::Format(nearestFine) + " is larger");
  const double ringCoarse = RingSecondDifference(vtkFFDBind::VOLUME, 4000);
  const double ringFine = RingSecondDifference(vtkFFDBind::VOLUME, 16000);
  const double ringNearest = RingSecondDifference(vtkFFDBind::NEAREST, 16000);
  ok &= Check(ringFine <= 1.2 * ringCoarse,
    "ring across the medial planes: |p''| " + ffdtest::Format(ringCoarse) + " at 4,000 samples, " +
      ffdtest::Format(ringFine) + " at 16,000 (growth at most 1.2)");
  ok &= Check(ringNearest > 10.0 * ringFine,
    "ring: the nearest binding's |p''| " + ffdtest::Format(ringNearest) +
      " is more than 10 times larger (it tears there)");
  return ok;
}

bool TestSaveLoad()
{
  const ffdtest::Setting setting{ vtkFFDControlSurface::LOOP, true };
  auto control = ffdtest::MakeBox(3);
  auto surface = ffdtest::MakeSurface(control, setting, 2);
  vtkNew<vtkTransform> squeeze;
  squeeze->Scale(1.0, 0.7, 1.3);
  auto moved = ffdtest::MakeSurface(Moved(control, squeeze), setting, 2);
  auto object = ffdtest::MakePointShells({ 0.4, 0.8 }, 60, 1.0);
  VolumePipeline pipeline(object, surface, moved);
  pipeline.Deform->Update();
  const std::string file = "TestFFDVolumeBinding.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(pipeline.Bind->GetOutputPort());
  writer->SetDataModeToBinary();
  writer->SetFileName(file.c_str());
  writer->Write();
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(reader->GetOutputPort());
  deform->SetSurfaceConnection(moved->GetOutputPort());
  deform->Update();
  const double error = ffdtest::MaxDistance(deform->GetOutput(), pipeline.Deform->GetOutput());
  return Check(
    deform->GetOutput()->GetNumberOfPoints() == object->GetNumberOfPoints() && error == 0.0,
    "a saved and read volume binding deforms bit for bit the same (" + ffdtest::Format(error) +
      ")");
}

bool TestFreeFormDeformation()
{
  const ffdtest::Setting setting{ vtkFFDControlSurface::CATMULL_CLARK, true };
  auto control = ffdtest::MakeBox(3);
  vtkNew<vtkTransform> squeeze;
  squeeze->Scale(1.0, 0.7, 1.3);
  auto movedControl = Moved(control, squeeze);
  auto object = ffdtest::MakePointShells({ 0.4, 0.8 }, 60, 1.0);
  VolumePipeline pipeline(object, ffdtest::MakeSurface(control, setting, 2),
    ffdtest::MakeSurface(movedControl, setting, 2));
  pipeline.Deform->Update();
  vtkNew<vtkFFDFreeFormDeformation> ffd;
  ffd->SetInputData(object);
  ffd->SetControlMeshData(control);
  ffd->SetMovedControlMeshData(movedControl);
  ffd->SetScheme(setting.Scheme);
  ffd->SetLimit(true);
  ffd->SetLevel(2);
  ffd->SetBindingMode(vtkFFDBind::VOLUME);
  ffd->SetVolumeResolution(pipeline.Bind->GetVolumeResolution());
  ffd->Update();
  const double error = ffdtest::MaxDistance(ffd->GetOutput(), pipeline.Deform->GetOutput());
  return Check(ffd->GetOutput()->GetNumberOfPoints() == object->GetNumberOfPoints() &&
      error == 0.0 && !ffd->GetOutput()->GetPointData()->GetArray("FFDVolumeRest") &&
      !ffd->GetOutput()->GetFieldData()->GetArray("FFDVolumeGrid"),
    "vtkFFDFreeFormDeformation in volume mode: the three filters' result bit for bit, no "
    "binding arrays (" +
      ffdtest::Format(error) + ")");
}

/// The influence of every control point of the box, summed at each point: the field's
/// partition of unity (anchors' weights, harmonic extension and B-spline read all keep sums).
bool TestInfluence()
{
  const ffdtest::Setting setting{ vtkFFDControlSurface::CATMULL_CLARK, true };
  auto control = ffdtest::MakeBox(2);
  auto surface = ffdtest::MakeSurface(control, setting, 2);
  auto object = ffdtest::MakePointShells({ 0.3, 0.8 }, 40, 1.0);
  VolumePipeline pipeline(object, surface, surface);
  std::vector<double> sum(object->GetNumberOfPoints(), 0.0);
  double corner = 0.0, opposite = 0.0; // influence of control point 0 at the nearest and
                                       // farthest object points
  double p0[3];
  control->GetPoint(0, p0);
  vtkIdType nearest = 0, farthest = 0;
  for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
  {
    const double d = vtkMath::Distance2BetweenPoints(object->GetPoint(i), p0);
    nearest = d < vtkMath::Distance2BetweenPoints(object->GetPoint(nearest), p0) ? i : nearest;
    farthest = d > vtkMath::Distance2BetweenPoints(object->GetPoint(farthest), p0) ? i : farthest;
  }
  const vtkIdType bindings = pipeline.Bind->GetNumberOfBindings();
  for (vtkIdType c = 0; c < control->GetNumberOfPoints(); ++c)
  {
    pipeline.Bind->SetInfluenceControlPoint(c);
    pipeline.Bind->Update();
    vtkDataArray* influence = pipeline.Bind->GetOutput()->GetPointData()->GetArray("FFDInfluence");
    if (!influence || influence->GetNumberOfTuples() != object->GetNumberOfPoints())
    {
      return Check(
        false, "the volume binding writes FFDInfluence for control point " + std::to_string(c));
    }
    for (vtkIdType i = 0; i < influence->GetNumberOfTuples(); ++i)
    {
      sum[i] += influence->GetComponent(i, 0);
    }
    if (c == 0)
    {
      corner = influence->GetComponent(nearest, 0);
      opposite = influence->GetComponent(farthest, 0);
    }
  }
  double worst = 0.0;
  for (const double s : sum)
  {
    worst = std::max(worst, std::abs(s - 1.0));
  }
  // Each deep node's influence is an iterative solve's, to 1e-8 of its residual.
  bool ok = Check(worst < 1e-6,
    "the influences of all control points sum to 1 at every point (off by " +
      ffdtest::Format(worst) + ")");
  ok &= Check(corner > 10.0 * std::abs(opposite),
    "control point 0 weighs " + ffdtest::Format(corner) + " at its nearest point, " +
      ffdtest::Format(opposite) + " at its farthest");
  ok &= Check(pipeline.Bind->GetNumberOfBindings() == bindings + 1,
    "the influences bind once (" + std::to_string(pipeline.Bind->GetNumberOfBindings()) + ")");
  return ok;
}

bool TestOpenControlMesh()
{
  auto box = ffdtest::MakeBox(2);
  vtkNew<vtkPolyData> open;
  open->DeepCopy(box);
  open->DeleteCells();
  open->GetPolys()->Initialize();
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 1; c < box->GetNumberOfCells(); ++c) // one face less: a hole
  {
    box->GetCellPoints(c, cell);
    open->InsertNextCell(VTK_POLYGON, cell);
  }
  const ffdtest::Setting setting{ vtkFFDControlSurface::CATMULL_CLARK, false };
  auto surface = ffdtest::MakeSurface(open, setting, 2);
  auto object = ffdtest::MakePointShells({ 0.5 }, 40, 1.0);
  VolumePipeline pipeline(object, surface, surface);
  vtkNew<ffdtest::MessageObserver> messages;
  messages->Watch(pipeline.Bind);
  pipeline.Deform->Update();
  return Check(messages->Warnings.find("open") != std::string::npos && messages->Errors.empty() &&
      vtkFFDBindingKind::Find(pipeline.Bind->GetOutput()) == vtkFFDBindingKind::NEAREST &&
      ffdtest::MaxDistance(pipeline.Deform->GetOutput(), object) < 1e-9,
    "an open control mesh: one warning, a nearest binding, identity");
}

/// A copy of `bound` with `tamper` applied, deformed: it must fail with an empty output.
template <typename Tamper>
bool Refused(vtkPointSet* bound, vtkAlgorithm* surface, const std::string& what,
  const std::string& says, Tamper tamper)
{
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(bound);
  tamper(copy.Get());
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputData(copy);
  deform->SetSurfaceConnection(surface->GetOutputPort());
  vtkNew<ffdtest::MessageObserver> messages;
  messages->Watch(deform);
  const int status = deform->GetExecutive()->Update();
  return Check(status == 0 && messages->ErrorSays(says) && ffdtest::IsEmpty(deform->GetOutput()),
    what + ": refused with an empty output, the error says \"" + says + "\"");
}

bool TestTampered()
{
  const ffdtest::Setting setting{ vtkFFDControlSurface::CATMULL_CLARK, true };
  auto surface = ffdtest::MakeSurface(ffdtest::MakeBox(3), setting, 2);
  auto object = ffdtest::MakePointShells({ 0.5 }, 40, 1.0);
  VolumePipeline pipeline(object, surface, surface);
  pipeline.Bind->Update();
  vtkPointSet* bound = pipeline.Bind->GetOutput();
  bool ok = Refused(bound, surface, "no FFDVolumeGrid", "'FFDVolumeGrid' is missing",
    [](vtkPolyData* d) { d->GetFieldData()->RemoveArray("FFDVolumeGrid"); });
  ok &= Refused(bound, surface, "a NaN spacing", "not finite",
    [](vtkPolyData* d)
    { d->GetFieldData()->GetArray("FFDVolumeGrid")->SetComponent(3, 0, std::nan("")); });
  ok &= Refused(bound, surface, "FFDVolumeDeep of the wrong size", "'FFDVolumeDeep' must be",
    [](vtkPolyData* d)
    {
      auto* deep = vtkUnsignedCharArray::SafeDownCast(d->GetFieldData()->GetArray("FFDVolumeDeep"));
      deep->SetNumberOfValues(deep->GetNumberOfValues() - 1);
    });
  ok &= Refused(bound, surface, "a NaN rest position", "point 7 would move to a NaN",
    [](vtkPolyData* d)
    { d->GetPointData()->GetArray("FFDVolumeRest")->SetComponent(7, 1, std::nan("")); });
  ok &= Refused(bound, surface, "no node binding", "node binding",
    [](vtkPolyData* d) { d->GetFieldData()->RemoveArray("FFDVolumeNodeLimitPatch"); });
  return ok;
}
}

int TestFFDVolumeBinding(int, char*[])
{
  bool ok = true;
  for (const ffdtest::Setting& setting : ffdtest::AllSettings)
  {
    ok &= TestExactness(setting);
  }
  ok &= TestSmoothness();
  ok &= TestSaveLoad();
  ok &= TestFreeFormDeformation();
  ok &= TestInfluence();
  ok &= TestOpenControlMesh();
  ok &= TestTampered();
  std::cout << (ok ? "TestFFDVolumeBinding passed" : "TestFFDVolumeBinding FAILED") << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
