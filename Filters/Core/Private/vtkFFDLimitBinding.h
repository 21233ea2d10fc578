// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDLimitBinding
 * @brief   Binds points to their nearest point on the exact limit surface (private).
 *
 * With Limit on, Loop and Catmull-Clark surfaces are bound to the limit surface itself, not to
 * the facets of a level: facets give each point a frame that jumps from one triangle
 * to the next, and the deformed object kinks there; the limit surface's tangents and normal
 * change smoothly, and so does the deformation.
 *
 * Prepare() evaluates the limit patches (vtkFFDLimitPatches) at the rest control points and
 * tessellates each ptex face into a grid of `perSide` segments a side (about the level's facets),
 * for a closest-point structure (vtkFFDSurfaceLocator) that finds a start. Bind() then takes the
 * nearest point of that tessellation, carries it to its ptex face and parameters, and finishes
 * with Newton steps on the distance to the limit patch (second derivatives from the patch basis,
 * Gauss-Newton where the Hessian is not positive, steps halved until the distance falls, kept in
 * the face's domain). Where the result stops on the face's border, the nearest point may lie in
 * a neighbouring face: every face the tessellation brings within reach is tried the same way and
 * the nearest result wins (ties to the lowest face id), so the foot point moves continuously
 * across ptex edges. The point is stored as its patch, (s, t) and its coordinates in the
 * orthonormal limit frame there (vtkFFDLimitFrame). Bind() is thread-safe after Prepare().
 */
#ifndef vtkFFDLimitBinding_h
#define vtkFFDLimitBinding_h

#include "vtkFFDLimitPatches.h"
#include "vtkFFDSurfaceLocator.h"

#include <string>
#include <vector>

class vtkFFDLimitBinding
{
public:
  /** Ready `patches` (kept by reference) at these control points for binding. */
  bool Prepare(const vtkFFDLimitPatches& patches, const double* controlPoints, int perSide);
  const std::string& Error() const { return this->ErrorMessage; }

  /** A point's binding. */
  struct Bound
  {
    int Patch = -1;
    double S = 0.0;
    double T = 0.0;
    double Local[3] = { 0.0, 0.0, 0.0 };
  };
  /**
   * Bind `p`. `hint` is a tessellation triangle near `p` (or -1), updated to this point's. False
   * when no start was found or the limit frame degenerates there.
   */
  bool Bind(const double p[3], vtkIdType& hint, Bound& bound) const;

private:
  /** The result of Newton steps in one ptex face. */
  struct Foot
  {
    int Face = -1;
    double S = 0.0;
    double T = 0.0;
    double Distance2 = 0.0;
    bool OnBorder = false;
  };
  Foot Project(const double p[3], int face, double s, double t) const;
  /** `bound` from the foot point: its patch, parameters and p in the limit frame there. */
  bool Store(const double p[3], const Foot& foot, Bound& bound) const;
  /** Ptex parameters of the point of tessellation triangle `triangle` with these weights. */
  void Parameters(vtkIdType triangle, const double weights[2], double& s, double& t) const;
  bool Tessellate(int perSide);

  const vtkFFDLimitPatches* Patches = nullptr;
  std::vector<double> PatchPoints;
  vtkFFDSurfaceLocator Locator;
  std::vector<double> VertexParameters; // (s, t) of each tessellation vertex
  std::vector<int> TriangleFaces;       // ptex face of each tessellation triangle
  double Reach = 0.0;                   // how far the tessellation may be from the surface
  std::string ErrorMessage;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDLimitBinding.h
