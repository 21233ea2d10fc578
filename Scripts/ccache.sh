# SPDX-License-Identifier: BSD-3-Clause
# Sourced by Scripts/setup.sh and Scripts/test-pip-install.sh. ccache compiles an object once
# for every build of the same sources (build/, the pip build build-pip/, a developer's fresh
# build): CMake takes the launcher from the environment when it configures a new build folder,
# and with CCACHE_BASEDIR the paths in the compile commands are relative, so build folders at
# the same depth share their objects. Expects $root, the repository's root.
if command -v ccache >/dev/null; then
  export CMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER:-ccache}
  export CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
fi
