# SPDX-License-Identifier: BSD-3-Clause
"""Write Examples/ffd_workflow.pvsm: the whole free-form deformation workflow as a ParaView state.

Run from the repository root, after building (see README.md):

    pvpython Examples/make_ffd_state.py [--plugin-file /path/to/SubdivisionFFD.so] [--output F]

The state holds the pipeline of the GUI workflow, with nothing read from files:

    Box -> Clean (ControlMesh) -> FFD Control Surface -> FFD Bind (Input: Sphere "Object")
                   \\-> FFD Move Control Points (MovedControlMesh: two corners lifted with the
                       handle, a falloff) -> FFD Control Surface -> FFD Deform ("Deformed")

shown in a render view (the deformed object, the moved control mesh as a wireframe). Open it
with the plugin loaded, e.g. `paraview --plugins=SubdivisionFFD --state=Examples/ffd_workflow.pvsm`
with the plugin's directory in PV_PLUGIN_PATH, or LoadPlugin then LoadState in pvpython. Select
MovedControlMesh in the pipeline browser and drag its handle to edit the deformation.
"""

import argparse
import glob
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)

HERE = os.path.dirname(os.path.abspath(__file__))
PLUGIN_RELATIVE = os.path.join("lib", "paraview-5.11", "plugins", "SubdivisionFFD",
                               "SubdivisionFFD.so")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin-file", default=None,
                        help="SubdivisionFFD.so (default: the newest one in build*/)")
    parser.add_argument("--output", default=os.path.join(HERE, "ffd_workflow.pvsm"))
    args, _ = parser.parse_known_args()
    plugin = args.plugin_file
    if not plugin:
        candidates = glob.glob(os.path.join(os.path.dirname(HERE), "build*", PLUGIN_RELATIVE))
        plugin = max(candidates, key=os.path.getmtime) if candidates else None
    if not plugin or not os.path.exists(plugin):
        print("SubdivisionFFD.so not found: build the project first or pass --plugin-file")
        return 1
    LoadPlugin(plugin, ns=globals())

    control = Clean(registrationName="ControlMesh",
                    Input=Box(registrationName="Cube", XLength=2.0, YLength=2.0, ZLength=2.0))
    sphere = Sphere(registrationName="Object", Radius=0.85, ThetaResolution=64,
                    PhiResolution=64)
    surface = FFDControlSurface(registrationName="ControlSurface", Input=control)
    bind = FFDBind(registrationName="Bind", Input=sphere, Surface=surface)

    moved = FFDMoveControlPoints(registrationName="MovedControlMesh", Input=control)
    moved.PointIds = [6, 7]  # the corners (1, 1, 1) and (1, -1, 1) of the cleaned cube
    moved.HandlePosition = [0.0, 0.0, 1.2]  # the handle starts at the centre, (0, 0, 0)
    moved.FalloffRadius = 2.5
    moved_surface = FFDControlSurface(registrationName="MovedControlSurface", Input=moved)
    deform = FFDDeform(registrationName="Deformed", Input=bind, Surface=moved_surface)

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [800, 600]
    view.OrientationAxesVisibility = 0
    shown = Show(deform, view)
    shown.ColorArrayName = ["POINTS", ""]
    shown.DiffuseColor = [0.85, 0.55, 0.25]
    shown.Specular = 0.3
    cage = Show(moved, view)
    cage.Representation = "Wireframe"
    cage.ColorArrayName = ["POINTS", ""]
    cage.AmbientColor = [0.1, 0.3, 0.9]
    cage.DiffuseColor = [0.1, 0.3, 0.9]
    cage.LineWidth = 2.0
    view.CameraPosition = [5.5, -7.0, 4.5]
    view.CameraFocalPoint = [0.0, 0.0, 0.2]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    Render(view)
    SetActiveSource(moved)
    SaveState(args.output)
    print("state written to %s" % args.output)
    return 0


if __name__ == "__main__":
    status = main()
    if status:
        sys.exit(status)
