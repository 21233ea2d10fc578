#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The main job: set everything up (Scripts/setup.sh), then bend a real mesh with the pyvista
# example and write its pictures to Examples/output/. Further arguments are passed to the
# example after `--output-dir Examples/output`.
# Needs root on Debian 12 the first time (setup.sh installs Debian packages).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

bash "$root/Scripts/setup.sh"

output_dir="$root/Examples/output"
echo "== running Examples/bend_airplane.py"
# xvfb-run -a gives the renderer a virtual X display on a machine without one; -noreset keeps
# it from resetting between two of the renderer's connections.
xvfb-run -a -s "-screen 0 1024x768x24 -noreset" "$root/.venv/bin/python" "$root/Examples/bend_airplane.py" \
  --output-dir "$output_dir" "$@"

echo "== pictures written to $output_dir:"
find "$output_dir" -maxdepth 1 -type f -name '*.png' | sort
