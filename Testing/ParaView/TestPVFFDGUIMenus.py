# SPDX-License-Identifier: BSD-3-Clause
"""Inputs for, and check of, the GUI test TestPVFFDGUIMenus.xml: every proxy from its menu.

Usage:
  pvpython TestPVFFDGUIMenus.py --plugin-file <SubdivisionFFD.so> --write-inputs <folder>
  pvpython TestPVFFDGUIMenus.py --plugin-file <SubdivisionFFD.so> --state <menus.pvsm>

With --write-inputs it writes the files the GUI script opens: an object (a sphere), a
generatrix (a half circle), a sweep profile (a closed circle) and a sweep path. The GUI script
then opens them from the File menu and creates the control-mesh tools of the plugin (the CGAL
ones included) from the Filters menu (Subdivision FFD) with an input selected in the pipeline
browser, the primitive source from the Sources menu, and saves a state. With --state this
script loads that state and checks that each proxy is there with the inputs the clicks chose
and a non-empty output, valid control meshes where a tool makes one.
"""

import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import Checker, plugin_argument_parser  # noqa: E402


def polyline(points, closed=False):
    data = vtkPolyData()
    coordinates = vtkPoints()
    for point in points:
        coordinates.InsertNextPoint(point)
    lines = vtkCellArray()
    ids = list(range(len(points))) + ([0] if closed else [])
    lines.InsertNextCell(len(ids))
    for i in ids:
        lines.InsertCellPoint(i)
    data.SetPoints(coordinates)
    data.SetLines(lines)
    return data


def write(data, path):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetDataModeToBinary()  # appended XML does not read back with Debian 12's expat
    writer.SetInputData(data)
    if not writer.Write():
        raise RuntimeError("could not write %s" % path)


def write_inputs(folder):
    sphere = vtkSphereSource()
    sphere.SetRadius(0.5)
    sphere.Update()
    write(sphere.GetOutput(), os.path.join(folder, "object.vtp"))
    # Revolved about the z axis (the tool's default) into a ball of radius 0.8 about (0, 0, 1),
    # which pokes out of the top of the box around the object; the ends on the axis are poles.
    half = [(0.8 * math.sin(math.pi * k / 4), 0.0, 1.0 - 0.8 * math.cos(math.pi * k / 4))
            for k in range(5)]
    write(polyline(half), os.path.join(folder, "generatrix.vtp"))
    circle = [(0.2 * math.cos(2 * math.pi * k / 6), 0.2 * math.sin(2 * math.pi * k / 6), 0.0)
              for k in range(6)]
    write(polyline(circle, closed=True), os.path.join(folder, "profile.vtp"))
    write(polyline([(0, 0, 0), (0, 0, 1), (0.5, 0, 1.8), (1.2, 0, 2.0)]),
          os.path.join(folder, "path.vtp"))
    print("wrote the GUI test's inputs in %s" % folder)
    return 0


def check_state(checker, state):
    LoadState(state)
    proxies = {name: proxy for name, proxy in
               ((name, FindSource(name)) for name in (
                   "object.vtp", "generatrix.vtp", "profile.vtp", "path.vtp",
                   "FFDPrimitiveControlMesh1", "FFDExtrudeFaces1", "FFDCheckControlMesh1",
                   "FFDRevolutionControlMesh1",
                   "FFDSweepControlMesh1", "FFDPrimitiveControlMeshSource1",
                   "FFDAutoControlMesh1", "FFDBooleanUnion1"))}
    missing = sorted(name for name, proxy in proxies.items() if proxy is None)
    if not checker.check(not missing, "the state holds every proxy (missing: %s)" % missing):
        return

    def is_input(proxy, port, source):
        value = getattr(proxy, port)
        return value is not None and value.SMProxy is source.SMProxy

    inputs = [
        ("FFDPrimitiveControlMesh1", "Input", "object.vtp"),
        ("FFDExtrudeFaces1", "Input", "FFDPrimitiveControlMesh1"),
        ("FFDCheckControlMesh1", "Input", "FFDExtrudeFaces1"),
        ("FFDRevolutionControlMesh1", "Input", "generatrix.vtp"),
        ("FFDSweepControlMesh1", "Input", "profile.vtp"),
        ("FFDSweepControlMesh1", "Path", "path.vtp"),
        ("FFDAutoControlMesh1", "Input", "object.vtp"),
        ("FFDBooleanUnion1", "Input", "FFDPrimitiveControlMesh1"),
        ("FFDBooleanUnion1", "Source", "FFDRevolutionControlMesh1"),
    ]
    for name, port, source in inputs:
        checker.check(is_input(proxies[name], port, proxies[source]),
                      "%s: %s is %s" % (name, port, source))

    for name, proxy in sorted(proxies.items()):
        data = servermanager.Fetch(proxy)
        checker.check(data.GetNumberOfPoints() > 0, "%s has an output (%d points)"
                      % (name, data.GetNumberOfPoints()))
    tools = ["FFDPrimitiveControlMesh1", "FFDExtrudeFaces1",
             "FFDRevolutionControlMesh1", "FFDSweepControlMesh1", "FFDPrimitiveControlMeshSource1",
             "FFDAutoControlMesh1", "FFDBooleanUnion1"]
    for name in tools:
        check = FFDCheckControlMesh(Input=proxies[name])
        check.UpdatePipeline()
        check.UpdatePropertyInformation()
        checker.check(check.GetPropertyValue("Valid") == 1, "%s makes a valid control mesh" % name)
    proxies["FFDCheckControlMesh1"].UpdatePropertyInformation()
    checker.check(proxies["FFDCheckControlMesh1"].GetPropertyValue("Valid") == 1,
                  "FFD Check Control Mesh reports its input valid")


def main():
    parser = plugin_argument_parser(__doc__.splitlines()[0])
    parser.add_argument("--write-inputs", help="folder to write the GUI script's inputs to")
    parser.add_argument("--state", help="the state the GUI test saved")
    args, _ = parser.parse_known_args()
    if args.write_inputs:
        return write_inputs(args.write_inputs)
    checker = Checker()
    LoadPlugin(args.plugin_file, ns=globals())
    if checker.check(args.state and os.path.exists(args.state),
                     "the GUI test saved %s" % args.state):
        check_state(checker, args.state)
    return checker.summary()


if __name__ == "__main__":
    sys.exit(main())
