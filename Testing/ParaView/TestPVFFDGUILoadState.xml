<?xml version="1.0" ?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<pqevents>
  <!--
    Nothing to play: the paraview client opens Examples/ffd_workflow.pvsm given on its command
    line (state option) with the plugin loaded, and the test driver compares the view with
    the baseline TestPVFFDGUILoadState.png.
  -->
</pqevents>
