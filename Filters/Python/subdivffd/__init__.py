# SPDX-License-Identifier: BSD-3-Clause
"""Free-form deformation through the subdivision surface of a control mesh.

SubdivisionFFD deforms any geometry (surface meshes, point clouds, volume meshes) with a
coarse polygonal control mesh, following Feng, Shao, Jin, Peng and Forrest (The Visual
Computer, 2005). The control mesh is subdivided (Loop or Catmull-Clark) into a smooth surface;
every object point is frozen in a local frame on that surface (binding); when control points
move, the surface of the moved control mesh carries the object along (deformation).

What is here:

- the wrapped VTK filters ``vtkFFDControlSurface``, ``vtkFFDBind``, ``vtkFFDDeform``,
  ``vtkFFDFreeFormDeformation`` (the three in one), ``vtkFFDAdaptiveRefine`` and
  ``vtkFFDMoveControlPoints``, for VTK pipelines (the same classes serve the ParaView plugin);
- control-mesh tools (paper 3.1) ``vtkFFDPrimitiveControlMesh``, ``vtkFFDRevolutionControlMesh``,
  ``vtkFFDSweepControlMesh``, ``vtkFFDExtrudeFaces`` and the check ``vtkFFDCheckControlMesh``,
  with :func:`check_control_mesh` (plain VTK) and the pyvista helpers
  :func:`primitive_control_mesh`, :func:`revolution_control_mesh`, :func:`sweep_control_mesh`,
  :func:`extrude_faces`;
- with CGAL (``HAS_CGAL``), ``vtkFFDBooleanUnion`` and ``vtkFFDAutoControlMesh`` and their
  pyvista helpers :func:`boolean_union` and :func:`auto_control_mesh`;
- pyvista helpers: :func:`control_surface`, :func:`refine_control`, :func:`bind` and
  :class:`Binding` (with :meth:`Binding.refine` for multiresolution editing and
  :meth:`Binding.influence` for the region a control point moves), :class:`AdaptiveRefinement`
  (a deformation that refines the object where it bends), which take and return
  pyvista meshes, and the ``ffd`` accessor registered on every pyvista dataset
  (``mesh.ffd.bind(control)``, ``mesh.ffd.deform(control, moved)``);
- interactive editing: :class:`CageEditor` (drags with falloff, undo and redo, settings,
  colours, files; no window), :func:`edit` and ``mesh.ffd.edit(control)`` (the editor in a
  Jupyter cell through pyvista's trame backend), and the trame app
  ``python -m subdivffd.app OBJECT [--control CAGE]`` (:mod:`subdivffd.app`).

Examples
--------
>>> import pyvista as pv
>>> import subdivffd
>>> sphere = pv.Sphere(radius=0.8)
>>> box = pv.Box((-1, 1, -1, 1, -1, 1), level=2, quads=True)
>>> binding = subdivffd.bind(sphere, box, scheme="catmull-clark", level=3)
>>> moved = box.points * [1.0, 1.0, 1.5]
>>> stretched = binding.deform(moved)
"""

from importlib.util import find_spec as _find_spec

# The wrapped VTK classes of the three modules, by name (Testing/Python/test_exports.py holds
# them and __all__ against the modules). The CGAL module is absent from a build without CGAL.
from .SubdivisionFFDFilters import (
    vtkFFDAdaptiveRefine,
    vtkFFDBind,
    vtkFFDBindingKind,
    vtkFFDControlSurface,
    vtkFFDDeform,
    vtkFFDFreeFormDeformation,
    vtkFFDMoveControlPoints,
    vtkFFDSurfaceInputAlgorithm,
)
from .SubdivisionFFDControlMesh import (
    vtkFFDCheckControlMesh,
    vtkFFDExtrudeFaces,
    vtkFFDPrimitiveControlMesh,
    vtkFFDRevolutionControlMesh,
    vtkFFDSweepControlMesh,
)

HAS_CGAL = _find_spec(f"{__name__}.SubdivisionFFDControlMeshCGAL") is not None
if HAS_CGAL:
    from .SubdivisionFFDControlMeshCGAL import vtkFFDAutoControlMesh, vtkFFDBooleanUnion

from ._check import ControlMeshReport, check_control_mesh
from ._version import __version__

_PYVISTA_HELPERS = (
    "SCHEMES", "BINDINGS", "AdaptiveRefinement", "Binding", "FFDAccessor", "bind",
    "control_surface", "refine_control", "primitive_control_mesh", "revolution_control_mesh",
    "sweep_control_mesh", "extrude_faces", "CageEditor", "edit",
)
_CGAL_CLASSES = ("vtkFFDAutoControlMesh", "vtkFFDBooleanUnion")
_CGAL_HELPERS = ("AutoControlMeshReport", "auto_control_mesh", "boolean_union")

try:
    import pyvista as _pyvista  # noqa: F401
except ImportError:
    _pyvista = None
else:
    from ._control_mesh import (
        extrude_faces,
        primitive_control_mesh,
        revolution_control_mesh,
        sweep_control_mesh,
    )
    from ._ffd import BINDINGS, SCHEMES, Binding, bind, control_surface, refine_control
    from ._refine import AdaptiveRefinement
    from ._accessor import FFDAccessor
    from ._editor import CageEditor
    from ._notebook import edit

    if HAS_CGAL:
        from ._control_mesh_cgal import AutoControlMeshReport, auto_control_mesh, boolean_union


def __getattr__(name):
    # Plain VTK Python and pvpython have no pyvista, a build without CGAL has no CGAL module:
    # what is missing says what it needs when asked for.
    if name in _CGAL_CLASSES + _CGAL_HELPERS and not HAS_CGAL:
        raise ImportError(
            f"subdivffd.{name} needs the SubdivisionFFD::ControlMeshCGAL module, which this "
            "build does not have (CGAL was not found, or SUBDIVFFD_ENABLE_CGAL is OFF)"
        )
    if name in _PYVISTA_HELPERS + _CGAL_HELPERS and _pyvista is None:
        raise ImportError(
            f"subdivffd.{name} needs pyvista (0.48 for this VTK 9.2); the VTK filters "
            "vtkFFDControlSurface, vtkFFDBind and vtkFFDDeform work without it"
        )
    raise AttributeError(f"module 'subdivffd' has no attribute '{name}'")


__all__ = [
    # SubdivisionFFD::Filters
    "vtkFFDAdaptiveRefine",
    "vtkFFDBind",
    "vtkFFDBindingKind",
    "vtkFFDControlSurface",
    "vtkFFDDeform",
    "vtkFFDFreeFormDeformation",
    "vtkFFDMoveControlPoints",
    "vtkFFDSurfaceInputAlgorithm",
    # SubdivisionFFD::ControlMesh
    "vtkFFDCheckControlMesh",
    "vtkFFDExtrudeFaces",
    "vtkFFDPrimitiveControlMesh",
    "vtkFFDRevolutionControlMesh",
    "vtkFFDSweepControlMesh",
    # Python
    "HAS_CGAL",
    "ControlMeshReport",
    "check_control_mesh",
]
if _pyvista is not None:
    __all__ += _PYVISTA_HELPERS
if HAS_CGAL:
    __all__ += _CGAL_CLASSES + (_CGAL_HELPERS if _pyvista is not None else ())
