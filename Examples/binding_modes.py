# SPDX-License-Identifier: BSD-3-Clause
"""Nearest, blended and volume binding on the same edit of a loose box, beside mean value
coordinates: where the nearest rule tears and blended binding crumples, the volume binding stays
smooth.

The object (spot from ``../shared/data/spot.obj`` after one Loop subdivision, or a generated
ellipsoid when that is absent) sits deep inside a loose box control mesh (4 x 4 x 4 quads,
margin 5 % of the object's size, as ParaView's Box or ``primitive_control_mesh`` make it). The
edit of the tear study moves the top fifth of the control points sideways and turns the left
fifth: a strong non-rigid edit. The object is deformed (Catmull-Clark level 3, Limit on) bound by
the nearest-point rule (``binding="nearest"``, the paper's), by blended binding
(``binding="blended"``) and by the volume binding (``binding="volume"``), and by VTK's
vtkDeformPointSet (mean value coordinates of the triangulated box) for reference. The four
results are drawn side by side, shaded with a specular highlight, so that tears and crumples
show. Nearest binding tears where the object crosses the medial axis of the box, where two
sides of the box are equally near; blended binding does not tear but folds and wrinkles; the
volume binding is as smooth as mean value coordinates. The script prints each result's largest
edge stretch |e'| / |e| and largest change of the dihedral angle between neighbouring triangles,
and writes ``binding-modes.png``.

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
from vtkmodules.vtkFiltersGeneral import vtkDeformPointSet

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
    """Spot (merged, triangulated, one Loop subdivision), or an ellipsoid when the shared data is
    absent."""
    if SPOT.exists():
        return pv.read(SPOT).clean().triangulate().subdivide(1, "loop"), "spot"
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


def largest_stretch(rest, deformed):
    """The largest stretch |e'| / |e| of the triangles' edges."""
    faces = rest.faces.reshape(-1, 4)[:, 1:]
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    before = np.linalg.norm(rest.points[edges[:, 0]] - rest.points[edges[:, 1]], axis=1)
    after = np.linalg.norm(deformed.points[edges[:, 0]] - deformed.points[edges[:, 1]], axis=1)
    return float((after / before).max())


def largest_dihedral_change(rest, deformed):
    """The largest change, in degrees, of the angle between neighbouring triangles' normals."""
    def normals(points):
        corners = [points[faces[:, i]] for i in range(3)]
        n = np.cross(corners[1] - corners[0], corners[2] - corners[0])
        return n / np.linalg.norm(n, axis=1)[:, None]

    faces = rest.faces.reshape(-1, 4)[:, 1:]
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    edges.sort(axis=1)
    order = np.lexsort((edges[:, 1], edges[:, 0]))
    same = np.all(edges[order[1:]] == edges[order[:-1]], axis=1)
    pairs = np.stack([order[:-1][same], order[1:][same]], axis=1) % len(faces)
    angles = []
    for points in (np.asarray(rest.points), np.asarray(deformed.points)):
        n = normals(points)
        cosine = np.clip((n[pairs[:, 0]] * n[pairs[:, 1]]).sum(axis=1), -1.0, 1.0)
        angles.append(np.degrees(np.arccos(cosine)))
    return float(np.abs(angles[1] - angles[0]).max())


def mean_value_coordinates(mesh, control, moved):
    """``mesh`` deformed by vtkDeformPointSet from the triangulated ``control`` to ``moved``."""
    triangles = control.triangulate()
    deform = vtkDeformPointSet()
    deform.SetInputData(mesh)
    deform.SetControlMeshData(triangles)
    deform.InitializeWeightsOn()
    deform.Update()
    target = triangles.copy()
    target.points = moved
    deform.SetControlMeshData(target)
    deform.InitializeWeightsOff()
    deform.Update()
    return pv.wrap(deform.GetOutput())


MODES = ("nearest", "blended", "volume", "mean value coordinates")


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
    for mode in MODES:
        if mode == "mean value coordinates":
            deformed = mean_value_coordinates(mesh, control, moved)
        else:
            deformed = subdivffd.bind(mesh, control, scheme="catmull-clark", level=3, limit=True,
                                      binding=mode).deform(moved)
        results[mode] = deformed
        print(f"{name}, {mode} binding: largest edge stretch "
              f"{largest_stretch(mesh, deformed):.2f}, largest dihedral change "
              f"{largest_dihedral_change(mesh, deformed):.1f} degrees")

    plotter = pv.Plotter(shape=(1, len(MODES)), off_screen=pv.OFF_SCREEN,
                         window_size=(1600, 480), border=False)
    for column, mode in enumerate(MODES):
        plotter.subplot(0, column)
        title = mode if mode == "mean value coordinates" else f"{mode} binding"
        plotter.add_text(title, font_size=12)
        plotter.add_mesh(results[mode], color="#d8d0c0", smooth_shading=True, specular=0.7,
                         specular_power=40)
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
