# The pure-Python part of the `subdivffd` package is copied next to the wrapped module, so the
# build tree holds one importable package. Scripts/setup.sh points the venv at this folder
# through the path recorded below.
file(WRITE "${CMAKE_BINARY_DIR}/subdivffd-python-dir.txt" "${SUBDIVFFD_PYTHON_DIR}\n")

set(python_files
  __init__.py
  _accessor.py
  _check.py
  _pyvista.py)

# configure_file makes each copy a configure dependency: editing a file re-copies it.
foreach (python_file IN LISTS python_files)
  configure_file(
    "${CMAKE_CURRENT_SOURCE_DIR}/subdivffd/${python_file}"
    "${SUBDIVFFD_PYTHON_DIR}/subdivffd/${python_file}"
    COPYONLY)
endforeach ()

list(TRANSFORM python_files PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/subdivffd/")
install(
  FILES       ${python_files}
  DESTINATION "${SUBDIVFFD_PYTHON_DESTINATION}/subdivffd")
