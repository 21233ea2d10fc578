#include "vtkFFDBindingArrays.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <sstream>

const char* const vtkFFDBindingArrays::SignatureName = "FFDSignature";
const char* const vtkFFDBindingArrays::NormalsName = "Normals";
const char* const vtkFFDBindingArrays::TriangleName = "FFDTriangle";
const char* const vtkFFDBindingArrays::BarycentricName = "FFDBarycentric";
const char* const vtkFFDBindingArrays::LocalName = "FFDLocal";

std::string vtkFFDBindingArrays::GetSignature(vtkDataObject* data)
{
  vtkFieldData* field = data ? data->GetFieldData() : nullptr;
  auto* signature =
    field ? vtkStringArray::SafeDownCast(field->GetAbstractArray(SignatureName)) : nullptr;
  return signature && signature->GetNumberOfValues() > 0 ? signature->GetValue(0) : "";
}

void vtkFFDBindingArrays::SetSignature(vtkDataObject* data, const std::string& signature)
{
  vtkNew<vtkStringArray> array;
  array->SetName(SignatureName);
  array->InsertNextValue(signature);
  data->GetFieldData()->AddArray(array);
}

std::string vtkFFDBindingArrays::CheckSurface(vtkPolyData* surface)
{
  std::ostringstream why;
  if (!surface)
  {
    return "no control surface is connected to port 1 (SetSurfaceConnection)";
  }
  const vtkIdType triangles = surface->GetPolys()->GetNumberOfCells();
  if (triangles == 0)
  {
    return "the control surface on port 1 has no triangles";
  }
  if (surface->GetPolys()->IsHomogeneous() != 3)
  {
    return "the control surface on port 1 has polygons that are not triangles; turn "
           "OutputTriangles on in vtkFFDControlSurface";
  }
  vtkDataArray* normals = surface->GetPointData()->GetArray(NormalsName);
  if (!normals || normals->GetNumberOfComponents() != 3 ||
    normals->GetNumberOfTuples() != surface->GetNumberOfPoints())
  {
    why << "the control surface on port 1 has no 3-component point array '" << NormalsName
        << "' with one tuple per point (" << surface->GetNumberOfPoints() << ")";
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
}

std::string vtkFFDBindingArrays::GetArrays(vtkPointSet* object, Arrays& arrays)
{
  vtkDataArray *triangle, *barycentric, *local;
  std::string why = CheckArray(object, TriangleName, 1, triangle);
  if (why.empty())
  {
    why = CheckArray(object, BarycentricName, 2, barycentric);
  }
  if (why.empty())
  {
    why = CheckArray(object, LocalName, 3, local);
  }
  if (!why.empty())
  {
    return why;
  }
  if (triangle->GetDataType() == VTK_FLOAT || triangle->GetDataType() == VTK_DOUBLE)
  {
    return std::string("point array '") + TriangleName + "' must hold integers";
  }
  arrays.Triangle = AsType<vtkIdTypeArray>(triangle);
  arrays.Barycentric = AsType<vtkDoubleArray>(barycentric);
  arrays.Local = AsType<vtkDoubleArray>(local);
  return "";
}
