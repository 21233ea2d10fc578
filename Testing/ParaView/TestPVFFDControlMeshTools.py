# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the plugin's control-mesh tools: every proxy makes a valid control mesh.

Usage: pvpython TestPVFFDControlMeshTools.py --plugin-file <path to SubdivisionFFD.so>

Builds, through the server manager, FFD Primitive Control Mesh on a Sphere (box, sphere,
cylinder), FFD Primitive Control Mesh Source, FFD Revolution Control Mesh on a Poly Line,
FFD Sweep Control Mesh of a closed Poly Line along a Poly Line (and its Frames output), FFD
Extrude Faces, and checks each result with FFD Check Control Mesh (its Valid and Report
information properties): valid, closed, the expected Euler characteristic and bounds; each
also runs through FFD Control Surface. A faulty mesh makes FFD Check Control Mesh flag it.
Every check prints ok or FAIL; the exit status is 1 if any failed.
"""

import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import Checker, plugin_argument_parser  # noqa: E402


def report_of(proxy):
    check = FFDCheckControlMesh(Input=proxy)
    check.UpdatePipeline()
    check.UpdatePropertyInformation()
    return check, check.GetProperty("Valid").GetData(), check.GetProperty("Report").GetData()


def euler_of(report):
    marker = "Euler characteristic "
    start = report.index(marker) + len(marker)
    return int(report[start:].split(",")[0])


def expect_valid(checker, proxy, name, closed, euler, bounds=None):
    check, valid, report = report_of(proxy)
    checker.check(valid == 1, "%s: FFD Check Control Mesh says valid" % name)
    checker.check(("closed" in report.splitlines()[0]) == closed and
                  ("open" in report.splitlines()[0]) != closed,
                  "%s: %s" % (name, "closed" if closed else "open"))
    checker.check(euler_of(report) == euler, "%s: Euler characteristic %d" % (name, euler))
    data = servermanager.Fetch(proxy)
    if bounds is not None:
        worst = max(abs(a - b) for a, b in zip(data.GetBounds(), bounds))
        checker.check(worst < 1e-9, "%s: bounds within %.1e of the target" % (name, worst))
    for scheme in (0, 1):
        surface = FFDControlSurface(Input=proxy, Scheme=scheme, Level=2)
        triangles = servermanager.Fetch(surface).GetNumberOfCells()
        checker.check(triangles > 0, "%s: FFD Control Surface scheme %d gives %d triangles"
                      % (name, scheme, triangles))
        Delete(surface)
    Delete(check)
    return data


def main():
    args, _ = plugin_argument_parser(__doc__.splitlines()[0]).parse_known_args()
    LoadPlugin(args.plugin_file, remote=False, ns=globals())
    checker = Checker()

    sphere = Sphere(Radius=1.0, Center=[1.0, 0.0, 0.0])
    sphere.UpdatePipeline()
    b = servermanager.Fetch(sphere).GetBounds()
    grow = 0.05 * math.sqrt(sum((b[2 * i + 1] - b[2 * i]) ** 2 for i in range(3)))
    target = [b[i] - grow if i % 2 == 0 else b[i] + grow for i in range(6)]
    primitive = FFDPrimitiveControlMesh(Input=sphere)
    checker.check(primitive.Shape == "Box" and list(primitive.Resolution) == [2, 2, 2]
                  and abs(primitive.Margin - 0.05) < 1e-15, "primitive: documented defaults")
    for shape in ("Box", "Sphere", "Cylinder"):
        primitive.Shape = shape
        expect_valid(checker, primitive, "primitive " + shape, True, 2, target)

    source = FFDPrimitiveControlMeshSource(Bounds=[0, 1, 0, 2, 0, 3], Resolution=[1, 2, 3])
    expect_valid(checker, source, "primitive source", True, 2, [0, 1, 0, 2, 0, 3])

    half = [math.sin(math.pi * i / 6) for i in range(7)]
    meridian = PolyLineSource(Points=sum(([half[i], 0.0, -math.cos(math.pi * i / 6)]
                                          for i in range(7)), []))
    revolve = FFDRevolutionControlMesh(Input=meridian, Resolution=8)
    expect_valid(checker, revolve, "revolution", True, 2, [-1, 1, -1, 1, -1, 1])

    circle = [c for i in range(8) for c in (0.2 * math.cos(math.pi * i / 4),
                                            0.2 * math.sin(math.pi * i / 4), 0.0)]
    profile = PolyLineSource(Points=circle, Closed=1)
    path = PolyLineSource(Points=[0, 0, 0, 0, 0, 1, 0.5, 0, 1.8, 1.2, 0, 2.0])
    sweep = FFDSweepControlMesh(Input=profile, Path=path)
    expect_valid(checker, sweep, "sweep", True, 2)
    frames = servermanager.Fetch(sweep, idx=1)
    checker.check(frames.GetNumberOfPoints() == 4 and
                  frames.GetPointData().GetArray("Tangent") is not None,
                  "sweep: the Frames output has a Tangent per path point")

    extrude = FFDExtrudeFaces(Input=primitive, FaceIds=[4, 5], Distance=0.3, NumberOfSegments=2)
    primitive.Shape = "Box"
    data = expect_valid(checker, extrude, "extrude", True, 2)
    checker.check(data.GetNumberOfCells() == 24 + 6 * 2, "extrude: 12 side quads added")

    # A faulty mesh: ParaView's Box duplicates each face's points.
    _, valid, report = report_of(Box())
    checker.check(valid == 0 and "duplicate points" in report,
                  "check: ParaView's unmerged Box is flagged for duplicate points")

    if checker.failures:
        print("%d checks failed" % len(checker.failures))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
