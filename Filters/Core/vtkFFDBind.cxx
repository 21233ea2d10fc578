// SPDX-License-Identifier: BSD-3-Clause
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

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <vector>

vtkStandardNewMacro(vtkFFDBind);

namespace
{
/// Binds a range of object points; records the lowest point id it could not bind.
struct BindPoints
{
  const vtkIdType* Order; // the points, nearby points next to each other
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
    vtkIdType hint = -1; // the previous point's triangle, near in space
    for (vtkIdType k = first; k < last; ++k)
    {
      const vtkIdType i = this->Order[k];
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

/**
 * The point ids in the order of the cells of a grid over their bounds (about 8 points a cell),
 * cell by cell, by a counting sort. Neighbours in this order are near in space, whatever the
 * order of the input (a shuffled point cloud), so each point's nearest triangle is a tight
 * bound for the next point's search.
 */
std::vector<vtkIdType> SpatialOrder(vtkDataArray* coordinates)
{
  const vtkIdType n = coordinates->GetNumberOfTuples();
  double bounds[6];
  coordinates->GetRange(bounds, 0);
  coordinates->GetRange(bounds + 2, 1);
  coordinates->GetRange(bounds + 4, 2);
  const double cells = std::max(1.0, std::cbrt(static_cast<double>(n) / 8.0));
  vtkIdType divisions[3];
  double scale[3];
  for (int a = 0; a < 3; ++a)
  {
    divisions[a] = static_cast<vtkIdType>(std::min(1024.0, cells));
    const double extent = bounds[2 * a + 1] - bounds[2 * a];
    scale[a] = extent > 0.0 ? (divisions[a] - 1e-9) / extent : 0.0;
  }
  std::vector<vtkIdType> cellOf(n), start(divisions[0] * divisions[1] * divisions[2] + 1, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    coordinates->GetTuple(i, p);
    vtkIdType index[3];
    for (int a = 0; a < 3; ++a)
    {
      index[a] = std::min(divisions[a] - 1,
        std::max<vtkIdType>(0, static_cast<vtkIdType>((p[a] - bounds[2 * a]) * scale[a])));
    }
    // Rows along x alternate direction, so consecutive cells stay adjacent.
    const vtkIdType row = index[1] + divisions[1] * index[2];
    const vtkIdType x = row % 2 == 0 ? index[0] : divisions[0] - 1 - index[0];
    cellOf[i] = x + divisions[0] * row;
    ++start[cellOf[i] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<vtkIdType> order(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    order[start[cellOf[i]]++] = i;
  }
  return order;
}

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

  // The closest-point structure of the last surface, kept while that surface is unchanged, so
  // a new or modified object (a time series of objects, another object on the same control
  // mesh) does not build it again.
  std::unique_ptr<vtkFFDSurfaceLocator> Locator;
  vtkNew<vtkDoubleArray> Normals;
  vtkWeakPointer<vtkPolyData> LocatorSurface;
  vtkMTimeType LocatorSurfaceTime = 0;

  bool Holds(vtkPointSet* object, vtkPolyData* surface) const
  {
    return this->Triangle && this->Object == object && this->Surface == surface &&
      this->ObjectTime == object->GetMTime() && this->SurfaceTime == surface->GetMTime();
  }

  bool HoldsLocator(vtkPolyData* surface) const
  {
    return this->Locator && this->LocatorSurface == surface &&
      this->LocatorSurfaceTime == surface->GetMTime();
  }
};

vtkFFDBind::vtkFFDBind()
  : Internals(new vtkInternals)
{
}

vtkFFDBind::~vtkFFDBind() = default;

bool vtkFFDBind::PrepareLocator(vtkPolyData* surface)
{
  vtkInternals& internals = *this->Internals;
  if (internals.HoldsLocator(surface))
  {
    return true;
  }
  internals.Locator.reset(new vtkFFDSurfaceLocator);
  internals.LocatorSurface = nullptr;
  if (!internals.Locator->Build(surface))
  {
    vtkErrorMacro(<< internals.Locator->Error());
    internals.Locator.reset();
    return false;
  }
  internals.Normals->DeepCopy(
    surface->GetPointData()->GetArray(vtkFFDBindingArrays::NormalsName));
  internals.LocatorSurface = surface;
  internals.LocatorSurfaceTime = surface->GetMTime();
  ++this->NumberOfLocatorBuilds;
  return true;
}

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
    if (!this->PrepareLocator(surface))
    {
      return false;
    }
    const std::vector<vtkIdType> order = SpatialOrder(object->GetPoints()->GetData());
    BindPoints bind{ order.data(), object->GetPoints()->GetData(), internals.Locator.get(),
      internals.Normals->GetPointer(0),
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
  os << indent << "NumberOfLocatorBuilds: " << this->NumberOfLocatorBuilds << "\n";
}
