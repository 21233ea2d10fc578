# SPDX-License-Identifier: BSD-3-Clause
"""Interactive editing of a control mesh, without any window: drags, undo, settings, colours.

:class:`CageEditor` is the model behind the trame app (``python -m subdivffd.app``) and
``mesh.ffd.edit(control)``: it keeps one :class:`subdivffd.Binding` and the edited control
mesh, and every drag event runs the binding's own filters (vtkFFDMoveControlPoints for the
dragged point and its falloff, then vtkFFDControlSurface and vtkFFDDeform, which update
locally: only the surface and the object points the moved control points reach).
"""

import time

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import vtk_to_numpy

from .SubdivisionFFDFilters import vtkFFDMoveControlPoints
from ._control_mesh import primitive_control_mesh
from ._ffd import (Binding, _check_binding_name, _check_control_point_id, _make_surface_filter,
                   _scheme_name, _strip_binding)
from ._vtk import _as_control_mesh, _as_point_set, _run

#: What :meth:`CageEditor.colours` can colour the object by.
COLOURINGS = ("none", "influence", "stretch")


def _point_edges(mesh):
    """The ``(m, 2)`` point ids of the edges of ``mesh``'s cells (none for a point cloud)."""
    if mesh.n_cells == 0:
        return np.empty((0, 2), dtype=np.int64)
    edges = mesh.extract_all_edges(clear_data=True)
    lines = np.asarray(edges.lines).reshape(-1, 3)
    return lines[:, 1:].astype(np.int64)


class CageEditor:
    """An object bound to a control mesh that is edited point by point, with undo and redo.

    Parameters
    ----------
    obj : pyvista.DataSet or vtkPointSet
        The object to deform, see :func:`subdivffd.bind`. It is copied.
    control : pyvista.PolyData, optional
        The control mesh at rest; by default a box around the object
        (:func:`subdivffd.primitive_control_mesh`).
    scheme : str, default: "catmull-clark"
        Subdivision scheme, one of :data:`subdivffd.SCHEMES`.
    level : int, default: 3
        Subdivision level.
    limit : bool, default: False
        Use the exact limit surface (Loop and Catmull-Clark).
    binding : str, default: "volume"
        Binding mode, one of :data:`subdivffd.BINDINGS`. The volume binding (smooth in a loose
        box) uses a grid of :attr:`VOLUME_RESOLUTION` nodes and updates every point on
        each drag; "nearest" updates only the points a drag moves (fast, but it tears an object
        deep inside a box).
    bind : bool, default: True
        Bind the object now. With False the settings are checked and the subdivision surface
        made, but the binding (seconds for an object of a million points) waits for
        :meth:`bind`, which the first edit calls: until then the object is shown at rest.

    Attributes
    ----------
    picked : int or None
        The control point of the last drag (or :meth:`pick`), None before one.
    falloff : float
        The falloff radius of a drag (control mesh units): control points nearer than this
        to the dragged one follow it with the weight ``(1 - (d / falloff)**2)**2``, as the
        handle of ParaView's FFD Move Control Points moves them. 0 moves the one point.
    update_milliseconds : float
        How long the filters of the last update took.
    drag_milliseconds : list of float
        How long the filters took for each drag event of the current (or last) drag.

    Examples
    --------
    >>> import pyvista as pv
    >>> import subdivffd
    >>> editor = subdivffd.CageEditor(pv.Sphere(radius=0.5))
    >>> top = editor.control.find_closest_point((0.0, 0.0, 1.0))
    >>> editor.move(top, (0.0, 0.0, 0.3))
    >>> editor.deformed.bounds.z_max > 0.55
    True
    >>> editor.undo()
    >>> bool(abs(editor.deformed.bounds.z_max - 0.5) < 1e-9)
    True
    """

    #: The volume binding's grid here: 24 nodes along the longest side, the coarsest that keeps
    #: a loose box as smooth as mean value coordinates (Documentation/binding-modes.md), for
    #: about half the default 40 nodes' time a drag (each drag updates the whole field).
    VOLUME_RESOLUTION = 24

    def __init__(self, obj, control=None, *, scheme="catmull-clark", level=3, limit=False,
                 binding="volume", bind=True):
        self._object = _as_point_set(obj).copy(deep=True)
        rest = primitive_control_mesh(self._object) if control is None else control
        self._rest = _as_control_mesh(rest).copy(deep=True)
        self._rest.points = np.asarray(self._rest.points, dtype=float)
        self._moved = self._rest.copy(deep=True)
        self._settings = {}
        self._binding = None
        # Before bind(): the subdivision surface of the control mesh, without a binding.
        self._rest_surface = None
        self._mover = vtkFFDMoveControlPoints()
        self._drag_start = None
        self._undo, self._redo = [], []
        self._edges = None
        self.picked = None
        self.falloff = 0.0
        self.update_milliseconds = 0.0
        self.drag_milliseconds = []
        if bind:
            self.configure(scheme=scheme, level=level, limit=limit, binding=binding)
            return
        self._settings = self._checked(scheme=scheme, level=level, limit=limit, binding=binding)
        self._rest_surface = _make_surface_filter(self._settings["scheme"],
                                                  self._settings["level"],
                                                  self._settings["limit"])
        self._rest_surface.SetInputData(self._moved)
        _run(self._rest_surface, "subdividing the control mesh")

    # --- settings ----------------------------------------------------------------------------

    @property
    def settings(self):
        """dict: the binding's ``scheme``, ``level``, ``limit`` and ``binding`` (a copy)."""
        return dict(self._settings)

    def configure(self, **changes):
        """Bind again with other settings, keeping the edited control points.

        Parameters
        ----------
        **changes
            Any of ``scheme``, ``level``, ``limit``, ``binding`` (see the class).

        Raises
        ------
        ValueError, RuntimeError
            A bad setting, or settings the filters refuse (Limit with Doo-Sabin, ...); the
            editor then keeps its previous settings and binding.

        Examples
        --------
        >>> import pyvista as pv
        >>> import subdivffd
        >>> editor = subdivffd.CageEditor(pv.Sphere(radius=0.5), level=2)
        >>> editor.configure(scheme="loop", limit=True)
        >>> editor.settings["scheme"], editor.settings["limit"]
        ('loop', True)
        """
        settings = self._checked(**changes)
        volume = settings["binding"] == "volume"
        binding = Binding(self._object, self._rest, settings["scheme"], settings["level"],
                          settings["limit"], binding=settings["binding"],
                          volume_resolution=self.VOLUME_RESOLUTION if volume else None)
        binding.surface_filter.SetInputData(self._moved)
        _run(binding.deform_filter, "deforming the object", binding.surface_filter)
        self._binding, self._settings = binding, settings
        self._rest_surface = None

    def _checked(self, **changes):
        """The settings with ``changes``, in canonical form; TypeError, ValueError if bad."""
        unknown = set(changes) - {"scheme", "level", "limit", "binding"}
        if unknown:
            raise TypeError(f"unknown settings {sorted(unknown)}: use scheme, level, limit, "
                            "binding")
        settings = {**self._settings, **changes}
        settings["scheme"] = _scheme_name(settings["scheme"])
        settings["level"] = int(settings["level"])
        settings["limit"] = bool(settings["limit"])
        _check_binding_name(settings["binding"])
        return settings

    def bind(self):
        """Bind the object with the current settings, unless it is bound already.

        Examples
        --------
        >>> import pyvista as pv
        >>> import subdivffd
        >>> editor = subdivffd.CageEditor(pv.Sphere(radius=0.5), level=2, bind=False)
        >>> editor.is_bound, editor.binding is None
        (False, True)
        >>> editor.bind()
        >>> editor.is_bound
        True
        """
        if self._binding is None:
            self.configure()

    @property
    def is_bound(self):
        """bool: whether the object is bound (False only before :meth:`bind` or an edit)."""
        return self._binding is not None

    @property
    def binding(self):
        """subdivffd.Binding: the binding in use, whose filters hold the edited state; None
        before :meth:`bind`."""
        return self._binding

    # --- what is edited ----------------------------------------------------------------------

    @property
    def rest_object(self):
        """pyvista.DataSet: the object as bound (the editor's copy; do not modify it)."""
        return self._object

    @property
    def rest_control(self):
        """pyvista.PolyData: the control mesh at rest (the editor's copy)."""
        return self._rest

    @property
    def moved_control(self):
        """pyvista.PolyData: the edited control mesh itself, which the filters read."""
        return self._moved

    @property
    def control(self):
        """pyvista.PolyData: a copy of the edited control mesh."""
        return self._moved.copy(deep=True)

    def output(self):
        """vtkPointSet: the deform filter's output, overwritten by the next update (the
        object at rest before :meth:`bind`)."""
        if self._binding is None:
            return self._object
        return self._binding.deform_filter.GetOutputDataObject(0)

    def surface_output(self):
        """vtkPolyData: the subdivision surface of the edited control mesh (the filter's)."""
        if self._binding is None:
            return self._rest_surface.GetOutputDataObject(0)
        return self._binding.surface_filter.GetOutputDataObject(0)

    @property
    def deformed(self):
        """pyvista.DataSet: a copy of the deformed object, without the binding arrays."""
        deformed = pv.wrap(self.output()).copy(deep=False)
        _strip_binding(deformed)
        return deformed.copy(deep=True)

    # --- edits -------------------------------------------------------------------------------

    def pick(self, index):
        """Choose control point ``index`` (for the influence colouring) without moving it.

        Parameters
        ----------
        index : int
            A control point id.

        Examples
        --------
        >>> import pyvista as pv
        >>> import subdivffd
        >>> editor = subdivffd.CageEditor(pv.Sphere(radius=0.5), level=2)
        >>> editor.pick(3)
        >>> editor.picked
        3
        """
        self.picked = _check_control_point_id(index, self._rest.n_points)

    def begin_drag(self, index):
        """Start dragging control point ``index`` (a mouse press on it); undo comes back here.

        Parameters
        ----------
        index : int
            The control point taken by the mouse.
        """
        self.pick(index)
        self.bind()
        start = self._moved.copy(deep=True)
        self._mover.SetInputData(start)
        self._mover.RemoveAllPointIds()
        self._mover.AddPointId(self.picked)
        self._mover.SetFalloffRadius(float(self.falloff))
        self._mover.SetHandleOrigin(*start.points[self.picked])
        self._mover.SetHandlePosition(*start.points[self.picked])
        self._drag_start = np.array(start.points)
        self.drag_milliseconds = []

    def drag_to(self, position):
        """Move the dragged control point to ``position`` (a drag event) and update.

        Parameters
        ----------
        position : sequence of 3 floats
            The new position of the dragged point; its falloff neighbours follow.

        Returns
        -------
        float
            The milliseconds the filters took.
        """
        if self._drag_start is None:
            raise RuntimeError("drag_to() needs begin_drag() first")
        self._mover.SetHandlePosition(*[float(x) for x in position])
        _run(self._mover, "moving the control points")
        moved = vtk_to_numpy(self._mover.GetOutput().GetPoints().GetData())
        self._moved.points[:] = moved
        self.drag_milliseconds.append(self._update())
        return self.update_milliseconds

    def end_drag(self):
        """End the drag (mouse release): it becomes one step of undo, unless nothing moved."""
        if self._drag_start is None:
            return
        if np.array_equal(self._drag_start, self._moved.points):
            self._drag_start = None
            return
        self._undo.append(self._drag_start)
        self._redo.clear()
        self._drag_start = None

    def move(self, index, displacement):
        """Drag control point ``index`` by ``displacement`` in one step, as a script would.

        Parameters
        ----------
        index : int
            The control point.
        displacement : sequence of 3 floats
            How far it moves; its neighbours within :attr:`falloff` follow.

        Examples
        --------
        >>> import pyvista as pv
        >>> import subdivffd
        >>> editor = subdivffd.CageEditor(pv.Sphere(radius=0.5), level=2)
        >>> editor.move(0, (0.1, 0.0, 0.0))
        >>> editor.can_undo, editor.can_redo
        (True, False)
        """
        self.begin_drag(index)
        start = self._drag_start[self.picked]
        self.drag_to(start + np.asarray(displacement, dtype=float))
        self.end_drag()

    def set_control_points(self, points):
        """Give the edited control mesh new point positions, as one step of undo.

        Parameters
        ----------
        points : array_like
            ``(n, 3)``, ``n`` the control point count.
        """
        points = np.array(points, dtype=float)
        if points.shape != (self._rest.n_points, 3):
            raise ValueError(f"control points must have shape ({self._rest.n_points}, 3), "
                             f"got {points.shape}")
        self.bind()
        self._undo.append(np.array(self._moved.points))
        self._redo.clear()
        self._moved.points[:] = points
        self._update()

    def reset(self):
        """Put the control mesh back at rest (one step of undo)."""
        self.set_control_points(self._rest.points)

    @property
    def can_undo(self):
        """bool: whether there is an edit to undo."""
        return bool(self._undo)

    @property
    def can_redo(self):
        """bool: whether there is an undone edit to redo."""
        return bool(self._redo)

    def undo(self):
        """Undo the last edit (a drag, a reset); nothing when there is none."""
        self._swap(self._undo, self._redo)

    def redo(self):
        """Redo the last undone edit; nothing when there is none."""
        self._swap(self._redo, self._undo)

    def _swap(self, source, target):
        if not source:
            return
        target.append(np.array(self._moved.points))
        self._moved.points[:] = source.pop()
        self._update()

    def _update(self):
        """Run the surface and deform filters on the edited control mesh; return ms."""
        start = time.perf_counter()
        _run(self._binding.deform_filter, "deforming the object", self._binding.surface_filter)
        self.update_milliseconds = 1e3 * (time.perf_counter() - start)
        return self.update_milliseconds

    # --- colours and files -------------------------------------------------------------------

    def colours(self, colouring):
        """Return a value per object point to colour by, or None for ``"none"``.

        Parameters
        ----------
        colouring : str
            One of :data:`COLOURINGS`: ``"influence"``, the weight of the picked control
            point in each point's anchor (:meth:`subdivffd.Binding.influence`; zero before a
            pick), or ``"stretch"``, the mean relative length change of the edges at each
            point (0 unstretched, 1 twice as long, -0.5 half as long; zero for a point cloud).

        Returns
        -------
        numpy.ndarray or None
            ``float64``, one value per object point.

        Examples
        --------
        >>> import pyvista as pv
        >>> import subdivffd
        >>> editor = subdivffd.CageEditor(pv.Sphere(radius=0.5), level=2)
        >>> editor.move(0, (0.3, 0.0, 0.0))
        >>> bool(editor.colours("influence").max() > 0), bool(editor.colours("stretch").max() > 0)
        (True, True)
        """
        if colouring not in COLOURINGS:
            raise ValueError(f"unknown colouring {colouring!r}: choose one of "
                             f"{', '.join(COLOURINGS)}")
        if colouring == "none":
            return None
        if colouring == "influence":
            if self.picked is None:
                return np.zeros(self._object.n_points)
            self.bind()
            return np.array(self._binding.influence(self.picked)["FFDInfluence"], dtype=float)
        return self._stretch()

    def _stretch(self):
        if self._edges is None:
            self._edges = _point_edges(self._object)
        edges, count = self._edges, self._object.n_points
        if len(edges) == 0:
            return np.zeros(count)
        now = vtk_to_numpy(self.output().GetPoints().GetData())
        rest = np.asarray(self._object.points)
        length = np.linalg.norm(rest[edges[:, 0]] - rest[edges[:, 1]], axis=1)
        moved = np.linalg.norm(now[edges[:, 0]] - now[edges[:, 1]], axis=1)
        change = np.divide(moved - length, length, out=np.zeros_like(length), where=length > 0)
        ends = edges.ravel()
        total = np.bincount(ends, np.repeat(change, 2), minlength=count)
        number = np.bincount(ends, minlength=count)
        return np.divide(total, number, out=np.zeros(count), where=number > 0)

    def save(self, object_path=None, control_path=None):
        """Write the deformed object and/or the edited control mesh (pyvista's ``save``).

        Parameters
        ----------
        object_path, control_path : str or pathlib.Path, optional
            Files to write; the extension chooses the format (``.vtp``, ``.vtk``, ``.stl``,
            ``.ply``, ``.obj``, ...; ``.vtu`` for an UnstructuredGrid object).
        """
        if object_path is not None:
            self.deformed.save(str(object_path))
        if control_path is not None:
            self.control.save(str(control_path))

    def __repr__(self):
        settings = ", ".join(f"{key}={value!r}" for key, value in self._settings.items())
        return (f"CageEditor({type(self._object).__name__} with {self._object.n_points} points, "
                f"control {self._rest.n_points} points, {settings}, "
                f"{len(self._undo)} edits to undo)")

