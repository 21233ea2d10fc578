<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!--
    The adaptive refinement of SubdivisionFFD::Filters (vtkFFDAdaptiveRefine): FFD Deform that
    also splits the object's triangles, polygons and lines where the deformation bends them.

    Pipeline:   control mesh -> FFD Control Surface -> FFD Bind (Input = object)
                moved control mesh -> FFD Control Surface
                FFD Adaptive Refine (Input = FFD Bind, Surface = the moved control surface,
                                     Rest Surface = the control surface of FFD Bind)
  -->
  <ProxyGroup name="filters">

    <!-- ================================================================================== -->
    <SourceProxy name="FFDAdaptiveRefine"
                 class="vtkFFDAdaptiveRefine"
                 label="FFD Adaptive Refine">
      <Documentation
          short_help="Deform a bound object and refine it where the deformation is finer than its mesh."
          long_help="Moves an object bound by FFD Bind like FFD Deform, and splits its triangles, polygons and lines where the deformation bends their edges more than a tolerance, so fine edits show on a coarse object.">
        FFD Adaptive Refine moves an object bound by FFD Bind with the moved control surface,
        like FFD Deform, and splits its triangles (1 to 4), polygons (first into a fan) and
        lines where the deformed midpoint of an edge lies farther than Tolerance times the
        object's diagonal from the midpoint of its deformed ends, up to Maximum Level halvings
        of an input edge. The splits are conforming: no crack, no T-junction, the orientation
        kept. New points are bound like the others (to the Rest Surface) and point arrays are
        interpolated, so the output can be saved and deformed later by FFD Deform. Refinement
        is kept between edits (each edit refines further only where it must); with Coarsen it
        follows the current edit and goes back to the input mesh elsewhere. Other cells pass
        through unchanged with a warning.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection"
                     port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>
          The bound object: the output of FFD Bind, with the point arrays "FFDTriangle",
          "FFDBarycentric", "FFDLocal" and the field data "FFDSignature". Its polygonal and
          line cells are refined (polydata and unstructured grids).
        </Documentation>
      </InputProperty>

      <InputProperty name="Surface"
                     command="SetInputConnection"
                     port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The control surface of the moved control mesh, as for FFD Deform.
        </Documentation>
      </InputProperty>

      <InputProperty name="RestSurface"
                     command="SetInputConnection"
                     port_index="2">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The control surface the object was bound to (the Surface input of FFD Bind): new
          points are bound to it at their rest positions.
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="1e-9" max="1" />
        <Documentation>
          How far the deformed midpoint of an edge may lie from the midpoint of its deformed
          ends before the edge is split, as a fraction of the diagonal of the object's bounds
          at rest (default 0.001). Must be positive.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaximumLevel" command="SetMaximumLevel" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="0" max="10" />
        <Documentation>
          The most times an input edge is halved (default 4; 0 refines nothing): a triangle
          becomes at most 4^level triangles.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Coarsen" command="SetCoarsen" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Off (default): refinement is only added between edits. On: every update refines the
          input's cells anew, so regions that no longer need it go back to the input mesh
          (bindings made earlier are reused).
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
