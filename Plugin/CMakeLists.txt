# The ParaView plugin `SubdivisionFFD`.
#
# The VTK module SubdivisionFFD::Filters is built (and wrapped for Python) by
# the top-level CMakeLists.txt with vtk_module_build, so it is listed here by
# name only: no MODULE_FILES, which would make paraview_add_plugin scan and
# build the module a second time. paraview_add_plugin wraps the listed module
# for ParaView's client-server layer itself (vtk_module_wrap_client_server) and
# links the wrapping into the plugin library.
paraview_add_plugin(SubdivisionFFD
  VERSION            "${PROJECT_VERSION}"
  MODULES            SubdivisionFFD::Filters
  SERVER_MANAGER_XML SubdivisionFFD.xml)
