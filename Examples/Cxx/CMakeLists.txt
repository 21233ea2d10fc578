# SPDX-License-Identifier: BSD-3-Clause
# A C++ program that uses an installed SubdivisionFFD:
#   cmake -S Examples/Cxx -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-example && build-example/ffd_bend_box
cmake_minimum_required(VERSION 3.16)
project(FFDBendBox C CXX)
find_package(SubdivisionFFD REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources)
add_executable(ffd_bend_box ffd_bend_box.cxx)
target_link_libraries(ffd_bend_box PRIVATE SubdivisionFFD::Filters VTK::FiltersSources)
