# SPDX-License-Identifier: BSD-3-Clause
# ffd_benchmark: speed and memory against vtkDeformPointSet. The full benchmark is run
# by hand (build-dir/bin/ffd_benchmark, see --help); ctest runs only its --quick smoke run.
add_executable(ffd_benchmark ffd_benchmark.cxx ffd_benchmark_refine.cxx)
# The refine case shares the set-up and measures of the C++ test of vtkFFDAdaptiveRefine.
target_include_directories(ffd_benchmark PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx")
target_link_libraries(ffd_benchmark PRIVATE
  SubdivisionFFD::Filters
  SubdivisionFFD::ControlMesh
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::CommonMath
  VTK::FiltersCore
  VTK::FiltersGeneral
  VTK::FiltersModeling
  VTK::FiltersSources
  VTK::IOGeometry
  TBB::tbb)
# The tear measurement is shared with Cxx.TestFFDBlendedBinding.
target_include_directories(ffd_benchmark PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx")
target_compile_definitions(ffd_benchmark PRIVATE
  SUBDIVFFD_DATA_DIR="${SUBDIVFFD_DATA_DIR}")

add_test(NAME Benchmark.Quick COMMAND ffd_benchmark --quick)
set_tests_properties(Benchmark.Quick PROPERTIES
  LABELS long
  TIMEOUT 600
  FAIL_REGULAR_EXPRESSION "ERROR:")
