# SPDX-License-Identifier: BSD-3-Clause
"""Bend the wings of an airplane with a subdivision-surface free-form deformation.

A box control mesh (quads, a few faces per edge) is put around the object, the object is bound
to the box's subdivision surface, and the control points are lifted as a quadratic function of
their x coordinate, so the wing tips (the ends along x) bend up smoothly. The script writes three
pictures: the object and control mesh at rest, bent, and both side by side, and prints the
sizes and the bind and deform times. With ``--show`` it then opens the side-by-side view in a
window.

Run from the repository root, after ``Scripts/setup.sh``::

    .venv/bin/python Examples/bend_airplane.py
    .venv/bin/python Examples/bend_airplane.py ../shared/data/spot.obj --scheme loop --level 2

Any mesh pyvista can read works in place of pyvista's airplane. Without an X display the script
re-runs itself under ``xvfb-run`` and renders off screen. The pictures go to ``Examples/output/``
unless ``--output-dir`` says otherwise.
"""

import argparse
import os
import shutil
import sys
import time
from pathlib import Path

import numpy as np
import pyvista as pv
from pyvista import examples

import subdivffd

DEFAULT_OUTPUT_DIR = Path(__file__).resolve().parent / "output"


def parse_arguments():
    """Return the command-line arguments."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", nargs="?", help="mesh file to bend (default: pyvista's airplane)")
    parser.add_argument("--scheme", default="catmull-clark", help="subdivision scheme")
    parser.add_argument("--level", type=int, default=3, help="subdivision level")
    parser.add_argument("--divisions", type=int, default=4, help="control faces per box edge")
    parser.add_argument(
        "--amount", type=float, default=0.2, help="lift of the x ends, as a fraction of the x size"
    )
    parser.add_argument(
        "--output-dir", type=Path, default=DEFAULT_OUTPUT_DIR, help="where the PNGs go"
    )
    parser.add_argument("--off-screen", action="store_true", help="never open a window")
    parser.add_argument(
        "--show", action="store_true", help="also show the side-by-side view in a window"
    )
    return parser.parse_args()


def rerun_under_xvfb_without_display():
    """Re-run this script off screen under xvfb-run when there is no X display.

    VTK's X11 render window needs a display even to render off screen.
    """
    if os.environ.get("DISPLAY"):
        return
    xvfb_run = shutil.which("xvfb-run")
    if xvfb_run is None:
        print("no DISPLAY and no xvfb-run: rendering will probably fail", file=sys.stderr)
        return
    command = [sys.executable, *sys.argv]
    if "--off-screen" not in command:
        command.append("--off-screen")
    os.execv(xvfb_run, [xvfb_run, "-a", "-s", "-screen 0 1024x768x24", *command])


def load_object(path):
    """Read ``path`` with pyvista, or load pyvista's airplane when no path is given."""
    if path is None:
        return examples.load_airplane()
    mesh = pv.read(path)
    return mesh.combine() if isinstance(mesh, pv.MultiBlock) else mesh


def box_control_mesh(mesh, divisions):
    """A closed quad box around ``mesh``, padded by a tenth of its largest size."""
    bounds = np.array(mesh.bounds).reshape(3, 2)
    padding = 0.1 * np.max(bounds[:, 1] - bounds[:, 0])
    padded = bounds + [-padding, padding]
    return pv.Box(padded.ravel(), level=divisions - 1, quads=True).clean()


def bend_upwards(points, amount):
    """Lift points by ``amount`` times the x size, times the square of their normalized x."""
    x_min, x_max = points[:, 0].min(), points[:, 0].max()
    center, half_size = 0.5 * (x_min + x_max), 0.5 * (x_max - x_min)
    bent = points.copy()
    bent[:, 2] += amount * (x_max - x_min) * ((points[:, 0] - center) / half_size) ** 2
    return bent


def timed(function, *args):
    """Return ``function(*args)`` and the time it took, in milliseconds."""
    start = time.perf_counter()
    result = function(*args)
    return result, 1000.0 * (time.perf_counter() - start)


def add_scene(plotter, mesh, control):
    """Show the object and the control mesh (wireframe and vertices)."""
    plotter.add_mesh(mesh, color="lightsteelblue", smooth_shading=True)
    plotter.add_mesh(control, style="wireframe", color="black", line_width=1.5)
    plotter.add_mesh(control.points, color="crimson", point_size=8, render_points_as_spheres=True)


def common_bounds(meshes):
    """The bounds (x_min, x_max, y_min, y_max, z_min, z_max) holding all ``meshes``."""
    bounds = np.array([mesh.bounds for mesh in meshes]).reshape(-1, 3, 2)
    return np.column_stack([bounds[:, :, 0].min(axis=0), bounds[:, :, 1].max(axis=0)]).ravel()


def look_from_front(plotter, bounds):
    """Look at ``bounds`` from the front (-y), a little from above and aside, and fit them."""
    center = 0.5 * (bounds[0::2] + bounds[1::2])
    direction = np.array([0.4, -1.3, 0.6])
    plotter.camera_position = [tuple(center + direction), tuple(center), (0.0, 0.0, 1.0)]
    plotter.reset_camera(bounds=bounds)


def save_picture(path, mesh, control, title, bounds):
    """Render one scene off screen to ``path``, framing ``bounds``."""
    plotter = pv.Plotter(off_screen=True, window_size=(1000, 800))
    add_scene(plotter, mesh, control)
    plotter.add_text(title, font_size=14)
    look_from_front(plotter, bounds)
    plotter.screenshot(path)
    plotter.close()


def show_side_by_side(path, scenes, bounds, off_screen):
    """Render the scenes (mesh, control, title) side by side to ``path``; show them on screen."""
    plotter = pv.Plotter(shape=(1, len(scenes)), off_screen=off_screen, window_size=(1800, 800))
    for column, (mesh, control, title) in enumerate(scenes):
        plotter.subplot(0, column)
        add_scene(plotter, mesh, control)
        plotter.add_text(title, font_size=14)
        look_from_front(plotter, bounds)
    plotter.link_views()
    plotter.show(screenshot=path)


def main():
    """Bind, bend, deform, print the figures and write the pictures."""
    arguments = parse_arguments()
    rerun_under_xvfb_without_display()
    pv.OFF_SCREEN = arguments.off_screen or not arguments.show or not os.environ.get("DISPLAY")
    arguments.output_dir.mkdir(parents=True, exist_ok=True)

    mesh = load_object(arguments.mesh)
    control = box_control_mesh(mesh, arguments.divisions)
    binding, bind_ms = timed(subdivffd.bind, mesh, control, arguments.scheme, arguments.level)
    moved_points = bend_upwards(control.points, arguments.amount)
    bent, deform_ms = timed(binding.deform, moved_points)
    moved_control = control.copy()
    moved_control.points = moved_points

    print(f"object:          {mesh.n_points} points, {mesh.n_cells} cells")
    print(f"control mesh:    {control.n_points} points, {control.n_cells} faces")
    print(f"surface:         {binding.surface.n_cells} triangles ({binding.scheme}, "
          f"level {binding.level})")
    print(f"bind:            {bind_ms:.1f} ms")
    print(f"deform:          {deform_ms:.1f} ms")

    bounds = common_bounds([control, moved_control])
    before = (mesh, control, "before")
    after = (bent, moved_control, f"after ({binding.scheme}, level {binding.level})")
    output = arguments.output_dir
    save_picture(output / "bend_before.png", *before, bounds)
    save_picture(output / "bend_after.png", *after, bounds)
    show_side_by_side(output / "bend_airplane.png", [before, after], bounds, pv.OFF_SCREEN)
    for name in ("bend_before.png", "bend_after.png", "bend_airplane.png"):
        print(f"wrote {output / name}")


if __name__ == "__main__":
    main()
