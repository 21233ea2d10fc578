# SPDX-License-Identifier: BSD-3-Clause
# Fuzzing of the three filters (issue 10). FFDFuzzFilters.cxx turns bytes into control meshes,
# settings and objects and checks the filters' contract. Two drivers share it:
# - ffd_fuzz_replay, built in every testing build with the project's compiler: ctest replays the
#   inputs of regressions/ (every crash the fuzzer found) and seeds/ with it;
# - ffd_fuzz, the libFuzzer target, only with SUBDIVFFD_BUILD_FUZZER=ON and clang (configured by
#   Scripts/fuzz.sh with -fsanitize=fuzzer-no-link,address,undefined for the module).
if (BUILD_TESTING)
  add_executable(ffd_fuzz_replay FFDFuzzReplay.cxx FFDFuzzFilters.cxx)
  target_link_libraries(ffd_fuzz_replay PRIVATE SubdivisionFFD::Filters SubdivisionFFD::ControlMesh VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersSources)
  add_test(NAME Fuzz.Regressions
    COMMAND ffd_fuzz_replay "${CMAKE_CURRENT_SOURCE_DIR}/regressions"
      "${CMAKE_CURRENT_SOURCE_DIR}/seeds")
  # Passes on the replay's exit code (a broken contract aborts), never on its output alone.
  set_tests_properties(Fuzz.Regressions PROPERTIES
    FAIL_REGULAR_EXPRESSION "contract broken;ERROR:"
    LABELS                  memcheck)
endif ()

if (SUBDIVFFD_BUILD_FUZZER)
  add_executable(ffd_fuzz FFDFuzzTarget.cxx FFDFuzzFilters.cxx)
  target_link_libraries(ffd_fuzz PRIVATE SubdivisionFFD::Filters SubdivisionFFD::ControlMesh VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersSources)
  target_link_options(ffd_fuzz PRIVATE -fsanitize=fuzzer)
endif ()
