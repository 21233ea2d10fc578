// SPDX-License-Identifier: BSD-3-Clause
// The sweep's frames are rotation-minimizing (double reflection, Wang et al. 2008). Along a
// helix: the twist between consecutive frames (the rotation about the new tangent still needed
// after carrying the old frame over by the smallest rotation between the tangents) is tiny and
// far below the Frenet frame's, which turns with the torsion; and the RMF normal drifts from
// the Frenet normal by the integral of the torsion, as the exact RMF does. On a closed path the
// closing mismatch is spread evenly: the twist per unit length is the same on every segment,
// the closing one included.

#include "FFDTestControlMeshes.h"

#include "vtkDoubleArray.h"
#include "vtkFFDSweepControlMesh.h"
#include "vtkPointData.h"

namespace
{
using ffdtest::Check;
using ffdtest::Format;
using Vector = std::array<double, 3>;

Vector Get(vtkDoubleArray* array, vtkIdType k)
{
  Vector v;
  array->GetTypedTuple(k, v.data());
  return v;
}

/// Signed angle about `t1` from `r0` carried to tangent `t1` (smallest rotation from `t0`) to
/// `r1`.
double Twist(const Vector& t0, const Vector& r0, const Vector& t1, const Vector& r1)
{
  Vector axis;
  vtkMath::Cross(t0.data(), t1.data(), axis.data());
  const double sine = vtkMath::Normalize(axis.data());
  Vector carried = r0;
  if (sine > 1e-15)
  {
    const double angle = std::atan2(sine, vtkMath::Dot(t0.data(), t1.data()));
    Vector across;
    vtkMath::Cross(axis.data(), r0.data(), across.data());
    const double along = vtkMath::Dot(axis.data(), r0.data());
    for (int c = 0; c < 3; ++c)
    {
      carried[c] = r0[c] * std::cos(angle) + across[c] * std::sin(angle) +
        axis[c] * along * (1.0 - std::cos(angle));
    }
  }
  Vector cross;
  vtkMath::Cross(carried.data(), r1.data(), cross.data());
  return std::atan2(vtkMath::Dot(cross.data(), t1.data()), vtkMath::Dot(carried.data(), r1.data()));
}

/// One double-reflection step (Wang et al. 2008, written again here): r0 at (x0, t0) carried
/// to (x1, t1).
Vector Reflect(
  const double x0[3], const Vector& t0, const Vector& r0, const double x1[3], const Vector& t1)
{
  Vector v1 = { x1[0] - x0[0], x1[1] - x0[1], x1[2] - x0[2] };
  const double c1 = vtkMath::Dot(v1.data(), v1.data());
  Vector rL, tL, v2, r1;
  for (int c = 0; c < 3; ++c)
  {
    rL[c] = r0[c] - 2.0 / c1 * vtkMath::Dot(v1.data(), r0.data()) * v1[c];
    tL[c] = t0[c] - 2.0 / c1 * vtkMath::Dot(v1.data(), t0.data()) * v1[c];
  }
  for (int c = 0; c < 3; ++c)
  {
    v2[c] = t1[c] - tL[c];
  }
  const double c2 = vtkMath::Dot(v2.data(), v2.data());
  for (int c = 0; c < 3; ++c)
  {
    r1[c] = c2 > 0.0 ? rL[c] - 2.0 / c2 * vtkMath::Dot(v2.data(), rL.data()) * v2[c] : rL[c];
  }
  return r1;
}

/// Signed angle about `t` from `a` to `b`.
double AngleAbout(const Vector& t, const Vector& a, const Vector& b)
{
  Vector cross;
  vtkMath::Cross(a.data(), b.data(), cross.data());
  return std::atan2(vtkMath::Dot(cross.data(), t.data()), vtkMath::Dot(a.data(), b.data()));
}

double Wrap(double angle)
{
  return std::remainder(angle, 2.0 * vtkMath::Pi());
}

bool TestHelix()
{
  bool ok = true;
  // Helix of radius 1 and pitch 2 pi c, three turns: curvature 1 / (1 + c^2), torsion
  // c / (1 + c^2), arc length per unit parameter sqrt(1 + c^2).
  const double c = 0.5, turns = 3.0;
  const int samples = 301;
  vtkNew<vtkPoints> helix;
  for (int k = 0; k < samples; ++k)
  {
    const double s = 2.0 * vtkMath::Pi() * turns * k / (samples - 1);
    helix->InsertNextPoint(std::cos(s), std::sin(s), c * s);
  }
  vtkNew<vtkDoubleArray> tangents, normals, binormals;
  const double up[3] = { 1.0, 0.0, 0.0 };
  ok &= Check(vtkFFDSweepControlMesh::ComputeRotationMinimizingFrames(
                helix, false, up, tangents, normals, binormals),
    "helix: frames computed");

  double rmfTwist = 0.0, frenetTwist = 0.0, orthonormal = 0.0;
  for (int k = 0; k < samples; ++k)
  {
    const Vector t = Get(tangents, k), r = Get(normals, k), b = Get(binormals, k);
    orthonormal = std::max({ orthonormal, std::abs(vtkMath::Norm(t.data()) - 1.0),
      std::abs(vtkMath::Norm(r.data()) - 1.0), std::abs(vtkMath::Dot(t.data(), r.data())),
      std::abs(vtkMath::Dot(b.data(), t.data())), std::abs(vtkMath::Dot(b.data(), r.data())) });
  }
  // The Frenet normal of the helix points at its axis; made normal to the discrete tangent.
  auto frenet = [&](int k)
  {
    const double s = 2.0 * vtkMath::Pi() * turns * k / (samples - 1);
    Vector n = { -std::cos(s), -std::sin(s), 0.0 };
    const Vector t = Get(tangents, k);
    const double along = vtkMath::Dot(n.data(), t.data());
    for (int i = 0; i < 3; ++i)
    {
      n[i] -= along * t[i];
    }
    vtkMath::Normalize(n.data());
    return n;
  };
  for (int k = 1; k + 2 < samples; ++k) // interior steps: the end tangents are one-sided
  {
    rmfTwist = std::max(rmfTwist,
      std::abs(
        Twist(Get(tangents, k), Get(normals, k), Get(tangents, k + 1), Get(normals, k + 1))));
    frenetTwist = std::max(frenetTwist,
      std::abs(Twist(Get(tangents, k), frenet(k), Get(tangents, k + 1), frenet(k + 1))));
  }
  const double step = std::sqrt(1.0 + c * c) * 2.0 * vtkMath::Pi() * turns / (samples - 1);
  const double torsion = c / (1.0 + c * c);
  std::cout << "helix: largest twist per step, RMF " << Format(rmfTwist) << " rad, Frenet "
            << Format(frenetTwist) << " rad (torsion x step " << Format(torsion * step) << ")"
            << std::endl;
  ok &= Check(orthonormal < 1e-12, "helix: frames orthonormal within " + Format(orthonormal));
  ok &= Check(rmfTwist < 1e-4, "helix: RMF twist per step " + Format(rmfTwist) + " < 1e-4 rad");
  ok &= Check(std::abs(frenetTwist - torsion * step) < 0.05 * torsion * step,
    "helix: the Frenet frame twists by torsion x step per step (" + Format(frenetTwist) + ")");
  ok &= Check(rmfTwist < 1e-3 * frenetTwist, "helix: RMF twists over 1000 times less than Frenet");

  // Relative to the Frenet frame the RMF turns by minus the integrated torsion.
  const double total = torsion * step * (samples - 1);
  auto angleToFrenet = [&](int k)
  {
    const Vector n = frenet(k), r = Get(normals, k), t = Get(tangents, k);
    Vector cross;
    vtkMath::Cross(n.data(), r.data(), cross.data());
    return std::atan2(vtkMath::Dot(cross.data(), t.data()), vtkMath::Dot(n.data(), r.data()));
  };
  const double drift = Wrap(angleToFrenet(samples - 2) - angleToFrenet(1));
  const double expected = Wrap(-torsion * step * (samples - 3));
  std::cout << "helix: RMF against Frenet over the helix " << Format(drift) << " rad, minus the "
            << "integrated torsion " << Format(expected) << " rad (total " << Format(total) << ")"
            << std::endl;
  ok &= Check(std::abs(Wrap(drift - expected)) < 1e-3,
    "helix: RMF turns against Frenet by the integrated torsion (within " +
      Format(std::abs(Wrap(drift - expected))) + " rad)");
  return ok;
}

bool TestClosedPath()
{
  bool ok = true;
  // A (2, 3) torus knot with uneven sampling: the residual twist is spread by arc length.
  vtkNew<vtkPoints> knot;
  const int samples = 150;
  for (int i = 0; i < samples; ++i)
  {
    const double u = static_cast<double>(i) / samples;
    const double t = 2.0 * vtkMath::Pi() * (u + 0.05 * std::sin(2.0 * vtkMath::Pi() * u));
    const double r = 2.0 + std::cos(3 * t);
    knot->InsertNextPoint(r * std::cos(2 * t), r * std::sin(2 * t), std::sin(3 * t));
  }
  vtkNew<vtkDoubleArray> tangents, normals, binormals;
  ok &= Check(vtkFFDSweepControlMesh::ComputeRotationMinimizingFrames(
                knot, true, nullptr, tangents, normals, binormals),
    "knot: frames computed");
  // Twist per unit length on every segment, the closing one (last point to first) included:
  // the rotation about the tangent left after carrying the frame one double-reflection step.
  auto rate = [&](vtkDoubleArray* t, vtkDoubleArray* r, int k)
  {
    const int l = (k + 1) % samples;
    double a[3], b[3];
    knot->GetPoint(k, a);
    knot->GetPoint(l, b);
    const Vector carried = Reflect(a, Get(t, k), Get(r, k), b, Get(t, l));
    return AngleAbout(Get(t, l), carried, Get(r, l)) /
      std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
  };
  double low = VTK_DOUBLE_MAX, high = -VTK_DOUBLE_MAX, closing = 0.0, length = 0.0;
  for (int k = 0; k < samples; ++k)
  {
    double a[3], b[3];
    knot->GetPoint(k, a);
    knot->GetPoint((k + 1) % samples, b);
    length += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    closing = rate(tangents, normals, k);
    low = std::min(low, closing);
    high = std::max(high, closing);
  }
  const double mean = 0.5 * (low + high);
  std::cout << "knot: residual twist at closure " << Format(mean * length) << " rad, spread as "
            << Format(mean) << " rad per unit length, varying by " << Format(high - low)
            << ", closing segment " << Format(closing) << std::endl;
  ok &= Check(std::abs(mean * length) > 1e-3, "knot: there is a residual twist to spread");
  ok &= Check(high - low < 1e-9,
    "knot: the twist per unit length is even along the closed path (spread " + Format(high - low) +
      ")");
  ok &= Check(std::abs(closing - mean) < 1e-9, "knot: no jump at the closure");

  // The filter's frame output is the same construction.
  vtkNew<vtkFFDSweepControlMesh> sweep;
  auto path = vtkSmartPointer<vtkPolyData>::New();
  path->SetPoints(knot);
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(samples + 1);
  for (int k = 0; k <= samples; ++k)
  {
    line->InsertCellPoint(k % samples);
  }
  path->SetLines(line);
  sweep->SetInputData(ffdtest::MakePolyline(ffdtest::Circle(6, 0.2), true));
  sweep->SetPathData(path);
  sweep->Update();
  auto* tangentOutput =
    vtkDoubleArray::SafeDownCast(sweep->GetOutput(1)->GetPointData()->GetArray("Tangent"));
  auto* normalOutput =
    vtkDoubleArray::SafeDownCast(sweep->GetOutput(1)->GetPointData()->GetArray("Normal"));
  double worst = tangentOutput && normalOutput ? 0.0 : 1.0;
  for (int k = 0; k < samples && worst < 1.0; ++k)
  {
    worst = std::max(worst, std::abs(rate(tangentOutput, normalOutput, k) - mean));
  }
  ok &= Check(worst < 1e-9,
    "knot: the sweep's Tangent and Normal outputs twist evenly too (" + Format(worst) + ")");
  return ok;
}
}

int TestFFDSweepFrames(int, char*[])
{
  bool ok = TestHelix();
  ok &= TestClosedPath();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
