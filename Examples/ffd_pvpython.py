# SPDX-License-Identifier: BSD-3-Clause
"""Subdivision free-form deformation in pvpython: the whole workflow in one script.

Run from the repository root, after building (see README.md):

    pvpython Examples/ffd_pvpython.py
    pvpython Examples/ffd_pvpython.py --plugin-file /path/to/SubdivisionFFD.so

Without --plugin-file the plugin is looked for in the build trees next to this script
(build/, build-*/ under the repository root). The script

1. makes a control mesh: a cube, cleaned so that its six quads share eight corners;
2. makes an object: a finely tessellated sphere inside the cube;
3. binds the object to the Catmull-Clark subdivision surface of the control mesh;
4. moves control points with FFD Move Control Points: the two top corners at x > 0 follow
   its handle, dragged here by setting HandlePosition (in the GUI: drag the handle), and a
   falloff radius lets the other corners follow a little;
5. deforms the object with the surface of the moved control mesh;
6. saves a screenshot, Examples/output/ffd_pvpython.png (or --output);
7. animates: three frames of the moved control mesh are saved as control_0.vtp,
   control_1.vtp, control_2.vtp next to the screenshot, read back as one file series (time
   steps 0, 1, 2) and deform the same bound object frame by frame, as ParaView's animation
   toolbar plays it; a screenshot per frame (ffd_pvpython_t<k>.png).

In the ParaView GUI the same pipeline is Filters > Subdivision FFD > FFD Control Surface,
FFD Bind (Input: the object, Surface: the control surface), FFD Move Control Points (drag the
handle) and FFD Deform (Input: FFD Bind, Surface: the control surface of the moved control
mesh). Examples/ffd_workflow.pvsm is that pipeline as a ParaView state
(paraview --plugins=SubdivisionFFD --state=Examples/ffd_workflow.pvsm, with the plugin's
directory in PV_PLUGIN_PATH); Examples/make_ffd_state.py writes it.
"""

import argparse
import glob
import os
import shutil
import sys


def ensure_display():
    """Re-run this script under xvfb-run when there is no X display.

    Debian's ParaView renders through X only: without a display, the screenshot would crash.
    """
    if os.environ.get("DISPLAY") or os.environ.get("FFD_NO_XVFB"):
        return
    xvfb_run = shutil.which("xvfb-run")
    pvpython = shutil.which("pvpython")
    if not xvfb_run or not pvpython:
        return
    os.environ["FFD_NO_XVFB"] = "1"  # never loop
    os.execv(xvfb_run, [xvfb_run, "-a", "-s", "-screen 0 1024x768x24", pvpython,
                        os.path.abspath(sys.argv[0])] + sys.argv[1:])


ensure_display()

from paraview.simple import *  # noqa: E402,F401,F403 (pvpython idiom)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
PLUGIN_RELATIVE = os.path.join("lib", "paraview-5.11", "plugins", "SubdivisionFFD",
                               "SubdivisionFFD.so")


def find_plugin():
    """The newest SubdivisionFFD.so in a build tree under the repository root."""
    candidates = glob.glob(os.path.join(ROOT, "build*", PLUGIN_RELATIVE))
    if not candidates:
        return None
    return max(candidates, key=os.path.getmtime)


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin-file", default=None,
                        help="SubdivisionFFD.so (default: the newest one in build*/)")
    parser.add_argument("--output", default=os.path.join(HERE, "output", "ffd_pvpython.png"),
                        help="screenshot to write")
    parser.add_argument("--scheme", default="Catmull-Clark",
                        choices=["Loop", "Catmull-Clark"], help="subdivision scheme")
    parser.add_argument("--level", type=int, default=3, help="subdivision level")
    args, _ = parser.parse_known_args()
    return args


def main():
    args = parse_arguments()
    plugin = args.plugin_file or find_plugin()
    if not plugin or not os.path.exists(plugin):
        print("SubdivisionFFD.so not found: build the project first or pass --plugin-file")
        return 1
    LoadPlugin(plugin, ns=globals())

    # 1. Control mesh: ParaView's Box has separate points per face; Clean shares them.
    control = Clean(registrationName="ControlMesh",
                    Input=Box(XLength=2.0, YLength=2.0, ZLength=2.0))

    # 2. Object: anything with points; here a sphere inside the cube.
    sphere = Sphere(registrationName="Object", Radius=0.85,
                    ThetaResolution=96, PhiResolution=96)

    # 3. Bind the object to the subdivision surface of the control mesh.
    surface = FFDControlSurface(registrationName="ControlSurface", Input=control)
    surface.Scheme = args.scheme
    surface.Level = args.level
    bind = FFDBind(registrationName="Bind", Input=sphere, Surface=surface)

    # 4. Move control points: the two top corners at x > 0 follow the handle, lifted by 1.4;
    #    with a falloff radius the other corners follow a little. The handle starts at the
    #    centre of the control mesh (HandleOrigin), so only its displacement counts.
    moved = FFDMoveControlPoints(registrationName="MovedControlMesh", Input=control)
    control_points = servermanager.Fetch(control)
    moved.PointIds = [i for i in range(control_points.GetNumberOfPoints())
                      if control_points.GetPoint(i)[0] > 0 and control_points.GetPoint(i)[2] > 0]
    origin = list(moved.HandleOrigin)
    moved.HandlePosition = [origin[0], origin[1], origin[2] + 1.4]
    moved.FalloffRadius = 2.5

    # 5. Deform: the surface of the moved control mesh, same scheme and level.
    moved_surface = FFDControlSurface(registrationName="MovedControlSurface", Input=moved)
    moved_surface.Scheme = args.scheme
    moved_surface.Level = args.level
    deform = FFDDeform(registrationName="Deformed", Input=bind, Surface=moved_surface)

    # 6. Show the deformed object with the original and the moved control mesh.
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [800, 600]
    view.OrientationAxesVisibility = 0

    shown = Show(deform, view)
    shown.ColorArrayName = ["POINTS", ""]
    shown.DiffuseColor = [0.85, 0.55, 0.25]
    shown.Specular = 0.3

    before = Show(control, view)
    before.Representation = "Wireframe"
    before.ColorArrayName = ["POINTS", ""]
    before.AmbientColor = [0.6, 0.6, 0.6]
    before.DiffuseColor = [0.6, 0.6, 0.6]

    after = Show(moved, view)
    after.Representation = "Wireframe"
    after.ColorArrayName = ["POINTS", ""]
    after.AmbientColor = [0.1, 0.3, 0.9]
    after.DiffuseColor = [0.1, 0.3, 0.9]
    after.LineWidth = 2.0

    view.CameraPosition = [5.5, -7.0, 4.5]
    view.CameraFocalPoint = [0.0, 0.0, 0.2]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    Render(view)

    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    SaveScreenshot(args.output, view, ImageResolution=[800, 600])
    data = servermanager.Fetch(deform)
    rest = servermanager.Fetch(sphere)
    largest = max(
        sum((a - b) ** 2 for a, b in zip(data.GetPoint(i), rest.GetPoint(i))) ** 0.5
        for i in range(data.GetNumberOfPoints()))
    print("deformed %d points with %s level %d, the largest move is %.3f; screenshot %s"
          % (data.GetNumberOfPoints(), args.scheme, args.level, largest, args.output))

    # 7. Time: three poses of the handle saved as a file series, read back, played.
    base = os.path.splitext(os.path.abspath(args.output))[0]
    frames = []
    for k, lift in enumerate((0.0, 0.7, 1.4)):
        moved.HandlePosition = [origin[0], origin[1], origin[2] + lift]
        frames.append(os.path.join(os.path.dirname(base), "control_%d.vtp" % k))
        SaveData(frames[-1], proxy=moved)
    series = XMLPolyDataReader(registrationName="ControlSeries", FileName=frames)
    series_surface = FFDControlSurface(registrationName="SeriesSurface", Input=series)
    series_surface.Scheme = args.scheme
    series_surface.Level = args.level
    animated = FFDDeform(registrationName="Animated", Input=bind, Surface=series_surface)
    Hide(deform, view)
    Hide(moved, view)
    shown = Show(animated, view)
    shown.ColorArrayName = ["POINTS", ""]
    shown.DiffuseColor = [0.85, 0.55, 0.25]
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    for k, time in enumerate(GetTimeKeeper().TimestepValues):
        scene.AnimationTime = time
        Render(view)
        SaveScreenshot("%s_t%d.png" % (base, k), view, ImageResolution=[800, 600])
        bounds = animated.GetDataInformation().GetBounds()
        print("time %g: deformed object's top at z = %.3f" % (time, bounds[5]))
    return 0


if __name__ == "__main__":
    # Exit only on failure: under `mpiexec pvbatch` an explicit sys.exit(0) on the root rank
    # skips the shutdown of the other ranks, which mpiexec then reports as a failure.
    status = main()
    if status:
        sys.exit(status)
