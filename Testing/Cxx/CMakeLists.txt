# SPDX-License-Identifier: BSD-3-Clause
# C++ tests of the filters, VTK style: each TestX.cxx defines int TestX(int, char*[]); one
# driver runs any of them by name. Any "ERROR:" line fails a test, as in VTK's own suite.
set(cxx_tests
  TestFFDAdaptiveRefine
  TestFFDBadInput
  TestFFDBadInputFreeFormDeformation
  TestFFDBadInputLimit
  TestFFDBadInputPipeline
  TestFFDBadInputRefine
  TestFFDBindProgress
  TestFFDBindingKinds
  TestFFDBlendedBinding
  TestFFDBlendedLimit
  TestFFDCheckControlMesh
  TestFFDControlMeshToolsBadInput
  TestFFDDeterminism
  TestFFDFreeFormDeformation
  TestFFDIdentity
  TestFFDLimit
  TestFFDLimitBinding
  TestFFDLimitRender
  TestFFDLocalUpdates
  TestFFDLocality
  TestFFDMoveControlPoints
  TestFFDMultiresolution
  TestFFDReExecution
  TestFFDRender
  TestFFDRigidMotion
  TestFFDSaveLoad
  TestFFDScale
  TestFFDSweepFrames
  TestFFDVolumeBinding)
# Tests that need CGAL: the CGAL module's tools, or CGAL's own subdivision and mesh checks as an
# independent reference. A build without CGAL reports them as skipped.
set(cxx_cgal_tests
  TestFFDAutoControlMesh
  TestFFDBooleanUnion
  TestFFDControlMeshTools
  TestFFDFigure11
  TestFFDReferenceSchemes
  TestFFDReferenceSurfaces)
if (SUBDIVFFD_WITH_CGAL)
  list(APPEND cxx_tests ${cxx_cgal_tests})
else ()
  foreach (test IN LISTS cxx_cgal_tests)
    ffd_add_skipped_test(Cxx.${test} "needs CGAL")
  endforeach ()
endif ()
list(SORT cxx_tests)

set(cxx_test_sources ${cxx_tests})
list(TRANSFORM cxx_test_sources APPEND ".cxx")
create_test_sourcelist(driver_sources SubdivisionFFDCxxTests.cxx ${cxx_test_sources})
add_executable(SubdivisionFFDCxxTests ${driver_sources})
target_include_directories(SubdivisionFFDCxxTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(SubdivisionFFDCxxTests PRIVATE
  SUBDIVFFD_DATA_DIR="${SUBDIVFFD_DATA_DIR}")
target_link_libraries(SubdivisionFFDCxxTests PRIVATE
  SubdivisionFFD::Filters
  SubdivisionFFD::ControlMesh
  VTK::CommonTransforms
  VTK::FiltersCore
  VTK::FiltersGeneral
  VTK::FiltersModeling
  VTK::FiltersSources
  VTK::IOGeometry
  VTK::IOXML
  VTK::InteractionStyle
  VTK::RenderingCore
  VTK::RenderingOpenGL2
  VTK::TestingRendering
  TBB::tbb)
if (SUBDIVFFD_WITH_CGAL)
  # CGAL's verdict on control meshes, compiled once for the tests that ask for it.
  target_sources(SubdivisionFFDCxxTests PRIVATE FFDTestCGALChecks.cxx)
  target_link_libraries(SubdivisionFFDCxxTests PRIVATE SubdivisionFFD::ControlMeshCGAL CGAL::CGAL)
  target_compile_definitions(SubdivisionFFDCxxTests PRIVATE FFD_TEST_WITH_CGAL)
endif ()
vtk_module_autoinit(TARGETS SubdivisionFFDCxxTests
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

set(baseline_dir "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline")
set(temporary_dir "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temporary_dir}")
foreach (source IN LISTS cxx_test_sources)
  get_filename_component(test "${source}" NAME_WE)
  if (test MATCHES "Render$")
    add_test(NAME Cxx.${test}
      COMMAND ${_ffd_xvfb_run} -s "-screen 0 1024x768x24" $<TARGET_FILE:SubdivisionFFDCxxTests>
        ${test} -V "${baseline_dir}/${test}.png" -T "${temporary_dir}")
  else ()
    add_test(NAME Cxx.${test} COMMAND SubdivisionFFDCxxTests ${test})
  endif ()
  set_tests_properties(Cxx.${test} PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR:;FAILED:")
endforeach ()
# The cases that read a mesh of SUBDIVFFD_DATA_DIR run as tests of their own, which CTest reports
# as skipped (VTK_SKIP_RETURN_CODE) when the mesh is absent (ffdtest::SharedDataCases).
set(shared_data_tests TestFFDBlendedBinding TestFFDBlendedLimit)
if (SUBDIVFFD_WITH_CGAL)
  list(APPEND shared_data_tests TestFFDAutoControlMesh TestFFDReferenceSchemes)
endif ()
foreach (test IN LISTS shared_data_tests)
  add_test(NAME Cxx.${test}.SharedData COMMAND SubdivisionFFDCxxTests ${test} shared-data)
  set_tests_properties(Cxx.${test}.SharedData PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR:;FAILED:"
    SKIP_RETURN_CODE        125
    LABELS                  "SharedData")
endforeach ()
# 5 million points: not in the default run (-LE long); `ctest -L scale` runs it, threaded the
# way a user asks for threads (VTK's default backend, Sequential, gives the filters one).
if (TEST Cxx.TestFFDScale)
  set_tests_properties(Cxx.TestFFDScale PROPERTIES LABELS "long;scale" TIMEOUT 900
    ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
endif ()

# Valgrind (Scripts/sanitize.sh: ctest -T memcheck -L memcheck) where ASan is blind, inside the
# libraries built without it: the bad-input tests, identity at levels 1 and 2
# (Cxx.TestFFDIdentity.Small; the volume default for every scheme), save/load and the local
# updates with each edit kind once instead of 25 random edits and without their large threaded
# cases (Cxx.TestFFDLocalUpdates.Small; every binding kind between them), each about 30 to 45
# times slower there than here.
add_test(NAME Cxx.TestFFDLocalUpdates.Small COMMAND SubdivisionFFDCxxTests TestFFDLocalUpdates --small)
add_test(NAME Cxx.TestFFDIdentity.Small COMMAND SubdivisionFFDCxxTests TestFFDIdentity --small)
set_tests_properties(Cxx.TestFFDLocalUpdates.Small Cxx.TestFFDIdentity.Small
  PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR:;FAILED:")
foreach (test IN ITEMS TestFFDBadInput TestFFDBadInputFreeFormDeformation TestFFDBadInputLimit
    TestFFDBadInputPipeline TestFFDBadInputRefine TestFFDControlMeshToolsBadInput
    TestFFDIdentity.Small TestFFDSaveLoad TestFFDLocalUpdates.Small)
  set_property(TEST Cxx.${test} APPEND PROPERTY LABELS memcheck)
endforeach ()
# Without CGAL these run other code (FFDTestControlMeshes.h checks against CGAL when it is there).
ffd_label_pip_build_tests(Cxx.TestFFDCheckControlMesh Cxx.TestFFDControlMeshTools
  Cxx.TestFFDControlMeshToolsBadInput Cxx.TestFFDSweepFrames)

# The C++ example, built against an installed copy of this build with find_package.
add_test(NAME Cxx.InstalledExample
  COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/InstalledExample
    -P "${CMAKE_SOURCE_DIR}/Examples/Cxx/RunInstalledExample.cmake")

ffd_lock_x_display_tests()
