// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDControlSurface
 * @brief   Subdivision surface of a control mesh: the deformation space of SubdivisionFFD.
 *
 * vtkFFDControlSurface refines a polygonal control mesh (triangles, quads, n-gons, any genus,
 * boundaries allowed) with a subdivision scheme to a given level and outputs the triangulated
 * surface with unit vertex normals named `Normals`. It is the first step of the
 * free-form deformation of Feng et al. (The Visual Computer, 2005): vtkFFDBind attaches an object
 * to this surface, vtkFFDDeform moves the object with the surface of a moved control mesh.
 *
 * Subdivision is linear in the control points: each level's vertices are fixed weighted sums of
 * the previous level's, whatever the scheme. These steps between levels (and their composition,
 * the stencil table over the control points that the output carries) and the output
 * connectivity are built once per control connectivity, scheme and level; a re-execution after
 * only the control point positions changed runs the steps level by level from the new control
 * points, then the normals.
 *
 * Local updates (paper section 3.4): a control point influences a finite region of the surface.
 * A re-execution compares the control points with those of the last execution and, when at most
 * half of them changed, recomputes only the surface points and normals that depend on a changed
 * one (level by level, then the normals one ring further), bit for bit what a full evaluation
 * gives. The output arrays are updated in place when nothing downstream holds them, otherwise
 * copied first, so whoever kept the last output never sees it change.
 * NumberOfUpdatedVertices says how many surface vertices the last execution computed.
 *
 * The schemes (paper section 3.2, figure 11): Loop and Catmull-Clark (approximating) through
 * OpenSubdiv, Doo-Sabin (approximating) and Modified Butterfly (interpolating, the rules of
 * vtkButterflySubdivisionFilter) level by level; Loop and Butterfly split other polygons into
 * fans from their first vertex first. Every split into triangles is made by connectivity alone,
 * never by geometry, so a moved control mesh triangulates exactly like the one an object was
 * bound to. Documentation/method.md gives each scheme's rules and its boundary rule.
 *
 * With `Limit` (Loop and Catmull-Clark), the output vertices are the exact limit positions of
 * the level's vertices and `Normals` the exact limit normals (the cross product of the two limit
 * tangents), from OpenSubdiv's limit masks; the paper could only approximate the limit surface
 * by refining more. Otherwise the normals are the unit, area-weighted averages of the normals of
 * the triangles around each vertex.
 *
 * The control mesh is checked before anything is refined: it needs at least one polygon, point
 * ids in range, no face with fewer than three distinct points, finite coordinates, no edge in
 * more than two faces, no vertex where separate fans of faces meet (bow tie), and an orientation
 * that can be made consistent (faces are flipped to agree with the first face of their piece,
 * with a warning). Lines and vertices in the control mesh are ignored with a warning. Any other
 * fault is an error that names the offending face, edge or point and leaves the output empty.
 * A level whose output would not fit in memory is refused before anything is allocated.
 *
 * With `Limit` the output's field data also carries `FFDLimitControlPoints` (the control
 * points), `FFDLimitFaceOffsets` and `FFDLimitFacePoints` (the checked control polygons):
 * vtkFFDBind and vtkFFDDeform build the exact limit patches from them and bind points to the
 * limit surface itself (see vtkFFDBind).
 *
 * The output's field data carries `FFDSignature`, a string naming the scheme, level, limit
 * setting, control point count and a hash of the control connectivity. vtkFFDBind copies it to
 * the bound object and vtkFFDDeform refuses a surface whose signature differs. It also carries
 * the stencil table of the surface (`FFDStencilOffsets`, `FFDStencilIndices`,
 * `FFDStencilWeights`, `FFDControlPointCount`: row i gives output point i as weights of control
 * points), which vtkFFDBind reads for `FFDInfluence`.
 *
 * Properties (ParaView proxy `FFDControlSurface`, pvpython function `FFDControlSurface`):
 * - `Scheme` (default LOOP): LOOP, CATMULL_CLARK, DOO_SABIN or MODIFIED_BUTTERFLY
 *   (`SetSchemeToLoop()` and so on);
 * - `Level` (default 3, 0 to 10): subdivision steps; each multiplies the triangles by about 4;
 * - `Limit` (default off): exact limit positions and normals, Loop and Catmull-Clark only;
 * - `OutputTriangles` (default on): off gives the level's polygons, a refined control mesh for
 *   multiresolution editing (paper section 3.5: `Level` 1, then bind to the result one level
 *   lower).
 *
 * Example: the deformation pipeline, rest and moved control mesh through two instances with the
 * same settings (the second one is what a drag of control points re-runs):
 *
 * @code
 * vtkNew< vtkFFDControlSurface > surface;   // control -> ControlSurface -> Bind(object)
 * surface->SetInputData(control);           // vtkPolyData, e.g. a cleaned box around the object
 * surface->SetSchemeToCatmullClark();
 * surface->SetLevel(3);
 * vtkNew< vtkFFDBind > bind;
 * bind->SetInputData(object);               // any vtkPointSet
 * bind->SetSurfaceConnection(surface->GetOutputPort());
 *
 * vtkNew< vtkFFDControlSurface > moved;     // moved control -> ControlSurface -> Deform
 * moved->SetInputData(movedControl);        // same connectivity as control
 * moved->SetSchemeToCatmullClark();
 * moved->SetLevel(3);
 * vtkNew< vtkFFDDeform > deform;
 * deform->SetInputConnection(bind->GetOutputPort());
 * deform->SetSurfaceConnection(moved->GetOutputPort());
 * deform->Update();                         // deform->GetOutput(): the deformed object
 * @endcode
 *
 * In Python the same class is `subdivffd.vtkFFDControlSurface`; the pyvista helper
 * `subdivffd.control_surface(control, "catmull-clark", 3)` runs it and returns a pyvista mesh.
 *
 * @sa vtkFFDBind vtkFFDDeform vtkLoopSubdivisionFilter vtkButterflySubdivisionFilter
 */

#ifndef vtkFFDControlSurface_h
#define vtkFFDControlSurface_h

#include "SubdivisionFFDFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr

class SUBDIVISIONFFDFILTERS_EXPORT vtkFFDControlSurface : public vtkPolyDataAlgorithm
{
public:
  static vtkFFDControlSurface* New();
  vtkTypeMacro(vtkFFDControlSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Subdivision schemes.
   */
  enum SchemeType
  {
    LOOP = 0,
    CATMULL_CLARK = 1,
    DOO_SABIN = 2,
    MODIFIED_BUTTERFLY = 3
  };

  ///@{
  /**
   * The subdivision scheme. Default is LOOP.
   */
  vtkSetClampMacro(Scheme, int, LOOP, MODIFIED_BUTTERFLY);
  vtkGetMacro(Scheme, int);
  void SetSchemeToLoop() { this->SetScheme(LOOP); }
  void SetSchemeToCatmullClark() { this->SetScheme(CATMULL_CLARK); }
  void SetSchemeToDooSabin() { this->SetScheme(DOO_SABIN); }
  void SetSchemeToModifiedButterfly() { this->SetScheme(MODIFIED_BUTTERFLY); }
  const char* GetSchemeAsString() { return GetSchemeName(this->Scheme); }
  ///@}

  /**
   * The name of a scheme ("Loop", "CatmullClark", "DooSabin", "ModifiedButterfly").
   */
  static const char* GetSchemeName(int scheme);

  ///@{
  /**
   * Number of subdivision steps, 0 to 10. Level 0 is the (triangulated) control mesh itself.
   * Default is 3; the paper uses 2 to 4.
   */
  vtkSetClampMacro(Level, int, 0, 10);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /**
   * When on, output the exact limit positions and limit normals (Loop and Catmull-Clark only;
   * with the other schemes it is an error). Default is off.
   */
  vtkSetMacro(Limit, bool);
  vtkGetMacro(Limit, bool);
  vtkBooleanMacro(Limit, bool);
  ///@}

  ///@{
  /**
   * When on (default), output triangles, the surface vtkFFDBind and vtkFFDDeform need. When off,
   * output the level-k polygons of the scheme: the refined control mesh.
   */
  vtkSetMacro(OutputTriangles, bool);
  vtkGetMacro(OutputTriangles, bool);
  vtkBooleanMacro(OutputTriangles, bool);
  ///@}

  /**
   * How many times this filter has built a stencil table (that is, met a new control
   * connectivity, scheme or level). A re-execution after a change of point positions only
   * leaves it unchanged.
   */
  vtkGetMacro(NumberOfTopologyBuilds, vtkIdType);

  /**
   * How many surface vertices (point or normal) the last execution computed: all of them after a
   * full evaluation (the first one, a new topology, most control points moved), only those that
   * depend on the moved control points after a local update, none when no control point moved.
   */
  vtkGetMacro(NumberOfUpdatedVertices, vtkIdType);

protected:
  vtkFFDControlSurface();
  ~vtkFFDControlSurface() override;

  /** A vtkFFDEmptyOnFailurePipeline: a failed update empties the outputs. */
  vtkExecutive* CreateDefaultExecutive() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Scheme = LOOP;
  int Level = 3;
  bool Limit = false;
  bool OutputTriangles = true;
  vtkIdType NumberOfTopologyBuilds = 0;
  vtkIdType NumberOfUpdatedVertices = 0;

private:
  vtkFFDControlSurface(const vtkFFDControlSurface&) = delete;
  void operator=(const vtkFFDControlSurface&) = delete;

  bool CheckSettings();
  bool UpdateTopology(vtkPolyData* control);
  bool FillOutput(vtkPolyData* control, vtkPolyData* output);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
