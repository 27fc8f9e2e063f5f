<?xml version="1.0" ?>
<!-- SPDX-FileCopyrightText: 2026 HybridVolume developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!--
  GUI playback of the "Hybrid Volume" smoke test (ParaView 5.11's QtTesting XML; Debian's
  ParaView plays .xml test scripts only, not .py ones). Played by test_paraview_gui.py:

    paraview -dr -data-directory=DIR_OF_demo.vtu -plugin-search-paths=PLUGIN_DIR
             -plugins=HybridVolume -test-script=THIS.xml -exit

  (all options with two leading dashes), with HV_GUI_STEPS (test_paraview_gui_steps.py) and
  HV_GUI_OUT (an empty folder) in the environment. Playback stops with a non-zero exit status
  when an object is missing or a pqcheck fails; the Python steps (run in the GUI's own
  Python shell, on the GUI's proxies) record what they see in HV_GUI_OUT/steps.json and save
  the screenshots, which the driver checks.
  Object names: ParaView 5.11's widget tree (a missing name makes playback print the
  available names; PQOBJECTNAMING_MATCH_LIMIT=0 lists them all).
-->
<pqevents>
  <!-- The Python shell (created when its dock is first shown); define the steps. -->
  <pqevent object="pqClientMainWindow/pythonShellDock/QAction0" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand"
    arguments="exec(open(__import__('os').environ['HV_GUI_STEPS']).read())" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand"
    arguments="hv_gui_step('loaded')" />
  <!-- Hide the shell's dock again (it takes room from the render view); it still runs commands. -->
  <pqevent object="pqClientMainWindow/pythonShellDock/QAction0" command="activate" arguments="" />

  <!-- File > Open the demo mesh, Apply. -->
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/demo.vtu" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />

  <!-- The Hybrid Volume group is hidden for the default (Surface) representation. -->
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/FocusOpacity" property="visible" arguments="false" />

  <!-- Representation "Hybrid Volume" in the properties panel's combo box. -->
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/Representation/displayRepresentationWidget/comboBox" command="set_string" arguments="Hybrid Volume" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/Representation/displayRepresentationWidget/comboBox" property="currentText" arguments="Hybrid Volume" />
  <pqcheck object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" property="currentText" arguments="Hybrid Volume" />

  <!-- Colour by Pressure (the file's active point scalars are Temperature) in the toolbar. -->
  <pqevent object="pqClientMainWindow/variableToolbar/displayColor/Variables" command="set_string" arguments="Pressure" />
  <pqcheck object="pqClientMainWindow/variableToolbar/displayColor/Variables" property="currentText" arguments="Pressure" />

  <!-- The Hybrid Volume panel's widgets exist and are shown. -->
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/DOIArray/ComboBox" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/DOIArray/ComboBox" property="currentText" arguments="None (opacity editor)" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/FocusOpacity/DoubleRangeWidget/DoubleLineEdit" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/FocusOpacity/DoubleRangeWidget/Slider" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/ContextOpacity/DoubleRangeWidget/DoubleLineEdit" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/BoundaryMode/ComboBox" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/BoundaryMode/ComboBox" property="currentText" arguments="Silhouette" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/BoundaryColor/ColorButton" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/Quality/ComboBox" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/Quality/ComboBox" property="currentText" arguments="Still" />

  <!-- Isometric camera, no colour legend (toolbar buttons). -->
  <pqevent object="pqClientMainWindow/cameraToolbar/actionIsometricView" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/variableToolbar/actionScalarBarVisibility" command="set_boolean" arguments="false" />

  <!-- First screenshot (and the proxies' and mapper's state). -->
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand"
    arguments="hv_gui_step('first')" />

  <!-- Change FocusOpacity in its line edit. A display property is applied at once (Apply
       stays disabled, checked here); pressing Apply anyway is a no-op. -->
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/FocusOpacity/DoubleRangeWidget/DoubleLineEdit" command="set_string" arguments="0.2" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" property="enabled" arguments="false" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />

  <!-- Second screenshot. -->
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand"
    arguments="hv_gui_step('second')" />
</pqevents>
