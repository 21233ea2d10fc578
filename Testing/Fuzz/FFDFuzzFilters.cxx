// SPDX-License-Identifier: BSD-3-Clause
#include "FFDFuzzFilters.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFFDAdaptiveRefine.h"
#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkFFDFreeFormDeformation.h"
#include "vtkFFDMoveControlPoints.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGarbageCollector.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSelectionNode.h"
#include "vtkSelectionSource.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace
{
FFDFuzzCounts Counts;

/// Reads the fuzz bytes; past the end every byte is 0, so any input is a complete case.
class Reader
{
public:
  Reader(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::uint8_t Byte() { return this->At < this->Size ? this->Data[this->At++] : 0; }
  /// An integer in [low, high].
  int Int(int low, int high) { return low + this->Byte() % (high - low + 1); }
  bool Chance(int outOf) { return this->Byte() % outOf == 0; }
  /// A coordinate: mostly on a fine grid of [-5, 5], sometimes NaN, infinite, huge or tiny.
  double Coordinate()
  {
    const std::uint8_t code = this->Byte();
    switch (code)
    {
      case 255:
        return std::numeric_limits<double>::quiet_NaN();
      case 254:
        return std::numeric_limits<double>::infinity();
      case 253:
        return -std::numeric_limits<double>::infinity();
      case 252:
        return 1e300;
      case 251:
        return -1e160;
      case 250:
        return 1e-300;
      default:
        return (code - 125) / 25.0 + (this->Byte() - 128) / 6400.0;
    }
  }
  /// A point id for a mesh of `points` points: mostly in range, sometimes -1, n, n + 1 or far.
  vtkIdType Id(vtkIdType points)
  {
    const std::uint8_t code = this->Byte();
    if (code == 255)
    {
      return vtkIdType(1) << 40;
    }
    if (code == 254)
    {
      return -1000;
    }
    return static_cast<vtkIdType>(code % (points + 3)) - 1;
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
};

[[noreturn]] void Broken(const std::string& what)
{
  std::fprintf(stderr, "FFD fuzz: contract broken: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

/// Collects errors and warnings, so nothing prints and the contract can be checked.
class Messages : public vtkCommand
{
public:
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings) +=
      data ? static_cast<const char*>(data) : "(null message)";
  }
  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this);
    algorithm->AddObserver(vtkCommand::WarningEvent, this);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
    algorithm->GetExecutive()->AddObserver(vtkCommand::WarningEvent, this);
  }
  std::string Errors, Warnings;
};

struct Mesh
{
  std::vector<double> Points;
  std::vector<std::vector<vtkIdType>> Faces;
  vtkIdType NumberOfPoints() const { return static_cast<vtkIdType>(this->Points.size() / 3); }
};

/// Small well-formed control meshes to start from: closed, open, triangles, quads, n-gons.
Mesh BaseMesh(int which)
{
  Mesh mesh;
  switch (which)
  {
    case 0: // tetrahedron
      mesh.Points = { 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1 };
      mesh.Faces = { { 0, 1, 2 }, { 0, 3, 1 }, { 0, 2, 3 }, { 1, 3, 2 } };
      break;
    case 1: // cube of quads
      for (int i = 0; i < 8; ++i)
      {
        mesh.Points.insert(
          mesh.Points.end(), { (i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0 });
      }
      mesh.Faces = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
        { 1, 3, 7, 5 } };
      break;
    case 2: // octahedron
      mesh.Points = { 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1 };
      mesh.Faces = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 },
        { 3, 1, 5 }, { 0, 3, 5 } };
      break;
    case 3: // open 2 x 2 grid of quads (a boundary everywhere)
      for (int j = 0; j < 3; ++j)
      {
        for (int i = 0; i < 3; ++i)
        {
          mesh.Points.insert(mesh.Points.end(), { double(i), double(j), 0.0 });
        }
      }
      mesh.Faces = { { 0, 1, 4, 3 }, { 1, 2, 5, 4 }, { 3, 4, 7, 6 }, { 4, 5, 8, 7 } };
      break;
    case 4: // one triangle
      mesh.Points = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
      mesh.Faces = { { 0, 1, 2 } };
      break;
    case 5: // pentagonal prism: two pentagons and five quads
      for (int k = 0; k < 2; ++k)
      {
        for (int i = 0; i < 5; ++i)
        {
          const double t = 2.0 * vtkMath::Pi() * i / 5.0;
          mesh.Points.insert(mesh.Points.end(), { std::cos(t), std::sin(t), k ? 1.0 : -1.0 });
        }
      }
      mesh.Faces = { { 4, 3, 2, 1, 0 }, { 5, 6, 7, 8, 9 } };
      for (vtkIdType i = 0; i < 5; ++i)
      {
        mesh.Faces.push_back({ i, (i + 1) % 5, (i + 1) % 5 + 5, i + 5 });
      }
      break;
    default: // two triangles sharing an edge, folded
      mesh.Points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1 };
      mesh.Faces = { { 0, 1, 2 }, { 1, 3, 2 } };
      break;
  }
  return mesh;
}

/// A control mesh from the bytes: raw faces, or a base mesh with a few mutations.
Mesh MakeControl(Reader& in)
{
  Mesh mesh;
  if (in.Chance(4))
  {
    const int points = in.Int(0, 12);
    for (int i = 0; i < 3 * points; ++i)
    {
      mesh.Points.push_back(in.Coordinate());
    }
    const int faces = in.Int(0, 12);
    for (int f = 0; f < faces; ++f)
    {
      std::vector<vtkIdType> face(in.Int(0, 6));
      for (auto& id : face)
      {
        id = in.Id(points);
      }
      mesh.Faces.push_back(face);
    }
    return mesh;
  }
  mesh = BaseMesh(in.Int(0, 6));
  for (double& c : mesh.Points)
  {
    c += (in.Byte() - 128) / 1024.0;
  }
  const int mutations = in.Int(0, 3);
  for (int m = 0; m < mutations; ++m)
  {
    const vtkIdType n = mesh.NumberOfPoints();
    const std::size_t face = mesh.Faces.empty() ? 0 : in.Byte() % mesh.Faces.size();
    switch (in.Int(0, 7))
    {
      case 0: // one corner renumbered
        if (!mesh.Faces.empty())
        {
          auto& corners = mesh.Faces[face];
          corners[in.Byte() % corners.size()] = in.Id(n);
        }
        break;
      case 1: // a new face
      {
        std::vector<vtkIdType> corners(in.Int(1, 5));
        for (auto& id : corners)
        {
          id = in.Id(n);
        }
        mesh.Faces.push_back(corners);
        break;
      }
      case 2: // a face removed
        if (!mesh.Faces.empty())
        {
          mesh.Faces.erase(mesh.Faces.begin() + static_cast<std::ptrdiff_t>(face));
        }
        break;
      case 3: // a face reversed
        if (!mesh.Faces.empty())
        {
          std::reverse(mesh.Faces[face].begin(), mesh.Faces[face].end());
        }
        break;
      case 4: // a coordinate replaced
        if (n > 0)
        {
          mesh.Points[in.Byte() % mesh.Points.size()] = in.Coordinate();
        }
        break;
      case 5: // an unused point
        for (int c = 0; c < 3; ++c)
        {
          mesh.Points.push_back(in.Coordinate());
        }
        break;
      case 6: // a face repeated
        if (!mesh.Faces.empty())
        {
          mesh.Faces.push_back(mesh.Faces[face]);
        }
        break;
      default: // a face with a corner repeated
        if (!mesh.Faces.empty())
        {
          auto& corners = mesh.Faces[face];
          corners.insert(corners.begin() + in.Byte() % corners.size(), corners[0]);
        }
        break;
    }
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const Mesh& mesh, double scale, Reader& in)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    points->InsertNextPoint(
      scale * mesh.Points[3 * i], scale * mesh.Points[3 * i + 1], scale * mesh.Points[3 * i + 2]);
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& face : mesh.Faces)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(face.size()), face.data());
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  if (in.Chance(8) && mesh.NumberOfPoints() >= 2)
  {
    // Stray lines and vertices, which the filter ignores with a warning.
    vtkNew<vtkCellArray> lines, verts;
    const vtkIdType line[2] = { 0, 1 };
    lines->InsertNextCell(2, line);
    verts->InsertNextCell(1, line);
    data->SetLines(lines);
    data->SetVerts(verts);
  }
  return data;
}

/// The object: points near the control mesh (sometimes NaN, far or huge), as polydata
/// vertices or an unstructured grid.
vtkSmartPointer<vtkPointSet> MakeObject(Reader& in, double scale)
{
  const int kind = in.Int(0, 3);
  const int count = kind == 3 ? 0 : in.Int(0, 40);
  vtkNew<vtkPoints> points;
  if (in.Chance(4))
  {
    points->SetDataTypeToFloat();
  }
  else
  {
    points->SetDataTypeToDouble();
  }
  const double far = in.Chance(8) ? 1e6 : 0.0;
  for (int i = 0; i < count; ++i)
  {
    const double x = in.Coordinate(), y = in.Coordinate(), z = in.Coordinate();
    points->InsertNextPoint(scale * (x + far), scale * y, scale * z);
  }
  vtkSmartPointer<vtkPointSet> object;
  if (kind == 1)
  {
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->SetPoints(points);
    grid->Allocate(count);
    for (vtkIdType i = 0; i < count; ++i)
    {
      grid->InsertNextCell(VTK_VERTEX, 1, &i);
    }
    object = grid;
  }
  else
  {
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    if (kind != 3 || in.Chance(2))
    {
      poly->SetPoints(points);
    }
    vtkNew<vtkCellArray> verts;
    for (vtkIdType i = 0; i < count; ++i)
    {
      verts->InsertNextCell(1, &i);
    }
    poly->SetVerts(verts);
    object = poly;
  }
  vtkNew<vtkIntArray> label; // an array that must pass through untouched
  label->SetName("Label");
  label->SetNumberOfTuples(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    label->SetValue(i, static_cast<int>(i));
  }
  object->GetPointData()->AddArray(label);
  return object;
}

bool IsEmpty(vtkDataObject* data)
{
  auto* set = vtkDataSet::SafeDownCast(data);
  return !set || (set->GetNumberOfPoints() == 0 && set->GetNumberOfCells() == 0);
}

bool AllFinite(vtkDataArray* array)
{
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      if (!vtkMath::IsFinite(array->GetComponent(i, c)))
      {
        return false;
      }
    }
  }
  return true;
}

/// Update `filter` and check the contract; returns whether it succeeded.
bool Run(vtkAlgorithm* filter, Messages* messages, const char* name)
{
  messages->Errors.clear();
  messages->Warnings.clear();
  const int status = filter->GetExecutive()->Update();
  vtkDataObject* output = filter->GetOutputDataObject(0);
  if (std::getenv("FFD_FUZZ_VERBOSE"))
  {
    std::fprintf(stderr, "%s: status %d, errors: %s\n  warnings: %s\n", name, status,
      messages->Errors.c_str(), messages->Warnings.c_str());
  }
  if (status == 0)
  {
    if (messages->Errors.empty())
    {
      Broken(std::string(name) + " failed without an error message");
    }
    if (!IsEmpty(output))
    {
      Broken(std::string(name) + " failed but left a non-empty output");
    }
    return false;
  }
  if (!messages->Errors.empty())
  {
    Broken(std::string(name) + " succeeded but reported: " + messages->Errors);
  }
  return true;
}

void CheckSurface(vtkPolyData* surface, bool triangles)
{
  vtkDataArray* normals = surface->GetPointData()->GetArray("Normals");
  if (!normals || normals->GetNumberOfTuples() != surface->GetNumberOfPoints() ||
    normals->GetNumberOfComponents() != 3)
  {
    Broken("the control surface has no Normals covering its points");
  }
  if (surface->GetNumberOfPoints() > 0 &&
    (!AllFinite(surface->GetPoints()->GetData()) || !AllFinite(normals)))
  {
    Broken("the control surface has non-finite points or normals");
  }
  if (surface->GetNumberOfPolys() == 0)
  {
    Broken("the control surface has no polygons");
  }
  if (triangles && surface->GetPolys()->IsHomogeneous() != 3)
  {
    Broken("the control surface has polygons that are not triangles");
  }
  double range[2];
  surface->GetPolys()->GetConnectivityArray()->GetRange(range, 0);
  if (range[0] < 0 || range[1] >= surface->GetNumberOfPoints())
  {
    Broken("the control surface has point ids out of range");
  }
}

/// A limit binding: a patch id, finite parameters in their face's domain and local coordinates.
void CheckLimitBound(vtkPointSet* bound, vtkIdType n)
{
  vtkDataArray* patch = bound->GetPointData()->GetArray("FFDLimitPatch");
  vtkDataArray* parameter = bound->GetPointData()->GetArray("FFDLimitParameter");
  vtkDataArray* local = bound->GetPointData()->GetArray("FFDLimitLocal");
  if (!patch || !parameter || !local || patch->GetNumberOfTuples() != n ||
    parameter->GetNumberOfTuples() != n || local->GetNumberOfTuples() != n)
  {
    Broken("the limit-bound object lacks binding arrays covering its points");
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double s = parameter->GetComponent(i, 0), t = parameter->GetComponent(i, 1);
    if (patch->GetComponent(i, 0) < 0 || !(s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0))
    {
      Broken("a limit-bound point has a negative patch or parameters outside [0, 1]");
    }
  }
  if (!AllFinite(local))
  {
    Broken("the limit binding holds non-finite numbers");
  }
}

/// A blended binding with limit anchors: K slots, the used ones first (patch >= 0, parameters in
/// [0, 1]), then patch -1; weights summing to 1; finite numbers.
void CheckBlendedLimitBound(vtkPointSet* bound, vtkIdType n)
{
  vtkPointData* pd = bound->GetPointData();
  vtkDataArray* patch = pd->GetArray("FFDBlendLimitPatch");
  vtkDataArray* parameter = pd->GetArray("FFDBlendLimitParameter");
  vtkDataArray* local = pd->GetArray("FFDBlendLimitLocal");
  vtkDataArray* weight = pd->GetArray("FFDBlendLimitWeight");
  if (!patch || !parameter || !local || !weight || patch->GetNumberOfTuples() != n ||
    parameter->GetNumberOfTuples() != n || local->GetNumberOfTuples() != n ||
    weight->GetNumberOfTuples() != n || pd->GetArray("FFDBlendTriangle"))
  {
    Broken("the blended limit-bound object lacks binding arrays covering its points");
  }
  const int k = patch->GetNumberOfComponents();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double sum = 0.0;
    bool ended = false;
    for (int j = 0; j < k; ++j)
    {
      const double id = patch->GetComponent(i, j);
      if (id == -1 && j > 0)
      {
        ended = true;
        continue;
      }
      const double s = parameter->GetComponent(i, 2 * j), t = parameter->GetComponent(i, 2 * j + 1);
      if (ended || id < 0 || !(s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0))
      {
        Broken("a blended limit anchor has a bad patch, a used slot after an unused one, or "
               "parameters outside [0, 1]");
      }
      sum += weight->GetComponent(i, j);
    }
    if (!(std::abs(sum - 1.0) < 1e-9))
    {
      Broken("the weights of a blended limit-bound point do not sum to 1");
    }
  }
  if (!AllFinite(local) || !AllFinite(weight))
  {
    Broken("the blended limit binding holds non-finite numbers");
  }
}

void CheckBound(vtkPointSet* bound, vtkPointSet* object, vtkIdType triangles)
{
  const vtkIdType n = object->GetNumberOfPoints();
  if (bound->GetNumberOfPoints() != n)
  {
    Broken("the bound object has another number of points");
  }
  if (bound->GetPointData()->GetArray("FFDLimitPatch"))
  {
    ++Counts.BoundLimit;
    CheckLimitBound(bound, n);
    return;
  }
  if (bound->GetPointData()->GetArray("FFDBlendLimitPatch"))
  {
    ++Counts.BoundBlendedLimit;
    CheckBlendedLimitBound(bound, n);
    return;
  }
  if (vtkDataArray* rest = bound->GetPointData()->GetArray("FFDVolumeRest"))
  {
    ++Counts.BoundVolume;
    if (rest->GetNumberOfTuples() != n || rest->GetNumberOfComponents() != 3 || !AllFinite(rest) ||
      !bound->GetFieldData()->GetArray("FFDVolumeGrid") ||
      !bound->GetFieldData()->GetArray("FFDVolumeDeep"))
    {
      Broken("a volume binding lacks its rest positions or its grid");
    }
    return;
  }
  // A nearest binding, or a blended one (K anchors, unused slots -1 after the used ones).
  const bool blended = bound->GetPointData()->GetArray("FFDBlendTriangle") != nullptr;
  ++(blended ? Counts.BoundBlended : Counts.BoundNearest);
  const std::string prefix = blended ? "FFDBlend" : "FFD";
  vtkDataArray* triangle = bound->GetPointData()->GetArray((prefix + "Triangle").c_str());
  vtkDataArray* barycentric = bound->GetPointData()->GetArray((prefix + "Barycentric").c_str());
  vtkDataArray* local = bound->GetPointData()->GetArray((prefix + "Local").c_str());
  vtkDataArray* weight = bound->GetPointData()->GetArray("FFDBlendWeight");
  if (!triangle || !barycentric || !local || (blended && !weight) ||
    triangle->GetNumberOfTuples() != n || barycentric->GetNumberOfTuples() != n ||
    local->GetNumberOfTuples() != n || (blended && weight->GetNumberOfTuples() != n))
  {
    Broken("the bound object lacks binding arrays covering its points");
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    double sum = 0.0;
    for (int j = 0; j < triangle->GetNumberOfComponents(); ++j)
    {
      const double t = triangle->GetComponent(i, j);
      if ((j == 0 || t != -1) && (t < 0 || t >= triangles))
      {
        Broken("a bound point names a triangle outside the surface");
      }
      sum += blended ? weight->GetComponent(i, j) : 1.0;
    }
    if (blended && !(std::abs(sum - 1.0) < 1e-9))
    {
      Broken("the weights of a blended point do not sum to 1");
    }
  }
  if (!AllFinite(barycentric) || !AllFinite(local) || (blended && !AllFinite(weight)))
  {
    Broken("the binding holds non-finite numbers");
  }
}

/// Damage a copy of the bound object or of the moved surface the way a bad file could.
void Corrupt(Reader& in, vtkPointSet* bound, vtkPolyData* surface)
{
  vtkPointData* pd = bound->GetPointData();
  const bool limit = pd->GetArray("FFDLimitPatch") != nullptr;
  const bool blendedLimit = pd->GetArray("FFDBlendLimitPatch") != nullptr;
  const char* names[] = { "FFDTriangle", "FFDBarycentric", "FFDLocal" };
  const char* limitNames[] = { "FFDLimitPatch", "FFDLimitParameter", "FFDLimitLocal" };
  const char* blendedLimitNames[] = { "FFDBlendLimitPatch", "FFDBlendLimitParameter",
    "FFDBlendLimitLocal" };
  const bool volume = pd->GetArray("FFDVolumeRest") != nullptr;
  const char* name = volume
    ? "FFDVolumeRest"
    : (blendedLimit ? blendedLimitNames : (limit ? limitNames : names))[in.Int(0, 2)];
  if (volume && in.Chance(2))
  {
    // The grid of the volume binding, in field data: a value, the mask or a node array.
    vtkFieldData* field = bound->GetFieldData();
    const char* fieldNames[] = { "FFDVolumeGrid", "FFDVolumeDeep", "FFDVolumeNodeLimitPatch",
      "FFDVolumeNodeTriangle", "FFDVolumeNodeLocal" };
    vtkDataArray* target = field->GetArray(fieldNames[in.Int(0, 4)]);
    if (target && target->GetNumberOfValues() > 0 && in.Chance(2))
    {
      target->SetComponent(in.Byte() % target->GetNumberOfTuples(), 0, in.Coordinate() * 8.0);
    }
    else if (target)
    {
      field->RemoveArray(target->GetName());
    }
    return;
  }
  vtkDataArray* array = pd->GetArray(name);
  switch (in.Int(0, 9))
  {
    case 0:
      pd->RemoveArray(name);
      break;
    case 1:
      if (array && array->GetNumberOfTuples() > 0)
      {
        vtkSmartPointer<vtkDataArray> copy;
        copy.TakeReference(array->NewInstance());
        copy->DeepCopy(array);
        copy->SetNumberOfTuples(array->GetNumberOfTuples() - 1);
        pd->AddArray(copy);
      }
      break;
    case 2:
      if (array && array->GetNumberOfTuples() > 0)
      {
        array->SetComponent(in.Byte() % array->GetNumberOfTuples(), 0, in.Coordinate() * 1e3);
      }
      break;
    case 3:
      if (array)
      {
        vtkNew<vtkFloatArray> floats; // a type other than the filters write
        floats->DeepCopy(array);
        pd->AddArray(floats);
      }
      break;
    case 4:
      if (array)
      {
        vtkNew<vtkDoubleArray> wrong;
        wrong->SetName(name);
        wrong->SetNumberOfComponents(in.Int(1, 4));
        wrong->SetNumberOfTuples(array->GetNumberOfTuples());
        wrong->Fill(0.25);
        pd->AddArray(wrong);
      }
      break;
    case 5:
      bound->GetFieldData()->RemoveArray("FFDSignature");
      break;
    case 6:
      if (surface->GetNumberOfPoints() > 0)
      {
        surface->GetPointData()->GetArray("Normals")->SetComponent(
          in.Byte() % surface->GetNumberOfPoints(), 0, in.Coordinate());
        surface->GetPoints()->GetData()->SetComponent(
          in.Byte() % surface->GetNumberOfPoints(), 1, in.Coordinate());
      }
      break;
    case 7:
      if (surface->GetPolys()->GetNumberOfConnectivityIds() > 0)
      {
        vtkDataArray* connectivity = surface->GetPolys()->GetConnectivityArray();
        connectivity->SetComponent(in.Byte() % connectivity->GetNumberOfTuples(), 0,
          static_cast<double>(in.Id(surface->GetNumberOfPoints())));
      }
      break;
    case 8:
      surface->GetPointData()->RemoveArray("Normals");
      break;
    default:
      surface->GetFieldData()->RemoveArray(in.Chance(2)
          ? "FFDSignature"
          : (in.Chance(2) ? "FFDStencilOffsets" : "FFDLimitFacePoints"));
      break;
  }
}

/// The bound object with cells from the bytes (triangles, quads, lines, strips over its points,
/// sometimes naming a point that is not there), refined with settings from the bytes (some bad).
void RefineStage(
  Reader& in, vtkAlgorithm* bind, vtkAlgorithm* surface, vtkAlgorithm* moved, Messages* messages)
{
  auto* bound = vtkPointSet::SafeDownCast(bind->GetOutputDataObject(0));
  auto object = vtkSmartPointer<vtkPolyData>::New();
  object->ShallowCopy(bound);
  const vtkIdType n = object->GetNumberOfPoints();
  vtkNew<vtkCellArray> polys, lines, strips;
  const int cells = in.Int(0, 12);
  for (int c = 0; c < cells && n > 0; ++c)
  {
    const int kind = in.Int(0, 3);
    const int count = kind == 0 ? 3 : kind == 1 ? 4 : in.Int(1, 5);
    std::vector<vtkIdType> ids(count);
    for (auto& id : ids)
    {
      id = in.Chance(16) ? in.Id(n) : in.Byte() % n;
    }
    (kind < 2 ? polys : kind == 2 ? lines : strips)->InsertNextCell(count, ids.data());
  }
  object->SetPolys(polys);
  object->SetLines(lines);
  object->SetStrips(strips);
  const double tolerances[] = { 1e-3, 1e-2, 1e-6, 0.3, 0.0, -1.0,
    std::numeric_limits<double>::quiet_NaN() };
  vtkNew<vtkFFDAdaptiveRefine> refine;
  messages->Watch(refine);
  refine->SetInputData(object);
  refine->SetSurfaceConnection(moved->GetOutputPort());
  if (!in.Chance(16))
  {
    refine->SetRestSurfaceConnection(surface->GetOutputPort());
  }
  refine->SetTolerance(tolerances[in.Int(0, 6)]);
  refine->SetMaximumLevel(in.Int(-1, 4));
  refine->SetCoarsen(in.Chance(2));
  for (int round = in.Int(1, 2); round > 0; --round)
  {
    if (!Run(refine, messages, "vtkFFDAdaptiveRefine"))
    {
      return;
    }
    ++Counts.Refined;
    auto* output = vtkPolyData::SafeDownCast(refine->GetOutputDataObject(0));
    const vtkIdType points = output->GetNumberOfPoints();
    if (n > 0 && points < n)
    {
      Broken("the refined object lost points");
    }
    if (points > 0 && !AllFinite(output->GetPoints()->GetData()))
    {
      Broken("the refined object has non-finite points");
    }
    for (vtkCellArray* array :
      { output->GetVerts(), output->GetLines(), output->GetPolys(), output->GetStrips() })
    {
      double range[2];
      array->GetConnectivityArray()->GetRange(range, 0);
      if (array->GetNumberOfConnectivityIds() > 0 && (range[0] < 0 || range[1] >= points))
      {
        Broken("the refined object has cells with point ids out of range");
      }
    }
    for (int a = 0; a < output->GetPointData()->GetNumberOfArrays(); ++a)
    {
      if (output->GetPointData()->GetAbstractArray(a)->GetNumberOfTuples() != points)
      {
        Broken("a point array of the refined object does not cover its points");
      }
    }
    // A second round after the moved control mesh changed: the kept refinement goes on.
    moved->GetInputDataObject(0, 0)->Modified();
  }
}

/// Whether two arrays hold the same doubles, bit for bit.
bool SameBits(vtkDataArray* a, vtkDataArray* b)
{
  auto* x = vtkDoubleArray::SafeDownCast(a);
  auto* y = vtkDoubleArray::SafeDownCast(b);
  return x && y && x->GetNumberOfValues() == y->GetNumberOfValues() &&
    std::memcmp(x->GetPointer(0), y->GetPointer(0), sizeof(double) * x->GetNumberOfValues()) == 0;
}

/// The surface and the deformation a pipeline just updated against a fresh, full evaluation of
/// the same inputs: a local update must give the same bits.
void CheckAgainstFullUpdate(vtkFFDControlSurface* surface, vtkFFDDeform* deform)
{
  vtkNew<vtkPolyData> control;
  control->DeepCopy(surface->GetInputDataObject(0, 0));
  vtkNew<vtkFFDControlSurface> freshSurface;
  freshSurface->SetInputData(control);
  freshSurface->SetScheme(surface->GetScheme());
  freshSurface->SetLevel(surface->GetLevel());
  freshSurface->SetLimit(surface->GetLimit());
  freshSurface->SetOutputTriangles(surface->GetOutputTriangles());
  vtkSmartPointer<vtkDataObject> bound;
  bound.TakeReference(deform->GetInputDataObject(0, 0)->NewInstance());
  bound->DeepCopy(deform->GetInputDataObject(0, 0));
  vtkNew<vtkFFDDeform> freshDeform;
  freshDeform->SetInputData(bound);
  freshDeform->SetSurfaceConnection(freshSurface->GetOutputPort());
  vtkNew<Messages> messages;
  messages->Watch(freshSurface);
  messages->Watch(freshDeform);
  if (!Run(freshDeform, messages, "vtkFFDDeform (fresh, full)"))
  {
    Broken("a local update succeeded where a full one fails: " + messages->Errors);
  }
  vtkPolyData* live = surface->GetOutput();
  vtkPolyData* fresh = freshSurface->GetOutput();
  if (!SameBits(live->GetPoints()->GetData(), fresh->GetPoints()->GetData()) ||
    !SameBits(
      live->GetPointData()->GetArray("Normals"), fresh->GetPointData()->GetArray("Normals")))
  {
    Broken("a local update of the surface differs from a full one");
  }
  auto* moved = vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0));
  auto* full = vtkPointSet::SafeDownCast(freshDeform->GetOutputDataObject(0));
  if (moved->GetNumberOfPoints() > 0 &&
    !SameBits(moved->GetPoints()->GetData(), full->GetPoints()->GetData()))
  {
    Broken("a local update of the deformation differs from a full one");
  }
}

bool SamePoints(vtkPointSet* a, vtkPointSet* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      return false;
    }
  }
  return true;
}

/// The one-step vtkFFDFreeFormDeformation against a fresh chain of the three filters on the same
/// inputs and settings: both fail, or both succeed with bitwise the same points (except that
/// the one-step filter refuses mismatched control meshes even for an empty object); then an
/// edit of the moved mesh's points only, which must keep the binding.
void FuzzOneStep(Reader& in, Messages* messages, vtkPointSet* object, vtkPolyData* control,
  vtkPolyData* moved, vtkFFDControlSurface* settings)
{
  vtkNew<vtkFFDFreeFormDeformation> ffd;
  messages->Watch(ffd);
  ffd->SetInputData(object);
  ffd->SetControlMeshData(control);
  ffd->SetMovedControlMeshData(moved);
  ffd->SetScheme(settings->GetScheme());
  ffd->SetLevel(settings->GetLevel());
  ffd->SetLimit(settings->GetLimit());
  // Every binding mode, the volume one on a small grid (the default's 40 nodes cost the most).
  const int mode = in.Int(vtkFFDBind::NEAREST, vtkFFDBind::VOLUME);
  constexpr int resolution = 12;
  ffd->SetBindingMode(mode);
  ffd->SetVolumeResolution(resolution);

  vtkNew<vtkFFDControlSurface> surface, movedSurface;
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingMode(mode);
  bind->SetVolumeResolution(resolution);
  vtkNew<vtkFFDDeform> deform;
  for (vtkFFDControlSurface* each : { surface.Get(), movedSurface.Get() })
  {
    messages->Watch(each);
    each->SetScheme(settings->GetScheme());
    each->SetLevel(settings->GetLevel());
    each->SetLimit(settings->GetLimit());
  }
  messages->Watch(bind);
  messages->Watch(deform);
  surface->SetInputData(control);
  movedSurface->SetInputData(moved);
  bind->SetInputData(object);
  bind->SetSurfaceConnection(surface->GetOutputPort());
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(movedSurface->GetOutputPort());

  for (int round = 0; round < 2; ++round)
  {
    const bool done = Run(ffd, messages, "vtkFFDFreeFormDeformation");
    // An empty object deforms without a look at the signatures in the chain; the one-step
    // filter compares the two control meshes itself and names a mismatch.
    const bool mismatchNamed =
      messages->Errors.find("the Moved Control Mesh has ") != std::string::npos;
    const bool chained = Run(deform, messages, "vtkFFDDeform (the chain of the one-step filter)");
    const bool emptyObjectMismatch = object->GetNumberOfPoints() == 0 && !done && mismatchNamed;
    if (done != chained && !emptyObjectMismatch)
    {
      Broken(std::string("vtkFFDFreeFormDeformation ") + (done ? "succeeded" : "failed") +
        " where the chain of the three filters " + (chained ? "succeeded" : "failed"));
    }
    if (done && !SamePoints(ffd->GetOutput(), deform->GetOutput()))
    {
      Broken("vtkFFDFreeFormDeformation differs from the chain of the three filters");
    }
    if (done && round == 1 && ffd->GetNumberOfBindings() != 1)
    {
      Broken("vtkFFDFreeFormDeformation bound again after an edit of the moved mesh only");
    }
    if (!done || moved->GetNumberOfPoints() == 0)
    {
      return;
    }
    ++Counts.OneStepDeformed;
    moved->GetPoints()->SetPoint(
      in.Byte() % moved->GetNumberOfPoints(), in.Coordinate(), in.Coordinate(), in.Coordinate());
    moved->Modified();
  }
}

/// vtkFFDMoveControlPoints with a selection made of the bytes: ids in and out of range, points,
/// cells or other elements, inverted or not, plus a typed id and a falloff.
void FuzzSelectionMove(Reader& in, Messages* messages, vtkPolyData* control)
{
  vtkNew<vtkSelectionSource> selection;
  selection->SetContentType(vtkSelectionNode::INDICES);
  const int field = in.Int(0, 5); // CELL, POINT, FIELD, VERTEX, EDGE, ROW
  selection->SetFieldType(field);
  const vtkIdType elements =
    field == vtkSelectionNode::CELL ? control->GetNumberOfCells() : control->GetNumberOfPoints();
  for (int k = in.Int(0, 4); k > 0; --k)
  {
    selection->AddID(-1, in.Id(elements));
  }
  selection->SetInverse(in.Chance(4));
  vtkNew<vtkFFDMoveControlPoints> move;
  messages->Watch(move);
  move->SetInputData(control);
  move->SetSelectionConnection(selection->GetOutputPort());
  if (in.Chance(3))
  {
    move->AddPointId(in.Id(control->GetNumberOfPoints()));
  }
  move->SetTranslation(in.Coordinate(), in.Coordinate(), in.Coordinate());
  move->SetFalloffRadius(in.Chance(2) ? 0.0 : in.Coordinate());
  if (Run(move, messages, "vtkFFDMoveControlPoints (selection)"))
  {
    ++Counts.SelectionMoves;
    if (move->GetOutput()->GetNumberOfPoints() != control->GetNumberOfPoints() ||
      move->GetOutput()->GetNumberOfCells() != control->GetNumberOfCells() ||
      move->GetNumberOfChosenPoints() > control->GetNumberOfPoints())
    {
      Broken("vtkFFDMoveControlPoints changed the number of points or cells, or chose more "
             "points than there are");
    }
  }
}
}

const FFDFuzzCounts& FFDFuzzGetCounts()
{
  return Counts;
}

std::string FFDFuzzDescribeCounts()
{
  const FFDFuzzCounts& c = Counts;
  return "FFD fuzz paths: " + std::to_string(c.Runs) + " inputs, " +
    std::to_string(c.SurfacesMade) + " control surfaces made, " + std::to_string(c.Bound) +
    " objects bound (nearest " + std::to_string(c.BoundNearest) + ", blended " +
    std::to_string(c.BoundBlended) + ", limit " + std::to_string(c.BoundLimit) +
    ", blended limit " + std::to_string(c.BoundBlendedLimit) + ", volume " +
    std::to_string(c.BoundVolume) + "), " + std::to_string(c.Deformed) + " deformed (" +
    std::to_string(c.TamperedBindings) + " from tampered bindings), " +
    std::to_string(c.LocalUpdates) + " local updates, " + std::to_string(c.Refined) + " refined, " +
    std::to_string(c.OneStepDeformed) + " one-step deformations, " +
    std::to_string(c.SelectionMoves) + " selections moved";
}

namespace
{
/// Defers VTK's garbage collection to the end of one input: each filter's Delete would
/// otherwise walk the whole pipeline of the input for reference loops, which took a third of an
/// input's time.
class DeferredCollection
{
public:
  DeferredCollection() { vtkGarbageCollector::DeferredCollectionPush(); }
  ~DeferredCollection() { vtkGarbageCollector::DeferredCollectionPop(); }
  DeferredCollection(const DeferredCollection&) = delete;
  DeferredCollection& operator=(const DeferredCollection&) = delete;
};
}

int FFDFuzzOneInput(const std::uint8_t* data, std::size_t size)
{
  const DeferredCollection collectOnce;
  ++Counts.Runs;
  Reader in(data, size);
  const double scales[] = { 1.0, 1.0, 1.0, 1e-8, 1e8, 1e-150, 1e150, 1.0 };
  const double scale = scales[in.Int(0, 7)];
  const Mesh mesh = MakeControl(in);
  auto control = ToPolyData(mesh, scale, in);

  vtkNew<Messages> messages;
  vtkNew<vtkFFDControlSurface> surface;
  messages->Watch(surface);
  surface->SetInputData(control);
  surface->SetScheme(in.Int(0, 3));
  const bool limit = in.Chance(3);
  surface->SetLimit(limit);
  const bool triangles = !in.Chance(8);
  surface->SetOutputTriangles(triangles);
  // Levels 0 to 4, lowered so that the surface has at most about 1,500 face corners, 300 with
  // Limit on (a limit patch costs a small least-squares fit), so that most inputs take a few
  // milliseconds; 20,000 when the level's byte is 240 or more.
  std::size_t corners = 0;
  for (const auto& face : mesh.Faces)
  {
    corners += face.size();
  }
  const std::uint8_t levelByte = in.Byte();
  const std::size_t budget = levelByte >= 240 ? 20000 : (limit ? 300 : 1500);
  int level = levelByte % 5;
  while (level > 0 && corners * (std::size_t(1) << (2 * level)) > budget)
  {
    --level;
  }
  surface->SetLevel(level);
  const bool surfaceMade = Run(surface, messages, "vtkFFDControlSurface");
  if (surfaceMade)
  {
    ++Counts.SurfacesMade;
    CheckSurface(surface->GetOutput(), triangles);
  }

  auto object = MakeObject(in, scale);
  vtkNew<vtkFFDBind> bind;
  messages->Watch(bind);
  bind->SetInputData(object);
  bind->SetSurfaceConnection(surface->GetOutputPort());
  if (in.Chance(4))
  {
    bind->SetInfluenceControlPoint(in.Int(0, static_cast<int>(mesh.NumberOfPoints()) + 1));
  }
  if (in.Chance(3))
  {
    bind->SetBindingModeToBlended();
    bind->SetMaximumAnchors(in.Int(1, 8));
    bind->SetBlendWidth(in.Byte() / 32.0);
  }
  else if (in.Chance(3))
  {
    bind->SetBindingModeToVolume();
    bind->SetVolumeResolution(in.Int(6, 24)); // 6 and 7 are clamped to 8
    bind->SetVolumeBand(in.Byte() / 16.0);
  }
  else
  {
    // Not the default (volume on a 40-node grid): the paper's rule, the cheapest to fuzz.
    bind->SetBindingModeToNearest();
  }
  const bool bound = Run(bind, messages, "vtkFFDBind");
  if (bound)
  {
    ++Counts.Bound;
    CheckBound(vtkPointSet::SafeDownCast(bind->GetOutputDataObject(0)), object,
      surface->GetOutput()->GetNumberOfPolys());
  }

  // The moved control mesh: the same connectivity with moved points, or other settings.
  Mesh movedMesh = mesh;
  for (double& c : movedMesh.Points)
  {
    c += (in.Byte() - 128) / 256.0;
  }
  if (in.Chance(16) && !movedMesh.Points.empty())
  {
    movedMesh.Points[in.Byte() % movedMesh.Points.size()] = in.Coordinate();
  }
  if (in.Chance(16) && !movedMesh.Faces.empty() && !movedMesh.Faces[0].empty())
  {
    std::rotate(
      movedMesh.Faces[0].begin(), movedMesh.Faces[0].begin() + 1, movedMesh.Faces[0].end());
  }
  vtkNew<vtkFFDControlSurface> movedSurface;
  messages->Watch(movedSurface);
  auto movedControl = ToPolyData(movedMesh, scale, in);
  movedSurface->SetInputData(movedControl);
  movedSurface->SetScheme(in.Chance(8) ? in.Int(0, 3) : surface->GetScheme());
  movedSurface->SetLevel(in.Chance(8) ? std::max(0, level - 1) : level);
  movedSurface->SetLimit(surface->GetLimit());
  movedSurface->SetOutputTriangles(triangles);

  vtkNew<vtkFFDDeform> deform;
  messages->Watch(deform);
  const bool corrupt = bound && in.Chance(3);
  if (corrupt)
  {
    // Through copies, the way a saved and damaged file arrives.
    vtkSmartPointer<vtkPointSet> copy;
    copy.TakeReference(vtkPointSet::SafeDownCast(bind->GetOutputDataObject(0)->NewInstance()));
    copy->DeepCopy(bind->GetOutputDataObject(0));
    if (!Run(movedSurface, messages, "vtkFFDControlSurface (moved)"))
    {
      return 0;
    }
    vtkNew<vtkPolyData> moved;
    moved->DeepCopy(movedSurface->GetOutput());
    Corrupt(in, copy, moved);
    ++Counts.TamperedBindings;
    deform->SetInputData(copy);
    deform->SetSurfaceData(moved);
  }
  else
  {
    deform->SetInputConnection(bind->GetOutputPort());
    deform->SetSurfaceConnection(movedSurface->GetOutputPort());
  }
  const bool deformed = Run(deform, messages, "vtkFFDDeform");
  if (deformed)
  {
    ++Counts.Deformed;
    auto* output = vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0));
    // After a failed bind the deformation sees the bind's empty output: it must stay empty.
    vtkPointSet* input =
      bound ? object.Get() : vtkPointSet::SafeDownCast(deform->GetInputDataObject(0, 0));
    if (output->GetNumberOfPoints() != input->GetNumberOfPoints())
    {
      Broken("the deformed object has " + std::to_string(output->GetNumberOfPoints()) +
        " points instead of " + std::to_string(input->GetNumberOfPoints()));
    }
    if (!bound && !IsEmpty(output))
    {
      Broken("the deformation of an object whose binding failed is not empty");
    }
    if (output->GetNumberOfPoints() > 0 && !AllFinite(output->GetPoints()->GetData()))
    {
      Broken("the deformed object has non-finite points");
    }
    if (output->GetNumberOfCells() != input->GetNumberOfCells())
    {
      Broken("the deformed object lost cells");
    }
  }

  // Local updates: a few points of the moved control mesh move in place, as a drag moves them;
  // every result must hold the bits of a fresh, full evaluation.
  for (int round = deformed && !corrupt ? in.Int(0, 3) : 0; round > 0; --round)
  {
    const vtkIdType points = movedControl->GetNumberOfPoints();
    for (int k = in.Int(1, 3); k > 0 && points > 0; --k)
    {
      movedControl->GetPoints()->SetPoint(in.Byte() % points, scale * in.Coordinate(),
        scale * in.Coordinate(), scale * in.Coordinate());
    }
    movedControl->Modified();
    if (Run(deform, messages, "vtkFFDDeform (a local update)"))
    {
      ++Counts.LocalUpdates;
      CheckAgainstFullUpdate(movedSurface, deform);
    }
  }

  // A second round on the same pipeline: only control points move (the cached-topology path).
  if (surfaceMade && in.Chance(2) && control->GetNumberOfPoints() > 0)
  {
    control->GetPoints()->SetPoint(in.Byte() % control->GetNumberOfPoints(),
      scale * in.Coordinate(), scale * in.Coordinate(), scale * in.Coordinate());
    control->Modified();
    if (Run(surface, messages, "vtkFFDControlSurface (points moved)"))
    {
      CheckSurface(surface->GetOutput(), triangles);
    }
    if (!corrupt)
    {
      Run(deform, messages, "vtkFFDDeform (after the control points moved)");
    }
  }
  if (bound && !corrupt && in.Chance(2))
  {
    RefineStage(in, bind, surface, movedSurface, messages);
  }

  // The one-step filter against a chain of its own (every other input: it runs the whole
  // pipeline twice more), and the selection input of the control-point move.
  if (in.Chance(2))
  {
    FuzzOneStep(in, messages, object, control, movedControl, surface);
  }
  FuzzSelectionMove(in, messages, control);
  return 0;
}
