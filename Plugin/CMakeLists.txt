# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin `SubdivisionFFD`: the three modules, one server-manager XML file each (and
# one for the adaptive refinement of SubdivisionFFD::Filters).
#
# The VTK modules are built (and wrapped for Python) by the top-level CMakeLists.txt with
# vtk_module_build, so they are listed here by name only: no MODULE_FILES, which would make
# paraview_add_plugin scan and build them a second time. paraview_add_plugin wraps the listed
# modules for ParaView's client-server layer itself (vtk_module_wrap_client_server) and links the
# wrapping into the plugin library.
set(ffd_plugin_modules SubdivisionFFD::Filters SubdivisionFFD::ControlMesh)
set(ffd_plugin_xmls SubdivisionFFDFilters.xml SubdivisionFFDAdaptiveRefine.xml
  SubdivisionFFDControlMesh.xml)
if (SUBDIVFFD_WITH_CGAL)
  list(APPEND ffd_plugin_modules SubdivisionFFD::ControlMeshCGAL)
  list(APPEND ffd_plugin_xmls SubdivisionFFDControlMeshCGAL.xml)
endif ()

# The GUI part, where ParaView has its Qt client: the handle of FFD Move Control Points
# (panel_widget "FFDMoveHandle"). pvpython, pvbatch and pvserver load the same library and
# leave it unused.
set(ffd_plugin_ui_interfaces)
set(ffd_plugin_ui_sources)
if (PARAVIEW_USE_QT)
  set(CMAKE_AUTOMOC ON)
  paraview_plugin_add_property_widget(
    KIND       GROUP_WIDGET
    TYPE       "FFDMoveHandle"
    CLASS_NAME pqFFDMoveHandlePropertyWidget
    INTERFACES ffd_plugin_ui_interfaces
    SOURCES    ffd_plugin_ui_sources)
  list(APPEND ffd_plugin_ui_sources
    pqFFDMoveHandlePropertyWidget.cxx
    pqFFDMoveHandlePropertyWidget.h)
endif ()

paraview_add_plugin(SubdivisionFFD
  VERSION            "${PROJECT_VERSION}"
  MODULES            ${ffd_plugin_modules}
  SERVER_MANAGER_XML ${ffd_plugin_xmls}
  UI_INTERFACES      ${ffd_plugin_ui_interfaces}
  SOURCES            ${ffd_plugin_ui_sources})
if (PARAVIEW_USE_QT)
  target_link_libraries(SubdivisionFFD PRIVATE ParaView::pqApplicationComponents)
endif ()
