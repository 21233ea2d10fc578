# SPDX-License-Identifier: BSD-3-Clause
"""The FFD itself for pyvista.

Control surfaces, multiresolution refinement, binding and deformation.
"""

import operator

import numpy as np
import pyvista as pv
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkPolyData

from .SubdivisionFFDFilters import (vtkFFDBind, vtkFFDBindingKind, vtkFFDControlSurface,
                                    vtkFFDDeform)
from ._vtk import _as_control_mesh, _as_point_set, _output_copy, _run


#: Canonical scheme names accepted by :func:`control_surface` and :func:`bind`.
SCHEMES = ("loop", "catmull-clark", "doo-sabin", "modified-butterfly")

_SCHEME_SETTERS = {
    "loop": "SetSchemeToLoop",
    "catmull-clark": "SetSchemeToCatmullClark",
    "doo-sabin": "SetSchemeToDooSabin",
    "modified-butterfly": "SetSchemeToModifiedButterfly",
}

_SCHEME_ALIASES = {
    "catmullclark": "catmull-clark",
    "doosabin": "doo-sabin",
    "butterfly": "modified-butterfly",
    "modifiedbutterfly": "modified-butterfly",
}

#: Point arrays written by vtkFFDBind, every binding kind's (read from vtkFFDBindingKind, the
#: C++ side's table); the field-data array is the surface signature.
BINDING_POINT_ARRAYS = tuple(
    vtkFFDBindingKind.GetArrayName(kind, index)
    for kind in range(vtkFFDBindingKind.NUMBER_OF_KINDS)
    for index in range(vtkFFDBindingKind.GetNumberOfArrays(kind)))
#: The binding modes of :func:`bind`.
BINDINGS = ("nearest", "blended", "volume")
SIGNATURE_ARRAY = "FFDSignature"
#: Field-data array of a limit binding (Limit on, Loop and Catmull-Clark): its patches.
LIMIT_SIGNATURE_ARRAY = "FFDLimitSignature"
#: Prefix of the field-data arrays of a volume binding: its grid and the grid nodes' binding.
VOLUME_FIELD_PREFIX = "FFDVolume"
#: Point array of the influence of one control point, written when ``influence=`` is given.
INFLUENCE_ARRAY = "FFDInfluence"
#: Field-data arrays of vtkFFDControlSurface's output: the stencil table of the surface.


def _scheme_name(scheme):
    """Return the canonical name of ``scheme`` or raise ValueError listing the valid names."""
    key = str(scheme).strip().lower().replace("_", "-").replace(" ", "-")
    key = _SCHEME_ALIASES.get(key, key)
    if key not in _SCHEME_SETTERS:
        valid = ", ".join(repr(name) for name in SCHEMES)
        raise ValueError(
            f"unknown subdivision scheme {scheme!r}; valid schemes are {valid} "
            "(also 'catmullclark', 'catmull_clark', 'butterfly')"
        )
    return key


def _make_surface_filter(scheme, level, limit, triangles=True):
    """Return a configured vtkFFDControlSurface; ``scheme`` must be canonical."""
    surface_filter = vtkFFDControlSurface()
    getattr(surface_filter, _SCHEME_SETTERS[scheme])()
    level = operator.index(level)
    lowest, highest = surface_filter.GetLevelMinValue(), surface_filter.GetLevelMaxValue()
    if not lowest <= level <= highest:
        raise ValueError(f"level must be between {lowest} and {highest}, got {level}")
    surface_filter.SetLevel(level)
    surface_filter.SetLimit(bool(limit))
    surface_filter.SetOutputTriangles(bool(triangles))
    return surface_filter


def control_surface(control, scheme="loop", level=3, limit=False, triangles=True, *,
                    progress_bar=False):
    """Return the subdivision surface of a control mesh, the deformation space of the FFD.

    Parameters
    ----------
    control : pyvista.PolyData or vtkPolyData
        The control mesh: polygons (triangles, quads, n-gons), any genus, boundaries allowed,
        every edge in one or two faces, shared vertices (run ``clean()`` on meshes with
        duplicated points). Lines and vertices in it are ignored with a warning.
    scheme : str, default: "loop"
        ``"loop"``, ``"catmull-clark"`` (or ``"catmullclark"``, ``"catmull_clark"``),
        ``"doo-sabin"`` or ``"modified-butterfly"`` (or ``"butterfly"``). Loop is given
        triangles: other polygons are split into fans first.
    level : int, default: 3
        Number of subdivision steps, 0 to 10; level 0 is the triangulated control mesh.
    limit : bool, default: False
        Place the vertices on the exact limit surface (Loop and Catmull-Clark).
    triangles : bool, default: True
        Output triangles (the surface :func:`bind` uses). ``False`` gives the level-k polygons
        of the scheme: a refined control mesh with the same surface, for multiresolution
        editing (refine once with ``level=1``, bind to the result, edit it).
    progress_bar : bool, default: False
        Show the progress of the subdivision (pyvista's tqdm progress bar, as its own filters show
        with ``progress_bar=True``; a plain progress line on stderr when tqdm is absent).

    Returns
    -------
    pyvista.PolyData
        The surface, with unit vertex normals in the point array ``Normals`` and the
        ``FFDSignature`` string (scheme, level, limit, control point count, connectivity
        hash) in its field data.

    Raises
    ------
    ValueError
        Unknown scheme or level out of range.
    RuntimeError
        The filter refused the control mesh (non-manifold edge, NaN coordinates, ...) or the
        settings; the message is the filter's.

    Examples
    --------
    >>> import pyvista as pv
    >>> import subdivffd
    >>> box = pv.Box(level=1, quads=True)
    >>> surface = subdivffd.control_surface(box, scheme="catmull-clark", level=3)
    >>> surface.plot(show_edges=True)  # doctest: +SKIP

    A refined control mesh (polygons, not triangles) with the same limit shape:

    >>> finer = subdivffd.control_surface(box, "catmull-clark", level=1, triangles=False)
    """
    surface_filter = _make_surface_filter(_scheme_name(scheme), level, limit, triangles)
    surface_filter.SetInputData(_as_control_mesh(control))
    _run(surface_filter, "subdividing the control mesh", progress_bar=progress_bar,
         message="Subdividing the control mesh" if triangles else "Refining the control mesh")
    return _output_copy(surface_filter)


def refine_control(control, scheme="loop", *, progress_bar=False):
    """Return the control mesh refined once: the level-1 polygons of the subdivision scheme.

    The refined mesh has the same subdivision surface one level lower: its level ``L - 1``
    surface is the level ``L`` surface of ``control``. Its control points are four times as
    many (about) and each one moves a smaller region of the surface, so an object bound to it
    can be edited locally; this is the multiresolution deformation of the paper's section 3.5,
    which :meth:`Binding.refine` does in one call.

    Parameters
    ----------
    control : pyvista.PolyData or vtkPolyData
        The control mesh (rest or moved), see :func:`control_surface`.
    scheme : str, default: "loop"
        The subdivision scheme, see :func:`control_surface`. Loop and Modified Butterfly give
        triangles, Catmull-Clark quads, Doo-Sabin the polygons of its face, edge and vertex
        faces.
    progress_bar : bool, default: False
        Show the progress of the refinement (pyvista's tqdm progress bar, as its own filters show
        with ``progress_bar=True``; a plain progress line on stderr when tqdm is absent).

    Returns
    -------
    pyvista.PolyData
        The refined control mesh: polygons, not triangulated, with shared points.

    Raises
    ------
    ValueError
        Unknown scheme.
    RuntimeError
        The filter refused the control mesh; the message is the filter's.

    Examples
    --------
    >>> import pyvista as pv
    >>> import subdivffd
    >>> box = pv.Box(level=1, quads=True).clean()
    >>> finer = subdivffd.refine_control(box, "catmull-clark")
    >>> box.n_points, finer.n_points, finer.n_cells
    (26, 98, 96)

    Same surface, one level lower (the same vertices, numbered in another order):

    >>> import numpy as np
    >>> coarse = subdivffd.control_surface(box, "catmull-clark", level=3)
    >>> fine = subdivffd.control_surface(finer, "catmull-clark", level=2)
    >>> fine.n_points == coarse.n_points
    True
    >>> bool(np.allclose(np.sort(fine.points, axis=0), np.sort(coarse.points, axis=0)))
    True
    """
    return control_surface(control, scheme, level=1, limit=False, triangles=False,
                           progress_bar=progress_bar)


def _check_binding_name(binding):
    """Raise ValueError unless ``binding`` is one of :data:`BINDINGS`."""
    if binding not in BINDINGS:
        raise ValueError(f"unknown binding {binding!r}: choose one of {', '.join(BINDINGS)}")


def _set_volume_settings(bind_filter, volume_resolution, volume_band):
    """Set the volume binding's grid of a vtkFFDBind; ValueError on a value out of range."""
    if volume_resolution is not None:
        if int(volume_resolution) != volume_resolution or not 8 <= int(volume_resolution) <= 512:
            raise ValueError(
                f"volume_resolution must be an integer from 8 to 512, not {volume_resolution}")
        bind_filter.SetVolumeResolution(int(volume_resolution))
    if volume_band is not None:
        if not 0.5 <= float(volume_band) <= 16.0:
            raise ValueError(f"volume_band must be between 0.5 and 16, not {volume_band}")
        bind_filter.SetVolumeBand(float(volume_band))


def _set_binding_mode(bind_filter, binding, blend_width, max_anchors, volume_resolution=None,
                      volume_band=None):
    """Set the binding mode of a vtkFFDBind from the Python names; ValueError on a bad one."""
    _check_binding_name(binding)
    if binding == "nearest":
        bind_filter.SetBindingModeToNearest()
        return
    if binding == "volume":
        bind_filter.SetBindingModeToVolume()
        _set_volume_settings(bind_filter, volume_resolution, volume_band)
        return
    bind_filter.SetBindingModeToBlended()
    if blend_width is not None:
        if not 0.0 <= float(blend_width) <= 100.0:
            raise ValueError(f"blend_width must be between 0 and 100, not {blend_width}")
        bind_filter.SetBlendWidth(float(blend_width))
    if max_anchors is not None:
        if int(max_anchors) != max_anchors or not 1 <= int(max_anchors) <= 64:
            raise ValueError(f"max_anchors must be an integer from 1 to 64, not {max_anchors}")
        bind_filter.SetMaximumAnchors(int(max_anchors))


def _check_control_point_id(point_id, count):
    """Return ``point_id`` as an int, or raise naming it and the control point count."""
    try:
        index = operator.index(point_id)
    except TypeError:
        raise TypeError(
            f"a control point id must be an integer, got {type(point_id).__name__}"
        ) from None
    if not 0 <= index < count:
        raise ValueError(
            f"control point {index} is out of range: the control mesh has {count} points "
            f"(ids 0 to {count - 1})"
        )
    return index


def _strip_binding(dataset):
    """Remove the binding's point and field arrays from ``dataset``, in place."""
    for name in BINDING_POINT_ARRAYS:
        dataset.point_data.pop(name, None)
    dataset.field_data.pop(SIGNATURE_ARRAY, None)
    dataset.field_data.pop(LIMIT_SIGNATURE_ARRAY, None)
    for name in list(dataset.field_data.keys()):
        if name.startswith(VOLUME_FIELD_PREFIX):
            dataset.field_data.pop(name, None)


class Binding:
    """An object bound to the subdivision surface of a control mesh, ready to be deformed.

    Build it with :func:`bind` (same parameters). Binding finds, once, the nearest surface
    point of every object point and stores the point's coordinates in a local frame there;
    :meth:`deform` then moves the object with the surface of a moved control mesh.

    Parameters
    ----------
    obj : pyvista.DataSet, vtkPointSet or array_like
        The object to deform, see :func:`bind`.
    control : pyvista.PolyData or vtkPolyData
        The control mesh at rest.
    scheme : str, default: "loop"
        Subdivision scheme, see :func:`control_surface`.
    level : int, default: 3
        Subdivision level.
    limit : bool, default: False
        Use the exact limit surface (Loop and Catmull-Clark): with the nearest binding each
        point is bound to its nearest point on the limit surface itself (point arrays
        ``FFDLimitPatch``, ``FFDLimitParameter``, ``FFDLimitLocal``), so the deformation has
        no kinks at the facets; with the blended binding its anchors are limit points
        (``FFDBlendLimitPatch``, ``FFDBlendLimitParameter``, ``FFDBlendLimitLocal``,
        ``FFDBlendLimitWeight``); see Documentation/binding-modes.md.
    influence : int, optional
        A control point id: :attr:`bound` then also holds ``FFDInfluence``, see :func:`bind`.
    binding : str, default: "volume"
        ``"nearest"`` or ``"blended"``, see :func:`bind`.
    blend_width, max_anchors : float, int, optional
        Blended binding's band width and most anchors a point, see :func:`bind`.
    progress_bar : bool, default: False
        Show the progress of the subdivision and of the binding, see :func:`bind`.

    Attributes
    ----------
    surface_filter : vtkFFDControlSurface
        The filter that subdivides the control mesh: first the rest control, then every moved
        control given to :meth:`deform`. It caches the refinement by connectivity, so its
        ``GetNumberOfTopologyBuilds()`` stays 1 while only point positions change.
    bind_filter : vtkFFDBind
        The filter that bound the object; it runs once (``GetNumberOfBindings()`` is 1).
    deform_filter : vtkFFDDeform
        The filter that moves the bound object; its port 1 is ``surface_filter``'s output.

    Examples
    --------
    >>> import pyvista as pv
    >>> from pyvista import examples
    >>> import subdivffd
    >>> plane = examples.load_airplane()
    >>> box = pv.Box(plane.bounds, level=2, quads=True)
    >>> binding = subdivffd.bind(plane, box, scheme="catmull-clark")
    >>> binding
    Binding(PolyData with 1335 points, control 56 points / 54 faces, scheme='catmull-clark', ...)
    >>> moved = box.points.copy()
    >>> moved[:, 2] += 0.001 * (moved[:, 0] - plane.center[0]) ** 2
    >>> bent = binding.deform(moved)
    >>> binding.bind_filter.GetNumberOfBindings()
    1
    """

    def __init__(self, obj, control, scheme="loop", level=3, limit=False, influence=None, *,
                 binding="volume", blend_width=None, max_anchors=None, volume_resolution=None,
                 volume_band=None, progress_bar=False):
        self._scheme = _scheme_name(scheme)
        self._binding_settings = dict(binding=binding, blend_width=blend_width,
                                      max_anchors=max_anchors,
                                      volume_resolution=volume_resolution,
                                      volume_band=volume_band)
        mesh = _as_point_set(obj)
        self._control = _as_control_mesh(control).copy(deep=True)
        self._moved_control = self._control.copy(deep=True)
        # The control points of the last successful deform(), None before the first one.
        self._last_moved_points = None
        if influence is not None:
            influence = _check_control_point_id(influence, self._control.n_points)

        self.surface_filter = _make_surface_filter(self._scheme, level, limit)
        self.surface_filter.SetInputData(self._control)
        _run(self.surface_filter, "subdividing the control mesh", progress_bar=progress_bar)
        self._surface = _output_copy(self.surface_filter)

        self.bind_filter = vtkFFDBind()
        _set_binding_mode(self.bind_filter, binding, blend_width, max_anchors, volume_resolution,
                          volume_band)
        self.bind_filter.SetInputData(mesh)
        self.bind_filter.SetSurfaceData(self._surface)
        if influence is not None:
            self.bind_filter.SetInfluenceControlPoint(influence)
        _run(self.bind_filter, "binding the object", progress_bar=progress_bar)
        self._bound = _output_copy(self.bind_filter)

        self.deform_filter = vtkFFDDeform()
        self.deform_filter.SetInputData(self._bound)
        self.deform_filter.SetSurfaceConnection(self.surface_filter.GetOutputPort())

    @property
    def bound(self):
        """pyvista mesh: a copy of the object with the binding arrays.

        Point arrays ``FFDTriangle`` (surface triangle id), ``FFDBarycentric`` (uq, vq of the
        nearest surface point) and ``FFDLocal`` (u, v, w in the local frame), and the
        ``FFDSignature`` of the surface in field data; ``FFDInfluence`` too when the binding
        was made with ``influence=``. Save it to deform later with
        vtkFFDDeform or the ParaView filter ``FFD Deform``.
        """
        return self._bound.copy(deep=True)

    @property
    def surface(self):
        """pyvista.PolyData: the subdivision surface of the rest control mesh."""
        return self._surface

    @property
    def control(self):
        """pyvista.PolyData: the rest control mesh (a copy taken at binding time)."""
        return self._control

    @property
    def scheme(self):
        """str: the canonical scheme name, one of :data:`SCHEMES`."""
        return self._scheme

    @property
    def level(self):
        """int: the subdivision level."""
        return self.surface_filter.GetLevel()

    @property
    def limit(self):
        """bool: whether the exact limit surface is used."""
        return bool(self.surface_filter.GetLimit())

    @property
    def moved_control(self):
        """pyvista.PolyData: the control mesh of the last :meth:`deform` (a copy).

        The rest control mesh before the first :meth:`deform`. :meth:`refine` without
        arguments refines this one.
        """
        moved = self._control.copy(deep=True)
        if self._last_moved_points is not None:
            moved.points = self._last_moved_points
        return moved

    def deform(self, moved_control, *, progress_bar=False):
        """Return the object moved with the surface of a moved control mesh.

        Parameters
        ----------
        moved_control : pyvista.PolyData, vtkPolyData or array_like
            The moved control mesh with the connectivity of the rest control mesh, or just its
            new point positions as an ``(n, 3)`` array (``n`` control points), which reuse the
            rest connectivity.
        progress_bar : bool, default: False
            Show the progress of the deformation (pyvista's tqdm progress bar; a plain line on
            stderr when tqdm is absent).

        Returns
        -------
        pyvista.DataSet
            A new mesh of the object's type (PolyData in, PolyData out; UnstructuredGrid in,
            UnstructuredGrid out) with moved, double-precision points, the object's cells and
            its other arrays; the binding arrays are left out. It is a copy, independent of
            this Binding and of later calls.

        Raises
        ------
        ValueError
            The array is not ``(n, 3)`` or ``n`` differs from the control point count (both
            counts are named).
        RuntimeError
            The filters refused the moved control mesh, e.g. a different connectivity, whose
            surface signature differs from the one the object was bound to.

        Notes
        -----
        Nothing is searched again: the object is never re-bound, and moving only points
        reuses the cached refinement, so one call costs the refinement of the moved control
        points, level by level, and a few multiply-adds per object point, plus the copy of the
        result. For the fastest
        loop (no copy, no checks), drive the filters directly: give
        ``binding.surface_filter.SetInputData(moved_polydata)``, call
        ``binding.deform_filter.Update()`` and read ``binding.deform_filter.GetOutput()``,
        which the next update overwrites.

        Examples
        --------
        >>> import pyvista as pv
        >>> import subdivffd
        >>> box = pv.Box(level=2, quads=True)
        >>> binding = subdivffd.bind(pv.Sphere(radius=0.7), box, "catmull-clark", level=2)
        >>> moved = box.points.copy()
        >>> moved[:, 2] *= 1.5
        >>> taller = binding.deform(moved)
        >>> same = binding.deform(box)  # the rest control: no motion
        """
        moved_input = self._moved_control_input(moved_control)
        self.surface_filter.SetInputData(moved_input)
        _run(self.deform_filter, "deforming the object", self.surface_filter,
             progress_bar=progress_bar)
        self._last_moved_points = np.array(pv.wrap(moved_input).points, dtype=float)
        deformed = pv.wrap(self.deform_filter.GetOutputDataObject(0)).copy(deep=False)
        _strip_binding(deformed)
        return deformed.copy(deep=True)

    def refine(self, moved_control=None, *, progress_bar=False):
        """Rebind the deformed object to the refined moved control mesh, for local edits.

        The multiresolution deformation of the paper (section 3.5): after a global edit with
        a coarse control mesh, refine the moved control mesh once (:func:`refine_control`),
        bind the deformed object to it and edit the finer control points, whose influence
        regions are smaller. Repeat for finer detail.

        Parameters
        ----------
        moved_control : pyvista.PolyData, vtkPolyData or array_like, optional
            The moved control mesh (or its ``(n, 3)`` points) to start from, as in
            :meth:`deform`. By default, the one of the last :meth:`deform` call: the object
            is taken in the state the user last saw. Before any :meth:`deform`, the rest
            control mesh and the object itself.
        progress_bar : bool, default: False
            Show the progress of the deformation, the refinement and the new binding, one bar
            each (see :func:`bind`).

        Returns
        -------
        Binding
            A new binding: its object is the deformed object (``deform(moved_control)``, the
            object itself when there was no deformation), its control mesh
            (:attr:`control`) the refined moved control mesh, with the same scheme and limit
            setting and the level ``max(level - 1, 1)``. Calling its :meth:`deform` with its
            own :attr:`control` gives the deformed object back; moving some of its control
            points edits it locally. This binding is left as it was.

        Raises
        ------
        ValueError, RuntimeError
            As :meth:`deform` for a ``moved_control`` that does not fit.

        Notes
        -----
        Why one level less: the refined mesh is the scheme's level-1 polygons, so its level
        ``L - 1`` surface is the level ``L`` surface of the coarse moved mesh, the same
        triangles at the same places. The new binding therefore works in the same deformation
        space, at the same resolution, and an edit of the refined control points continues the
        coarse one smoothly. The level stays at least 1: level 0 would be the refined control
        mesh itself, piecewise flat, and the object would follow its facets.

        It binds again (a closest-point query per object point, the cost of :func:`bind`),
        against a surface with about as many triangles as before.

        Examples
        --------
        A global stretch with the coarse box, then a bump with one refined control point:

        >>> import numpy as np
        >>> import pyvista as pv
        >>> import subdivffd
        >>> box = pv.Box(level=1, quads=True).clean()
        >>> binding = subdivffd.bind(pv.Sphere(radius=0.7), box, "catmull-clark", level=3)
        >>> stretched = binding.deform(box.points * [1.0, 1.0, 1.5])
        >>> finer = binding.refine()
        >>> finer.level, finer.control.n_points
        (2, 98)
        >>> same = finer.deform(finer.control)
        >>> bool(np.abs(same.points - stretched.points).max() < 1e-9)
        True
        >>> moved = finer.control.points.copy()
        >>> top = np.argmax(moved[:, 2])
        >>> moved[top, 2] += 0.3
        >>> bumped = finer.deform(moved)
        """
        if moved_control is not None:
            deformed = self.deform(moved_control, progress_bar=progress_bar)
        elif self._last_moved_points is not None:
            deformed = self.deform(self._last_moved_points, progress_bar=progress_bar)
        else:
            deformed = self._bound.copy(deep=True)
            _strip_binding(deformed)
        # The influence of a coarse control point means nothing for the refined binding.
        deformed.point_data.pop(INFLUENCE_ARRAY, None)
        refined = refine_control(self.moved_control, self._scheme, progress_bar=progress_bar)
        return Binding(deformed, refined, scheme=self._scheme, level=max(self.level - 1, 1),
                       limit=self.limit, progress_bar=progress_bar, **self._binding_settings)

    def influence(self, point_id):
        """Return the rest object with the influence of one control point, ``FFDInfluence``.

        For every object point, the weight of control point ``point_id`` in the point's anchor
        on the surface (the sum over the anchor triangle's corners of barycentric weight times
        the corner's subdivision weight); zero where the anchor does not depend on it. Moving
        that control point by d moves the anchor by weight times d. Colour the object by it to
        see the region the control point moves (the paper's figures 12, 15 and 22).

        Parameters
        ----------
        point_id : int
            The control point, 0 to ``control.n_points - 1``.

        Returns
        -------
        pyvista.DataSet
            A copy of the object at rest (as bound) with the point array ``FFDInfluence``
            (float64); the binding arrays are left out.

        Raises
        ------
        ValueError
            ``point_id`` is out of range (the message names the control point count).

        Notes
        -----
        Nothing is bound again: vtkFFDBind keeps its binding while the object and the surface
        are unchanged and only computes ``FFDInfluence`` anew (the same array as
        ``bind(..., influence=point_id)``), from the stencil table the control surface carries in
        its field data. One call costs a pass over the object's points.

        Examples
        --------
        >>> import pyvista as pv
        >>> import subdivffd
        >>> box = pv.Box(level=2, quads=True).clean()
        >>> binding = subdivffd.bind(pv.Sphere(radius=0.7), box, "catmull-clark", level=2)
        >>> corner = binding.influence(0)
        >>> region = int((corner["FFDInfluence"] > 0).sum())
        >>> corner.plot(scalars="FFDInfluence")  # doctest: +SKIP
        """
        point_id = _check_control_point_id(point_id, self._control.n_points)
        previous = self.bind_filter.GetInfluenceControlPoint()
        self.bind_filter.SetInfluenceControlPoint(point_id)
        try:
            _run(self.bind_filter, "computing the influence of a control point")
            result = _output_copy(self.bind_filter)
        finally:
            self.bind_filter.SetInfluenceControlPoint(previous)
        _strip_binding(result)
        return result

    def _moved_control_input(self, moved_control):
        """Return the polydata to subdivide for ``moved_control``, after checking its size."""
        expected = self._control.n_points
        if isinstance(moved_control, vtkPolyData):
            count = moved_control.GetNumberOfPoints()
            if count != expected:
                raise ValueError(
                    f"the moved control mesh has {count} points, the control mesh the object "
                    f"was bound to has {expected}"
                )
            return moved_control
        if isinstance(moved_control, vtkDataObject):
            raise TypeError(
                f"moved_control must be polydata or an (n, 3) array, got "
                f"{type(moved_control).__name__}"
            )
        points = np.array(moved_control, dtype=float)
        if points.ndim != 2 or points.shape[1] != 3:
            raise ValueError(
                f"moved control points must have shape ({expected}, 3), got {points.shape}"
            )
        if points.shape[0] != expected:
            raise ValueError(
                f"got {points.shape[0]} moved control points, the control mesh has {expected}"
            )
        self._moved_control.points = points
        return self._moved_control

    def __repr__(self):
        control = self._control
        return (
            f"Binding({type(self._bound).__name__} with {self._bound.n_points} points, "
            f"control {control.n_points} points / {control.GetNumberOfPolys()} faces, "
            f"scheme={self._scheme!r}, level={self.level}, limit={self.limit}, "
            f"surface {self._surface.n_cells} triangles)"
        )


def bind(obj, control, scheme="loop", level=3, limit=False, influence=None, *,
         binding="volume", blend_width=None, max_anchors=None, volume_resolution=None,
         volume_band=None, progress_bar=False):
    """Bind an object to the subdivision surface of a control mesh, once, to deform it later.

    The free-form deformation of Feng et al. (2005): the control mesh is subdivided into a
    smooth triangulated surface; for every object point p the nearest surface point q is found,
    and p is stored as (u, v, w) in the frame of q's triangle edges and interpolated normal.
    Deforming the control mesh then rebuilds the frames on the moved surface and the points
    follow, so the object moves smoothly and locally with the control points.

    Parameters
    ----------
    obj : pyvista.DataSet, vtkPointSet or array_like
        The object to deform: any point set, of any shape and topology (a surface mesh, a
        point cloud, a volume mesh, several pieces). pyvista.PolyData, UnstructuredGrid,
        StructuredGrid, PointSet, the matching VTK objects, or an ``(n, 3)`` array of points
        (a point cloud). ImageData and RectilinearGrid are not point sets: cast them first
        (``cast_to_unstructured_grid()``). Only the control mesh must be well formed; the
        object may be open, non-manifold or in pieces.
    control : pyvista.PolyData or vtkPolyData
        The control mesh at rest, usually a coarse polygonal mesh around the object (for
        instance ``pyvista.Box(obj.bounds, level=2, quads=True).clean()``): triangles, quads or
        n-gons, any genus, boundaries allowed, every edge in one or two faces, shared vertices
        (``clean()`` merges the duplicated corners of meshes such as ``pyvista.Cube()``). See
        :func:`control_surface`. It is copied.
    scheme : str, default: "loop"
        The subdivision scheme, one of :data:`SCHEMES`: ``"loop"`` (triangles; other polygons
        are split into fans first), ``"catmull-clark"`` (any polygons, suits quad control
        meshes), ``"doo-sabin"`` or ``"modified-butterfly"`` (interpolating: the surface passes
        through the control points). ``"catmullclark"``, ``"catmull_clark"`` and
        ``"butterfly"`` are accepted too.
    level : int, default: 3
        Subdivision level, 0 to 10. Higher levels follow the limit surface more closely and
        cost more triangles (about 4 times per level); the paper uses 2 to 4. Level 0 binds to
        the triangulated control mesh itself, piecewise flat.
    limit : bool, default: False
        Use the exact limit surface (positions and normals; Loop and Catmull-Clark only).
    influence : int, optional
        A control point id (0 to ``control.n_points - 1``). The bound object then also holds
        the point array ``FFDInfluence``: the weight of that control point in each point's
        anchor on the surface, zero where it has none (colour by it to see the region the
        control point moves). :meth:`Binding.influence` gives it for any control point
        without binding again.
    binding : str, default: "volume"
        How points are bound, one of :data:`BINDINGS`. ``"nearest"`` (the paper's rule): one
        anchor, the nearest surface point, 48 bytes a point; an object deep inside a loose
        control mesh (the middle of a box) can tear there under a non-rigid edit.
        ``"blended"``: up to ``max_anchors`` anchors with smooth weights, continuous
        everywhere, no tears, for 56 bytes an anchor slot and about as many times the
        deformation cost. ``"volume"``: for a loose control mesh (a box around the object), the
        points read a smooth displacement field of the volume inside the control surface, a
        grid whose nodes near the surface follow it by the nearest rule and whose deeper nodes
        are the harmonic extension of theirs: no tears and no crumples, exact rigid motions,
        24 bytes a point; an open control mesh is bound by the nearest rule with a warning.
        See ``Documentation/binding-modes.md``.
    blend_width : float, optional
        Blended mode: the band of anchors, relative to the nearest distance (default 2, from
        0 to 100); wider is smoother and uses more anchors.
    max_anchors : int, optional
        Blended mode: the most anchors a point keeps (default 24, from 1 to 64).
    volume_resolution : int, optional
        Volume mode: the grid's nodes along the longest side of the control surface (default
        40, from 8 to 512); finer follows the surface's bends more closely and costs more.
    volume_band : float, optional
        Volume mode: the depth in grid spacings of the band inside the surface whose nodes
        follow it by the nearest rule (default 1.5, from 0.5 to 16).
    progress_bar : bool, default: False
        Show the progress of the subdivision and of the binding (pyvista's tqdm progress bar,
        as its own filters show with ``progress_bar=True``; a plain progress line on stderr
        when tqdm is absent).

    Returns
    -------
    Binding
        Keep it: call ``binding.deform(moved_control)`` with a moved control mesh (same
        connectivity) or an ``(n, 3)`` array of new control point positions, as often as you
        like, to get the deformed object, a new pyvista mesh of the object's type with its
        cells and arrays. ``binding.bound`` is the object with the binding arrays
        ``FFDTriangle`` (triangle id), ``FFDBarycentric`` (2 components) and ``FFDLocal`` (3
        components), which can be saved and deformed later with vtkFFDDeform or ParaView's
        FFD Deform; ``binding.surface`` is the rest subdivision surface;
        ``binding.refine()`` continues with a finer control mesh (multiresolution editing).

    Raises
    ------
    TypeError
        ``obj`` is not a point set or ``control`` is not polydata.
    ValueError
        Unknown scheme, level out of range, or ``influence`` not a control point id (the
        message names the control point count).
    RuntimeError
        The filters refused the input; the message is the filter's and names the problem: a
        control mesh without polygons, an edge in three or more faces (its points are named),
        a bow-tie vertex, faces with repeated points, NaN or infinite coordinates in the
        control mesh or the object, a level too big for memory, ``limit`` with Doo-Sabin or
        Butterfly. Warnings of the filters (lines in the control mesh, flipped faces) become
        Python ``RuntimeWarning``.

    See Also
    --------
    Binding.deform : Move the bound object with a moved control mesh.
    Binding.refine : Bind the deformed object to the refined control mesh, for local edits.
    control_surface : The subdivision surface alone.
    FFDAccessor : The same as methods of every pyvista dataset, ``mesh.ffd.bind(control)``.

    Notes
    -----
    Binding is the expensive step (a closest-point query per object point) and runs once; it
    and every deformation run on as many threads as VTK's SMP backend gives, one by default
    (``pv.enable_smp_tools()`` gives them all the cores, as it does VTK's filters). It stores
    48 bytes per point, whatever the size of the control mesh. Each :meth:`Binding.deform`
    reuses the binding and the cached refinement of the control connectivity; no edit gives
    back the object to rounding, and a rigid motion of the control mesh moves the object
    rigidly. Each point is bound to its nearest surface point (the
    paper's rule): points as far from two parts of the surface (its medial axis, e.g. the
    middle of a box) may go to either, and a strong non-rigid edit can tear the object there;
    keep the control mesh close around the object.

    Examples
    --------
    Stretch a sphere with a quad box around it:

    >>> import pyvista as pv
    >>> import subdivffd
    >>> sphere = pv.Sphere(radius=0.8)
    >>> box = pv.Box((-1, 1, -1, 1, -1, 1), level=2, quads=True)
    >>> binding = subdivffd.bind(sphere, box, scheme="catmull-clark", level=3)
    >>> moved = box.points.copy()
    >>> moved[moved[:, 2] > 0.9, 2] += 0.5  # lift the top face
    >>> stretched = binding.deform(moved)
    >>> bool(stretched.points[:, 2].max() > sphere.points[:, 2].max() + 0.2)
    True

    Any point set works, for instance a volume mesh:

    >>> grid = pv.ImageData(dimensions=(5, 5, 5), spacing=(0.3, 0.3, 0.3),
    ...                     origin=(-0.6, -0.6, -0.6)).cast_to_unstructured_grid()
    >>> moved_grid = subdivffd.bind(grid, box, "catmull-clark").deform(moved)
    >>> type(moved_grid).__name__
    'UnstructuredGrid'

    The region a control point moves, and multiresolution editing (see
    :meth:`Binding.refine`):

    >>> top = int(box.points[:, 2].argmax())
    >>> binding = subdivffd.bind(sphere, box, "catmull-clark", influence=top)
    >>> weights = binding.bound["FFDInfluence"]
    >>> finer = subdivffd.bind(sphere, box, "catmull-clark").refine(moved)

    A bad control mesh raises the filter's message:

    >>> import numpy as np
    >>> fan = pv.PolyData(np.eye(4, 3), faces=[3, 0, 1, 2, 3, 0, 1, 3, 3, 0, 1, 2])
    >>> subdivffd.bind(sphere, fan)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    RuntimeError: subdividing the control mesh failed: ...
    """
    return Binding(obj, control, scheme=scheme, level=level, limit=limit, influence=influence,
                   binding=binding, blend_width=blend_width, max_anchors=max_anchors,
                   volume_resolution=volume_resolution, volume_band=volume_band,
                   progress_bar=progress_bar)
