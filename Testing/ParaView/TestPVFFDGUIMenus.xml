<?xml version="1.0" ?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<pqevents>
  <!--
    GUI test of the plugin's menus, played by smTestDriver-pv5.11 with the client paraview and
    the plugin loaded (see CMakeLists.txt here): the control-mesh tools, FFD Boolean Union and
    FFD Auto Control Mesh (the CGAL module's) among them, are created from Filters > Subdivision
    FFD with their input selected in the pipeline browser (the second input of FFD Boolean Union
    and FFD Sweep Control Mesh chosen in the input dialog), the primitive source from Sources >
    Subdivision FFD, and the state is saved for TestPVFFDGUIMenus.py to check. The FFD filters
    themselves are created from the menus by TestPVFFDGUI.xml. The inputs are files
    TestPVFFDGUIMenus.py wrote into the test directory. Pipeline browser rows: object.vtp is
    /0:0/0:0, its children in order of creation /0:0/0:0/0:0 and on; the files opened later are
    /0:0/1:0 and on.
  -->
  <!-- 1. Open object.vtp (a sphere, written by TestPVFFDGUIMenus.py); wrap it: Filters > Subdivision FFD > FFD Auto Control Mesh. -->
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/object.vtp" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Subdivision FFD" command="activate" arguments="FFDAutoControlMesh" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- 2. Select object.vtp: FFD Primitive Control Mesh (a box around it), FFD Extrude Faces (no face chosen), FFD Check Control Mesh. -->
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Subdivision FFD" command="activate" arguments="FFDPrimitiveControlMesh" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Subdivision FFD" command="activate" arguments="FFDExtrudeFaces" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Subdivision FFD" command="activate" arguments="FFDCheckControlMesh" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- 5. Open generatrix.vtp (a half circle): FFD Revolution Control Mesh. Select FFDPrimitiveControlMesh1: FFD Boolean Union with Source = FFDRevolutionControlMesh1. -->
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/generatrix.vtp" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Subdivision FFD" command="activate" arguments="FFDRevolutionControlMesh" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0/1:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0/1:0" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Subdivision FFD" command="activate" arguments="FFDBooleanUnion" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/buttonFrame/Input" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0/1:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0/1:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/buttonFrame/Source" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mousePress" arguments="1,1,0,60,8,/0:0/1:0/0:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mouseRelease" arguments="1,0,0,60,8,/0:0/1:0/0:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/buttonBox/1QPushButton0" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- 6. Open path.vtp, then profile.vtp: FFD Sweep Control Mesh with Path = path.vtp. -->
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/path.vtp" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/profile.vtp" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Subdivision FFD" command="activate" arguments="FFDSweepControlMesh" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/buttonFrame/Path" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mousePress" arguments="1,1,0,60,8,/0:0/2:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mouseRelease" arguments="1,0,0,60,8,/0:0/2:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/buttonBox/1QPushButton0" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- 7. Sources > Subdivision FFD > FFD Primitive Control Mesh Source, then save the state (checked by ParaView.GUIMenusState). -->
  <pqevent object="pqClientMainWindow/menubar/menuSources/Subdivision FFD" command="activate" arguments="FFDPrimitiveControlMeshSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileSaveServerState" />
  <pqevent object="pqClientMainWindow/FileSaveServerStateDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/menus.pvsm" />
</pqevents>
