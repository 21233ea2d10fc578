# SPDX-License-Identifier: BSD-3-Clause
"""What a ParaView process knows of the SubdivisionFFD plugin, written as JSON.

Run by TestPVFFDInstall.py in pvpython (as the script) and in the paraview GUI (through its
--script option, whose Python shell runs it after the main window is up). Reads
FFD_PROBE_OUTPUT, the JSON file to write, and FFD_PROBE_LOAD ("1": load the plugin by its name,
as the Plugin Manager's Load Selected does, if it is listed but not loaded). Writes:
- plugins: the local plugins the Plugin Manager lists at start, each name, loaded, auto_load,
  file;
- proxy: whether an FFD Control Surface could then be made and updated, its point count;
- error: the text of any exception (the GUI's shell would only print it).
"""

import json
import os
import traceback

from paraview import servermanager
from paraview import simple

result = {"plugins": [], "proxy": None, "error": None}
try:
    manager = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager()
    information = manager.GetLocalInformation()
    for index in range(information.GetNumberOfPlugins()):
        result["plugins"].append({
            "name": information.GetPluginName(index),
            "loaded": bool(information.GetPluginLoaded(index)),
            "auto_load": bool(information.GetAutoLoad(index)),
            "file": information.GetPluginFileName(index),
        })
    ours = [plugin for plugin in result["plugins"] if plugin["name"] == "SubdivisionFFD"]
    if ours and not ours[0]["loaded"] and os.environ.get("FFD_PROBE_LOAD") == "1":
        # By name, no path: the plugin configuration file told ParaView where it is.
        simple.LoadDistributedPlugin("SubdivisionFFD", ns=globals())
    # The plugin's functions: in paraview.simple when it was loaded at start-up, in this
    # script's namespace when loaded above.
    make_surface = globals().get("FFDControlSurface", getattr(simple, "FFDControlSurface", None))
    if make_surface is not None:
        control = simple.Box(XLength=2.0, YLength=2.0, ZLength=2.0)
        clean = simple.Clean(Input=control)
        surface = make_surface(Input=clean)
        surface.UpdatePipeline()
        result["proxy"] = surface.GetDataInformation().GetNumberOfPoints()
except Exception:  # noqa: BLE001 (reported in the JSON, the driver fails on it)
    result["error"] = traceback.format_exc()

with open(os.environ["FFD_PROBE_OUTPUT"], "w") as output:
    json.dump(result, output, indent=1)
