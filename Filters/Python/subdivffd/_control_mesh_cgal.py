# SPDX-License-Identifier: BSD-3-Clause
"""pyvista helpers for the CGAL control-mesh tools.

The Boolean union and the automatic control mesh.

Only imported when the build has the SubdivisionFFD::ControlMeshCGAL module.
"""

import operator
from dataclasses import dataclass

import pyvista as pv
from vtkmodules.vtkCommonDataModel import vtkDataSet

from .SubdivisionFFDControlMeshCGAL import vtkFFDAutoControlMesh, vtkFFDBooleanUnion
from ._vtk import _as_control_mesh, _output_copy, _run


def boolean_union(first, second, remove_slivers=True):
    """Return the union of two closed control meshes: one closed, manifold triangle mesh.

    The Boolean step of building a control mesh from parts (paper figure 8): a revolution
    mesh for a body and a sweep for a handle become one control mesh that follows the whole.
    Runs ``vtkFFDBooleanUnion`` (CGAL's exact corefinement, rounded to doubles).

    Parameters
    ----------
    first, second : pyvista.PolyData or vtkPolyData
        Closed surfaces: polygons of any size with shared points, every edge in two faces, no
        self-intersection. Polygons are triangulated; an inward or inconsistent orientation is
        fixed with a warning. An empty mesh (no points) stands for nothing: the union is then
        the other mesh, triangulated and checked.
    remove_slivers : bool, default: True
        Collapse the needles and flip away the caps that corefinement leaves along the
        intersection curve (they would put kinks in the subdivision surface).

    Returns
    -------
    pyvista.PolyData
        Triangles with shared points, closed, 2-manifold, outward; two components for
        disjoint inputs.

    Raises
    ------
    RuntimeError
        An input is not closed, not manifold, self-intersecting or has non-finite
        coordinates, or the union would not be manifold (inputs touching along an edge or at
        a point); the message names the input and the fault.

    Examples
    --------
    >>> import pyvista as pv
    >>> import subdivffd
    >>> body = subdivffd.primitive_control_mesh(bounds=(-1, 1, -1, 1, -1, 1))
    >>> arm = subdivffd.primitive_control_mesh(bounds=(0.5, 2.5, -0.5, 0.5, -0.5, 0.5))
    >>> union = subdivffd.boolean_union(body, arm)
    >>> union.is_manifold, round(union.volume, 6)
    (True, 9.5)
    >>> surface = subdivffd.control_surface(union, "loop", level=2)
    """
    union = vtkFFDBooleanUnion()
    union.SetInputData(0, _as_control_mesh(first))
    union.SetSourceData(_as_control_mesh(second))
    union.SetRemoveSlivers(bool(remove_slivers))
    _run(union, "boolean_union")
    return _output_copy(union)


@dataclass
class AutoControlMeshReport:
    """How :func:`auto_control_mesh` made its control mesh, and how close it stays.

    Attributes
    ----------
    alpha : float
        The absolute alpha of the wrap that was kept.
    attempts : int
        Wraps computed (each retry doubles alpha).
    wrap_vertices : int
        Vertices of the kept wrap before simplification.
    object_distance : float
        Largest distance from a point of the object to the control mesh.
    points_outside : int
        Points of the object outside the control mesh's volume (simplification cuts corners).
    """

    alpha: float
    attempts: int
    wrap_vertices: int
    object_distance: float
    points_outside: int


def auto_control_mesh(obj, target_vertices=200, alpha=0.05, offset=0.02, attempts=4,
                      single_component=False, report=False):
    """Return a coarse closed control mesh around any object (alpha wrap, then simplification).

    Runs ``vtkFFDAutoControlMesh``: CGAL's alpha wrap encloses the object in a watertight,
    manifold, intersection-free surface, and edge collapses simplify it to at most
    ``target_vertices`` vertices. The object may be anything with points: several open
    pieces, a non-manifold mesh, a triangle soup, a volume mesh, a point cloud.

    Parameters
    ----------
    obj : pyvista.DataSet or vtkDataSet
        The object. Its polygons (and the faces of 3D cells) are wrapped as triangles, every
        point on no polygon as a point.
    target_vertices : int, default: 200
        The largest number of vertices of the control mesh (at least 4).
    alpha : float, default: 0.05
        Gaps and holes narrower than about ``alpha`` times the object's bounding-box diagonal
        are closed over; separate pieces closer than that share one surface.
    offset : float, default: 0.02
        Distance of the wrap from the object, relative to the diagonal.
    attempts : int, default: 4
        Wraps to try, doubling alpha each time, when the wrap cannot be simplified to the
        target or the result fails its checks.
    single_component : bool, default: False
        Retry until the control mesh is one connected surface, so that all pieces move
        together.
    report : bool, default: False
        Also return an :class:`AutoControlMeshReport`.

    Returns
    -------
    pyvista.PolyData or tuple
        A closed, manifold, outward triangle mesh with shared points, or ``(mesh, report)``.

    Raises
    ------
    ValueError
        ``alpha`` outside 0.001 to 10, ``offset`` outside 0.0001 to 1, ``attempts`` outside 1
        to 10.
    RuntimeError
        ``target_vertices`` below 4, non-finite coordinates, or no attempt within the vertex
        count; the message says what to raise.

    Examples
    --------
    >>> import pyvista as pv
    >>> import subdivffd
    >>> pieces = pv.Sphere(center=(-0.6, 0, 0), radius=0.5) + pv.Cube(center=(0.6, 0, 0))
    >>> control, info = subdivffd.auto_control_mesh(pieces, target_vertices=60,
    ...                                             single_component=True, report=True)
    >>> control.n_points <= 60, control.is_manifold, info.points_outside <= pieces.n_points
    (True, True, True)
    >>> binding = subdivffd.bind(pieces, control, level=2)
    """
    if not isinstance(obj, vtkDataSet):
        obj = pv.wrap(obj)
    tool = vtkFFDAutoControlMesh()
    tool.SetInputData(obj)
    tool.SetTargetVertexCount(operator.index(target_vertices))
    # The filter clamps these silently; a value out of range is a mistake worth saying.
    for parameter, setting, value in (
        ("alpha", "RelativeAlpha", float(alpha)),
        ("offset", "RelativeOffset", float(offset)),
        ("attempts", "MaximumAttempts", operator.index(attempts)),
    ):
        low = getattr(tool, f"Get{setting}MinValue")()
        high = getattr(tool, f"Get{setting}MaxValue")()
        if not low <= value <= high:
            raise ValueError(f"{parameter} must be between {low} and {high}, got {value}")
        getattr(tool, f"Set{setting}")(value)
    tool.SetSingleComponent(bool(single_component))
    _run(tool, "auto_control_mesh")
    control = _output_copy(tool)
    if not report:
        return control
    return control, AutoControlMeshReport(
        alpha=tool.GetAlphaUsed(),
        attempts=tool.GetNumberOfAttempts(),
        wrap_vertices=tool.GetWrapVertexCount(),
        object_distance=tool.GetObjectDistance(),
        points_outside=tool.GetNumberOfPointsOutside(),
    )
