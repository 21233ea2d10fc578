# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the FFD Adaptive Refine proxy of the SubdivisionFFD plugin (issue 18).

Usage: pvpython TestPVFFDAdaptiveRefine.py --plugin-file <path to SubdivisionFFD.so>

A coarse sphere bound to a twice-refined box (Catmull-Clark, level 2), one box point pushed out
with FFD Move Control Points, then FFD Adaptive Refine (Input = FFD Bind, Surface = the moved
control surface, Rest Surface = the bound one). Checks, on the fetched data: the properties and
their defaults (Tolerance 0.001, MaximumLevel 4, Coarsen 0); with no translation the output is
the sphere's points and cells, and FFD Deform's points; with the bump it has more points and
cells, carries the binding arrays on every point, and its input points are where FFD Deform
puts them; Coarsen and a zero translation go back to the input mesh. Every check prints ok or
FAIL; the exit status is 1 if any failed.
"""

import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import Checker, get_points, max_distance, plugin_argument_parser  # noqa: E402


def main():
    args, _ = plugin_argument_parser(__doc__.splitlines()[0]).parse_known_args()
    checker = Checker()
    try:
        LoadPlugin(args.plugin_file, ns=globals())
    except Exception as error:
        print("FAIL LoadPlugin(%r): %s" % (args.plugin_file, error))
        return 1
    print("ok   LoadPlugin(%r)" % args.plugin_file)

    cube = Clean(Input=Box(XLength=2.6, YLength=2.6, ZLength=2.6))
    once = FFDControlSurface(Input=cube, Scheme="Catmull-Clark", Level=1, OutputTriangles=0)
    control = FFDControlSurface(Input=once, Scheme="Catmull-Clark", Level=1, OutputTriangles=0)
    sphere = Sphere(Radius=1.0, ThetaResolution=20, PhiResolution=20)
    rest = FFDControlSurface(Input=control, Scheme="Catmull-Clark", Level=2)
    bind = FFDBind(Input=sphere, Surface=rest, BindingMode="Nearest")  # refinement reads facets
    control_points = get_points(servermanager.Fetch(control))
    k = max(range(len(control_points)),
            key=lambda i: control_points[i][0] - abs(control_points[i][1])
            - abs(control_points[i][2]))
    move = FFDMoveControlPoints(Input=control, PointIds=[k], Translation=[0.0, 0.0, 0.0])
    moved = FFDControlSurface(Input=move, Scheme="Catmull-Clark", Level=2)
    refine = FFDAdaptiveRefine(Input=bind, Surface=moved, RestSurface=rest)
    deform = FFDDeform(Input=bind, Surface=moved)

    for name, value in (("Tolerance", 0.001), ("MaximumLevel", 4), ("Coarsen", 0)):
        prop = refine.GetProperty(name)
        checker.check(prop is not None and bool(prop.GetDocumentation().GetDescription().strip()),
                      "FFDAdaptiveRefine has the documented property %s" % name)
        checker.check(abs(refine.GetPropertyValue(name) - value) < 1e-15,
                      "%s defaults to %r (got %r)" % (name, value, refine.GetPropertyValue(name)))

    sphere_data = servermanager.Fetch(sphere)
    same = servermanager.Fetch(refine)
    checker.check(same.GetNumberOfPoints() == sphere_data.GetNumberOfPoints()
                  and same.GetNumberOfCells() == sphere_data.GetNumberOfCells(),
                  "no edit: the sphere's %d points and %d cells (got %d, %d)"
                  % (sphere_data.GetNumberOfPoints(), sphere_data.GetNumberOfCells(),
                     same.GetNumberOfPoints(), same.GetNumberOfCells()))

    move.Translation = [0.5, 0.0, 0.0]
    refined = servermanager.Fetch(refine)
    deformed = servermanager.Fetch(deform)
    n = sphere_data.GetNumberOfPoints()
    checker.check(refined.GetNumberOfPoints() > n
                  and refined.GetNumberOfCells() > sphere_data.GetNumberOfCells(),
                  "the bump refines the sphere: %d -> %d points"
                  % (n, refined.GetNumberOfPoints()))
    arrays = [refined.GetPointData().GetArray(name)
              for name in ("FFDTriangle", "FFDBarycentric", "FFDLocal")]
    checker.check(all(a is not None and a.GetNumberOfTuples() == refined.GetNumberOfPoints()
                      for a in arrays), "every output point carries the binding arrays")
    gap = max_distance(get_points(refined)[:n], get_points(deformed))
    checker.check(gap == 0.0, "the input points are where FFD Deform puts them (%.3g)" % gap)

    refine.Coarsen = 1
    move.Translation = [0.0, 0.0, 0.0]
    back = servermanager.Fetch(refine)
    checker.check(back.GetNumberOfPoints() == n,
                  "Coarsen and no edit: back to the sphere's %d points (got %d)"
                  % (n, back.GetNumberOfPoints()))
    return checker.summary()


if __name__ == "__main__":
    sys.exit(main())
