<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!--
    Server-manager proxies of SubdivisionFFD::ControlMeshCGAL (built where CGAL is found): the
    Boolean union and the automatic control mesh. Both take inputs, so they are filters, in the
    "Subdivision FFD" category of the Filters menu.
  -->
  <ProxyGroup name="filters">
    <!-- ================================================================================== -->
    <SourceProxy name="FFDBooleanUnion"
                 class="vtkFFDBooleanUnion"
                 label="FFD Boolean Union">
      <Documentation
          short_help="Union of two closed control meshes: one closed manifold control mesh."
          long_help="Unites two closed control meshes with CGAL corefinement (exact constructions) into one closed, manifold, outward-oriented triangle control mesh.">
        FFD Boolean Union combines two closed control meshes (for example a revolution mesh
        for the body of a teapot and a sweep for its handle, paper section 3.1, figure 8) into
        one control mesh bounding the union of their volumes. Polygons are triangulated first;
        the union is computed exactly by CGAL's corefinement and rounded to double
        coordinates. The result is a closed, manifold, outward-oriented triangle mesh with
        shared points, ready for FFD Control Surface. Each input must be closed (points of
        neighbouring faces shared: use Clean first if needed) and must not intersect itself;
        otherwise the filter reports which input and why, and outputs nothing. An empty input
        gives the other one.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection"
                     port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The first closed control mesh.
        </Documentation>
      </InputProperty>

      <InputProperty name="Source"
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
          The second closed control mesh, united with the first.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="RemoveSlivers"
                         command="SetRemoveSlivers"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          When on (default), remove the thin triangles corefinement leaves along the
          intersection curve: edges shorter than a fifth of the median input edge are collapsed
          onto the curve, and triangles with an angle above 160 degrees are flipped away. The
          shape changes by at most the length of the collapsed edges; slivers would give the
          subdivision surface kinks.
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="NumberOfIntersectionEdges"
                            command="GetNumberOfIntersectionEdges"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          Number of edges of the result on the intersection curve of the two inputs (0 when
          they do not intersect).
        </Documentation>
      </IdTypeVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================================== -->
    <SourceProxy name="FFDAutoControlMesh"
                 class="vtkFFDAutoControlMesh"
                 label="FFD Auto Control Mesh">
      <Documentation
          short_help="A coarse closed control mesh around any object (CGAL alpha wrap + simplification)."
          long_help="Wraps any object (several pieces, open, a triangle soup, a point cloud, a volume mesh) in a watertight manifold surface with CGAL's alpha wrapping and simplifies it by edge collapse to a target number of vertices.">
        FFD Auto Control Mesh builds a control mesh for any object automatically. CGAL's alpha
        wrapping encloses the object's polygons and loose points in a watertight, manifold,
        outward-oriented triangle surface at about Relative Offset x the bounding-box diagonal
        from it, closing over gaps and holes narrower than about Relative Alpha x the
        diagonal, so multi-piece, open and non-manifold objects (the Utah teapot) get one
        clean mesh. Garland-Heckbert edge collapses then reduce it to at most Target Vertex
        Count vertices, keeping it closed and manifold. If that fails (too many handles for
        the vertex count, or an invalid mesh), alpha is doubled and the wrap retried. The
        coarse mesh follows the object but cuts corners: Object Distance reports the largest
        distance from an object point to it. Feed the result to FFD Control Surface and FFD
        Bind.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Documentation>
          The object: any dataset. Its polygons (and the faces of its 3D cells) are wrapped as
          triangles, points on no polygon as points.
        </Documentation>
      </InputProperty>

      <IdTypeVectorProperty name="TargetVertexCount"
                            command="SetTargetVertexCount"
                            number_of_elements="1"
                            default_values="200">
        <IntRangeDomain name="range" min="4" max="5000" />
        <Documentation>
          The largest number of vertices of the control mesh (default 200, at least 4).
        </Documentation>
      </IdTypeVectorProperty>

      <DoubleVectorProperty name="RelativeAlpha"
                            command="SetRelativeAlpha"
                            number_of_elements="1"
                            default_values="0.05">
        <DoubleRangeDomain name="range" min="0.001" max="10" />
        <Documentation>
          Alpha of the wrap as a fraction of the bounding-box diagonal (default 0.05): gaps and
          holes narrower than about alpha are closed over. Smaller values follow the object
          more closely but take longer and may keep holes the vertex count cannot afford.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="RelativeOffset"
                            command="SetRelativeOffset"
                            number_of_elements="1"
                            default_values="0.02">
        <DoubleRangeDomain name="range" min="0.0001" max="1" />
        <Documentation>
          Distance of the wrap from the object as a fraction of the bounding-box diagonal
          (default 0.02).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SingleComponent"
                         command="SetSingleComponent"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          When on, retry with larger alpha until the wrap is one connected surface, so that
          separate pieces share one control mesh and move together. Off (default): pieces
          farther apart than alpha get their own components. Sparse point clouds need an alpha
          above their point spacing, or this option.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MaximumAttempts"
                         command="SetMaximumAttempts"
                         number_of_elements="1"
                         default_values="4"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10" />
        <Documentation>
          How many wraps to try, each with twice the alpha of the last (default 4).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ObjectDistance"
                            command="GetObjectDistance"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>
          Largest distance from an object point to the control mesh of the last run.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="AlphaUsed"
                            command="GetAlphaUsed"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The absolute alpha of the wrap kept in the last run.
        </Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
