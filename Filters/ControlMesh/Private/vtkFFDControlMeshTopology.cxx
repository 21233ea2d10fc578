// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDControlMeshTopology.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <numeric>
#include <sstream>

namespace
{
constexpr std::uint64_t FnvOffset = 1469598103934665603ull;
constexpr std::uint64_t FnvPrime = 1099511628211ull;

void HashValue(std::uint64_t& hash, std::uint64_t value)
{
  for (int byte = 0; byte < 8; ++byte)
  {
    hash ^= (value >> (8 * byte)) & 0xffu;
    hash *= FnvPrime;
  }
}

/// One face side of an undirected edge: the edge (low, high), the face, and whether the face
/// walks it from low to high.
struct EdgeUse
{
  vtkIdType Low;
  vtkIdType High;
  vtkIdType Face;
  bool Forward;
  bool operator<(const EdgeUse& other) const
  {
    return Low != other.Low ? Low < other.Low
                            : (High != other.High ? High < other.High : Face < other.Face);
  }
};

/// Smallest union-find, for the faces around one vertex.
struct DisjointSets
{
  std::vector<int> Parent;
  explicit DisjointSets(int size)
    : Parent(size)
  {
    std::iota(Parent.begin(), Parent.end(), 0);
  }
  int Find(int i)
  {
    while (Parent[i] != i)
    {
      i = Parent[i] = Parent[Parent[i]];
    }
    return i;
  }
  bool Unite(int a, int b)
  {
    a = Find(a);
    b = Find(b);
    if (a == b)
    {
      return false;
    }
    Parent[std::max(a, b)] = std::min(a, b);
    return true;
  }
};

/// Vertices where separate fans of faces meet, with the number of fans: the corners of each
/// vertex are joined when they share an edge (orientation does not matter).
std::vector<std::pair<vtkIdType, int>> FindBowTies(
  const std::vector<vtkIdType>& offsets, const std::vector<vtkIdType>& points)
{
  struct Corner
  {
    vtkIdType Vertex, Previous, Next;
  };
  std::vector<Corner> corners;
  corners.reserve(points.size());
  for (std::size_t f = 0; f + 1 < offsets.size(); ++f)
  {
    const vtkIdType begin = offsets[f], end = offsets[f + 1];
    for (vtkIdType k = begin; k < end; ++k)
    {
      corners.push_back(
        { points[k], points[k > begin ? k - 1 : end - 1], points[k + 1 < end ? k + 1 : begin] });
    }
  }
  std::stable_sort(corners.begin(), corners.end(),
    [](const Corner& a, const Corner& b) { return a.Vertex < b.Vertex; });

  std::vector<std::pair<vtkIdType, int>> bowTies;
  std::vector<std::pair<vtkIdType, int>> spokes; // (other end of an edge at the vertex, corner)
  for (std::size_t i = 0; i < corners.size();)
  {
    std::size_t j = i;
    while (j < corners.size() && corners[j].Vertex == corners[i].Vertex)
    {
      ++j;
    }
    const int count = static_cast<int>(j - i);
    spokes.clear();
    for (int c = 0; c < count; ++c)
    {
      spokes.emplace_back(corners[i + c].Previous, c);
      spokes.emplace_back(corners[i + c].Next, c);
    }
    std::sort(spokes.begin(), spokes.end());
    DisjointSets fans(count);
    int components = count;
    for (std::size_t s = 1; s < spokes.size(); ++s)
    {
      if (spokes[s].first == spokes[s - 1].first &&
        fans.Unite(spokes[s].second, spokes[s - 1].second))
      {
        --components;
      }
    }
    if (components > 1)
    {
      bowTies.emplace_back(corners[i].Vertex, components);
    }
    i = j;
  }
  return bowTies;
}
}

void vtkFFDControlMeshTopology::Fail(const std::string& message)
{
  this->ErrorMessage = message;
}

bool vtkFFDControlMeshTopology::Build(vtkPolyData* control)
{
  this->ErrorMessage.clear();
  this->FlippedFaces = 0;
  return this->ReadPolygons(control) && this->CheckCoordinates(control) &&
    this->CheckEdgesAndOrient() && this->CheckVertexFans();
}

bool vtkFFDControlMeshTopology::CheckPoints(vtkPolyData* control)
{
  this->ErrorMessage.clear();
  return this->CheckCoordinates(control);
}

bool vtkFFDControlMeshTopology::ReadPolygons(vtkPolyData* control)
{
  this->NumberOfPoints = control->GetNumberOfPoints();
  this->FaceOffsets.assign(1, 0);
  this->FacePoints.clear();
  this->ConnectivityHash = FnvOffset;
  HashValue(this->ConnectivityHash, static_cast<std::uint64_t>(this->NumberOfPoints));

  vtkCellArray* polys = control->GetPolys();
  if (!polys || polys->GetNumberOfCells() == 0)
  {
    this->Fail("the control mesh has no polygons");
    return false;
  }
  this->FacePoints.reserve(polys->GetNumberOfConnectivityIds());
  auto iter = vtk::TakeSmartPointer(polys->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    iter->GetCurrentCell(size, ids);
    const vtkIdType face = iter->GetCurrentCellId();
    std::ostringstream why;
    if (size < 3)
    {
      why << "control face " << face << " has " << size << " points; a face needs at least 3";
      this->Fail(why.str());
      return false;
    }
    HashValue(this->ConnectivityHash, static_cast<std::uint64_t>(size));
    for (vtkIdType k = 0; k < size; ++k)
    {
      if (ids[k] < 0 || ids[k] >= this->NumberOfPoints)
      {
        why << "control face " << face << " refers to point id " << ids[k]
            << ", but the control mesh has " << this->NumberOfPoints << " points";
        this->Fail(why.str());
        return false;
      }
      for (vtkIdType j = 0; j < k; ++j)
      {
        if (ids[j] == ids[k])
        {
          why << "control face " << face << " repeats point " << ids[k];
          this->Fail(why.str());
          return false;
        }
      }
      HashValue(this->ConnectivityHash, static_cast<std::uint64_t>(ids[k]));
      this->FacePoints.push_back(ids[k]);
    }
    this->FaceOffsets.push_back(static_cast<vtkIdType>(this->FacePoints.size()));
  }
  return true;
}

bool vtkFFDControlMeshTopology::CheckCoordinates(vtkPolyData* control)
{
  vtkDataArray* coordinates = control->GetPoints()->GetData();
  for (vtkIdType i = 0; i < this->NumberOfPoints; ++i)
  {
    double p[3];
    coordinates->GetTuple(i, p);
    if (!vtkMath::IsFinite(p[0]) || !vtkMath::IsFinite(p[1]) || !vtkMath::IsFinite(p[2]))
    {
      std::ostringstream why;
      why << "control point " << i << " has a non-finite coordinate (" << p[0] << ", " << p[1]
          << ", " << p[2] << ")";
      this->Fail(why.str());
      return false;
    }
  }
  return true;
}

bool vtkFFDControlMeshTopology::CheckEdgesAndOrient()
{
  const vtkIdType numberOfFaces = this->GetNumberOfFaces();
  std::vector<EdgeUse> uses;
  uses.reserve(this->FacePoints.size());
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    const vtkIdType begin = this->FaceOffsets[f], end = this->FaceOffsets[f + 1];
    for (vtkIdType k = begin; k < end; ++k)
    {
      const vtkIdType a = this->FacePoints[k];
      const vtkIdType b = this->FacePoints[k + 1 < end ? k + 1 : begin];
      uses.push_back({ std::min(a, b), std::max(a, b), f, a < b });
    }
  }
  std::sort(uses.begin(), uses.end());

  // Faces that share an edge, and whether they walk it the same way (then one must flip).
  std::vector<std::vector<std::pair<vtkIdType, bool>>> neighbours(numberOfFaces);
  for (std::size_t i = 0; i < uses.size();)
  {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].Low == uses[i].Low && uses[j].High == uses[i].High)
    {
      ++j;
    }
    if (j - i > 2)
    {
      std::ostringstream why;
      why << "control edge (" << uses[i].Low << ", " << uses[i].High << ") is shared by " << (j - i)
          << " faces (";
      for (std::size_t k = i; k < j; ++k)
      {
        why << (k > i ? ", " : "") << uses[k].Face;
      }
      why << "); every edge must belong to one or two faces";
      this->Fail(why.str());
      return false;
    }
    if (j - i == 2)
    {
      const bool same = uses[i].Forward == uses[i + 1].Forward;
      neighbours[uses[i].Face].emplace_back(uses[i + 1].Face, same);
      neighbours[uses[i + 1].Face].emplace_back(uses[i].Face, same);
    }
    i = j;
  }

  // Walk each piece from its lowest face; a face flips when it walks a shared edge the same
  // way as its already oriented neighbour. A contradiction means the piece is not orientable.
  std::vector<signed char> flip(numberOfFaces, -1);
  std::vector<vtkIdType> piece;
  for (vtkIdType seed = 0; seed < numberOfFaces; ++seed)
  {
    if (flip[seed] >= 0)
    {
      continue;
    }
    piece.assign(1, seed);
    flip[seed] = 0;
    for (std::size_t next = 0; next < piece.size(); ++next)
    {
      const vtkIdType face = piece[next];
      for (const auto& neighbour : neighbours[face])
      {
        const signed char wanted =
          static_cast<signed char>(flip[face] ^ (neighbour.second ? 1 : 0));
        if (flip[neighbour.first] < 0)
        {
          flip[neighbour.first] = wanted;
          piece.push_back(neighbour.first);
        }
        else if (flip[neighbour.first] != wanted)
        {
          std::ostringstream why;
          why << "the control mesh cannot be oriented consistently: faces " << face << " and "
              << neighbour.first << " disagree across their shared edge whatever is flipped "
              << "(a non-orientable piece, such as a Moebius strip)";
          this->Fail(why.str());
          return false;
        }
      }
    }
  }
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    if (flip[f])
    {
      std::reverse(this->FacePoints.begin() + this->FaceOffsets[f],
        this->FacePoints.begin() + this->FaceOffsets[f + 1]);
      ++this->FlippedFaces;
    }
  }
  return true;
}

bool vtkFFDControlMeshTopology::CheckVertexFans()
{
  const auto bowTies = FindBowTies(this->FaceOffsets, this->FacePoints);
  if (!bowTies.empty())
  {
    std::ostringstream why;
    why << "control point " << bowTies[0].first << " joins " << bowTies[0].second
        << " separate fans of faces (a bow-tie vertex); split it into one point per fan";
    this->Fail(why.str());
    return false;
  }
  return true;
}

namespace
{
/// Twice the area vector of a polygon (Newell's formula), relative to its first point.
void AreaVector(vtkPolyData* mesh, const vtkIdType* ids, vtkIdType size, double area[3])
{
  area[0] = area[1] = area[2] = 0.0;
  double origin[3], a[3], b[3];
  mesh->GetPoint(ids[0], origin);
  for (vtkIdType k = 1; k + 1 < size; ++k)
  {
    mesh->GetPoint(ids[k], a);
    mesh->GetPoint(ids[k + 1], b);
    double u[3], v[3], cross[3];
    vtkMath::Subtract(a, origin, u);
    vtkMath::Subtract(b, origin, v);
    vtkMath::Cross(u, v, cross);
    vtkMath::Add(area, cross, area);
  }
}

void ListIds(std::ostringstream& text, const std::vector<vtkIdType>& ids)
{
  const std::size_t shown = std::min<std::size_t>(ids.size(), 20);
  for (std::size_t i = 0; i < shown; ++i)
  {
    text << (i ? ", " : "") << ids[i];
  }
  if (shown < ids.size())
  {
    text << ", ... (" << ids.size() - shown << " more)";
  }
}
}

vtkFFDControlMeshDiagnosis vtkFFDControlMeshTopology::Diagnose(vtkPolyData* control)
{
  vtkFFDControlMeshDiagnosis result;
  if (!control)
  {
    return result;
  }
  const vtkIdType numberOfPoints = control->GetNumberOfPoints();
  result.NumberOfPoints = numberOfPoints;
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    control->GetPoint(i, p);
    if (!vtkMath::IsFinite(p[0]) || !vtkMath::IsFinite(p[1]) || !vtkMath::IsFinite(p[2]))
    {
      result.NonFinitePoints.push_back(i);
    }
  }
  std::vector<char> finite(numberOfPoints, 1);
  for (vtkIdType i : result.NonFinitePoints)
  {
    finite[i] = 0;
  }

  vtkCellArray* polys = control->GetPolys();
  const vtkIdType firstFace = control->GetNumberOfVerts() + control->GetNumberOfLines();
  result.NumberOfNonPolygonCells = firstFace + control->GetNumberOfStrips();
  result.NumberOfFaces = polys ? polys->GetNumberOfCells() : 0;

  // Faces usable for topology (ids in range, no repeated point, 3 or more points).
  std::vector<vtkIdType> offsets{ 0 }, points, cellIds;
  std::vector<char> used(numberOfPoints, 0);
  if (polys)
  {
    // Area tolerance: relative to the square of the diagonal of the finite points' bounds.
    double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
      VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    for (vtkIdType i = 0; i < numberOfPoints; ++i)
    {
      if (finite[i])
      {
        double p[3];
        control->GetPoint(i, p);
        for (int k = 0; k < 3; ++k)
        {
          bounds[2 * k] = std::min(bounds[2 * k], p[k]);
          bounds[2 * k + 1] = std::max(bounds[2 * k + 1], p[k]);
        }
      }
    }
    double diagonal2 = 0.0;
    for (int k = 0; k < 3 && bounds[0] <= bounds[1]; ++k)
    {
      diagonal2 += (bounds[2 * k + 1] - bounds[2 * k]) * (bounds[2 * k + 1] - bounds[2 * k]);
    }
    const double areaTolerance = 1e-12 * diagonal2;

    auto iter = vtk::TakeSmartPointer(polys->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      iter->GetCurrentCell(size, ids);
      const vtkIdType cell = firstFace + iter->GetCurrentCellId();
      bool good = size >= 3, allFinite = true;
      for (vtkIdType k = 0; k < size && good; ++k)
      {
        good = ids[k] >= 0 && ids[k] < numberOfPoints;
        for (vtkIdType j = 0; j < k && good; ++j)
        {
          good = ids[j] != ids[k];
        }
        allFinite = allFinite && good && finite[ids[k]];
      }
      if (good && allFinite)
      {
        double area[3];
        AreaVector(control, ids, size, area);
        good = 0.5 * vtkMath::Norm(area) > areaTolerance;
      }
      if (!good)
      {
        result.DegenerateFaces.push_back(cell);
      }
      // Zero-area faces are still topology; faces with bad ids or repeats are not.
      bool topological = size >= 3;
      for (vtkIdType k = 0; k < size && topological; ++k)
      {
        topological = ids[k] >= 0 && ids[k] < numberOfPoints;
        for (vtkIdType j = 0; j < k && topological; ++j)
        {
          topological = ids[j] != ids[k];
        }
      }
      if (topological)
      {
        points.insert(points.end(), ids, ids + size);
        offsets.push_back(static_cast<vtkIdType>(points.size()));
        cellIds.push_back(cell);
        for (vtkIdType k = 0; k < size; ++k)
        {
          used[ids[k]] = 1;
        }
      }
    }
  }
  result.NumberOfUsedPoints = std::count(used.begin(), used.end(), 1);
  const vtkIdType faces = static_cast<vtkIdType>(cellIds.size());

  // Edges: boundary, non-manifold, neighbours for orientation and pieces.
  std::vector<EdgeUse> uses;
  uses.reserve(points.size());
  for (vtkIdType f = 0; f < faces; ++f)
  {
    const vtkIdType begin = offsets[f], end = offsets[f + 1];
    for (vtkIdType k = begin; k < end; ++k)
    {
      const vtkIdType a = points[k], b = points[k + 1 < end ? k + 1 : begin];
      uses.push_back({ std::min(a, b), std::max(a, b), f, a < b });
    }
  }
  std::sort(uses.begin(), uses.end());
  std::vector<std::vector<std::pair<vtkIdType, bool>>> neighbours(faces);
  std::vector<char> open(faces, 0);
  DisjointSets pieces(static_cast<int>(faces));
  for (std::size_t i = 0; i < uses.size();)
  {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].Low == uses[i].Low && uses[j].High == uses[i].High)
    {
      ++j;
    }
    ++result.NumberOfEdges;
    if (j - i == 1)
    {
      ++result.NumberOfBoundaryEdges;
      open[uses[i].Face] = 1;
    }
    else if (j - i == 2)
    {
      const bool same = uses[i].Forward == uses[i + 1].Forward;
      neighbours[uses[i].Face].emplace_back(uses[i + 1].Face, same);
      neighbours[uses[i + 1].Face].emplace_back(uses[i].Face, same);
      pieces.Unite(static_cast<int>(uses[i].Face), static_cast<int>(uses[i + 1].Face));
    }
    else
    {
      result.NonManifoldEdges.push_back({ uses[i].Low, uses[i].High });
      for (std::size_t k = i; k < j; ++k)
      {
        open[uses[k].Face] = 1; // not part of a closed surface
        pieces.Unite(static_cast<int>(uses[i].Face), static_cast<int>(uses[k].Face));
      }
    }
    i = j;
  }
  result.EulerCharacteristic = result.NumberOfUsedPoints - result.NumberOfEdges + faces;
  result.Closed = faces > 0 && result.NumberOfBoundaryEdges == 0 && result.NonManifoldEdges.empty();

  // Orientation, piece by piece, as in CheckEdgesAndOrient but collecting every disagreement.
  std::vector<signed char> flip(faces, -1);
  std::vector<vtkIdType> piece;
  for (vtkIdType seed = 0; seed < faces; ++seed)
  {
    if (flip[seed] >= 0)
    {
      continue;
    }
    ++result.NumberOfPieces;
    piece.assign(1, seed);
    flip[seed] = 0;
    bool orientable = true, closed = true;
    std::vector<vtkIdType> contradictions;
    for (std::size_t next = 0; next < piece.size(); ++next)
    {
      const vtkIdType face = piece[next];
      closed = closed && !open[face];
      for (const auto& neighbour : neighbours[face])
      {
        const signed char wanted =
          static_cast<signed char>(flip[face] ^ (neighbour.second ? 1 : 0));
        if (flip[neighbour.first] < 0)
        {
          flip[neighbour.first] = wanted;
          piece.push_back(neighbour.first);
        }
        else if (flip[neighbour.first] != wanted)
        {
          orientable = false;
          contradictions.push_back(neighbour.first);
        }
      }
    }
    // Non-manifold edges join faces without orienting them: the piece may hold several groups;
    // the count of flipped faces is still the right measure within each group.
    const std::size_t flipped =
      std::count_if(piece.begin(), piece.end(), [&](vtkIdType f) { return flip[f] == 1; });
    const signed char minority = flipped * 2 > piece.size() ? 0 : 1;
    for (vtkIdType f : piece)
    {
      if (flip[f] == minority)
      {
        result.InconsistentFaces.push_back(cellIds[f]);
      }
    }
    for (vtkIdType f : contradictions)
    {
      result.InconsistentFaces.push_back(cellIds[f]);
    }
    if (orientable && closed)
    {
      // Signed volume of the piece in its majority orientation, about its first point.
      double origin[3];
      control->GetPoint(points[offsets[piece[0]]], origin);
      double volume = 0.0;
      bool allFinite = true;
      for (vtkIdType f : piece)
      {
        const vtkIdType begin = offsets[f], size = offsets[f + 1] - begin;
        double a[3], b[3], c[3], u[3], v[3], w[3], cross[3];
        control->GetPoint(points[begin], a);
        vtkMath::Subtract(a, origin, u);
        double faceVolume = 0.0;
        for (vtkIdType k = 1; k + 1 < size; ++k)
        {
          control->GetPoint(points[begin + k], b);
          control->GetPoint(points[begin + k + 1], c);
          vtkMath::Subtract(b, origin, v);
          vtkMath::Subtract(c, origin, w);
          vtkMath::Cross(v, w, cross);
          faceVolume += vtkMath::Dot(u, cross);
        }
        allFinite = allFinite && vtkMath::IsFinite(faceVolume);
        volume += flip[f] == minority ? -faceVolume : faceVolume;
      }
      if (allFinite && volume < 0.0)
      {
        ++result.NumberOfInwardPieces;
        for (vtkIdType f : piece)
        {
          result.InwardFaces.push_back(cellIds[f]);
        }
      }
    }
  }
  std::sort(result.InconsistentFaces.begin(), result.InconsistentFaces.end());
  result.InconsistentFaces.erase(
    std::unique(result.InconsistentFaces.begin(), result.InconsistentFaces.end()),
    result.InconsistentFaces.end());
  std::sort(result.InwardFaces.begin(), result.InwardFaces.end());

  for (const auto& bowTie : FindBowTies(offsets, points))
  {
    result.BowTieVertices.push_back(bowTie.first);
  }

  // Duplicates: used, finite points within a relative distance of each other, by a sweep along x.
  std::vector<vtkIdType> order;
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    if (used[i] && finite[i])
    {
      order.push_back(i);
    }
  }
  if (!order.empty())
  {
    std::vector<std::array<double, 3>> xyz(numberOfPoints);
    double low[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double high[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    for (vtkIdType i : order)
    {
      control->GetPoint(i, xyz[i].data());
      for (int k = 0; k < 3; ++k)
      {
        low[k] = std::min(low[k], xyz[i][k]);
        high[k] = std::max(high[k], xyz[i][k]);
      }
    }
    const double tolerance = 1e-9 * std::sqrt(vtkMath::Distance2BetweenPoints(low, high));
    std::sort(order.begin(), order.end(),
      [&](vtkIdType a, vtkIdType b)
      { return xyz[a][0] != xyz[b][0] ? xyz[a][0] < xyz[b][0] : a < b; });
    std::vector<char> duplicate(numberOfPoints, 0);
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      for (std::size_t j = i + 1;
           j < order.size() && xyz[order[j]][0] - xyz[order[i]][0] <= tolerance; ++j)
      {
        if (vtkMath::Distance2BetweenPoints(xyz[order[i]].data(), xyz[order[j]].data()) <=
          tolerance * tolerance)
        {
          duplicate[std::max(order[i], order[j])] = 1;
        }
      }
    }
    for (vtkIdType i = 0; i < numberOfPoints; ++i)
    {
      if (duplicate[i])
      {
        result.DuplicatePoints.push_back(i);
      }
    }
  }
  return result;
}

bool vtkFFDControlMeshDiagnosis::Ok() const
{
  return this->NumberOfFaces > 0 && this->NonManifoldEdges.empty() &&
    this->BowTieVertices.empty() && this->InconsistentFaces.empty() &&
    this->DegenerateFaces.empty() && this->NonFinitePoints.empty() &&
    this->DuplicatePoints.empty() && this->NumberOfInwardPieces == 0;
}

std::string vtkFFDControlMeshDiagnosis::Report() const
{
  std::ostringstream text;
  text << "control mesh: " << this->NumberOfPoints << " points (" << this->NumberOfUsedPoints
       << " used), " << this->NumberOfFaces << " faces, " << this->NumberOfEdges << " edges, "
       << this->NumberOfBoundaryEdges << " boundary edges, " << this->NumberOfPieces
       << (this->NumberOfPieces == 1 ? " piece" : " pieces") << ", Euler characteristic "
       << this->EulerCharacteristic << ", " << (this->Closed ? "closed" : "open") << "\n";
  if (this->NumberOfFaces == 0)
  {
    text << "no polygons: a control mesh needs at least one face\n";
  }
  if (this->NumberOfNonPolygonCells > 0)
  {
    text << this->NumberOfNonPolygonCells
         << " vertex, line or strip cells (not faces; ignored by FFD Control Surface)\n";
  }
  if (!this->NonManifoldEdges.empty())
  {
    text << this->NonManifoldEdges.size()
         << " non-manifold edges (in three or more faces), as point ids: ";
    const std::size_t shown = std::min<std::size_t>(this->NonManifoldEdges.size(), 20);
    for (std::size_t i = 0; i < shown; ++i)
    {
      text << (i ? ", " : "") << "(" << this->NonManifoldEdges[i][0] << ", "
           << this->NonManifoldEdges[i][1] << ")";
    }
    text << (shown < this->NonManifoldEdges.size() ? ", ..." : "") << "\n";
  }
  const std::pair<const char*, const std::vector<vtkIdType>*> lists[] = {
    { " bow-tie vertices (separate fans of faces meet there): points ", &this->BowTieVertices },
    { " faces with inconsistent orientation (they walk a shared edge the same way as a "
      "neighbour): cells ",
      &this->InconsistentFaces },
    { " degenerate faces (fewer than 3 points, a repeated point, a point id out of range or "
      "zero area): cells ",
      &this->DegenerateFaces },
    { " points with NaN or infinite coordinates: ", &this->NonFinitePoints },
    { " duplicate points (at the position of another used point, not shared): ",
      &this->DuplicatePoints },
  };
  for (const auto& list : lists)
  {
    if (!list.second->empty())
    {
      text << list.second->size() << list.first;
      ListIds(text, *list.second);
      text << "\n";
    }
  }
  if (this->NumberOfInwardPieces > 0)
  {
    text << this->NumberOfInwardPieces
         << " closed pieces with inward normals (negative volume): cells ";
    ListIds(text, this->InwardFaces);
    text << "\n";
  }
  if (this->Ok())
  {
    text << "no problems: a valid control mesh\n";
  }
  return text.str();
}
