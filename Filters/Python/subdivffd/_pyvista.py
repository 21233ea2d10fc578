"""pyvista helpers around the SubdivisionFFD filters: pyvista meshes in, pyvista meshes out."""

import contextlib
import operator
import re
import sys
import warnings

import numpy as np
import pyvista as pv
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkPointSet, vtkPolyData

from .SubdivisionFFDFilters import (
    vtkFFDBind,
    vtkFFDControlSurface,
    vtkFFDDeform,
    vtkFFDExtrudeFaces,
    vtkFFDPrimitiveControlMesh,
    vtkFFDRevolutionControlMesh,
    vtkFFDSweepControlMesh,
)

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

#: Point arrays written by vtkFFDBind; the field-data array is the surface signature.
BINDING_POINT_ARRAYS = ("FFDTriangle", "FFDBarycentric", "FFDLocal")
SIGNATURE_ARRAY = "FFDSignature"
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


def _clean_vtk_message(text):
    """Strip the file/line header and object addresses from a VTK error or warning text."""
    text = re.sub(r"^\s*(ERROR|Warning|WARNING): In .*?, line \d+\s*", "", text)
    text = re.sub(r" \(0x[0-9a-fA-F]+\)", "", text)
    return text.strip()


class _VTKMessages:
    """Capture the errors and warnings of VTK algorithms and their executives.

    An observer on ``ErrorEvent`` or ``WarningEvent`` replaces VTK's default output, so
    nothing is printed to stderr while the capture is active. After the ``with`` block,
    :meth:`raise_if_failed` turns the warnings into Python warnings and the errors into one
    RuntimeError.
    """

    def __init__(self, *algorithms):
        self._subjects = [obj for alg in algorithms for obj in (alg, alg.GetExecutive())]
        self._observers = []
        self.errors = []
        self.warnings = []

    def __enter__(self):
        for subject in self._subjects:
            for event, callback in (
                (vtkCommand.ErrorEvent, self._on_error),
                (vtkCommand.WarningEvent, self._on_warning),
            ):
                self._observers.append((subject, subject.AddObserver(event, callback)))
        return self

    def __exit__(self, *exc_info):
        for subject, tag in self._observers:
            subject.RemoveObserver(tag)
        self._observers.clear()
        return False

    @calldata_type(VTK_STRING)
    def _on_error(self, caller, event, text):
        self.errors.append(_clean_vtk_message(text))

    @calldata_type(VTK_STRING)
    def _on_warning(self, caller, event, text):
        self.warnings.append(_clean_vtk_message(text))

    def raise_if_failed(self, action):
        """Emit the warnings; raise RuntimeError naming ``action`` if there were errors."""
        for text in self.warnings:
            warnings.warn(text, RuntimeWarning, stacklevel=4)
        if not self.errors:
            return
        # The executives only add "returned failure for request" after the filter's own text.
        specific = [text for text in self.errors if "returned failure for request" not in text]
        reasons = specific or [self.errors[0].splitlines()[0]]
        raise RuntimeError(f"{action} failed: " + "\n".join(reasons))


class _TextProgress:
    """Progress of a VTK algorithm as a plain line on stderr, when tqdm is not installed.

    Prints ``message: 0% .. 10% .. 100%`` as the algorithm's ``ProgressEvent`` goes by, one
    mark per tenth.
    """

    def __init__(self, algorithm, message):
        self._algorithm = algorithm
        self._message = message
        self._tag = None
        self._printed = -1

    def _on_progress(self, caller, event):
        tenth = min(10, int(10 * caller.GetProgress() + 1e-9))
        while self._printed < tenth:
            self._printed += 1
            prefix = f"{self._message}: " if self._printed == 0 else " .. "
            sys.stderr.write(f"{prefix}{10 * self._printed}%")
        sys.stderr.flush()

    def __enter__(self):
        self._tag = self._algorithm.AddObserver(vtkCommand.ProgressEvent, self._on_progress)
        return self

    def __exit__(self, *exc_info):
        self._algorithm.RemoveObserver(self._tag)
        if self._printed >= 0:
            sys.stderr.write("\n")
            sys.stderr.flush()
        return False


def _progress(algorithm, message, progress_bar):
    """Return a context that shows the progress of ``algorithm`` when ``progress_bar`` is true.

    The bar is pyvista's own, ``ProgressMonitor`` (the one ``progress_bar=True`` of pyvista's
    filters shows, drawn by tqdm); without tqdm, a plain line on stderr (:class:`_TextProgress`).
    """
    if not progress_bar:
        return contextlib.nullcontext()
    try:
        import tqdm  # noqa: F401
        from pyvista.core.utilities.observers import ProgressMonitor
    except ImportError:
        return _TextProgress(algorithm, message)
    return ProgressMonitor(algorithm, message=message)


def _run(algorithm, action, *upstream, progress_bar=False, message=None):
    """Update ``algorithm``; raise RuntimeError with the VTK error text if it fails.

    With ``progress_bar``, show the progress of ``algorithm`` (labelled ``message``, by default
    ``action``) while it runs, see :func:`_progress`.
    """
    label = message or action[:1].upper() + action[1:]
    with _VTKMessages(algorithm, *upstream) as messages:
        with _progress(algorithm, label, progress_bar):
            algorithm.Update()
    messages.raise_if_failed(action)


def _output_copy(algorithm):
    """Return a deep pyvista copy of an algorithm's output, independent of the pipeline."""
    return pv.wrap(algorithm.GetOutputDataObject(0)).copy(deep=True)


def _as_point_set(obj):
    """Wrap ``obj`` (pyvista mesh, VTK point set or (n, 3) points) as a pyvista point set."""
    try:
        mesh = pv.wrap(obj)
    except (NotImplementedError, TypeError, ValueError) as error:
        raise TypeError(
            f"cannot use {type(obj).__name__} as an object to deform: {error}"
        ) from error
    if not isinstance(mesh, vtkPointSet):
        raise TypeError(
            f"the object must be a point set (PolyData, UnstructuredGrid, StructuredGrid, "
            f"PointSet), got {type(mesh).__name__}; convert it first, e.g. with "
            "mesh.cast_to_unstructured_grid()"
        )
    return mesh


def _as_control_mesh(control):
    """Wrap ``control`` (pyvista or VTK polydata) as a pyvista PolyData."""
    if not isinstance(control, vtkPolyData):
        raise TypeError(
            f"the control mesh must be a pyvista.PolyData or vtkPolyData, got "
            f"{type(control).__name__}; a volume mesh gives one with mesh.extract_surface()"
        )
    return pv.wrap(control)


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
        Use the exact limit surface.
    influence : int, optional
        A control point id: :attr:`bound` then also holds ``FFDInfluence``, see :func:`bind`.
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
                 progress_bar=False):
        self._scheme = _scheme_name(scheme)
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
        reuses the cached refinement, so one call costs a sparse product for the surface and
        a few multiply-adds per object point, plus the copy of the result. For the fastest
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
        for name in BINDING_POINT_ARRAYS:
            deformed.point_data.pop(name, None)
        deformed.field_data.pop(SIGNATURE_ARRAY, None)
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
            for name in BINDING_POINT_ARRAYS:
                deformed.point_data.pop(name, None)
            deformed.field_data.pop(SIGNATURE_ARRAY, None)
        # The influence of a coarse control point means nothing for the refined binding.
        deformed.point_data.pop(INFLUENCE_ARRAY, None)
        refined = refine_control(self.moved_control, self._scheme, progress_bar=progress_bar)
        return Binding(deformed, refined, scheme=self._scheme, level=max(self.level - 1, 1),
                       limit=self.limit, progress_bar=progress_bar)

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
        for name in BINDING_POINT_ARRAYS:
            result.point_data.pop(name, None)
        result.field_data.pop(SIGNATURE_ARRAY, None)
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
         progress_bar=False):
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
    Binding is the expensive step (a closest-point query per object point, threaded) and runs
    once. It stores 48 bytes per point, whatever the size of the control mesh. Each
    :meth:`Binding.deform` reuses the binding and the cached refinement of the control
    connectivity; no edit gives back the object to rounding, and a rigid motion of the control
    mesh moves the object rigidly. Each point is bound to its nearest surface point (the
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
                   progress_bar=progress_bar)


# --- Control-mesh tools (paper section 3.1) -------------------------------------------------

_SHAPES = {"box": "SetShapeToBox", "sphere": "SetShapeToSphere", "cylinder": "SetShapeToCylinder"}
_AXES = {"x": 0, "y": 1, "z": 2, 0: 0, 1: 1, 2: 2}


def _polyline(points_or_mesh, closed, role):
    """A polyline PolyData from a pyvista/VTK PolyData (kept) or an (n, 3) array of points."""
    if isinstance(points_or_mesh, vtkPolyData):
        return points_or_mesh
    points = np.asarray(points_or_mesh, dtype=float)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(f"the {role} must be a PolyData or an (n, 3) array, got shape {points.shape}")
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
