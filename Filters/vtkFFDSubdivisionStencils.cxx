#include "vtkFFDSubdivisionStencils.h"

#include "vtkFFDControlMeshTopology.h"
#include "vtkSMPTools.h"

#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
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

/// Control polygons as OpenSubdiv wants them: only the used points, numbered compactly, and
/// for Loop only triangles (other polygons split into a fan from their first vertex).
struct CompactFaces
{
  std::vector<int> Sizes;
  std::vector<int> Points;
  std::vector<vtkIdType> Original; // compact point -> control point id

  CompactFaces(const vtkFFDControlMeshTopology& topology, bool trianglesOnly)
  {
    std::vector<int> compact(topology.GetNumberOfPoints(), -1);
    auto compactId = [&](vtkIdType id)
    {
      if (compact[id] < 0)
      {
        compact[id] = static_cast<int>(this->Original.size());
        this->Original.push_back(id);
      }
      return compact[id];
    };
    const auto& offsets = topology.GetFaceOffsets();
    const auto& ids = topology.GetFacePoints();
    for (vtkIdType f = 0; f < topology.GetNumberOfFaces(); ++f)
    {
      const vtkIdType begin = offsets[f], size = offsets[f + 1] - offsets[f];
      if (trianglesOnly)
      {
        for (vtkIdType k = 1; k + 1 < size; ++k)
        {
          this->Sizes.push_back(3);
          this->Points.push_back(compactId(ids[begin]));
          this->Points.push_back(compactId(ids[begin + k]));
          this->Points.push_back(compactId(ids[begin + k + 1]));
        }
      }
      else
      {
        this->Sizes.push_back(static_cast<int>(size));
        for (vtkIdType k = 0; k < size; ++k)
        {
          this->Points.push_back(compactId(ids[begin + k]));
        }
      }
    }
  }
};

double CountTriangles(
  const vtkFFDControlMeshTopology& topology, vtkFFDSubdivisionStencils::Scheme scheme, int level)
{
  const auto& offsets = topology.GetFaceOffsets();
  double triangles = 0.0;
  for (vtkIdType f = 0; f < topology.GetNumberOfFaces(); ++f)
  {
    const double size = static_cast<double>(offsets[f + 1] - offsets[f]);
    if (level == 0)
    {
      triangles += size - 2.0;
    }
    else if (scheme == vtkFFDSubdivisionStencils::Scheme::Loop)
    {
      triangles += (size - 2.0) * std::pow(4.0, level);
    }
    else
    {
      triangles += 2.0 * size * std::pow(4.0, level - 1);
    }
  }
  return triangles;
}
}

double vtkFFDSubdivisionStencils::EstimateBytes(
  const vtkFFDControlMeshTopology& topology, Scheme scheme, int level)
{
  // Per triangle about half a vertex. Per vertex: a stencil of up to ~30 entries (index and
  // weight), OpenSubdiv's refinement tables, points and normals here and in the output.
  const double triangles = CountTriangles(topology, scheme, level);
  const double vertices = 0.5 * triangles + topology.GetNumberOfPoints();
  return vertices * (30.0 * 16.0 + 200.0 + 4.0 * 24.0) + triangles * (3.0 * 8.0 * 3.0 + 16.0);
}

bool vtkFFDSubdivisionStencils::Build(
  const vtkFFDControlMeshTopology& topology, Scheme scheme, int level, double memoryBudget)
{
  this->ErrorMessage.clear();
  const double bytes = EstimateBytes(topology, scheme, level);
  const double triangles = CountTriangles(topology, scheme, level);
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
  if (level == 0)
  {
    this->SetIdentityStencils(topology);
  }
  else if (!this->RefineWithOpenSubdiv(topology, scheme, level))
  {
    return false;
  }
  this->Triangulate();
  this->BuildVertexTriangles();
  return true;
}

void vtkFFDSubdivisionStencils::SetIdentityStencils(const vtkFFDControlMeshTopology& topology)
{
  const vtkIdType n = topology.GetNumberOfPoints();
  this->StencilOffsets.resize(n + 1);
  this->StencilIndices.resize(n);
  this->StencilWeights.assign(n, 1.0);
  for (vtkIdType i = 0; i <= n; ++i)
  {
    this->StencilOffsets[i] = i;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    this->StencilIndices[i] = i;
  }
  this->PolygonOffsets = topology.GetFaceOffsets();
  this->PolygonPoints = topology.GetFacePoints();
}

bool vtkFFDSubdivisionStencils::RefineWithOpenSubdiv(
  const vtkFFDControlMeshTopology& topology, Scheme scheme, int level)
{
  const bool loop = scheme == Scheme::Loop;
  CompactFaces faces(topology, loop);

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
  refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(level));

  Far::StencilTableFactoryReal<double>::Options stencilOptions;
  stencilOptions.generateIntermediateLevels = false;
  stencilOptions.generateOffsets = true;
  stencilOptions.maxLevel = static_cast<unsigned int>(level);
  std::unique_ptr<const Far::StencilTableReal<double>> table(
    Far::StencilTableFactoryReal<double>::Create(*refiner, stencilOptions));

  const int rows = table->GetNumStencils();
  const auto& sizes = table->GetSizes();
  const auto& offsets = table->GetOffsets();
  const auto& indices = table->GetControlIndices();
  const auto& weights = table->GetWeights();
  this->StencilOffsets.resize(rows + 1);
  this->StencilOffsets[0] = 0;
  for (int i = 0; i < rows; ++i)
  {
    this->StencilOffsets[i + 1] = this->StencilOffsets[i] + sizes[i];
  }
  this->StencilIndices.resize(this->StencilOffsets[rows]);
  this->StencilWeights.resize(this->StencilOffsets[rows]);
  for (int i = 0; i < rows; ++i)
  {
    for (int k = 0; k < sizes[i]; ++k)
    {
      this->StencilIndices[this->StencilOffsets[i] + k] = faces.Original[indices[offsets[i] + k]];
      this->StencilWeights[this->StencilOffsets[i] + k] = weights[offsets[i] + k];
    }
  }

  const Far::TopologyLevel& last = refiner->GetLevel(level);
  this->PolygonOffsets.assign(1, 0);
  this->PolygonPoints.clear();
  this->PolygonPoints.reserve(static_cast<std::size_t>(last.GetNumFaceVertices()));
  for (int f = 0; f < last.GetNumFaces(); ++f)
  {
    const Far::ConstIndexArray corners = last.GetFaceVertices(f);
    for (int k = 0; k < corners.size(); ++k)
    {
      this->PolygonPoints.push_back(corners[k]);
    }
    this->PolygonOffsets.push_back(static_cast<vtkIdType>(this->PolygonPoints.size()));
  }
  return true;
}

void vtkFFDSubdivisionStencils::Triangulate()
{
  this->Triangles.clear();
  const vtkIdType faces = static_cast<vtkIdType>(this->PolygonOffsets.size()) - 1;
  for (vtkIdType f = 0; f < faces; ++f)
  {
    const vtkIdType begin = this->PolygonOffsets[f], end = this->PolygonOffsets[f + 1];
    for (vtkIdType k = begin + 1; k + 1 < end; ++k)
    {
      this->Triangles.push_back(this->PolygonPoints[begin]);
      this->Triangles.push_back(this->PolygonPoints[k]);
      this->Triangles.push_back(this->PolygonPoints[k + 1]);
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
  vtkSMPTools::For(0, this->GetNumberOfVertices(),
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = first; i < last; ++i)
      {
        double sum[3] = { 0.0, 0.0, 0.0 };
        for (vtkIdType k = this->StencilOffsets[i]; k < this->StencilOffsets[i + 1]; ++k)
        {
          const double w = this->StencilWeights[k];
          const double* p = controlPoints + 3 * this->StencilIndices[k];
          sum[0] += w * p[0];
          sum[1] += w * p[1];
          sum[2] += w * p[2];
        }
        surfacePoints[3 * i] = sum[0];
        surfacePoints[3 * i + 1] = sum[1];
        surfacePoints[3 * i + 2] = sum[2];
      }
    });
  this->ComputeNormals(surfacePoints, normals);
}

void vtkFFDSubdivisionStencils::ComputeNormals(const double* points, double* normals) const
{
  // Each vertex sums the (area-weighted) normals of its triangles: a gather, so threads never
  // write to the same vertex and the result does not depend on the number of threads.
  vtkSMPTools::For(0, this->GetNumberOfVertices(),
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        double sum[3] = { 0.0, 0.0, 0.0 };
        for (vtkIdType k = this->VertexTriangleOffsets[v]; k < this->VertexTriangleOffsets[v + 1];
             ++k)
        {
          const vtkIdType* corner = &this->Triangles[3 * this->VertexTriangles[k]];
          const double* a = points + 3 * corner[0];
          const double* b = points + 3 * corner[1];
          const double* c = points + 3 * corner[2];
          const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
          const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
          sum[0] += e1[1] * e2[2] - e1[2] * e2[1];
          sum[1] += e1[2] * e2[0] - e1[0] * e2[2];
          sum[2] += e1[0] * e2[1] - e1[1] * e2[0];
        }
        const double length = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
        const double scale = length > 0.0 ? 1.0 / length : 0.0;
        normals[3 * v] = sum[0] * scale;
        normals[3 * v + 1] = sum[1] * scale;
        normals[3 * v + 2] = sum[2] * scale;
      }
    });
}
