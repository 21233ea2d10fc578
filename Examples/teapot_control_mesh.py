# SPDX-License-Identifier: BSD-3-Clause
"""Build the paper's teapot control mesh from its parts, then deform the teapot with it.

The recipe of the paper's section 3.1 and figure 8 (Feng et al. 2005), for an object that is not
one manifold mesh (the Utah teapot is several open pieces), with ``subdivffd``'s tools:

1. body: a generatrix is fitted to the body's profile (the largest distance from the vertical
   axis in a few height bands, a little outside, both ends on the axis) and revolved
   (``revolution_control_mesh``, 8 sections): a closed mesh with poles;
2. spout: the body faces where the spout leaves the body are extruded in a few steps along the
   spout (``extrude_faces``); each extruded copy of them is then placed across the spout's
   centre line and sized to the spout;
3. handle: a small closed profile is swept along the handle's centre line
   (``sweep_control_mesh``, capped), its ends carried into the body;
4. union: body with spout, and handle, united by CGAL corefinement (``vtkFFDBooleanUnion``),
   checked with ``check_control_mesh``: one closed, valid mesh. The handle joins the body at
   both ends, so the union has a hole through it (genus 1, Euler characteristic 0), like the
   teapot.

The teapot is then bound to the union's Loop subdivision surface and deformed by moving
control points of one part at a time: the spout is lifted and bent up, the top of the body
widened, the handle raised; the bottom of the body does not move.

The teapot comes from ``../shared/data/teapot.obj`` next to the checkout (``--teapot`` names
another file, in the same frame: y up, spout towards +x, handle towards -x); without it, a
stand-in made with pyvista (an ellipsoid body, a lid knob, a tube spout and a tube handle) is
used. The script prints the figures (control mesh sizes, Euler characteristic, how far the
teapot lies from the control surface, bind and deform times, largest displacement) and writes
``teapot_pieces.png`` (the pieces and their union around the teapot), ``teapot_deform.png``
(before and after) and ``teapot_recipe.png`` (both) to ``Examples/output/`` unless
``--output-dir`` says otherwise. Without an X display it re-runs itself under ``xvfb-run``.

Run from the repository root, after ``Scripts/setup.sh``::

    .venv/bin/python Examples/teapot_control_mesh.py
    .venv/bin/python Examples/teapot_control_mesh.py --teapot none   # the stand-in
"""

import argparse
import os
import shutil
import sys
import time
from pathlib import Path

import numpy as np
import pyvista as pv

import subdivffd

REPO_ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUTPUT_DIR = REPO_ROOT / "Examples" / "output"
UTAH_TEAPOT = REPO_ROOT.parent / "shared" / "data" / "teapot.obj"
UP = np.array([0.0, 1.0, 0.0])
SECTIONS = 8          # copies of the generatrix about the axis
LEVELS = 7            # generatrix points between the poles
SPOUT_STEPS = 3       # extrusions along the spout
HANDLE_POINTS = 7     # path points on the handle, before its ends are carried into the body
PROFILE_POINTS = 6    # points of the handle's profile
SCHEME, LEVEL = "loop", 2


def parse_arguments():
    """Return the command-line arguments."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--teapot", type=Path, default=UTAH_TEAPOT,
                        help="teapot mesh (default ../shared/data/teapot.obj); a missing file "
                             "gives the generated stand-in")
    parser.add_argument("--output-dir", type=Path, default=DEFAULT_OUTPUT_DIR,
                        help="where the PNGs go")
    parser.add_argument("--off-screen", action="store_true", help="never open a window")
    return parser.parse_args()


def rerun_under_xvfb_without_display():
    """Re-run this script under xvfb-run without an X display (VTK's X11 window needs one)."""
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


# --- The teapot ----------------------------------------------------------------------------------

def stand_in_teapot():
    """A teapot-like object in the Utah teapot's frame (y up, spout +x, handle -x), 4 pieces."""
    body = pv.ParametricEllipsoid(2.0, 1.25, 2.0, u_res=48, v_res=32).translate((0, 1.25, 0))
    knob = pv.Sphere(radius=0.3, center=(0.0, 2.6, 0.0))
    spout = pv.Spline([(1.5, 0.9, 0), (2.3, 1.15, 0), (2.8, 1.8, 0), (3.3, 2.3, 0)], 40)
    handle = pv.Spline([(-1.5, 2.0, 0), (-2.5, 2.15, 0), (-3.0, 1.5, 0), (-2.7, 0.9, 0),
                        (-1.6, 0.6, 0)], 50)
    pieces = [body, knob, spout.tube(radius=0.25, n_sides=16),
              handle.tube(radius=0.15, n_sides=12)]
    return pv.merge([piece.triangulate() for piece in pieces])


def load_teapot(path):
    """The teapot at ``path`` and its name, or the stand-in when the file is missing."""
    if path is not None and path.is_file():
        mesh = pv.read(path)
        mesh = mesh.combine() if isinstance(mesh, pv.MultiBlock) else mesh
        if not isinstance(mesh, pv.PolyData):
            mesh = mesh.extract_surface(algorithm="dataset_surface")
        return mesh, path.name
    return stand_in_teapot(), "stand-in (pyvista)"


def body_profile(points, bands):
    """Largest distance from the y axis in ``bands`` height bands, away from spout and handle.

    Only points more than about 37 degrees away from the x-y plane count, so the spout (+x) and
    the handle (-x) do not widen the body. Returns the band centres and radii.
    """
    radius = np.hypot(points[:, 0], points[:, 2])
    side = np.abs(points[:, 2]) > 0.6 * radius
    edges = np.linspace(points[:, 1].min(), points[:, 1].max(), bands + 1)
    heights, radii = [], []
    for low, high in zip(edges[:-1], edges[1:]):
        band = (points[:, 1] >= low) & (points[:, 1] <= high)
        if (band & side).any():
            heights.append(0.5 * (low + high))
            radii.append(radius[band & side].max())
    return np.array(heights), np.array(radii)


def split_parts(points):
    """Points of the spout and of the handle: off the body's profile, on the +x and -x side."""
    heights, radii = body_profile(points, 24)
    size = np.ptp(points, axis=0).max()
    radius = np.hypot(points[:, 0], points[:, 2])
    outside = radius > np.interp(points[:, 1], heights, radii) + 0.01 * size
    return points[outside & (points[:, 0] > 0)], points[outside & (points[:, 0] < 0)]


# --- 1. The body: a revolution mesh --------------------------------------------------------------

def simplify(polyline, count):
    """Douglas-Peucker by count: the ends and ``count`` more points of ``polyline``, each time the
    one farthest from the simplified line, so corners are kept first."""
    keep = [0, len(polyline) - 1]
    for _ in range(count):
        keep.sort()
        best, best_gap = None, -1.0
        for start, end in zip(keep[:-1], keep[1:]):
            if end - start < 2:
                continue
            chord = polyline[end] - polyline[start]
            offsets = polyline[start + 1:end] - polyline[start]
            cross = chord[0] * offsets[:, 1] - chord[1] * offsets[:, 0]
            gaps = np.abs(cross) / np.linalg.norm(chord)
            if gaps.max() > best_gap:
                best, best_gap = start + 1 + int(gaps.argmax()), gaps.max()
        if best is None:
            break
        keep.append(best)
    return polyline[sorted(keep)]


def fit_generatrix(points, pad):
    """Generatrix of the body: its profile simplified to LEVELS points, ``pad`` outside, poles.

    The profile (radius against height) is the largest distance from the axis in 24 height
    bands (:func:`body_profile`) between poles at the lowest and highest point; LEVELS of its
    points are kept (:func:`simplify`), moved ``pad`` away from the axis, and the poles ``pad``
    beyond the ends. The points lie in the x-y half plane turned by half a section about y, so
    a face (not an edge) of the revolution mesh faces the spout.
    """
    low, high = points[:, 1].min(), points[:, 1].max()
    heights, radii = body_profile(points, 24)
    profile = np.vstack([[0.0, low], np.column_stack([radii, heights]), [0.0, high]])
    kept = simplify(profile, LEVELS)
    kept[1:-1, 0] += pad
    kept[0, 1] -= pad
    kept[-1, 1] += pad
    angle = np.pi / SECTIONS
    direction = np.array([np.cos(angle), 0.0, np.sin(angle)])
    return np.array([r * direction + h * UP for r, h in kept])


# --- 2. The spout: extruded faces ----------------------------------------------------------------

def centre_line_along_x(points, count):
    """Centroids of ``points`` in ``count`` slabs along x: the centre line of the spout."""
    edges = np.linspace(points[:, 0].min(), points[:, 0].max(), count + 1)
    line = []
    for low, high in zip(edges[:-1], edges[1:]):
        slab = points[(points[:, 0] >= low) & (points[:, 0] <= high)]
        if len(slab):
            line.append(np.r_[slab.mean(axis=0), np.abs(slab[:, 2] - slab[:, 2].mean()).max()])
    return np.array(line)   # x, y, z, half width in z


def resample(polyline, count):
    """``count`` points evenly spaced by arc length along ``polyline`` (its ends kept)."""
    lengths = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(polyline[:, :3], axis=0), axis=1))]
    targets = np.linspace(0.0, lengths[-1], count)
    return np.column_stack([np.interp(targets, lengths, column) for column in polyline.T])


def rotation_between(a, b):
    """The smallest rotation matrix taking unit vector ``a`` to unit vector ``b``."""
    axis, cosine = np.cross(a, b), float(np.dot(a, b))
    if np.linalg.norm(axis) < 1e-12:
        return np.eye(3)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + k + k @ k / (1.0 + cosine)


def spout_faces(body, spout_points):
    """Ids of the body faces facing +x whose height band overlaps the spout's root."""
    x = spout_points[:, 0]
    root = spout_points[x < x.min() + 0.1 * np.ptp(x)]
    root_low, root_high = root[:, 1].min(), root[:, 1].max()
    faces = []
    for face_id in range(body.n_cells):
        corners = body.get_cell(face_id).points
        centre = corners.mean(axis=0)
        if centre[0] <= 0 or abs(np.arctan2(centre[2], centre[0])) > np.pi / SECTIONS:
            continue
        low, high = corners[:, 1].min(), corners[:, 1].max()
        if min(high, root_high) - max(low, root_low) > 0.25 * (high - low):
            faces.append(face_id)
    return faces


def extrude_spout(body, spout_points, pad):
    """Extrude the spout's root faces SPOUT_STEPS times along the spout, then fit each copy.

    Each extrusion moves the faces along the next step of the spout's centre line and adds a
    ring of side quads; the moved faces' points are then placed across the centre line there
    (turned from the root's normal onto the local tangent) and scaled to the spout's width plus
    ``pad``. Returns the mesh, the face ids and the point ids of each copy, root first.
    """
    faces = spout_faces(body, spout_points)

    def corners(mesh):
        return np.concatenate([mesh.get_cell(face).point_ids for face in faces])

    root_ids = corners(body)
    root = body.points[np.unique(root_ids)]
    root_centre = root.mean(axis=0)
    normal = np.zeros(3)
    for face in faces:   # Newell's normal of each face, summed
        polygon = body.get_cell(face).points
        normal += np.cross(polygon, np.roll(polygon, -1, axis=0)).sum(axis=0)
    normal /= np.linalg.norm(normal)
    line = centre_line_along_x(spout_points, 8)
    line = line[line[:, 0] > root_centre[0]]
    tip = line[-1].copy()
    tip[:3] += pad * (line[-1, :3] - line[-2, :3]) / np.linalg.norm(line[-1, :3] - line[-2, :3])
    start = np.r_[root_centre, np.abs(root[:, 2]).max()]
    path = resample(np.vstack([start, line, tip]), SPOUT_STEPS + 1)
    tangents = np.diff(path[:, :3], axis=0)
    tangents = np.vstack([tangents[:-1] + tangents[1:], tangents[-1]])
    tangents /= np.linalg.norm(tangents, axis=1)[:, None]
    rings = [np.unique(root_ids)]
    mesh = body
    for step in range(1, SPOUT_STEPS + 1):
        move = path[step, :3] - path[step - 1, :3]
        mesh = subdivffd.extrude_faces(mesh, faces, distance=np.linalg.norm(move),
                                       direction=move)
        ids = corners(mesh)
        rotation = rotation_between(normal, tangents[step - 1])
        scale = (path[step, 3] + pad) / path[0, 3]
        offsets = body.points[root_ids] - root_centre
        mesh.points[ids] = path[step, :3] + scale * offsets @ rotation.T
        rings.append(np.unique(ids))
    return mesh, faces, rings


# --- 3. The handle: a swept mesh -----------------------------------------------------------------

def handle_path(handle_points, generatrix):
    """The handle's centre line: centroids in angle sectors about its middle, ends in the body.

    Angles are taken in the x-y plane about the handle's centroid, from the -x direction, so the
    handle's gap (towards the body) is at +-180 degrees. The end points are carried
    horizontally into the body, to 70 % of the generatrix's radius at their height.
    """
    centre = handle_points.mean(axis=0)
    offset = handle_points - centre
    angle = np.arctan2(offset[:, 1], -offset[:, 0])
    edges = np.linspace(angle.min(), angle.max(), HANDLE_POINTS + 1)
    line = []
    for low, high in zip(edges[:-1], edges[1:]):
        sector = handle_points[(angle >= low) & (angle <= high)]
        if len(sector):
            line.append(sector.mean(axis=0))
    line = np.array(line)
    line[:, 2] = 0.0
    rim = generatrix[1:-1]
    rim_radius = np.hypot(rim[:, 0], rim[:, 2])
    ends = []
    for end in (line[0], line[-1]):
        inside = 0.7 * np.interp(end[1], rim[:, 1], rim_radius)
        ends.append(np.array([-inside, end[1], 0.0]))
    return np.vstack([ends[0], line, ends[1]])


def distance_to_polyline(points, polyline):
    """Distance of each of ``points`` to the nearest segment of ``polyline``."""
    start, end = polyline[:-1], polyline[1:]
    along = end - start
    offset = points[:, None, :] - start[None, :, :]
    t = np.clip(np.sum(offset * along, axis=2) / np.sum(along * along, axis=1), 0.0, 1.0)
    nearest = start[None, :, :] + t[:, :, None] * along[None, :, :]
    return np.min(np.linalg.norm(points[:, None, :] - nearest, axis=2), axis=1)


def handle_profile(handle_points, path, pad):
    """An ellipse of PROFILE_POINTS points across the path's start: the handle's section + pad.

    Its half width (along z) is the handle's; its half thickness (in the x-y plane of the path)
    that of the handle's points near the x-y plane, measured from the centre line.
    """
    half_width = np.abs(handle_points[:, 2]).max()
    flat = handle_points[np.abs(handle_points[:, 2]) < 0.3 * half_width]
    half_thickness = np.percentile(distance_to_polyline(flat, path[1:-1]), 90)
    tangent = (path[1] - path[0]) / np.linalg.norm(path[1] - path[0])
    across = np.cross(tangent, [0.0, 0.0, 1.0])
    t = np.linspace(0.0, 2.0 * np.pi, PROFILE_POINTS, endpoint=False)
    return (path[0] + np.outer((half_thickness + pad) * np.cos(t), across)
            + np.outer((half_width + pad) * np.sin(t), [0.0, 0.0, 1.0]))


# --- 4. The union --------------------------------------------------------------------------------

def boolean_union(first, second):
    """The union of two closed control meshes (vtkFFDBooleanUnion); raise if it fails."""
    union = subdivffd.vtkFFDBooleanUnion()
    union.SetInputData(0, first)
    union.SetSourceData(second)
    union.Update()
    result = pv.wrap(union.GetOutput()).copy(deep=True)
    if result.n_cells == 0:
        raise RuntimeError("the Boolean union failed (see the VTK error above)")
    return result, union.GetNumberOfIntersectionEdges()


def timed(function, *args, **keywords):
    """Return ``function(*args, **keywords)`` and the time it took, in milliseconds."""
    start = time.perf_counter()
    result = function(*args, **keywords)
    return result, 1000.0 * (time.perf_counter() - start)


def build_control_mesh(teapot):
    """The pieces and the union: a dict of meshes and facts for the printout and pictures."""
    points = teapot.points
    size = np.linalg.norm(np.ptp(points, axis=0))
    pad = 0.015 * size
    spout_points, handle_points = split_parts(points)
    generatrix = fit_generatrix(points, pad)
    body = subdivffd.revolution_control_mesh(generatrix, (0, 0, 0), UP, sections=SECTIONS)
    with_spout, faces, rings = extrude_spout(body, spout_points, pad)
    path = handle_path(handle_points, generatrix)
    handle = subdivffd.sweep_control_mesh(handle_profile(handle_points, path, pad), path)
    union, curve_edges = boolean_union(with_spout, handle)
    return dict(generatrix=generatrix, body=body, with_spout=with_spout, spout_faces=faces,
                spout_rings=rings, handle_path=path, handle=handle, union=union,
                curve_edges=curve_edges, spout_points=spout_points, handle_points=handle_points)


# --- 5. Binding and deformation ------------------------------------------------------------------

def matching(points, candidates, tolerance):
    """Mask of ``points`` that coincide (within ``tolerance``) with one of ``candidates``."""
    if len(candidates) == 0:
        return np.zeros(len(points), dtype=bool)
    gaps = np.linalg.norm(points[:, None, :] - candidates[None, :, :], axis=2)
    return gaps.min(axis=1) <= tolerance


def rotation_about_z(angle):
    """Rotation matrix by ``angle`` radians about the z axis."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def edit_control_points(parts, size):
    """Move the union's control points part by part; return the moved points and the edits.

    Spout: the extruded copies turn up about the spout's root, each about twice as far as the
    one before it (30 degrees at the tip), so the spout lifts and bends. Body: the ring of the
    widest generatrix point in the upper half (the shoulder) moves out by 30 %. Handle: its
    swept points outside the body rise, the farthest by 8 % of the teapot's diagonal. Points of
    the intersection curve and the rest of the body stay.
    """
    union = parts["union"]
    points = union.points.copy()
    tolerance = 1e-6 * size
    moved = points.copy()
    edits = {}
    rings = parts["spout_rings"]
    pivot = parts["with_spout"].points[rings[0]].mean(axis=0)
    spout = np.zeros(len(points), dtype=bool)
    for step, ring in enumerate(rings[1:], start=1):
        mask = matching(points, parts["with_spout"].points[ring], tolerance)
        angle = np.radians(30.0) * (2.0 ** step - 1.0) / (2.0 ** (len(rings) - 1) - 1.0)
        moved[mask] = pivot + (points[mask] - pivot) @ rotation_about_z(angle).T
        spout |= mask
    edits["spout"] = spout
    generatrix = parts["generatrix"]
    middle = 0.5 * (generatrix[0, 1] + generatrix[-1, 1])
    upper = [point for point in generatrix[1:-1] if point[1] > middle]
    rim_height = max(upper, key=lambda point: np.hypot(point[0], point[2]))[1]
    body = parts["body"].points
    top = matching(points, body[np.abs(body[:, 1] - rim_height) < tolerance], tolerance)
    moved[top, 0] *= 1.3
    moved[top, 2] *= 1.3
    edits["body top"] = top
    handle = matching(points, parts["handle"].points, tolerance)
    reach = -points[handle, 0]
    weight = np.clip((reach - reach.min()) / max(np.ptp(reach), 1e-12), 0.0, 1.0)
    moved[np.flatnonzero(handle), 1] += 0.08 * size * weight
    edits["handle"] = handle
    return moved, edits


def distance_to_surface(points, surface):
    """Distance of each of ``points`` to the nearest point of the triangle mesh ``surface``."""
    _, nearest = surface.find_closest_cell(points, return_closest_point=True)
    return np.linalg.norm(points - nearest, axis=1)


# --- Pictures ------------------------------------------------------------------------------------

PIECE_COLOURS = {"body": "royalblue", "spout": "darkorange", "handle": "forestgreen",
                 "union": "crimson"}


def spout_walls(parts):
    """The side quads the spout's extrusions added (cells after the body's)."""
    with_spout = parts["with_spout"]
    return with_spout.extract_cells(np.arange(parts["body"].n_cells, with_spout.n_cells))


def look_at_teapot(plotter, bounds, zoom=1.35):
    """Look at ``bounds`` from the front (+z), a little from above, y up."""
    centre = 0.5 * (np.array(bounds[0::2]) + np.array(bounds[1::2]))
    plotter.camera_position = [tuple(centre + [0.6, 1.0, 3.2]), tuple(centre), (0.0, 1.0, 0.0)]
    plotter.reset_camera(bounds=bounds)
    plotter.camera.zoom(zoom)


def for_display(teapot):
    """The teapot with its coincident points merged, so smooth shading shows no patch seams."""
    return teapot.clean(tolerance=1e-9, absolute=False)


def add_teapot(plotter, teapot, opacity=1.0, color="wheat"):
    plotter.add_mesh(for_display(teapot), color=color, smooth_shading=True, opacity=opacity)


def add_control(plotter, mesh, color, width=2.0, points=True):
    plotter.add_mesh(mesh, style="wireframe", color=color, line_width=width)
    if points:
        plotter.add_mesh(pv.PolyData(mesh.points), color=color, point_size=7,
                         render_points_as_spheres=True)


def draw_piece(plotter, row, index, teapot, parts, bounds):
    """Panel ``index`` (0 to 3) of the construction in ``row``: body, spout, handle, union."""
    titles = ("1 revolution (body)", "2 extruded faces (spout)", "3 sweep (handle)",
              "4 union: the control mesh")
    plotter.subplot(row, index)
    add_teapot(plotter, teapot, opacity=0.55)
    if index == 0:
        add_control(plotter, parts["body"], PIECE_COLOURS["body"])
        plotter.add_mesh(pv.lines_from_points(parts["generatrix"]), color="black", line_width=5)
    elif index == 1:
        add_control(plotter, parts["with_spout"], PIECE_COLOURS["body"], points=False)
        plotter.add_mesh(spout_walls(parts), color=PIECE_COLOURS["spout"], opacity=0.6,
                         show_edges=True, edge_color=PIECE_COLOURS["spout"], line_width=3)
    elif index == 2:
        add_control(plotter, parts["with_spout"], "gray", width=1.0, points=False)
        add_control(plotter, parts["handle"], PIECE_COLOURS["handle"])
        plotter.add_mesh(pv.lines_from_points(parts["handle_path"]), color="black", line_width=5)
    else:
        add_control(plotter, parts["union"], PIECE_COLOURS["union"], width=1.5)
    plotter.add_text(titles[index], font_size=11)
    look_at_teapot(plotter, bounds, zoom=1.1)


def draw_deformation(plotter, cell, teapot, control, title, bounds, displacement=None):
    """One deformation panel: the teapot (coloured by ``displacement`` when given), its control."""
    plotter.subplot(*cell)
    if displacement is None:
        add_teapot(plotter, teapot)
    else:
        coloured = teapot.copy()
        coloured.point_data["displacement"] = displacement
        plotter.add_mesh(for_display(coloured), scalars="displacement", cmap="viridis",
                         smooth_shading=True,
                         scalar_bar_args=dict(title="displacement", vertical=True,
                                              position_x=0.88, position_y=0.2, height=0.6))
    add_control(plotter, control, PIECE_COLOURS["union"], width=1.0)
    plotter.add_text(title, font_size=11)
    look_at_teapot(plotter, bounds)


def common_bounds(meshes):
    bounds = np.array([mesh.bounds for mesh in meshes]).reshape(-1, 3, 2)
    return np.column_stack([bounds[:, :, 0].min(axis=0), bounds[:, :, 1].max(axis=0)]).ravel()


def write_pictures(output_dir, teapot, parts, deformed, moved_control):
    """teapot_pieces.png, teapot_deform.png and teapot_recipe.png (all of it) in ``output_dir``."""
    union = parts["union"]
    bounds = common_bounds([teapot, union, moved_control])
    written = []

    plotter = pv.Plotter(shape=(1, 4), off_screen=True, window_size=(2000, 480), border=False)
    for column in range(4):
        draw_piece(plotter, 0, column, teapot, parts, bounds)
    plotter.link_views()
    written.append(output_dir / "teapot_pieces.png")
    plotter.screenshot(written[-1])
    plotter.close()

    displacement = np.linalg.norm(deformed.points - teapot.points, axis=1)
    bound_title = f"5 bound to its {SCHEME.capitalize()} surface, level {LEVEL}"
    scenes = [(teapot, union, bound_title, None),
              (deformed, moved_control, "6 spout bent up, shoulder widened, handle raised",
               displacement)]
    plotter = pv.Plotter(shape=(1, 2), off_screen=True, window_size=(1600, 700), border=False)
    for column, scene in enumerate(scenes):
        draw_deformation(plotter, (0, column), *scene[:3], bounds, scene[3])
    plotter.link_views()
    written.append(output_dir / "teapot_deform.png")
    plotter.screenshot(written[-1])
    plotter.close()

    plotter = pv.Plotter(shape=(2, 4), groups=[(1, slice(0, 2)), (1, slice(2, 4))],
                         row_weights=(0.4, 0.6), off_screen=True, window_size=(2000, 1100),
                         border=False)
    for column in range(4):
        draw_piece(plotter, 0, column, teapot, parts, bounds)
    for column, scene in zip((0, 2), scenes):
        draw_deformation(plotter, (1, column), *scene[:3], bounds, scene[3])
    written.append(output_dir / "teapot_recipe.png")
    plotter.screenshot(written[-1])
    plotter.close()
    return written


def main():
    """Build the control mesh, check it, bind and deform the teapot, print, draw."""
    arguments = parse_arguments()
    rerun_under_xvfb_without_display()
    arguments.output_dir.mkdir(parents=True, exist_ok=True)
    teapot, name = load_teapot(arguments.teapot)
    size = np.linalg.norm(np.ptp(teapot.points, axis=0))
    parts, build_ms = timed(build_control_mesh, teapot)
    union = parts["union"]
    report = subdivffd.check_control_mesh(union)
    if not report.ok:
        raise RuntimeError(f"the union is not a valid control mesh:\n{report}")

    binding, bind_ms = timed(subdivffd.bind, teapot, union, SCHEME, LEVEL)
    gap = distance_to_surface(teapot.points, binding.surface)
    moved_points, edits = edit_control_points(parts, size)
    deformed, deform_ms = timed(binding.deform, moved_points)
    moved_control = union.copy()
    moved_control.points = moved_points
    displacement = np.linalg.norm(deformed.points - teapot.points, axis=1)

    print(f"teapot:             {name}, {teapot.n_points} points, {teapot.n_cells} cells, "
          f"diagonal {size:.3f}")
    for label, key in (("body (revolution):", "body"), ("+ spout (extrude):", "with_spout"),
                       ("handle (sweep):", "handle")):
        print(f"{label:19} {parts[key].n_points} vertices, {parts[key].n_cells} faces")
    print(f"spout faces:        {parts['spout_faces']} extruded {SPOUT_STEPS} times")
    print(f"control mesh:       {union.n_points} vertices, {union.n_cells} triangles, "
          f"{parts['curve_edges']} edges on the intersection curve, built in {build_ms:.0f} ms")
    print(f"check:              valid {report.ok}, closed {report.closed}, "
          f"{report.n_pieces} piece(s), Euler characteristic {report.euler_characteristic} "
          f"(genus {(2 - report.euler_characteristic) // 2})")
    print(f"surface:            {binding.surface.n_cells} triangles ({SCHEME}, level {LEVEL})")
    print(f"teapot to surface:  at most {gap.max():.3f} ({gap.max() / size:.3f} of the diagonal), "
          f"median {np.median(gap):.3f}")
    print(f"bind:               {bind_ms:.1f} ms")
    print(f"deform:             {deform_ms:.1f} ms")
    for part, mask in edits.items():
        print(f"moved {part + ':':13} {int(mask.sum())} control points, by up to "
              f"{np.linalg.norm(moved_points[mask] - union.points[mask], axis=1).max():.3f}")
    print(f"largest displacement: {displacement.max():.3f} ({displacement.max() / size:.3f} "
          f"of the diagonal); {int((displacement < 1e-6 * size).sum())} of {teapot.n_points} "
          "points did not move")
    for path in write_pictures(arguments.output_dir, teapot, parts, deformed, moved_control):
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
