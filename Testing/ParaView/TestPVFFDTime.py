# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the SubdivisionFFD plugin: a control mesh that changes over time.

Usage: pvpython TestPVFFDTime.py --plugin-file <SubdivisionFFD.so> [--temp-dir <dir>]

Three frames of a moved cube control mesh are written as control_0.vtp, control_1.vtp,
control_2.vtp and read back by ParaView's XML reader as one file series (time steps 0, 1, 2).
The object (a sphere) is static and bound once to the rest cube; the series drives FFDDeform:

    series -> FFDControlSurface -> FFDDeform(Input = FFDBind(sphere, rest surface))

Checks:
- the reader, the moved surface and FFDDeform report the time steps [0, 1, 2] (the Surface
  port's TIME_STEPS reach the output of FFDDeform although port 0 has none), and the animation
  scene, snapped to the data time steps, plays exactly those three times;
- at each animation time t, the deformed object shown in a render view is, to 1e-12 of the
  diagonal, the object deformed by a direct, non-time pipeline reading control_t.vtp alone,
  and its DATA_TIME_STEP is t;
- asking for a time between frames (1.4) gives the frame the reader holds then (frame 1);
- the three frames really differ (the test could fail), each from the static object.
"""

import math
import os
import sys
import tempfile

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager

from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import (  # noqa: E402
    Checker,
    get_points,
    max_distance,
    plugin_argument_parser,
)

# Three poses of the cube's corners: lift the top, then pull a corner, then twist the top.
FRAMES = [
    "coords + 0.5*kHat*(coordsZ>0)",
    "coords + 0.9*(iHat+jHat)*(coordsX>0)*(coordsY>0)*(coordsZ>0)",
    "coords + 0.6*(coordsY*iHat - coordsX*jHat)*(coordsZ>0)",
]


def parse_arguments():
    parser = plugin_argument_parser(__doc__.splitlines()[0])
    parser.add_argument("--temp-dir", default=None, help="where the control frames go")
    args, _ = parser.parse_known_args()
    return args


def write_frames(directory):
    """control_k.vtp for each frame; returns the file names in time order."""
    names = []
    cube = Clean(Input=Box(XLength=2.0, YLength=2.0, ZLength=2.0))
    for k, function in enumerate(FRAMES):
        moved = Calculator(Input=cube, CoordinateResults=1, Function=function)
        data = servermanager.Fetch(moved)
        name = os.path.join(directory, "control_%d.vtp" % k)
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(name)
        writer.SetInputData(data)
        writer.SetDataModeToAscii()  # exact decimal round trip is not needed: both sides read it
        writer.Write()
        names.append(name)
        Delete(moved)
    return cube, names


def main():
    args = parse_arguments()
    checker = Checker()
    LoadPlugin(args.plugin_file, ns=globals())
    directory = args.temp_dir or tempfile.mkdtemp(prefix="ffd_time_")
    os.makedirs(directory, exist_ok=True)
    cube, names = write_frames(directory)

    sphere = Sphere(Radius=0.7, ThetaResolution=24, PhiResolution=24)
    rest_points = get_points(servermanager.Fetch(sphere))
    bind = FFDBind(Input=sphere, Surface=FFDControlSurface(Input=cube))

    series = XMLPolyDataReader(FileName=names)
    moved_surface = FFDControlSurface(Input=series)
    deform = FFDDeform(Input=bind, Surface=moved_surface)

    expected_steps = [0.0, 1.0, 2.0]
    steps = list(series.TimestepValues)
    checker.check(steps == expected_steps,
                  "the reader reads the series as the time steps %s (got %s)"
                  % (expected_steps, steps))
    for proxy, label in ((moved_surface, "moved control surface"), (deform, "FFDDeform")):
        proxy.UpdatePipeline(0.0)
        information = proxy.GetDataInformation().DataInformation
        count, span = information.GetNumberOfTimeSteps(), information.GetTimeRange()
        checker.check(count == 3 and tuple(span) == (0.0, 2.0),
                      "%s's data information has 3 time steps over [0, 2] (got %d over %s)"
                      % (label, count, tuple(span)))
    # The executive-level keys on FFDDeform's output port, not just what ParaView gathers.
    executive = deform.GetClientSideObject().GetExecutive()
    info = executive.GetOutputInformation(0)
    steps_key = executive.TIME_STEPS()
    range_key = executive.TIME_RANGE()
    checker.check(
        info.Has(steps_key) and [info.Get(steps_key, i) for i in range(info.Length(steps_key))]
        == expected_steps and info.Has(range_key)
        and (info.Get(range_key, 0), info.Get(range_key, 1)) == (0.0, 2.0),
        "FFDDeform's output information has TIME_STEPS [0, 1, 2] and TIME_RANGE [0, 2]",
    )

    view = CreateView("RenderView")
    view.ViewSize = [300, 300]
    Show(deform, view)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    keeper = GetTimeKeeper()
    checker.check(list(keeper.TimestepValues) == expected_steps,
                  "the animation plays the times %s (got %s)"
                  % (expected_steps, list(keeper.TimestepValues)))

    frames = []
    output = deform.GetClientSideObject()
    for k, time in enumerate(expected_steps):
        scene.AnimationTime = time
        Render(view)
        data = output.GetOutputDataObject(0)
        got = get_points(data)
        frames.append(got)
        data_time = data.GetInformation().Get(vtkDataObject.DATA_TIME_STEP())
        checker.check(data_time == time,
                      "[t=%g] the deformed output's DATA_TIME_STEP is %g" % (time, data_time))

        direct_surface = FFDControlSurface(Input=XMLPolyDataReader(FileName=[names[k]]))
        direct = FFDDeform(Input=bind, Surface=direct_surface)
        want = get_points(servermanager.Fetch(direct))
        error = max_distance(got, want) if len(got) == len(want) else float("inf")
        checker.check(
            len(got) == len(rest_points) and error <= 1e-12 * 2.0 * math.sqrt(3.0),
            "[t=%g] the animated deformation equals the direct one of control_%d.vtp "
            "(max difference %.3g over %d points)" % (time, k, error, len(got)),
        )
        Delete(direct)

    moves = [max_distance(frame, rest_points) for frame in frames]
    apart = [max_distance(frames[a], frames[b]) for a, b in ((0, 1), (1, 2), (0, 2))]
    checker.check(
        builtin_min(moves) > 0.05 and builtin_min(apart) > 0.05,
        "every frame moves the object (max moves %s) and the frames differ (%s)"
        % (["%.3g" % m for m in moves], ["%.3g" % a for a in apart]),
    )

    # Between frames the reader holds the earlier file: the deformation follows it.
    deform.UpdatePipeline(1.4)
    between = get_points(output.GetOutputDataObject(0))
    error = max_distance(between, frames[1])
    checker.check(error == 0.0,
                  "time 1.4 deforms with frame 1, the file the reader holds (difference %.3g)"
                  % error)

    Delete(view)
    del view
    return checker.summary()


def builtin_min(values):
    import builtins
    return builtins.min(values)


if __name__ == "__main__":
    status = main()
    if status:
        sys.exit(status)
