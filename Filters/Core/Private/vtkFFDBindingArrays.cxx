// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDBindingArrays.h"

#include "vtkFFDBindingLayouts.h"
#include "vtkFFDChangedIds.h"
#include "vtkFFDCheckedWeights.h"
#include "vtkFFDThreading.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

const char* const vtkFFDBindingArrays::SignatureName = "FFDSignature";
const char* const vtkFFDBindingArrays::NormalsName = "Normals";
const char* const vtkFFDBindingArrays::TriangleName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::NEAREST].Arrays[0];
const char* const vtkFFDBindingArrays::BarycentricName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::NEAREST].Arrays[1];
const char* const vtkFFDBindingArrays::LocalName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::NEAREST].Arrays[2];
const char* const vtkFFDBindingArrays::InfluenceName = "FFDInfluence";
const char* const vtkFFDBindingArrays::StencilOffsetsName = "FFDStencilOffsets";
const char* const vtkFFDBindingArrays::StencilIndicesName = "FFDStencilIndices";
const char* const vtkFFDBindingArrays::StencilWeightsName = "FFDStencilWeights";
const char* const vtkFFDBindingArrays::ControlPointCountName = "FFDControlPointCount";
const char* const vtkFFDBindingArrays::PatchName = "FFDPatch";
const char* const vtkFFDBindingArrays::PatchDomainName = "FFDPatchDomain";
const char* const vtkFFDBindingArrays::PatchOffsetsName = "FFDPatchOffsets";
const char* const vtkFFDBindingArrays::PatchCornersName = "FFDPatchCorners";
const char* const vtkFFDBindingArrays::BlendTriangleName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::BLENDED].Arrays[0];
const char* const vtkFFDBindingArrays::BlendBarycentricName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::BLENDED].Arrays[1];
const char* const vtkFFDBindingArrays::BlendLocalName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::BLENDED].Arrays[2];
const char* const vtkFFDBindingArrays::BlendWeightName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::BLENDED].Arrays[3];
const char* const vtkFFDBindingArrays::BlendWidthName = "FFDBlendWidth";
const char* const vtkFFDBindingArrays::BlendLimitPatchName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::BLENDED_LIMIT].Arrays[0];
const char* const vtkFFDBindingArrays::BlendLimitParameterName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::BLENDED_LIMIT].Arrays[1];
const char* const vtkFFDBindingArrays::BlendLimitLocalName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::BLENDED_LIMIT].Arrays[2];
const char* const vtkFFDBindingArrays::BlendLimitWeightName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::BLENDED_LIMIT].Arrays[3];
const char* const vtkFFDBindingArrays::LimitPatchName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::NEAREST_LIMIT].Arrays[0];
const char* const vtkFFDBindingArrays::LimitParameterName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::NEAREST_LIMIT].Arrays[1];
const char* const vtkFFDBindingArrays::LimitLocalName =
  vtkFFDBindingLayouts::Rows[vtkFFDBindingKind::NEAREST_LIMIT].Arrays[2];
const char* const vtkFFDBindingArrays::LimitSignatureName = "FFDLimitSignature";
const char* const vtkFFDBindingArrays::LimitControlPointsName = "FFDLimitControlPoints";
const char* const vtkFFDBindingArrays::LimitFaceOffsetsName = "FFDLimitFaceOffsets";
const char* const vtkFFDBindingArrays::LimitFacePointsName = "FFDLimitFacePoints";

std::string vtkFFDBindingArrays::GetFieldString(vtkDataObject* data, const char* name)
{
  vtkFieldData* field = data ? data->GetFieldData() : nullptr;
  auto* value = field ? vtkStringArray::SafeDownCast(field->GetAbstractArray(name)) : nullptr;
  return value && value->GetNumberOfValues() > 0 ? value->GetValue(0) : "";
}

void vtkFFDBindingArrays::SetFieldString(
  vtkDataObject* data, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  data->GetFieldData()->AddArray(array);
}

std::string vtkFFDBindingArrays::GetSignature(vtkDataObject* data)
{
  return GetFieldString(data, SignatureName);
}

void vtkFFDBindingArrays::SetSignature(vtkDataObject* data, const std::string& signature)
{
  SetFieldString(data, SignatureName, signature);
}

namespace
{
/// Whether a value of `data` is NaN or infinite: its exponent bits all set. Written so that the
/// compiler vectorizes it even for the baseline processor (no 64-bit compare): for such a value
/// ~bits & exponent is 0, and 0 - 1 sets the top bit, which no other value's difference does.
/// A heavy loop: it reads every surface value of every update.
FFD_HEAVY_LOOP bool AnyNonFinite(const double* data, vtkIdType count)
{
  const std::uint64_t exponent = 0x7ff0000000000000ull;
  std::uint64_t bad = 0;
  for (vtkIdType i = 0; i < count; ++i)
  {
    std::uint64_t bits;
    std::memcpy(&bits, data + i, sizeof(bits));
    bad |= (~bits & exponent) - 1;
  }
  return (bad >> 63) != 0;
}
}

vtkIdType vtkFFDBindingArrays::FirstNonFinite(vtkDataArray* array)
{
  const vtkIdType values = array->GetNumberOfValues();
  const int components = std::max(1, array->GetNumberOfComponents());
  if (auto* doubles = vtkDoubleArray::SafeDownCast(array))
  {
    if (!AnyNonFinite(doubles->GetPointer(0), values))
    {
      return -1;
    }
  }
  for (vtkIdType i = 0; i < values; ++i)
  {
    if (!vtkMath::IsFinite(array->GetComponent(i / components, static_cast<int>(i % components))))
    {
      return i / components;
    }
  }
  return -1;
}

vtkIdType vtkFFDBindingArrays::FirstNonFinite(vtkDoubleArray* array, const vtkFFDChangedIds& tuples)
{
  const int components = std::max(1, array->GetNumberOfComponents());
  const double* data = array->GetPointer(0);
  vtkIdType bad = -1;
  tuples.ForEachRun(
    [&](vtkIdType first, vtkIdType last)
    {
      const double* values = data + components * first;
      const vtkIdType count = components * (last - first);
      if (bad >= 0 || !AnyNonFinite(values, count))
      {
        return;
      }
      vtkIdType i = 0;
      while (std::isfinite(values[i]))
      {
        ++i;
      }
      bad = first + i / components;
    });
  return bad;
}

namespace
{
/// The first cell of `cells` with a point id outside [0, points), or -1.
vtkIdType FirstCellOutOfRange(vtkCellArray* cells, vtkIdType points)
{
  vtkDataArray* connectivity = cells->GetConnectivityArray();
  double range[2];
  connectivity->GetRange(range, 0);
  if (connectivity->GetNumberOfTuples() == 0 ||
    (range[0] >= 0.0 && range[1] < static_cast<double>(points)))
  {
    return -1;
  }
  for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
  {
    for (vtkIdType k = cells->GetOffset(c); k < cells->GetOffset(c + 1); ++k)
    {
      const double id = connectivity->GetComponent(k, 0);
      if (id < 0.0 || id >= static_cast<double>(points))
      {
        return c;
      }
    }
  }
  return -1;
}
}

std::string vtkFFDBindingArrays::CheckSurface(vtkPolyData* surface, bool checkTriangles)
{
  std::ostringstream why;
  if (!surface)
  {
    return "no control surface is connected to port 1 (SetSurfaceConnection)";
  }
  vtkCellArray* polys = surface->GetPolys();
  const vtkIdType triangles = polys ? polys->GetNumberOfCells() : 0;
  if (triangles == 0)
  {
    return "the control surface on port 1 has no triangles";
  }
  if (checkTriangles && polys->IsHomogeneous() != 3)
  {
    return "the control surface on port 1 has polygons that are not triangles; turn "
           "OutputTriangles on in vtkFFDControlSurface";
  }
  const vtkIdType points = surface->GetNumberOfPoints();
  const vtkIdType outside = checkTriangles ? FirstCellOutOfRange(polys, points) : -1;
  if (outside >= 0)
  {
    why << "triangle " << outside << " of the control surface on port 1 refers to a point id "
        << "outside the surface's " << points << " points";
    return why.str();
  }
  vtkDataArray* normals = surface->GetPointData()->GetArray(NormalsName);
  if (!normals || normals->GetNumberOfComponents() != 3 ||
    normals->GetNumberOfTuples() != surface->GetNumberOfPoints())
  {
    why << "the control surface on port 1 has no 3-component point array '" << NormalsName
        << "' with one tuple per point (" << surface->GetNumberOfPoints() << ")";
    return why.str();
  }
  const vtkIdType badPoint = FirstNonFinite(surface->GetPoints()->GetData());
  if (badPoint >= 0)
  {
    why << "point " << badPoint << " of the control surface on port 1 has a NaN or infinite "
        << "coordinate";
    return why.str();
  }
  const vtkIdType badNormal = FirstNonFinite(normals);
  if (badNormal >= 0)
  {
    why << "point " << badNormal << " of the control surface on port 1 has a NaN or infinite '"
        << NormalsName << "' value";
    return why.str();
  }
  if (GetSignature(surface).empty())
  {
    why << "the control surface on port 1 has no '" << SignatureName
        << "' field data; connect the output of vtkFFDControlSurface";
    return why.str();
  }
  return "";
}

namespace
{
std::string CheckArray(vtkPointSet* object, const char* name, int components, vtkDataArray*& found)
{
  found = object->GetPointData()->GetArray(name);
  std::ostringstream why;
  if (!found)
  {
    why << "the input on port 0 has no point array '" << name
        << "'; it must be the output of vtkFFDBind (or a file saved from it)";
  }
  else if (found->GetNumberOfComponents() != components)
  {
    why << "point array '" << name << "' has " << found->GetNumberOfComponents()
        << " components, expected " << components;
  }
  else if (found->GetNumberOfTuples() != object->GetNumberOfPoints())
  {
    why << "point array '" << name << "' has " << found->GetNumberOfTuples()
        << " tuples but the input has " << object->GetNumberOfPoints() << " points";
  }
  return why.str();
}

template <typename ArrayType>
vtkSmartPointer<ArrayType> AsType(vtkDataArray* array)
{
  if (auto* same = ArrayType::SafeDownCast(array))
  {
    return same;
  }
  vtkNew<ArrayType> converted;
  converted->DeepCopy(array);
  return converted.Get();
}

/// The first point whose weights, over its anchors before the first -1, are not finite and
/// non-negative with a sum of 1 (to rounding), or -1.
vtkIdType FirstBadWeights(const vtkFFDBindingArrays::KindArrays& arrays)
{
  const int k = arrays.Anchors;
  const vtkIdType* anchor = arrays.Anchor->GetPointer(0);
  const double* weight = arrays.Weight->GetPointer(0);
  const vtkIdType points = arrays.Anchor->GetNumberOfTuples();
  for (vtkIdType i = 0; i < points; ++i)
  {
    double sum = 0.0;
    bool valid = true;
    for (int j = 0; j < k && anchor[k * i + j] != -1; ++j)
    {
      const double w = weight[k * i + j];
      valid = valid && std::isfinite(w) && w >= 0.0;
      sum += w;
    }
    if (!valid || !(std::abs(sum - 1.0) <= 1e-9))
    {
      return i;
    }
  }
  return -1;
}
}

namespace
{
vtkDataArray* IntegerArray(vtkDataArray* array)
{
  return array && array->GetDataType() != VTK_FLOAT && array->GetDataType() != VTK_DOUBLE ? array
                                                                                          : nullptr;
}
}

std::string vtkFFDBindingArrays::CheckPatches(vtkPolyData* surface)
{
  namespace names = vtkFFDBindingArrays;
  const vtkIdType triangles = surface->GetNumberOfPolys();
  const vtkIdType points = surface->GetNumberOfPoints();
  vtkDataArray* patch = IntegerArray(surface->GetCellData()->GetArray(names::PatchName));
  vtkDataArray* domain = surface->GetCellData()->GetArray(names::PatchDomainName);
  vtkDataArray* offsets = IntegerArray(
    vtkDataArray::SafeDownCast(surface->GetFieldData()->GetAbstractArray(names::PatchOffsetsName)));
  vtkDataArray* corners = IntegerArray(
    vtkDataArray::SafeDownCast(surface->GetFieldData()->GetAbstractArray(names::PatchCornersName)));
  std::ostringstream why;
  if (!patch || !domain || !offsets || !corners || patch->GetNumberOfComponents() != 1 ||
    patch->GetNumberOfTuples() != triangles || domain->GetNumberOfComponents() != 6 ||
    domain->GetNumberOfTuples() != triangles || offsets->GetNumberOfTuples() < 2)
  {
    why << "blended binding needs the patch arrays of vtkFFDControlSurface on port 1 (integer cell "
        << "array '" << names::PatchName << "' and 6-component cell array '"
        << names::PatchDomainName << "' with one tuple per triangle (" << triangles
        << "), integer field arrays '" << names::PatchOffsetsName << "' and '"
        << names::PatchCornersName << "')";
    return why.str();
  }
  const vtkIdType patches = offsets->GetNumberOfTuples() - 1;
  const vtkIdType numberOfCorners = corners->GetNumberOfTuples();
  if (offsets->GetComponent(0, 0) != 0.0 ||
    offsets->GetComponent(patches, 0) != static_cast<double>(numberOfCorners))
  {
    why << "'" << names::PatchOffsetsName << "' must run from 0 to the " << numberOfCorners
        << " entries of '" << names::PatchCornersName << "'";
    return why.str();
  }
  for (vtkIdType p = 0; p < patches; ++p)
  {
    if (offsets->GetComponent(p + 1, 0) - offsets->GetComponent(p, 0) < 3.0)
    {
      why << "patch " << p << " of '" << names::PatchOffsetsName << "' has fewer than 3 corners";
      return why.str();
    }
  }
  for (vtkIdType c = 0; c < numberOfCorners; ++c)
  {
    const double id = corners->GetComponent(c, 0);
    if (id < 0.0 || id >= static_cast<double>(points))
    {
      why << "entry " << c << " of '" << names::PatchCornersName << "' is " << id
          << ", not a point of the surface's " << points;
      return why.str();
    }
  }
  for (vtkIdType t = 0; t < triangles; ++t)
  {
    const double id = patch->GetComponent(t, 0);
    if (id < 0.0 || id >= static_cast<double>(patches))
    {
      why << "triangle " << t << " of '" << names::PatchName << "' names patch " << id
          << ", not one of the " << patches;
      return why.str();
    }
  }
  const vtkIdType badDomain = names::FirstNonFinite(domain);
  if (badDomain >= 0)
  {
    why << "triangle " << badDomain << " of '" << names::PatchDomainName
        << "' has a NaN or infinite value";
    return why.str();
  }
  return "";
}

double vtkFFDBindingArrays::Stencils::Weight(vtkIdType v, vtkIdType k) const
{
  const vtkIdType end = this->Offsets->GetValue(v + 1);
  for (vtkIdType e = this->Offsets->GetValue(v); e < end; ++e)
  {
    if (this->Indices->GetValue(e) == k)
    {
      return this->Weights->GetValue(e);
    }
  }
  return 0.0;
}

void vtkFFDBindingArrays::SetStencils(vtkDataObject* surface, const Stencils& stencils)
{
  vtkFieldData* field = surface->GetFieldData();
  field->AddArray(stencils.Offsets);
  field->AddArray(stencils.Indices);
  field->AddArray(stencils.Weights);
  field->AddArray(stencils.ControlPointCount);
}

std::string vtkFFDBindingArrays::GetStencils(vtkPolyData* surface, Stencils& stencils)
{
  vtkFieldData* field = surface->GetFieldData();
  stencils.Offsets = vtkIdTypeArray::SafeDownCast(field->GetAbstractArray(StencilOffsetsName));
  stencils.Indices = vtkIdTypeArray::SafeDownCast(field->GetAbstractArray(StencilIndicesName));
  stencils.Weights = vtkDoubleArray::SafeDownCast(field->GetAbstractArray(StencilWeightsName));
  stencils.ControlPointCount =
    vtkIdTypeArray::SafeDownCast(field->GetAbstractArray(ControlPointCountName));
  std::ostringstream why;
  if (!stencils.Offsets || !stencils.Indices || !stencils.Weights || !stencils.ControlPointCount ||
    stencils.ControlPointCount->GetNumberOfValues() != 1)
  {
    why << "the control surface on port 1 has no stencil arrays ('" << StencilOffsetsName << "', '"
        << StencilIndicesName << "', '" << StencilWeightsName << "', '" << ControlPointCountName
        << "' in field data); connect the output of vtkFFDControlSurface";
    return why.str();
  }
  const vtkIdType rows = stencils.Offsets->GetNumberOfValues() - 1;
  const vtkIdType entries = stencils.Indices->GetNumberOfValues();
  const vtkIdType controlPoints = stencils.ControlPointCount->GetValue(0);
  if (rows != surface->GetNumberOfPoints() || stencils.Weights->GetNumberOfValues() != entries ||
    stencils.Offsets->GetValue(0) != 0 || stencils.Offsets->GetValue(rows) != entries)
  {
    why << "the stencil arrays of the control surface describe " << rows << " vertices and "
        << entries << " entries, but the surface has " << surface->GetNumberOfPoints() << " points";
    return why.str();
  }
  for (vtkIdType r = 0; r < rows; ++r)
  {
    if (stencils.Offsets->GetValue(r + 1) < stencils.Offsets->GetValue(r))
    {
      why << "the stencil offsets of the control surface decrease at vertex " << r;
      return why.str();
    }
  }
  for (vtkIdType e = 0; e < entries; ++e)
  {
    const vtkIdType index = stencils.Indices->GetValue(e);
    if (index < 0 || index >= controlPoints)
    {
      why << "stencil entry " << e << " of the control surface names control point " << index
          << ", but '" << ControlPointCountName << "' is " << controlPoints;
      return why.str();
    }
  }
  return "";
}

void vtkFFDBindingArrays::SetBlendWidth(vtkPointSet* object, double width)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(BlendWidthName);
  array->InsertNextValue(width);
  object->GetFieldData()->AddArray(array);
}

double vtkFFDBindingArrays::GetBlendWidth(vtkPointSet* object, double fallback)
{
  vtkDataArray* array = object->GetFieldData()->GetArray(BlendWidthName);
  return array ? array->GetComponent(0, 0) : fallback;
}

std::string vtkFFDBindingArrays::CheckBlendWidth(vtkPointSet* object)
{
  vtkAbstractArray* stored = object->GetFieldData()->GetAbstractArray(BlendWidthName);
  if (!stored)
  {
    return {};
  }
  auto* array = vtkDataArray::SafeDownCast(stored);
  std::ostringstream problem;
  if (!array || array->GetNumberOfTuples() != 1 || array->GetNumberOfComponents() != 1)
  {
    problem << "the field data '" << BlendWidthName << "' must hold one number, the BlendWidth "
            << "the object was bound with; it holds "
            << (array ? array->GetNumberOfTuples() * array->GetNumberOfComponents() : 0)
            << " numbers";
    return problem.str();
  }
  const double width = array->GetComponent(0, 0);
  if (!std::isfinite(width) || width < 0.0)
  {
    problem << "the field data '" << BlendWidthName << "' is " << width
            << "; the BlendWidth the object was bound with is a finite number, 0 or more";
    return problem.str();
  }
  return {};
}

void vtkFFDBindingArrays::SetLimitSurface(vtkDataObject* surface, const LimitSurface& limit)
{
  vtkFieldData* field = surface->GetFieldData();
  field->AddArray(limit.ControlPoints);
  field->AddArray(limit.FaceOffsets);
  field->AddArray(limit.FacePoints);
}

bool vtkFFDBindingArrays::HasLimitSurface(vtkPolyData* surface)
{
  return surface && surface->GetFieldData()->GetAbstractArray(LimitControlPointsName);
}

std::string vtkFFDBindingArrays::GetLimitSurface(vtkPolyData* surface, LimitSurface& limit)
{
  vtkFieldData* field = surface->GetFieldData();
  limit.Loop = GetSignature(surface).rfind("Loop ", 0) == 0;
  limit.ControlPoints =
    vtkDoubleArray::SafeDownCast(field->GetAbstractArray(LimitControlPointsName));
  limit.FaceOffsets = vtkIdTypeArray::SafeDownCast(field->GetAbstractArray(LimitFaceOffsetsName));
  limit.FacePoints = vtkIdTypeArray::SafeDownCast(field->GetAbstractArray(LimitFacePointsName));
  std::ostringstream why;
  if (!limit.ControlPoints || !limit.FaceOffsets || !limit.FacePoints ||
    limit.ControlPoints->GetNumberOfComponents() != 3)
  {
    why << "the control surface on port 1 is not a limit surface: it needs the field arrays '"
        << LimitControlPointsName << "' (3 components), '" << LimitFaceOffsetsName << "' and '"
        << LimitFacePointsName
        << "' that vtkFFDControlSurface makes with Limit on for Loop and CatmullClark";
    return why.str();
  }
  const vtkIdType faces = limit.FaceOffsets->GetNumberOfValues() - 1;
  const vtkIdType corners = limit.FacePoints->GetNumberOfValues();
  if (faces < 1 || limit.FaceOffsets->GetValue(0) != 0 ||
    limit.FaceOffsets->GetValue(faces) != corners)
  {
    why << "the limit face offsets of the control surface (" << faces + 1
        << " values) do not run from 0 to the " << corners << " face points";
    return why.str();
  }
  for (vtkIdType f = 0; f < faces; ++f)
  {
    if (limit.FaceOffsets->GetValue(f + 1) - limit.FaceOffsets->GetValue(f) < 3)
    {
      why << "limit face " << f << " of the control surface has fewer than 3 points";
      return why.str();
    }
  }
  const vtkIdType points = limit.ControlPoints->GetNumberOfTuples();
  for (vtkIdType k = 0; k < corners; ++k)
  {
    const vtkIdType id = limit.FacePoints->GetValue(k);
    if (id < 0 || id >= points)
    {
      why << "limit face point " << k << " of the control surface is " << id << ", but '"
          << LimitControlPointsName << "' has " << points << " points";
      return why.str();
    }
  }
  const vtkIdType bad = FirstNonFinite(limit.ControlPoints);
  if (bad >= 0)
  {
    why << "limit control point " << bad << " of the control surface is NaN or infinite";
    return why.str();
  }
  return "";
}

vtkDataArray* vtkFFDBindingArrays::KindArrays::Get(int index) const
{
  vtkDataArray* const arrays[4] = { this->Anchor, this->Parameter, this->Local, this->Weight };
  return index >= 0 && index < vtkFFDBindingKind::GetNumberOfArrays(this->Kind) ? arrays[index]
                                                                                : nullptr;
}

std::string vtkFFDBindingArrays::GetKindArrays(
  vtkPointSet* object, int kind, KindArrays& arrays, vtkFFDCheckedWeights* checked)
{
  const vtkFFDBindingLayouts::Layout* row = vtkFFDBindingLayouts::Row(kind);
  if (!row)
  {
    return "unknown binding kind " + std::to_string(kind);
  }
  if (kind == vtkFFDBindingKind::VOLUME)
  {
    return std::string("a volume binding ('") + row->Arrays[0] +
      "') has no surface anchors to read here; bind the object in nearest or blended mode";
  }
  vtkDataArray* anchor = object->GetPointData()->GetArray(row->Arrays[0]);
  const int k = anchor ? anchor->GetNumberOfComponents() : 0;
  vtkDataArray* found[4] = { nullptr, nullptr, nullptr, nullptr };
  for (int a = 0; a < row->NumberOfArrays; ++a)
  {
    const int components =
      row->Blended ? row->ComponentsPerAnchor[a] * k : row->ComponentsPerAnchor[a];
    const std::string why = CheckArray(object, row->Arrays[a], components, found[a]);
    if (!why.empty())
    {
      return why;
    }
  }
  if (anchor->GetDataType() == VTK_FLOAT || anchor->GetDataType() == VTK_DOUBLE)
  {
    return std::string("point array '") + row->Arrays[0] + "' must hold integers";
  }
  arrays.Kind = kind;
  arrays.Anchors = k;
  arrays.Anchor = AsType<vtkIdTypeArray>(found[0]);
  arrays.Parameter = AsType<vtkDoubleArray>(found[1]);
  arrays.Local = AsType<vtkDoubleArray>(found[2]);
  arrays.Weight = row->Blended ? AsType<vtkDoubleArray>(found[3]) : nullptr;
  if (!row->Blended || (checked && checked->Holds(found[0], found[3])))
  {
    return "";
  }
  const vtkIdType bad = FirstBadWeights(arrays);
  if (bad >= 0)
  {
    std::ostringstream why;
    why << "point array '" << row->Arrays[3] << "' at point " << bad
        << ": the weights must be finite and non-negative and sum to 1";
    return why.str();
  }
  if (checked)
  {
    checked->Remember(found[0], found[3]);
  }
  return "";
}
