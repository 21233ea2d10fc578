#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Style checks, seconds each: clang-format (Debian's clang-format-14, the project's
# .clang-format, VTK's style) over every C++ file git knows, and ruff (pinned, in .venv; its
# rules in pyproject.toml) over the Python. Prints what differs and exits non-zero when anything
# does. Run as root on Debian 12 after Scripts/setup.sh (which makes .venv); installs what it
# needs. `clang-format-14 -i FILE` and `.venv/bin/ruff check --fix` repair most findings.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
# shellcheck source=Scripts/debian-packages.sh
source "$root/Scripts/debian-packages.sh"
install_debian_packages clang-format-14
ruff_version=0.17.5
if [ "$(.venv/bin/ruff --version 2>/dev/null)" != "ruff $ruff_version" ]; then
  .venv/bin/pip install -q "ruff==$ruff_version"
fi
status=0
echo "== clang-format: $(git ls-files '*.cxx' '*.h' | wc -l) C++ files"
git ls-files -z '*.cxx' '*.h' | xargs -0 clang-format-14 --dry-run -Werror || status=1
echo "== ruff check"
.venv/bin/ruff check --no-cache . || status=1
exit "$status"
