#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Everything a fresh Debian 12 machine needs, as root: the Debian packages, the C++ build
# (module, Python wrapping, ParaView plugin, tests) in build/, and a virtual environment .venv
# that sees ParaView's VTK and our `subdivffd` package. Safe to run again: each step skips
# what is already done.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

debian_packages=(
  paraview paraview-dev python3-paraview
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev qtxmlpatterns5-dev-tools
  libqt5opengl5-dev
  libopenmpi-dev libosd-dev libembree-dev libcgal-dev libtbb-dev
  libeigen3-dev # the volume binding's sparse Cholesky (and ParaView's CMake package)
  # Development files ParaView's CMake package looks for behind the VTK components we use.
  libdouble-conversion-dev liblz4-dev liblzma-dev libexpat1-dev libfreetype-dev libpng-dev
  libjpeg-dev libtiff-dev zlib1g-dev libglew-dev libgl2ps-dev libxml2-dev
  libutfcpp-dev libx11-dev libgl-dev
  cmake ninja-build g++ ccache python3-venv python3-numpy python3-matplotlib python3-pil
  # Progress bars (progress_bar=True) and the GIF of Examples/animate_bend.py.
  python3-tqdm python3-imageio
  xvfb xauth
  # The browser tests of the trame app drive it through Playwright (Scripts/app-requirements.txt).
  chromium
)

build_project() {
  echo "== building in $root/build"
  # Debian's Python, the one ParaView's VTK was built with: another python3 earlier in PATH
  # (pyenv, conda) would otherwise give the wrapping its headers. The project's own build has
  # every module, the GPL-3.0-or-later CGAL one too (the default leaves it out).
  cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON \
    -DSUBDIVFFD_ENABLE_CGAL=ON -DPython3_EXECUTABLE=/usr/bin/python3
  cmake --build "$root/build"
}

# The venv (Scripts/make-venv.sh) imports the package from build/ through a .pth file, with no
# environment variables.
make_venv() {
  local venv="$root/.venv"
  bash "$root/Scripts/make-venv.sh" "$venv"
  local site
  site=$("$venv/bin/python" -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
  grep -o '^[^#]*' "$root/build/subdivffd-python-dir.txt" > "$site/subdivffd-build.pth"
  "$venv/bin/python" -c "import subdivffd, pyvista; print('subdivffd from', subdivffd.__file__)"
}

# shellcheck source=Scripts/debian-packages.sh
source "$root/Scripts/debian-packages.sh"
install_debian_packages "${debian_packages[@]}"
# shellcheck source=Scripts/ccache.sh
source "$root/Scripts/ccache.sh"
build_project
make_venv
