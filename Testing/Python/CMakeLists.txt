# SPDX-License-Identifier: BSD-3-Clause
# pytest tests of the Python package `subdivffd` and its pyvista helpers, one CTest test a file.
#
# They use the virtual environment of Scripts/setup.sh (<repo>/.venv), which imports
# `subdivffd` from this build tree through a .pth file. The venv is made after the build, so it
# is checked when the test runs, not here. The test renders (the example writes PNGs): it runs
# under `xvfb-run -a` when that exists, with a 24-bit screen, which has a GLX visual.

set(SUBDIVFFD_VENV_PYTHON "${CMAKE_SOURCE_DIR}/.venv/bin/python"
  CACHE FILEPATH "Python of the venv with pyvista and pytest that imports subdivffd")
mark_as_advanced(SUBDIVFFD_VENV_PYTHON)

set(_ffd_pytest_launcher)
if (_ffd_xvfb_run)
  set(_ffd_pytest_launcher "${_ffd_xvfb_run}" -s "-screen 0 1024x768x24")
endif ()

# sh script: $1 is the venv Python to check, the rest is the command to run.
set(_ffd_check_venv [=[
python="$1"
shift
if [ ! -x "$python" ]
then
  echo "Python.pytest: no Python at $python. Run Scripts/setup.sh to create the venv, or" \
       "configure with -DSUBDIVFFD_VENV_PYTHON=<python with pyvista, pytest and subdivffd>." >&2
  exit 1
fi
exec "$@"
]=])

# One CTest test a file (Python.pytest.<file>), so that `ctest -j` runs them beside the C++
# tests instead of as one long test at the end. The tests of the CGAL tools (and of the manual's
# blocks that use them) are skipped in a build without CGAL.
set(_ffd_cgal_tests test_control_mesh_cgal test_readme_cgal)
file(GLOB _ffd_pytest_files RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
set(_ffd_pytest_tests)
foreach (_ffd_file IN LISTS _ffd_pytest_files)
  get_filename_component(_ffd_stem "${_ffd_file}" NAME_WE)
  set(_ffd_test "Python.pytest.${_ffd_stem}")
  if (_ffd_stem IN_LIST _ffd_cgal_tests AND NOT SUBDIVFFD_WITH_CGAL)
    ffd_add_skipped_test("${_ffd_test}" "needs CGAL")
    continue ()
  endif ()
  add_test(
    NAME    "${_ffd_test}"
    COMMAND sh -c "${_ffd_check_venv}" check-venv "${SUBDIVFFD_VENV_PYTHON}"
            ${_ffd_pytest_launcher} "${SUBDIVFFD_VENV_PYTHON}" -m pytest -q
            -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/${_ffd_file}"
    WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
  list(APPEND _ffd_pytest_tests "${_ffd_test}")
endforeach ()
set_tests_properties(${_ffd_pytest_tests}
  PROPERTIES
    LABELS      "Python;PipBuild"
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT     600)

if (SKBUILD)
  # pip's build (Scripts/test-pip-install.sh): the package as pip installed it into the venv.
  add_test(
    NAME    Python.PipInstalled
    COMMAND "${SUBDIVFFD_VENV_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_installed_package.py"
            --version "${PROJECT_VERSION}"
            --dist-info "${CMAKE_SOURCE_DIR}/Filters/Python/dist-info"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Python.PipInstalled PROPERTIES LABELS "Python;PipBuild")
endif ()

# Plain VTK Python (Debian's, without pyvista) imports the package and uses the filters.
add_test(
  NAME    Python.ImportWithoutPyvista
  COMMAND /usr/bin/python3 -c
          "import subdivffd, importlib.util; assert importlib.util.find_spec('pyvista') is None; subdivffd.vtkFFDControlSurface().SetSchemeToCatmullClark(); print('filters without pyvista: ok')"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
set_tests_properties(Python.ImportWithoutPyvista
  PROPERTIES
    LABELS      "Python;PipBuild"
    ENVIRONMENT "PYTHONPATH=${SUBDIVFFD_PYTHON_DIR}"
    PASS_REGULAR_EXPRESSION "filters without pyvista: ok")

ffd_lock_x_display_tests()
