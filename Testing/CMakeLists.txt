# C++ tests of the filters (VTK style, one TestX(int, char*[]) per file).
add_subdirectory(Cxx)
# pytest tests of the Python package and its pyvista helpers.
add_subdirectory(Python)
# pvpython and pvbatch tests of the ParaView plugin.
add_subdirectory(ParaView)
# Every example in Examples/, run end to end, one test each (Example.<script>).
add_subdirectory(Examples)
# The benchmark of issue 8 (ctest runs its --quick configuration, label long).
add_subdirectory(Benchmarks)
