# SPDX-License-Identifier: BSD-3-Clause
"""Adaptive refinement: a fine multiresolution bump on a coarse object, with and without resampling.

The paper's second open problem (its section 5): when a multiresolution edit sculpts detail finer
than the object's mesh, the object shows a few moved vertices and flat facets.
``subdivffd.AdaptiveRefinement`` (vtkFFDAdaptiveRefine) deforms the object and splits its
triangles where an edge's deformed midpoint lies farther than a tolerance from the midpoint of
its deformed ends, so the bump is sampled where it is and nowhere else.

The script binds a coarse sphere (a few hundred points) to a twice-refined box (Catmull-Clark,
98 control points), pushes out the box point in the middle of its +x face (a bump a few sphere
triangles wide) and writes ``adaptive_refine.png``: the coarse sphere, the bump without
resampling (facets), and with it. It prints the point counts and the largest distance of each
mesh to the deformation of a fine reference (the sphere split 1-to-4 four times), as fractions
of the diagonal, and the uniform split that reaches the tolerance.

Run from the repository root, after ``Scripts/setup.sh``::

    .venv/bin/python Examples/adaptive_refine.py
    .venv/bin/python Examples/adaptive_refine.py --tolerance 5e-4 --bump 0.2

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
PICTURE = "adaptive_refine.png"


def parse_arguments():
    """Return the command-line arguments."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolution", type=int, default=20,
                        help="theta and phi resolution of the sphere (default 20: 362 points)")
    parser.add_argument("--bump", type=float, default=0.15,
                        help="push of the box point, fraction of the sphere's diagonal "
                        "(default 0.15)")
    parser.add_argument("--tolerance", type=float, default=1e-3,
                        help="tolerance, fraction of the diagonal (default 1e-3)")
    parser.add_argument("--maximum-level", type=int, default=4,
                        help="most halvings of an input edge (default 4)")
    parser.add_argument("--output-dir", type=Path, default=DEFAULT_OUTPUT_DIR,
                        help="where the PNG goes")
    parser.add_argument("--off-screen", action="store_true", help="never open a window")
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


def twice_refined_box(mesh):
    """A cube 15% larger than ``mesh``'s bounds, refined twice by Catmull-Clark (98 points)."""
    bounds = np.array(mesh.bounds).reshape(3, 2)
    middle, half = bounds.mean(axis=1), 0.5 * np.ptp(bounds, axis=1) * 1.3
    box = pv.Box(np.column_stack([middle - half, middle + half]).ravel(), level=0,
                 quads=True).clean()
    return subdivffd.refine_control(subdivffd.refine_control(box, "catmull-clark"),
                                    "catmull-clark")


def split(mesh, times):
    """``mesh`` with every triangle split 1-to-4 at its edge midpoints ``times`` times."""
    return mesh.subdivide(times, "linear") if times else mesh.copy()


def distance(mesh, reference):
    """The largest distance from the points of ``reference`` to the surface ``mesh``."""
    _, closest = mesh.find_closest_cell(reference.points, return_closest_point=True)
    return float(np.linalg.norm(reference.points - closest, axis=1).max())


def main():
    """Bind, bump, deform with and without refinement; print the figures, write the picture."""
    arguments = parse_arguments()
    rerun_under_xvfb_without_display()
    pv.OFF_SCREEN = True
    arguments.output_dir.mkdir(parents=True, exist_ok=True)

    sphere = pv.Sphere(radius=1.0, theta_resolution=arguments.resolution,
                       phi_resolution=arguments.resolution)
    control = twice_refined_box(sphere)
    # Adaptive refinement reads the anchors of a facet binding: the paper's nearest rule.
    binding = subdivffd.bind(sphere, control, "catmull-clark", level=2, binding="nearest")
    diagonal = sphere.length
    moved = control.points.copy()
    k = int(np.argmax(moved[:, 0] - np.abs(moved[:, 1]) - np.abs(moved[:, 2])))
    moved[k, 0] += arguments.bump * diagonal

    facets = binding.deform(moved)
    refinement = subdivffd.AdaptiveRefinement(binding, tolerance=arguments.tolerance,
                                              maximum_level=arguments.maximum_level)
    refined = refinement.deform(moved)
    reference = subdivffd.bind(split(sphere, 4), control, "catmull-clark", level=2,
                               binding="nearest").deform(moved)

    print(f"object:            sphere, {sphere.n_points} points, {sphere.n_cells} triangles; "
          f"control: {control.n_points} points (a cube refined twice), point {k} pushed out "
          f"by {arguments.bump} of the diagonal")
    print(f"reference:         the sphere split 4 times, {reference.n_points} points")
    print(f"without resampling: {facets.n_points} points, distance "
          f"{distance(facets, reference) / diagonal:.2e} of the diagonal")
    print(f"adaptive:          {refined.n_points} points, distance "
          f"{distance(refined, reference) / diagonal:.2e} of the diagonal (tolerance "
          f"{arguments.tolerance:g}, {refinement.refine_filter.GetNumberOfBoundPoints()} points "
          "bound)")
    for times in range(1, 4):
        uniform = subdivffd.bind(split(sphere, times), control, "catmull-clark", level=2,
                                 binding="nearest").deform(moved)
        gap = distance(uniform, reference) / diagonal
        print(f"uniform split x{times}:  {uniform.n_points} points, distance "
              f"{gap:.2e} of the diagonal")
        if gap <= arguments.tolerance:
            break

    scenes = [(sphere, "coarse sphere"), (facets, "bump, not resampled"),
              (refined, "bump, adaptive refinement")]
    plotter = pv.Plotter(shape=(1, 3), off_screen=True, window_size=(1500, 520), border=False)
    plotter.set_background("white")
    for index, (mesh, title) in enumerate(scenes):
        plotter.subplot(0, index)
        plotter.add_mesh(mesh, color="lightsteelblue", show_edges=True, edge_color="dimgray",
                         line_width=0.5)
        plotter.add_text(f"{title}: {mesh.n_points} points", position="upper_left",
                         font_size=11, color="black")
        plotter.camera_position = [(3.0, -4.4, 1.7), (0.3, 0.0, 0.0), (0.0, 0.0, 1.0)]
    path = arguments.output_dir / PICTURE
    plotter.screenshot(path)
    plotter.close()
    print(f"\nwrote {path}")


if __name__ == "__main__":
    main()
