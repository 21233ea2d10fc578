<?xml version="1.0" ?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<pqevents>
  <!--
    GUI test of the SubdivisionFFD plugin, played by ParaView's own test driver
    smTestDriver-pv5.11 with the client paraview, the plugin loaded at start-up, this script
    as the test script and TestPVFFDGUI.png as the baseline (see CMakeLists.txt here).
    The one-step workflow from the menus, with no typed ids: an object and a control mesh
    around it, control points picked with the mouse (Select Points On), FFD Move Control
    Points on them, FFD Free Form Deformation of the object, a drag of the handle, the control
    surface of the moved mesh for the picture, a state saved for ParaView.GUIState.
    Object names were found by playing the script and reading the widget lists QtTesting
    prints when it cannot find an object. Coordinates in the render view are fractions of its
    width and height from its top-left corner; the view looks along -z at the control box.
  -->
  <!-- 1. The object: Sources > Sphere, 32 x 32. -->
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="SphereSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/ThetaResolution/LineEdit0" command="set_string" arguments="32" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/PhiResolution/LineEdit0" command="set_string" arguments="32" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- 2. Its control mesh: Filters > Subdivision FFD > FFD Primitive Control Mesh (a box of 2 x 2 x 2 quads per side). -->
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Subdivision FFD" command="activate" arguments="FFDPrimitiveControlMesh" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- 3. Pick control points: Select Points On, a rubber band around the right column of the box's front face (three points). -->
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/actionSelectSurfacePoints" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mousePress" arguments="(0.72,0.04,1,1,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.78,0.97,1,0,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseRelease" arguments="(0.78,0.97,1,0,0)" />
  <!-- 4. Filters > Subdivision FFD > FFD Move Control Points takes the selection (Copy Active Selection copies it again), a falloff radius of 0.6, Apply: the handle goes to the picked points. -->
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Subdivision FFD" command="activate" arguments="FFDMoveControlPoints" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Selection/Selection/pushButtonCopySelection" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/FalloffRadius/DoubleLineEdit0" command="set_string" arguments="0.6" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- 5. Filters > Subdivision FFD > FFD Free Form Deformation; in the input dialog Object = Sphere1, Control Mesh = FFDPrimitiveControlMesh1, Moved Control Mesh = FFDMoveControlPoints1. -->
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Subdivision FFD" command="activate" arguments="FFDFreeFormDeformation" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/buttonFrame/Object" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/buttonFrame/ControlMesh" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/buttonFrame/MovedControlMesh" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/buttonBox/1QPushButton0" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- 6. Select FFDMoveControlPoints1 in the pipeline browser (its handle shows) and show it again (eye column): the filter hid its inputs. -->
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,8,8,/0:0/0:0/0:0/0:1" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,8,8,/0:0/0:0/0:0/0:1" />
  <!-- 7. Drag the handle (at the picked points, the right edge of the front face) to the right, Apply: the object follows. -->
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mousePress" arguments="(0.747,0.5,1,1,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.8,0.48,1,0,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.91,0.44,1,0,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseRelease" arguments="(0.91,0.44,1,0,0)" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- 8. For the picture: Filters > Subdivision FFD > FFD Control Surface of the moved mesh, at opacity 0.3. -->
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Subdivision FFD" command="activate" arguments="FFDControlSurface" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/Opacity/DoubleRangeWidget/DoubleLineEdit" command="set_string" arguments="0.3" />
  <!-- 9. Select FFDMoveControlPoints1 again (handle and falloff sphere show), turn the camera a little, reset it. -->
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mousePress" arguments="(0.2,0.8,1,1,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.25,0.75,1,0,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.3,0.72,1,0,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseRelease" arguments="(0.3,0.72,1,0,0)" />
  <pqevent object="pqClientMainWindow/cameraToolbar/actionResetCamera" command="activate" arguments="" />
  <!-- 10. Save the state (checked by ParaView.GUIState); the view is then compared with the baseline. -->
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileSaveServerState" />
  <pqevent object="pqClientMainWindow/FileSaveServerStateDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/state.pvsm" />
</pqevents>
