// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDControlSurface.h"

#include "vtkFFDAvailableMemory.h"
#include "vtkFFDBindingArrays.h"
#include "vtkFFDChangedIds.h"
#include "vtkFFDControlMeshTopology.h"
#include "vtkFFDEmptyOnFailurePipeline.h"
#include "vtkFFDLocalSurfaceUpdate.h"
#include "vtkFFDRecycledArray.h"
#include "vtkFFDSubdivisionStencils.h"
#include "vtkFFDThreading.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

vtkStandardNewMacro(vtkFFDControlSurface);

namespace
{
/// A cell array sharing nothing with `offsets`/`ids` but their values.
vtkSmartPointer<vtkCellArray> MakeCells(
  const std::vector<vtkIdType>& offsets, const std::vector<vtkIdType>& ids)
{
  vtkNew<vtkIdTypeArray> offsetArray, idArray;
  offsetArray->SetNumberOfValues(static_cast<vtkIdType>(offsets.size()));
  std::copy(offsets.begin(), offsets.end(), offsetArray->GetPointer(0));
  idArray->SetNumberOfValues(static_cast<vtkIdType>(ids.size()));
  std::copy(ids.begin(), ids.end(), idArray->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsetArray, idArray);
  return cells;
}

vtkSmartPointer<vtkCellArray> MakeTriangles(const std::vector<vtkIdType>& corners)
{
  std::vector<vtkIdType> offsets(corners.size() / 3 + 1);
  for (std::size_t t = 0; t < offsets.size(); ++t)
  {
    offsets[t] = static_cast<vtkIdType>(3 * t);
  }
  return MakeCells(offsets, corners);
}

/// The surface's rows over the control points as named arrays, for vtkFFDBind's influence.
vtkFFDBindingArrays::Stencils MakeStencilArrays(const vtkFFDSparseRows& rows, vtkIdType points)
{
  vtkFFDBindingArrays::Stencils arrays;
  arrays.Offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  arrays.Indices = vtkSmartPointer<vtkIdTypeArray>::New();
  arrays.Weights = vtkSmartPointer<vtkDoubleArray>::New();
  arrays.ControlPointCount = vtkSmartPointer<vtkIdTypeArray>::New();
  arrays.Offsets->SetName(vtkFFDBindingArrays::StencilOffsetsName);
  arrays.Indices->SetName(vtkFFDBindingArrays::StencilIndicesName);
  arrays.Weights->SetName(vtkFFDBindingArrays::StencilWeightsName);
  arrays.ControlPointCount->SetName(vtkFFDBindingArrays::ControlPointCountName);
  arrays.Offsets->SetNumberOfValues(rows.GetNumberOfRows() + 1);
  arrays.Indices->SetNumberOfValues(rows.GetNumberOfEntries());
  arrays.Weights->SetNumberOfValues(rows.GetNumberOfEntries());
  for (vtkIdType r = 0; r <= rows.GetNumberOfRows(); ++r)
  {
    arrays.Offsets->SetValue(
      r, r < rows.GetNumberOfRows() ? rows.GetRowBegin(r) : rows.GetNumberOfEntries());
  }
  for (vtkIdType e = 0; e < rows.GetNumberOfEntries(); ++e)
  {
    arrays.Indices->SetValue(e, rows.GetIndex(e));
    arrays.Weights->SetValue(e, rows.GetWeight(e));
  }
  arrays.ControlPointCount->InsertNextValue(points);
  return arrays;
}

/// The patch arrays a blended binding reads (see vtkFFDSurfacePatches): per triangle its control
/// face and its corners in that face's domain; per control face the surface vertices at its
/// corners.
struct PatchArrays
{
  vtkNew<vtkIdTypeArray> Patch;
  vtkNew<vtkDoubleArray> Domain;
  vtkNew<vtkIdTypeArray> Offsets;
  vtkNew<vtkIdTypeArray> Corners;

  void Fill(const vtkFFDSurfacePatches& patches)
  {
    this->Patch->SetName(vtkFFDBindingArrays::PatchName);
    this->Domain->SetName(vtkFFDBindingArrays::PatchDomainName);
    this->Offsets->SetName(vtkFFDBindingArrays::PatchOffsetsName);
    this->Corners->SetName(vtkFFDBindingArrays::PatchCornersName);
    this->Domain->SetNumberOfComponents(6);
    const vtkIdType triangles = static_cast<vtkIdType>(patches.TrianglePatch.size());
    this->Patch->SetNumberOfValues(triangles);
    std::copy(
      patches.TrianglePatch.begin(), patches.TrianglePatch.end(), this->Patch->GetPointer(0));
    this->Domain->SetNumberOfTuples(triangles);
    std::copy(
      patches.TriangleDomain.begin(), patches.TriangleDomain.end(), this->Domain->GetPointer(0));
    this->Offsets->SetNumberOfValues(static_cast<vtkIdType>(patches.Corners.Offsets.size()));
    std::copy(
      patches.Corners.Offsets.begin(), patches.Corners.Offsets.end(), this->Offsets->GetPointer(0));
    this->Corners->SetNumberOfValues(static_cast<vtkIdType>(patches.Corners.Points.size()));
    std::copy(
      patches.Corners.Points.begin(), patches.Corners.Points.end(), this->Corners->GetPointer(0));
  }

  void AddTo(vtkPolyData* output) const
  {
    output->GetCellData()->AddArray(this->Patch);
    output->GetCellData()->AddArray(this->Domain);
    output->GetFieldData()->AddArray(this->Offsets);
    output->GetFieldData()->AddArray(this->Corners);
  }
};

/// The checked control polygons for limit bindings (vtkFFDLimitPatches); the control points
/// come with each execution.
vtkFFDBindingArrays::LimitSurface MakeLimitSurface(
  const vtkFFDControlMeshTopology& topology, bool loop)
{
  vtkFFDBindingArrays::LimitSurface limit;
  limit.Loop = loop;
  limit.FaceOffsets = vtkSmartPointer<vtkIdTypeArray>::New();
  limit.FacePoints = vtkSmartPointer<vtkIdTypeArray>::New();
  limit.FaceOffsets->SetName(vtkFFDBindingArrays::LimitFaceOffsetsName);
  limit.FacePoints->SetName(vtkFFDBindingArrays::LimitFacePointsName);
  for (vtkIdType offset : topology.GetFaceOffsets())
  {
    limit.FaceOffsets->InsertNextValue(offset);
  }
  for (vtkIdType point : topology.GetFacePoints())
  {
    limit.FacePoints->InsertNextValue(point);
  }
  return limit;
}

}

/// What is built once per control connectivity, scheme and level.
struct vtkFFDControlSurface::vtkInternals
{
  vtkFFDControlMeshTopology Topology;
  vtkFFDSubdivisionStencils Stencils;
  vtkSmartPointer<vtkCellArray> Triangles;
  vtkSmartPointer<vtkCellArray> Polygons;
  vtkFFDBindingArrays::Stencils StencilArrays;
  std::unique_ptr<PatchArrays> Patches;
  vtkFFDBindingArrays::LimitSurface Limit; // with Limit on: the checked control polygons
  std::string Signature; // what the cache was built for (the output's FFDSignature); empty: none
  vtkFFDRecycledArray SurfacePoints;
  vtkFFDRecycledArray SurfaceNormals;
  vtkFFDLocalSurfaceUpdate LocalUpdate; // the last evaluation, for edits of a few points

  // The polygons Topology was last built from: when the same cell array comes back unmodified
  // with as many points, only the coordinates need checking.
  vtkWeakPointer<vtkCellArray> CheckedPolygons;
  vtkMTimeType CheckedPolygonsTime = 0;
  vtkIdType CheckedNumberOfPoints = -1;

  bool SamePolygons(vtkPolyData* control) const
  {
    return this->CheckedPolygons && this->CheckedPolygons == control->GetPolys() &&
      this->CheckedPolygonsTime == control->GetPolys()->GetMTime() &&
      this->CheckedNumberOfPoints == control->GetNumberOfPoints();
  }
  void RememberPolygons(vtkPolyData* control)
  {
    this->CheckedPolygons = control->GetPolys();
    this->CheckedPolygonsTime = control->GetPolys()->GetMTime();
    this->CheckedNumberOfPoints = control->GetNumberOfPoints();
  }
};

vtkFFDControlSurface::vtkFFDControlSurface()
  : Internals(new vtkInternals)
{
}

vtkExecutive* vtkFFDControlSurface::CreateDefaultExecutive()
{
  // A failed update, here or upstream, leaves an empty output rather than a stale one.
  return vtkFFDEmptyOnFailurePipeline::New();
}

vtkFFDControlSurface::~vtkFFDControlSurface() = default;

const char* vtkFFDControlSurface::GetSchemeName(int scheme)
{
  switch (scheme)
  {
    case LOOP:
      return "Loop";
    case CATMULL_CLARK:
      return "CatmullClark";
    case DOO_SABIN:
      return "DooSabin";
    case MODIFIED_BUTTERFLY:
      return "ModifiedButterfly";
    default:
      return "Unknown";
  }
}

bool vtkFFDControlSurface::CheckSettings()
{
  if (this->Limit && this->Scheme != LOOP && this->Scheme != CATMULL_CLARK)
  {
    vtkErrorMacro("Limit (exact limit positions and normals) applies to Loop and CatmullClark, "
                  "not to "
      << GetSchemeName(this->Scheme) << "; turn it off or choose one of those schemes");
    return false;
  }
  return true;
}

bool vtkFFDControlSurface::UpdateTopology(vtkPolyData* control)
{
  vtkInternals& internals = *this->Internals;
  if (internals.SamePolygons(control))
  {
    if (!internals.Topology.CheckPoints(control))
    {
      vtkErrorMacro(<< internals.Topology.Error());
      return false;
    }
  }
  else if (!internals.Topology.Build(control))
  {
    internals.CheckedPolygons = nullptr;
    vtkErrorMacro(<< internals.Topology.Error());
    return false;
  }
  else
  {
    internals.RememberPolygons(control);
  }
  const vtkIdType lines =
    control->GetNumberOfLines() + control->GetNumberOfVerts() + control->GetNumberOfStrips();
  if (lines > 0)
  {
    vtkWarningMacro("ignoring " << lines
                                << " vertices, lines and strips of the control mesh; only "
                                   "polygons control the surface");
  }
  if (internals.Topology.GetNumberOfFlippedFaces() > 0)
  {
    vtkWarningMacro("flipped " << internals.Topology.GetNumberOfFlippedFaces()
                               << " control faces to make the orientation consistent");
  }

  std::ostringstream signature;
  signature << GetSchemeName(this->Scheme) << " level " << this->Level << " limit "
            << (this->Limit ? "on" : "off") << ", " << internals.Topology.GetNumberOfPoints()
            << " control points, connectivity " << std::hex << std::setw(16) << std::setfill('0')
            << internals.Topology.GetConnectivityHash();
  if (signature.str() == internals.Signature)
  {
    return true;
  }
  internals.Signature.clear();
  internals.LocalUpdate.Reset();

  const vtkFFDSubdivisionStencils::Scheme schemes[] = { vtkFFDSubdivisionStencils::Scheme::Loop,
    vtkFFDSubdivisionStencils::Scheme::CatmullClark, vtkFFDSubdivisionStencils::Scheme::DooSabin,
    vtkFFDSubdivisionStencils::Scheme::ModifiedButterfly };
  if (!internals.Stencils.Build(internals.Topology, schemes[this->Scheme], this->Level, this->Limit,
        vtkFFDAvailableMemory::Bytes()))
  {
    vtkErrorMacro(<< internals.Stencils.Error());
    return false;
  }
  internals.Triangles = MakeTriangles(internals.Stencils.GetTriangles());
  internals.Polygons =
    MakeCells(internals.Stencils.GetPolygons().Offsets, internals.Stencils.GetPolygons().Points);
  internals.StencilArrays =
    MakeStencilArrays(internals.Stencils.GetPositions(), internals.Topology.GetNumberOfPoints());
  internals.Patches.reset(new PatchArrays);
  internals.Patches->Fill(internals.Stencils.GetPatches());
  internals.Limit = this->Limit ? MakeLimitSurface(internals.Topology, this->Scheme == LOOP)
                                : vtkFFDBindingArrays::LimitSurface();
  internals.Signature = signature.str();
  ++this->NumberOfTopologyBuilds;
  return true;
}

bool vtkFFDControlSurface::FillOutput(vtkPolyData* control, vtkPolyData* output)
{
  vtkInternals& internals = *this->Internals;
  const vtkIdType numberOfControlPoints = control->GetNumberOfPoints();
  std::vector<double> controlPoints(3 * numberOfControlPoints);
  vtkDataArray* coordinates = control->GetPoints()->GetData();
  for (vtkIdType i = 0; i < numberOfControlPoints; ++i)
  {
    coordinates->GetTuple(i, &controlPoints[3 * i]);
  }

  const vtkIdType numberOfVertices = internals.Stencils.GetNumberOfVertices();
  vtkDoubleArray* surfacePoints = nullptr;
  vtkDoubleArray* normals = nullptr;
  const bool local = internals.LocalUpdate.Update(internals.Stencils, controlPoints,
    internals.SurfacePoints, internals.SurfaceNormals, vtkFFDBindingArrays::NormalsName);
  if (local)
  {
    surfacePoints = internals.LocalUpdate.GetPoints();
    normals = internals.LocalUpdate.GetNormals();
    this->NumberOfUpdatedVertices = internals.LocalUpdate.GetNumberOfUpdatedVertices();
  }
  else
  {
    surfacePoints = internals.SurfacePoints.Get(numberOfVertices, 3);
    normals = internals.SurfaceNormals.Get(numberOfVertices, 3, vtkFFDBindingArrays::NormalsName);
    internals.Stencils.Evaluate(
      controlPoints.data(), surfacePoints->GetPointer(0), normals->GetPointer(0));
    internals.LocalUpdate.Remember(controlPoints);
    this->NumberOfUpdatedVertices = numberOfVertices;
  }
  // Finite control points can still overflow: coordinates near 1e154 square to infinity in the
  // normals. Such a surface is refused, never passed on. A local update checks the vertices it
  // computed: the others hold the last evaluation's values, which passed.
  const vtkFFDChangedIds& updated = internals.LocalUpdate.GetUpdatedVertices();
  const vtkIdType badPoint = local ? vtkFFDBindingArrays::FirstNonFinite(surfacePoints, updated)
                                   : vtkFFDBindingArrays::FirstNonFinite(surfacePoints);
  const vtkIdType badNormal = local ? vtkFFDBindingArrays::FirstNonFinite(normals, updated)
                                    : vtkFFDBindingArrays::FirstNonFinite(normals);
  if (badPoint >= 0 || badNormal >= 0)
  {
    double largest = 0.0;
    for (double c : controlPoints)
    {
      largest = std::max(largest, std::abs(c));
    }
    vtkErrorMacro("the surface " << (badPoint >= 0 ? "point " : "normal ")
                                 << (badPoint >= 0 ? badPoint : badNormal)
                                 << " overflows to NaN or infinity: the control coordinates "
                                    "(up to "
                                 << largest << " in magnitude) are too large to compute with");
    return false;
  }

  vtkNew<vtkPoints> points;
  points->SetData(surfacePoints);
  output->SetPoints(points);
  output->SetPolys(this->OutputTriangles ? internals.Triangles : internals.Polygons);
  output->GetPointData()->SetNormals(normals);
  vtkFFDBindingArrays::SetSignature(output, internals.Signature);
  vtkFFDBindingArrays::SetStencils(output, internals.StencilArrays);
  if (this->OutputTriangles)
  {
    internals.Patches->AddTo(output);
  }
  if (internals.Limit.FaceOffsets)
  {
    vtkFFDBindingArrays::LimitSurface limit = internals.Limit;
    limit.ControlPoints = vtkSmartPointer<vtkDoubleArray>::New();
    limit.ControlPoints->SetName(vtkFFDBindingArrays::LimitControlPointsName);
    limit.ControlPoints->SetNumberOfComponents(3);
    limit.ControlPoints->SetNumberOfTuples(numberOfControlPoints);
    std::copy(controlPoints.begin(), controlPoints.end(), limit.ControlPoints->GetPointer(0));
    vtkFFDBindingArrays::SetLimitSurface(output, limit);
  }
  internals.SurfacePoints.Seal();
  internals.SurfaceNormals.Seal();
  return true;
}

int vtkFFDControlSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* control = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  // A failed execution leaves nothing a local update could build on.
  if (!control || !this->CheckSettings() || !this->UpdateTopology(control) ||
    !this->FillOutput(control, output))
  {
    this->Internals->LocalUpdate.Reset();
    this->NumberOfUpdatedVertices = 0;
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkFFDControlSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scheme: " << GetSchemeName(this->Scheme) << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "Limit: " << (this->Limit ? "On" : "Off") << "\n";
  os << indent << "OutputTriangles: " << (this->OutputTriangles ? "On" : "Off") << "\n";
  os << indent << "NumberOfTopologyBuilds: " << this->NumberOfTopologyBuilds << "\n";
  os << indent << "NumberOfUpdatedVertices: " << this->NumberOfUpdatedVertices << "\n";
}
