# The pure-Python part of the `subdivffd` package is copied next to the wrapped module, so the
# build tree holds one importable package. Scripts/setup.sh points the venv at this folder
# through the path recorded below.
file(WRITE "${CMAKE_BINARY_DIR}/subdivffd-python-dir.txt" "${SUBDIVFFD_PYTHON_DIR}\n")

set(python_files
  __init__.py
  _accessor.py
  _app_ui.py
  _check.py
  _control_mesh.py
  _control_mesh_cgal.py
  _editor.py
  _ffd.py
  _mesh_io.py
  _notebook.py
  _paths.py
  _refine.py
  _scene.py
  _vtk.py
  app.py)

# configure_file makes each copy a configure dependency: editing a file re-copies it.
foreach (python_file IN LISTS python_files)
  configure_file(
    "${CMAKE_CURRENT_SOURCE_DIR}/subdivffd/${python_file}"
    "${SUBDIVFFD_PYTHON_DIR}/subdivffd/${python_file}"
    COPYONLY)
endforeach ()

# The package's __version__ is the project's version (CMakeLists.txt), the one the metadata
# below and pyproject.toml's version also read.
configure_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/subdivffd/_version.py.in"
  "${SUBDIVFFD_PYTHON_DIR}/subdivffd/_version.py"
  @ONLY)

list(TRANSFORM python_files PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/subdivffd/")
install(
  FILES       ${python_files} "${SUBDIVFFD_PYTHON_DIR}/subdivffd/_version.py"
  DESTINATION "${SUBDIVFFD_PYTHON_DESTINATION}/subdivffd"
  COMPONENT   python)

# Distribution metadata next to the package, as an installer would leave it: wherever the
# package folder is on sys.path (the venv's .pth file, PYTHONPATH, an installed tree),
# importlib.metadata sees a `subdivffd` distribution with its version and its entry point in
# pyvista's group `pyvista.accessors`, so `mesh.ffd` works without importing subdivffd first.
set(_ffd_dist_info "subdivffd-${PROJECT_VERSION}.dist-info")
file(GLOB _ffd_stale_dist_infos LIST_DIRECTORIES true
  "${SUBDIVFFD_PYTHON_DIR}/subdivffd-*.dist-info")
list(REMOVE_ITEM _ffd_stale_dist_infos "${SUBDIVFFD_PYTHON_DIR}/${_ffd_dist_info}")
if (_ffd_stale_dist_infos)
  file(REMOVE_RECURSE ${_ffd_stale_dist_infos})  # left by an older version
endif ()
# The package's own code is BSD-3-Clause; with the CGAL module inside, the whole is GPL (LICENSE).
if (SUBDIVFFD_WITH_CGAL)
  set(SUBDIVFFD_LICENSE "GPL-3.0-or-later (BSD-3-Clause code with CGAL's GPL packages)")
else ()
  set(SUBDIVFFD_LICENSE "BSD-3-Clause")
endif ()
configure_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/dist-info/METADATA.in"
  "${SUBDIVFFD_PYTHON_DIR}/${_ffd_dist_info}/METADATA"
  @ONLY)
foreach (metadata_file IN ITEMS entry_points.txt INSTALLER)
  configure_file(
    "${CMAKE_CURRENT_SOURCE_DIR}/dist-info/${metadata_file}"
    "${SUBDIVFFD_PYTHON_DIR}/${_ffd_dist_info}/${metadata_file}"
    COPYONLY)
endforeach ()
# A wheel (pip install ., scikit-build-core) gets its metadata from pyproject.toml instead.
if (NOT SKBUILD)
  install(
    DIRECTORY   "${SUBDIVFFD_PYTHON_DIR}/${_ffd_dist_info}"
    DESTINATION "${SUBDIVFFD_PYTHON_DESTINATION}"
    COMPONENT   python)
endif ()
