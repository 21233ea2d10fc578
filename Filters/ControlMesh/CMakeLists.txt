# SPDX-License-Identifier: BSD-3-Clause
# SubdivisionFFD::ControlMesh: control-mesh tools on VTK alone, and the control-mesh topology
# (checks, orientation, diagnosis) that the FFD filters and every tool share.
set(classes
  vtkFFDCheckControlMesh
  vtkFFDExtrudeFaces
  vtkFFDPrimitiveControlMesh
  vtkFFDRevolutionControlMesh
  vtkFFDSweepControlMesh)

# Private helpers in Private/, never installed. SubdivisionFFD::Filters reads the topology and
# the polygon lists too: it puts the folder on its own private include path, and these classes
# are exported for it alone.
set(private_classes
  vtkFFDControlMeshBuilder
  vtkFFDControlMeshTopology)
set(private_sources ${private_classes})
list(TRANSFORM private_sources PREPEND "Private/")
list(TRANSFORM private_sources APPEND ".cxx")
set(private_headers ${private_classes} vtkFFDDisjointSets vtkFFDPolygons)
list(TRANSFORM private_headers PREPEND "Private/")
list(TRANSFORM private_headers APPEND ".h")

vtk_module_add_module(SubdivisionFFD::ControlMesh
  CLASSES         ${classes}
  SOURCES         ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(SubdivisionFFD::ControlMesh
  PRIVATE "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Private>")
