# SPDX-License-Identifier: BSD-3-Clause
# SubdivisionFFD::ControlMeshCGAL: the control-mesh tools that need CGAL (Boolean union by
# corefinement, automatic control mesh by alpha wrapping and simplification). CGAL's packages
# used here are GPL-3.0-or-later: a build with this module is GPL-3.0-or-later as a whole.
set(classes
  vtkFFDAutoControlMesh
  vtkFFDBooleanUnion)

# Private helpers in Private/: CGAL types stay in there.
set(private_sources
  Private/vtkFFDCGALDefects.cxx
  Private/vtkFFDCGALMeshing.cxx
  Private/vtkFFDCGALUnion.cxx
  Private/vtkFFDCGALWrap.cxx)

vtk_module_add_module(SubdivisionFFD::ControlMeshCGAL
  CLASSES         ${classes}
  SOURCES         ${private_sources}
  PRIVATE_HEADERS Private/vtkFFDCGALDefects.h Private/vtkFFDCGALMeshing.h)
vtk_module_include(SubdivisionFFD::ControlMeshCGAL
  PRIVATE "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Private>")
vtk_module_link(SubdivisionFFD::ControlMeshCGAL PRIVATE CGAL::CGAL)

# CGAL's Garland-Heckbert simplification needs Eigen; without Eigen the automatic control mesh
# falls back to Lindstrom-Turk.
find_package(Eigen3 3.1.0 QUIET)
include(CGAL_Eigen3_support)
if (TARGET CGAL::Eigen3_support)
  vtk_module_link(SubdivisionFFD::ControlMeshCGAL PRIVATE CGAL::Eigen3_support)
endif ()
