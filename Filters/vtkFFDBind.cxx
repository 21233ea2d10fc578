#include "vtkFFDBind.h"

#include "vtkFFDBindingArrays.h"
#include "vtkFFDLocalFrame.h"
#include "vtkFFDSurfaceLocator.h"
#include "vtkFFDThreading.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkWeakPointer.h"

#include <atomic>

vtkStandardNewMacro(vtkFFDBind);

namespace
{
/// Binds a range of object points; records the lowest point id it could not bind.
struct BindPoints
{
  vtkDataArray* Coordinates;
  const vtkFFDSurfaceLocator* Locator;
  const double* Normals;
  vtkIdType* Triangle;
  double* Barycentric;
  double* Local;
  std::atomic<vtkIdType> FirstFailure{ VTK_ID_MAX };
  std::atomic<vtkIdType> Failures{ 0 };

  void operator()(vtkIdType first, vtkIdType last)
  {
    vtkIdType hint = -1; // the previous point's triangle: object points are mostly coherent
    for (vtkIdType i = first; i < last; ++i)
    {
      double p[3];
      this->Coordinates->GetTuple(i, p);
      if (this->BindPoint(i, p, hint))
      {
        hint = this->Triangle[i];
      }
      else
      {
        ++this->Failures;
        vtkIdType known = this->FirstFailure.load();
        while (i < known && !this->FirstFailure.compare_exchange_weak(known, i))
        {
        }
      }
    }
  }

  bool BindPoint(vtkIdType i, const double p[3], vtkIdType hint)
  {
    vtkFFDSurfaceLocator::Nearest nearest;
    if (!this->Locator->FindNearest(p, hint, nearest))
    {
      return false;
    }
    const vtkIdType* corner = this->Locator->GetTriangle(nearest.Triangle);
    vtkFFDLocalFrame frame;
    frame.Set(this->Locator->GetPoint(corner[0]), this->Locator->GetPoint(corner[1]),
      this->Locator->GetPoint(corner[2]), this->Normals + 3 * corner[0],
      this->Normals + 3 * corner[1], this->Normals + 3 * corner[2], nearest.Weights[0],
      nearest.Weights[1]);
    this->Triangle[i] = nearest.Triangle;
    this->Barycentric[2 * i] = nearest.Weights[0];
    this->Barycentric[2 * i + 1] = nearest.Weights[1];
    return frame.ToLocal(p, this->Local + 3 * i);
  }
};

template <typename ArrayType>
vtkNew<ArrayType> MakeArray(const char* name, int components, vtkIdType tuples)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}
}

bool vtkFFDBind::CheckObjectPoints(vtkPointSet* object)
{
  vtkDataArray* coordinates = object->GetPoints()->GetData();
  vtkIdType bad = 0, first = -1;
  for (vtkIdType i = 0; i < coordinates->GetNumberOfTuples(); ++i)
  {
    double p[3];
    coordinates->GetTuple(i, p);
    if (!vtkMath::IsFinite(p[0]) || !vtkMath::IsFinite(p[1]) || !vtkMath::IsFinite(p[2]))
    {
      first = bad++ == 0 ? i : first;
    }
  }
  if (bad > 0)
  {
    vtkErrorMacro(<< bad << " object points have NaN or infinite coordinates (the first is point "
                  << first << "); nothing was bound");
    return false;
  }
  return true;
}

bool vtkFFDBind::AddInfluence(vtkPolyData* surface, vtkPointSet* output)
{
  vtkFFDBindingArrays::Stencils stencils;
  const std::string problem = vtkFFDBindingArrays::GetStencils(surface, stencils);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  const vtkIdType controlPoints = stencils.ControlPointCount->GetValue(0);
  const vtkIdType k = this->InfluenceControlPoint;
  if (k >= controlPoints)
  {
    vtkErrorMacro("InfluenceControlPoint is " << k << " but the control mesh has " << controlPoints
                                              << " points");
    return false;
  }
  auto* triangle = vtkIdTypeArray::SafeDownCast(
    output->GetPointData()->GetArray(vtkFFDBindingArrays::TriangleName));
  auto* barycentric = vtkDoubleArray::SafeDownCast(
    output->GetPointData()->GetArray(vtkFFDBindingArrays::BarycentricName));
  vtkCellArray* triangles = surface->GetPolys();
  const vtkIdType n = output->GetNumberOfPoints();
  auto influence = MakeArray<vtkDoubleArray>(vtkFFDBindingArrays::InfluenceName, 1, n);
  vtkFFDThreading::For(0, n,
    [&](vtkIdType first, vtkIdType last)
    {
      vtkNew<vtkIdList> corners;
      for (vtkIdType i = first; i < last; ++i)
      {
        triangles->GetCellAtId(triangle->GetValue(i), corners);
        const double b0 = barycentric->GetValue(2 * i), b1 = barycentric->GetValue(2 * i + 1);
        influence->SetValue(i,
          b0 * stencils.Weight(corners->GetId(0), k) + b1 * stencils.Weight(corners->GetId(1), k) +
            (1.0 - b0 - b1) * stencils.Weight(corners->GetId(2), k));
      }
    });
  output->GetPointData()->AddArray(influence);
  return true;
}

/// The last binding, kept so that a change of InfluenceControlPoint alone binds nothing anew.
struct vtkFFDBind::vtkInternals
{
  vtkSmartPointer<vtkIdTypeArray> Triangle;
  vtkSmartPointer<vtkDoubleArray> Barycentric;
  vtkSmartPointer<vtkDoubleArray> Local;
  // What the arrays were made from: the same objects, unmodified since.
  vtkWeakPointer<vtkPointSet> Object;
  vtkWeakPointer<vtkPolyData> Surface;
  vtkMTimeType ObjectTime = 0;
  vtkMTimeType SurfaceTime = 0;

  bool Holds(vtkPointSet* object, vtkPolyData* surface) const
  {
    return this->Triangle && this->Object == object && this->Surface == surface &&
      this->ObjectTime == object->GetMTime() && this->SurfaceTime == surface->GetMTime();
  }
};

vtkFFDBind::vtkFFDBind()
  : Internals(new vtkInternals)
{
}

vtkFFDBind::~vtkFFDBind() = default;

bool vtkFFDBind::BindObject(vtkPointSet* object, vtkPolyData* surface)
{
  vtkInternals& internals = *this->Internals;
  internals.Triangle = nullptr;
  const vtkIdType numberOfPoints = object->GetNumberOfPoints();
  if (numberOfPoints > 0 && !this->CheckObjectPoints(object))
  {
    return false;
  }
  auto triangle = MakeArray<vtkIdTypeArray>(vtkFFDBindingArrays::TriangleName, 1, numberOfPoints);
  auto barycentric =
    MakeArray<vtkDoubleArray>(vtkFFDBindingArrays::BarycentricName, 2, numberOfPoints);
  auto local = MakeArray<vtkDoubleArray>(vtkFFDBindingArrays::LocalName, 3, numberOfPoints);
  if (numberOfPoints > 0)
  {
    vtkFFDSurfaceLocator locator;
    if (!locator.Build(surface))
    {
      vtkErrorMacro(<< locator.Error());
      return false;
    }
    vtkNew<vtkDoubleArray> normals;
    normals->DeepCopy(surface->GetPointData()->GetArray(vtkFFDBindingArrays::NormalsName));

    vtkFFDThreading::UseThreadsUnlessChosen();
    BindPoints bind{ object->GetPoints()->GetData(), &locator, normals->GetPointer(0),
      triangle->GetPointer(0), barycentric->GetPointer(0), local->GetPointer(0) };
    vtkFFDThreading::ForInBlocks(this, numberOfPoints, bind);
    if (bind.Failures > 0)
    {
      vtkErrorMacro(<< bind.Failures << " object points could not be bound (the first is point "
                    << bind.FirstFailure << "): no nearest surface point was found, or the "
                    << "surface normal there lies in its triangle's plane");
      return false;
    }
  }
  internals.Triangle = triangle.Get();
  internals.Barycentric = barycentric.Get();
  internals.Local = local.Get();
  internals.Object = object;
  internals.Surface = surface;
  internals.ObjectTime = object->GetMTime();
  internals.SurfaceTime = surface->GetMTime();
  ++this->NumberOfBindings;
  return true;
}

int vtkFFDBind::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* object = vtkPointSet::GetData(inputVector[0]);
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[1]);
  vtkPointSet* output = vtkPointSet::GetData(outputVector);
  output->Initialize();

  const std::string surfaceProblem = vtkFFDBindingArrays::CheckSurface(surface);
  if (!surfaceProblem.empty())
  {
    vtkErrorMacro(<< surfaceProblem);
    return 0;
  }
  if (!this->Internals->Holds(object, surface) && !this->BindObject(object, surface))
  {
    return 0;
  }

  output->ShallowCopy(object);
  output->GetPointData()->AddArray(this->Internals->Triangle);
  output->GetPointData()->AddArray(this->Internals->Barycentric);
  output->GetPointData()->AddArray(this->Internals->Local);
  vtkFFDBindingArrays::SetSignature(output, vtkFFDBindingArrays::GetSignature(surface));
  if (this->InfluenceControlPoint >= 0 && !this->AddInfluence(surface, output))
  {
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkFFDBind::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InfluenceControlPoint: " << this->InfluenceControlPoint << "\n";
  os << indent << "NumberOfBindings: " << this->NumberOfBindings << "\n";
}
