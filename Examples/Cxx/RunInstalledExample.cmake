# SPDX-License-Identifier: BSD-3-Clause
# ctest driver for the C++ example: install this build to a scratch prefix, configure and build
# Examples/Cxx against it with find_package(SubdivisionFFD), and run the program.
# Expects -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=...
foreach (step IN ITEMS install configure build run)
  if (step STREQUAL "install")
    set(command "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
  elseif (step STREQUAL "configure")
    set(command "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Examples/Cxx" -B "${WORK_DIR}/build" -G Ninja
      "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release)
  elseif (step STREQUAL "build")
    set(command "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
  else ()
    set(command "${WORK_DIR}/build/ffd_bend_box")
  endif ()
  execute_process(COMMAND ${command} RESULT_VARIABLE result)
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "the C++ example failed at its ${step} step (${result})")
  endif ()
endforeach ()
