# SPDX-License-Identifier: BSD-3-Clause
# The trame app (python -m subdivffd.app) in a real browser, and the example notebook: one
# CTest test per pytest file (the two cases of test_browser_files.py share one app), label
# App. Each runs run_app_test.py, which exits 125 (skipped, with the reason) where Chromium,
# Playwright or the notebook tools are missing, so a machine without them shows the tests
# skipped, not passed. The app renders with VTK through X: the tests run under
# ffd-xvfb-run.sh (the app sees its DISPLAY) and then take the X display lock.
# SUBDIVFFD_VENV_PYTHON comes from Testing/Python, _ffd_xvfb_run from Testing.

set(_ffd_app_launcher)
if (_ffd_xvfb_run)
  set(_ffd_app_launcher "${_ffd_xvfb_run}" -s "-screen 0 1920x1080x24")
endif ()

set(_ffd_app_tests
  "BrowserDrag|browser|test_browser_drag.py"
  "BrowserFiles|browser|test_browser_files.py"
  "Notebook|notebook|test_notebook.py")
foreach (app_test IN LISTS _ffd_app_tests)
  string(REPLACE "|" ";" app_test "${app_test}")
  list(GET app_test 0 name)
  list(GET app_test 1 kind)
  list(GET app_test 2 case)
  add_test(
    NAME    App.${name}
    COMMAND ${_ffd_app_launcher} "${SUBDIVFFD_VENV_PYTHON}"
            "${CMAKE_CURRENT_SOURCE_DIR}/run_app_test.py" ${kind}
            "${CMAKE_CURRENT_SOURCE_DIR}/${case}"
    WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
  set_tests_properties(App.${name}
    PROPERTIES
      LABELS           "App"
      ENVIRONMENT      "PYTHONDONTWRITEBYTECODE=1"
      SKIP_RETURN_CODE 125
      TIMEOUT          120)
  if (_ffd_xvfb_run)
    set_property(TEST App.${name} APPEND PROPERTY RESOURCE_LOCK ffd_x_display)
  endif ()
endforeach ()
