// SPDX-License-Identifier: BSD-3-Clause
// A bound object saved and read back deforms exactly as the one in memory: a vtkPolyData as
// .vtp and a vtkUnstructuredGrid (tetrahedra) as .vtu, each written by VTK's XML writers in
// binary (inline base64) and ASCII modes. Appended mode is left out: with Debian 12's expat
// (reparse deferral, backported) this VTK 9.2 cannot read back any appended file of more than a
// few points, ours or not. The deformed points must be bitwise equal, the binding
// arrays and the signature must come back unchanged, and the other arrays and cells pass through.
// Both kinds of nearest binding: on the facets (Loop) and on the exact limit surface
// (Catmull-Clark with Limit, with its FFDLimitSignature), and the blended binding with limit
// anchors on that surface (FFDBlendLimitPatch, ..., with FFDLimitSignature and FFDBlendWidth).

#include "FFDTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkDelaunay3D.h"
#include "vtkDoubleArray.h"
#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
using ffdtest::Check;

bool SameBytes(vtkDataArray* a, vtkDataArray* b)
{
  return a && b && a->GetDataType() == b->GetDataType() &&
    a->GetNumberOfValues() == b->GetNumberOfValues() &&
    a->GetNumberOfComponents() == b->GetNumberOfComponents() &&
    std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
      a->GetNumberOfValues() * a->GetDataTypeSize()) == 0;
}

std::string Signature(vtkDataObject* data, const char* name = "FFDSignature")
{
  auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && array->GetNumberOfValues() ? array->GetValue(0) : "";
}

vtkSmartPointer<vtkPointSet> Deformed(vtkPointSet* bound, vtkPolyData* surface, std::string& errors)
{
  vtkNew<ffdtest::MessageObserver> observer;
  vtkNew<vtkFFDDeform> deform;
  observer->Watch(deform);
  deform->SetInputData(bound);
  deform->SetSurfaceData(surface);
  if (!deform->GetExecutive()->Update() || !observer->Errors.empty())
  {
    errors = observer->Errors;
    return nullptr;
  }
  vtkSmartPointer<vtkPointSet> result;
  result.TakeReference(vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0)->NewInstance()));
  result->DeepCopy(deform->GetOutputDataObject(0));
  return result;
}

template <typename Writer, typename Reader>
bool RoundTrip(vtkPointSet* bound, vtkPolyData* moved, const std::filesystem::path& file, int mode,
  const std::string& what)
{
  vtkNew<Writer> writer;
  writer->SetInputData(bound);
  writer->SetFileName(file.string().c_str());
  if (mode == 0)
  {
    writer->SetDataModeToBinary();
  }
  else
  {
    writer->SetDataModeToAscii();
  }
  bool ok = Check(writer->Write() == 1, what + ": written");
  vtkNew<Reader> reader;
  reader->SetFileName(file.string().c_str());
  reader->Update();
  vtkPointSet* read = reader->GetOutput();
  ok &= Check(read->GetNumberOfPoints() == bound->GetNumberOfPoints() &&
      read->GetNumberOfCells() == bound->GetNumberOfCells(),
    what + ": read back with as many points and cells");
  const bool blendedLimit = bound->GetPointData()->HasArray("FFDBlendLimitPatch");
  const bool limit = blendedLimit || bound->GetPointData()->HasArray("FFDLimitPatch");
  const std::vector<const char*> names = blendedLimit
    ? std::vector<const char*>{ "FFDBlendLimitPatch", "FFDBlendLimitParameter",
        "FFDBlendLimitLocal", "FFDBlendLimitWeight", "Label" }
    : (limit ? std::vector<const char*>{ "FFDLimitPatch", "FFDLimitParameter", "FFDLimitLocal",
                 "Label" }
             : std::vector<const char*>{ "FFDTriangle", "FFDBarycentric", "FFDLocal", "Label" });
  for (const char* name : names)
  {
    ok &=
      Check(SameBytes(read->GetPointData()->GetArray(name), bound->GetPointData()->GetArray(name)),
        what + ": " + name + " read back bitwise");
  }
  ok &= Check(Signature(read) == Signature(bound) && !Signature(read).empty(),
    what + ": the signature read back");
  ok &= Check(!limit ||
      (Signature(read, "FFDLimitSignature") == Signature(bound, "FFDLimitSignature") &&
        !Signature(read, "FFDLimitSignature").empty()),
    what + ": the limit signature read back");

  std::string errors;
  auto inMemory = Deformed(bound, moved, errors);
  auto fromFile = Deformed(read, moved, errors);
  ok &= Check(inMemory && fromFile, what + ": both deform without error " + errors);
  if (inMemory && fromFile)
  {
    ok &= Check(SameBytes(inMemory->GetPoints()->GetData(), fromFile->GetPoints()->GetData()),
      what + ": deformed bitwise as the object in memory");
    ok &= Check(fromFile->GetNumberOfCells() == bound->GetNumberOfCells() &&
        fromFile->GetPointData()->GetArray("Label"),
      what + ": cells and other arrays pass through");
    ok &= Check(ffdtest::MaxDistance(inMemory, bound) > 1e-3, what + ": the points really moved");
  }
  if (ok && !std::getenv("FFD_KEEP_FILES"))
  {
    std::filesystem::remove(file);
  }
  else
  {
    std::cout << "  kept " << file << " to look at" << std::endl;
  }
  return ok;
}
}

int TestFFDSaveLoad(int, char*[])
{
  auto control = ffdtest::MakeBox(2);
  auto moved = ffdtest::MakeBox(2);
  moved->GetPoints()->SetPoint(0, -1.4, -1.3, -1.2);
  moved->GetPoints()->SetPoint(5, 0.2, -1.5, -0.9);
  vtkNew<vtkFFDControlSurface> surface, movedSurface, limitSurface, movedLimitSurface;
  surface->SetInputData(control);
  movedSurface->SetInputData(moved);
  surface->Update();
  movedSurface->Update();
  for (vtkFFDControlSurface* limit : { limitSurface.Get(), movedLimitSurface.Get() })
  {
    limit->SetInputData(limit == limitSurface ? control : moved);
    limit->SetSchemeToCatmullClark();
    limit->LimitOn();
    limit->Update();
  }

  // The objects: a point cloud with vertex cells and a tetrahedral grid, each with an extra
  // point array.
  auto cloud = ffdtest::MakePointShells({ 0.4, 0.9, 1.3 }, 400, 1.0, 5);
  vtkNew<vtkDelaunay3D> delaunay;
  delaunay->SetInputData(ffdtest::MakePointShells({ 0.5, 1.0 }, 150, 1.0, 9));
  delaunay->Update();
  vtkNew<vtkUnstructuredGrid> grid;
  grid->DeepCopy(delaunay->GetOutput());
  for (vtkPointSet* object : { static_cast<vtkPointSet*>(cloud), static_cast<vtkPointSet*>(grid) })
  {
    vtkNew<vtkDoubleArray> label;
    label->SetName("Label");
    label->SetNumberOfTuples(object->GetNumberOfPoints());
    for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
    {
      label->SetValue(i, 0.1 * static_cast<double>(i));
    }
    object->GetPointData()->AddArray(label);
  }

  const auto folder = std::filesystem::temp_directory_path() /
    ("ffd-save-load-" + std::to_string(static_cast<long>(getpid())));
  std::filesystem::create_directories(folder);
  bool ok = Check(grid->GetNumberOfCells() > 100, "the tetrahedral grid has cells");
  const char* modes[] = { "binary", "ascii" };
  for (int mode = 0; mode < 6; ++mode)
  {
    const bool onLimit = mode >= 2;
    const bool blended = mode >= 4;
    vtkFFDControlSurface* rest = onLimit ? limitSurface.Get() : surface.Get();
    vtkPolyData* movedOutput = (onLimit ? movedLimitSurface : movedSurface)->GetOutput();
    for (int kind = 0; kind < 2; ++kind)
    {
      vtkNew<vtkFFDBind> bind;
      bind->SetBindingModeToNearest(); // the paper's rule: its arrays are compared here; the volume
                                       // binding has its own file test
      bind->SetInputData(kind == 0 ? static_cast<vtkPointSet*>(cloud) : grid.Get());
      bind->SetSurfaceConnection(rest->GetOutputPort());
      if (blended)
      {
        bind->SetBindingModeToBlended();
        bind->SetMaximumAnchors(6);
      }
      bind->Update();
      vtkSmartPointer<vtkPointSet> bound;
      bound.TakeReference(vtkPointSet::SafeDownCast(bind->GetOutputDataObject(0)->NewInstance()));
      bound->DeepCopy(bind->GetOutputDataObject(0));
      const std::string name =
        std::string(modes[mode % 2]) + (blended ? "-blended-limit" : (onLimit ? "-limit" : ""));
      const std::string what = std::string(kind == 0 ? ".vtp" : ".vtu") + " " + name;
      if (kind == 0)
      {
        ok &= RoundTrip<vtkXMLPolyDataWriter, vtkXMLPolyDataReader>(
          bound, movedOutput, folder / ("bound-" + name + ".vtp"), mode % 2, what);
      }
      else
      {
        ok &= RoundTrip<vtkXMLUnstructuredGridWriter, vtkXMLUnstructuredGridReader>(
          bound, movedOutput, folder / ("bound-" + name + ".vtu"), mode % 2, what);
      }
    }
  }
  if (ok && !std::getenv("FFD_KEEP_FILES"))
  {
    std::filesystem::remove_all(folder);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
