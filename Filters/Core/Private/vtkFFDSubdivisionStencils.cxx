// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDSubdivisionStencils.h"

#include "vtkFFDButterflyRefinement.h"
#include "vtkFFDControlMeshTopology.h"
#include "vtkFFDDooSabinRefinement.h"
#include "vtkFFDThreading.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

namespace
{
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;
using Scheme = vtkFFDSubdivisionStencils::Scheme;

/// The control polygons, with the original point ids; for triangle schemes, every polygon split
/// into a fan from its first vertex.
vtkFFDPolygons ControlPolygons(const vtkFFDControlMeshTopology& topology, bool trianglesOnly)
{
  vtkFFDPolygons polygons;
  polygons.NumberOfPoints = topology.GetNumberOfPoints();
  const auto& offsets = topology.GetFaceOffsets();
  const auto& ids = topology.GetFacePoints();
  for (vtkIdType f = 0; f < topology.GetNumberOfFaces(); ++f)
  {
    const std::vector<vtkIdType> face(ids.begin() + offsets[f], ids.begin() + offsets[f + 1]);
    if (!trianglesOnly)
    {
      polygons.AddFace(face);
      continue;
    }
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
    {
      polygons.AddFace({ face[0], face[k], face[k + 1] });
    }
  }
  return polygons;
}

/// The control polygons as OpenSubdiv wants them: only the used points, numbered compactly.
struct CompactFaces
{
  std::vector<int> Sizes;
  std::vector<int> Points;
  std::vector<vtkIdType> Original; // compact point -> control point id

  explicit CompactFaces(const vtkFFDPolygons& polygons)
  {
    std::vector<int> compact(polygons.NumberOfPoints, -1);
    for (vtkIdType f = 0; f < polygons.GetNumberOfFaces(); ++f)
    {
      this->Sizes.push_back(static_cast<int>(polygons.GetSize(f)));
      for (vtkIdType k = 0; k < polygons.GetSize(f); ++k)
      {
        const vtkIdType id = polygons.GetCorner(f, k);
        if (compact[id] < 0)
        {
          compact[id] = static_cast<int>(this->Original.size());
          this->Original.push_back(id);
        }
        this->Points.push_back(compact[id]);
      }
    }
  }
};

/// What PrimvarRefiner::Limit and Interpolate read: a vertex of a level, by index.
struct LevelVertex
{
  int Index;
};

/// What it writes: the weights of a level's vertices in one limit value or finer vertex.
struct LimitWeights
{
  std::vector<std::pair<int, double>> Entries;
  void Clear() { this->Entries.clear(); }
  void AddWithWeight(const LevelVertex& vertex, double weight)
  {
    this->Entries.emplace_back(vertex.Index, weight);
  }
  /// Interpolate() builds some vertices of a level from others of the same level (Catmull-Clark
  /// edge points from face points): their weights, scaled.
  void AddWithWeight(const LimitWeights& other, double weight)
  {
    for (const auto& entry : other.Entries)
    {
      this->Entries.emplace_back(entry.first, weight * entry.second);
    }
  }
};

vtkFFDSparseRows ToRows(const std::vector<LimitWeights>& weights)
{
  vtkFFDSparseRows rows;
  for (const auto& row : weights)
  {
    rows.BeginRow();
    for (const auto& entry : row.Entries)
    {
      rows.AddWeight(entry.first, entry.second);
    }
  }
  return rows;
}

/// Vertices 0 .. count - 1 of a level, as PrimvarRefiner reads them.
std::vector<LevelVertex> LevelVertices(int count)
{
  std::vector<LevelVertex> vertices(count);
  for (int v = 0; v < count; ++v)
  {
    vertices[v].Index = v;
  }
  return vertices;
}

/// `rows` with each row's sources in ascending order, repeated ones merged (Compose over the
/// identity).
vtkFFDSparseRows Sorted(const vtkFFDSparseRows& rows)
{
  vtkIdType sources = 0;
  for (vtkIdType e = 0; e < rows.GetNumberOfEntries(); ++e)
  {
    sources = std::max(sources, rows.GetIndex(e) + 1);
  }
  vtkFFDSparseRows identity, sorted;
  for (vtkIdType i = 0; i < sources; ++i)
  {
    identity.AddIdentityRow(i);
  }
  sorted.Compose(rows, identity);
  return sorted;
}

/// The steps between levels for an update at the limit: step k gives level k + 1's vertices
/// from level k's; the first reads the control points by their ids (the refiner numbers only
/// the points the faces use, `original`, in order of first use).
std::vector<vtkFFDSparseRows> StepsBetweenLevels(
  const Far::TopologyRefiner& refiner, const std::vector<vtkIdType>& original, int level)
{
  std::vector<vtkFFDSparseRows> steps(1);
  for (vtkIdType id : original)
  {
    steps[0].AddIdentityRow(id);
  }
  Far::PrimvarRefinerReal<double> primvars(refiner);
  for (int k = 1; k <= level; ++k)
  {
    std::vector<LimitWeights> finer(refiner.GetLevel(k).GetNumVertices());
    primvars.Interpolate(k, LevelVertices(refiner.GetLevel(k - 1).GetNumVertices()), finer);
    vtkFFDSparseRows step = Sorted(ToRows(finer));
    if (k == 1)
    {
      vtkFFDSparseRows fromControl;
      fromControl.Compose(step, steps[0]);
      steps[0] = std::move(fromControl);
    }
    else
    {
      steps.push_back(std::move(step));
    }
  }
  return steps;
}

/// The rows of the last level's vertices over the control points: `steps` composed.
vtkFFDSparseRows Composed(const std::vector<vtkFFDSparseRows>& steps)
{
  vtkFFDSparseRows rows = steps[0];
  for (std::size_t k = 1; k < steps.size(); ++k)
  {
    vtkFFDSparseRows finer;
    finer.Compose(steps[k], rows);
    rows = std::move(finer);
  }
  return rows;
}

/// The faces of a level of `refiner`.
vtkFFDPolygons LevelPolygons(const Far::TopologyLevel& level)
{
  vtkFFDPolygons polygons;
  polygons.NumberOfPoints = level.GetNumVertices();
  for (int f = 0; f < level.GetNumFaces(); ++f)
  {
    const Far::ConstIndexArray corners = level.GetFaceVertices(f);
    polygons.AddFace(std::vector<vtkIdType>(corners.begin(), corners.end()));
  }
  return polygons;
}

/// How `vertex` of the next level refines `face` of `coarse`: the child of a corner, of an edge
/// (named by its first corner) or of the face (vtkFFDSurfacePatches::Refine's rules).
int CornerRule(const Far::TopologyLevel& coarse, int face, int vertex)
{
  const Far::ConstIndexArray corners = coarse.GetFaceVertices(face);
  const Far::ConstIndexArray edges = coarse.GetFaceEdges(face);
  const int n = corners.size();
  for (int k = 0; k < n; ++k)
  {
    if (coarse.GetVertexChildVertex(corners[k]) == vertex)
    {
      return vtkFFDSurfacePatches::VertexChild(k);
    }
  }
  for (int e = 0; e < edges.size(); ++e)
  {
    if (coarse.GetEdgeChildVertex(edges[e]) != vertex)
    {
      continue;
    }
    const Far::ConstIndexArray ends = coarse.GetEdgeVertices(edges[e]);
    for (int k = 0; k < n; ++k)
    {
      const int a = corners[k], b = corners[(k + 1) % n];
      if ((a == ends[0] && b == ends[1]) || (a == ends[1] && b == ends[0]))
      {
        return vtkFFDSurfacePatches::EdgeChild(k);
      }
    }
  }
  return vtkFFDSurfacePatches::FaceChild;
}

/// The patches of the last level: each level's faces lie in a parent face of the level before.
vtkFFDSurfacePatches PatchesOf(const Far::TopologyRefiner& refiner, int level)
{
  vtkFFDSurfacePatches patches;
  vtkFFDPolygons parent = LevelPolygons(refiner.GetLevel(0));
  patches.SetToPolygons(parent);
  for (int l = 1; l <= level; ++l)
  {
    const Far::TopologyLevel& coarse = refiner.GetLevel(l - 1);
    const Far::TopologyLevel& fine = refiner.GetLevel(l);
    vtkFFDPolygons child = LevelPolygons(fine);
    std::vector<vtkIdType> childParent(fine.GetNumFaces());
    std::vector<int> rules;
    rules.reserve(child.Points.size());
    for (int f = 0; f < fine.GetNumFaces(); ++f)
    {
      const int p = fine.GetFaceParentFace(f);
      childParent[f] = p;
      for (const int vertex : fine.GetFaceVertices(f))
      {
        rules.push_back(CornerRule(coarse, p, vertex));
      }
    }
    patches.Refine(parent, child, childParent, rules);
    parent = std::move(child);
  }
  return patches;
}

double CountTriangles(const vtkFFDControlMeshTopology& topology, Scheme scheme, int level)
{
  const auto& offsets = topology.GetFaceOffsets();
  const bool triangleScheme = scheme == Scheme::Loop || scheme == Scheme::ModifiedButterfly;
  double triangles = 0.0;
  for (vtkIdType f = 0; f < topology.GetNumberOfFaces(); ++f)
  {
    const double size = static_cast<double>(offsets[f + 1] - offsets[f]);
    if (level == 0)
    {
      triangles += size - 2.0;
    }
    else if (triangleScheme)
    {
      triangles += (size - 2.0) * std::pow(4.0, level);
    }
    else
    {
      // Catmull-Clark exactly; Doo-Sabin has about as many faces.
      triangles += 2.0 * size * std::pow(4.0, level - 1);
    }
  }
  return triangles;
}

double EstimateBytes(double triangles, vtkIdType controlPoints)
{
  // Per triangle about half a vertex. Per vertex: a row of up to ~30 entries (index and
  // weight), the steps between levels (~10 entries over all levels), OpenSubdiv's refinement
  // tables, points and normals here and in the output.
  const double vertices = 0.5 * triangles + static_cast<double>(controlPoints);
  return vertices * (40.0 * 16.0 + 200.0 + 4.0 * 24.0) + triangles * (3.0 * 8.0 * 3.0 + 16.0);
}
}

bool vtkFFDSubdivisionStencils::CheckSize(
  const vtkFFDControlMeshTopology& topology, Scheme scheme, int level, double memoryBudget)
{
  const double triangles = CountTriangles(topology, scheme, level);
  const double bytes = EstimateBytes(triangles, topology.GetNumberOfPoints());
  std::ostringstream why;
  why << "level " << level << " would make about " << static_cast<long long>(triangles)
      << " triangles";
  if (triangles > static_cast<double>(std::numeric_limits<int>::max()))
  {
    why << ", more than OpenSubdiv can index (" << std::numeric_limits<int>::max()
        << "); choose a lower level";
    this->ErrorMessage = why.str();
    return false;
  }
  if (bytes > memoryBudget)
  {
    why << " and need about " << static_cast<long long>(bytes / (1 << 20)) << " MiB, more than the "
        << static_cast<long long>(memoryBudget / (1 << 20))
        << " MiB available; choose a lower level";
    this->ErrorMessage = why.str();
    return false;
  }
  return true;
}

bool vtkFFDSubdivisionStencils::Build(const vtkFFDControlMeshTopology& topology, Scheme scheme,
  int level, bool limit, double memoryBudget)
{
  this->ErrorMessage.clear();
  this->UseLimitNormals = false;
  if (!this->CheckSize(topology, scheme, level, memoryBudget))
  {
    return false;
  }
  const bool openSubdiv = scheme == Scheme::Loop || scheme == Scheme::CatmullClark;
  if (openSubdiv && (level > 0 || limit))
  {
    if (!this->RefineWithOpenSubdiv(topology, scheme, level, limit))
    {
      return false;
    }
  }
  else
  {
    this->RefineLevelByLevel(topology, scheme, level);
  }
  this->Triangulate();
  this->Patches.Triangulate(this->Polygons);
  this->BuildVertexTriangles();
  return true;
}

void vtkFFDSubdivisionStencils::RefineLevelByLevel(
  const vtkFFDControlMeshTopology& topology, Scheme scheme, int level)
{
  const bool triangles = scheme == Scheme::Loop || scheme == Scheme::ModifiedButterfly;
  this->Polygons = ControlPolygons(topology, triangles);
  this->Patches.SetToPolygons(this->Polygons);
  // Each step's rows are over the previous level's points; the first over the control points.
  this->LevelSteps.clear();
  if (level == 0)
  {
    this->LevelSteps.emplace_back();
    for (vtkIdType i = 0; i < this->Polygons.NumberOfPoints; ++i)
    {
      this->LevelSteps[0].AddIdentityRow(i);
    }
  }
  for (int step = 0; step < level; ++step)
  {
    vtkFFDPolygons finer;
    vtkFFDSparseRows weights;
    if (scheme == Scheme::DooSabin)
    {
      vtkFFDDooSabinRefinement::Refine(this->Polygons, finer, weights);
    }
    else
    {
      vtkFFDButterflyRefinement::Refine(this->Polygons, finer, weights);
      this->Patches.SplitTriangles(this->Polygons, finer);
    }
    this->Polygons = std::move(finer);
    this->LevelSteps.push_back(std::move(weights));
  }
  if (scheme == Scheme::DooSabin)
  {
    // Doo-Sabin makes faces of vertices and edges too: each polygon is its own patch.
    this->Patches.SetToPolygons(this->Polygons);
  }
  this->Positions = Composed(this->LevelSteps);
}

bool vtkFFDSubdivisionStencils::RefineWithOpenSubdiv(
  const vtkFFDControlMeshTopology& topology, Scheme scheme, int level, bool limit)
{
  const bool loop = scheme == Scheme::Loop;
  const CompactFaces faces(ControlPolygons(topology, loop));

  Far::TopologyDescriptor descriptor;
  descriptor.numVertices = static_cast<int>(faces.Original.size());
  descriptor.numFaces = static_cast<int>(faces.Sizes.size());
  descriptor.numVertsPerFace = faces.Sizes.data();
  descriptor.vertIndicesPerFace = faces.Points.data();

  Sdc::Options rules;
  rules.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  Factory::Options factoryOptions(loop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK, rules);
  std::unique_ptr<Far::TopologyRefiner> refiner(Factory::Create(descriptor, factoryOptions));
  if (!refiner)
  {
    this->ErrorMessage = "OpenSubdiv refused the control mesh topology";
    return false;
  }

  if (level > 0)
  {
    Far::TopologyRefiner::UniformOptions uniform(level);
    uniform.fullTopologyInLastLevel = limit; // the limit masks need the last level's rings
    refiner->RefineUniform(uniform);
  }
  this->LevelSteps = StepsBetweenLevels(*refiner, faces.Original, level);
  this->Patches = PatchesOf(*refiner, level);
  // Rows of the last level's vertices over the control points (original ids).
  const vtkFFDSparseRows levelRows = Composed(this->LevelSteps);

  const Far::TopologyLevel& last = refiner->GetLevel(level);
  this->Polygons = vtkFFDPolygons();
  this->Polygons.NumberOfPoints = last.GetNumVertices();
  for (int f = 0; f < last.GetNumFaces(); ++f)
  {
    const Far::ConstIndexArray corners = last.GetFaceVertices(f);
    this->Polygons.AddFace(std::vector<vtkIdType>(corners.begin(), corners.end()));
  }

  if (!limit)
  {
    this->Positions = levelRows;
    return true;
  }
  // Limit masks over the last level's vertices: composed with that level's rows they give the
  // stencil table; after the steps between levels they are what an update evaluates.
  Far::PrimvarRefinerReal<double> primvars(*refiner);
  std::vector<LimitWeights> position(last.GetNumVertices()), first(last.GetNumVertices()),
    second(last.GetNumVertices());
  primvars.Limit(LevelVertices(last.GetNumVertices()), position, first, second);
  const vtkFFDSparseRows positionRows = ToRows(position);
  this->Positions.Compose(positionRows, levelRows);
  this->MergeLimitRows(Sorted(positionRows), Sorted(ToRows(first)), Sorted(ToRows(second)));
  this->UseLimitNormals = true;
  return true;
}

void vtkFFDSubdivisionStencils::MergeLimitRows(
  const vtkFFDSparseRows& position, const vtkFFDSparseRows& first, const vtkFFDSparseRows& second)
{
  // Each row lists its sources in ascending order, so one merge pass takes the union.
  const vtkFFDSparseRows* tables[3] = { &position, &first, &second };
  this->LimitOffsets.assign(1, 0);
  this->LimitIndices.clear();
  this->LimitEntryWeights.clear();
  for (vtkIdType r = 0; r < position.GetNumberOfRows(); ++r)
  {
    vtkIdType at[3], end[3];
    for (int k = 0; k < 3; ++k)
    {
      at[k] = tables[k]->GetRowBegin(r);
      end[k] = tables[k]->GetRowEnd(r);
    }
    while (at[0] < end[0] || at[1] < end[1] || at[2] < end[2])
    {
      vtkIdType next = VTK_ID_MAX;
      for (int k = 0; k < 3; ++k)
      {
        next = at[k] < end[k] ? std::min(next, tables[k]->GetIndex(at[k])) : next;
      }
      this->LimitIndices.push_back(next);
      for (int k = 0; k < 3; ++k)
      {
        const bool here = at[k] < end[k] && tables[k]->GetIndex(at[k]) == next;
        this->LimitEntryWeights.push_back(here ? tables[k]->GetWeight(at[k]++) : 0.0);
      }
    }
    this->LimitOffsets.push_back(static_cast<vtkIdType>(this->LimitIndices.size()));
  }
}

void vtkFFDSubdivisionStencils::Triangulate()
{
  this->Triangles.clear();
  for (vtkIdType f = 0; f < this->Polygons.GetNumberOfFaces(); ++f)
  {
    for (vtkIdType k = 1; k + 1 < this->Polygons.GetSize(f); ++k)
    {
      this->Triangles.push_back(this->Polygons.GetCorner(f, 0));
      this->Triangles.push_back(this->Polygons.GetCorner(f, k));
      this->Triangles.push_back(this->Polygons.GetCorner(f, k + 1));
    }
  }
}

void vtkFFDSubdivisionStencils::BuildVertexTriangles()
{
  const vtkIdType vertices = this->GetNumberOfVertices();
  this->VertexTriangleOffsets.assign(vertices + 1, 0);
  for (vtkIdType corner : this->Triangles)
  {
    ++this->VertexTriangleOffsets[corner + 1];
  }
  for (vtkIdType v = 0; v < vertices; ++v)
  {
    this->VertexTriangleOffsets[v + 1] += this->VertexTriangleOffsets[v];
  }
  this->VertexTriangles.resize(this->Triangles.size());
  std::vector<vtkIdType> fill(
    this->VertexTriangleOffsets.begin(), this->VertexTriangleOffsets.end() - 1);
  for (std::size_t k = 0; k < this->Triangles.size(); ++k)
  {
    this->VertexTriangles[fill[this->Triangles[k]]++] = static_cast<vtkIdType>(k / 3);
  }
}

void vtkFFDSubdivisionStencils::Evaluate(
  const double* controlPoints, double* surfacePoints, double* normals) const
{
  if (this->UseLimitNormals)
  {
    this->EvaluateAtLimit(this->RefinePoints(controlPoints, nullptr), surfacePoints, normals);
  }
  else
  {
    this->RefinePoints(controlPoints, surfacePoints);
    this->AverageTriangleNormals(surfacePoints, normals);
  }
}

const double* vtkFFDSubdivisionStencils::RefinePoints(
  const double* controlPoints, double* lastLevel) const
{
  const double* points = controlPoints;
  this->LevelPoints.resize(this->LevelSteps.size());
  for (std::size_t k = 0; k < this->LevelSteps.size(); ++k)
  {
    double* finer = lastLevel;
    if (!lastLevel || k + 1 < this->LevelSteps.size())
    {
      std::vector<double>& level = this->LevelPoints[k];
      level.resize(3 * this->LevelSteps[k].GetNumberOfRows());
      finer = level.data();
    }
    this->LevelSteps[k].Apply(points, finer);
    points = finer;
  }
  return points;
}

namespace
{
/// Twice the area-weighted normal of triangle (a, b, c): (b - a) x (c - a).
void TriangleCross(const double* a, const double* b, const double* c, double cross[3])
{
  const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  cross[0] = e1[1] * e2[2] - e1[2] * e2[1];
  cross[1] = e1[2] * e2[0] - e1[0] * e2[2];
  cross[2] = e1[0] * e2[1] - e1[1] * e2[0];
}

/// `sum` scaled to unit length (zero stays zero).
void Normalize(const double sum[3], double* normal)
{
  const double length = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
  const double scale = length > 0.0 ? 1.0 / length : 0.0;
  normal[0] = sum[0] * scale;
  normal[1] = sum[1] * scale;
  normal[2] = sum[2] * scale;
}
}

void vtkFFDSubdivisionStencils::AverageTriangleNormals(const double* points, double* normals) const
{
  // Each triangle's cross product once, then each vertex sums those of its triangles: a gather,
  // so threads never write to the same vertex and the result does not depend on the number of
  // threads. The sum runs in the order AverageNormalAt uses, so both give the same bits.
  const vtkIdType numberOfTriangles = static_cast<vtkIdType>(this->Triangles.size() / 3);
  this->TriangleCrosses.resize(3 * numberOfTriangles);
  vtkFFDThreading::For(
    0, numberOfTriangles,
    [&](vtkIdType first, vtkIdType last) { this->CrossTriangles(points, first, last); },
    // A cross product is a fraction of a vertex's sum: thread when the vertex loop does.
    2 * vtkFFDThreading::Grain);
  vtkFFDThreading::For(0, this->GetNumberOfVertices(),
    [&](vtkIdType first, vtkIdType last) { this->SumCrosses(normals, first, last); });
}

void vtkFFDSubdivisionStencils::CrossTriangles(
  const double* points, vtkIdType first, vtkIdType last) const
{
  double* crosses = this->TriangleCrosses.data();
  for (vtkIdType t = first; t < last; ++t)
  {
    const vtkIdType* corner = &this->Triangles[3 * t];
    TriangleCross(
      points + 3 * corner[0], points + 3 * corner[1], points + 3 * corner[2], crosses + 3 * t);
  }
}

void vtkFFDSubdivisionStencils::SumCrosses(double* normals, vtkIdType first, vtkIdType last) const
{
  const double* crosses = this->TriangleCrosses.data();
  for (vtkIdType v = first; v < last; ++v)
  {
    double sum[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType k = this->VertexTriangleOffsets[v]; k < this->VertexTriangleOffsets[v + 1]; ++k)
    {
      const double* cross = crosses + 3 * this->VertexTriangles[k];
      sum[0] += cross[0];
      sum[1] += cross[1];
      sum[2] += cross[2];
    }
    Normalize(sum, normals + 3 * v);
  }
}

void vtkFFDSubdivisionStencils::AverageNormalAt(
  const double* points, vtkIdType vertex, double normal[3]) const
{
  double sum[3] = { 0.0, 0.0, 0.0 };
  for (vtkIdType k = this->VertexTriangleOffsets[vertex];
       k < this->VertexTriangleOffsets[vertex + 1]; ++k)
  {
    const vtkIdType* corner = &this->Triangles[3 * this->VertexTriangles[k]];
    double cross[3];
    TriangleCross(points + 3 * corner[0], points + 3 * corner[1], points + 3 * corner[2], cross);
    sum[0] += cross[0];
    sum[1] += cross[1];
    sum[2] += cross[2];
  }
  Normalize(sum, normal);
}

namespace
{
/// Limit points and normals of vertices first .. last - 1 from the merged rows (three weights
/// an entry: position, first and second tangent); zero normals where the tangents degenerate.
FFD_HEAVY_LOOP void EvaluateLimitRows(const vtkIdType* offsets, const vtkIdType* indices,
  const double* weights, const double* controlPoints, double* surfacePoints, double* normals,
  vtkIdType first, vtkIdType last)
{
  for (vtkIdType v = first; v < last; ++v)
  {
    double position[3] = { 0.0, 0.0, 0.0 };
    double t1[3] = { 0.0, 0.0, 0.0 };
    double t2[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType e = offsets[v]; e < offsets[v + 1]; ++e)
    {
      const double* p = controlPoints + 3 * indices[e];
      const double* w = weights + 3 * e;
      for (int c = 0; c < 3; ++c)
      {
        position[c] += w[0] * p[c];
        t1[c] += w[1] * p[c];
        t2[c] += w[2] * p[c];
      }
    }
    const double cross[3] = { t1[1] * t2[2] - t1[2] * t2[1], t1[2] * t2[0] - t1[0] * t2[2],
      t1[0] * t2[1] - t1[1] * t2[0] };
    const double length =
      std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
    for (int c = 0; c < 3; ++c)
    {
      surfacePoints[3 * v + c] = position[c];
      normals[3 * v + c] = length > 0.0 ? cross[c] / length : 0.0;
    }
  }
}
}

void vtkFFDSubdivisionStencils::EvaluateAtLimit(
  const double* points, double* surfacePoints, double* normals) const
{
  vtkFFDThreading::For(0, this->GetNumberOfVertices(),
    [&](vtkIdType first, vtkIdType last)
    { this->EvaluateLimitRange(points, surfacePoints, normals, first, last); });
  // Where the tangents are degenerate: the average of the triangle normals around the vertex,
  // which needs the positions of its neighbours, all known now.
  this->VanishedLimitNormals.resize(this->GetNumberOfVertices());
  for (vtkIdType v = 0; v < this->GetNumberOfVertices(); ++v)
  {
    double* normal = normals + 3 * v;
    const bool vanished = normal[0] == 0.0 && normal[1] == 0.0 && normal[2] == 0.0;
    this->VanishedLimitNormals[v] = vanished;
    if (vanished)
    {
      this->AverageNormalAt(surfacePoints, v, normal);
    }
  }
}

void vtkFFDSubdivisionStencils::EvaluateLimitRange(const double* points, double* surfacePoints,
  double* normals, vtkIdType first, vtkIdType last) const
{
  EvaluateLimitRows(this->LimitOffsets.data(), this->LimitIndices.data(),
    this->LimitEntryWeights.data(), points, surfacePoints, normals, first, last);
}
