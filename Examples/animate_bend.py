# SPDX-License-Identifier: BSD-3-Clause
"""Animate a subdivision-surface free-form deformation and write it to a GIF.

The object (pyvista's airplane, or any mesh pyvista reads) is bound once to the Catmull-Clark
surface of a quad box around it; then, frame by frame, the box's control points flap the wings
(the ends along x rise as a quadratic function of x and come back), and each frame deforms the same
binding: the moved control points refined level by level and a few multiply-adds per point, no
new binding. The frames go to ``Examples/output/bend_animation.gif`` through pyvista's
``Plotter.open_gif`` (it needs imageio: Debian's ``python3-imageio``, which
``Scripts/setup.sh`` installs). The script prints the bind time and the mean deform time per
frame.

Run from the repository root, after ``Scripts/setup.sh``::

    .venv/bin/python Examples/animate_bend.py
    .venv/bin/python Examples/animate_bend.py ../shared/data/spot.obj --frames 40

Without an X display the script re-runs itself under ``xvfb-run`` (rendering always happens off
screen here: a GIF needs no window).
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

DEFAULT_OUTPUT = Path(__file__).resolve().parent / "output" / "bend_animation.gif"


def parse_arguments():
    """Return the command-line arguments."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", nargs="?",
                        help="mesh file to animate (default: pyvista's airplane)")
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT, help="the GIF to write")
    parser.add_argument("--frames", type=int, default=24, help="frames of one flap (default 24)")
    parser.add_argument("--fps", type=float, default=12.0, help="frames per second (default 12)")
    parser.add_argument("--scheme", default="catmull-clark", help="subdivision scheme")
    parser.add_argument("--level", type=int, default=3, help="subdivision level")
    parser.add_argument("--divisions", type=int, default=4, help="control faces per box edge")
    parser.add_argument("--amount", type=float, default=0.2,
                        help="largest lift of the x ends, fraction of the x size (default 0.2)")
    parser.add_argument("--size", type=int, nargs=2, default=(640, 480), metavar=("W", "H"),
                        help="frame size in pixels (default 640 480)")
    return parser.parse_args()


def rerun_under_xvfb_without_display():
    """Re-run this script under xvfb-run when there is no X display (VTK renders through X)."""
    if os.environ.get("DISPLAY") or os.environ.get("FFD_NO_XVFB"):
        return
    xvfb_run = shutil.which("xvfb-run")
    if xvfb_run is None:
        print("no DISPLAY and no xvfb-run: rendering will probably fail", file=sys.stderr)
        return
    os.environ["FFD_NO_XVFB"] = "1"  # never loop
    os.execv(xvfb_run, [xvfb_run, "-a", "-s", "-screen 0 1024x768x24", sys.executable,
                        *sys.argv])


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
    return pv.Box((bounds + [-padding, padding]).ravel(), level=divisions - 1, quads=True).clean()


def flap(points, lift):
    """Control points with the x ends lifted by ``lift`` (a length; quadratic in x)."""
    low, high = points.min(axis=0), points.max(axis=0)
    center, half = 0.5 * (low + high), 0.5 * (high - low)
    moved = points.copy()
    moved[:, 2] += lift * ((points[:, 0] - center[0]) / half[0]) ** 2
    return moved


def main():
    """Bind once, then deform and render every frame into the GIF."""
    arguments = parse_arguments()
    rerun_under_xvfb_without_display()
    arguments.output.parent.mkdir(parents=True, exist_ok=True)

    mesh = load_object(arguments.mesh)
    control = box_control_mesh(mesh, arguments.divisions)
    start = time.perf_counter()
    binding = subdivffd.bind(mesh, control, arguments.scheme, arguments.level)
    bind_ms = 1000.0 * (time.perf_counter() - start)
    x_size = mesh.bounds[1] - mesh.bounds[0]

    # The meshes on screen; every frame overwrites their points.
    shown = mesh.copy()
    shown_control = control.copy()
    plotter = pv.Plotter(off_screen=True, window_size=list(arguments.size))
    plotter.add_mesh(shown, color="lightsteelblue", smooth_shading=True)
    plotter.add_mesh(shown_control, style="wireframe", color="black", line_width=1.0)
    plotter.add_text("subdivision FFD: one binding, every frame deformed", font_size=10)
    up = flap(control.points, arguments.amount * x_size)
    bounds = np.column_stack([np.minimum(control.points.min(axis=0), up.min(axis=0)),
                              np.maximum(control.points.max(axis=0), up.max(axis=0))]).ravel()
    center = 0.5 * (bounds[0::2] + bounds[1::2])
    plotter.camera_position = [tuple(center + [0.4, -1.3, 0.6]), tuple(center), (0, 0, 1)]
    plotter.reset_camera(bounds=bounds)

    plotter.open_gif(str(arguments.output), fps=arguments.fps)
    deform_ms = []
    for frame in range(arguments.frames):
        phase = 0.5 * (1.0 - np.cos(2.0 * np.pi * frame / arguments.frames))  # up and back
        moved = flap(control.points, phase * arguments.amount * x_size)
        start = time.perf_counter()
        deformed = binding.deform(moved)
        deform_ms.append(1000.0 * (time.perf_counter() - start))
        shown.points = deformed.points
        shown_control.points = moved
        plotter.write_frame()
    plotter.close()

    print(f"object:          {mesh.n_points} points, {mesh.n_cells} cells")
    print(f"control mesh:    {control.n_points} points, {control.n_cells} faces")
    print(f"bind:            {bind_ms:.1f} ms ({binding.scheme}, level {binding.level})")
    print(f"deform:          {np.mean(deform_ms):.2f} ms per frame, {arguments.frames} frames")
    print(f"wrote {arguments.output}")


if __name__ == "__main__":
    main()
