# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(SubdivisionFFD VERSION 0.1.0 LANGUAGES C CXX)

# SubdivisionFFD: free-form deformation through the subdivision surface of a control mesh
# (Feng et al. 2005). Three VTK modules, one per dependency: SubdivisionFFD::Filters (OpenSubdiv,
# Embree), SubdivisionFFD::ControlMesh (VTK only) and, where CGAL is found,
# SubdivisionFFD::ControlMeshCGAL. They serve ParaView (one plugin), pvpython, plain VTK Python
# and pyvista (one package, subdivffd).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# CTest first: before paraview_plugin_build (or ctest finds no tests) and before CGAL's package,
# whose CGAL_add_test.cmake declares BUILD_TESTING with a default of OFF.
include(CTest)

# Only the components we use: without COMPONENTS, ParaView's package asks for every third-party
# development package its VTK was built with (HDF5, NetCDF, ...), which Debian does not install.
# The Python wrapping and the plugin can be left out, e.g. for the sanitizer build of
# Scripts/sanitize.sh, which instruments only the module and its C++ tests.
option(SUBDIVFFD_WRAP_PYTHON "Wrap the filters for Python (package subdivffd)" ON)
option(SUBDIVFFD_BUILD_PLUGIN "Build the ParaView plugin SubdivisionFFD" ON)
set(_ffd_python_components)
if (SUBDIVFFD_WRAP_PYTHON)
  set(_ffd_python_components Python WrappingPythonCore)
endif ()
find_package(ParaView REQUIRED COMPONENTS RemotingServerManager RemotingApplication)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath vtksys FiltersGeometry
  FiltersCore FiltersExtraction FiltersGeneral FiltersModeling FiltersSources IOGeometry IOXML
  IOLegacy RenderingCore RenderingOpenGL2 InteractionStyle TestingRendering
  ${_ffd_python_components})
if (SUBDIVFFD_BUILD_PLUGIN AND PARAVIEW_USE_QT)
  # The plugin's GUI part (Plugin/) links ParaView's Qt client libraries: first the Qt modules
  # they name in their link interfaces. VTK::hdf5 and VTK::netcdf name the CMake targets of the
  # system HDF5 and NetCDF among their private dependencies, which CMake resolves for anything
  # linking them indirectly; Debian installs those libraries without their CMake files (the
  # -dev packages), and the plugin does not use them: empty stand-ins suffice.
  find_package(Qt5 REQUIRED COMPONENTS Core Gui Help Network OpenGL Svg Widgets)
  foreach (system_target IN ITEMS hdf5::hdf5 hdf5::hdf5_hl NetCDF::NetCDF)
    if (NOT TARGET ${system_target})
      add_library(${system_target} INTERFACE IMPORTED)
    endif ()
  endforeach ()
endif ()
find_package(OpenSubdiv REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The filters run their threads on TBB's pool, as many as VTK's SMP backend gives (vtkFFDThreading).
find_package(TBB REQUIRED)
# CGAL's corefinement, alpha wrap and simplification are GPL-3.0-or-later: with the CGAL module the
# build is GPL-3.0-or-later as a whole, without it BSD-3-Clause (LICENSE), which is the default.
option(SUBDIVFFD_ENABLE_CGAL
  "Build SubdivisionFFD::ControlMeshCGAL (Boolean union, automatic control mesh; GPL-3.0-or-later)"
  OFF)
set(SUBDIVFFD_WITH_CGAL OFF)
if (NOT SUBDIVFFD_ENABLE_CGAL)
  message(STATUS "SubdivisionFFD: without the CGAL module (BSD-3-Clause); "
    "-DSUBDIVFFD_ENABLE_CGAL=ON adds it (GPL-3.0-or-later)")
else ()
  find_package(CGAL QUIET)
  if (CGAL_FOUND)
    set(SUBDIVFFD_WITH_CGAL ON)
  else ()
    message(WARNING "CGAL not found: building without SubdivisionFFD::ControlMeshCGAL")
  endif ()
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Where `cmake --install` puts the module libraries and the Python package. `pip install .`
# (scikit-build-core, pyproject.toml, which defines SKBUILD) installs into the root of a wheel,
# that is site-packages: there the package folder holds its libraries too, and the wheel takes
# only the install components "runtime" and "python" (no headers, CMake files or plugin).
if (SKBUILD)
  set(ffd_library_destination "subdivffd")
  set(SUBDIVFFD_PYTHON_DESTINATION ".")
else ()
  set(ffd_library_destination "${CMAKE_INSTALL_LIBDIR}")
endif ()

set(ffd_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Core/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/ControlMesh/vtk.module")
set(ffd_requested_modules SubdivisionFFD::Filters SubdivisionFFD::ControlMesh)
if (SUBDIVFFD_WITH_CGAL)
  list(APPEND ffd_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters/ControlMeshCGAL/vtk.module")
  list(APPEND ffd_requested_modules SubdivisionFFD::ControlMeshCGAL)
endif ()
vtk_module_scan(
  MODULE_FILES     ${ffd_module_files}
  REQUEST_MODULES  ${ffd_requested_modules}
  PROVIDES_MODULES ffd_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES        ${ffd_modules}
  INSTALL_EXPORT SubdivisionFFD
  LIBRARY_DESTINATION "${ffd_library_destination}"
  INSTALL_HEADERS ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/SubdivisionFFD"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/SubdivisionFFD")

# find_package(SubdivisionFFD) for C++ users of an installed tree.
include(CMakePackageConfigHelpers)
configure_file(cmake/SubdivisionFFDConfig.cmake.in
  "${CMAKE_BINARY_DIR}/SubdivisionFFDConfig.cmake" @ONLY)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/SubdivisionFFDConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/SubdivisionFFDConfig.cmake"
  "${CMAKE_BINARY_DIR}/SubdivisionFFDConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/SubdivisionFFD")

# Python package `subdivffd`: the wrapped classes plus our pyvista helpers.
if (SUBDIVFFD_WRAP_PYTHON)
  if (NOT SKBUILD)
    vtk_module_python_default_destination(SUBDIVFFD_PYTHON_DESTINATION)
  endif ()
  vtk_module_wrap_python(
    MODULES             ${ffd_modules}
    INSTALL_HEADERS     OFF
    PYTHON_PACKAGE      "subdivffd"
    MODULE_DESTINATION  "${SUBDIVFFD_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${ffd_library_destination}"
    TARGET              SubdivisionFFD::Python
    BUILD_STATIC        OFF)
  set(SUBDIVFFD_PYTHON_DIR "${CMAKE_BINARY_DIR}/${SUBDIVFFD_PYTHON_DESTINATION}")
  add_subdirectory(Filters/Python)
endif ()

if (SUBDIVFFD_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    ENABLE_BY_DEFAULT ON
    PROVIDES_PLUGINS  ffd_plugins)
  # ParaView's own layout: <libdir>/<PARAVIEW_PLUGIN_SUBDIR>/SubdivisionFFD/SubdivisionFFD.so
  # (the subdirectory is paraview-5.11/plugins here), and beside the plugin folders a plugin
  # configuration file naming them, which ParaView reads from
  # PV_PLUGIN_CONFIG_FILE or from the paraview.conf beside its executables
  # (Documentation/install.md; installed below as the component paraview_conf).
  paraview_plugin_build(
    RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
    PLUGINS_FILE_NAME    "SubdivisionFFD.plugins.xml"
    PLUGINS ${ffd_plugins})
  set(SUBDIVFFD_PLUGINS_FILE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}")
  include(cmake/SubdivisionFFDParaViewConf.cmake)
  set(ffd_plugin_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}")
  set(SUBDIVFFD_PLUGIN_FILE "${ffd_plugin_dir}/SubdivisionFFD/SubdivisionFFD.so")
endif ()

# The libFuzzer target of Testing/Fuzz (clang only; Scripts/fuzz.sh configures it).
option(SUBDIVFFD_BUILD_FUZZER "Build the libFuzzer target ffd_fuzz (needs clang)" OFF)
if (BUILD_TESTING)
  add_subdirectory(Testing)
elseif (SUBDIVFFD_BUILD_FUZZER)
  add_subdirectory(Testing/Fuzz)
endif ()
