# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test of the example state Examples/ffd_workflow.pvsm.

Usage: pvbatch TestPVFFDExampleState.py --plugin-file <SubdivisionFFD.so> --state <pvsm>
                                       [--temp-dir <dir>]

LoadPlugin, then LoadState of the checked-in state (written by Examples/make_ffd_state.py),
then checks:
- the state's pipeline is there (Object, ControlSurface, Bind, MovedControlMesh,
  MovedControlSurface, Deformed), MovedControlMesh with its point ids and moved handle;
- "Deformed" is the object deformed (same point count, moved by more than 0.2) and equals a
  deformation built here from the same settings (to 1e-12);
- the state's render view shows it: a screenshot has a few thousand pixels of the deformed
  object's orange.
"""

import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager

from vtkmodules.vtkIOImage import vtkPNGReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import Checker, get_points, max_distance, plugin_argument_parser  # noqa: E402


def orange_pixels(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    count = 0
    for i in range(scalars.GetNumberOfTuples()):
        r, g, b = scalars.GetTuple(i)[:3]
        count += 1 if (r > g + 30 and g > b + 30) else 0  # orange: red > green > blue
    return count


def main():
    parser = plugin_argument_parser(__doc__.splitlines()[0])
    parser.add_argument("--state", required=True)
    parser.add_argument("--temp-dir", default=".")
    args, _ = parser.parse_known_args()
    checker = Checker()
    LoadPlugin(args.plugin_file, ns=globals())
    LoadState(args.state)

    names = ("Object", "ControlSurface", "Bind", "MovedControlMesh", "MovedControlSurface",
             "Deformed")
    found = {name: FindSource(name) for name in names}
    missing = [name for name, proxy in found.items() if proxy is None]
    if not checker.check(not missing, "the state holds %s (missing %s)" % (names, missing)):
        return 1
    move = found["MovedControlMesh"]
    checker.check(list(move.PointIds) == [6, 7] and move.FalloffRadius == 2.5,
                  "MovedControlMesh moves points [6, 7] with a falloff of 2.5")
    rest = get_points(servermanager.Fetch(found["Object"]))
    got = get_points(servermanager.Fetch(found["Deformed"]))
    moved = max_distance(got, rest) if len(got) == len(rest) else -1.0
    checker.check(len(got) == len(rest) and moved > 0.2,
                  "Deformed is the %d-point object, moved by up to %.3g" % (len(rest), moved))

    control = Clean(Input=Box(XLength=2.0, YLength=2.0, ZLength=2.0))
    again = FFDMoveControlPoints(Input=control, PointIds=[6, 7], FalloffRadius=2.5)
    again.HandleOrigin = list(move.HandleOrigin)
    again.HandlePosition = list(move.HandlePosition)
    again.Translation = list(move.Translation)
    direct = FFDDeform(
        Input=FFDBind(Input=Sphere(Radius=0.85, ThetaResolution=64, PhiResolution=64),
                      Surface=FFDControlSurface(Input=control)),
        Surface=FFDControlSurface(Input=again))
    want = get_points(servermanager.Fetch(direct))
    error = max_distance(got, want) if len(got) == len(want) else float("inf")
    checker.check(error <= 1e-12 * 2.0 * math.sqrt(3.0),
                  "Deformed equals the same deformation built here (max difference %.3g)"
                  % error)

    view = GetActiveView() or GetRenderViews()[0]
    os.makedirs(args.temp_dir, exist_ok=True)
    image = os.path.join(args.temp_dir, "TestPVFFDExampleState.png")
    SaveScreenshot(image, view, ImageResolution=[400, 300])
    count = orange_pixels(image)
    checker.check(count > 3000,
                  "the state's view renders the deformed object (%d orange pixels of 120000, "
                  "image %s)" % (count, image))
    for proxy in list(GetSources().values()):
        Hide(proxy, view)
    return checker.summary()


if __name__ == "__main__":
    status = main()
    if status:
        sys.exit(status)
