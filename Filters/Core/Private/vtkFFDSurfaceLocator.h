// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDSurfaceLocator
 * @brief   Nearest point on a triangle surface, through Embree, exact in double (private).
 *
 * Embree builds its BVH in single precision. To keep large or far-off coordinates accurate the
 * surface is recentred in double before it goes to float, every candidate triangle's projection
 * is recomputed in double from the original coordinates, and the query radius Embree prunes with
 * is padded by the float rounding of the scene, so no triangle that could win is skipped. The
 * radius is seeded with the distance to a hint triangle (the answer for a nearby point), which
 * keeps the search short for coherent objects, far points and points on the medial axis alike.
 * Ties go to the lowest triangle id, so the answer depends neither on the hint nor on the
 * traversal order or threads. FindNearest() is thread-safe after Build().
 */

#ifndef vtkFFDSurfaceLocator_h
#define vtkFFDSurfaceLocator_h

#include "vtkType.h"

#include <string>
#include <vector>

class vtkPolyData;

class vtkFFDSurfaceLocator
{
public:
  vtkFFDSurfaceLocator();
  ~vtkFFDSurfaceLocator();
  vtkFFDSurfaceLocator(const vtkFFDSurfaceLocator&) = delete;
  vtkFFDSurfaceLocator& operator=(const vtkFFDSurfaceLocator&) = delete;

  /** Build the search structure over the triangles of `surface`. False and Error() on failure. */
  bool Build(vtkPolyData* surface);
  const std::string& Error() const { return this->ErrorMessage; }

  /** The nearest point to `p`: its triangle and the barycentric weights of its first two corners.
   */
  struct Nearest
  {
    vtkIdType Triangle = -1;
    double Weights[2] = { 0.0, 0.0 };
    double Distance2 = 0.0;
  };

  /**
   * Find the nearest point to `p`. `hint` is a triangle likely to be near (or -1): it only
   * bounds the search, the answer is the same whatever it is. False when nothing was found.
   */
  bool FindNearest(const double p[3], vtkIdType hint, Nearest& nearest) const;

  /**
   * Every triangle within `radius` of `p`, with its nearest point to `p`, appended to `found`
   * in no particular order (a blended binding's candidates).
   */
  void FindWithin(const double p[3], double radius, std::vector<Nearest>& found) const;

  /** What VisitWithin() calls for each triangle it meets. */
  class Visitor
  {
  public:
    virtual ~Visitor() = default;
    /** Look at `triangle`; return the radius to search from now on (at most the last one). */
    virtual double Visit(vtkIdType triangle) = 0;
  };

  /**
   * Call `visitor` for every triangle with an area that may lie within `radius` of `p` (and
   * for some farther: the visitor measures), in no particular order. The visitor narrows the
   * search as it goes: a search for the few nearest by some measure at least the distance
   * skips the triangles beyond the farthest it keeps.
   */
  void VisitWithin(const double p[3], double radius, Visitor& visitor) const;

  /** Squared distance from `p` to triangle `t`; the barycentric weights of its nearest point. */
  double Distance2ToTriangle(const double p[3], vtkIdType t, double weights[3]) const;

  const double* GetPoint(vtkIdType id) const { return &this->Points[3 * id]; }
  const vtkIdType* GetTriangle(vtkIdType t) const { return &this->Triangles[3 * t]; }

private:
  struct Query;
  struct Gather;
  struct Narrowing;
  static bool VisitTriangle(struct RTCPointQueryFunctionArguments* args);
  static bool GatherTriangle(struct RTCPointQueryFunctionArguments* args);
  static bool NarrowTriangle(struct RTCPointQueryFunctionArguments* args);
  bool Search(const double p[3], float radius, Nearest& nearest) const;
  float PaddedRadius(double distance2) const;
  /** Whether Embree can place `p` in single precision (not NaN, not too far). */
  bool InReach(const double p[3]) const;
  /** Embree's point query around `p` within `radius`, calling `callback` with `state`. */
  using TriangleCallback = bool (*)(struct RTCPointQueryFunctionArguments*);
  void PointQuery(const double p[3], float radius, TriangleCallback callback, void* state) const;

  std::vector<double> Points;
  std::vector<vtkIdType> Triangles;
  std::vector<unsigned char> HasArea;
  double Center[3] = { 0.0, 0.0, 0.0 };
  double RadiusPadding = 0.0;
  struct RTCDeviceTy* Device = nullptr;
  struct RTCSceneTy* Scene = nullptr;
  std::string ErrorMessage;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDSurfaceLocator.h
