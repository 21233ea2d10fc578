# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test of the SubdivisionFFD plugin on several ranks: the same result as one.

Usage:
    pvbatch TestPVFFDMPI.py --plugin-file <SubdivisionFFD.so> --write <reference.vtp>
    mpiexec -n 2 pvbatch TestPVFFDMPI.py --plugin-file <SubdivisionFFD.so> \\
        --compare <reference.vtp> --ranks 2

The pipeline: a sphere (piece-aware: under mpiexec each rank makes only its part of it) with
its rest coordinates kept in the point array "Rest" and its rank in "ProcessId", bound to the
Loop surface of a cube control mesh; the control mesh edited by FFDMoveControlPoints (a
handle drag with a falloff); FFDDeform. The control mesh is whole on every rank (Box is not
split) and FFDBind and FFDDeform ask for the whole control surface on port 1 (piece 0 of 1).

With --write (one process) the deformed object is saved as the reference. With --compare,
the result gathered from the ranks must:
- come from --ranks ranks, each with a non-empty piece of the object (ProcessId counts);
- cover exactly the reference's points (every rest position of the reference appears, and
  nothing else; the pieces share their seam points, so some appear twice);
- put every point bitwise where the serial run put the point with the same rest position;
  a few seam points, whose rest position a piece of vtkSphereSource computes with other
  rounding, are matched to 1e-12 and must be within 1e-12 of the serial result.
"""

import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import Checker, distance, plugin_argument_parser  # noqa: E402


def parse_arguments():
    parser = plugin_argument_parser(__doc__.splitlines()[0])
    parser.add_argument("--write", help="save the deformed object here (serial run)")
    parser.add_argument("--compare", help="compare the gathered result with this reference")
    parser.add_argument("--ranks", type=int, default=2, help="ranks expected with --compare")
    parser.add_argument("--binding", default="Nearest", choices=("Nearest", "Blended", "Volume"),
                        help="FFD Bind's BindingMode (its drop-down)")
    args, _ = parser.parse_known_args()
    return args


def build_pipeline(binding, limit=False):
    """The test pipeline, FFDDeform last; `limit` binds to the exact limit surface (Limit on
    both control surfaces)."""
    sphere = Sphere(Radius=0.7, ThetaResolution=48, PhiResolution=32)
    tagged = Calculator(Input=ProcessIdScalars(Input=sphere), ResultArrayName="Rest",
                        Function="coords")
    control = Clean(Input=Box(XLength=2.0, YLength=2.0, ZLength=2.0))
    bind = FFDBind(Input=tagged, Surface=FFDControlSurface(Input=control, Limit=int(limit)),
                   BindingMode=binding)
    move = FFDMoveControlPoints(Input=control)
    move.PointIds = [6, 7]  # the two top corners at y > 0 of the cleaned box
    move.HandlePosition = [0.3, 0.5, 0.8]
    move.FalloffRadius = 2.2
    return FFDDeform(Input=bind, Surface=FFDControlSurface(Input=move, Limit=int(limit)))


def rest_key(rest, i):
    return tuple(rest.GetTuple3(i))


def compare(checker, data, reference, ranks):
    process = data.GetPointData().GetArray("ProcessId")
    rest = data.GetPointData().GetArray("Rest")
    if not checker.check(process is not None and rest is not None,
                         "the gathered result has the point arrays ProcessId and Rest"):
        return
    counts = {}
    for i in range(data.GetNumberOfPoints()):
        rank = int(process.GetTuple1(i))
        counts[rank] = counts.get(rank, 0) + 1
    checker.check(sorted(counts) == list(range(ranks)) and all(c > 0 for c in counts.values()),
                  "the object is split over %d ranks, each with a non-empty piece (points per "
                  "rank: %s)" % (ranks, counts))

    reference_rest = reference.GetPointData().GetArray("Rest")
    expected = {}
    for i in range(reference.GetNumberOfPoints()):
        expected[rest_key(reference_rest, i)] = reference.GetPoint(i)
    size = 2.0 * math.sqrt(3.0)
    seen = set()
    unknown = 0
    rounded = 0
    worst = 0.0
    worst_rounded = 0.0
    for i in range(data.GetNumberOfPoints()):
        key = rest_key(rest, i)
        if key in expected:
            seen.add(key)
            worst = max(worst, distance(data.GetPoint(i), expected[key]))
            continue
        # vtkSphereSource computes a few seam points of a piece with other rounding: match
        # those to the reference point at the same position to 1e-12.
        nearest = min(expected, key=lambda k: distance(k, key))
        if distance(nearest, key) <= 1e-12 * size:
            seen.add(nearest)
            rounded += 1
            worst_rounded = max(worst_rounded, distance(data.GetPoint(i), expected[nearest]))
        else:
            unknown += 1
    checker.check(unknown == 0 and len(seen) == len(expected),
                  "the ranks' points are exactly the serial run's %d points (%d gathered, %d "
                  "unknown, %d missing, %d seam points whose rest position differs by "
                  "rounding)" % (len(expected), data.GetNumberOfPoints(), unknown,
                                 len(expected) - len(seen), rounded))
    checker.check(worst == 0.0,
                  "every point with the same rest position is bitwise where the serial run put "
                  "it (max difference %.3g)" % worst)
    checker.check(worst_rounded <= 1e-12 * size,
                  "the seam points are where the serial run put them to 1e-12 (max difference "
                  "%.3g)" % worst_rounded)


def main():
    args = parse_arguments()
    checker = Checker()
    LoadPlugin(args.plugin_file, ns=globals())
    deform = build_pipeline(args.binding)
    data = servermanager.Fetch(deform)
    checker.check(data.GetNumberOfPoints() > 0,
                  "the deformed object has %d points" % data.GetNumberOfPoints())
    if args.write:
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(args.write)
        writer.SetInputData(data)
        writer.SetDataModeToBinary()  # raw doubles: the comparison can be bitwise
        checker.check(writer.Write() == 1, "the serial result is saved in %s" % args.write)
    if args.compare:
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(args.compare)
        reader.Update()
        reference = reader.GetOutput()
        if checker.check(reference.GetNumberOfPoints() > 0,
                         "the serial reference %s has %d points"
                         % (args.compare, reference.GetNumberOfPoints())):
            compare(checker, data, reference, args.ranks)
    return checker.summary()


if __name__ == "__main__":
    # Exit only on failure: under `mpiexec pvbatch` an explicit sys.exit(0) on the root rank
    # skips the shutdown of the other ranks, which mpiexec then reports as a failure.
    status = main()
    if status:
        sys.exit(status)
