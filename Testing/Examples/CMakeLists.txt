# SPDX-License-Identifier: BSD-3-Clause
# Every script in Examples/ runs end to end as a CTest test of its own, named Example.<script>,
# so none rots: each test runs the example as a user would (its command line, into a scratch
# folder) and checks what it wrote (pictures not blank, the object really moved). The checks are
# the pytest functions of test_examples.py, one per example; the C++ example is Cxx.InstalledExample
# (Testing/Cxx). They render: under `xvfb-run -a` with a 24-bit screen when that exists.
# SUBDIVFFD_VENV_PYTHON comes from Testing/Python, _ffd_xvfb_run from Testing,
# SUBDIVFFD_PVPYTHON_EXECUTABLE from Testing/ParaView.

set(_ffd_example_launcher)
if (_ffd_xvfb_run)
  set(_ffd_example_launcher "${_ffd_xvfb_run}" -s "-screen 0 1024x768x24")
endif ()

set(_ffd_examples
  bend_airplane
  animate_bend
  interactive_control
  multiresolution
  adaptive_refine
  binding_modes
  compare_schemes)
# The teapot's recipe unites its pieces with vtkFFDBooleanUnion.
if (SUBDIVFFD_WITH_CGAL)
  list(APPEND _ffd_examples teapot_control_mesh)
else ()
  ffd_add_skipped_test(Example.teapot_control_mesh "needs CGAL")
endif ()
if (SUBDIVFFD_PVPYTHON_EXECUTABLE)
  list(APPEND _ffd_examples ffd_pvpython make_ffd_state)
endif ()

# Example.<script> runs test_<script>; an example run on the shared data folder beside the
# checkout is a test of its own, Example.<script>.SharedData, whose pytest case skips when the
# data is absent: CTest reports it as skipped (a summary line of skipped cases alone).
set(_ffd_example_tests)
foreach (example IN LISTS _ffd_examples)
  if (example STREQUAL "teapot_control_mesh")
    list(APPEND _ffd_example_tests
      "${example}|test_${example}[stand-in]" "${example}.SharedData|test_${example}[utah]")
  else ()
    list(APPEND _ffd_example_tests "${example}|test_${example}")
  endif ()
endforeach ()

foreach (example_test IN LISTS _ffd_example_tests)
  string(REPLACE "|" ";" example_test "${example_test}")
  list(GET example_test 0 name)
  list(GET example_test 1 case)
  add_test(
    NAME    Example.${name}
    COMMAND ${_ffd_example_launcher} "${SUBDIVFFD_VENV_PYTHON}" -m pytest -q
            -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/test_examples.py::${case}"
    WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
  set_tests_properties(Example.${name}
    PROPERTIES
      LABELS      "Examples"
      ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;SUBDIVFFD_PLUGIN_FILE=${SUBDIVFFD_PLUGIN_FILE};SUBDIVFFD_PVPYTHON=${SUBDIVFFD_PVPYTHON_EXECUTABLE}"
      TIMEOUT     600)
  if (name MATCHES "[.]SharedData$")
    set_tests_properties(Example.${name} PROPERTIES SKIP_REGULAR_EXPRESSION "\n[0-9]+ skipped in ")
  endif ()
endforeach ()

ffd_lock_x_display_tests()
