# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the CGAL control-mesh tools of the SubdivisionFFD plugin.

Usage: pvpython TestPVFFDCGALControlMeshTools.py --plugin-file <path to SubdivisionFFD.so>

Checks that the proxies FFDBooleanUnion and FFDAutoControlMesh exist with their documented
defaults, that the union of two overlapping spheres and the automatic control mesh of three
separate pieces are closed triangle meshes (every edge in two triangles, Euler characteristic
as expected) and that the automatic mesh drives FFDControlSurface, FFDBind and FFDDeform (no
edit: the object stays in place within 1e-9 of its diagonal). Prints ok or FAIL per check;
exit status 1 if any failed.
"""

import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import (  # noqa: E402
    Checker,
    diagonal,
    get_points,
    max_distance,
    plugin_argument_parser,
)


def edge_counts(polydata):
    """Euler characteristic and the largest and smallest number of faces per edge."""
    uses = {}
    cells = polydata.GetPolys()
    ids = cells.GetConnectivityArray()
    offsets = cells.GetOffsetsArray()
    for c in range(cells.GetNumberOfCells()):
        begin, end = int(offsets.GetValue(c)), int(offsets.GetValue(c + 1))
        face = [int(ids.GetValue(k)) for k in range(begin, end)]
        for k, a in enumerate(face):
            b = face[(k + 1) % len(face)]
            key = (min(a, b), max(a, b))
            uses[key] = uses.get(key, 0) + 1
    euler = polydata.GetNumberOfPoints() - len(uses) + polydata.GetNumberOfCells()
    counts = list(uses.values()) or [0]
    return euler, min(counts), max(counts)


def main():
    args, _ = plugin_argument_parser(__doc__.splitlines()[0]).parse_known_args()
    checker = Checker()
    try:
        LoadPlugin(args.plugin_file, ns=globals())
    except Exception as error:
        print("FAIL LoadPlugin(%r): %s" % (args.plugin_file, error))
        return 1

    first = Clean(Input=Sphere(Radius=1.0, ThetaResolution=16, PhiResolution=12))
    second = Clean(Input=Sphere(Radius=0.7, Center=[0.9, 0.2, 0.0], ThetaResolution=16,
                                PhiResolution=12))
    union = FFDBooleanUnion(Input=first, Source=second)
    checker.check(union.RemoveSlivers == 1, "FFDBooleanUnion: RemoveSlivers defaults to on")
    united = servermanager.Fetch(union)
    euler, fewest, most = edge_counts(united)
    checker.check(united.GetNumberOfPoints() > 0 and fewest == 2 and most == 2,
                  "FFDBooleanUnion: every edge in exactly two faces")
    checker.check(euler == 2, "FFDBooleanUnion: Euler characteristic 2 (got %d)" % euler)
    union.UpdatePropertyInformation()
    checker.check(union.GetProperty("NumberOfIntersectionEdges").GetElement(0) > 0,
                  "FFDBooleanUnion: reports the intersection curve")

    spheres = AppendDatasets(Input=[Sphere(Radius=0.6), Sphere(Radius=0.5, Center=[4, 0, 0]),
                                    Box(Center=[2.0, 0.0, 0.0], XLength=1.2, YLength=0.6,
                                        ZLength=0.8)])
    pieces = ExtractSurface(Input=spheres)
    auto = FFDAutoControlMesh(Input=pieces)
    checker.check(auto.TargetVertexCount == 200, "FFDAutoControlMesh: TargetVertexCount 200")
    checker.check(abs(auto.RelativeAlpha - 0.05) < 1e-12, "FFDAutoControlMesh: RelativeAlpha 0.05")
    checker.check(abs(auto.RelativeOffset - 0.02) < 1e-12,
                  "FFDAutoControlMesh: RelativeOffset 0.02")
    auto.TargetVertexCount = 120
    auto.SingleComponent = 1
    control = servermanager.Fetch(auto)
    euler, fewest, most = edge_counts(control)
    checker.check(0 < control.GetNumberOfPoints() <= 120,
                  "FFDAutoControlMesh: %d vertices, at most 120" % control.GetNumberOfPoints())
    checker.check(fewest == 2 and most == 2, "FFDAutoControlMesh: every edge in two faces")
    checker.check(euler == 2, "FFDAutoControlMesh: one genus-0 component (Euler %d)" % euler)

    surface = FFDControlSurface(Input=auto, Level=2)
    bind = FFDBind(Input=pieces, Surface=surface)
    deform = FFDDeform(Input=bind, Surface=surface)
    original = servermanager.Fetch(pieces)
    moved = servermanager.Fetch(deform)
    error = max_distance(get_points(original), get_points(moved)) / diagonal(original)
    checker.check(error < 1e-9, "FFDAutoControlMesh -> bind -> deform: identity (%.2e)" % error)

    return checker.summary()


if __name__ == "__main__":
    sys.exit(main())
