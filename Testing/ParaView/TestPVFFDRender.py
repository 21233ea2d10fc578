# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch image-regression test of the SubdivisionFFD plugin.

Usage: pvbatch TestPVFFDRender.py --plugin-file <SubdivisionFFD.so> --baseline <png>
                                [--temp-dir <dir>] [--threshold <t>]

A sphere is bound to the Loop surface (level 3) of a cube control mesh; two top corners of
the cube are lifted with the handle of FFD Move Control Points and a bottom corner pulled out
with a second one (a non-rigid edit), and the deformed sphere is rendered, with the moved
control mesh as a wireframe, from a fixed camera. The screenshot is compared with the
baseline by VTK's vtkTesting (ParaView's default threshold, 10). On failure the test image
and the difference image are left in the temporary directory; when the baseline does not
exist yet, the test fails and says where the new image is, to be checked in.
"""

import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

# The tests' shared helpers live beside them.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import (  # noqa: E402
    plugin_argument_parser,
)


def parse_arguments():
    parser = plugin_argument_parser(__doc__.splitlines()[0])
    parser.add_argument("--baseline", required=True, help="baseline PNG")
    parser.add_argument("--temp-dir", default=".", help="where test and difference images go")
    parser.add_argument("--threshold", type=float, default=10.0,
                        help="largest accepted image difference (vtkTesting)")
    args, _ = parser.parse_known_args()
    return args


def build_scene(view):
    control = Clean(Input=Box(XLength=2.0, YLength=2.0, ZLength=2.0))
    sphere = Sphere(Radius=0.7, ThetaResolution=64, PhiResolution=64)

    surface = FFDControlSurface(Input=control)  # defaults: Loop, level 3
    bind = FFDBind(Input=sphere, Surface=surface)

    # Lift the two top corners at x > 0 by dragging the handle of FFD Move Control Points up
    # by 1.4, and pull the bottom corner (-1,-1,-1) outwards with a second one's Translation.
    # Point ids of the cleaned box: 6 = (1, 1, 1), 7 = (1, -1, 1), 0 = (-1, -1, -1).
    lifted = FFDMoveControlPoints(Input=control, PointIds=[6, 7])
    origin = list(lifted.HandleOrigin)
    lifted.HandlePosition = [origin[0], origin[1], origin[2] + 1.4]
    moved = FFDMoveControlPoints(Input=lifted, PointIds=[0], Translation=[-1.0, -1.0, 0.0])
    moved_surface = FFDControlSurface(Input=moved)
    deform = FFDDeform(Input=bind, Surface=moved_surface)

    display = Show(deform, view)
    display.Representation = "Surface"
    display.ColorArrayName = ["POINTS", ""]
    display.AmbientColor = [0.85, 0.55, 0.25]
    display.DiffuseColor = [0.85, 0.55, 0.25]
    display.Specular = 0.3

    cage = Show(moved, view)
    cage.Representation = "Wireframe"
    cage.ColorArrayName = ["POINTS", ""]
    cage.AmbientColor = [0.1, 0.2, 0.5]
    cage.DiffuseColor = [0.1, 0.2, 0.5]
    cage.LineWidth = 2.0
    return deform


def render_and_compare(args, view):
    build_scene(view)
    view.CameraPosition = [6.0, -8.0, 5.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.3]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 0
    Render(view)

    os.makedirs(args.temp_dir, exist_ok=True)
    image = os.path.join(args.temp_dir, os.path.basename(args.baseline))
    SaveScreenshot(image, view, ImageResolution=[400, 400], TransparentBackground=0)

    if not os.path.exists(args.baseline):
        print("FAIL no baseline %s; the image of this run is %s (check it, then copy it there)"
              % (args.baseline, image))
        return 1

    reader = vtkPNGReader()
    reader.SetFileName(image)
    testing = vtkTesting()
    for argument in ("-V", args.baseline, "-T", args.temp_dir):
        testing.AddArgument(argument)
    result = testing.RegressionTest(reader, args.threshold)
    if result != vtkTesting.PASSED:
        print("FAIL image differs from %s beyond threshold %g (images in %s)"
              % (args.baseline, args.threshold, args.temp_dir))
        return 1
    print("ok   image matches %s" % args.baseline)
    return 0


def main():
    args = parse_arguments()
    LoadPlugin(args.plugin_file, ns=globals())

    view = CreateView("RenderView")
    view.ViewSize = [400, 400]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.BackgroundColorMode = "Single Color"
    view.Background = [1.0, 1.0, 1.0]
    SetActiveView(view)
    try:
        return render_and_compare(args, view)
    finally:
        # pvbatch crashes on sys.exit while a render view is alive: release it first.
        for proxy in list(GetSources().values()):
            Hide(proxy, view)
        Delete(view)
        del view


if __name__ == "__main__":
    # Exit only on failure: under `mpiexec pvbatch` an explicit sys.exit(0) on the root rank
    # skips the shutdown of the other ranks, which mpiexec then reports as a failure.
    status = main()
    if status:
        sys.exit(status)
