# The pure-Python part of the `subdivffd` package is copied next to the wrapped module, so the
# build tree holds one importable package. Scripts/setup.sh points the venv at this folder
# through the path recorded below.
file(WRITE "${CMAKE_BINARY_DIR}/subdivffd-python-dir.txt" "${SUBDIVFFD_PYTHON_DIR}\n")
