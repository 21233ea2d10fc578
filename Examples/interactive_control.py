# SPDX-License-Identifier: BSD-3-Clause
"""Drag the control points of a subdivision-surface FFD with the mouse, in pyvista.

A quad box around the object (pyvista's airplane, or any mesh pyvista reads) is the control
mesh; the object is bound once to its Catmull-Clark surface (a kept ``subdivffd.Binding``).
Every control vertex gets a sphere widget (``Plotter.add_sphere_widget``): drag one and, when
you let go, the callback moves that control vertex and re-runs the binding's two filters (the
surface and the deformation; nothing is bound again), and the object and the control mesh's
wireframe follow. Each drag event prints the time the filters took and how many object points
they placed: moving one control vertex re-evaluates only the surface around it and places only
the points anchored there (a local update), so a drag costs the points it moves, not the whole
object. ``--subdivide N`` splits every triangle of the object into 4 at its edge midpoints, N
times, for a large object: 5 times turns the airplane's 1,335 points into about 1.3 million.
Press ``q`` to quit.

With ``--screenshot out.png`` nothing waits for the mouse: the script moves a few control
vertices itself (lifts the box's two x ends, which bend the wings up, and pulls the centre of
its front face forward, which stretches the nose) by calling the same callback,
writes the picture and exits; it prints how far the object moved. The tests run it that way.

Run from the repository root, after ``Scripts/setup.sh``::

    .venv/bin/python Examples/interactive_control.py
    .venv/bin/python Examples/interactive_control.py --screenshot Examples/output/interactive.png
    .venv/bin/python Examples/interactive_control.py --subdivide 5 --screenshot big.png

The interactive mode needs a display; ``--screenshot`` re-runs itself under ``xvfb-run`` when
there is none.
"""

import argparse
import os
import shutil
import sys
import time

import numpy as np
import pyvista as pv
from pyvista import examples
from vtkmodules.vtkCommonCore import vtkCommand

import subdivffd


def parse_arguments():
    """Return the command-line arguments."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", nargs="?", help="mesh file to edit (default: pyvista's airplane)")
    parser.add_argument("--screenshot", type=os.path.abspath, default=None, metavar="PNG",
                        help="move a few control points by program, write this picture, exit")
    parser.add_argument("--scheme", default="catmull-clark", help="subdivision scheme")
    parser.add_argument("--level", type=int, default=3, help="subdivision level")
    parser.add_argument("--divisions", type=int, default=2,
                        help="control faces per box edge (default 2: 26 control points)")
    parser.add_argument("--subdivide", type=int, default=0, metavar="N",
                        help="split the object's triangles into 4, N times (5: about 1.3M "
                             "points from the airplane)")
    return parser.parse_args()


def rerun_under_xvfb_without_display(arguments):
    """In --screenshot mode without an X display, re-run this script under xvfb-run."""
    if os.environ.get("DISPLAY") or os.environ.get("FFD_NO_XVFB"):
        return
    xvfb_run = shutil.which("xvfb-run")
    if arguments.screenshot is None or xvfb_run is None:
        sys.exit("no X display: run under `xvfb-run -a` with --screenshot, or on a desktop")
    os.environ["FFD_NO_XVFB"] = "1"  # never loop
    os.execv(xvfb_run, [xvfb_run, "-a", "-s", "-screen 0 1024x768x24", sys.executable,
                        *sys.argv])


def load_object(path, subdivide):
    """Read ``path`` with pyvista (pyvista's airplane when no path is given), then split its
    triangles ``subdivide`` times."""
    mesh = examples.load_airplane() if path is None else pv.read(path)
    if isinstance(mesh, pv.MultiBlock):
        mesh = mesh.combine()
    return split_triangles(mesh.extract_surface().triangulate(), subdivide) if subdivide else mesh


def split_triangles(mesh, times):
    """``mesh`` with each triangle split into 4 at its edge midpoints, ``times`` times: the same
    shape with about 4 times the points each time (any triangles, manifold or not)."""
    points = np.asarray(mesh.points, dtype=float)
    faces = np.asarray(mesh.faces).reshape(-1, 4)[:, 1:]
    for _ in range(times):
        edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]),
                        axis=1)
        keys, first, index = np.unique(edges[:, 0] * len(points) + edges[:, 1],
                                       return_index=True, return_inverse=True)
        ends = edges[first]
        middle = (len(points) + index).reshape(3, -1)  # per face: edges 01, 12, 20
        points = np.vstack([points, 0.5 * (points[ends[:, 0]] + points[ends[:, 1]])])
        a, b, c = faces.T
        ab, bc, ca = middle
        faces = np.concatenate([np.stack(corners, axis=1) for corners in
                                ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))])
    return pv.PolyData.from_regular_faces(points, faces)


def box_control_mesh(mesh, divisions):
    """A closed quad box around ``mesh``, padded by a tenth of its largest size."""
    bounds = np.array(mesh.bounds).reshape(3, 2)
    padding = 0.1 * np.max(bounds[:, 1] - bounds[:, 0])
    return pv.Box((bounds + [-padding, padding]).ravel(), level=divisions - 1, quads=True).clean()


class ControlEditor:
    """The scene and the callback: a kept binding, the moved control mesh and its filters.

    Parameters
    ----------
    mesh : pyvista.DataSet
        The object.
    control : pyvista.PolyData
        The control mesh at rest.
    scheme, level
        The subdivision scheme and level of the binding.
    """

    def __init__(self, mesh, control, scheme, level):
        # The paper's nearest rule: its local updates re-place only the points a drag moves.
        self.binding = subdivffd.bind(mesh, control, scheme, level, binding="nearest")
        self.n_points = mesh.n_points
        # The moved control mesh, edited in place: its surface filter and the deform filter
        # re-run on each drag, and the deform filter's output is what the plotter shows.
        self.moved = control.copy()
        self.binding.surface_filter.SetInputData(self.moved)
        self.deform = self.binding.deform_filter
        self.deform.Update()
        self.drag_events = []  # (control vertex, filter milliseconds, points placed)
        self.widgets = []
        self.object_actor = None  # the deformed object in the plotter, once shown

    def move_control_point(self, center, index):
        """The sphere widget callback: control vertex ``index`` moves to ``center``."""
        self.moved.points[index] = center  # marks the control mesh modified
        start = time.perf_counter()
        self.deform.Update()  # the surface of the moved control mesh, then the deformation
        milliseconds = 1e3 * (time.perf_counter() - start)
        placed = self.deform.GetNumberOfPlacedPoints()
        self.drag_events.append((index, milliseconds, placed))
        print(f"drag event {len(self.drag_events)}: control vertex {index}, filters "
              f"{milliseconds:.2f} ms, {placed} of {self.n_points} points placed", flush=True)

    def deformed(self):
        """pyvista mesh: a copy of the deformed object as it is now."""
        return pv.wrap(self.deform.GetOutputDataObject(0)).copy(deep=True)

    def add_to(self, plotter, radius):
        """Show the object, the control wireframe and one sphere widget per control vertex."""
        # Smooth shading computes normals on every change: worth it for small objects only.
        self.object_actor = plotter.add_mesh(self.deform, color="lightsteelblue",
                                             smooth_shading=self.n_points < 200_000)
        plotter.add_mesh(self.moved, style="wireframe", color="black", line_width=1.5)
        widgets = plotter.add_sphere_widget(
            self.move_control_point, center=self.moved.points.copy(), radius=radius,
            color="crimson", selected_color="gold", test_callback=False,
        )
        self.widgets = widgets if isinstance(widgets, list) else [widgets]

    def drag(self, index, center):
        """Move widget ``index`` to ``center`` and release it, as the mouse would.

        The widget fires the event a mouse release fires (``EndInteractionEvent``), so the
        callback runs through pyvista's own observer, with the arguments a drag gives it.
        """
        self.widgets[index].SetCenter(center)
        self.widgets[index].InvokeEvent(vtkCommand.EndInteractionEvent)


def scripted_edit(editor, control):
    """Drag control vertices by program: lift both x ends (the wing tips), pull the front out.

    Returns the ids of the moved control vertices.
    """
    points = control.points
    low, high = points.min(axis=0), points.max(axis=0)
    size = high - low
    x_ends = np.abs(points[:, 0] - 0.5 * (low[0] + high[0])) > 0.49 * size[0]
    moves = {int(index): points[index] + [0.0, 0.0, 0.5 * size[2]]
             for index in np.flatnonzero(x_ends)}
    front_center = [0.5 * (low[0] + high[0]), low[1], 0.5 * (low[2] + high[2])]
    front = int(np.argmin(np.linalg.norm(points - front_center, axis=1)))
    moves[front] = points[front] + [0.0, -0.3 * size[1], 0.0]
    for index, center in moves.items():
        editor.drag(index, center)
    return sorted(moves)


def main():
    """Bind, show, and either wait for the mouse or edit by program and save a picture."""
    arguments = parse_arguments()
    rerun_under_xvfb_without_display(arguments)
    mesh = load_object(arguments.mesh, arguments.subdivide)
    control = box_control_mesh(mesh, arguments.divisions)
    editor = ControlEditor(mesh, control, arguments.scheme, arguments.level)

    plotter = pv.Plotter(window_size=(1000, 800), title="SubdivisionFFD: drag a red sphere")
    editor.add_to(plotter, radius=0.012 * control.length)
    plotter.add_text("drag a red control point, release to deform", font_size=12)
    center = np.array(control.center)
    plotter.camera_position = [tuple(center + [0.4, -1.3, 0.6]), tuple(center), (0, 0, 1)]
    plotter.reset_camera()

    if arguments.screenshot is None:
        plotter.show()
        return
    moved_ids = scripted_edit(editor, control)
    distance = np.linalg.norm(editor.deformed().points - mesh.points, axis=1)
    os.makedirs(os.path.dirname(arguments.screenshot), exist_ok=True)
    plotter.show(interactive=False, auto_close=False)
    plotter.screenshot(arguments.screenshot)
    # Closing switches every sphere widget off, and each renders the scene: without the object,
    # those renders take no time.
    plotter.remove_actor(editor.object_actor, render=False)
    plotter.close()
    print(f"object:          {mesh.n_points} points; control mesh {control.n_points} points")
    print(f"moved control points {moved_ids}")
    print(f"the object moved by up to {distance.max() / mesh.length:.4f} of its diagonal, "
          f"{int((distance > 1e-9 * mesh.length).sum())} of {mesh.n_points} points moved")
    times = [milliseconds for _, milliseconds, _ in editor.drag_events]
    placed = [count for _, _, count in editor.drag_events]
    print(f"filters per drag event: median {np.median(times):.2f} ms, "
          f"{int(np.median(placed))} of {mesh.n_points} points placed (median)")
    print(f"wrote {arguments.screenshot}")


if __name__ == "__main__":
    main()
