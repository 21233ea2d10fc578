# SPDX-License-Identifier: BSD-3-Clause
# paraview.conf for an install into ParaView's own prefix (component paraview_conf, not part of
# a plain `cmake --install`).
#
# ParaView 5.11 lists in its Plugin Manager the plugins named in the plugin configuration files
# (`.plugins.xml`) that a file `paraview.conf` beside its executables names, one path a line,
# relative to that folder or absolute; it loads the ones marked auto_load. Without that file it
# lists only the plugins linked into it, and Debian's ParaView ships none. This one names
# ParaView's own plugins file first, so that its plugins stay listed, then ours:
#   cmake --install build --prefix /usr
#   cmake --install build --prefix /usr --component paraview_conf
# writes /usr/bin/paraview.conf, and every ParaView user's Plugin Manager lists SubdivisionFFD.
# An existing paraview.conf (another project's) is replaced: add our line to it instead.
set(_ffd_conf_lines)
if (TARGET ParaView::paraview_plugins)
  get_property(_ffd_paraview_plugins_file
    TARGET   ParaView::paraview_plugins
    PROPERTY INTERFACE_paraview_plugin_plugins_file)
  if (_ffd_paraview_plugins_file)
    list(APPEND _ffd_conf_lines "${_ffd_paraview_plugins_file}")
  endif ()
endif ()
file(RELATIVE_PATH _ffd_plugins_file_from_bindir
  "/prefix/${CMAKE_INSTALL_BINDIR}"
  "/prefix/${SUBDIVFFD_PLUGINS_FILE_DESTINATION}/SubdivisionFFD.plugins.xml")
list(APPEND _ffd_conf_lines "${_ffd_plugins_file_from_bindir}")
list(JOIN _ffd_conf_lines "\n" _ffd_conf_contents)
file(WRITE "${CMAKE_BINARY_DIR}/CMakeFiles/paraview.conf.install" "${_ffd_conf_contents}\n")
install(
  FILES       "${CMAKE_BINARY_DIR}/CMakeFiles/paraview.conf.install"
  DESTINATION "${CMAKE_INSTALL_BINDIR}"
  RENAME      "paraview.conf"
  COMPONENT   paraview_conf
  EXCLUDE_FROM_ALL)
