// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDSurfacePatches.h"

void vtkFFDSurfacePatches::SetToPolygons(const vtkFFDPolygons& polygons)
{
  this->Corners = polygons;
  this->PolygonPatch.resize(polygons.GetNumberOfFaces());
  this->PolygonDomain.resize(2 * polygons.Points.size());
  for (vtkIdType f = 0; f < polygons.GetNumberOfFaces(); ++f)
  {
    this->PolygonPatch[f] = f;
    for (vtkIdType k = 0; k < polygons.GetSize(f); ++k)
    {
      RegularCorner(polygons.GetSize(f), k, &this->PolygonDomain[2 * (polygons.Offsets[f] + k)]);
    }
  }
}

void vtkFFDSurfacePatches::Refine(const vtkFFDPolygons& parent, const vtkFFDPolygons& child,
  const std::vector<vtkIdType>& childParent, const std::vector<int>& rules)
{
  std::vector<vtkIdType> patchOfChild(child.GetNumberOfFaces());
  std::vector<double> domain(2 * child.Points.size());
  vtkFFDPolygons corners = this->Corners;
  for (vtkIdType c = 0; c < child.GetNumberOfFaces(); ++c)
  {
    const vtkIdType p = childParent[c];
    const vtkIdType patch = this->PolygonPatch[p];
    const vtkIdType n = parent.GetSize(p);
    const double* from = &this->PolygonDomain[2 * parent.Offsets[p]];
    patchOfChild[c] = patch;
    for (vtkIdType k = 0; k < child.GetSize(c); ++k)
    {
      const vtkIdType at = child.Offsets[c] + k;
      const int rule = rules[at];
      double* to = &domain[2 * at];
      if (rule == FaceChild)
      {
        to[0] = to[1] = 0.0;
        for (vtkIdType j = 0; j < n; ++j)
        {
          to[0] += from[2 * j] / static_cast<double>(n);
          to[1] += from[2 * j + 1] / static_cast<double>(n);
        }
      }
      else if (rule < 0)
      {
        const vtkIdType a = -1 - rule, b = (a + 1) % n;
        to[0] = 0.5 * (from[2 * a] + from[2 * b]);
        to[1] = 0.5 * (from[2 * a + 1] + from[2 * b + 1]);
      }
      else
      {
        to[0] = from[2 * rule];
        to[1] = from[2 * rule + 1];
        // A patch corner's vertex refines into the patch corner of the next level.
        const vtkIdType old = parent.GetCorner(p, rule);
        for (vtkIdType j = 0; j < this->Corners.GetSize(patch); ++j)
        {
          if (this->Corners.GetCorner(patch, j) == old)
          {
            corners.Points[corners.Offsets[patch] + j] = child.GetCorner(c, k);
          }
        }
      }
    }
  }
  corners.NumberOfPoints = child.NumberOfPoints;
  this->Corners = std::move(corners);
  this->PolygonPatch = std::move(patchOfChild);
  this->PolygonDomain = std::move(domain);
}

void vtkFFDSurfacePatches::SplitTriangles(const vtkFFDPolygons& parent, const vtkFFDPolygons& child)
{
  const int a = VertexChild(0), b = VertexChild(1), c = VertexChild(2);
  const int ab = EdgeChild(0), bc = EdgeChild(1), ca = EdgeChild(2);
  const int pattern[12] = { a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca };
  std::vector<vtkIdType> childParent(child.GetNumberOfFaces());
  std::vector<int> rules(child.Points.size());
  for (vtkIdType f = 0; f < child.GetNumberOfFaces(); ++f)
  {
    childParent[f] = f / 4;
    for (int k = 0; k < 3; ++k)
    {
      rules[3 * f + k] = pattern[3 * (f % 4) + k];
    }
  }
  this->Refine(parent, child, childParent, rules);
}

void vtkFFDSurfacePatches::Triangulate(const vtkFFDPolygons& polygons)
{
  this->TrianglePatch.clear();
  this->TriangleDomain.clear();
  for (vtkIdType f = 0; f < polygons.GetNumberOfFaces(); ++f)
  {
    const double* domain = &this->PolygonDomain[2 * polygons.Offsets[f]];
    for (vtkIdType k = 1; k + 1 < polygons.GetSize(f); ++k)
    {
      this->TrianglePatch.push_back(this->PolygonPatch[f]);
      for (vtkIdType corner : { vtkIdType(0), k, k + 1 })
      {
        this->TriangleDomain.push_back(domain[2 * corner]);
        this->TriangleDomain.push_back(domain[2 * corner + 1]);
      }
    }
  }
}
