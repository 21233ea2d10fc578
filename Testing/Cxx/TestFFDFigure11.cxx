// SPDX-License-Identifier: BSD-3-Clause
// The paper's figure 11 with numbers: the unit cube [-0.5, 0.5]^3 as 6 quads under each scheme
// at level 3. The figure shows the butterfly surface passing through the cube's corners and
// Loop shrinking the cube the most; this test measures it:
// - Modified Butterfly interpolates: every control vertex is a vertex of the surface (distance to
//   the nearest surface vertex at most 1e-15; the level-0 points are carried through unchanged).
// - Loop, Catmull-Clark and Doo-Sabin approximate: their surfaces keep off the corners (distance
//   from each corner to the surface printed, max and mean, must exceed 1e-3) and enclose less than
//   the cube (volume below 1).
// - Of the paper's three schemes (Doo-Sabin, Loop, Modified Butterfly), Loop shrinks the most:
//   its volume is below Doo-Sabin's and Butterfly's. Catmull-Clark, not in the paper's figure,
//   shrinks the quad cube even more than Loop shrinks its fan triangulation (both surfaces agree
//   with CGAL to 1e-12 in TestFFDReferenceSurfaces, so this is the schemes, not the filter): its
//   volume is printed and only required to be below the cube's.
// - Every surface is closed and outward: the enclosed volume (divergence theorem on the
//   triangles, cross-checked against vtkMassProperties) is positive. Butterfly's is printed only:
//   an interpolating surface may bulge out or cave in between the corners.

#include "FFDTestUtilities.h"

#include "vtkFFDControlSurface.h"

#include "vtkCellLocator.h"
#include "vtkGenericCell.h"
#include "vtkMassProperties.h"

#include <cstdlib>
#include <map>

namespace
{
struct Figures
{
  double Volume = 0.0;
  double MassPropertiesVolume = 0.0;
  double MaxToSurface = 0.0;
  double MeanToSurface = 0.0;
  double MaxToVertex = 0.0;
  vtkIdType Triangles = 0;
};

Figures Measure(vtkPolyData* cube, int scheme)
{
  vtkNew<vtkFFDControlSurface> surface;
  surface->SetInputData(cube);
  surface->SetScheme(scheme);
  surface->SetLevel(3);
  surface->Update();
  vtkPolyData* output = surface->GetOutput();
  Figures figures;
  figures.Triangles = output->GetNumberOfPolys();
  if (figures.Triangles == 0)
  {
    return figures;
  }
  figures.Volume = ffdtest::SignedVolume(output);
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(output);
  mass->Update();
  figures.MassPropertiesVolume = mass->GetVolume();

  vtkNew<vtkCellLocator> cells;
  cells->SetDataSet(output);
  cells->BuildLocator();
  vtkNew<vtkStaticPointLocator> points;
  points->SetDataSet(output);
  points->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType i = 0; i < cube->GetNumberOfPoints(); ++i)
  {
    double corner[3], closest[3], vertex[3], distance2;
    vtkIdType cellId;
    int subId;
    cube->GetPoint(i, corner);
    cells->FindClosestPoint(corner, closest, cell, cellId, subId, distance2);
    const double toSurface = std::sqrt(distance2);
    figures.MaxToSurface = std::max(figures.MaxToSurface, toSurface);
    figures.MeanToSurface += toSurface / cube->GetNumberOfPoints();
    output->GetPoint(points->FindClosestPoint(corner), vertex);
    figures.MaxToVertex =
      std::max(figures.MaxToVertex, std::sqrt(vtkMath::Distance2BetweenPoints(corner, vertex)));
  }
  return figures;
}
}

int TestFFDFigure11(int, char*[])
{
  auto cube = ffdtest::MakeCube(0.5);
  std::map<int, Figures> figures;
  bool ok = true;
  std::cout << "unit cube, level 3: scheme, triangles, enclosed volume (vtkMassProperties), "
               "corner-to-surface max / mean, corner-to-nearest-vertex max"
            << std::endl;
  for (int scheme : { vtkFFDControlSurface::LOOP, vtkFFDControlSurface::CATMULL_CLARK,
         vtkFFDControlSurface::DOO_SABIN, vtkFFDControlSurface::MODIFIED_BUTTERFLY })
  {
    const Figures f = Measure(cube, scheme);
    figures[scheme] = f;
    std::cout << "  " << vtkFFDControlSurface::GetSchemeName(scheme) << ": " << f.Triangles
              << " triangles, volume " << f.Volume << " (" << f.MassPropertiesVolume
              << "), corner to surface " << ffdtest::Format(f.MaxToSurface) << " / "
              << ffdtest::Format(f.MeanToSurface) << ", corner to vertex "
              << ffdtest::Format(f.MaxToVertex) << std::endl;
    const std::string name = vtkFFDControlSurface::GetSchemeName(scheme);
    ok &= ffdtest::Check(f.Triangles > 0 && f.Volume > 0.0 &&
        std::abs(f.Volume - f.MassPropertiesVolume) <= 1e-6 * f.Volume,
      name + ": a closed outward surface, volume " + std::to_string(f.Volume) +
        " > 0, vtkMassProperties agrees to 1e-6");
    if (scheme == vtkFFDControlSurface::MODIFIED_BUTTERFLY)
    {
      ok &= ffdtest::Check(f.MaxToVertex <= 1e-15,
        name + " interpolates: every corner is a surface vertex (largest distance " +
          ffdtest::Format(f.MaxToVertex) + ", tolerance 1e-15)");
    }
    else
    {
      ok &= ffdtest::Check(f.Volume < 1.0 && f.MaxToSurface > 1e-3,
        name + " approximates: volume " + std::to_string(f.Volume) +
          " below the cube's 1, corners off the surface by up to " +
          ffdtest::Format(f.MaxToSurface) + " (must exceed 1e-3)");
    }
  }
  const double loop = figures[vtkFFDControlSurface::LOOP].Volume;
  const double catmullClark = figures[vtkFFDControlSurface::CATMULL_CLARK].Volume;
  const double dooSabin = figures[vtkFFDControlSurface::DOO_SABIN].Volume;
  const double butterfly = figures[vtkFFDControlSurface::MODIFIED_BUTTERFLY].Volume;
  ok &= ffdtest::Check(loop < dooSabin && loop < butterfly,
    "Loop shrinks the most of the paper's three: volume " + std::to_string(loop) + " < Doo-Sabin " +
      std::to_string(dooSabin) + " and < Modified Butterfly " + std::to_string(butterfly) +
      " (Catmull-Clark: " + std::to_string(catmullClark) + ")");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
