// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDLimitBinding.h"

#include "vtkFFDLimitFrame.h"
#include "vtkFFDThreading.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
constexpr int NewtonSteps = 40;
constexpr int Halvings = 30;

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double Distance2(const double a[3], const double b[3])
{
  const double d[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
  return Dot(d, d);
}

/// The squared length of the gradient of half the squared distance to p, in (s, t), at a
/// sample: zero at the foot.
double Gradient2(const vtkFFDLimitPatches::Sample& at, const double p[3])
{
  const double r[3] = { at.P[0] - p[0], at.P[1] - p[1], at.P[2] - p[2] };
  const double gs = Dot(at.Ds, r), gt = Dot(at.Dt, r);
  return gs * gs + gt * gt;
}

/// How far rounding can move a squared distance d2 = |q - p|^2: twice the distance times the
/// rounding of q - p. Near the foot the squared distance changes by less than this, so it can
/// no longer tell a better (s, t) from a worse one; the gradient still can.
double Distance2Rounding(double d2, const double q[3], const double p[3])
{
  const double size = std::sqrt(Dot(q, q)) + std::sqrt(Dot(p, p));
  const double rounding = 4.0 * std::numeric_limits<double>::epsilon() * size;
  return 2.0 * rounding * (std::sqrt(d2) + rounding);
}

/// Whether (s, t) lies on the border of a ptex face's domain.
bool OnBorder(bool triangular, double s, double t)
{
  return s <= 0.0 || t <= 0.0 || (triangular ? s + t >= 1.0 : (s >= 1.0 || t >= 1.0));
}
}

bool vtkFFDLimitBinding::Prepare(
  const vtkFFDLimitPatches& patches, const double* controlPoints, int perSide)
{
  this->Patches = &patches;
  patches.EvaluatePatchPoints(controlPoints, this->PatchPoints);
  return this->Tessellate(std::max(1, perSide));
}

bool vtkFFDLimitBinding::Tessellate(int perSide)
{
  const vtkFFDLimitPatches& patches = *this->Patches;
  const bool triangular = patches.IsTriangular();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  this->VertexParameters.clear();
  this->TriangleFaces.clear();
  double longest2 = 0.0;
  const int side = perSide + 1;
  for (int face = 0; face < patches.GetNumberOfPtexFaces(); ++face)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    // Grid vertex (i, j) at (i, j) / perSide; on a triangle only i + j <= perSide.
    auto vertex = [&](int i, int j)
    {
      return first +
        (triangular ? static_cast<vtkIdType>(j) * side - j * (j - 1) / 2 + i
                    : static_cast<vtkIdType>(j) * side + i);
    };
    for (int j = 0; j <= perSide; ++j)
    {
      for (int i = 0; i <= (triangular ? perSide - j : perSide); ++i)
      {
        const double s = static_cast<double>(i) / perSide, t = static_cast<double>(j) / perSide;
        vtkFFDLimitPatches::Sample sample;
        patches.Evaluate(
          this->PatchPoints.data(), patches.GetPatchOf(face, s, t), s, t, sample, false);
        points->InsertNextPoint(sample.P);
        this->VertexParameters.push_back(s);
        this->VertexParameters.push_back(t);
      }
    }
    auto addTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c)
    {
      const vtkIdType ids[3] = { a, b, c };
      triangles->InsertNextCell(3, ids);
      this->TriangleFaces.push_back(face);
      double pa[3], pb[3];
      for (int e = 0; e < 3; ++e)
      {
        points->GetPoint(ids[e], pa);
        points->GetPoint(ids[(e + 1) % 3], pb);
        longest2 = std::max(longest2, Distance2(pa, pb));
      }
    };
    for (int j = 0; j < perSide; ++j)
    {
      for (int i = 0; i < (triangular ? perSide - j : perSide); ++i)
      {
        addTriangle(vertex(i, j), vertex(i + 1, j), vertex(i, j + 1));
        if (!triangular || i + j + 1 < perSide)
        {
          addTriangle(vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1));
        }
      }
    }
  }
  vtkNew<vtkPolyData> tessellation;
  tessellation->SetPoints(points);
  tessellation->SetPolys(triangles);
  // A facet is within a fraction of its longest edge of the smooth surface it spans.
  this->Reach = 0.25 * std::sqrt(longest2);
  if (!this->Locator.Build(tessellation))
  {
    this->ErrorMessage = "the limit surface's tessellation: " + this->Locator.Error();
    return false;
  }
  return true;
}

void vtkFFDLimitBinding::Parameters(
  vtkIdType triangle, const double weights[2], double& s, double& t) const
{
  const vtkIdType* corner = this->Locator.GetTriangle(triangle);
  const double w[3] = { weights[0], weights[1], 1.0 - weights[0] - weights[1] };
  s = t = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    s += w[k] * this->VertexParameters[2 * corner[k]];
    t += w[k] * this->VertexParameters[2 * corner[k] + 1];
  }
  this->Patches->Clamp(s, t);
}

FFD_HEAVY_LOOP vtkFFDLimitBinding::Foot vtkFFDLimitBinding::Project(
  const double p[3], int face, double s, double t) const
{
  const vtkFFDLimitPatches& patches = *this->Patches;
  const double* patchPoints = this->PatchPoints.data();
  // Each trial point is evaluated once, with the derivatives its Newton step needs.
  auto evaluate = [&](double ss, double tt, vtkFFDLimitPatches::Sample& at)
  {
    patches.Evaluate(patchPoints, patches.GetPatchOf(face, ss, tt), ss, tt, at, true);
    return Distance2(at.P, p);
  };
  vtkFFDLimitPatches::Sample here, trial;
  double current = evaluate(s, t, here);
  for (int step = 0; step < NewtonSteps; ++step)
  {
    const double r[3] = { here.P[0] - p[0], here.P[1] - p[1], here.P[2] - p[2] };
    const double gs = Dot(here.Ds, r), gt = Dot(here.Dt, r);
    // Hessian of half the squared distance; Gauss-Newton's part alone where it is not positive.
    double a = Dot(here.Ds, here.Ds) + Dot(r, here.Dss);
    double b = Dot(here.Ds, here.Dt) + Dot(r, here.Dst);
    double c = Dot(here.Dt, here.Dt) + Dot(r, here.Dtt);
    if (!(a > 0.0) || !(a * c - b * b > 1e-12 * a * c))
    {
      a = Dot(here.Ds, here.Ds);
      b = Dot(here.Ds, here.Dt);
      c = Dot(here.Dt, here.Dt);
    }
    const double det = a * c - b * b;
    if (!(det > 0.0))
    {
      break;
    }
    const double ds = -(c * gs - b * gt) / det, dt = -(a * gt - b * gs) / det;
    double moved = 0.0;
    double lambda = 1.0;
    for (int h = 0; h < Halvings && moved == 0.0; ++h, lambda *= 0.5)
    {
      double nextS = s + lambda * ds, nextT = t + lambda * dt;
      patches.Clamp(nextS, nextT);
      if (nextS == s && nextT == t)
      {
        break;
      }
      const double next = evaluate(nextS, nextT, trial);
      // A lower distance, or one equal to it within rounding with a smaller gradient: without
      // the second, the foot would stop about sqrt(epsilon) from the true one, and points a
      // rounding apart (the seam of two pieces) would move 1e-10 apart.
      if (next <= current ||
        (next <= current + Distance2Rounding(current, here.P, p) &&
          Gradient2(trial, p) < Gradient2(here, p)))
      {
        moved = std::abs(nextS - s) + std::abs(nextT - t);
        s = nextS;
        t = nextT;
        current = next;
        here = trial;
      }
    }
    if (moved < 1e-13)
    {
      break;
    }
  }
  Foot foot;
  foot.Face = face;
  foot.S = s;
  foot.T = t;
  foot.Distance2 = current;
  foot.OnBorder = OnBorder(patches.IsTriangular(), s, t);
  return foot;
}

bool vtkFFDLimitBinding::Bind(const double p[3], vtkIdType& hint, Bound& bound) const
{
  vtkFFDSurfaceLocator::Nearest nearest;
  if (!this->Locator.FindNearest(p, hint, nearest))
  {
    return false;
  }
  hint = nearest.Triangle;
  double s, t;
  this->Parameters(nearest.Triangle, nearest.Weights, s, t);
  const int seedFace = this->TriangleFaces[nearest.Triangle];
  Foot best = this->Project(p, seedFace, s, t);
  if (best.OnBorder)
  {
    // The nearest point may be in a neighbouring face: try each face within reach, from its
    // tessellation's nearest point, lowest face first.
    std::vector<vtkFFDSurfaceLocator::Nearest> around;
    this->Locator.FindWithin(p, std::sqrt(best.Distance2) + this->Reach, around);
    std::sort(around.begin(), around.end(),
      [this](const vtkFFDSurfaceLocator::Nearest& x, const vtkFFDSurfaceLocator::Nearest& y)
      {
        const int fx = this->TriangleFaces[x.Triangle], fy = this->TriangleFaces[y.Triangle];
        return fx != fy
          ? fx < fy
          : (x.Distance2 != y.Distance2 ? x.Distance2 < y.Distance2 : x.Triangle < y.Triangle);
      });
    for (std::size_t k = 0; k < around.size(); ++k)
    {
      const int face = this->TriangleFaces[around[k].Triangle];
      if (face == seedFace || (k > 0 && face == this->TriangleFaces[around[k - 1].Triangle]))
      {
        continue;
      }
      this->Parameters(around[k].Triangle, around[k].Weights, s, t);
      const Foot other = this->Project(p, face, s, t);
      if (other.Distance2 < best.Distance2 ||
        (other.Distance2 == best.Distance2 && other.Face < best.Face))
      {
        best = other;
      }
    }
  }
  return this->Store(p, best, bound);
}

bool vtkFFDLimitBinding::Store(const double p[3], const Foot& foot, Bound& bound) const
{
  // Where the tangents are parallel (a degenerate corner), a point a hair towards the face's
  // middle has a frame.
  const double middle = this->Patches->IsTriangular() ? 1.0 / 3.0 : 0.5;
  double s = foot.S, t = foot.T;
  for (int attempt = 0; attempt < 2; ++attempt)
  {
    bound.Patch = this->Patches->GetPatchOf(foot.Face, s, t);
    if (bound.Patch < 0)
    {
      return false;
    }
    vtkFFDLimitPatches::Sample sample;
    this->Patches->Evaluate(this->PatchPoints.data(), bound.Patch, s, t, sample, false);
    vtkFFDLimitFrame frame;
    if (frame.Set(sample))
    {
      bound.S = s;
      bound.T = t;
      frame.ToLocal(p, bound.Local);
      return true;
    }
    s += 1e-7 * (middle - s);
    t += 1e-7 * (middle - t);
  }
  return false;
}
