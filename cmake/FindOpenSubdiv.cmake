# SPDX-License-Identifier: BSD-3-Clause
# FindOpenSubdiv
# --------------
# Finds OpenSubdiv's CPU library and headers and defines the imported target
# OpenSubdiv::osdCPU.
#
# Written because Debian 12's OpenSubdivConfig.cmake names static libraries
# (libosdCPU_static.a) that the package does not ship, so find_package(CONFIG)
# fails at configure time. Only the shared CPU library and the Far/Sdc headers
# are needed here.

find_path(OpenSubdiv_INCLUDE_DIR
  NAMES opensubdiv/far/topologyRefinerFactory.h
  DOC "Directory that holds opensubdiv/far/...")
find_library(OpenSubdiv_osdCPU_LIBRARY
  NAMES osdCPU
  DOC "OpenSubdiv CPU library")

if (OpenSubdiv_INCLUDE_DIR AND EXISTS "${OpenSubdiv_INCLUDE_DIR}/opensubdiv/version.h")
  foreach (_osd_part IN ITEMS MAJOR MINOR PATCH)
    file(STRINGS "${OpenSubdiv_INCLUDE_DIR}/opensubdiv/version.h" _osd_line
      REGEX "#define OPENSUBDIV_VERSION_${_osd_part} [0-9]+")
    string(REGEX REPLACE ".* ([0-9]+).*" "\\1" _osd_${_osd_part} "${_osd_line}")
  endforeach ()
  set(OpenSubdiv_VERSION "${_osd_MAJOR}.${_osd_MINOR}.${_osd_PATCH}")
endif ()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenSubdiv
  REQUIRED_VARS OpenSubdiv_osdCPU_LIBRARY OpenSubdiv_INCLUDE_DIR
  VERSION_VAR OpenSubdiv_VERSION)

if (OpenSubdiv_FOUND AND NOT TARGET OpenSubdiv::osdCPU)
  add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
  set_target_properties(OpenSubdiv::osdCPU PROPERTIES
    IMPORTED_LOCATION "${OpenSubdiv_osdCPU_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${OpenSubdiv_INCLUDE_DIR}")
endif ()
mark_as_advanced(OpenSubdiv_INCLUDE_DIR OpenSubdiv_osdCPU_LIBRARY)
