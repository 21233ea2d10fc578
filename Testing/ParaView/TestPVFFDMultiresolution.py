# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of multiresolution editing and influence regions with the SubdivisionFFD plugin.

Usage: pvpython TestPVFFDMultiresolution.py --plugin-file <path to SubdivisionFFD.so>

Builds the paper's multiresolution chain (section 3.5) out of proxies, Catmull-Clark, level L:

    coarse control -> FFDControlSurface(L) -> FFDBind(Input=sphere)
    moved coarse control (Calculator) -> FFDControlSurface(L) -> FFDDeform(Input=bind)
    refined control = FFDControlSurface(Input=moved coarse control, OutputTriangles=0, Level=1)
    refined control -> FFDControlSurface(L-1) -> FFDBind(Input=FFDDeform)
    moved refined control (Calculator moving one point) -> FFDControlSurface(L-1)
                                                         -> FFDDeform(Input=refined bind)

and checks, on the fetched data:
- InfluenceControlPoint exists on FFDBind, defaults to -1 (no FFDInfluence array) and, when
  set, gives FFDInfluence with values in [0, 1], positive near the control point;
- the refined control mesh is polygons (quads), with more points than the coarse one;
- identity: the refined binding deformed by its own control mesh is the coarse deformed object
  (1e-9 of the diagonal), the global edit is kept;
- the local edit of one refined control point moves every point it influences, moves few points
  (far fewer than the coarse edit), none far from the control point, and the points with zero
  influence (which can only turn with the surface normals) much less than the edited region;
- the refined control point's influence region is smaller than a coarse one's.
Every check prints ok or FAIL; the exit status is 1 if any failed.
"""

import builtins
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager

# The tests' shared helpers live beside them.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import (  # noqa: E402
    Checker,
    diagonal,
    distance,
    get_points,
    plugin_argument_parser,
)


LEVEL = 3


def parse_arguments():
    args, _ = plugin_argument_parser(__doc__.splitlines()[0]).parse_known_args()
    return args


def point_array(data, name):
    array = data.GetPointData().GetArray(name)
    if array is None:
        return None
    return [array.GetValue(i) for i in range(array.GetNumberOfTuples())]


def fetch(proxy):
    """The output of ``proxy`` (rank 0's under mpiexec; these sources are not split)."""
    return servermanager.Fetch(proxy, 0)


def main():
    args = parse_arguments()
    checker = Checker()
    try:
        LoadPlugin(args.plugin_file, ns=globals())
    except Exception as error:
        print("FAIL LoadPlugin(%r): %s" % (args.plugin_file, error))
        return 1
    print("ok   LoadPlugin(%r)" % args.plugin_file)

    # Coarse control mesh: a 2x2x2 cube (its 8 corners shared by the six quads, after Clean)
    # refined once by the plugin itself: 24 quads on 26 points.
    cube = Clean(Input=Box(XLength=2.0, YLength=2.0, ZLength=2.0))
    control = FFDControlSurface(Input=cube, Scheme="Catmull-Clark", Level=1, OutputTriangles=0)
    sphere = Sphere(Radius=0.7, ThetaResolution=48, PhiResolution=32)
    surface = FFDControlSurface(Input=control, Scheme="Catmull-Clark", Level=LEVEL)
    bind = FFDBind(Input=sphere, Surface=surface, BindingMode="Nearest")  # local: its influence

    prop = bind.GetProperty("InfluenceControlPoint")
    checker.check(prop is not None, "FFDBind has the property InfluenceControlPoint")
    checker.check(bind.InfluenceControlPoint == -1,
                  "InfluenceControlPoint defaults to -1 (got %r)" % bind.InfluenceControlPoint)
    domain = prop.GetDomain("range") if prop is not None else None
    checker.check(domain is not None and domain.GetMinimum(0) == -1,
                  "InfluenceControlPoint has a range domain starting at -1")
    checker.check(bool(prop.GetDocumentation().GetDescription().strip()),
                  "InfluenceControlPoint is documented")
    sphere_points = get_points(fetch(sphere))
    checker.check(point_array(fetch(bind), "FFDInfluence") is None,
                  "no FFDInfluence array while InfluenceControlPoint is -1")

    # The coarse, global edit: lift the +x end of the cube (the object bends up at one end).
    moved = Calculator(Input=control)
    moved.CoordinateResults = 1
    moved.Function = "coords + 0.4*kHat*(coordsX>0)*coordsX"
    moved_surface = FFDControlSurface(Input=moved, Scheme="Catmull-Clark", Level=LEVEL)
    deform = FFDDeform(Input=bind, Surface=moved_surface)
    deformed_data = fetch(deform)
    deformed = get_points(deformed_data)
    diag = diagonal(deformed_data)
    lift = builtins.max(d[2] - s[2] for d, s in zip(deformed, sphere_points))
    checker.check(lift > 0.1, "the coarse edit bends the object (largest lift %.3g)" % lift)

    # Refine the moved coarse control mesh once: the level-1 quads of Catmull-Clark.
    refined = FFDControlSurface(Input=moved, Scheme="Catmull-Clark", Level=1, OutputTriangles=0)
    refined_data = fetch(refined)
    polys = refined_data.GetPolys()
    sizes = set()
    cell = vtk_id_list()
    for i in range(refined_data.GetNumberOfCells()):
        refined_data.GetCellPoints(i, cell)
        sizes.add(cell.GetNumberOfIds())
    checker.check(
        refined_data.GetNumberOfPoints() == 98 and polys.GetNumberOfCells() == 96
        and sizes == {4},
        "the refined control mesh is 96 quads on 98 points (got %d cells of sizes %s on %d "
        "points)" % (polys.GetNumberOfCells(), sorted(sizes), refined_data.GetNumberOfPoints()),
    )

    # Bind the deformed object to the refined control mesh, one level lower.
    refined_surface = FFDControlSurface(Input=refined, Scheme="Catmull-Clark", Level=LEVEL - 1)
    refined_bind = FFDBind(Input=deform, Surface=refined_surface, BindingMode="Nearest")
    identity = FFDDeform(Input=refined_bind, Surface=refined_surface)
    same = get_points(fetch(identity))
    error = builtins.max(distance(a, b) for a, b in zip(same, deformed))
    checker.check(
        len(same) == len(deformed) and error <= 1e-9 * diag,
        "identity of the refined binding gives the coarse deformed object (max error %.3g, "
        "%.3g of the diagonal)" % (error, error / diag),
    )

    # The refined control point to edit: the one nearest the top of the lifted end.
    refined_points = get_points(refined_data)
    k = builtins.max(range(len(refined_points)),
                     key=lambda i: refined_points[i][2] + 0.5 * refined_points[i][0])
    x0, y0, z0 = refined_points[k]
    others = builtins.min(distance(refined_points[k], p)
                          for i, p in enumerate(refined_points) if i != k)
    eps = 0.25 * others
    edited = Calculator(Input=refined)
    edited.CoordinateResults = 1
    edited.Function = (
        "coords + 0.3*kHat*(abs(coordsX-(%.17g))<%.17g)*(abs(coordsY-(%.17g))<%.17g)"
        "*(abs(coordsZ-(%.17g))<%.17g)" % (x0, eps, y0, eps, z0, eps)
    )
    edited_data = fetch(edited)
    moved_ids = [i for i in range(len(refined_points))
                 if distance(edited_data.GetPoint(i), refined_points[i]) > 0.0]
    checker.check(moved_ids == [k], "the Calculator moves refined control point %d only "
                  "(moved %s)" % (k, moved_ids))
    edited_surface = FFDControlSurface(Input=edited, Scheme="Catmull-Clark", Level=LEVEL - 1)
    local = FFDDeform(Input=refined_bind, Surface=edited_surface)
    local_points = get_points(fetch(local))
    motion = [distance(a, b) for a, b in zip(local_points, same)]

    # Its influence region, through the property.
    influence_bind = FFDBind(Input=deform, Surface=refined_surface, InfluenceControlPoint=k,
                            BindingMode="Nearest")
    influence = point_array(fetch(influence_bind), "FFDInfluence")
    checker.check(influence is not None and len(influence) == len(same),
                  "FFDInfluence is written when InfluenceControlPoint is set")
    if influence is None:
        influence = [0.0] * len(same)
    low, high = builtins.min(influence), builtins.max(influence)
    checker.check(low >= 0.0 and 0.0 < high <= 1.0,
                  "FFDInfluence is in [0, 1] (range %.3g to %.3g)" % (low, high))
    region = [i for i, w in enumerate(influence) if w > 0.0]
    moved_points = [i for i, m in enumerate(motion) if m > 0.0]
    checker.check(builtins.all(motion[i] > 0.0 for i in region),
                  "the local edit moves every point the control point influences (%d)"
                  % len(region))
    checker.check(0 < len(moved_points) < 0.25 * len(same),
                  "the local edit moves few points (%d of %d)" % (len(moved_points), len(same)))
    far = [i for i, p in enumerate(same) if distance(p, refined_points[k]) > 1.5]
    checker.check(len(far) > len(same) // 4 and builtins.all(motion[i] == 0.0 for i in far),
                  "no point far from the control point moves (%d far points)" % len(far))
    largest = builtins.max(motion)
    outside = builtins.max([motion[i] for i, w in enumerate(influence) if w == 0.0] or [0.0])
    checker.check(
        outside < 0.5 * largest,
        "points with zero influence move much less (at most %.3g) than the region (%.3g)"
        % (outside, largest),
    )
    coarse_motion = [distance(a, b) for a, b in zip(deformed, sphere_points)]
    coarse_moved = builtins.sum(1 for m in coarse_motion if m > 1e-12)
    checker.check(len(moved_points) < coarse_moved,
                  "the refined edit moves fewer points (%d) than the coarse one (%d)"
                  % (len(moved_points), coarse_moved))

    # A coarse control point's region is larger (paper figures 15 and 22).
    coarse_points = get_points(fetch(control))
    corner = builtins.max(range(len(coarse_points)),
                          key=lambda i: coarse_points[i][2] + 0.5 * coarse_points[i][0])
    coarse_bind = FFDBind(Input=sphere, Surface=surface, InfluenceControlPoint=corner,
                          BindingMode="Nearest")
    coarse_influence = point_array(fetch(coarse_bind), "FFDInfluence") or []
    coarse_region = builtins.sum(1 for w in coarse_influence if w > 0.0)
    checker.check(0 < len(region) < coarse_region,
                  "the refined region (%d points) is smaller than the coarse one (%d)"
                  % (len(region), coarse_region))

    # An id out of range is an error: an empty output, not a crash.
    coarse_bind.InfluenceControlPoint = len(coarse_points)
    try:
        empty = fetch(coarse_bind).GetNumberOfPoints()
    except Exception:  # some versions raise on a failed update
        empty = 0
    checker.check(empty == 0, "InfluenceControlPoint beyond the control points gives an "
                  "empty output")

    return checker.summary()


def vtk_id_list():
    from paraview.vtk import vtkIdList
    return vtkIdList()


if __name__ == "__main__":
    status = main()
    if status:
        sys.exit(status)
