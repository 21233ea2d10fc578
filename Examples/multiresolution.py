# SPDX-License-Identifier: BSD-3-Clause
"""Multiresolution free-form deformation: a global bend, then a local edit (paper, figure 21).

The paper's section 3.5: a coarse control mesh gives global, smooth edits; refining it once
gives a finer control mesh with the same subdivision surface, whose control points each move a
smaller region of the object, for local detail. The script runs the three stages with
``subdivffd``:

1. bend: a quad box around the object (a few faces per edge) is bent, the object's ends rise;
2. refine: ``binding.refine()`` refines the moved box once (the Catmull-Clark level-1 quads,
   about four times the control points) and binds the bent object to it, one level lower, so
   the object stays exactly where the bend left it (the script prints the distance);
3. edit: a few refined control points in front of the snout are pulled out: the snout
   grows, the rest of the object stays.

It writes one picture per stage (``multires_0_rest.png``, ``multires_1_bend.png``,
``multires_2_refine.png``, ``multires_3_edit.png``), each with the object and its control mesh
as a wireframe, ``multires_influence.png``, the object colored by the influence of the edited
control point on the coarse and on the refined mesh (``FFDInfluence``: its region shrinks, the
paper's figures 15 and 22), and ``multiresolution.png`` with all of them side by side. It prints
the sizes, the bind and deform times, the influence region sizes (object points with influence
above zero) of the coarse and refined control point, and how many points the edit moved.

Run from the repository root, after ``Scripts/setup.sh``::

    .venv/bin/python Examples/multiresolution.py
    .venv/bin/python Examples/multiresolution.py ../shared/data/stanford-bunny.obj --level 2

The object is the spot cow from ``../shared/data/spot.obj`` (next to the checkout) when it is
there, otherwise pyvista's airplane (z up); any mesh pyvista can read works in its place
(taken as y up, ``--up`` says otherwise). Without an X display the script re-runs itself
under ``xvfb-run`` and renders off screen. The pictures go to ``Examples/output/`` unless
``--output-dir`` says otherwise.

The edits are moderate and the box has a small margin: each point is bound to its nearest
point on the surface (the paper's rule), so points as far from two faces of the box (its medial
axis) may be bound to one or the other, and a strong non-rigid edit tears the object there.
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
AXES = "xyz"
SCHEME = "catmull-clark"
STAGE_PICTURES = (
    "multires_0_rest.png", "multires_1_bend.png", "multires_2_refine.png", "multires_3_edit.png"
)
INFLUENCE_PICTURE = "multires_influence.png"
OVERVIEW_PICTURE = "multiresolution.png"


def parse_arguments():
    """Return the command-line arguments."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "mesh", nargs="?", help="mesh file to deform (default: ../shared/data/spot.obj, or "
        "pyvista's airplane when that is absent)"
    )
    parser.add_argument("--level", type=int, default=3,
                        help="subdivision level of the coarse binding (default 3)")
    parser.add_argument("--divisions", type=int, default=3,
                        help="coarse control faces per box edge (default 3)")
    parser.add_argument("--margin", type=float, default=0.05,
                        help="gap between the object's bounds and the box, fraction of the "
                        "diagonal (default 0.05)")
    parser.add_argument("--bend", type=float, default=0.08,
                        help="rise of the object's ends, fraction of its length (default 0.08)")
    parser.add_argument("--bump", type=float, default=0.08,
                        help="pull of the edited refined control point, fraction of the box "
                        "diagonal (default 0.08)")
    parser.add_argument("--up", choices=AXES, help="the object's up axis (default y)")
    parser.add_argument("--output-dir", type=Path, default=DEFAULT_OUTPUT_DIR,
                        help="where the PNGs go")
    parser.add_argument("--off-screen", action="store_true", help="never open a window")
    parser.add_argument("--show", action="store_true", help="also show the overview in a window")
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


def load_object(path, up):
    """Return the object (cleaned, so its faces share points), its name and its up axis."""
    if path is None and SPOT.is_file():
        path = SPOT
    if path is None:
        # A mesh pyvista ships (no download), for machines without ../shared/data.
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


def bend_ends_up(points, axes, amount):
    """Bend the control points along the length about an axis above them: both ends rise.

    A true bend, not a shear: the point at length s from the middle and height h turns by the
    angle s / R about a line at the height c = R above the middle (R set so that the ends of
    the mesh rise by ``amount`` times its length), keeping its distance c - h to that line.
    The faces of the box turn with their neighbours, which keeps the object's binding frames
    consistent (a shear tilts the top faces but not the end faces, and tears the object along
    the box's medial axis).
    """
    _, up, along = axes
    low, high = points[:, along].min(), points[:, along].max()
    length = high - low
    radius = length / (8.0 * amount)  # the rise at s = length / 2 is about s**2 / (2 R)
    middle = 0.5 * (low + high)
    axis_height = 0.5 * (points[:, up].min() + points[:, up].max()) + radius
    angle = (points[:, along] - middle) / radius
    distance = axis_height - points[:, up]
    moved = points.copy()
    moved[:, along] = middle + distance * np.sin(angle)
    moved[:, up] = axis_height - distance * np.cos(angle)
    return moved


def head_end(mesh, axes):
    """Which end of the length axis the head is at: +1 for the high end, -1 for the low end.

    The head end is the one whose last fifth reaches higher (spot's head and horns).
    """
    _, up, along = axes
    points = mesh.points
    low, high = points[:, along].min(), points[:, along].max()
    fifth = 0.2 * (high - low)
    top_low = points[points[:, along] <= low + fifth, up].max()
    top_high = points[points[:, along] >= high - fifth, up].max()
    return 1 if top_high >= top_low else -1


def snout(mesh, axes):
    """The object point farthest out at the head end, in the upper half (spot's snout)."""
    _, up, along = axes
    points = mesh.points
    side = head_end(mesh, axes)
    upper = points[:, up] >= np.median(points[:, up])
    candidates = np.flatnonzero(upper)
    return points[candidates[np.argmax(side * points[candidates, along])]], side


def nearest_point(points, target):
    """The id of the point of ``points`` nearest to ``target``."""
    return int(np.argmin(np.linalg.norm(points - target, axis=1)))


def bump(control, target, direction, amount):
    """Push the refined control point nearest ``target`` along ``direction``.

    Its neighbours along the edges move half as far, for a smooth bump. ``amount`` is a
    fraction of the control mesh's diagonal. Return the moved points and the ids of the moved
    control points (the nearest first).
    """
    k = nearest_point(control.points, target)
    neighbours = set()
    for face in control.irregular_faces:
        face = list(face)
        if k in face:
            i = face.index(k)
            neighbours.update((face[i - 1], face[(i + 1) % len(face)]))
    offset = amount * control.length * np.asarray(direction, dtype=float)
    moved = control.points.copy()
    moved[k] += offset
    for j in sorted(neighbours):
        moved[j] += 0.5 * offset
    return moved, [k, *sorted(neighbours)]


def timed(function, *args, **keywords):
    """Return ``function(*args, **keywords)`` and the time it took, in milliseconds."""
    start = time.perf_counter()
    result = function(*args, **keywords)
    return result, 1000.0 * (time.perf_counter() - start)


def common_bounds(meshes):
    """The bounds (x_min, x_max, y_min, y_max, z_min, z_max) holding all ``meshes``."""
    bounds = np.array([mesh.bounds for mesh in meshes]).reshape(-1, 3, 2)
    return np.column_stack([bounds[:, :, 0].min(axis=0), bounds[:, :, 1].max(axis=0)]).ravel()


def camera_position(bounds, axes):
    """A camera looking at ``bounds`` from the front and aside, a little from above."""
    across, up, along = axes
    center = 0.5 * (bounds[0::2] + bounds[1::2])
    direction = np.zeros(3)
    view_up = np.zeros(3)
    view_up[up] = 1.0
    direction[across], direction[up], direction[along] = 1.3, 0.5, -0.7
    size = np.linalg.norm(bounds[1::2] - bounds[0::2])
    return [tuple(center + size * direction), tuple(center), tuple(view_up)]


def add_scene(plotter, scene):
    """Draw one scene: the object (one color or colored by influence) and its control mesh."""
    mesh, control = scene["mesh"], scene["control"]
    if scene.get("scalars") is None:
        plotter.add_mesh(mesh, color="lightgrey", smooth_shading=True)
    else:
        plotter.add_mesh(
            mesh, scalars=scene["scalars"], clim=scene["clim"], cmap="magma_r",
            smooth_shading=True, show_scalar_bar=False, below_color="lightgrey",
        )
    if control is not None:
        plotter.add_mesh(control, style="wireframe", color="black", line_width=1.0,
                         opacity=0.6)
        plotter.add_mesh(control.points, color="crimson", point_size=5,
                         render_points_as_spheres=True)
    highlighted = scene.get("highlight")
    if highlighted is not None and len(highlighted):
        plotter.add_mesh(pv.PolyData(highlighted), color="gold", point_size=11,
                         render_points_as_spheres=True)
    plotter.add_text(scene["title"], position="upper_left", font_size=11, color="black")


def place_camera(plotter, bounds, axes):
    """Point the current panel's camera at ``bounds``, the same view in every panel."""
    plotter.camera_position = camera_position(bounds, axes)
    plotter.reset_camera(bounds=bounds)
    plotter.camera.zoom(1.15)


def save_picture(path, scenes, bounds, axes, off_screen=True, show=False):
    """Render ``scenes`` side by side (at most three per row) into ``path``."""
    columns = min(3, len(scenes))
    rows = -(-len(scenes) // columns)
    plotter = pv.Plotter(shape=(rows, columns), off_screen=off_screen and not show,
                         window_size=(560 * columns, 480 * rows), border=len(scenes) > 1)
    plotter.set_background("white")
    for index, scene in enumerate(scenes):
        plotter.subplot(*divmod(index, columns))
        add_scene(plotter, scene)
        place_camera(plotter, bounds, axes)
    if show:
        plotter.show(screenshot=path)
    else:
        plotter.screenshot(path)
        plotter.close()


def main():
    """Bend, refine, edit locally; print the figures and write the pictures."""
    arguments = parse_arguments()
    rerun_under_xvfb_without_display()
    off_screen = arguments.off_screen or not arguments.show or not os.environ.get("DISPLAY")
    pv.OFF_SCREEN = off_screen
    arguments.output_dir.mkdir(parents=True, exist_ok=True)

    mesh, name, up = load_object(arguments.mesh, arguments.up)
    control = box_control_mesh(mesh, arguments.divisions, arguments.margin)
    axes = frame(control.points, up)
    diagonal = mesh.length
    print(f"object:            {name}, {mesh.n_points} points, {mesh.n_cells} cells")
    print(f"coarse control:    {control.n_points} points, {control.n_cells} quads, "
          f"{SCHEME} level {arguments.level}")

    # Stage 1: the global bend with the coarse control mesh.
    # The paper's nearest rule: a control point's influence is local, so the finer level's is
    # smaller (the volume default spreads every influence over the whole box).
    binding, bind_ms = timed(subdivffd.bind, mesh, control, SCHEME, arguments.level,
                             binding="nearest")
    bent_control = control.copy()
    bent_control.points = bend_ends_up(control.points, axes, arguments.bend)
    bent, deform_ms = timed(binding.deform, bent_control)
    print(f"1 bend:            bind {bind_ms:.1f} ms, deform {deform_ms:.2f} ms, largest "
          f"motion {100 * np.linalg.norm(bent.points - mesh.points, axis=1).max() / diagonal:.1f}"
          " % of the diagonal")

    # Stage 2: refine the bent control mesh and bind the bent object to it.
    refined, refine_ms = timed(binding.refine)
    same = refined.deform(refined.control)
    error = np.linalg.norm(same.points - bent.points, axis=1).max()
    print(f"2 refine:          {refined.control.n_points} points, {refined.control.n_cells} "
          f"quads, level {refined.level}; refine and bind {refine_ms:.1f} ms; the object moved "
          f"by {error / diagonal:.2g} of the diagonal")

    # Stage 3: a local bump: a few refined control points in front of the snout pulled out.
    target, side = snout(bent, axes)
    direction = np.zeros(3)
    direction[axes[2]] = side
    edited_points, edited_ids = bump(refined.control, target, direction, arguments.bump)
    edited_control = refined.control.copy()
    edited_control.points = edited_points
    edited, edit_ms = timed(refined.deform, edited_control)
    motion = np.linalg.norm(edited.points - same.points, axis=1)
    print(f"3 edit:            {len(edited_ids)} refined control points moved, deform "
          f"{edit_ms:.2f} ms; {int((motion > 0).sum())} of {mesh.n_points} object points "
          f"moved, {int((motion > 1e-3 * diagonal).sum())} by more than 0.1 % of the diagonal")

    # Influence regions: the edited refined control point, and the coarse one nearest the
    # snout.
    k_fine = edited_ids[0]
    k_coarse = nearest_point(bent_control.points, target)
    coarse_colored = binding.influence(k_coarse)
    fine_colored = refined.influence(k_fine)
    coarse_region = int((coarse_colored["FFDInfluence"] > 0).sum())
    fine_region = int((fine_colored["FFDInfluence"] > 0).sum())
    print(f"influence region:  coarse control point {k_coarse}: {coarse_region} points "
          f"({100 * coarse_region / mesh.n_points:.1f} %); refined control point {k_fine}: "
          f"{fine_region} points ({100 * fine_region / mesh.n_points:.1f} %)")

    # The rest pose and the coarse influence are seen at rest, the rest bent.
    clim = (1e-6, max(coarse_colored["FFDInfluence"].max(), fine_colored["FFDInfluence"].max()))
    scenes = [
        {"mesh": mesh, "control": control, "title": "0  rest, coarse control mesh"},
        {"mesh": bent, "control": bent_control, "title": "1  global bend (coarse)"},
        {"mesh": same, "control": refined.control, "title": "2  refined control mesh"},
        {"mesh": edited, "control": edited_control, "title": "3  local edit (refined)",
         "highlight": edited_control.points[edited_ids]},
    ]
    influence_scenes = [
        {"mesh": coarse_colored, "control": None, "scalars": "FFDInfluence", "clim": clim,
         "title": f"influence, coarse point {k_coarse}: {coarse_region} pts",
         "highlight": control.points[[k_coarse]]},
        {"mesh": fine_colored, "control": None, "scalars": "FFDInfluence", "clim": clim,
         "title": f"influence, refined point {k_fine}: {fine_region} pts",
         "highlight": refined.control.points[[k_fine]]},
    ]
    bounds = common_bounds([control, bent_control, edited_control])
    outputs = []
    for picture, scene in zip(STAGE_PICTURES, scenes):
        outputs.append(arguments.output_dir / picture)
        save_picture(outputs[-1], [scene], bounds, axes)
    outputs.append(arguments.output_dir / INFLUENCE_PICTURE)
    save_picture(outputs[-1], influence_scenes, bounds, axes)
    outputs.append(arguments.output_dir / OVERVIEW_PICTURE)
    save_picture(outputs[-1], scenes[:2] + scenes[2:] + influence_scenes, bounds, axes,
                 off_screen=off_screen, show=arguments.show and not off_screen)
    print()
    for path in outputs:
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
