# SPDX-License-Identifier: BSD-3-Clause
"""Compare the subdivision schemes on one free-form deformation (the paper's figure 16 idea).

One object, one box control mesh around it and one edit of the control points, deformed through
the subdivision surface of every scheme: Doo-Sabin, Loop, Modified Butterfly and Catmull-Clark,
then Loop and Catmull-Clark on the exact limit surface (``limit=True``). The edit is smooth and
non-rigid: the control points slide back along the object's length, more the higher they are
(a shear of the upper part), and rise at the front (the head goes up). The script writes one
picture, ``compare_schemes.png``: the object in its rest control mesh first, then one panel per
scheme with the deformed object and the moved control mesh as a wireframe, all seen by the same
camera. Each deformed object is colored by the distance of its points to the Catmull-Clark
result (the color bar is under the panels), and the last panel overlays the side profiles of all
the results (the cut of each object through its rest middle plane) on the rest profile. It
prints a table: the scheme, the triangles of its surface, the bind and deform times, the largest
displacement of an object point and the largest distance to the Catmull-Clark result.

What it shows: for an object deep inside its control mesh and a smooth edit, the schemes give
nearly the same deformation. Loop and Catmull-Clark agree to about 0.01 % of the object's
diagonal (both reproduce the smooth edit of the control points), their limit surfaces add
0.005 %, Doo-Sabin about 0.1 %. Modified Butterfly, the one interpolating scheme, differs most,
by about 0.3 % of the diagonal over the whole object. A few points near the medial axis of the
box (see below) are bound to another face with another scheme; they make the larger maxima of
the last column and the dark spots, and the color scale stops at the 99th percentile.

Run from the repository root, after ``Scripts/setup.sh``::

    .venv/bin/python Examples/compare_schemes.py
    .venv/bin/python Examples/compare_schemes.py --level 2
    .venv/bin/python Examples/compare_schemes.py ../shared/data/stanford-bunny.obj

The object is the spot cow from ``../shared/data/spot.obj`` (next to the checkout) when it is
there, otherwise pyvista's airplane; any mesh pyvista can read works in its place (files are
taken as y up, the airplane as z up; ``--up`` says otherwise). Without an X display the script
re-runs itself under ``xvfb-run`` and renders off screen. The picture goes to
``Examples/output/`` unless ``--output-dir`` says otherwise.

A known limit, visible as small steps on the back and behind the head: each object point is
bound to its nearest point on the surface (the paper's rule), so points of the object as far
from two faces of the box (its medial axis) are bound to one face or the other, and a
non-rigid edit moves the two sides apart, tearing the object there; the tear grows with the
edit and with the depth of the object inside the control mesh. The edit and the box margin
(5 % of the object's diagonal) are kept moderate so that the tears stay small; a ``Blended``
binding mode is planned for stronger edits.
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

REPO_ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUTPUT_DIR = REPO_ROOT / "Examples" / "output"
SPOT = REPO_ROOT.parent / "shared" / "data" / "spot.obj"
PICTURE = "compare_schemes.png"

#: (key, label, scheme, limit, color of its side profile) of every deformation, panel order.
VARIANTS = (
    ("doo-sabin", "Doo-Sabin", "doo-sabin", False, "#e6a157"),
    ("loop", "Loop", "loop", False, "#6a9fd4"),
    ("modified-butterfly", "Modified Butterfly", "modified-butterfly", False, "#d46a6a"),
    ("catmull-clark", "Catmull-Clark", "catmull-clark", False, "#6cbf84"),
    ("loop-limit", "Loop, limit", "loop", True, "#2f5d8a"),
    ("catmull-clark-limit", "Catmull-Clark, limit", "catmull-clark", True, "#2e7d4a"),
)
AXES = "xyz"


def parse_arguments():
    """Return the command-line arguments."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "mesh", nargs="?", help="mesh file to deform (default: ../shared/data/spot.obj, or "
        "pyvista's airplane when that is absent)"
    )
    parser.add_argument("--level", type=int, default=3, help="subdivision level (default 3)")
    parser.add_argument(
        "--divisions", type=int, default=4, help="control faces per box edge (default 4)"
    )
    parser.add_argument(
        "--margin", type=float, default=0.05,
        help="gap between the object's bounds and the box, as a fraction of the diagonal",
    )
    parser.add_argument(
        "--shear", type=float, default=0.15,
        help="backward slide of the top control points, as a fraction of the box height",
    )
    parser.add_argument(
        "--raise", dest="lift", type=float, default=0.15,
        help="lift of the front control points, as a fraction of the box height",
    )
    parser.add_argument(
        "--up", choices=AXES, help="the object's up axis (default: y for files, z for the "
        "airplane)"
    )
    parser.add_argument(
        "--output-dir", type=Path, default=DEFAULT_OUTPUT_DIR, help="where the PNG goes"
    )
    parser.add_argument("--off-screen", action="store_true", help="never open a window")
    parser.add_argument("--show", action="store_true", help="also show the picture in a window")
    # Hidden: a comma-separated subset of the variants, e.g. "loop,catmull-clark".
    parser.add_argument("--schemes", help=argparse.SUPPRESS)
    arguments = parser.parse_args()
    keys = [key for key, *_ in VARIANTS]
    if arguments.schemes is None:
        arguments.variants = list(VARIANTS)
    else:
        wanted = [name.strip() for name in arguments.schemes.split(",") if name.strip()]
        unknown = sorted(set(wanted) - set(keys))
        if unknown or not wanted:
            parser.error(f"--schemes takes some of {', '.join(keys)}; got {arguments.schemes!r}")
        arguments.variants = [variant for variant in VARIANTS if variant[0] in wanted]
    return arguments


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
    os.execv(xvfb_run, [xvfb_run, "-a", "-s", "-screen 0 1024x768x24 -noreset", *command])


def load_object(path, up):
    """Return the object (cleaned, so its faces share points), its name and its up axis."""
    if path is None and SPOT.is_file():
        path = SPOT
    if path is None:
        return examples.load_airplane().clean(), "pyvista's airplane", AXES.index(up or "z")
    mesh = pv.read(path)
    if isinstance(mesh, pv.MultiBlock):
        mesh = mesh.combine()
    if not isinstance(mesh, pv.PolyData):
        mesh = mesh.extract_surface()
    return mesh.clean(), Path(path).name, AXES.index(up or "y")


def box_control_mesh(mesh, divisions, margin):
    """A closed quad box around ``mesh``, ``margin`` times its diagonal away from its bounds."""
    bounds = np.array(mesh.bounds).reshape(3, 2)
    padding = margin * np.linalg.norm(bounds[:, 1] - bounds[:, 0])
    padded = bounds + [-padding, padding]
    return pv.Box(padded.ravel(), level=divisions - 1, quads=True).clean()


def frame(points, up):
    """The (sideways, up, length) axes: length is the longer of the two horizontal axes."""
    extent = np.ptp(points, axis=0)
    across, along = sorted((axis for axis in range(3) if axis != up), key=lambda a: extent[a])
    return across, up, along


def shear_and_raise(points, up, shear, lift):
    """Move control points smoothly: the upper ones back along the length, the front ones up.

    With s the height and t the position along the length, both normalized to [0, 1] (t = 0
    at the front), a point slides back by ``shear * H * s**2`` and rises by
    ``lift * H * (1 - t)**2``, H the height of the box: a smooth, non-rigid edit that bends the
    object's back and lifts its head.
    """
    across, up, along = frame(points, up)
    low, high = points.min(axis=0), points.max(axis=0)
    normalized = (points - low) / (high - low)
    height = high[up] - low[up]
    moved = points.copy()
    moved[:, along] += shear * height * normalized[:, up] ** 2
    moved[:, up] += lift * height * (1.0 - normalized[:, along]) ** 2
    return moved


def timed(function, *args, **keywords):
    """Return ``function(*args, **keywords)`` and the time it took, in milliseconds."""
    start = time.perf_counter()
    result = function(*args, **keywords)
    return result, 1000.0 * (time.perf_counter() - start)


def deform_with_every_scheme(mesh, control, moved_points, variants, level):
    """Bind ``mesh`` and deform it with each variant; return one result dictionary each."""
    results = []
    for key, label, scheme, limit, color in variants:
        binding, bind_ms = timed(subdivffd.bind, mesh, control, scheme, level, limit=limit)
        deformed, deform_ms = timed(binding.deform, moved_points)
        displacement = np.linalg.norm(deformed.points - mesh.points, axis=1)
        results.append({
            "key": key, "label": label, "color": color, "deformed": deformed,
            "triangles": binding.surface.n_cells, "bind_ms": bind_ms, "deform_ms": deform_ms,
            "max_displacement": float(displacement.max()),
        })
    return results


def compare_with_reference(results, diagonal):
    """Store in each result its distance to the reference result, in % of ``diagonal``.

    The reference is Catmull-Clark (the usual choice for a quad control mesh) when it is among
    the results, else the first one. Return the reference's label.
    """
    reference = next((r for r in results if r["key"] == "catmull-clark"), results[0])
    for result in results:
        distance = np.linalg.norm(result["deformed"].points - reference["deformed"].points, axis=1)
        result["difference"] = 100.0 * distance / diagonal
    return reference["label"]


def print_table(results, diagonal, reference):
    """Print one row per scheme: triangles, bind and deform times, largest displacement."""
    header = (f"{'scheme':<22} {'triangles':>9} {'bind ms':>9} {'deform ms':>10} "
              f"{'max displacement':>17} {'% diagonal':>10} {'max diff %':>10}")
    print(header)
    print("-" * len(header))
    for result in results:
        print(f"{result['label']:<22} {result['triangles']:>9d} {result['bind_ms']:>9.1f} "
              f"{result['deform_ms']:>10.1f} {result['max_displacement']:>17.4f} "
              f"{100.0 * result['max_displacement'] / diagonal:>10.1f} "
              f"{result['difference'].max():>10.2f}")
    print(f"(max diff: the largest distance of a point to the {reference} result, "
          "in % of the object's diagonal)")


def add_scene(plotter, mesh, control, color=None, scalars=None, clim=None):
    """Show the object (one color, or colored by ``scalars``) and the control mesh."""
    if scalars is None:
        plotter.add_mesh(mesh, color=color, smooth_shading=True)
        actor = None
    else:
        actor = plotter.add_mesh(
            mesh, scalars=scalars, clim=clim, cmap="YlGnBu", smooth_shading=True,
            show_scalar_bar=False,
        )
    plotter.add_mesh(control, style="wireframe", color="black", line_width=1.2)
    plotter.add_mesh(control.points, color="crimson", point_size=6, render_points_as_spheres=True)
    return actor


def common_bounds(meshes):
    """The bounds (x_min, x_max, y_min, y_max, z_min, z_max) holding all ``meshes``."""
    bounds = np.array([mesh.bounds for mesh in meshes]).reshape(-1, 3, 2)
    return np.column_stack([bounds[:, :, 0].min(axis=0), bounds[:, :, 1].max(axis=0)]).ravel()


def camera_position(bounds, axes, from_side=False):
    """A camera looking at ``bounds`` from the front and aside, a little from above.

    ``axes`` is (sideways, up, length); the front is the low end of the length axis. With
    ``from_side`` it looks straight across instead, at the side of the object.
    """
    across, up, along = axes
    center = 0.5 * (bounds[0::2] + bounds[1::2])
    direction = np.zeros(3)
    view_up = np.zeros(3)
    view_up[up] = 1.0
    if from_side:
        direction[across] = 1.0
    else:
        direction[across], direction[up], direction[along] = 1.3, 0.5, -0.7
    size = np.linalg.norm(bounds[1::2] - bounds[0::2])
    return [tuple(center + size * direction), tuple(center), tuple(view_up)]


def profile(mesh, rest_points, axis, position):
    """The curve of ``mesh`` whose rest coordinate ``axis`` is ``position`` (a material cut).

    Cutting by the rest coordinates rather than by a plane follows the same points of the
    object through every deformation: the curves of all schemes are the image of one curve.
    """
    labelled = pv.PolyData(mesh.points, faces=mesh.faces)
    labelled.point_data["rest"] = rest_points[:, axis]
    return labelled.contour([position], scalars="rest")


def add_title(plotter, title, panel_height):
    """Write ``title`` at the top left of the current panel, at the same size in every panel."""
    plotter.add_text(title, position=(10, panel_height - 34), font_size=14, color="black")


def draw_comparison(path, mesh, control, moved_control, results, reference, axes, off_screen):
    """Render the rest scene, one panel per scheme and the side profiles to ``path``."""
    panels = 1 + len(results) + 1
    columns = min(4, panels)
    rows = -(-panels // columns)
    panel_width, panel_height, strip_height = 450, 420, 90
    # A grid of panels and, under it, a strip across the whole width for the color bar.
    plotter = pv.Plotter(
        shape=(rows + 1, columns), row_weights=[1.0] * rows + [strip_height / panel_height],
        groups=[(rows, np.s_[:])], off_screen=off_screen, border=True,
        window_size=(panel_width * columns, panel_height * rows + strip_height),
    )
    bounds = common_bounds([control, moved_control])
    camera = camera_position(bounds, axes)
    # The color range ends at the largest 99th percentile of a scheme: a few points near the
    # medial axis of the box, bound to another side with another scheme, would otherwise set it.
    clim = (0.0, max(max(np.percentile(r["difference"], 99) for r in results), 1e-3))
    plotter.subplot(0, 0)
    add_scene(plotter, mesh, control, color="lightgrey")
    add_title(plotter, "rest", panel_height)
    plotter.camera_position = camera
    plotter.reset_camera(bounds=bounds)
    for index, result in enumerate(results, start=1):
        plotter.subplot(*divmod(index, columns))
        actor = add_scene(plotter, result["deformed"], moved_control,
                          scalars=result["difference"], clim=clim)
        add_title(plotter, result["label"], panel_height)
        plotter.camera_position = camera
        plotter.reset_camera(bounds=bounds)
    # One color bar for all the panels, in the strip under them.
    plotter.subplot(rows, 0)
    plotter.add_scalar_bar(
        title=f"distance of each point to the {reference} result, % of the object's diagonal "
        f"(the color saturates at {clim[1]:.2f})",
        mapper=actor.mapper, n_labels=5, fmt="%.2f", title_font_size=16, label_font_size=14,
        color="black", width=0.5, height=0.4, position_x=0.25, position_y=0.1,
    )

    # The side profiles: the curve of every deformed object through the middle of the rest
    # object across its width, over the rest one, seen from the side.
    across = axes[0]
    middle = mesh.center[across]
    plotter.subplot(*divmod(1 + len(results), columns))
    add_title(plotter, "side profiles", panel_height)
    curves = [profile(mesh, mesh.points, across, middle)]
    plotter.add_mesh(curves[0], color="grey", line_width=5)
    for result in results:
        curves.append(profile(result["deformed"], mesh.points, across, middle))
        plotter.add_mesh(curves[-1], color=result["color"], line_width=3)
    plotter.add_legend(
        [(r["label"], r["color"]) for r in results] + [("rest", "grey")],
        bcolor="white", border=False, size=(0.5, 0.36), loc="lower center", face="line",
    )
    # Fit the profiles in the upper part of the panel, above the legend.
    profile_bounds = common_bounds(curves)
    extent = profile_bounds[1::2] - profile_bounds[0::2]
    half_height = max(extent[axes[1]], extent[axes[2]] * panel_height / panel_width / 1.8)
    plotter.camera_position = camera_position(profile_bounds, axes, from_side=True)
    camera = plotter.camera
    camera.parallel_projection = True
    camera.parallel_scale = half_height
    shift = 0.35 * half_height * np.asarray(camera.up)
    camera.focal_point = np.asarray(camera.focal_point) - shift
    camera.position = np.asarray(camera.position) - shift

    plotter.link_views(list(range(1 + len(results))))
    plotter.show(screenshot=path)


def main():
    """Bind and deform with every scheme, print the table and write the picture."""
    arguments = parse_arguments()
    rerun_under_xvfb_without_display()
    pv.OFF_SCREEN = arguments.off_screen or not arguments.show or not os.environ.get("DISPLAY")
    arguments.output_dir.mkdir(parents=True, exist_ok=True)

    mesh, name, up = load_object(arguments.mesh, arguments.up)
    control = box_control_mesh(mesh, arguments.divisions, arguments.margin)
    moved_points = shear_and_raise(control.points, up, arguments.shear, arguments.lift)
    moved_control = control.copy()
    moved_control.points = moved_points

    print(f"object:          {name}, {mesh.n_points} points, {mesh.n_cells} cells")
    print(f"control mesh:    {control.n_points} points, {control.n_cells} quads")
    print(f"edit:            top slid back by {arguments.shear:g}, front raised by "
          f"{arguments.lift:g} of the box height; level {arguments.level}")
    print()
    results = deform_with_every_scheme(
        mesh, control, moved_points, arguments.variants, arguments.level
    )
    reference = compare_with_reference(results, mesh.length)
    print_table(results, mesh.length, reference)

    path = arguments.output_dir / PICTURE
    draw_comparison(path, mesh, control, moved_control, results, reference,
                    frame(control.points, up), pv.OFF_SCREEN)
    print()
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
