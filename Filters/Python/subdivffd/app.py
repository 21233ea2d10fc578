# SPDX-License-Identifier: BSD-3-Clause
"""Edit a control mesh in the browser: ``python -m subdivffd.app OBJECT [--control CAGE]``.

A trame application: the object (any file pyvista reads: ``.vtp``, ``.vtu``, ``.stl``,
``.obj``, ``.ply``, ...), its control mesh (``--control CAGE``; by default a box around it,
:func:`subdivffd.primitive_control_mesh`, or ``--control auto`` for the automatic control mesh
of a build with CGAL) and the subdivision surface, rendered on the server by VTK and shown in
the browser. Drag a red control point and the object follows (the local update of
vtkFFDControlSurface and vtkFFDDeform); a falloff radius moves its neighbours too; undo, redo,
scheme, level, Limit, binding mode, colour by the influence of the picked point or by edge
stretch, load another object and save the deformed object and the edited control mesh, by
names relative to the folder the app was started in (nothing outside it is read or written).

It listens on 127.0.0.1 (``--host`` to change) and prints ``serving http://HOST:PORT/`` once
it serves. VTK renders through X: without a display the app runs itself under ``xvfb-run``.
"""

import argparse
import os
import shutil
import sys
from pathlib import Path

from ._ffd import BINDINGS, SCHEMES
from ._mesh_io import MeshFileError, read_control, read_object

#: The trame server's name for the app.
SERVER_NAME = "subdivffd-app"


def parse_arguments(argv=None):
    """Return the command-line arguments of the app."""
    from ._app_ui import RENDERINGS

    parser = argparse.ArgumentParser(prog="python -m subdivffd.app",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("object", help="the mesh file to deform")
    parser.add_argument("--control", metavar="CAGE",
                        help="the control mesh file; 'auto' for the automatic control mesh "
                             "(CGAL); default: a box around the object")
    parser.add_argument("--scheme", default="catmull-clark", choices=SCHEMES)
    parser.add_argument("--level", type=int, default=3)
    parser.add_argument("--limit", action="store_true", help="bind to the exact limit surface")
    parser.add_argument("--binding", default="volume", choices=BINDINGS)
    parser.add_argument("--host", default="127.0.0.1", help="address to listen on")
    parser.add_argument("--port", type=int, default=8080, help="port (0: any free port)")
    parser.add_argument("--rendering", default="server", choices=sorted(RENDERINGS),
                        help="server: VTK renders, the mouse drags control points (default); "
                             "local: vtk.js renders in the browser (view only); both: a switch")
    # The page gives the view its own size and shows no picture of another: the first size
    # only makes the pictures before that (the first render, the view's first) cost less.
    parser.add_argument("--size", type=int, nargs=2, default=(300, 300), metavar=("W", "H"),
                        help="the render window's size until the page sets it, in pixels")
    return parser.parse_args(argv)


def _rerun_under_xvfb():
    """Without an X display, run this command again under xvfb-run (once)."""
    if os.environ.get("DISPLAY") or os.environ.get("SUBDIVFFD_NO_XVFB"):
        return
    xvfb_run = shutil.which("xvfb-run")
    if xvfb_run is None:
        sys.exit("no X display and no xvfb-run: VTK needs one of them to render")
    os.environ["SUBDIVFFD_NO_XVFB"] = "1"
    os.execv(xvfb_run, [xvfb_run, "-a", "-s", "-screen 0 1920x1080x24 -noreset", sys.executable,
                        "-m", "subdivffd.app", *sys.argv[1:]])


def load_control(argument, obj):
    """Return the control mesh ``--control`` names: a file, ``auto`` or None (a box)."""
    if argument is None:
        return None
    if argument == "auto":
        from . import auto_control_mesh

        return auto_control_mesh(obj)
    return read_control(argument)


def build(arguments, root):
    """Return the trame server with the editor page of ``arguments``, not started yet."""
    import pyvista as pv
    from trame.app import get_server

    from ._app_ui import EditorPage
    from ._editor import CageEditor
    from ._scene import EditorScene

    obj = read_object(arguments.object)
    # Bound after the page's first picture of the object at rest (EditorPage): the binding
    # of a big object takes seconds, which the first picture does not need.
    editor = CageEditor(obj, load_control(arguments.control, obj), scheme=arguments.scheme,
                        level=arguments.level, limit=arguments.limit,
                        binding=arguments.binding, bind=False)
    server = get_server(SERVER_NAME, client_type="vue3")
    plotter = pv.Plotter(off_screen=True, window_size=list(arguments.size))
    # FXAA, one pass over the picture, instead of pyvista's 8 samples a pixel, which made
    # each picture of a big object 2-3 times as slow with Mesa's software rasterizer.
    plotter.enable_anti_aliasing("fxaa")
    scene = EditorScene(plotter, editor)
    # The first render builds the OpenGL context and its shaders (seconds with Mesa's
    # software renderer): done now, while the browser starts, not while the first page waits
    # for its picture. The render window's own Render: Plotter.render waits for a show().
    plotter.render_window.Render()
    EditorPage(server, scene, root, rendering=arguments.rendering, ui_name="main",
               title=f"SubdivisionFFD: {Path(arguments.object).name}")
    return server


def main(argv=None):
    """Run the app until it is stopped (Ctrl+C)."""
    # Before trame and its widgets are imported (a second or more): not twice.
    _rerun_under_xvfb()
    arguments = parse_arguments(argv)
    try:
        server = build(arguments, Path.cwd())
    except (MeshFileError, ValueError, RuntimeError) as error:
        sys.exit(f"subdivffd.app: {error}")

    def announce(**_):
        print(f"serving http://{arguments.host}:{server.port}/", flush=True)

    server.controller.on_server_ready.add(announce)
    # timeout=0: serve until stopped, not only 300 s after the last page closed (wslink's).
    server.start(host=arguments.host, port=arguments.port, open_browser=False,
                 show_connection_info=False, disable_logging=True, timeout=0)


if __name__ == "__main__":
    main()
