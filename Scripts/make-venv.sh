#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# bash Scripts/make-venv.sh DIR: a virtual environment in DIR on Debian's Python that sees
# ParaView's VTK and Debian's numpy (system site packages), with pyvista 0.48.4 and pytest.
# Scripts/setup.sh makes .venv with it, Scripts/test-pip-install.sh a fresh one for `pip install .`.
# Safe to run again on the same DIR.
#
# pyvista is installed without dependencies so pip can neither pull the PyPI vtk wheel (it would
# shadow ParaView's VTK) nor upgrade numpy past the one ParaView's VTK was built with; its other
# dependencies follow with numpy pinned to Debian's.
set -euo pipefail
venv=$1
if [ ! -x "$venv/bin/python" ]; then
  echo "== creating $venv"
  /usr/bin/python3 -m venv --system-site-packages "$venv"
fi
if ! "$venv/bin/python" -c "import pyvista, pooch, scooby, cyclopts, pytest" 2>/dev/null; then
  numpy_version=$(/usr/bin/python3 -c "import numpy; print(numpy.__version__)")
  echo "numpy==$numpy_version" > "$venv/pip-constraints.txt"
  # --no-warn-conflicts: pip would report pyvista's missing `vtk` requirement as an error,
  # although ParaView's VTK is exactly what stands in for it.
  "$venv/bin/pip" install -q --no-warn-conflicts --no-deps pyvista==0.48.4
  "$venv/bin/pip" install -q --no-warn-conflicts -c "$venv/pip-constraints.txt" \
    pooch scooby typing-extensions cyclopts pytest
fi
