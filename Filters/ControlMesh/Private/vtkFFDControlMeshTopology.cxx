// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDControlMeshTopology.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFFDDisjointSets.h"
#include "vtkFFDPolygons.h"
#include "vtkMath.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

// Build() and Diagnose() share every step below: they differ only in that Build() stops at
// the first fault with a message and Diagnose() goes on and collects them all.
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

/// Why a polygon cannot be a face of the topology.
enum class FaceFault
{
  None,
  TooFewPoints,
  PointOutOfRange,
  RepeatedPoint
};

/// The first fault of the polygon `ids` (`size` point ids, each below `numberOfPoints`), with
/// `at` the index of the offending id.
FaceFault FindFaceFault(
  const vtkIdType* ids, vtkIdType size, vtkIdType numberOfPoints, vtkIdType& at)
{
  if (size < 3)
  {
    return FaceFault::TooFewPoints;
  }
  for (at = 0; at < size; ++at)
  {
    if (ids[at] < 0 || ids[at] >= numberOfPoints)
    {
      return FaceFault::PointOutOfRange;
    }
    for (vtkIdType j = 0; j < at; ++j)
    {
      if (ids[j] == ids[at])
      {
        return FaceFault::RepeatedPoint;
      }
    }
  }
  return FaceFault::None;
}

/// The first point of `mesh` in [from, end) with a NaN or infinite coordinate, or -1.
vtkIdType NextNonFinitePoint(vtkPolyData* mesh, vtkIdType from, vtkIdType end)
{
  for (vtkIdType i = from; i < end; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    if (!vtkMath::IsFinite(p[0]) || !vtkMath::IsFinite(p[1]) || !vtkMath::IsFinite(p[2]))
    {
      return i;
    }
  }
  return -1;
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

/// The edges of a list of faces: every use of every edge, sorted so that the uses of one edge
/// are consecutive, and for each face the faces across its edges of exactly two faces.
struct EdgeGraph
{
  std::vector<EdgeUse> Uses;
  /// Where each edge's uses start in Uses, then Uses.size().
  std::vector<std::size_t> EdgeStarts;
  /// (face across a two-face edge, whether both walk that edge the same way), for each face.
  std::vector<std::vector<std::pair<vtkIdType, bool>>> Neighbours;

  EdgeGraph(const std::vector<vtkIdType>& offsets, const std::vector<vtkIdType>& points);
  std::size_t GetNumberOfEdges() const { return this->EdgeStarts.size() - 1; }
  std::size_t GetNumberOfUses(std::size_t edge) const
  {
    return this->EdgeStarts[edge + 1] - this->EdgeStarts[edge];
  }
  const EdgeUse& GetUse(std::size_t edge, std::size_t k = 0) const
  {
    return this->Uses[this->EdgeStarts[edge] + k];
  }
};

EdgeGraph::EdgeGraph(const std::vector<vtkIdType>& offsets, const std::vector<vtkIdType>& points)
  : Neighbours(offsets.size() - 1)
{
  this->Uses.reserve(points.size());
  for (std::size_t f = 0; f + 1 < offsets.size(); ++f)
  {
    const vtkIdType begin = offsets[f], end = offsets[f + 1];
    for (vtkIdType k = begin; k < end; ++k)
    {
      const vtkIdType a = points[k], b = points[k + 1 < end ? k + 1 : begin];
      this->Uses.push_back({ std::min(a, b), std::max(a, b), static_cast<vtkIdType>(f), a < b });
    }
  }
  std::sort(this->Uses.begin(), this->Uses.end());
  for (std::size_t i = 0; i < this->Uses.size();)
  {
    this->EdgeStarts.push_back(i);
    std::size_t j = i + 1;
    while (j < this->Uses.size() && this->Uses[j].Low == this->Uses[i].Low &&
      this->Uses[j].High == this->Uses[i].High)
    {
      ++j;
    }
    if (j - i == 2)
    {
      const EdgeUse& a = this->Uses[i];
      const EdgeUse& b = this->Uses[i + 1];
      this->Neighbours[a.Face].emplace_back(b.Face, a.Forward == b.Forward);
      this->Neighbours[b.Face].emplace_back(a.Face, a.Forward == b.Forward);
    }
    i = j;
  }
  this->EdgeStarts.push_back(this->Uses.size());
}

/// The faces joined through two-face edges, walked from the lowest face not yet reached: a
/// face flips when it walks a shared edge the same way as its already oriented neighbour.
struct Piece
{
  std::vector<vtkIdType> Faces; // in the order of the walk
  /// (face, neighbour) pairs that disagree whatever is flipped: the piece is not orientable.
  std::vector<std::pair<vtkIdType, vtkIdType>> Contradictions;
};

struct Orientation
{
  std::vector<signed char> Flip; // 1 for each face to reverse
  std::vector<Piece> Pieces;
};

Orientation Orient(const EdgeGraph& graph)
{
  const vtkIdType numberOfFaces = static_cast<vtkIdType>(graph.Neighbours.size());
  Orientation result;
  result.Flip.assign(numberOfFaces, -1);
  std::vector<signed char>& flip = result.Flip;
  for (vtkIdType seed = 0; seed < numberOfFaces; ++seed)
  {
    if (flip[seed] >= 0)
    {
      continue;
    }
    Piece piece;
    piece.Faces.assign(1, seed);
    flip[seed] = 0;
    for (std::size_t next = 0; next < piece.Faces.size(); ++next)
    {
      const vtkIdType face = piece.Faces[next];
      for (const auto& neighbour : graph.Neighbours[face])
      {
        const signed char wanted =
          static_cast<signed char>(flip[face] ^ (neighbour.second ? 1 : 0));
        if (flip[neighbour.first] < 0)
        {
          flip[neighbour.first] = wanted;
          piece.Faces.push_back(neighbour.first);
        }
        else if (flip[neighbour.first] != wanted)
        {
          piece.Contradictions.emplace_back(face, neighbour.first);
        }
      }
    }
    result.Pieces.push_back(std::move(piece));
  }
  return result;
}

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
    vtkFFDDisjointSets fans(count);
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

/// Build()'s message for a polygon with a fault (see FindFaceFault).
std::string DescribeFaceFault(FaceFault fault, vtkIdType face, const vtkIdType* ids, vtkIdType size,
  vtkIdType at, vtkIdType numberOfPoints)
{
  std::ostringstream why;
  switch (fault)
  {
    case FaceFault::TooFewPoints:
      why << "control face " << face << " has " << size << " points; a face needs at least 3";
      break;
    case FaceFault::PointOutOfRange:
      why << "control face " << face << " refers to point id " << ids[at]
          << ", but the control mesh has " << numberOfPoints << " points";
      break;
    case FaceFault::RepeatedPoint:
      why << "control face " << face << " repeats point " << ids[at];
      break;
    case FaceFault::None:
      break;
  }
  return why.str();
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
    vtkIdType at = 0;
    const FaceFault fault = FindFaceFault(ids, size, this->NumberOfPoints, at);
    if (fault != FaceFault::None)
    {
      this->Fail(
        DescribeFaceFault(fault, iter->GetCurrentCellId(), ids, size, at, this->NumberOfPoints));
      return false;
    }
    HashValue(this->ConnectivityHash, static_cast<std::uint64_t>(size));
    for (vtkIdType k = 0; k < size; ++k)
    {
      HashValue(this->ConnectivityHash, static_cast<std::uint64_t>(ids[k]));
    }
    this->FacePoints.insert(this->FacePoints.end(), ids, ids + size);
    this->FaceOffsets.push_back(static_cast<vtkIdType>(this->FacePoints.size()));
  }
  return true;
}

bool vtkFFDControlMeshTopology::CheckCoordinates(vtkPolyData* control)
{
  const vtkIdType bad = NextNonFinitePoint(control, 0, this->NumberOfPoints);
  if (bad >= 0)
  {
    double p[3];
    control->GetPoint(bad, p);
    std::ostringstream why;
    why << "control point " << bad << " has a non-finite coordinate (" << p[0] << ", " << p[1]
        << ", " << p[2] << ")";
    this->Fail(why.str());
    return false;
  }
  return true;
}

bool vtkFFDControlMeshTopology::CheckEdgesAndOrient()
{
  const EdgeGraph graph(this->FaceOffsets, this->FacePoints);
  for (std::size_t edge = 0; edge < graph.GetNumberOfEdges(); ++edge)
  {
    const std::size_t uses = graph.GetNumberOfUses(edge);
    if (uses > 2)
    {
      std::ostringstream why;
      why << "control edge (" << graph.GetUse(edge).Low << ", " << graph.GetUse(edge).High
          << ") is shared by " << uses << " faces (";
      for (std::size_t k = 0; k < uses; ++k)
      {
        why << (k > 0 ? ", " : "") << graph.GetUse(edge, k).Face;
      }
      why << "); every edge must belong to one or two faces";
      this->Fail(why.str());
      return false;
    }
  }

  const Orientation orientation = Orient(graph);
  for (const Piece& piece : orientation.Pieces)
  {
    if (!piece.Contradictions.empty())
    {
      std::ostringstream why;
      why << "the control mesh cannot be oriented consistently: faces "
          << piece.Contradictions[0].first << " and " << piece.Contradictions[0].second
          << " disagree across their shared edge whatever is flipped "
          << "(a non-orientable piece, such as a Moebius strip)";
      this->Fail(why.str());
      return false;
    }
  }
  for (vtkIdType f = 0; f < this->GetNumberOfFaces(); ++f)
  {
    if (orientation.Flip[f])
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

// Diagnose() in steps.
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

/// The squared diagonal of the bounds of the points of `mesh` whose flag in `include` is set
/// (0 when none is).
double SquaredDiagonal(vtkPolyData* mesh, const std::vector<char>& include)
{
  double low[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double high[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(include.size()); ++i)
  {
    if (include[i])
    {
      double p[3];
      mesh->GetPoint(i, p);
      for (int k = 0; k < 3; ++k)
      {
        low[k] = std::min(low[k], p[k]);
        high[k] = std::max(high[k], p[k]);
      }
    }
  }
  return low[0] <= high[0] ? vtkMath::Distance2BetweenPoints(low, high) : 0.0;
}

/// The polygons usable for topology (3 or more points, ids in range, no repeated point), with
/// their cell ids and the points they use.
struct TopologicalFaces
{
  vtkFFDPolygons Faces;
  std::vector<vtkIdType> CellIds;
  std::vector<char> Used;
};

/// Reads the polygons of `mesh` into `faces`, and the cell counts and degenerate faces into
/// `result`. Zero-area faces are still topology; faces with bad ids or repeats are not.
void ReadFaces(vtkPolyData* mesh, const std::vector<char>& finite, TopologicalFaces& faces,
  vtkFFDControlMeshDiagnosis& result)
{
  const vtkIdType numberOfPoints = mesh->GetNumberOfPoints();
  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType firstFace = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  result.NumberOfNonPolygonCells = firstFace + mesh->GetNumberOfStrips();
  result.NumberOfFaces = polys ? polys->GetNumberOfCells() : 0;
  faces.Faces.NumberOfPoints = numberOfPoints;
  faces.Used.assign(numberOfPoints, 0);
  if (!polys)
  {
    return;
  }
  // Area tolerance: relative to the square of the diagonal of the finite points' bounds.
  const double areaTolerance = 1e-12 * SquaredDiagonal(mesh, finite);
  auto iter = vtk::TakeSmartPointer(polys->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    iter->GetCurrentCell(size, ids);
    const vtkIdType cell = firstFace + iter->GetCurrentCellId();
    vtkIdType at = 0;
    const bool topological = FindFaceFault(ids, size, numberOfPoints, at) == FaceFault::None;
    bool degenerate = !topological;
    if (topological && std::all_of(ids, ids + size, [&](vtkIdType id) { return finite[id]; }))
    {
      double area[3];
      AreaVector(mesh, ids, size, area);
      degenerate = !(0.5 * vtkMath::Norm(area) > areaTolerance);
    }
    if (degenerate)
    {
      result.DegenerateFaces.push_back(cell);
    }
    if (topological)
    {
      faces.Faces.Points.insert(faces.Faces.Points.end(), ids, ids + size);
      faces.Faces.Offsets.push_back(static_cast<vtkIdType>(faces.Faces.Points.size()));
      faces.CellIds.push_back(cell);
      for (vtkIdType k = 0; k < size; ++k)
      {
        faces.Used[ids[k]] = 1;
      }
    }
  }
}

/// Counts the edges and lists the boundary and non-manifold ones in `result`. Returns, for each
/// face, whether it has an edge of one face or of three or more: such a face lies on no closed
/// surface.
std::vector<char> DiagnoseEdges(
  const EdgeGraph& graph, const std::vector<vtkIdType>& cellIds, vtkFFDControlMeshDiagnosis& result)
{
  std::vector<char> open(cellIds.size(), 0);
  result.NumberOfEdges = static_cast<vtkIdType>(graph.GetNumberOfEdges());
  for (std::size_t edge = 0; edge < graph.GetNumberOfEdges(); ++edge)
  {
    const std::size_t uses = graph.GetNumberOfUses(edge);
    const EdgeUse& first = graph.GetUse(edge);
    if (uses == 2)
    {
      continue;
    }
    for (std::size_t k = 0; k < uses; ++k)
    {
      open[graph.GetUse(edge, k).Face] = 1;
    }
    if (uses == 1)
    {
      ++result.NumberOfBoundaryEdges;
      result.BoundaryPoints.push_back(first.Low);
      result.BoundaryPoints.push_back(first.High);
      continue;
    }
    result.NonManifoldEdges.push_back({ first.Low, first.High });
    for (std::size_t k = 0; k < uses; ++k)
    {
      result.NonManifoldFaces.push_back(cellIds[graph.GetUse(edge, k).Face]);
    }
  }
  for (auto* ids : { &result.BoundaryPoints, &result.NonManifoldFaces })
  {
    std::sort(ids->begin(), ids->end());
    ids->erase(std::unique(ids->begin(), ids->end()), ids->end());
  }
  return open;
}

/// The volume enclosed by the faces of `piece`, each walked as its piece's majority does, about
/// the first point of the piece; NaN when a face's share is not finite.
double SignedVolume(vtkPolyData* mesh, const vtkFFDPolygons& faces, const Piece& piece,
  const std::vector<signed char>& flip, signed char minority)
{
  double origin[3];
  mesh->GetPoint(faces.Points[faces.Offsets[piece.Faces[0]]], origin);
  double volume = 0.0;
  for (vtkIdType f : piece.Faces)
  {
    const vtkIdType begin = faces.Offsets[f], size = faces.GetSize(f);
    double a[3], b[3], c[3], u[3], v[3], w[3], cross[3];
    mesh->GetPoint(faces.Points[begin], a);
    vtkMath::Subtract(a, origin, u);
    double faceVolume = 0.0;
    for (vtkIdType k = 1; k + 1 < size; ++k)
    {
      mesh->GetPoint(faces.Points[begin + k], b);
      mesh->GetPoint(faces.Points[begin + k + 1], c);
      vtkMath::Subtract(b, origin, v);
      vtkMath::Subtract(c, origin, w);
      vtkMath::Cross(v, w, cross);
      faceVolume += vtkMath::Dot(u, cross);
    }
    if (!vtkMath::IsFinite(faceVolume))
    {
      return vtkMath::Nan();
    }
    volume += flip[f] == minority ? -faceVolume : faceVolume;
  }
  return volume;
}

/// Pieces, inconsistent faces and inward pieces, into `result`.
void DiagnoseOrientation(vtkPolyData* mesh, const TopologicalFaces& faces, const EdgeGraph& graph,
  const std::vector<char>& open, vtkFFDControlMeshDiagnosis& result)
{
  const Orientation orientation = Orient(graph);
  const std::vector<signed char>& flip = orientation.Flip;
  for (const Piece& piece : orientation.Pieces)
  {
    ++result.NumberOfPieces;
    // Non-manifold edges join faces without orienting them: the piece may hold several groups;
    // the count of flipped faces is still the right measure within each group.
    const std::size_t flipped = std::count_if(
      piece.Faces.begin(), piece.Faces.end(), [&](vtkIdType f) { return flip[f] == 1; });
    const signed char minority = flipped * 2 > piece.Faces.size() ? 0 : 1;
    for (vtkIdType f : piece.Faces)
    {
      if (flip[f] == minority)
      {
        result.InconsistentFaces.push_back(faces.CellIds[f]);
      }
    }
    for (const auto& contradiction : piece.Contradictions)
    {
      result.InconsistentFaces.push_back(faces.CellIds[contradiction.second]);
    }
    const bool closed =
      std::none_of(piece.Faces.begin(), piece.Faces.end(), [&](vtkIdType f) { return open[f]; });
    if (piece.Contradictions.empty() && closed &&
      SignedVolume(mesh, faces.Faces, piece, flip, minority) < 0.0)
    {
      ++result.NumberOfInwardPieces;
      for (vtkIdType f : piece.Faces)
      {
        result.InwardFaces.push_back(faces.CellIds[f]);
      }
    }
  }
  std::sort(result.InconsistentFaces.begin(), result.InconsistentFaces.end());
  result.InconsistentFaces.erase(
    std::unique(result.InconsistentFaces.begin(), result.InconsistentFaces.end()),
    result.InconsistentFaces.end());
  std::sort(result.InwardFaces.begin(), result.InwardFaces.end());
}

/// Used, finite points within a relative distance of a lower-numbered one, by a sweep along x.
std::vector<vtkIdType> FindDuplicatePoints(
  vtkPolyData* mesh, const std::vector<char>& used, const std::vector<char>& finite)
{
  const vtkIdType numberOfPoints = static_cast<vtkIdType>(used.size());
  std::vector<char> candidate(numberOfPoints, 0);
  std::vector<vtkIdType> order;
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    candidate[i] = used[i] && finite[i];
    if (candidate[i])
    {
      order.push_back(i);
    }
  }
  std::vector<vtkIdType> duplicates;
  if (order.empty())
  {
    return duplicates;
  }
  std::vector<std::array<double, 3>> xyz(numberOfPoints);
  for (vtkIdType i : order)
  {
    mesh->GetPoint(i, xyz[i].data());
  }
  const double tolerance = 1e-9 * std::sqrt(SquaredDiagonal(mesh, candidate));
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
      duplicates.push_back(i);
    }
  }
  return duplicates;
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
  std::vector<char> finite(numberOfPoints, 1);
  for (vtkIdType i = NextNonFinitePoint(control, 0, numberOfPoints); i >= 0;
       i = NextNonFinitePoint(control, i + 1, numberOfPoints))
  {
    result.NonFinitePoints.push_back(i);
    finite[i] = 0;
  }

  TopologicalFaces faces;
  ReadFaces(control, finite, faces, result);
  result.NumberOfUsedPoints = std::count(faces.Used.begin(), faces.Used.end(), 1);
  const EdgeGraph graph(faces.Faces.Offsets, faces.Faces.Points);
  const std::vector<char> open = DiagnoseEdges(graph, faces.CellIds, result);
  result.EulerCharacteristic =
    result.NumberOfUsedPoints - result.NumberOfEdges + faces.Faces.GetNumberOfFaces();
  result.Closed = faces.Faces.GetNumberOfFaces() > 0 && result.NumberOfBoundaryEdges == 0 &&
    result.NonManifoldEdges.empty();
  DiagnoseOrientation(control, faces, graph, open, result);
  for (const auto& bowTie : FindBowTies(faces.Faces.Offsets, faces.Faces.Points))
  {
    result.BowTieVertices.push_back(bowTie.first);
  }
  result.DuplicatePoints = FindDuplicatePoints(control, faces.Used, finite);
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
