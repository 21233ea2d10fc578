# C++ tests of the filters (VTK style, one TestX(int, char*[]) per file).
add_subdirectory(Cxx)
# pytest tests of the Python package and its pyvista helpers.
if (SUBDIVFFD_WRAP_PYTHON)
  add_subdirectory(Python)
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
# The benchmark of issue 8 (ctest runs its --quick configuration, label long).
add_subdirectory(Benchmarks)
