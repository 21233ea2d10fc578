# SPDX-License-Identifier: BSD-3-Clause
"""The package as `pip install .` left it in a venv (CTest Python.PipInstalled, pip's build).

Usage: <venv>/bin/python check_installed_package.py --version <PROJECT_VERSION>
           --dist-info <Filters/Python/dist-info>

Run by the venv's Python from a scratch folder (nothing of the source or build tree on
sys.path). Checks that:
- `subdivffd` is imported from the venv's site-packages, with its compiled modules and
  libraries there, listed in the distribution's RECORD;
- the distribution is `subdivffd` at the project's version, installed by pip, and
  subdivffd.__version__ says the same;
- its metadata agrees with the build tree's (Filters/Python/dist-info): the summary and the
  entry point `ffd = subdivffd._accessor` in pyvista's group `pyvista.accessors`;
- pip pulled neither PyPI's vtk nor a numpy of its own: no `vtk` distribution, vtkmodules and
  numpy from the system site packages (ParaView's VTK, Debian's numpy);
- a new process running `import pyvista as pv; pv.Sphere().ffd` gets our accessor.
Every check prints ok or FAIL; the exit status is 1 if any failed.
"""

import argparse
import configparser
import importlib.metadata
import subprocess
import sys
import sysconfig
from pathlib import Path

import numpy
import vtkmodules

import subdivffd

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "ParaView"))
from ffd_pv_testing import Checker  # noqa: E402

FRESH_PROCESS = "import pyvista as pv; print(type(pv.Sphere().ffd).__module__)"


def inside(path, folder):
    return Path(folder).resolve() in Path(path).resolve().parents


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--version", required=True)
    parser.add_argument("--dist-info", required=True, type=Path)
    arguments = parser.parse_args()
    checker = Checker()

    site_packages = Path(sysconfig.get_paths()["platlib"])
    package = Path(subdivffd.__file__).parent
    checker.check(package.parent.resolve() == site_packages.resolve(),
          "subdivffd imported from the venv's site-packages (%s)" % package)

    distribution = importlib.metadata.distribution("subdivffd")
    recorded = {Path(str(path)).name for path in distribution.files or []}
    for name in ("SubdivisionFFDFilters.so", "SubdivisionFFDControlMesh.so",
                 "libSubdivisionFFDFilters.so", "libSubdivisionFFDControlMesh.so", "_version.py"):
        checker.check(name in recorded and (package / name).is_file(),
              "%s installed and in the RECORD" % name)
    checker.check(distribution.version == arguments.version == subdivffd.__version__,
          "version %s (metadata), %s (project), %s (__version__)"
          % (distribution.version, arguments.version, subdivffd.__version__))
    installer = (distribution.read_text("INSTALLER") or "").strip()
    checker.check(installer == "pip", "installed by %r" % installer)

    summary = [line.split(":", 1)[1].strip()
               for line in (arguments.dist_info / "METADATA.in").read_text().splitlines()
               if line.startswith("Summary:")]
    checker.check(summary == [distribution.metadata["Summary"]],
          "summary as in the build tree's metadata")
    build_tree_entry_points = configparser.ConfigParser()
    build_tree_entry_points.read(arguments.dist_info / "entry_points.txt")
    expected = {(group, name, value) for group in build_tree_entry_points.sections()
                for name, value in build_tree_entry_points[group].items()}
    installed = {(entry.group, entry.name, entry.value) for entry in distribution.entry_points}
    checker.check(installed == expected and
          ("pyvista.accessors", "ffd", "subdivffd._accessor") in installed,
          "entry points %s, as in the build tree's" % sorted(installed))

    try:
        importlib.metadata.distribution("vtk")
        pulled_vtk = True
    except importlib.metadata.PackageNotFoundError:
        pulled_vtk = False
    checker.check(not pulled_vtk, "no vtk distribution (PyPI's wheel) in the venv")
    for module in (vtkmodules, numpy):
        checker.check(not inside(module.__file__, sys.prefix),
              "%s from the system site packages (%s)" % (module.__name__, module.__file__))

    completed = subprocess.run([sys.executable, "-c", FRESH_PROCESS], capture_output=True,
                               text=True, timeout=120)
    checker.check(completed.returncode == 0 and completed.stdout.strip() == "subdivffd._accessor",
          "new process: pv.Sphere().ffd is %r %s" % (completed.stdout.strip(), completed.stderr))

    return checker.summary()


if __name__ == "__main__":
    sys.exit(main())
