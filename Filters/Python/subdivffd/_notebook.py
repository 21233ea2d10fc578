# SPDX-License-Identifier: BSD-3-Clause
"""The cage editor in a Jupyter notebook: ``mesh.ffd.edit(control)``.

The page of the app (:class:`subdivffd._app_ui.EditorPage`) is added to the trame server
pyvista runs inside the kernel for its own ``trame`` backend, and shown in the cell as an
iframe, as pyvista shows a plotter; the returned :class:`EditSession` holds the edited
control mesh and the deformed object while the widget is used.
"""

from pathlib import Path

import pyvista as pv

from ._editor import CageEditor


class EditSession:
    """A cage editor shown in a notebook cell, and what it edited so far.

    Returned by :func:`edit` (and ``mesh.ffd.edit``); a notebook shows it as the editor's
    page. Its attributes read the editor's state when asked, so after dragging in the cell,
    ``session.control`` and ``session.deformed`` are the edited control mesh and object.

    Parameters
    ----------
    editor : subdivffd.CageEditor
        The model.
    page : subdivffd._app_ui.EditorPage
        Its page on the kernel's trame server.
    url : str
        The address of the page.
    height : str
        The iframe's CSS height.

    Examples
    --------
    >>> import pyvista as pv
    >>> session = pv.Sphere().ffd.edit()  # doctest: +SKIP
    >>> session  # in a notebook: the editor  # doctest: +SKIP
    >>> session.control, session.deformed  # what was dragged  # doctest: +SKIP
    """

    def __init__(self, editor, page, url, height):
        self.editor, self.page, self.url, self.height = editor, page, url, height

    @property
    def control(self):
        """pyvista.PolyData: a copy of the edited control mesh."""
        return self.editor.control

    @property
    def deformed(self):
        """pyvista.DataSet: a copy of the deformed object."""
        return self.editor.deformed

    def result(self):
        """Return ``(control, deformed)``: the edited control mesh and the deformed object."""
        return self.control, self.deformed

    def refresh(self):
        """Show in the page what a script changed through :attr:`editor` (a move, an undo)."""
        self.page.show()

    def _repr_html_(self):
        return (f'<iframe src="{self.url}" class="pyvista subdivffd-editor" '
                f'style="width: 100%; height: {self.height}; border: 1px solid #ddd;" '
                'scrolling="no"></iframe>')

    def __repr__(self):
        return f"EditSession({self.editor!r}, url={self.url!r})"


def _kernel_server():
    """pyvista's trame server of this kernel, started when it is not running yet."""
    from pyvista.trame.jupyter import elegantly_launch
    from pyvista.trame.views import get_server

    server = get_server(name=pv.global_theme.trame.jupyter_server_name)
    if not server.running:
        elegantly_launch(server)
    return server


def edit(obj, control=None, *, scheme="catmull-clark", level=3, limit=False,
         binding="volume", root=None, rendering="server", height="640px",
         window_size=(900, 640)):
    """Edit ``obj``'s control mesh in a notebook cell: drag control points, see it follow.

    The editor of ``python -m subdivffd.app`` in the cell, through pyvista's trame backend
    (the server pyvista starts in the kernel): server-side rendering by default, so it needs
    what pyvista's ``server`` mode needs (a display or a virtual frame buffer for VTK).

    Parameters
    ----------
    obj : pyvista.DataSet
        The object to deform.
    control : pyvista.PolyData, optional
        The control mesh; by default a box around the object.
    scheme, level, limit, binding
        The binding's settings, see :class:`subdivffd.CageEditor` (the page changes them).
    root : str or pathlib.Path, optional
        The folder the page's load and save file names are relative to (default: the
        kernel's working folder).
    rendering : str, default: "server"
        ``"server"``, ``"local"`` (vtk.js, view only) or ``"both"``.
    height : str, default: "640px"
        The height of the cell's iframe.
    window_size : tuple of 2 ints, default: (900, 640)
        The render window's first size (the view then follows the cell's size).

    Returns
    -------
    EditSession
        Shown by the notebook as the editor; ``.control`` and ``.deformed`` give the edited
        control mesh and object at any time, ``.editor`` the :class:`subdivffd.CageEditor`
        for scripted edits (``session.editor.move(index, displacement)``, then
        ``session.refresh()``).

    Examples
    --------
    In a notebook cell:

    >>> import pyvista as pv
    >>> session = pv.Sphere().ffd.edit()  # doctest: +SKIP
    >>> session  # doctest: +SKIP
    """
    from ._app_ui import EditorPage
    from ._scene import EditorScene
    from pyvista.trame.jupyter import build_url

    editor = CageEditor(obj, control, scheme=scheme, level=level, limit=limit, binding=binding)
    server = _kernel_server()
    plotter = pv.Plotter(off_screen=True, window_size=list(window_size))
    scene = EditorScene(plotter, editor)
    page = EditorPage(server, scene, Path.cwd() if root is None else Path(root),
                      rendering=rendering, title="SubdivisionFFD")
    return EditSession(editor, page, build_url(server, ui=page.ui_name), height)
