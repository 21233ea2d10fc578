# SPDX-License-Identifier: BSD-3-Clause
"""A :class:`CageEditor` in a pyvista Plotter: the object, the control mesh, its surface and
one draggable sphere per control point.

The sphere widgets are VTK's (``Plotter.add_sphere_widget``): they take the mouse through the
plotter's interactor, in a desktop window as in a trame view rendered on the server, where the
browser's mouse events reach that interactor. Pressing a sphere starts a drag of its control
point, every mouse move while it is held is a drag event (the editor's local update), the
release ends it (one step of undo). While the mouse drags, the view shows a lighter scene: a
proxy of a big object (:func:`drag_proxy`) and no anti-aliasing; the release shows it all again.
An editor made with ``bind=False`` is shown at rest; :meth:`EditorScene.prepare` (or the first
press) binds it and makes the proxy.
"""

import math
import time

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersCore import vtkBinnedDecimation

#: The point array the object is coloured by (see :meth:`CageEditor.colours`).
COLOUR_ARRAY = "FFDColour"
OBJECT_COLOUR = "lightsteelblue"
SURFACE_COLOUR = "khaki"
HANDLE_COLOUR = "crimson"
PICKED_COLOUR = "gold"
#: About how many points the object shown while the mouse drags has (:func:`drag_proxy`).
DRAG_PROXY_POINTS = 5_000


def _binned_triangles(surface, divisions):
    """``surface``'s triangles with their corners moved to one point of each bin of a
    ``divisions``-cube grid (vtkBinnedDecimation, input points kept), less the collapsed
    ones: an array of surface point ids, one row a triangle."""
    decimation = vtkBinnedDecimation()
    decimation.SetInputData(surface)
    decimation.SetPointGenerationModeToUseInputPoints()
    decimation.SetNumberOfDivisions(divisions, divisions, divisions)
    decimation.ProducePointDataOff()
    decimation.ProduceCellDataOff()
    decimation.Update()
    return pv.wrap(decimation.GetOutput()).regular_faces


def drag_proxy(mesh, points=DRAG_PROXY_POINTS):
    """Return a lighter stand-in for ``mesh``'s surface, made of some of its own points.

    Vertex clustering (VTK's vtkBinnedDecimation): the surface points are grouped by the bins
    of a regular grid, each group stands for one of its points, and the surface triangles are
    kept with their corners replaced by those points, less the triangles that collapse. The
    proxy's points being points of ``mesh``, the deformed points of ``mesh`` at ``ids`` deform
    it. A point cloud's proxy is an evenly strided subset of its points.

    Parameters
    ----------
    mesh : pyvista.DataSet
        The object.
    points : int, default: DRAG_PROXY_POINTS
        About how many points the proxy has.

    Returns
    -------
    tuple of (pyvista.PolyData, numpy.ndarray) or None
        The proxy and, per proxy point, its point id in ``mesh``; None when ``mesh`` has no
        more than ``points`` points (it is light enough).

    Examples
    --------
    >>> import numpy as np
    >>> import pyvista as pv
    >>> from subdivffd._scene import drag_proxy
    >>> sphere = pv.Sphere(theta_resolution=400, phi_resolution=400)
    >>> proxy, ids = drag_proxy(sphere)
    >>> proxy.n_points < 10_000, np.array_equal(proxy.points, sphere.points[ids])
    (True, True)
    """
    if mesh.n_points <= points:
        return None
    surface = mesh.extract_surface(pass_pointid=True, pass_cellid=False,
                                   algorithm="dataset_surface")
    if not surface.is_all_triangles:
        surface = surface.triangulate()
    surface_ids = np.asarray(surface.point_data["vtkOriginalPointIds"], dtype=np.int64)
    if not surface.faces.size:  # a point cloud: every k-th point
        ids = surface_ids[::-(-surface.n_points // points)]
        return pv.PolyData(np.asarray(mesh.points)[ids]), ids
    # Points on a surface fill about divisions**2 bins: one try, then the right grid.
    divisions = 64
    used = np.unique(_binned_triangles(surface, divisions))
    divisions = max(2, int(divisions * math.sqrt(points / len(used))))
    used, corners = np.unique(_binned_triangles(surface, divisions), return_inverse=True)
    proxy = pv.PolyData.from_regular_faces(np.asarray(surface.points)[used],
                                           corners.reshape(-1, 3))
    return proxy, surface_ids[used]


def camera_for(bounds, view_angle=30.0):
    """Return the camera the scene starts with for objects of these bounds.

    A view from the front right and above, at a distance that fits the bounding sphere in a
    square window: the same picture for the same bounds, whatever the window's size.

    Parameters
    ----------
    bounds : sequence of 6 floats
        (xmin, xmax, ymin, ymax, zmin, zmax) of what is shown.
    view_angle : float, default: 30.0
        The vertical view angle in degrees.

    Returns
    -------
    dict
        ``position``, ``focal_point``, ``view_up`` (3 floats each) and ``view_angle``.

    Examples
    --------
    >>> from subdivffd._scene import camera_for
    >>> camera = camera_for((-1, 1, -1, 1, -1, 1))
    >>> camera["focal_point"]
    (0.0, 0.0, 0.0)
    """
    low, high = np.array(bounds, dtype=float).reshape(3, 2).T
    center = 0.5 * (low + high)
    radius = 0.5 * float(np.linalg.norm(high - low)) or 1.0
    direction = np.array([0.55, -1.0, 0.6])
    direction /= np.linalg.norm(direction)
    distance = 1.1 * radius / math.sin(math.radians(0.5 * view_angle))
    return {
        "position": tuple(float(x) for x in center + distance * direction),
        "focal_point": tuple(float(x) for x in center),
        "view_up": (0.0, 0.0, 1.0),
        "view_angle": float(view_angle),
    }


def apply_camera(renderer, camera):
    """Set a pyvista renderer's camera from :func:`camera_for`'s dict.

    Through pyvista's camera properties, so the camera counts as set (pyvista's trame view
    would reset one it thinks nobody placed).
    """
    renderer.camera_position = (camera["position"], camera["focal_point"], camera["view_up"])
    renderer.camera.view_angle = camera["view_angle"]
    renderer.ResetCameraClippingRange()


class EditorScene:
    """Show a :class:`subdivffd.CageEditor` in a pyvista Plotter and let the mouse drag it.

    Parameters
    ----------
    plotter : pyvista.Plotter
        The plotter to fill (a trame view shows it in the browser).
    editor : subdivffd.CageEditor
        What is edited; :meth:`set_editor` replaces it.
    on_change : callable, optional
        Called with ``"press"``, ``"drag"`` or ``"release"`` after the mouse took, moved or
        let go of a control point, for a user interface to follow.

    Attributes
    ----------
    colouring : str
        The current colouring, one of :data:`subdivffd._editor.COLOURINGS`.
    event_milliseconds : list of float
        How long each drag event of the current (or last) drag took on the server: the
        editor's filters and the update of what is shown (the render that follows is VTK's).
    """

    def __init__(self, plotter, editor, on_change=None):
        self.plotter = plotter
        self.on_change = on_change or (lambda event: None)
        self.colouring = "none"
        self.event_milliseconds = []
        self.editor = None
        self._object = None
        self._proxy = self._proxy_ids = self._proxy_actor = None
        self._prepared = False
        self._surface = pv.PolyData()
        self._actors = []
        self._widgets = []
        self._grab = None
        self._anti_aliasing = (plotter.render_window.GetMultiSamples(),
                               plotter.renderer.GetUseFXAA())
        self.set_editor(editor)

    # --- building --------------------------------------------------------------------------

    def set_editor(self, editor):
        """Show ``editor`` instead of the current one, with the starting camera."""
        self._clear()
        self.editor = editor
        self.event_milliseconds = []
        output = editor.output()
        self._object = type(pv.wrap(output))()
        self._object.ShallowCopy(output)
        # Normals read from the file are those at rest: shown with the moved points they
        # would shade the object as if it had not moved; VTK shades it from its faces instead.
        self._object.GetPointData().SetNormals(None)
        self._object.point_data[COLOUR_ARRAY] = np.zeros(self._object.n_points)
        self._surface.ShallowCopy(editor.surface_output())
        add = self.plotter.add_mesh
        self._actors = [
            add(self._object, color=OBJECT_COLOUR, scalars=COLOUR_ARRAY, cmap="viridis",
                show_scalar_bar=False, name="ffd-object", reset_camera=False),
            add(self._surface, color=SURFACE_COLOUR, opacity=0.25, name="ffd-surface",
                reset_camera=False),
            add(editor.moved_control, style="wireframe", color="black", line_width=1.5,
                name="ffd-control", reset_camera=False),
        ]
        self._actors[0].mapper.SetScalarVisibility(False)
        self._actors[0].prop.color = OBJECT_COLOUR  # add_mesh ignores it next to scalars
        self._add_widgets()
        self.reset_camera()
        if editor.is_bound:
            self.prepare()

    def prepare(self):
        """Make what a drag needs, unless it is made: the editor's binding and the proxy.

        A scene shows an editor made with ``bind=False`` at rest; this takes the seconds the
        binding of a big object needs, after the first picture (or at the first press).
        """
        if self._prepared:
            return
        self.editor.bind()
        proxy = drag_proxy(self.editor.rest_object)
        if proxy is not None:
            self._proxy, self._proxy_ids = proxy
            self._proxy.point_data[COLOUR_ARRAY] = np.zeros(self._proxy.n_points)
            actor = self.plotter.add_mesh(
                self._proxy, color=OBJECT_COLOUR, scalars=COLOUR_ARRAY, cmap="viridis",
                show_scalar_bar=False, name="ffd-proxy", reset_camera=False, render=False)
            actor.mapper.SetScalarVisibility(False)
            actor.mapper.SetLookupTable(self._actors[0].mapper.GetLookupTable())
            actor.prop.color = OBJECT_COLOUR
            actor.SetVisibility(False)
            self._proxy_actor = actor
        self._prepared = True
        # The object's points are the deform filter's from now on.
        self.refresh(widgets=False)

    def _add_widgets(self):
        control = self.editor.moved_control
        radius = 0.012 * control.length
        widgets = self.plotter.add_sphere_widget(
            self._on_drag, center=np.array(control.points), radius=radius, color=HANDLE_COLOUR,
            selected_color=PICKED_COLOUR, test_callback=False, interaction_event="always",
            pass_widget=True)
        self._widgets = widgets if isinstance(widgets, list) else [widgets]
        for widget in self._widgets:
            widget.AddObserver(vtkCommand.StartInteractionEvent, self._on_press)
            widget.AddObserver(vtkCommand.EndInteractionEvent, self._on_release)

    def _clear(self):
        for actor in [*self._actors, self._proxy_actor]:
            if actor is not None:
                self.plotter.remove_actor(actor, render=False)
        self._actors = []
        self._proxy = self._proxy_ids = self._proxy_actor = None
        self._prepared = False
        if self._widgets:
            self.plotter.clear_sphere_widgets()
        self._widgets = []

    def reset_camera(self):
        """Go back to the starting camera (:func:`camera_for` of the control mesh)."""
        apply_camera(self.plotter.renderer, camera_for(self.editor.moved_control.bounds))

    # --- mouse -----------------------------------------------------------------------------

    def _on_press(self, widget, _event):
        self.prepare()
        self.editor.begin_drag(widget.WIDGET_INDEX)
        center = self._display(widget.GetCenter())
        self._grab = (center[2], center[:2] - self._mouse())
        self.event_milliseconds = []
        self._show_light(True)
        self.on_change("press")

    def _on_drag(self, _center, _index, widget):
        start = time.perf_counter()
        # The point goes where the mouse is, keeping where it was taken: vtkSphereWidget's own
        # translation runs ahead of the mouse under the remote view's events (by about 30%).
        depth, offset = self._grab
        center = self._world(*(self._mouse() + offset), depth)
        widget.SetCenter(*center)
        self.editor.drag_to(center)
        self.refresh(widgets=self.editor.falloff > 0)
        self.event_milliseconds.append(1e3 * (time.perf_counter() - start))
        self.on_change("drag")

    def _on_release(self, _widget, _event):
        self.editor.end_drag()
        self._show_light(False)
        self.refresh(widgets=False)
        self.on_change("release")

    def _show_light(self, light):
        """Show the scene light for the pictures of a drag, or all of it (the still picture).

        Mesa's software rasterizer spends most of a picture on the object's triangles and on
        anti-aliasing: while the mouse drags, the proxy stands for a big object and the
        pictures are not anti-aliased.
        """
        multi_samples, fxaa = (0, False) if light else self._anti_aliasing
        self.plotter.render_window.SetMultiSamples(multi_samples)
        self.plotter.renderer.SetUseFXAA(fxaa)
        if self._proxy_actor is not None:
            self._actors[0].SetVisibility(not light)
            self._proxy_actor.SetVisibility(light)

    @property
    def _light(self):
        return self._proxy_actor is not None and bool(self._proxy_actor.GetVisibility())

    def _mouse(self):
        return np.array(self.plotter.iren.interactor.GetEventPosition(), dtype=float)

    def _display(self, point):
        """Display coordinates (x, y, depth) of a world point."""
        renderer = self.plotter.renderer
        renderer.SetWorldPoint(*point, 1.0)
        renderer.WorldToDisplay()
        return np.array(renderer.GetDisplayPoint())

    def _world(self, x, y, depth):
        """The world point drawn at display (x, y) and ``depth``."""
        renderer = self.plotter.renderer
        renderer.SetDisplayPoint(x, y, depth)
        renderer.DisplayToWorld()
        world = np.array(renderer.GetWorldPoint())
        return world[:3] / world[3]

    # --- following the editor --------------------------------------------------------------

    def refresh(self, widgets=True):
        """Show the editor's current state: points, surface, colours, sphere positions.

        Parameters
        ----------
        widgets : bool, default: True
            Also move the spheres to the control points (after an undo or a falloff drag;
            the dragged sphere is where the mouse put it).
        """
        self._object.SetPoints(self.editor.output().GetPoints())
        if self._light:
            deformed = vtk_to_numpy(self._object.GetPoints().GetData())
            vtk_to_numpy(self._proxy.GetPoints().GetData())[:] = deformed[self._proxy_ids]
            self._proxy.GetPoints().Modified()
        # The local update moves the filter's points in place: tell the mappers.
        self._surface.ShallowCopy(self.editor.surface_output())
        self._surface.Modified()
        if self.colouring == "stretch":
            self._set_colours()
        self._object.Modified()
        if widgets:
            for widget, point in zip(self._widgets, self.editor.moved_control.points):
                widget.SetCenter(*point)

    def set_colouring(self, colouring):
        """Colour the object by ``colouring`` (see :meth:`CageEditor.colours`).

        Returns
        -------
        tuple of 2 floats or None
            The range of the values shown, None for no colouring.
        """
        self.colouring = colouring
        return self._set_colours()

    def _set_colours(self):
        values = self.editor.colours(self.colouring)
        mappers = [actor.mapper for actor in (self._actors[0], self._proxy_actor)
                   if actor is not None]
        for mapper in mappers:
            mapper.SetScalarVisibility(values is not None)
        if values is None:
            return None
        array = numpy_to_vtk(values, deep=True)
        array.SetName(COLOUR_ARRAY)
        self._object.GetPointData().AddArray(array)
        self._object.GetPointData().SetActiveScalars(COLOUR_ARRAY)
        if self._proxy is not None:
            self._proxy.point_data[COLOUR_ARRAY] = values[self._proxy_ids]
        low, high = float(values.min()), float(values.max())
        if self.colouring == "stretch":
            high = max(abs(low), abs(high), 1e-6)
            low = -high
        for mapper in mappers:
            mapper.SetScalarRange(low, high if high > low else low + 1.0)
        return low, high

    def set_visibility(self, surface=None, control=None):
        """Show or hide the subdivision surface and the control mesh (with its spheres)."""
        if surface is not None:
            self._actors[1].SetVisibility(bool(surface))
        if control is not None:
            self._actors[2].SetVisibility(bool(control))
            for widget in self._widgets:
                widget.SetEnabled(bool(control))
