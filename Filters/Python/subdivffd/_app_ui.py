# SPDX-License-Identifier: BSD-3-Clause
"""The trame page of the cage editor: a view of an :class:`EditorScene` and its controls.

One :class:`EditorPage` serves the app (``python -m subdivffd.app``) and each
``mesh.ffd.edit()`` of a notebook; its state names carry a prefix of their own, so several
editors can share one trame server (the one pyvista starts in a Jupyter kernel).
"""

import asyncio
import itertools

import numpy as np
from vtkmodules.vtkCommonCore import vtkCommand

from trame.ui.vuetify3 import SinglePageWithDrawerLayout
from trame.widgets import html
from trame.widgets import vuetify3 as v3
from pyvista.trame.ui import get_viewer, plotter_ui

from ._editor import COLOURINGS, CageEditor
from ._ffd import BINDINGS, SCHEMES
from ._mesh_io import MeshFileError, read_control, read_object
from ._paths import UnsafePathError, resolve_inside

#: Rendering choices: pyvista's trame view modes.
RENDERINGS = {"server": "server", "local": "client", "both": "trame"}
#: Seconds the view stays still after its first pictures before an unbound editor is bound.
BIND_WHEN_STILL = 0.5
_PAGES = itertools.count(1)


class EditorPage:
    """The controls, the view and their state on a trame server, for one scene.

    Parameters
    ----------
    server : trame_server.core.Server
        The trame server.
    scene : subdivffd._scene.EditorScene
        What the view shows; the page edits its editor.
    root : pathlib.Path
        The folder file names typed in the page are relative to; nothing outside it is read
        or written (:func:`subdivffd._paths.resolve_inside`).
    rendering : str, default: "server"
        ``"server"`` (images rendered by VTK on the server, the mouse drags control points),
        ``"local"`` (vtk.js in the browser: turn the camera, no dragging) or ``"both"`` (a
        switch between the two).
    title : str, default: "SubdivisionFFD"
        The page's title.
    ui_name : str, optional
        The layout's template name: ``"main"`` for the page at the server's root, by default
        a name of its own (``?ui=<name>`` in the address).

    An editor made with ``bind=False`` is shown at rest, and bound (with the scene's drag
    proxy, :meth:`subdivffd._scene.EditorScene.prepare`) once the view has shown its first
    pictures and been still for :data:`BIND_WHEN_STILL` seconds: the binding holds the server
    for its seconds, after the first picture rather than before it. A press on a control
    point before then binds at once.
    """

    def __init__(self, server, scene, root, rendering="server", title="SubdivisionFFD",
                 ui_name=None):
        if rendering not in RENDERINGS:
            raise ValueError(f"rendering must be one of {', '.join(RENDERINGS)}, not "
                             f"{rendering!r}")
        self.server, self.scene, self.root = server, scene, root
        self.state = server.state
        self.prefix = f"ffd{next(_PAGES)}_"
        self.ui_name = ui_name or self.prefix + "page"
        self.title = title
        self.view = None
        scene.on_change = self._on_mouse
        self._initial_state()
        self._watch()
        self.layout = self._build(RENDERINGS[rendering])
        if not scene.editor.is_bound:
            self._bind_when_still()

    def name(self, key):
        """Return the state name of ``key`` on this page."""
        return self.prefix + key

    # --- state -------------------------------------------------------------------------------

    def _initial_state(self):
        editor = self.scene.editor
        settings = editor.settings
        values = {
            "scheme": settings["scheme"], "level": settings["level"],
            "limit": settings["limit"], "binding": settings["binding"],
            "falloff": editor.falloff, "falloff_max": round(0.5 * editor.rest_control.length, 6),
            "colouring": "none", "colour_range": "", "picked": -1,
            "show_surface": True, "show_control": True,
            "load_object": "", "load_control": "", "save_object": "deformed.vtp",
            "save_control": "control.vtp", "error": "", "message": "", "status": "",
            "can_undo": False, "can_redo": False,
        }
        for key, value in values.items():
            self.state[self.name(key)] = value
        self._sync()

    def _sync(self):
        """Copy the editor's undo state, pick and timing into the page's state."""
        editor = self.scene.editor
        self.state[self.name("can_undo")] = editor.can_undo
        self.state[self.name("can_redo")] = editor.can_redo
        self.state[self.name("picked")] = -1 if editor.picked is None else editor.picked
        status = (f"{editor.rest_object.n_points:,} object points, "
                  f"{editor.rest_control.n_points} control points; ")
        if editor.is_bound:
            placed = editor.binding.deform_filter.GetNumberOfPlacedPoints()
            status += (f"last update {editor.update_milliseconds:.2f} ms, {placed:,} points "
                       "placed")
        else:
            status += "binding the object after the first picture (a drag waits for it)"
        events = self.scene.event_milliseconds
        # The last drag's times per event, for Testing/App/app_latency.py to read.
        self.state[self.name("drag_ms")] = [round(ms, 4) for ms in events]
        self.state[self.name("filter_ms")] = [round(ms, 4) for ms in editor.drag_milliseconds]
        if events:
            status += (f"; last drag: {len(events)} events, server median "
                       f"{np.median(events):.2f} ms, max {max(events):.2f} ms (filters median "
                       f"{np.median(editor.drag_milliseconds):.2f} ms)")
        self.state[self.name("status")] = status

    def _watch(self):
        change = self.state.change
        change(*(self.name(key) for key in ("scheme", "level", "limit", "binding")))(
            self._on_settings)
        change(self.name("falloff"))(self._on_falloff)
        change(self.name("colouring"))(self._on_colouring)
        change(self.name("picked"))(self._on_picked)
        change(self.name("show_surface"), self.name("show_control"))(self._on_visibility)

    def _bind_when_still(self):
        """Prepare the scene once no picture was rendered for :data:`BIND_WHEN_STILL` s."""
        window = self.scene.plotter.render_window
        timer = None

        def rendered(*_):
            nonlocal timer
            if timer is not None:
                timer.cancel()
            timer = asyncio.get_running_loop().call_later(BIND_WHEN_STILL, still)

        def still():
            window.RemoveObserver(tag)
            with self.state:
                try:
                    self.scene.prepare()
                except (ValueError, RuntimeError) as error:  # what the filters refuse
                    self._report(error)
                self._sync()

        tag = window.AddObserver(vtkCommand.EndEvent, rendered)

    def _report(self, error=None, message=""):
        self.state[self.name("error")] = "" if error is None else str(error)
        self.state[self.name("message")] = message

    def show(self, widgets=True):
        """Show the editor's state in the view and the page (after an edit by a script).

        Parameters
        ----------
        widgets : bool, default: True
            Also move the spheres to the control points.
        """
        with self.state:
            self.scene.refresh(widgets=widgets)
            self._recolour()
            self._sync()
        self.view.update()

    def _recolour(self):
        shown = self.scene.set_colouring(self.state[self.name("colouring")])
        self.state[self.name("colour_range")] = (
            "" if shown is None else f"from {shown[0]:.3g} to {shown[1]:.3g}")

    # --- handlers ----------------------------------------------------------------------------

    def _on_mouse(self, event):
        with self.state:
            if event == "press" and self.state[self.name("colouring")] == "influence":
                self._recolour()
            if event != "drag":
                self._sync()

    def _on_settings(self, **_):
        editor = self.scene.editor
        changes = {key: self.state[self.name(key)] for key in ("scheme", "level", "limit",
                                                               "binding")}
        if changes == editor.settings:
            return
        try:
            editor.configure(**changes)
        except (ValueError, RuntimeError) as error:
            for key, value in editor.settings.items():
                self.state[self.name(key)] = value
            self._report(error)
            return
        self._report(message="bound again: " + ", ".join(f"{k} {v}" for k, v in changes.items()))
        self.show()

    def _on_falloff(self, **_):
        self.scene.editor.falloff = max(0.0, float(self.state[self.name("falloff")] or 0.0))

    def _on_colouring(self, **_):
        self._recolour()
        self.view.update()

    def _on_picked(self, **_):
        picked = self.state[self.name("picked")]
        editor = self.scene.editor
        if picked is None or int(picked) < 0 or editor.picked == int(picked):
            return
        try:
            editor.pick(int(picked))
        except (TypeError, ValueError) as error:
            self._report(error)
            return
        self._recolour()
        self.view.update()

    def _on_visibility(self, **_):
        self.scene.set_visibility(surface=self.state[self.name("show_surface")],
                                  control=self.state[self.name("show_control")])
        self.view.update()

    def undo(self):
        """Undo the last edit and show it."""
        self.scene.editor.undo()
        self.show()

    def redo(self):
        """Redo the last undone edit and show it."""
        self.scene.editor.redo()
        self.show()

    def reset(self):
        """Put the control mesh back at rest (undoable) and show it."""
        self.scene.editor.reset()
        self.show()

    def reset_camera(self):
        """Back to the starting camera."""
        self.scene.reset_camera()
        self.view.update()

    def load(self):
        """Read the object (and control mesh) named in the page and edit them instead."""
        object_name = self.state[self.name("load_object")]
        control_name = self.state[self.name("load_control")]
        try:
            obj = read_object(resolve_inside(self.root, object_name))
            control = (read_control(resolve_inside(self.root, control_name))
                       if str(control_name or "").strip() else None)
            editor = CageEditor(obj, control, **self.scene.editor.settings)
        except (UnsafePathError, MeshFileError, ValueError, RuntimeError, TypeError) as error:
            self._report(error)
            return
        editor.falloff = self.scene.editor.falloff
        self.scene.set_editor(editor)
        self.state[self.name("falloff_max")] = round(0.5 * editor.rest_control.length, 6)
        self._report(message=f"loaded {object_name}")
        self.show(widgets=False)

    def save(self):
        """Write the deformed object and the edited control mesh under the names in the page."""
        names = [self.state[self.name(key)] for key in ("save_object", "save_control")]
        try:
            paths = [resolve_inside(self.root, name) for name in names]
            for path in paths:
                path.parent.mkdir(parents=True, exist_ok=True)
            self.scene.editor.save(*paths)
        except (UnsafePathError, OSError, ValueError, TypeError) as error:
            self._report(error)
            return
        self._report(message="saved " + " and ".join(names))

    # --- layout ------------------------------------------------------------------------------

    def _build(self, mode):
        with SinglePageWithDrawerLayout(self.server, template_name=self.ui_name) as layout:
            layout.title.set_text(self.title)
            with layout.toolbar:
                v3.VSpacer()
                self._button("mdi-undo", "Undo", self.undo, f"!{self.name('can_undo')}", "undo")
                self._button("mdi-redo", "Redo", self.redo, f"!{self.name('can_redo')}", "redo")
                self._button("mdi-restore", "Control mesh at rest", self.reset, "false", "reset")
                self._button("mdi-crop-free", "Reset the camera", self.reset_camera, "false",
                             "camera")
            with layout.drawer:
                self._controls(mode)
            with layout.content:
                # A stacking context of its own: the view's image lies at z-index -1 under
                # its canvas, and would otherwise go under the page's background.
                with v3.VContainer(fluid=True, classes="pa-0 fill-height",
                                   style="position: relative; z-index: 0"):
                    # While the mouse drags, pictures at half the size: a quarter of the
                    # pixels for VTK to render and encode; the still picture after is full.
                    self.view = plotter_ui(self.scene.plotter, mode=mode, add_menu=False,
                                           server=self.server, interactive_ratio=0.5)
        if mode == "trame":
            viewer = get_viewer(self.scene.plotter, server=self.server)
            self.state.change(viewer.SERVER_RENDERING)(viewer.on_rendering_mode_change)
        return layout

    def _button(self, icon, tooltip, action, disabled, key):
        v3.VBtn(icon=icon, click=action, disabled=(disabled,), title=tooltip,
                classes=f"ffd-{key}")

    def _controls(self, mode):
        n = self.name
        with v3.VContainer(classes="pa-3"):
            v3.VAlert(v_show=(n("error"),), text=(n("error"),), type="error", density="compact",
                      classes="mb-2 ffd-error", closable=False)
            html.Div(f"{{{{ {n('message')} }}}}", classes="text-caption mb-2 ffd-message")
            v3.VSelect(label="Scheme", v_model=(n("scheme"),), items=(list(SCHEMES),),
                       density="compact", classes="ffd-scheme")
            v3.VSlider(label="Level", v_model=(n("level"),), min=1, max=5, step=1,
                       thumb_label=True, density="compact", classes="ffd-level")
            v3.VSwitch(label="Limit surface", v_model=(n("limit"),), density="compact",
                       color="primary", classes="ffd-limit")
            v3.VSelect(label="Binding", v_model=(n("binding"),), items=(list(BINDINGS),),
                       density="compact", classes="ffd-binding")
            v3.VDivider(classes="my-2")
            v3.VTextField(label="Picked control point", v_model_number=(n("picked"),),
                          type="number", density="compact", classes="ffd-picked")
            v3.VSlider(label="Falloff", v_model=(n("falloff"),), min=0, max=(n("falloff_max"),),
                       step=0.001, thumb_label=True, density="compact", classes="ffd-falloff")
            v3.VSelect(label="Colour by", v_model=(n("colouring"),), items=(list(COLOURINGS),),
                       density="compact", classes="ffd-colouring")
            html.Div(f"{{{{ {n('colour_range')} }}}}", classes="text-caption mb-2")
            v3.VCheckbox(label="Subdivision surface", v_model=(n("show_surface"),),
                         density="compact", hide_details=True)
            v3.VCheckbox(label="Control mesh", v_model=(n("show_control"),),
                         density="compact", hide_details=True)
            if mode == "trame":
                viewer = get_viewer(self.scene.plotter, server=self.server)
                v3.VSwitch(label="Render on the server", v_model=(viewer.SERVER_RENDERING,),
                           density="compact", color="primary")
            v3.VDivider(classes="my-2")
            self._file_controls()
            html.Div(f"{{{{ {n('status')} }}}}", classes="text-caption mt-2 ffd-status")

    def _file_controls(self):
        n = self.name
        v3.VTextField(label="Object file", v_model=(n("load_object"),), density="compact",
                      hide_details=True, classes="mb-1 ffd-load-object")
        v3.VTextField(label="Control mesh file (empty: a box)", v_model=(n("load_control"),),
                      density="compact", hide_details=True, classes="mb-1 ffd-load-control")
        v3.VBtn("Load", click=self.load, block=True, classes="mb-3 ffd-load")
        v3.VTextField(label="Save the deformed object as", v_model=(n("save_object"),),
                      density="compact", hide_details=True, classes="mb-1 ffd-save-object")
        v3.VTextField(label="Save the control mesh as", v_model=(n("save_control"),),
                      density="compact", hide_details=True, classes="mb-1 ffd-save-control")
        v3.VBtn("Save", click=self.save, block=True, classes="ffd-save")
