# SPDX-License-Identifier: BSD-3-Clause
# ffd_benchmark: speed and memory against vtkDeformPointSet (issue 8). The full benchmark is run
# by hand (build-dir/bin/ffd_benchmark, see --help); ctest runs only its --quick smoke run.
add_executable(ffd_benchmark ffd_benchmark.cxx)
target_link_libraries(ffd_benchmark PRIVATE
  SubdivisionFFD::Filters
  SubdivisionFFD::ControlMesh
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::CommonMath
  VTK::FiltersCore
  VTK::FiltersGeneral
  VTK::FiltersSources
  VTK::IOGeometry
  TBB::tbb)
target_compile_definitions(ffd_benchmark PRIVATE
  SUBDIVFFD_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data")

add_test(NAME Benchmark.Quick COMMAND ffd_benchmark --quick)
set_tests_properties(Benchmark.Quick PROPERTIES
  LABELS long
  TIMEOUT 600
  FAIL_REGULAR_EXPRESSION "ERROR:")
