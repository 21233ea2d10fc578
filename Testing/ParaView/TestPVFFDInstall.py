# SPDX-License-Identifier: BSD-3-Clause
"""`cmake --install` to a scratch prefix, then ParaView finds the plugin with no path typed.

Usage: python3 TestPVFFDInstall.py --cmake <cmake> --build-dir <build> --work-dir <scratch>
           --paraview <paraview> --pvpython <pvpython>
(under xvfb-run: the paraview GUI opens a window.)

ParaView 5.11 lists in its Plugin Manager the plugins named in plugin configuration files
(Documentation/install.md). The install lays out <prefix>/lib/paraview-5.11/plugins/ as
ParaView does: SubdivisionFFD/SubdivisionFFD.so and SubdivisionFFD.plugins.xml naming it. Every
ParaView process starts with a fresh HOME (no Plugin Manager settings, nothing loaded before)
and ffd_plugin_probe.py reports what it sees. Checked:
- PV_PLUGIN_CONFIG_FILE=<the installed .plugins.xml>: pvpython and the paraview GUI list
  SubdivisionFFD, loaded from the installed file, and make an FFD Control Surface;
- the install's paraview.conf (component paraview_conf) beside the paraview and pvpython
  executables of the prefix (links to ParaView's, standing for an install into ParaView's own
  prefix), no environment variable: the GUI lists SubdivisionFFD with ParaView's own plugins,
  not loaded (auto_load 0); the GUI and pvpython load it by name (LoadDistributedPlugin, what
  the Plugin Manager's Load Selected does with the listed file) and make the filter;
- the same ParaView without either lists no SubdivisionFFD (the listing comes from the files).
Every check prints ok or FAIL; the exit status is 1 if any failed.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from ffd_pv_testing import Checker  # noqa: E402

PROBE = HERE / "ffd_plugin_probe.py"
PLUGINS_FOLDER = Path("lib") / "paraview-5.11" / "plugins"


def run(command, **keywords):
    print("$ " + " ".join(str(part) for part in command), flush=True)
    return subprocess.run([str(part) for part in command], check=True, timeout=300, **keywords)


def fresh_environment(home, **variables):
    """The test's environment less anything that points ParaView at plugins or settings."""
    environment = {name: value for name, value in os.environ.items()
                   if not name.startswith(("PV_PLUGIN", "XDG_", "PARAVIEW_"))}
    if home.exists():
        shutil.rmtree(home)
    home.mkdir(parents=True)
    environment.update(HOME=str(home), **variables)
    return environment


def probe(executable, gui, work, name, load=False, **variables):
    """Start `executable` with a fresh HOME, run the probe in it, return what it wrote."""
    output = work / (name + ".json")
    output.unlink(missing_ok=True)
    environment = fresh_environment(work / ("home-" + name), FFD_PROBE_OUTPUT=str(output),
                                    FFD_PROBE_LOAD="1" if load else "0", **variables)
    if gui:
        command = [executable, "--script=%s" % PROBE, "--exit"]
    else:
        command = [executable, PROBE]
    completed = subprocess.run([str(part) for part in command], env=environment, timeout=300,
                               capture_output=True, text=True)
    if not output.exists():
        print(completed.stdout + completed.stderr)
        return {"plugins": [], "proxy": None, "error": "no output from " + name}
    result = json.loads(output.read_text())
    if result["error"]:
        print(result["error"])
    return result


def ours(result):
    found = [plugin for plugin in result["plugins"] if plugin["name"] == "SubdivisionFFD"]
    return found[0] if found else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for option in ("--cmake", "--build-dir", "--work-dir", "--paraview", "--pvpython"):
        parser.add_argument(option, required=True)
    arguments = parser.parse_args()
    work = Path(arguments.work_dir)
    prefix = work / "prefix"
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    checker = Checker()

    run([arguments.cmake, "--install", arguments.build_dir, "--prefix", prefix],
        stdout=subprocess.DEVNULL)
    run([arguments.cmake, "--install", arguments.build_dir, "--prefix", prefix,
         "--component", "paraview_conf"])
    plugins_folder = prefix / PLUGINS_FOLDER
    plugin_file = (plugins_folder / "SubdivisionFFD" / "SubdivisionFFD.so").resolve()
    plugins_xml = plugins_folder / "SubdivisionFFD.plugins.xml"
    checker.check(plugin_file.is_file(), "installed %s" % plugin_file.relative_to(prefix))
    checker.check(plugins_xml.is_file()
                  and '<Plugin name="SubdivisionFFD"' in plugins_xml.read_text(),
                  "installed %s naming SubdivisionFFD" % plugins_xml.relative_to(prefix))

    # 1. PV_PLUGIN_CONFIG_FILE, for an install anywhere.
    for executable, gui in ((arguments.pvpython, False), (arguments.paraview, True)):
        label = "%s with PV_PLUGIN_CONFIG_FILE" % Path(executable).name
        result = probe(executable, gui, work, Path(executable).name + "-config-file",
                       PV_PLUGIN_CONFIG_FILE=str(plugins_xml))
        plugin = ours(result)
        checker.check(plugin is not None and plugin["loaded"],
                      "%s: SubdivisionFFD listed and loaded" % label)
        checker.check(plugin is not None and Path(plugin["file"]).resolve() == plugin_file,
                      "%s: loaded from the installed plugin file" % label)
        checker.check(result["proxy"] is not None and result["proxy"] > 100,
                      "%s: FFD Control Surface made (%s points)" % (label, result["proxy"]))

    # 2. paraview.conf beside the executables, no environment variable.
    bin_folder = prefix / "bin"
    checker.check((bin_folder / "paraview.conf").is_file(), "installed bin/paraview.conf")
    for executable in (arguments.paraview, arguments.pvpython):
        (bin_folder / Path(executable).name).symlink_to(executable)
    local_paraview = bin_folder / Path(arguments.paraview).name
    local_pvpython = bin_folder / Path(arguments.pvpython).name

    result = probe(local_paraview, True, work, "paraview-conf", load=True)
    plugin = ours(result)
    checker.check(plugin is not None and not plugin["loaded"] and not plugin["auto_load"],
                  "paraview with paraview.conf: SubdivisionFFD listed in the Plugin Manager, "
                  "not loaded")
    checker.check(plugin is not None and Path(plugin["file"]).resolve() == plugin_file,
                  "paraview with paraview.conf: listed with the installed plugin file")
    checker.check(len(result["plugins"]) > 10,
                  "paraview with paraview.conf: ParaView's own plugins listed too (%d)"
                  % len(result["plugins"]))
    checker.check(result["proxy"] is not None and result["proxy"] > 100,
                  "paraview with paraview.conf: loads SubdivisionFFD by name, FFD Control "
                  "Surface made (%s points)" % result["proxy"])
    result = probe(local_pvpython, False, work, "pvpython-conf", load=True)
    checker.check(ours(result) is not None and result["proxy"] is not None
                  and result["proxy"] > 100,
                  "pvpython with paraview.conf: loads SubdivisionFFD by name, FFD Control "
                  "Surface made (%s points)" % result["proxy"])

    # 3. The control: the same ParaView with neither.
    result = probe(arguments.paraview, True, work, "paraview-plain")
    checker.check(result["error"] is None and ours(result) is None,
                  "paraview with neither: no SubdivisionFFD listed (%d plugins)"
                  % len(result["plugins"]))
    return checker.summary()


if __name__ == "__main__":
    sys.exit(main())
