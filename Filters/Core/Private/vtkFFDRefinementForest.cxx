// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDRefinementForest.h"

#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkMath.h"

#include <algorithm>

vtkFFDRefinementForest::vtkFFDRefinementForest()
{
  this->Rest->SetNumberOfComponents(3);
}

vtkFFDRefinementForest::~vtkFFDRefinementForest() = default;

void vtkFFDRefinementForest::ResetPoints(vtkDoubleArray* inputPoints)
{
  this->Rest->DeepCopy(inputPoints);
  this->InputPoints = inputPoints->GetNumberOfTuples();
  this->FirstPending = this->InputPoints;
  this->Parents.clear();
  this->Levels.clear();
  this->Midpoints.clear();
  this->Centroids.clear();
  this->ResetCells(this->MaximumLevel);
}

vtkIdType vtkFFDRefinementForest::GetNumberOfPoints() const
{
  return this->Rest->GetNumberOfTuples();
}

void vtkFFDRefinementForest::GetParents(vtkIdType point, vtkIdType& a, vtkIdType& b) const
{
  const vtkIdType k = point - this->InputPoints;
  a = this->Parents[2 * k];
  b = this->Parents[2 * k + 1];
}

int vtkFFDRefinementForest::PointLevel(vtkIdType point) const
{
  return point < this->InputPoints ? 0 : this->Levels[point - this->InputPoints];
}

const vtkFFDRefinementForest::Midpoint* vtkFFDRefinementForest::FindMidpoint(
  vtkIdType a, vtkIdType b) const
{
  const auto found = this->Midpoints.find(Edge(a, b));
  return found == this->Midpoints.end() ? nullptr : &found->second;
}

vtkIdType vtkFFDRefinementForest::MidpointOf(vtkIdType a, vtkIdType b)
{
  const Edge edge(a, b);
  const auto found = this->Midpoints.find(edge);
  if (found != this->Midpoints.end())
  {
    return found->second.Point;
  }
  double p[3], q[3];
  this->Rest->GetTypedTuple(edge.A, p);
  this->Rest->GetTypedTuple(edge.B, q);
  const double middle[3] = { 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) };
  const vtkIdType point =
    this->NewPoint(middle, edge.A, edge.B, std::max(this->PointLevel(a), this->PointLevel(b)) + 1);
  this->Midpoints.emplace(edge, Midpoint{ point, false });
  return point;
}

vtkIdType vtkFFDRefinementForest::NewPoint(
  const double rest[3], vtkIdType a, vtkIdType b, int level)
{
  const vtkIdType point = this->GetNumberOfPoints();
  this->Rest->InsertNextTypedTuple(rest);
  this->Parents.push_back(a);
  this->Parents.push_back(b);
  this->Levels.push_back(static_cast<unsigned char>(std::min(level, 255)));
  return point;
}

vtkIdType vtkFFDRefinementForest::CentroidOf(vtkIdType a, vtkIdType b, vtkIdType c)
{
  const Triple triple(a, b, c);
  const auto found = this->Centroids.find(triple);
  if (found != this->Centroids.end())
  {
    return found->second;
  }
  double p[3][3];
  for (int k = 0; k < 3; ++k)
  {
    this->Rest->GetTypedTuple(triple.Id[k], p[k]);
  }
  const double centroid[3] = { (p[0][0] + p[1][0] + p[2][0]) / 3.0,
    (p[0][1] + p[1][1] + p[2][1]) / 3.0, (p[0][2] + p[1][2] + p[2][2]) / 3.0 };
  // A test point only: its point arrays (the mean of two corners) are never written out.
  const vtkIdType point = this->NewPoint(centroid, triple.Id[0], triple.Id[1], 255);
  this->Centroids.emplace(triple, point);
  return point;
}

bool vtkFFDRefinementForest::IsSplit(vtkIdType a, vtkIdType b) const
{
  const Midpoint* midpoint = this->FindMidpoint(a, b);
  return midpoint && midpoint->Split;
}

bool vtkFFDRefinementForest::IsFrozen(vtkIdType a, vtkIdType b) const
{
  return !this->Frozen.empty() && this->Frozen.count(Edge(a, b)) > 0;
}

bool vtkFFDRefinementForest::ParentEdge(vtkIdType a, vtkIdType b, vtkIdType& p, vtkIdType& q) const
{
  for (int side = 0; side < 2; ++side)
  {
    const vtkIdType end = side == 0 ? a : b;
    const vtkIdType middle = side == 0 ? b : a;
    if (middle >= this->InputPoints)
    {
      this->GetParents(middle, p, q);
      if (p == end || q == end)
      {
        return true;
      }
    }
  }
  return false;
}

void vtkFFDRefinementForest::ResetCells(int maximumLevel)
{
  this->MaximumLevel = maximumLevel;
  for (auto& entry : this->Midpoints)
  {
    entry.second.Split = false;
  }
  this->Frozen.clear();
  this->Faces.clear();
  this->Triangles.clear();
  this->Polygons.clear();
  this->PolygonIds.clear();
  this->Polylines.clear();
  this->PolylineIds.clear();
  this->GreenQueue.clear();
}

void vtkFFDRefinementForest::AddFace(vtkIdType a, vtkIdType b, FaceRef face)
{
  this->Faces[Edge(a, b)].push_back(face);
}

void vtkFFDRefinementForest::RemoveFace(vtkIdType a, vtkIdType b, FaceRef face)
{
  const auto found = this->Faces.find(Edge(a, b));
  if (found == this->Faces.end())
  {
    return;
  }
  auto& faces = found->second;
  faces.erase(std::remove(faces.begin(), faces.end(), face), faces.end());
  if (faces.empty())
  {
    this->Faces.erase(found);
  }
}

void vtkFFDRefinementForest::AddTriangleFaces(vtkIdType triangle)
{
  const vtkIdType* c = this->Triangles[triangle].Corner;
  for (int k = 0; k < 3; ++k)
  {
    this->AddFace(c[k], c[(k + 1) % 3], triangle);
  }
}

vtkIdType vtkFFDRefinementForest::AddTriangle(vtkIdType a, vtkIdType b, vtkIdType c)
{
  const vtkIdType index = static_cast<vtkIdType>(this->Triangles.size());
  this->Triangles.push_back(Triangle{ { a, b, c }, -1, 0, false });
  this->AddTriangleFaces(index);
  return index;
}

vtkIdType vtkFFDRefinementForest::AddPolygon(const vtkIdType* ids, vtkIdType count)
{
  const vtkIdType index = static_cast<vtkIdType>(this->Polygons.size());
  this->Polygons.push_back(
    Polygon{ static_cast<vtkIdType>(this->PolygonIds.size()), count, -1, false });
  this->PolygonIds.insert(this->PolygonIds.end(), ids, ids + count);
  for (vtkIdType k = 0; k < count; ++k)
  {
    this->AddFace(ids[k], ids[(k + 1) % count], ~index);
  }
  return index;
}

vtkIdType vtkFFDRefinementForest::AddPolyline(const vtkIdType* ids, vtkIdType count)
{
  const vtkIdType index = static_cast<vtkIdType>(this->Polylines.size());
  this->Polylines.push_back(Polyline{ static_cast<vtkIdType>(this->PolylineIds.size()), count });
  this->PolylineIds.insert(this->PolylineIds.end(), ids, ids + count);
  return index;
}

void vtkFFDRefinementForest::FreezeEdge(vtkIdType a, vtkIdType b)
{
  if (a != b)
  {
    this->Frozen.insert(Edge(a, b));
  }
}

bool vtkFFDRefinementForest::CanRefine(const Triangle& triangle) const
{
  if (triangle.FirstChild >= 0 || triangle.Level >= this->MaximumLevel)
  {
    return false;
  }
  const vtkIdType* c = triangle.Corner;
  return !this->IsFrozen(c[0], c[1]) && !this->IsFrozen(c[1], c[2]) && !this->IsFrozen(c[2], c[0]);
}

bool vtkFFDRefinementForest::PrepareSplit(vtkIdType a, vtkIdType b)
{
  if (this->IsFrozen(a, b) ||
    std::max(this->PointLevel(a), this->PointLevel(b)) >= this->MaximumLevel)
  {
    return false;
  }
  vtkIdType p, q;
  // A half of a split edge: the coarser faces that still hold the whole edge go first, so no
  // leaf ever has an edge split twice.
  return !this->ParentEdge(a, b, p, q) || !this->IsSplit(p, q) || this->ReleaseEdge(p, q);
}

bool vtkFFDRefinementForest::ReleaseEdge(vtkIdType a, vtkIdType b)
{
  for (;;)
  {
    const auto found = this->Faces.find(Edge(a, b));
    if (found == this->Faces.end())
    {
      return true;
    }
    const FaceRef face = found->second.front();
    if (face < 0)
    {
      this->SplitIntoFan(~face);
    }
    else if (!this->Refine(face))
    {
      return false;
    }
  }
}

void vtkFFDRefinementForest::Split(vtkIdType a, vtkIdType b)
{
  this->Midpoints.find(Edge(a, b))->second.Split = true;
  const auto faces = this->Faces.find(Edge(a, b));
  if (faces != this->Faces.end())
  {
    for (const FaceRef face : faces->second)
    {
      if (face >= 0)
      {
        this->Triangles[face].Good = false; // written otherwise now: test it again
        this->GreenQueue.push_back(face);
      }
      else
      {
        this->Polygons[~face].Good = false;
      }
    }
  }
}

bool vtkFFDRefinementForest::Refine(vtkIdType triangle)
{
  if (!this->CanRefine(this->Triangles[triangle]))
  {
    return false;
  }
  const vtkIdType c[3] = { this->Triangles[triangle].Corner[0], this->Triangles[triangle].Corner[1],
    this->Triangles[triangle].Corner[2] };
  for (int k = 0; k < 3; ++k)
  {
    if (!this->IsSplit(c[k], c[(k + 1) % 3]) && !this->PrepareSplit(c[k], c[(k + 1) % 3]))
    {
      return false;
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    this->RemoveFace(c[k], c[(k + 1) % 3], triangle);
  }
  vtkIdType m[3];
  for (int k = 0; k < 3; ++k)
  {
    m[k] = this->MidpointOf(c[k], c[(k + 1) % 3]);
    this->Split(c[k], c[(k + 1) % 3]);
  }
  const int level = this->Triangles[triangle].Level + 1;
  const vtkIdType first = static_cast<vtkIdType>(this->Triangles.size());
  this->Triangles[triangle].FirstChild = first;
  this->Triangles.push_back(Triangle{ { c[0], m[0], m[2] }, -1, level, false });
  this->Triangles.push_back(Triangle{ { m[0], c[1], m[1] }, -1, level, false });
  this->Triangles.push_back(Triangle{ { m[2], m[1], c[2] }, -1, level, false });
  this->Triangles.push_back(Triangle{ { m[0], m[1], m[2] }, -1, level, false });
  for (vtkIdType child = first; child < first + 4; ++child)
  {
    this->AddTriangleFaces(child);
  }
  return true;
}

bool vtkFFDRefinementForest::SplitPiece(vtkIdType a, vtkIdType b)
{
  if (!this->PrepareSplit(a, b))
  {
    return false;
  }
  this->MidpointOf(a, b);
  this->Split(a, b);
  return true;
}

void vtkFFDRefinementForest::SplitIntoFan(vtkIdType polygon)
{
  const Polygon p = this->Polygons[polygon];
  const vtkIdType* ids = &this->PolygonIds[p.Offset];
  for (vtkIdType k = 0; k < p.Count; ++k)
  {
    this->RemoveFace(ids[k], ids[(k + 1) % p.Count], ~polygon);
  }
  const vtkIdType first = static_cast<vtkIdType>(this->Triangles.size());
  this->Polygons[polygon].FirstTriangle = first;
  for (vtkIdType k = 1; k + 1 < p.Count; ++k)
  {
    const vtkIdType triangle = this->AddTriangle(this->PolygonIds[p.Offset],
      this->PolygonIds[p.Offset + k], this->PolygonIds[p.Offset + k + 1]);
    this->GreenQueue.push_back(triangle);
  }
}

vtkIdType vtkFFDRefinementForest::CloseGreenTriangles()
{
  vtkIdType refined = 0;
  while (!this->GreenQueue.empty())
  {
    const vtkIdType t = this->GreenQueue.back();
    this->GreenQueue.pop_back();
    const Triangle& triangle = this->Triangles[t];
    if (!this->CanRefine(triangle))
    {
      continue;
    }
    const vtkIdType* c = triangle.Corner;
    const int split = int(this->IsSplit(c[0], c[1])) + int(this->IsSplit(c[1], c[2])) +
      int(this->IsSplit(c[2], c[0]));
    refined += split >= 2 && this->Refine(t);
  }
  return refined;
}

int vtkFFDRefinementForest::LeafPattern(const Triangle& triangle, vtkIdType corners[12]) const
{
  int written = 0;
  vtkIdType c[3], m[3];
  int split = 0, first = 0;
  for (int k = 0; k < 3; ++k)
  {
    const Midpoint* midpoint = this->FindMidpoint(triangle.Corner[k], triangle.Corner[(k + 1) % 3]);
    m[k] = midpoint && midpoint->Split ? midpoint->Point : -1;
    split += m[k] >= 0;
  }
  // Rotate so that edge 0 is the split one (one split) or the unsplit one is edge 2 (two).
  for (int k = 0; k < 3; ++k)
  {
    if ((split == 1 && m[k] >= 0) || (split == 2 && m[(k + 2) % 3] < 0))
    {
      first = k;
    }
  }
  const vtkIdType rotated[3] = { m[first], m[(first + 1) % 3], m[(first + 2) % 3] };
  for (int k = 0; k < 3; ++k)
  {
    c[k] = triangle.Corner[(first + k) % 3];
    m[k] = rotated[k];
  }
  auto add = [&](vtkIdType a, vtkIdType b, vtkIdType d)
  {
    corners[written++] = a;
    corners[written++] = b;
    corners[written++] = d;
  };
  switch (split)
  {
    case 0:
      add(c[0], c[1], c[2]);
      break;
    case 1:
      add(c[0], m[0], c[2]);
      add(m[0], c[1], c[2]);
      break;
    case 2:
    {
      add(m[0], c[1], m[1]);
      // The quad c0 m0 m1 c2 along its shorter diagonal at rest.
      double p0[3], p1[3], q0[3], q1[3];
      this->Rest->GetTypedTuple(c[0], p0);
      this->Rest->GetTypedTuple(m[1], p1);
      this->Rest->GetTypedTuple(m[0], q0);
      this->Rest->GetTypedTuple(c[2], q1);
      if (vtkMath::Distance2BetweenPoints(p0, p1) <= vtkMath::Distance2BetweenPoints(q0, q1))
      {
        add(c[0], m[0], m[1]);
        add(c[0], m[1], c[2]);
      }
      else
      {
        add(c[0], m[0], c[2]);
        add(m[0], m[1], c[2]);
      }
      break;
    }
    default:
      add(c[0], m[0], m[2]);
      add(m[0], c[1], m[1]);
      add(m[2], m[1], c[2]);
      add(m[0], m[1], m[2]);
      break;
  }
  return written;
}

void vtkFFDRefinementForest::ForEachLeafTest(const Triangle& triangle,
  const std::function<void(vtkIdType, vtkIdType)>& visit,
  const std::function<void(vtkIdType, vtkIdType, vtkIdType)>& visitTriangle) const
{
  vtkIdType corners[12];
  const int count = this->LeafPattern(triangle, corners);
  Edge seen[12] = { Edge(-1, -1), Edge(-1, -1), Edge(-1, -1), Edge(-1, -1), Edge(-1, -1),
    Edge(-1, -1), Edge(-1, -1), Edge(-1, -1), Edge(-1, -1), Edge(-1, -1), Edge(-1, -1),
    Edge(-1, -1) };
  int seenCount = 0;
  const vtkIdType* c = triangle.Corner;
  for (int t = 0; t < count; t += 3)
  {
    visitTriangle(corners[t], corners[t + 1], corners[t + 2]);
    for (int k = 0; k < 3; ++k)
    {
      const Edge edge(corners[t + k], corners[t + (k + 1) % 3]);
      // The halves of a split edge are the finer neighbour's to test.
      vtkIdType p, q;
      const bool half = this->ParentEdge(edge.A, edge.B, p, q) &&
        ((Edge(p, q) == Edge(c[0], c[1])) || (Edge(p, q) == Edge(c[1], c[2])) ||
          (Edge(p, q) == Edge(c[2], c[0])));
      if (!half && std::find(seen, seen + seenCount, edge) == seen + seenCount)
      {
        seen[seenCount++] = edge;
        visit(edge.A, edge.B);
      }
    }
  }
}

void vtkFFDRefinementForest::ForEachPolygonTest(
  const Polygon& polygon, const std::function<void(vtkIdType, vtkIdType)>& visit) const
{
  const vtkIdType* ids = &this->PolygonIds[polygon.Offset];
  for (vtkIdType k = 0; k < polygon.Count; ++k)
  {
    if (!this->IsSplit(ids[k], ids[(k + 1) % polygon.Count]))
    {
      visit(ids[k], ids[(k + 1) % polygon.Count]);
    }
  }
  for (vtkIdType k = 2; k + 1 < polygon.Count; ++k)
  {
    visit(ids[0], ids[k]);
  }
}

void vtkFFDRefinementForest::ForEachPieceTest(
  vtkIdType a, vtkIdType b, const std::function<void(vtkIdType, vtkIdType)>& visit) const
{
  const Midpoint* midpoint = this->FindMidpoint(a, b);
  if (midpoint && midpoint->Split)
  {
    this->ForEachPieceTest(a, midpoint->Point, visit);
    this->ForEachPieceTest(midpoint->Point, b, visit);
  }
  else if (!this->IsFrozen(a, b) &&
    std::max(this->PointLevel(a), this->PointLevel(b)) < this->MaximumLevel)
  {
    visit(a, b);
  }
}

void vtkFFDRefinementForest::MakeTestMidpoints()
{
  auto test = [this](vtkIdType a, vtkIdType b) { this->MidpointOf(a, b); };
  auto testTriangle = [this](vtkIdType a, vtkIdType b, vtkIdType c) { this->CentroidOf(a, b, c); };
  for (std::size_t t = 0; t < this->Triangles.size(); ++t)
  {
    if (!this->Triangles[t].Good && this->CanRefine(this->Triangles[t]))
    {
      this->ForEachLeafTest(this->Triangles[t], test, testTriangle);
    }
  }
  for (const Polygon& polygon : this->Polygons)
  {
    if (!polygon.Good && polygon.FirstTriangle < 0 && this->MaximumLevel > 0)
    {
      this->ForEachPolygonTest(polygon, test);
    }
  }
  for (const Polyline& line : this->Polylines)
  {
    for (vtkIdType k = 0; k + 1 < line.Count; ++k)
    {
      this->ForEachPieceTest(
        this->PolylineIds[line.Offset + k], this->PolylineIds[line.Offset + k + 1], test);
    }
  }
}

bool vtkFFDRefinementForest::IsBad(
  vtkIdType a, vtkIdType b, const double* deformed, double tolerance2) const
{
  const Midpoint* midpoint = this->FindMidpoint(a, b);
  const vtkIdType ends[2] = { a, b };
  return midpoint && this->Strays(midpoint->Point, ends, 2, deformed, tolerance2);
}

bool vtkFFDRefinementForest::Strays(
  vtkIdType point, const vtkIdType* ids, int count, const double* deformed, double tolerance2) const
{
  if (point >= this->FirstPending)
  {
    return false; // made during this pass: tested in the next one
  }
  double distance2 = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    double mean = 0.0;
    for (int k = 0; k < count; ++k)
    {
      mean += deformed[3 * ids[k] + i];
    }
    const double d = deformed[3 * point + i] - mean / count;
    distance2 += d * d;
  }
  return distance2 > tolerance2;
}

void vtkFFDRefinementForest::ForgetTests()
{
  for (Triangle& triangle : this->Triangles)
  {
    triangle.Good = false;
  }
  for (Polygon& polygon : this->Polygons)
  {
    polygon.Good = false;
  }
}

vtkIdType vtkFFDRefinementForest::RefinePass(const double* deformed, double tolerance)
{
  const double tolerance2 = tolerance * tolerance;
  vtkIdType changed = 0;
  bool bad = false, untested = false;
  auto check = [&](vtkIdType a, vtkIdType b)
  {
    const Midpoint* midpoint = this->FindMidpoint(a, b);
    untested = untested || !midpoint || midpoint->Point >= this->FirstPending;
    bad = bad || this->IsBad(a, b, deformed, tolerance2);
  };
  auto checkTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c)
  {
    const auto found = this->Centroids.find(Triple(a, b, c));
    const vtkIdType ids[3] = { a, b, c };
    untested = untested || found == this->Centroids.end() || found->second >= this->FirstPending;
    bad = bad ||
      (found != this->Centroids.end() && this->Strays(found->second, ids, 3, deformed, tolerance2));
  };
  // Only the cells that were there when the pass began: their test midpoints are bound.
  const std::size_t triangles = this->Triangles.size();
  for (std::size_t t = 0; t < triangles; ++t)
  {
    bad = untested = false;
    if (this->Triangles[t].Good || !this->CanRefine(this->Triangles[t]))
    {
      continue;
    }
    this->ForEachLeafTest(this->Triangles[t], check, checkTriangle);
    // Good until an edge of it is split (or the deformation changes: ForgetTests()).
    this->Triangles[t].Good = !bad && !untested;
    changed += bad && this->Refine(static_cast<vtkIdType>(t));
  }
  const std::size_t polygons = this->Polygons.size();
  for (std::size_t p = 0; p<polygons&& this->MaximumLevel> 0; ++p)
  {
    bad = untested = false;
    if (this->Polygons[p].Good || this->Polygons[p].FirstTriangle >= 0)
    {
      continue;
    }
    this->ForEachPolygonTest(this->Polygons[p], check);
    this->Polygons[p].Good = !bad && !untested;
    if (bad)
    {
      this->SplitIntoFan(static_cast<vtkIdType>(p));
      ++changed;
    }
  }
  std::vector<Edge> badPieces;
  for (const Polyline& line : this->Polylines)
  {
    for (vtkIdType k = 0; k + 1 < line.Count; ++k)
    {
      this->ForEachPieceTest(this->PolylineIds[line.Offset + k],
        this->PolylineIds[line.Offset + k + 1],
        [&](vtkIdType a, vtkIdType b)
        {
          if (this->IsBad(a, b, deformed, tolerance2))
          {
            badPieces.emplace_back(a, b);
          }
        });
    }
  }
  for (const Edge& piece : badPieces)
  {
    changed += !this->IsSplit(piece.A, piece.B) && this->SplitPiece(piece.A, piece.B);
  }
  return changed + this->CloseGreenTriangles();
}

void vtkFFDRefinementForest::WriteChain(vtkIdType a, vtkIdType b, std::vector<vtkIdType>& ids) const
{
  const Midpoint* midpoint = this->FindMidpoint(a, b);
  if (midpoint && midpoint->Split)
  {
    this->WriteChain(a, midpoint->Point, ids);
    ids.push_back(midpoint->Point);
    this->WriteChain(midpoint->Point, b, ids);
  }
}

void vtkFFDRefinementForest::WriteTriangle(vtkIdType index, const Emitter& emit) const
{
  const Triangle& triangle = this->Triangles[index];
  if (triangle.FirstChild >= 0)
  {
    for (vtkIdType child = triangle.FirstChild; child < triangle.FirstChild + 4; ++child)
    {
      this->WriteTriangle(child, emit);
    }
    return;
  }
  vtkIdType corners[12];
  const int count = this->LeafPattern(triangle, corners);
  for (int t = 0; t < count; t += 3)
  {
    emit(VTK_TRIANGLE, corners + t, 3);
  }
}

void vtkFFDRefinementForest::WritePolygon(
  vtkIdType index, int unchangedType, const Emitter& emit) const
{
  const Polygon& polygon = this->Polygons[index];
  if (polygon.FirstTriangle >= 0)
  {
    for (vtkIdType k = 0; k + 2 < polygon.Count; ++k)
    {
      this->WriteTriangle(polygon.FirstTriangle + k, emit);
    }
    return;
  }
  const vtkIdType* corners = &this->PolygonIds[polygon.Offset];
  std::vector<vtkIdType> ids;
  for (vtkIdType k = 0; k < polygon.Count; ++k)
  {
    ids.push_back(corners[k]);
    this->WriteChain(corners[k], corners[(k + 1) % polygon.Count], ids);
  }
  const vtkIdType count = static_cast<vtkIdType>(ids.size());
  emit(count == polygon.Count ? unchangedType : VTK_POLYGON, ids.data(), count);
}

void vtkFFDRefinementForest::WritePolyline(
  vtkIdType index, int unchangedType, const Emitter& emit) const
{
  const Polyline& line = this->Polylines[index];
  const vtkIdType* points = &this->PolylineIds[line.Offset];
  std::vector<vtkIdType> ids{ points[0] };
  for (vtkIdType k = 0; k + 1 < line.Count; ++k)
  {
    this->WriteChain(points[k], points[k + 1], ids);
    ids.push_back(points[k + 1]);
  }
  const vtkIdType count = static_cast<vtkIdType>(ids.size());
  emit(count == line.Count ? unchangedType : VTK_POLY_LINE, ids.data(), count);
}
