# SPDX-License-Identifier: BSD-3-Clause
"""Nearest and blended binding on the same edit: where the nearest rule tears, blended does not.

The object (spot from ``../shared/data/spot.obj``, or a generated ellipsoid when that is absent)
sits deep inside a loose box control mesh (4 x 4 x 4 quads, margin 5 % of the object's size,
as ParaView's Box or ``primitive_control_mesh`` make it). The edit of the tear study moves the top
fifth of the control points sideways and turns the left fifth: a strong non-rigid edit. The
object is deformed twice, once bound by the nearest-point rule (``binding="nearest"``, the
paper's), once by blended binding (``binding="blended"``), and the two results are drawn side
by side, each point colored by the largest stretch |e'| / |e| of its edges (1 = unchanged
length). Nearest binding tears where the object crosses the medial axis of the box, where two
sides of the box are equally near: edges there stretch 10 times and more (red). Blended
binding stays continuous. The script prints the largest stretch of each mode and writes
``binding-modes.png``.

Run from the repository root, after ``Scripts/setup.sh``::

    .venv/bin/python Examples/binding_modes.py
    .venv/bin/python Examples/binding_modes.py --output-dir Documentation

Without an X display the script re-runs itself under ``xvfb-run`` and renders off screen. The
picture goes to ``Examples/output/`` unless ``--output-dir`` says otherwise.
"""

import argparse
import os
import shutil
import sys
from pathlib import Path

import numpy as np
import pyvista as pv

import subdivffd

REPO_ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUTPUT_DIR = REPO_ROOT / "Examples" / "output"
SPOT = REPO_ROOT.parent / "shared" / "data" / "spot.obj"
PICTURE = "binding-modes.png"


def parse_arguments():
    """Return the command-line arguments."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output-dir", default=str(DEFAULT_OUTPUT_DIR),
                        help="where to write the picture (default: Examples/output)")
    parser.add_argument("--off-screen", action="store_true", help="render without a window")
    return parser.parse_args()


def rerun_under_xvfb_without_display():
    """Re-run this script off screen under xvfb-run when there is no X display."""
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


def load_object():
    """Spot (merged, triangulated), or an ellipsoid when the shared data is absent."""
    if SPOT.exists():
        return pv.read(SPOT).clean().triangulate(), "spot"
    ellipsoid = pv.Sphere(theta_resolution=60, phi_resolution=40).scale([1.0, 0.7, 0.5])
    return ellipsoid.clean().triangulate(), "generated ellipsoid"


def issue_edit(control, diagonal):
    """The top 20 % of control points (by y) move 10 % of the diagonal along +x; the lowest
    20 % by x turn 15 degrees about the x-parallel axis through their centroid (ties by id)."""
    rest = np.array(control.points, dtype=float)
    moved = rest.copy()
    count = len(rest) // 5
    top = np.argsort(-rest[:, 1], kind="stable")[:count]
    moved[top, 0] += 0.1 * diagonal
    low = np.argsort(rest[:, 0], kind="stable")[:count]
    centre = moved[low].mean(axis=0)
    angle = np.radians(15.0)
    turn = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(angle), -np.sin(angle)],
                     [0.0, np.sin(angle), np.cos(angle)]])
    moved[low] = (moved[low] - centre) @ turn.T + centre
    return moved


def point_stretch(rest, deformed):
    """The largest stretch |e'| / |e| of the edges at each point."""
    edges = rest.extract_all_edges(use_all_points=True)
    lines = edges.lines.reshape(-1, 3)[:, 1:]
    length = np.linalg.norm(rest.points[lines[:, 0]] - rest.points[lines[:, 1]], axis=1)
    stretched = np.linalg.norm(deformed.points[lines[:, 0]] - deformed.points[lines[:, 1]], axis=1)
    stretch = stretched / length
    result = np.ones(rest.n_points)
    np.maximum.at(result, lines[:, 0], stretch)
    np.maximum.at(result, lines[:, 1], stretch)
    return result


def main():
    arguments = parse_arguments()
    rerun_under_xvfb_without_display()
    pv.OFF_SCREEN = arguments.off_screen or not os.environ.get("DISPLAY")
    mesh, name = load_object()
    control = subdivffd.primitive_control_mesh(mesh, "box", segments=(4, 4, 4), margin=0.05)
    moved = issue_edit(control, mesh.length)
    moved_control = control.copy()
    moved_control.points = moved
    results = {}
    for mode in ("nearest", "blended"):
        deformed = subdivffd.bind(mesh, control, binding=mode).deform(moved)
        deformed.point_data["stretch"] = point_stretch(mesh, deformed)
        results[mode] = deformed
        print(f"{name}, {mode} binding: largest edge stretch "
              f"{deformed.point_data['stretch'].max():.2f}")

    plotter = pv.Plotter(shape=(1, 2), off_screen=pv.OFF_SCREEN, window_size=(1200, 560),
                         border=False)
    for column, mode in enumerate(("nearest", "blended")):
        plotter.subplot(0, column)
        plotter.add_text(f"{mode} binding", font_size=14)
        plotter.add_mesh(results[mode], scalars="stretch", clim=(1.0, 4.0), cmap="coolwarm",
                         scalar_bar_args=dict(title="edge stretch"), smooth_shading=True)
        plotter.add_mesh(moved_control, style="wireframe", color="gray", opacity=0.4)
        plotter.view_xy()
        plotter.camera.azimuth = 30
        plotter.camera.elevation = 15
    plotter.link_views()
    output = Path(arguments.output_dir)
    output.mkdir(parents=True, exist_ok=True)
    plotter.show(screenshot=str(output / PICTURE))
    print(f"wrote {output / PICTURE}")


if __name__ == "__main__":
    main()
