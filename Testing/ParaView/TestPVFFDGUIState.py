# SPDX-License-Identifier: BSD-3-Clause
"""pvpython check of the state the GUI test (TestPVFFDGUI.xml) saved.

Usage: pvpython TestPVFFDGUIState.py --plugin-file <SubdivisionFFD.so> --state <state.pvsm>

The GUI test builds the one-step workflow from the menus, picks control points with the mouse
and drags the handle of FFD Move Control Points; this script loads the state it saved
(LoadState, after LoadPlugin) and checks what the clicks did:
- FFDFreeFormDeformation1 deforms Sphere1 with FFDPrimitiveControlMesh1 and
  FFDMoveControlPoints1 (the inputs chosen in the input dialog), and FFDMoveControlPoints1
  edits FFDPrimitiveControlMesh1;
- the points were picked, not typed: Point Ids is empty, the Selection input holds the
  selection, and it chose exactly the three points of the box's front right edge (largest x
  and z), found here from the coordinates;
- the handle started at them (Handle Origin is their centroid, Chosen Center) and the drag
  moved it to the right in the view plane (+x, no z);
- the moved control mesh is the rest mesh with every point moved by the handle's
  displacement times (1 - (d/r)^2)^2, d its distance to the nearest chosen point, r the
  falloff radius 0.6, computed here (to 1e-15 of the size);
- FFDFreeFormDeformation1's output equals bitwise the chain FFD Control Surface, FFD Bind,
  FFD Deform on the same inputs, and the object moved.
"""

import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import (Checker, distance, get_points, max_distance,  # noqa: E402
                            plugin_argument_parser)

NAMES = ("Sphere1", "FFDPrimitiveControlMesh1", "FFDMoveControlPoints1",
         "FFDFreeFormDeformation1", "FFDControlSurface1")


def front_right_edge(rest):
    """Ids of the points with the largest x and the largest z."""
    xmax = max(p[0] for p in rest)
    zmax = max(p[2] for p in rest)
    return [i for i, p in enumerate(rest) if p[0] == xmax and p[2] == zmax]


def falloff_weight(t):
    return (1.0 - t * t) ** 2 if t < 1.0 else 0.0


def check_moved_mesh(checker, move, rest, chosen):
    displacement = [move.Translation[k] + move.HandlePosition[k] - move.HandleOrigin[k]
                    for k in range(3)]
    radius = float(move.FalloffRadius)
    expected = []
    for p in rest:
        d = min(distance(p, rest[c]) for c in chosen)
        w = falloff_weight(d / radius)
        expected.append([p[k] + w * displacement[k] for k in range(3)])
    got = get_points(servermanager.Fetch(move))
    size = math.sqrt(3.0) * 2.0 * max(abs(c) for p in rest for c in p)
    error = max_distance(got, expected) if len(got) == len(expected) else float("inf")
    checker.check(error <= 1e-15 * size,
                  "the moved control mesh: every point moved by the displacement %s times the "
                  "falloff weight of radius %g (max difference %.3g)"
                  % ([round(v, 4) for v in displacement], radius, error))
    return displacement


def main():
    parser = plugin_argument_parser(__doc__.splitlines()[0])
    parser.add_argument("--state", required=True, help="the state the GUI test saved")
    args, _ = parser.parse_known_args()
    checker = Checker()
    LoadPlugin(args.plugin_file, ns=globals())
    if not checker.check(os.path.exists(args.state), "the GUI test saved %s" % args.state):
        return 1
    LoadState(args.state)

    found = {name: FindSource(name) for name in NAMES}
    missing = [name for name, proxy in found.items() if proxy is None]
    if not checker.check(not missing, "the state holds %s (missing: %s)" % (NAMES, missing)):
        return 1
    sphere, control = found["Sphere1"], found["FFDPrimitiveControlMesh1"]
    move, ffd = found["FFDMoveControlPoints1"], found["FFDFreeFormDeformation1"]
    checker.check(ffd.Object.SMProxy is sphere.SMProxy
                  and ffd.ControlMesh.SMProxy is control.SMProxy
                  and ffd.MovedControlMesh.SMProxy is move.SMProxy,
                  "FFDFreeFormDeformation1: Object Sphere1, Control Mesh "
                  "FFDPrimitiveControlMesh1, Moved Control Mesh FFDMoveControlPoints1")
    checker.check(move.Input.SMProxy is control.SMProxy,
                  "FFDMoveControlPoints1 edits FFDPrimitiveControlMesh1")

    checker.check(len(move.PointIds) == 0 and move.Selection is not None,
                  "no typed ids (Point Ids %s); the points come from the Selection input (%s)"
                  % (list(move.PointIds), move.Selection.GetXMLName() if move.Selection
                     else None))
    move.UpdatePipeline()
    move.UpdatePropertyInformation()
    rest = get_points(servermanager.Fetch(control))
    chosen = front_right_edge(rest)
    centroid = [math.fsum(rest[c][k] for c in chosen) / len(chosen) for k in range(3)]
    center = list(move.ChosenCenter)
    checker.check(len(chosen) == 3 and move.NumberOfChosenPoints == 3
                  and distance(center, centroid) <= 1e-15,
                  "the mouse picked the 3 points of the front right edge (ids %s): %d chosen, "
                  "their centroid %s" % (chosen, move.NumberOfChosenPoints, center))
    checker.check(list(move.HandleOrigin) == center,
                  "the handle started at the chosen points (Handle Origin = Chosen Center)")

    displacement = check_moved_mesh(checker, move, rest, chosen)
    checker.check(displacement[0] > 0.2 and abs(displacement[2]) < 1e-9,
                  "dragging the handle to the right moved it by %s" % displacement)

    surface = FFDControlSurface(Input=control)
    moved_surface = FFDControlSurface(Input=move)
    chain = FFDDeform(Input=FFDBind(Input=sphere, Surface=surface), Surface=moved_surface)
    want = get_points(servermanager.Fetch(chain))
    got = get_points(servermanager.Fetch(ffd))
    moved = max_distance(got, get_points(servermanager.Fetch(sphere)))
    checker.check(len(got) > 0 and got == want and moved > 0.05,
                  "the GUI's deformed object equals bitwise the chain of the three filters "
                  "(%d points; it moved up to %.3g)" % (len(got), moved))
    return checker.summary()


if __name__ == "__main__":
    status = main()
    if status:
        sys.exit(status)
