# SPDX-License-Identifier: BSD-3-Clause
# The GUI tests take one lock: ParaView's window and its recorded events want the screen to
# themselves. Every other test that renders starts its own X server through ffd-xvfb-run.sh,
# which searches for a free display from a random number, so those run beside each other.
# Each folder below calls this at its end (the property can only be set where a test is made).
function (ffd_lock_x_display_tests)
  get_property(_ffd_tests DIRECTORY PROPERTY TESTS)
  foreach (_ffd_test IN LISTS _ffd_tests)
    if (_ffd_test MATCHES "^ParaView\\.GUI")
      set_property(TEST "${_ffd_test}" APPEND PROPERTY RESOURCE_LOCK ffd_x_display)
    endif ()
  endforeach ()
endfunction ()

# Tests whose code or set-up differs in pip's build (Scripts/test-pip-install.sh: CGAL off, the
# wheel's layout) carry the label PipBuild; that build runs only them, since every other test
# runs the same code as in build/.
function (ffd_label_pip_build_tests)
  set_property(TEST ${ARGN} APPEND PROPERTY LABELS PipBuild)
endfunction ()

# The public meshes some tests read (spot, the teapot, the rocker arm: ../shared/data beside the
# checkout by default). Tests that need a mesh that is absent report themselves skipped.
set(SUBDIVFFD_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the public test meshes (spot.obj, teapot.obj, ...)")

# Tests that render start their own X server through ffd-xvfb-run.sh: xvfb-run -a, searching for
# a free display from a random number (see there why).
find_program(SUBDIVFFD_XVFB_RUN_EXECUTABLE xvfb-run
  DOC "xvfb-run, to give the tests that render a display")
mark_as_advanced(SUBDIVFFD_XVFB_RUN_EXECUTABLE)
set(_ffd_xvfb_run)
if (SUBDIVFFD_XVFB_RUN_EXECUTABLE)
  set(_ffd_xvfb_run "${CMAKE_CURRENT_SOURCE_DIR}/ffd-xvfb-run.sh")
endif ()

# A test that cannot run in this build (one that needs CGAL, in a build without it) is still
# listed, and CTest reports it as skipped, with the reason, rather than passed or missing.
function (ffd_add_skipped_test name reason)
  add_test(NAME "${name}" COMMAND "${CMAKE_COMMAND}" -E echo "${name} ${reason}: skipped")
  set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "${reason}: skipped")
  ffd_label_pip_build_tests("${name}")
endfunction ()

# C++ tests of the filters (VTK style, one TestX(int, char*[]) per file).
add_subdirectory(Cxx)
# pytest tests of the Python package and its pyvista helpers.
if (SUBDIVFFD_WRAP_PYTHON)
  add_subdirectory(Python)
  # The trame app in a real browser and the example notebook, label App.
  add_subdirectory(App)
endif ()
# pvpython and pvbatch tests of the ParaView plugin.
if (SUBDIVFFD_BUILD_PLUGIN AND SUBDIVFFD_WRAP_PYTHON)
  add_subdirectory(ParaView)
  # Every example in Examples/, run end to end, one test each (Example.<script>); one of them
  # is a pvpython script that loads the plugin.
  add_subdirectory(Examples)
endif ()
# Fuzzing: the replay of the fuzzer's regression inputs, and the libFuzzer target (option).
add_subdirectory(Fuzz)
# The benchmark (ctest runs its --quick configuration, label long); the pip and sanitizer
# builds leave it out.
option(SUBDIVFFD_BUILD_BENCHMARK "Build ffd_benchmark (Testing/Benchmarks)" ON)
if (SUBDIVFFD_BUILD_BENCHMARK)
  add_subdirectory(Benchmarks)
endif ()

