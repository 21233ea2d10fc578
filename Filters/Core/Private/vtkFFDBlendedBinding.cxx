// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDBlendedBinding.h"

#include "vtkFFDBindingArrays.h"
#include "vtkFFDBlendedLimit.h"
#include "vtkFFDSurfacePatches.h"
#include "vtkFFDThreading.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <sstream>

namespace
{
/// Barycentric weights of `x` in the 2D triangle `d` (6 coordinates).
void Barycentric2D(const double* d, const double x[2], double weights[3])
{
  const double e1[2] = { d[2] - d[0], d[3] - d[1] };
  const double e2[2] = { d[4] - d[0], d[5] - d[1] };
  const double r[2] = { x[0] - d[0], x[1] - d[1] };
  const double det = e1[0] * e2[1] - e1[1] * e2[0];
  weights[1] = (r[0] * e2[1] - r[1] * e2[0]) / det;
  weights[2] = (e1[0] * r[1] - e1[1] * r[0]) / det;
  weights[0] = 1.0 - weights[1] - weights[2];
}

/// Candidate order: by rank, ties to the lower chord id. A type, so the heap inlines it.
struct Before
{
  bool operator()(
    const vtkFFDBlendedBinding::Candidate& a, const vtkFFDBlendedBinding::Candidate& b) const
  {
    return a.Rank < b.Rank || (a.Rank == b.Rank && a.Foot.Triangle < b.Foot.Triangle);
  }
};

/// The ranking distance d (d / h)^4 of a chord at distance d, its plane at h.
double RankOf(double d, double h)
{
  if (!(d > 0.0))
  {
    return 0.0;
  }
  const double ratio2 = h > 1e-6 * d ? (d * d) / (h * h) : 1e12;
  return d * ratio2 * ratio2;
}

/// The grid cell range [first, last] of the interval [lo, hi] over [-1, 1] in `size` cells.
void CellRange(double lo, double hi, int size, int& first, int& last)
{
  const auto cell = [size](double x)
  { return std::min(size - 1, std::max(0, static_cast<int>(std::floor(0.5 * (x + 1.0) * size)))); };
  first = cell(lo);
  last = cell(hi);
}
}

bool vtkFFDBlendedBinding::Prepare(vtkPolyData* surface)
{
  this->Limit = nullptr;
  this->LimitPatchPoints = nullptr;
  this->ErrorMessage = vtkFFDBindingArrays::CheckPatches(surface);
  if (!this->ErrorMessage.empty())
  {
    return false;
  }
  const vtkIdType triangles = surface->GetNumberOfPolys();
  vtkDataArray* patch = surface->GetCellData()->GetArray(vtkFFDBindingArrays::PatchName);
  vtkDataArray* domain = surface->GetCellData()->GetArray(vtkFFDBindingArrays::PatchDomainName);
  this->Triangles.resize(3 * triangles);
  this->TrianglePatch.resize(triangles);
  this->TriangleDomain.resize(6 * triangles);
  vtkNew<vtkIdList> corners;
  for (vtkIdType t = 0; t < triangles; ++t)
  {
    surface->GetPolys()->GetCellAtId(t, corners);
    std::copy(corners->begin(), corners->end(), &this->Triangles[3 * t]);
    this->TrianglePatch[t] = static_cast<vtkIdType>(patch->GetComponent(t, 0));
    domain->GetTuple(t, &this->TriangleDomain[6 * t]);
  }
  this->BuildChords(surface);
  if (!this->ErrorMessage.empty())
  {
    return false;
  }
  this->BuildPatchInverses();
  this->BuildDomainGrids();
  double bounds[6];
  surface->GetPoints()->GetBounds(bounds);
  this->CoordinateScale = 0.0;
  for (double b : bounds)
  {
    this->CoordinateScale = std::max(this->CoordinateScale, std::abs(b));
  }
  return true;
}

bool vtkFFDBlendedBinding::UseLimit(const vtkFFDBlendedLimit& limit, const double* patchPoints)
{
  if (limit.GetNumberOfFaces() != this->NumberOfPatches)
  {
    std::ostringstream why;
    why << "the limit surface has " << limit.GetNumberOfFaces() << " faces but the surface's '"
        << vtkFFDBindingArrays::PatchOffsetsName << "' describes " << this->NumberOfPatches
        << " patches";
    this->ErrorMessage = why.str();
    return false;
  }
  this->Limit = &limit;
  this->LimitPatchPoints = patchPoints;
  limit.Frames(patchPoints, this->PatchFrames);
  this->BuildPatchInverses();
  return true;
}

void vtkFFDBlendedBinding::BuildPatchInverses()
{
  this->PatchInverses.resize(10 * this->NumberOfPatches);
  for (vtkIdType p = 0; p < this->NumberOfPatches; ++p)
  {
    const double* frame = &this->PatchFrames[9 * p];
    double* inverse = &this->PatchInverses[10 * p];
    vtkMath::Cross(frame + 3, frame + 6, inverse);
    vtkMath::Cross(frame + 6, frame, inverse + 3);
    vtkMath::Cross(frame, frame + 3, inverse + 6);
    inverse[9] = vtkMath::Dot(frame + 6, inverse + 6);
  }
}

inline bool vtkFFDBlendedBinding::ToPatchFrame(
  vtkIdType patch, const double offset[3], double local[3]) const
{
  const double* inverse = &this->PatchInverses[10 * patch];
  const double det = inverse[9];
  if (!(std::abs(det) > 0.0))
  {
    return false;
  }
  local[0] = vtkMath::Dot(offset, inverse) / det;
  local[1] = vtkMath::Dot(offset, inverse + 3) / det;
  local[2] = vtkMath::Dot(offset, inverse + 6) / det;
  return true;
}

inline double vtkFFDBlendedBinding::RankBound(
  const double p[3], vtkIdType chord, double h, double slack) const
{
  const double* sphere = &this->ChordSphere[4 * chord];
  const double beyondSphere = std::sqrt(vtkMath::Distance2BetweenPoints(p, sphere)) - sphere[3];
  return RankOf(std::max(0.0, std::max(h, beyondSphere) - slack), h);
}

inline double vtkFFDBlendedBinding::PlaneDistance(const double p[3], vtkIdType chord) const
{
  const double* n = &this->ChordNormal[3 * chord];
  const double* a = this->Chords.GetPoint(this->Chords.GetTriangle(chord)[0]);
  return std::abs((p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1] + (p[2] - a[2]) * n[2]);
}

/**
 * The K + 1 best-ranked chord triangles within a radius of a point, and how many chords that
 * radius holds, in one search that narrows as it goes. Candidates are appended; when 2 (K + 1)
 * have gathered, the best K + 1 stay and the worst of them bounds the rest: a chord farther
 * than that rank ranks behind it (a rank is at least the distance), so the search shrinks to
 * that distance and skips a chord whose plane is already too far, or whose rank, bounded below
 * from its plane and its bounding sphere, is too high, before measuring it. The kept candidates
 * are those a ranking of every chord in the radius would put first. The comparisons carry a
 * slack far above the rounding of the distances, so that nothing a full ranking would keep is
 * skipped.
 */
class vtkFFDBlendedBinding::CandidateSearch : public vtkFFDSurfaceLocator::Visitor
{
public:
  CandidateSearch(const vtkFFDBlendedBinding& binding, const double p[3], double radius,
    int maximumAnchors, std::vector<Candidate>& best)
    : Binding(binding)
    , Point(p)
    , Radius(radius)
    , Keep(static_cast<std::size_t>(maximumAnchors) + 1)
    , Slack(1e-12 * (std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]) + binding.CoordinateScale))
    , Reach(radius + this->Slack)
    , Best(best)
  {
    this->Best.clear();
  }

  double Visit(vtkIdType chord) override
  {
    const double h = this->Binding.PlaneDistance(this->Point, chord);
    if (h > this->Reach ||
      (this->Bounded &&
        this->Binding.RankBound(this->Point, chord, h, this->Slack) > this->WorstKept))
    {
      return this->Reach;
    }
    Candidate candidate;
    const double distance2 =
      this->Binding.Chords.Distance2ToTriangle(this->Point, chord, this->Weights);
    if (!(distance2 <= this->Radius * this->Radius))
    {
      return this->Reach;
    }
    ++this->InRadius;
    candidate.Foot.Triangle = chord;
    candidate.Foot.Weights[0] = this->Weights[0];
    candidate.Foot.Weights[1] = this->Weights[1];
    candidate.Foot.Distance2 = distance2;
    candidate.Rank = RankOf(std::sqrt(distance2), h);
    this->Best.push_back(candidate);
    if (this->Best.size() == 2 * this->Keep)
    {
      this->KeepBest();
      const double worst = this->Best.back().Rank;
      this->Bounded = true;
      this->WorstKept = worst * (1.0 + 1e-9) + this->Slack;
      this->Reach = std::min(this->Radius, worst) + this->Slack;
    }
    return this->Reach;
  }

  /** The kept candidates, best first. */
  void Sort()
  {
    this->KeepBest();
    std::sort(this->Best.begin(), this->Best.end(), Before());
  }

  vtkIdType InRadius = 0;

private:
  /** Keep the K + 1 best, the worst of them last. */
  void KeepBest()
  {
    if (this->Best.size() > this->Keep)
    {
      std::nth_element(
        this->Best.begin(), this->Best.begin() + (this->Keep - 1), this->Best.end(), Before());
      this->Best.resize(this->Keep);
    }
  }

  const vtkFFDBlendedBinding& Binding;
  const double* Point;
  const double Radius;
  const std::size_t Keep;
  const double Slack;
  double Reach;           // how far a chord can be and still count, with the slack
  bool Bounded = false;   // K + 1 are kept: WorstKept bounds the ranks that count
  double WorstKept = 0.0; // the worst kept rank, with the slack
  std::vector<Candidate>& Best;
  double Weights[3];
};

void vtkFFDBlendedBinding::BuildChords(vtkPolyData* surface)
{
  vtkDataArray* offsets = vtkDataArray::SafeDownCast(
    surface->GetFieldData()->GetAbstractArray(vtkFFDBindingArrays::PatchOffsetsName));
  vtkDataArray* corners = vtkDataArray::SafeDownCast(
    surface->GetFieldData()->GetAbstractArray(vtkFFDBindingArrays::PatchCornersName));
  vtkNew<vtkCellArray> fans;
  this->NumberOfPatches = offsets->GetNumberOfTuples() - 1;
  this->PatchFrames.clear();
  this->ChordPatch.clear();
  this->ChordDomain.clear();
  for (vtkIdType p = 0; p + 1 < offsets->GetNumberOfTuples(); ++p)
  {
    const vtkIdType begin = static_cast<vtkIdType>(offsets->GetComponent(p, 0));
    const vtkIdType n = static_cast<vtkIdType>(offsets->GetComponent(p + 1, 0)) - begin;
    const auto corner = [&](vtkIdType k)
    { return static_cast<vtkIdType>(corners->GetComponent(begin + k, 0)); };
    double frame[9], c0[3], c1[3], cLast[3];
    surface->GetPoint(corner(0), c0);
    surface->GetPoint(corner(1), c1);
    surface->GetPoint(corner(n - 1), cLast);
    vtkFFDSurfacePatches::Frame(c0, c1, cLast, frame);
    this->PatchFrames.insert(this->PatchFrames.end(), frame, frame + 9);
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      const vtkIdType fan[3] = { corner(0), corner(k), corner(k + 1) };
      fans->InsertNextCell(3, fan);
      this->ChordPatch.push_back(p);
      for (vtkIdType j : { vtkIdType(0), k, k + 1 })
      {
        double d[2];
        vtkFFDSurfacePatches::RegularCorner(n, j, d);
        this->ChordDomain.push_back(d[0]);
        this->ChordDomain.push_back(d[1]);
      }
    }
  }
  vtkNew<vtkPolyData> chords;
  chords->SetPoints(surface->GetPoints());
  chords->SetPolys(fans);
  if (!this->Chords.Build(chords))
  {
    this->ErrorMessage = "the chords of the surface patches: " + this->Chords.Error();
    return;
  }
  this->ChordArea.resize(this->ChordPatch.size());
  this->ChordNormal.clear();
  this->ChordSphere.resize(4 * this->ChordPatch.size());
  for (std::size_t c = 0; c < this->ChordPatch.size(); ++c)
  {
    const vtkIdType* corner = this->Chords.GetTriangle(static_cast<vtkIdType>(c));
    const double *a = this->Chords.GetPoint(corner[0]), *b = this->Chords.GetPoint(corner[1]),
                 *d = this->Chords.GetPoint(corner[2]);
    const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double e2[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
    double cross[3];
    vtkMath::Cross(e1, e2, cross);
    this->ChordArea[c] = 0.5 * vtkMath::Norm(cross);
    vtkMath::Normalize(cross);
    this->ChordNormal.insert(this->ChordNormal.end(), cross, cross + 3);
    double* sphere = &this->ChordSphere[4 * c];
    sphere[3] = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      sphere[i] = (a[i] + b[i] + d[i]) / 3.0;
    }
    for (const double* corner : { a, b, d })
    {
      sphere[3] = std::max(sphere[3], std::sqrt(vtkMath::Distance2BetweenPoints(corner, sphere)));
    }
  }
}

void vtkFFDBlendedBinding::BuildDomainGrids()
{
  const vtkIdType patches = this->NumberOfPatches;
  std::vector<vtkIdType> perPatch(patches, 0);
  for (vtkIdType p : this->TrianglePatch)
  {
    ++perPatch[p];
  }
  this->GridSize.resize(patches);
  this->GridStart.assign(patches + 1, 0);
  for (vtkIdType p = 0; p < patches; ++p)
  {
    this->GridSize[p] =
      std::max(1, static_cast<int>(std::ceil(std::sqrt(0.5 * static_cast<double>(perPatch[p])))));
    this->GridStart[p + 1] = this->GridStart[p] + this->GridSize[p] * this->GridSize[p];
  }
  // Two passes: count the triangles of each cell, then fill.
  this->CellOffsets.assign(this->GridStart[patches] + 1, 0);
  const auto forEachCell = [&](vtkIdType t, auto&& visit)
  {
    const vtkIdType p = this->TrianglePatch[t];
    const double* d = &this->TriangleDomain[6 * t];
    int x0, x1, y0, y1;
    CellRange(
      std::min({ d[0], d[2], d[4] }), std::max({ d[0], d[2], d[4] }), this->GridSize[p], x0, x1);
    CellRange(
      std::min({ d[1], d[3], d[5] }), std::max({ d[1], d[3], d[5] }), this->GridSize[p], y0, y1);
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        visit(this->GridStart[p] + x + this->GridSize[p] * y);
      }
    }
  };
  const vtkIdType triangles = static_cast<vtkIdType>(this->TrianglePatch.size());
  for (vtkIdType t = 0; t < triangles; ++t)
  {
    forEachCell(t, [&](vtkIdType cell) { ++this->CellOffsets[cell + 1]; });
  }
  std::partial_sum(this->CellOffsets.begin(), this->CellOffsets.end(), this->CellOffsets.begin());
  this->CellTriangles.resize(this->CellOffsets.back());
  std::vector<vtkIdType> fill(this->CellOffsets.begin(), this->CellOffsets.end() - 1);
  for (vtkIdType t = 0; t < triangles; ++t)
  {
    forEachCell(t, [&](vtkIdType cell) { this->CellTriangles[fill[cell]++] = t; });
  }
}

inline vtkIdType vtkFFDBlendedBinding::Locate(
  vtkIdType patch, const double domain[2], double weights[3]) const
{
  if (patch >= static_cast<vtkIdType>(this->GridSize.size()))
  {
    return -1;
  }
  const int size = this->GridSize[patch];
  int x, y, unused;
  CellRange(domain[0], domain[0], size, x, unused);
  CellRange(domain[1], domain[1], size, y, unused);
  const vtkIdType cell = this->GridStart[patch] + x + size * y;
  // The triangle that holds the point best: on a shared edge either one, to rounding.
  vtkIdType best = -1;
  double bestInside = -VTK_DOUBLE_MAX;
  for (vtkIdType k = this->CellOffsets[cell]; k < this->CellOffsets[cell + 1]; ++k)
  {
    const vtkIdType t = this->CellTriangles[k];
    double w[3];
    Barycentric2D(&this->TriangleDomain[6 * t], domain, w);
    const double inside = std::min({ w[0], w[1], w[2] });
    if (inside > bestInside)
    {
      bestInside = inside;
      best = t;
      std::copy(w, w + 3, weights);
    }
  }
  if (best >= 0)
  {
    // Clamp what rounding put a hair outside.
    double sum = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      weights[k] = std::max(0.0, weights[k]);
      sum += weights[k];
    }
    for (int k = 0; k < 3; ++k)
    {
      weights[k] /= sum;
    }
  }
  return best;
}

inline vtkIdType vtkFFDBlendedBinding::LocateFrom(
  vtkIdType last, vtkIdType patch, const double domain[2], double weights[3]) const
{
  // Well inside `last`, the point is outside every other triangle of the patch (they do not
  // overlap), so Locate() would pick `last` too, with these weights, which need no clamping.
  constexpr double wellInside = 1e-9;
  if (last >= 0)
  {
    Barycentric2D(&this->TriangleDomain[6 * last], domain, weights);
    if (std::min({ weights[0], weights[1], weights[2] }) > wellInside)
    {
      const double sum = weights[0] + weights[1] + weights[2];
      for (int k = 0; k < 3; ++k)
      {
        weights[k] /= sum;
      }
      return last;
    }
  }
  return this->Locate(patch, domain, weights);
}

bool vtkFFDBlendedBinding::BindPoint(const double p[3], double width, int maximumAnchors,
  vtkIdType& hint, Scratch& scratch, const Anchors& anchors) const
{
  vtkFFDSurfaceLocator::Nearest nearest;
  std::fill(anchors.Triangle, anchors.Triangle + maximumAnchors, -1);
  std::fill(anchors.Barycentric, anchors.Barycentric + 2 * maximumAnchors, 0.0);
  std::fill(anchors.Local, anchors.Local + 3 * maximumAnchors, 0.0);
  std::fill(anchors.Weight, anchors.Weight + maximumAnchors, 0.0);
  if (!this->Chords.FindNearest(p, hint, nearest))
  {
    return false;
  }
  hint = nearest.Triangle;
  scratch.LastTriangle.resize(this->ChordPatch.size(), -1);
  // The ranking distance: d (d / h)^4, h the distance to the chord's plane. A foot clamped to
  // a chord's edge or corner (h < d) ranks behind one inside its chord: the neighbours of a
  // point's own chord on one sheet, which would place it about alike, do not crowd out the
  // other sheets. Continuous in the point, like d and h.
  const double nearestRank =
    RankOf(std::sqrt(nearest.Distance2), this->PlaneDistance(p, nearest.Triangle));
  std::vector<Candidate>& ranked = scratch.Best;
  CandidateSearch search(*this, p, (1.0 + width) * nearestRank, maximumAnchors, ranked);
  this->Chords.VisitWithin(p, (1.0 + width) * nearestRank, search);
  search.Sort();
  if (search.InRadius == 0)
  {
    ranked.assign(1, Candidate{ nearestRank, nearest });
  }
  const double d0 = ranked[0].Rank;
  std::size_t count = ranked.size();
  double scale = width * d0;
  if (search.InRadius > maximumAnchors)
  {
    scale = std::min(scale, ranked[maximumAnchors].Rank - d0);
    count = maximumAnchors;
  }
  int used = 0;
  double total = 0.0;
  for (std::size_t j = 0; j < count; ++j)
  {
    const vtkFFDSurfaceLocator::Nearest& chord = ranked[j].Foot;
    const double t =
      scale > 0.0 ? (ranked[j].Rank - d0) / scale : (ranked[j].Rank > d0 ? 1.0 : 0.0);
    const double falloff = t < 1.0 ? (1.0 - t * t) * (1.0 - t * t) : 0.0;
    const double weight = this->ChordArea[chord.Triangle] * falloff;
    if (!(weight > 0.0))
    {
      continue;
    }
    // The chord's nearest point, in the patch's domain, then on the surface.
    const double b[3] = { chord.Weights[0], chord.Weights[1],
      1.0 - chord.Weights[0] - chord.Weights[1] };
    const double* d = &this->ChordDomain[6 * chord.Triangle];
    const double domain[2] = { b[0] * d[0] + b[1] * d[2] + b[2] * d[4],
      b[0] * d[1] + b[1] * d[3] + b[2] * d[5] };
    double onSurface[3];
    vtkIdType triangle;
    double offset[3];
    if (this->Limit)
    {
      // Limit anchors: the domain point's limit patch, (s, t) and limit point.
      triangle =
        this->Limit->ToLimit(this->ChordPatch[chord.Triangle], domain, onSurface[0], onSurface[1]);
      if (triangle < 0)
      {
        continue;
      }
      double q[3];
      this->Limit->Point(
        this->LimitPatchPoints, static_cast<int>(triangle), onSurface[0], onSurface[1], q);
      for (int i = 0; i < 3; ++i)
      {
        offset[i] = p[i] - q[i];
      }
    }
    else
    {
      vtkIdType& last = scratch.LastTriangle[chord.Triangle];
      triangle = this->LocateFrom(last, this->ChordPatch[chord.Triangle], domain, onSurface);
      if (triangle < 0)
      {
        continue;
      }
      last = triangle;
      const vtkIdType* corner = &this->Triangles[3 * triangle];
      for (int i = 0; i < 3; ++i)
      {
        offset[i] = p[i] -
          (onSurface[0] * this->Chords.GetPoint(corner[0])[i] +
            onSurface[1] * this->Chords.GetPoint(corner[1])[i] +
            onSurface[2] * this->Chords.GetPoint(corner[2])[i]);
      }
    }
    if (!this->ToPatchFrame(this->ChordPatch[chord.Triangle], offset, anchors.Local + 3 * used))
    {
      continue;
    }
    anchors.Triangle[used] = triangle;
    anchors.Barycentric[2 * used] = onSurface[0];
    anchors.Barycentric[2 * used + 1] = onSurface[1];
    anchors.Weight[used] = weight;
    total += weight;
    ++used;
  }
  for (int j = 0; j < used; ++j)
  {
    anchors.Weight[j] /= total;
  }
  std::fill(anchors.Local + 3 * used, anchors.Local + 3 * maximumAnchors, 0.0);
  return used > 0;
}

vtkIdType vtkFFDBlendedBinding::BindAll(vtkAlgorithm* algorithm, vtkDataArray* coordinates,
  const std::vector<vtkIdType>& order, double width, int maximumAnchors, const Anchors& all,
  vtkIdType& firstFailure) const
{
  std::atomic<vtkIdType> failures{ 0 }, first{ VTK_ID_MAX };
  const vtkIdType k = maximumAnchors;
  vtkFFDThreading::ForInBlocks(algorithm, static_cast<vtkIdType>(order.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      Scratch scratch;
      vtkIdType hint = -1; // the previous point's nearest chord, near in space
      for (vtkIdType o = begin; o < end; ++o)
      {
        const vtkIdType i = order[o];
        double p[3];
        coordinates->GetTuple(i, p);
        const Anchors anchors{ all.Triangle + k * i, all.Barycentric + 2 * k * i,
          all.Local + 3 * k * i, all.Weight + k * i };
        if (!this->BindPoint(p, width, maximumAnchors, hint, scratch, anchors))
        {
          ++failures;
          vtkIdType known = first.load();
          while (i < known && !first.compare_exchange_weak(known, i))
          {
          }
        }
      }
    });
  firstFailure = first;
  return failures;
}
