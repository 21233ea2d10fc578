# SPDX-License-Identifier: BSD-3-Clause
"""pvpython check of the state the GUI test (TestPVFFDGUI.xml) saved.

Usage: pvpython TestPVFFDGUIState.py --plugin-file <SubdivisionFFD.so> --state <state.pvsm>

The GUI test builds the whole pipeline from the menus and drags the handle of FFD Move
Control Points with the mouse; this script loads the state it saved (LoadState, after
LoadPlugin) and checks what the clicks did:
- FFDBind1 binds Sphere1 to FFDControlSurface1, FFDDeform1 deforms FFDBind1 with
  FFDControlSurface2 (the inputs chosen in the two input dialogs);
- FFDMoveControlPoints1 moves points 2 and 6 (typed into its list), and the mouse drag moved
  its handle upwards on screen (+y) by more than 0.2 from where it started;
- FFDDeform1's output equals, to 1e-12, a pipeline built here without the GUI and without
  FFDMoveControlPoints: the same control mesh with points 2 and 6 moved by the handle's
  displacement through a Calculator, the same sphere, bind and deform.
"""

import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import Checker, get_points, max_distance, plugin_argument_parser  # noqa: E402


def main():
    parser = plugin_argument_parser(__doc__.splitlines()[0])
    parser.add_argument("--state", required=True, help="the state the GUI test saved")
    args, _ = parser.parse_known_args()
    checker = Checker()
    LoadPlugin(args.plugin_file, ns=globals())
    if not checker.check(os.path.exists(args.state), "the GUI test saved %s" % args.state):
        return 1
    LoadState(args.state)

    names = ("Clean1", "Sphere1", "FFDControlSurface1", "FFDBind1", "FFDMoveControlPoints1",
             "FFDControlSurface2", "FFDDeform1")
    found = {name: FindSource(name) for name in names}
    missing = [name for name, proxy in found.items() if proxy is None]
    if not checker.check(not missing, "the state holds %s (missing: %s)" % (names, missing)):
        return 1
    bind, deform, move = found["FFDBind1"], found["FFDDeform1"], found["FFDMoveControlPoints1"]
    checker.check(bind.Input.SMProxy is found["Sphere1"].SMProxy
                  and bind.Surface.SMProxy is found["FFDControlSurface1"].SMProxy,
                  "FFDBind1: Input Sphere1, Surface FFDControlSurface1")
    checker.check(deform.Input.SMProxy is bind.SMProxy
                  and deform.Surface.SMProxy is found["FFDControlSurface2"].SMProxy,
                  "FFDDeform1: Input FFDBind1, Surface FFDControlSurface2")
    checker.check(move.Input.SMProxy is found["Clean1"].SMProxy,
                  "FFDMoveControlPoints1 edits Clean1")
    ids = list(move.PointIds)
    checker.check(ids == [2, 6], "the point ids typed in the GUI are [2, 6] (got %s)" % ids)
    displacement = [move.HandlePosition[k] - move.HandleOrigin[k] + move.Translation[k]
                    for k in range(3)]
    checker.check(displacement[1] > 0.2 and abs(displacement[0]) < 1e-9,
                  "dragging the handle up moved it by %s" % displacement)

    # The same deformation without the GUI and without FFDMoveControlPoints.
    control = Clean(Input=Box())
    rest = get_points(servermanager.Fetch(control))
    chosen = " + ".join("(abs(coordsX-(%r))+abs(coordsY-(%r))+abs(coordsZ-(%r))<1e-9)"
                        % tuple(rest[i]) for i in ids)
    edited = Calculator(Input=control, CoordinateResults=1,
                        Function="coords + (%r*iHat + %r*jHat + %r*kHat)*(%s)"
                        % (displacement[0], displacement[1], displacement[2], chosen))
    sphere = Sphere(Radius=0.3, ThetaResolution=32, PhiResolution=32)
    direct = FFDDeform(Input=FFDBind(Input=sphere, Surface=FFDControlSurface(Input=control)),
                       Surface=FFDControlSurface(Input=edited))
    want = get_points(servermanager.Fetch(direct))
    got = get_points(servermanager.Fetch(deform))
    error = max_distance(got, want) if len(got) == len(want) else float("inf")
    moved = max_distance(got, get_points(servermanager.Fetch(sphere)))
    checker.check(len(got) > 0 and error <= 1e-12 * math.sqrt(3.0) and moved > 0.02,
                  "the GUI's deformed object equals the scripted one (max difference %.3g over "
                  "%d points; it moved up to %.3g)" % (error, len(got), moved))

    return checker.summary()


if __name__ == "__main__":
    status = main()
    if status:
        sys.exit(status)
