# SPDX-License-Identifier: BSD-3-Clause
"""pyvista helpers for the control-mesh tools (paper section 3.1).

pyvista meshes in, pyvista meshes out.
"""

import operator

import numpy as np
import pyvista as pv
from vtkmodules.vtkCommonDataModel import vtkPolyData

from .SubdivisionFFDControlMesh import (
    vtkFFDExtrudeFaces,
    vtkFFDPrimitiveControlMesh,
    vtkFFDRevolutionControlMesh,
    vtkFFDSweepControlMesh,
)
from ._vtk import _as_control_mesh, _output_copy, _run


# --- Control-mesh tools (paper section 3.1) -------------------------------------------------

_SHAPES = {"box": "SetShapeToBox", "sphere": "SetShapeToSphere", "cylinder": "SetShapeToCylinder"}
_AXES = {"x": 0, "y": 1, "z": 2, 0: 0, 1: 1, 2: 2}


def _polyline(points_or_mesh, closed, role):
    """A polyline PolyData from a pyvista/VTK PolyData (kept) or an (n, 3) array of points."""
    if isinstance(points_or_mesh, vtkPolyData):
        return points_or_mesh
    points = np.asarray(points_or_mesh, dtype=float)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(
            f"the {role} must be a PolyData or an (n, 3) array, got shape {points.shape}")
    ids = list(range(len(points))) + ([0] if closed and len(points) else [])
    return pv.PolyData(points, lines=[len(ids), *ids])


def primitive_control_mesh(obj=None, shape="box", segments=None, margin=0.05, bounds=None,
                           axis="z"):
    """Return a box, sphere or cylinder control mesh around an object (paper figure 4).

    Parameters
    ----------
    obj : pyvista.DataSet, optional
        The object: the mesh is sized to its bounds grown by ``margin`` times their diagonal
        on every side. Without it, ``bounds`` is used as given.
    shape : str, default: "box"
        ``"box"`` (quads), ``"sphere"`` (quads, triangle fans at the poles) or ``"cylinder"``
        (quads, triangle fans on the ends).
    segments : sequence of int, optional
        Box: quads along x, y, z (default (2, 2, 2)); sphere: (longitude, latitude), default
        (8, 4); cylinder: (around, along), default (8, 2).
    margin : float, default: 0.05
        Growth of the object's bounds relative to their diagonal.
    bounds : sequence of 6 floats, optional
        (xmin, xmax, ymin, ymax, zmin, zmax) when there is no object; default [-1, 1]^3.
    axis : str or int, default: "z"
        Axis of the sphere's poles and of the cylinder.

    Returns
    -------
    pyvista.PolyData
        A closed, outward control mesh with shared points whose bounds are the target bounds.

    Examples
    --------
    >>> import pyvista as pv
    >>> import subdivffd
    >>> cage = subdivffd.primitive_control_mesh(pv.Sphere(), "box", segments=(3, 3, 2))
    >>> cage.n_cells
    42
    >>> subdivffd.primitive_control_mesh(shape="sphere", segments=(6, 3)).n_cells
    18
    """
    key = str(shape).lower()
    if key not in _SHAPES:
        raise ValueError(f"unknown shape {shape!r}; valid shapes are 'box', 'sphere', 'cylinder'")
    if axis not in _AXES:
        raise ValueError(f"axis must be 'x', 'y' or 'z', got {axis!r}")
    tool = vtkFFDPrimitiveControlMesh()
    getattr(tool, _SHAPES[key])()
    tool.SetAxis(_AXES[axis])
    tool.SetMargin(float(margin))
    if bounds is not None:
        tool.SetBounds(*[float(b) for b in bounds])
    if segments is not None:
        segments = [operator.index(s) for s in segments]
        if key == "box":
            tool.SetResolution(*segments)
        elif key == "sphere":
            tool.SetLongitudeResolution(segments[0])
            tool.SetLatitudeResolution(segments[1])
        else:
            tool.SetCircumferentialResolution(segments[0])
            tool.SetAxialResolution(segments[1])
    if obj is not None:
        tool.SetInputData(pv.wrap(obj))
    _run(tool, "primitive_control_mesh")
    return _output_copy(tool)


def revolution_control_mesh(generatrix, axis_point=(0.0, 0.0, 0.0),
                            axis_direction=(0.0, 0.0, 1.0), sections=8, angle=360.0):
    """Return the control mesh of a generatrix polyline revolved about an axis (paper fig. 5a).

    Parameters
    ----------
    generatrix : pyvista.PolyData or array_like
        One polyline, or its (n, 3) points. Ends on the axis become poles (triangle fans to
        one vertex); a closed polyline gives a torus-like ring.
    axis_point, axis_direction : sequence of 3 floats
        The axis (default the z axis).
    sections : int, default: 8
        Copies of the generatrix around the axis.
    angle : float, default: 360.0
        Degrees of revolution; below 360 leaves the cut sides open.

    Returns
    -------
    pyvista.PolyData
        Quads (and pole triangles), outward, shared points.

    Examples
    --------
    >>> import numpy as np
    >>> import subdivffd
    >>> t = np.linspace(0, np.pi, 5)
    >>> half_circle = np.c_[np.sin(t), np.zeros(5), -np.cos(t)]
    >>> ball = subdivffd.revolution_control_mesh(half_circle, sections=6)
    >>> ball.n_points, subdivffd.check_control_mesh(ball).euler_characteristic
    (20, 2)
    """
    tool = vtkFFDRevolutionControlMesh()
    tool.SetInputData(_polyline(generatrix, False, "generatrix"))
    tool.SetAxisPoint(*[float(c) for c in axis_point])
    tool.SetAxisDirection(*[float(c) for c in axis_direction])
    tool.SetResolution(operator.index(sections))
    tool.SetAngle(float(angle))
    _run(tool, "revolution_control_mesh")
    return _output_copy(tool)


def sweep_control_mesh(profile, path, capping=True, frames=False):
    """Return the control mesh of a closed planar profile swept along a path (paper fig. 8).

    Parameters
    ----------
    profile : pyvista.PolyData or array_like
        A closed planar polyline, or its (n, 3) points (closed for you).
    path : pyvista.PolyData or array_like
        A polyline, or its (m, 3) points (an open path; give a closed PolyData for a ring).
    capping : bool, default: True
        Close an open path's ends with triangle fans.
    frames : bool, default: False
        Also return the path with the rotation-minimizing frames (point arrays ``Tangent``,
        ``Normal``, ``Binormal``).

    Returns
    -------
    pyvista.PolyData or tuple of pyvista.PolyData
        The mesh, or ``(mesh, frames)``.

    Examples
    --------
    >>> import numpy as np
    >>> import subdivffd
    >>> t = np.linspace(0, 2 * np.pi, 7)[:-1]
    >>> circle = np.c_[0.2 * np.cos(t), 0.2 * np.sin(t), np.zeros(6)]
    >>> path = [[0, 0, 0], [0, 0, 1], [0.5, 0, 1.8], [1.2, 0, 2.0]]
    >>> handle, along = subdivffd.sweep_control_mesh(circle, path, frames=True)
    >>> handle.n_cells, along.point_data["Tangent"].shape
    (30, (4, 3))
    """
    tool = vtkFFDSweepControlMesh()
    tool.SetInputData(_polyline(profile, True, "profile"))
    tool.SetPathData(_polyline(path, False, "path"))
    tool.SetCapping(bool(capping))
    _run(tool, "sweep_control_mesh")
    mesh = _output_copy(tool)
    if frames:
        return mesh, pv.wrap(tool.GetOutputDataObject(1)).copy(deep=True)
    return mesh


def extrude_faces(control, face_ids, distance=0.5, segments=1, direction=None):
    """Return a control mesh with some faces extruded, side walls added (paper figure 7).

    Parameters
    ----------
    control : pyvista.PolyData
        A valid control mesh.
    face_ids : sequence of int
        Cell ids of the faces to extrude.
    distance : float, default: 0.5
        How far they move (negative: the other way).
    segments : int, default: 1
        Quads across each side wall.
    direction : sequence of 3 floats, optional
        Move along this direction; by default along the normals averaged over the region.

    Returns
    -------
    pyvista.PolyData
        The input's faces (the chosen ones moved) then the side quads; new points appended.

    Examples
    --------
    >>> import subdivffd
    >>> box = subdivffd.primitive_control_mesh()
    >>> longer = subdivffd.extrude_faces(box, [4, 5], distance=1.0, segments=2)
    >>> longer.n_cells, round(longer.bounds[1], 6)
    (36, 2.0)
    """
    tool = vtkFFDExtrudeFaces()
    tool.SetInputData(_as_control_mesh(control))
    for face in face_ids:
        tool.AddFaceId(operator.index(face))
    tool.SetDistance(float(distance))
    tool.SetNumberOfSegments(operator.index(segments))
    if direction is not None:
        tool.SetDirectionModeToDirection()
        tool.SetDirection(*[float(c) for c in direction])
    _run(tool, "extrude_faces")
    return _output_copy(tool)
