// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDBindingKind.h"

#include "vtkFFDBindingLayouts.h"

#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

vtkStandardNewMacro(vtkFFDBindingKind);

using vtkFFDBindingLayouts::Layout;
using vtkFFDBindingLayouts::Row;
using vtkFFDBindingLayouts::Rows;

const char* vtkFFDBindingKind::GetName(int kind)
{
  const Layout* row = Row(kind);
  return row ? row->Name : nullptr;
}

bool vtkFFDBindingKind::IsLimit(int kind)
{
  const Layout* row = Row(kind);
  return row && row->Limit;
}

bool vtkFFDBindingKind::IsBlended(int kind)
{
  const Layout* row = Row(kind);
  return row && row->Blended;
}

int vtkFFDBindingKind::GetNumberOfArrays(int kind)
{
  const Layout* row = Row(kind);
  return row ? row->NumberOfArrays : 0;
}

const char* vtkFFDBindingKind::GetArrayName(int kind, int index)
{
  const Layout* row = Row(kind);
  return row && index >= 0 && index < row->NumberOfArrays ? row->Arrays[index] : nullptr;
}

int vtkFFDBindingKind::GetComponentsPerAnchor(int kind, int index)
{
  const Layout* row = Row(kind);
  return row && index >= 0 && index < row->NumberOfArrays ? row->ComponentsPerAnchor[index] : 0;
}

int vtkFFDBindingKind::Find(vtkPointSet* object)
{
  vtkPointData* data = object ? object->GetPointData() : nullptr;
  // Volume first, then limit kinds before facet kinds and blended before nearest, the order
  // vtkFFDDeform has always read them in; vtkFFDBind's output carries one kind (it removes the
  // arrays of the others).
  for (int kind : { VOLUME, BLENDED_LIMIT, NEAREST_LIMIT, BLENDED, NEAREST })
  {
    if (data && data->GetAbstractArray(Rows[kind].Arrays[0]))
    {
      return kind;
    }
  }
  return -1;
}

void vtkFFDBindingKind::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int kind = 0; kind < NUMBER_OF_KINDS; ++kind)
  {
    os << indent << Rows[kind].Name << ":";
    for (int a = 0; a < Rows[kind].NumberOfArrays; ++a)
    {
      os << " " << Rows[kind].Arrays[a];
    }
    os << "\n";
  }
}
