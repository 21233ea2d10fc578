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
  const vtkIdType numberOfFaces = this->GetNumberOfFaces();
  // Corners of every face, grouped by vertex: (face, previous point, next point).
  struct Corner
  {
    vtkIdType Vertex, Face, Previous, Next;
  };
  std::vector<Corner> corners;
  corners.reserve(this->FacePoints.size());
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    const vtkIdType begin = this->FaceOffsets[f], end = this->FaceOffsets[f + 1];
    for (vtkIdType k = begin; k < end; ++k)
    {
      corners.push_back({ this->FacePoints[k], f, this->FacePoints[k > begin ? k - 1 : end - 1],
        this->FacePoints[k + 1 < end ? k + 1 : begin] });
    }
  }
  std::stable_sort(corners.begin(), corners.end(),
    [](const Corner& a, const Corner& b) { return a.Vertex < b.Vertex; });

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
      std::ostringstream why;
      why << "control point " << corners[i].Vertex << " joins " << components
          << " separate fans of faces (a bow-tie vertex); split it into one point per fan";
      this->Fail(why.str());
      return false;
    }
    i = j;
  }
  return true;
}
