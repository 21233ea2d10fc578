// SPDX-License-Identifier: BSD-3-Clause
// The segment of issue 20, shared by the tests of the limit bindings: 4,000 (or more) points on
// a straight segment 0.55 below the top of a box of half size Top (x from -0.35 to 0.35, so the
// top face is always the nearest), the box's top bent by z += 0.4 cos(1.3 x), and how smooth
// the deformed segment is: its largest second difference |p''| and the turn of its tangent
// between neighbouring samples. A kink shows as a |p''| that grows with finer sampling, and as a
// turn far above the median.
#ifndef FFDTestSegment_h
#define FFDTestSegment_h

#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ffdsegment
{
constexpr double Top = 1.0; // the box's half size: its top at z = 1
constexpr double KinkLevel = 5.0;

inline vtkSmartPointer<vtkPolyData> Segment(int samples)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < samples; ++i)
  {
    points->InsertNextPoint(-0.35 + 0.7 * i / (samples - 1), 0.0, Top - 0.55);
  }
  auto segment = vtkSmartPointer<vtkPolyData>::New();
  segment->SetPoints(points);
  return segment;
}

/// The sample spacing of Segment(samples).
inline double Spacing(int samples)
{
  return 0.7 / (samples - 1);
}

/// The box with its top bent: z += 0.4 cos(1.3 x) on the top's control points.
inline vtkSmartPointer<vtkPolyData> Bent(vtkPolyData* box)
{
  auto bent = vtkSmartPointer<vtkPolyData>::New();
  bent->DeepCopy(box);
  for (vtkIdType i = 0; i < bent->GetNumberOfPoints(); ++i)
  {
    double p[3];
    bent->GetPoint(i, p);
    if (p[2] > Top - 1e-9)
    {
      p[2] += 0.4 * std::cos(1.3 * p[0]);
      bent->GetPoints()->SetPoint(i, p);
    }
  }
  return bent;
}

/// Largest, median and 90th-percentile |p''|, largest and median turn (degrees) between
/// neighbouring samples, and the kinks: runs of samples whose |p''| exceeds KinkLevel.
struct Smoothness
{
  double SecondDifference = 0.0;
  double LargestTurn = 0.0;
  double MedianTurn = 0.0;
  double MedianSecondDifference = 0.0;
  double P90SecondDifference = 0.0;
  vtkIdType Kinks = 0;
};

inline Smoothness Measure(vtkPointSet* deformed, double spacing)
{
  Smoothness result;
  std::vector<double> turns, seconds;
  bool inKink = false;
  const vtkIdType n = deformed->GetNumberOfPoints();
  for (vtkIdType i = 1; i + 1 < n; ++i)
  {
    double a[3], b[3], c[3];
    deformed->GetPoint(i - 1, a);
    deformed->GetPoint(i, b);
    deformed->GetPoint(i + 1, c);
    double second[3], before[3], after[3];
    for (int k = 0; k < 3; ++k)
    {
      second[k] = (a[k] - 2.0 * b[k] + c[k]) / (spacing * spacing);
      before[k] = b[k] - a[k];
      after[k] = c[k] - b[k];
    }
    const double size = vtkMath::Norm(second);
    result.SecondDifference = std::max(result.SecondDifference, size);
    seconds.push_back(size);
    const bool kink = size > KinkLevel;
    result.Kinks += kink && !inKink ? 1 : 0;
    inKink = kink;
    turns.push_back(vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(before, after)));
  }
  result.LargestTurn = *std::max_element(turns.begin(), turns.end());
  std::nth_element(turns.begin(), turns.begin() + turns.size() / 2, turns.end());
  result.MedianTurn = turns[turns.size() / 2];
  std::sort(seconds.begin(), seconds.end());
  result.MedianSecondDifference = seconds[seconds.size() / 2];
  result.P90SecondDifference = seconds[seconds.size() * 9 / 10];
  return result;
}
}

#endif
