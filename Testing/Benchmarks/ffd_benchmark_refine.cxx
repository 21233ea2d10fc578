// SPDX-License-Identifier: BSD-3-Clause
#include "ffd_benchmark_refine.h"

#include "FFDTestRefinement.h"

#include "vtkCleanPolyData.h"
#include "vtkOBJReader.h"

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sys/stat.h>
#include <vector>

namespace
{
constexpr double Tolerance = 1e-3;

double NowMs()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

/// A shared mesh as triangles with shared points (double), or null when the file is absent.
vtkSmartPointer<vtkPolyData> ReadShared(const std::string& path)
{
  struct stat info;
  if (stat(path.c_str(), &info) != 0)
  {
    return nullptr;
  }
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  clean->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(clean->GetOutput()->GetPoints());
  mesh->SetPolys(clean->GetOutput()->GetPolys());
  ffdrefine::AddMarkers(mesh);
  return mesh;
}

/// Update times of the refinement (kept between edits) and of vtkFFDDeform on the uniform split
/// reaching the tolerance, each edit a slightly different bump (no cache hit), medians.
void TimeEdits(vtkPolyData* object, int uniformLevel, int edits, double& refineMs,
  double& uniformMs, double& plainMs)
{
  auto control = ffdrefine::MakeTwiceRefinedBox(object);
  ffdrefine::Pipeline pipeline(object, control, 2);
  auto refine = pipeline.MakeRefine();
  auto uniform = ffdrefine::UniformSplit(object, std::max(0, uniformLevel));
  vtkNew<vtkFFDBind> bindUniform;
  bindUniform->SetInputData(uniform);
  bindUniform->SetSurfaceConnection(pipeline.Rest->GetOutputPort());
  vtkNew<vtkFFDDeform> deformUniform, deformPlain;
  deformUniform->SetInputConnection(bindUniform->GetOutputPort());
  deformUniform->SetSurfaceConnection(pipeline.Moved->GetOutputPort());
  deformPlain->SetInputConnection(pipeline.Bind->GetOutputPort());
  deformPlain->SetSurfaceConnection(pipeline.Moved->GetOutputPort());
  const double x[3] = { 1.0, 0.0, 0.0 };
  const vtkIdType k = ffdrefine::FarthestAlong(control, x);
  double b[6];
  object->GetBounds(b);
  const double diagonal = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  std::vector<double> r, u, p;
  for (int e = 0; e <= edits; ++e)
  {
    pipeline.Moved->SetInputData(ffdrefine::Bumped(control, k, x, (0.15 + 0.002 * e) * diagonal));
    pipeline.Moved->Update();
    double start = NowMs();
    refine->Update();
    const double one = NowMs() - start;
    start = NowMs();
    deformUniform->Update();
    const double two = NowMs() - start;
    start = NowMs();
    deformPlain->Update();
    const double three = NowMs() - start;
    if (e > 0) // the first edit binds the uniform split and refines from the input
    {
      r.push_back(one);
      u.push_back(two);
      p.push_back(three);
    }
  }
  refineMs = Median(r);
  uniformMs = Median(u);
  plainMs = Median(p);
}

void Report(const std::string& name, vtkPolyData* object, int referenceLevel, int edits)
{
  const auto f = ffdrefine::MeasureBump(object, 2, 0.15, Tolerance, referenceLevel, NowMs);
  double refineMs = 0.0, uniformMs = 0.0, plainMs = 0.0;
  TimeEdits(object, f.UniformLevel, edits, refineMs, uniformMs, plainMs);
  const bool within = f.AdaptiveDistance <= Tolerance;
  const bool third = f.UniformLevel >= 0 && 3 * f.AdaptivePoints <= f.UniformPoints;
  std::cout << std::setprecision(3) << "\n(refine) " << name << ": " << f.InputPoints
            << " points, bump of 0.15 x diagonal (one point of a twice-refined 98-point box, "
            << "Catmull-Clark level 2), Tolerance " << Tolerance << ", reference: split "
            << referenceLevel << " times\n"
            << "  unrefined                 " << std::setw(8) << f.InputPoints
            << " points  distance " << f.UnrefinedDistance << "\n"
            << "  vtkFFDAdaptiveRefine      " << std::setw(8) << f.AdaptivePoints
            << " points  distance " << f.AdaptiveDistance << "  (" << f.BoundPoints
            << " points bound, first update " << f.Milliseconds << " ms)\n"
            << "  uniform split, level " << std::setw(2) << f.UniformLevel << "   " << std::setw(8)
            << f.UniformPoints << " points  distance " << f.UniformDistance << "\n"
            << "  adaptive / uniform points "
            << static_cast<double>(f.AdaptivePoints) / std::max<vtkIdType>(1, f.UniformPoints)
            << "  (target <= 0.333)\n"
            << "  later edits (median of " << edits << "): vtkFFDAdaptiveRefine " << refineMs
            << " ms, vtkFFDDeform of the uniform split " << uniformMs
            << " ms, vtkFFDDeform of the unrefined object " << plainMs << " ms\n"
            << "  " << (within ? "ok  " : "MISS") << " distance <= Tolerance; "
            << (third ? "ok  " : "MISS") << " at most a third of the uniform points" << std::endl;
}
}

void RunRefineCase(const std::string& dataDir, bool quick)
{
  Report("sphere (vtkSphereSource 20 x 20)", ffdrefine::MakeSphere(20, 20), quick ? 4 : 5,
    quick ? 3 : 10);
  if (!quick)
  {
    const std::string spot = dataDir + "/spot.obj";
    if (auto mesh = ReadShared(spot))
    {
      Report("spot (" + spot + ")", mesh, 4, 10);
    }
    else
    {
      std::cout << "\n(refine) spot skipped: " << spot << " is absent" << std::endl;
    }
  }
}
