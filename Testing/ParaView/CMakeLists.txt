# SPDX-License-Identifier: BSD-3-Clause
# pvpython and pvbatch tests of the ParaView plugin SubdivisionFFD.
#
# Each test loads the built plugin (SUBDIVFFD_PLUGIN_FILE, set next to
# paraview_plugin_build at the top) with LoadPlugin and returns non-zero on
# failure. They run under `xvfb-run -a` when it exists, with a 24-bit screen:
# xvfb-run's default 8-bit screen has no GLX visual for the render test.
# `paraview --script` is not used: it exits 0 even when the script fails.

get_filename_component(_ffd_paraview_bindir "${ParaView_PREFIX_PATH}/bin" ABSOLUTE)
find_program(SUBDIVFFD_PVPYTHON_EXECUTABLE pvpython
  HINTS "${_ffd_paraview_bindir}"
  DOC   "pvpython, to run the ParaView plugin tests")
find_program(SUBDIVFFD_PVBATCH_EXECUTABLE pvbatch
  HINTS "${_ffd_paraview_bindir}"
  DOC   "pvbatch, to run the ParaView plugin tests")
find_program(SUBDIVFFD_MPIEXEC_EXECUTABLE NAMES mpiexec mpirun
  DOC "mpiexec, to run the plugin test on several pvbatch ranks")
mark_as_advanced(
  SUBDIVFFD_PVPYTHON_EXECUTABLE
  SUBDIVFFD_PVBATCH_EXECUTABLE
  SUBDIVFFD_MPIEXEC_EXECUTABLE)

set(_ffd_launcher)
if (_ffd_xvfb_run)
  set(_ffd_launcher "${_ffd_xvfb_run}" -s "-screen 0 1024x768x24")
endif ()

set(_ffd_plugin_args --plugin-file "${SUBDIVFFD_PLUGIN_FILE}")
set(_ffd_temp_dir "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${_ffd_temp_dir}")
set(_ffd_baseline_dir "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
# OpenMPI refuses to start as root (containers, CI) unless told it may.
set(_ffd_mpi_environment
  "OMPI_ALLOW_RUN_AS_ROOT=1"
  "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  "OMPI_MCA_rmaps_base_oversubscribe=1")

if (SUBDIVFFD_PVPYTHON_EXECUTABLE)
  add_test(
    NAME    ParaView.Pipeline
    COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVPYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDPipeline.py" ${_ffd_plugin_args})
endif ()

if (SUBDIVFFD_PVPYTHON_EXECUTABLE)
  # The control-mesh tools' proxies, each output checked by FFD Check Control Mesh.
  add_test(
    NAME    ParaView.ControlMeshTools
    COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVPYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDControlMeshTools.py" ${_ffd_plugin_args})
endif ()

if (SUBDIVFFD_PVPYTHON_EXECUTABLE)
  # Multiresolution chain of proxies (refine, rebind, local edit) and InfluenceControlPoint.
  add_test(
    NAME    ParaView.Multiresolution
    COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVPYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDMultiresolution.py" ${_ffd_plugin_args})
endif ()

if (SUBDIVFFD_PVPYTHON_EXECUTABLE)
  # FFD Adaptive Refine: properties, no edit, a bump refined, Coarsen back to the input mesh.
  add_test(
    NAME    ParaView.AdaptiveRefine
    COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVPYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDAdaptiveRefine.py" ${_ffd_plugin_args})
endif ()

if (SUBDIVFFD_PVPYTHON_EXECUTABLE AND SUBDIVFFD_WITH_CGAL)
  # The CGAL control-mesh tools: FFDBooleanUnion and FFDAutoControlMesh.
  add_test(
    NAME    ParaView.CGALControlMeshTools
    COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVPYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDCGALControlMeshTools.py" ${_ffd_plugin_args})
elseif (SUBDIVFFD_PVPYTHON_EXECUTABLE)
  ffd_add_skipped_test(ParaView.CGALControlMeshTools "needs CGAL")
endif ()

if (SUBDIVFFD_PVPYTHON_EXECUTABLE)
  # A control mesh read as a file series (three frames) drives a static bound object: time
  # steps reach FFDDeform's output and each animation frame equals a direct deformation.
  add_test(
    NAME    ParaView.Time
    COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVPYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDTime.py" ${_ffd_plugin_args}
            --temp-dir "${_ffd_temp_dir}/Time")
endif ()

if (SUBDIVFFD_PVBATCH_EXECUTABLE)
  # The checked-in example state loads in pvbatch and renders the deformed object.
  add_test(
    NAME    ParaView.ExampleState
    COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVBATCH_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDExampleState.py" ${_ffd_plugin_args}
            --state "${CMAKE_SOURCE_DIR}/Examples/ffd_workflow.pvsm"
            --temp-dir "${_ffd_temp_dir}")
endif ()

if (SUBDIVFFD_PVBATCH_EXECUTABLE)
  # The same checks in pvbatch: LoadPlugin and the proxies work there too.
  add_test(
    NAME    ParaView.PipelineBatch
    COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVBATCH_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDPipeline.py" ${_ffd_plugin_args})

  add_test(
    NAME    ParaView.Render
    COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVBATCH_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDRender.py" ${_ffd_plugin_args}
            --baseline "${_ffd_baseline_dir}/TestPVFFDRender.png"
            --temp-dir "${_ffd_temp_dir}")

  if (SUBDIVFFD_MPIEXEC_EXECUTABLE)
    # Two ranks: the object is split, every rank needs the whole control surface on
    # port 1, and the gathered result must equal the serial one.
    add_test(
      NAME    ParaView.PipelineMPI
      COMMAND ${_ffd_launcher} "${SUBDIVFFD_MPIEXEC_EXECUTABLE}" -n 2
              "${SUBDIVFFD_PVBATCH_EXECUTABLE}"
              "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDPipeline.py" ${_ffd_plugin_args})
    set_tests_properties(ParaView.PipelineMPI
      PROPERTIES
        ENVIRONMENT "${_ffd_mpi_environment}"
        PROCESSORS  2)

    # One rank writes the reference, two ranks (the object split between them) must give the
    # same points: bitwise where the rest positions agree bitwise.
    set(_ffd_mpi_reference "${_ffd_temp_dir}/TestPVFFDMPI-serial.vtp")
    add_test(
      NAME    ParaView.MPISerialReference
      COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVBATCH_EXECUTABLE}"
              "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDMPI.py" ${_ffd_plugin_args}
              --write "${_ffd_mpi_reference}")
    add_test(
      NAME    ParaView.MPITwoRanks
      COMMAND ${_ffd_launcher} "${SUBDIVFFD_MPIEXEC_EXECUTABLE}" -n 2
              "${SUBDIVFFD_PVBATCH_EXECUTABLE}"
              "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDMPI.py" ${_ffd_plugin_args}
              --compare "${_ffd_mpi_reference}" --ranks 2)
    set_tests_properties(ParaView.MPISerialReference
      PROPERTIES FIXTURES_SETUP ffd_mpi_reference)
    set_tests_properties(ParaView.MPITwoRanks
      PROPERTIES
        FIXTURES_REQUIRED ffd_mpi_reference
        ENVIRONMENT       "${_ffd_mpi_environment}"
        PROCESSORS        2)
    # The same with a blended binding (FFD Bind's BindingMode drop-down): its anchors are plain
    # point arrays too, so each rank binds its piece as the serial run binds the whole.
    set(_ffd_mpi_blended "${_ffd_temp_dir}/TestPVFFDMPI-serial-blended.vtp")
    add_test(
      NAME    ParaView.MPISerialReferenceBlended
      COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVBATCH_EXECUTABLE}"
              "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDMPI.py" ${_ffd_plugin_args}
              --write "${_ffd_mpi_blended}" --binding Blended)
    add_test(
      NAME    ParaView.MPITwoRanksBlended
      COMMAND ${_ffd_launcher} "${SUBDIVFFD_MPIEXEC_EXECUTABLE}" -n 2
              "${SUBDIVFFD_PVBATCH_EXECUTABLE}"
              "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDMPI.py" ${_ffd_plugin_args}
              --compare "${_ffd_mpi_blended}" --ranks 2 --binding Blended)
    set_tests_properties(ParaView.MPISerialReferenceBlended
      PROPERTIES FIXTURES_SETUP ffd_mpi_blended)
    set_tests_properties(ParaView.MPITwoRanksBlended
      PROPERTIES
        FIXTURES_REQUIRED ffd_mpi_blended
        ENVIRONMENT       "${_ffd_mpi_environment}"
        PROCESSORS        2)
    # And with a volume binding: its grid depends on the control surface alone, so every rank
    # builds the serial run's grid and reads it at its own points.
    set(_ffd_mpi_volume "${_ffd_temp_dir}/TestPVFFDMPI-serial-volume.vtp")
    add_test(
      NAME    ParaView.MPISerialReferenceVolume
      COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVBATCH_EXECUTABLE}"
              "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDMPI.py" ${_ffd_plugin_args}
              --write "${_ffd_mpi_volume}" --binding Volume)
    add_test(
      NAME    ParaView.MPITwoRanksVolume
      COMMAND ${_ffd_launcher} "${SUBDIVFFD_MPIEXEC_EXECUTABLE}" -n 2
              "${SUBDIVFFD_PVBATCH_EXECUTABLE}"
              "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDMPI.py" ${_ffd_plugin_args}
              --compare "${_ffd_mpi_volume}" --ranks 2 --binding Volume)
    set_tests_properties(ParaView.MPISerialReferenceVolume
      PROPERTIES FIXTURES_SETUP ffd_mpi_volume)
    set_tests_properties(ParaView.MPITwoRanksVolume
      PROPERTIES
        FIXTURES_REQUIRED ffd_mpi_volume
        ENVIRONMENT       "${_ffd_mpi_environment}"
        PROCESSORS        2)
  endif ()

  # Client/server: pvpython as the client of a pvserver on localhost, serial and on 2 ranks;
  # the results bitwise the built-in session's.
  find_program(SUBDIVFFD_PVSERVER_EXECUTABLE NAMES pvserver-pv5.11 pvserver
    HINTS "${_ffd_paraview_bindir}"
    DOC   "pvserver, for the client/server test")
  mark_as_advanced(SUBDIVFFD_PVSERVER_EXECUTABLE)
  if (SUBDIVFFD_PVSERVER_EXECUTABLE)
    set(_ffd_client_server
      "${SUBDIVFFD_PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDClientServer.py"
      ${_ffd_plugin_args} --pvserver "${SUBDIVFFD_PVSERVER_EXECUTABLE}")
    add_test(NAME ParaView.ClientServer COMMAND ${_ffd_client_server})
    if (SUBDIVFFD_MPIEXEC_EXECUTABLE)
      add_test(
        NAME    ParaView.ClientServerTwoRanks
        COMMAND ${_ffd_client_server} --mpiexec "${SUBDIVFFD_MPIEXEC_EXECUTABLE}" --ranks 2)
      set_tests_properties(ParaView.ClientServerTwoRanks PROPERTIES
        ENVIRONMENT "${_ffd_mpi_environment}"
        PROCESSORS  3)
    endif ()
  else ()
    ffd_add_skipped_test(ParaView.ClientServer "needs pvserver")
  endif ()
endif ()

# The GUI test: ParaView's own test driver starts the paraview client with the plugin loaded
# and plays TestPVFFDGUI.xml (this Debian build plays XML event scripts only), which builds
# the one-step workflow from the menus, picks control points with the mouse, drags the handle
# of FFD Move Control Points and saves a state; the view is compared with the baseline at the
# end. The X server writes its screen to a file (-fbdir) from which ffd_gui_driver.py keeps a
# screenshot of the whole window (Documentation/paraview-gui.png); the screen (1600 x 1000)
# is larger than ParaView's window (1152 x 762), so the window is whole. ParaView.GUIState
# then checks the saved state.
find_program(SUBDIVFFD_SMTESTDRIVER_EXECUTABLE NAMES smTestDriver-pv5.11 smTestDriver
  HINTS "${_ffd_paraview_bindir}"
  DOC   "ParaView's test driver, for the GUI test")
find_program(SUBDIVFFD_PARAVIEW_EXECUTABLE paraview
  HINTS "${_ffd_paraview_bindir}"
  DOC   "the ParaView GUI, for the GUI test")
mark_as_advanced(SUBDIVFFD_SMTESTDRIVER_EXECUTABLE SUBDIVFFD_PARAVIEW_EXECUTABLE)
# The Python that runs the drivers of the GUI and install tests.
if (Python3_EXECUTABLE)
  set(_ffd_python "${Python3_EXECUTABLE}")
else ()
  set(_ffd_python python3)
endif ()
if (SUBDIVFFD_SMTESTDRIVER_EXECUTABLE AND SUBDIVFFD_PARAVIEW_EXECUTABLE
    AND SUBDIVFFD_XVFB_RUN_EXECUTABLE AND SUBDIVFFD_PVPYTHON_EXECUTABLE)
  set(_ffd_gui_dir "${_ffd_temp_dir}/GUI")
  set(_ffd_gui_framebuffer "${_ffd_temp_dir}/GUIScreen")
  file(MAKE_DIRECTORY "${_ffd_gui_dir}" "${_ffd_gui_framebuffer}")
  get_filename_component(_ffd_plugin_dir "${SUBDIVFFD_PLUGIN_FILE}" DIRECTORY)
  add_test(
    NAME    ParaView.GUI
    COMMAND "${_ffd_xvfb_run}"
            -s "-screen 0 1600x1000x24 -fbdir ${_ffd_gui_framebuffer}"
            "${_ffd_python}" "${CMAKE_CURRENT_SOURCE_DIR}/ffd_gui_driver.py"
            --framebuffer "${_ffd_gui_framebuffer}/Xvfb_screen0"
            --screenshot "${_ffd_gui_dir}/TestPVFFDGUI-window.png"
            --
            "${SUBDIVFFD_SMTESTDRIVER_EXECUTABLE}" --enable-bt
            --client "${SUBDIVFFD_PARAVIEW_EXECUTABLE}" --enable-bt
            "--plugin-search-paths=${_ffd_plugin_dir}"
            --plugins=SubdivisionFFD
            "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDGUI.xml"
            "--test-directory=${_ffd_gui_dir}"
            "--test-baseline=${_ffd_baseline_dir}/TestPVFFDGUI.png"
            --dr --exit)
  add_test(
    NAME    ParaView.GUIState
    COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVPYTHON_EXECUTABLE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDGUIState.py" ${_ffd_plugin_args}
            --state "${_ffd_gui_dir}/state.pvsm")
  set_tests_properties(ParaView.GUI PROPERTIES
    FIXTURES_SETUP ffd_gui_state
    # One X server writes this framebuffer file: never two of these at once.
    RESOURCE_LOCK  ffd_gui_framebuffer)
  set_tests_properties(ParaView.GUIState PROPERTIES FIXTURES_REQUIRED ffd_gui_state)

  # paraview opens the example state (paraview's state option) and shows the deformed object.
  add_test(
    NAME    ParaView.GUILoadState
    COMMAND ${_ffd_launcher}
            "${SUBDIVFFD_SMTESTDRIVER_EXECUTABLE}" --enable-bt
            --client "${SUBDIVFFD_PARAVIEW_EXECUTABLE}" --enable-bt
            "--plugin-search-paths=${_ffd_plugin_dir}"
            --plugins=SubdivisionFFD
            "--state=${CMAKE_SOURCE_DIR}/Examples/ffd_workflow.pvsm"
            "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDGUILoadState.xml"
            "--test-directory=${_ffd_gui_dir}"
            "--test-baseline=${_ffd_baseline_dir}/TestPVFFDGUILoadState.png"
            --dr --exit)

  # The menus: TestPVFFDGUIMenus.py writes the inputs, TestPVFFDGUIMenus.xml creates every
  # filter of the plugin from Filters > Subdivision FFD with its input selected (the CGAL
  # filters included) and the primitive source from Sources, and saves a state that
  # TestPVFFDGUIMenus.py then checks.
  if (SUBDIVFFD_WITH_CGAL)
    set(_ffd_gui_menus_dir "${_ffd_temp_dir}/GUIMenus")
    file(MAKE_DIRECTORY "${_ffd_gui_menus_dir}")
    add_test(
      NAME    ParaView.GUIMenusInputs
      COMMAND "${SUBDIVFFD_PVPYTHON_EXECUTABLE}"
              "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDGUIMenus.py" ${_ffd_plugin_args}
              --write-inputs "${_ffd_gui_menus_dir}")
    add_test(
      NAME    ParaView.GUIMenus
      COMMAND ${_ffd_launcher}
              "${SUBDIVFFD_SMTESTDRIVER_EXECUTABLE}" --enable-bt
              --client "${SUBDIVFFD_PARAVIEW_EXECUTABLE}" --enable-bt
              "--plugin-search-paths=${_ffd_plugin_dir}"
              --plugins=SubdivisionFFD
              "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDGUIMenus.xml"
              "--test-directory=${_ffd_gui_menus_dir}"
              --dr --exit)
    add_test(
      NAME    ParaView.GUIMenusState
      COMMAND ${_ffd_launcher} "${SUBDIVFFD_PVPYTHON_EXECUTABLE}"
              "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDGUIMenus.py" ${_ffd_plugin_args}
              --state "${_ffd_gui_menus_dir}/menus.pvsm")
    set_tests_properties(ParaView.GUIMenusInputs PROPERTIES FIXTURES_SETUP ffd_gui_menus_inputs)
    set_tests_properties(ParaView.GUIMenus PROPERTIES
      FIXTURES_REQUIRED ffd_gui_menus_inputs
      FIXTURES_SETUP    ffd_gui_menus_state)
    set_tests_properties(ParaView.GUIMenusState PROPERTIES FIXTURES_REQUIRED ffd_gui_menus_state)
  else ()
    ffd_add_skipped_test(ParaView.GUIMenus "needs CGAL (it creates the CGAL filters)")
  endif ()
endif ()

if (SKBUILD)
  # pip's build (scikit-build-core) installs a wheel's layout, not ParaView's.
  ffd_add_skipped_test(ParaView.Install "tests cmake --install, not a wheel")
elseif (SUBDIVFFD_PVPYTHON_EXECUTABLE AND SUBDIVFFD_PARAVIEW_EXECUTABLE
        AND SUBDIVFFD_XVFB_RUN_EXECUTABLE)
  # cmake --install to a scratch prefix; pvpython and the GUI, each with a fresh HOME, list and
  # load the installed plugin through its plugin configuration file, with no path typed.
  add_test(
    NAME    ParaView.Install
    COMMAND ${_ffd_launcher} "${_ffd_python}"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPVFFDInstall.py"
            --cmake "${CMAKE_COMMAND}" --build-dir "${CMAKE_BINARY_DIR}"
            --work-dir "${_ffd_temp_dir}/Install"
            --paraview "${SUBDIVFFD_PARAVIEW_EXECUTABLE}"
            --pvpython "${SUBDIVFFD_PVPYTHON_EXECUTABLE}")
endif ()

get_property(_ffd_tests DIRECTORY PROPERTY TESTS)
if (_ffd_tests)
  set_property(TEST ${_ffd_tests} APPEND PROPERTY LABELS ParaView)
  set_tests_properties(${_ffd_tests} PROPERTIES TIMEOUT 300)
endif ()
# The plugin without its CGAL proxies: its pipeline and tool tests run in pip's build too.
foreach (test IN ITEMS ParaView.Pipeline ParaView.ControlMeshTools)
  if (TEST ${test})
    ffd_label_pip_build_tests(${test})
  endif ()
endforeach ()
if (TEST ParaView.Install AND NOT SKBUILD)
  # Six ParaView start-ups and an install.
  set_tests_properties(ParaView.Install PROPERTIES TIMEOUT 600)
endif ()

ffd_lock_x_display_tests()
