#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# bash Scripts/make-venv.sh DIR: a virtual environment in DIR on Debian's Python that sees
# ParaView's VTK and Debian's numpy (system site packages), with pyvista 0.48.4 and pytest, and
# the trame app's packages, the notebook tools and Playwright (Scripts/app-requirements.txt).
# Scripts/setup.sh makes .venv with it, Scripts/test-pip-install.sh a fresh one for `pip install .`
# with --without-app (the tests of pip's build do not drive the browser). Safe to run again on
# the same DIR.
#
# pyvista is installed without dependencies so pip can neither pull the PyPI vtk wheel (it would
# shadow ParaView's VTK) nor upgrade numpy past the one ParaView's VTK was built with; its other
# dependencies follow with numpy pinned to Debian's, and so do the app's pinned packages. At the
# end the venv must still import ParaView's VTK and Debian's numpy, or the script fails.
set -euo pipefail
venv=$1
with_app=1
[ "${2:-}" = --without-app ] && with_app=0
requirements="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/app-requirements.txt"
if [ ! -x "$venv/bin/python" ]; then
  echo "== creating $venv"
  /usr/bin/python3 -m venv --system-site-packages "$venv"
fi
numpy_version=$(/usr/bin/python3 -c "import numpy; print(numpy.__version__)")
echo "numpy==$numpy_version" > "$venv/pip-constraints.txt"
if ! "$venv/bin/python" -c "import pyvista, pooch, scooby, cyclopts, pytest" 2>/dev/null; then
  # --no-warn-conflicts: pip would report pyvista's missing `vtk` requirement as an error,
  # although ParaView's VTK is exactly what stands in for it.
  "$venv/bin/pip" install -q --no-warn-conflicts --no-deps pyvista==0.48.4
  "$venv/bin/pip" install -q --no-warn-conflicts -c "$venv/pip-constraints.txt" \
    pooch scooby typing-extensions cyclopts pytest
fi
# The app's set, checked by its version pins: a changed pin installs again.
if [ "$with_app" = 1 ] && ! "$venv/bin/python" - "$requirements" <<'CHECK' 2>/dev/null; then
import re, sys
from importlib.metadata import version
for line in open(sys.argv[1]):
    pin = re.match(r"([\w.-]+)==(\S+)", line)
    if pin and version(pin[1]) != pin[2]:
        sys.exit(1)
CHECK
  "$venv/bin/pip" install -q --no-warn-conflicts -c "$venv/pip-constraints.txt" \
    -r "$requirements"
fi
"$venv/bin/python" - "$numpy_version" <<'CHECK'
import sys
import numpy, vtkmodules
assert vtkmodules.__file__.startswith("/usr/lib/python3/dist-packages/"), \
    f"the venv imports another VTK than ParaView's: {vtkmodules.__file__}"
assert numpy.__version__ == sys.argv[1], \
    f"the venv imports numpy {numpy.__version__}, not Debian's {sys.argv[1]}"
CHECK
