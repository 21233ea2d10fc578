<ServerManagerConfiguration>
  <!--
    Server-manager proxies of the SubdivisionFFD plugin: free-form deformation through the
    subdivision surface of a control mesh (Feng, Shao, Jin, Peng and Forrest, 2005).

    Pipeline:   control mesh       -> FFD Control Surface -> FFD Bind (Input = object)
                moved control mesh -> FFD Control Surface -> FFD Deform (Input = FFD Bind)

    The labels are the pvpython function names (FFDControlSurface, FFDBind, FFDDeform). The
    ShowInMenu hints put the three filters together in the "Subdivision FFD" category of the
    Filters menu.
  -->
  <ProxyGroup name="filters">

    <!-- ================================================================================== -->
    <SourceProxy name="FFDControlSurface"
                 class="vtkFFDControlSurface"
                 label="FFD Control Surface">
      <Documentation
          short_help="Subdivision surface of a control mesh, the deformation space of an FFD."
          long_help="Refines a polygonal control mesh with a subdivision scheme and outputs the triangulated subdivision surface with unit vertex normals.">
        FFD Control Surface refines a polygonal control mesh (triangles, quads or any polygons,
        any genus, boundaries allowed; every edge shared by at most two faces) with a
        subdivision scheme to the chosen level and outputs the triangulated subdivision surface
        with unit, averaged vertex normals in the point array "Normals". The output field data
        carries "FFDSignature" (scheme, level, limit, control point count and a hash of the
        connectivity). Use it twice: once on the control mesh an object is bound to (second
        input of FFD Bind), once on the moved control mesh (second input of FFD Deform), with
        the same scheme and level. Moving control points only re-uses the cached refinement.
        Lines and vertices in the control mesh are ignored; quads given to Loop are split by
        connectivity, never by geometry.
      </Documentation>

      <InputProperty name="Input"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The control mesh: a polygonal surface whose faces share their points (use Clean
          first if a source duplicates the points of each face), with every edge in one or two
          faces.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="Scheme"
                         command="SetScheme"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Loop" />
          <Entry value="1" text="Catmull-Clark" />
          <Entry value="2" text="Doo-Sabin" />
          <Entry value="3" text="Modified Butterfly" />
        </EnumerationDomain>
        <Documentation>
          The subdivision scheme (paper figure 11). Loop (default, approximating) works on
          triangles: other polygons are first split into fans. Catmull-Clark (approximating)
          works on any polygons. Doo-Sabin (approximating, corner cutting) works on any
          polygons. Modified Butterfly (interpolating: the surface passes through every control
          point) works on triangles, other polygons first split into fans.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Level"
                         command="SetLevel"
                         number_of_elements="1"
                         default_values="3">
        <IntRangeDomain name="range" min="0" max="10" />
        <Documentation>
          Number of subdivision steps, 0 to 10 (default 3; 2 to 4 is usual). Level 0 is the
          triangulated control mesh itself. Each level multiplies the number of triangles by
          about four.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Limit"
                         command="SetLimit"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          When on, output the exact limit-surface positions and normals instead of the level's
          vertices and averaged normals. Loop and Catmull-Clark only: with Doo-Sabin or
          Modified Butterfly it reports an error. Default off.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutputTriangles"
                         command="SetOutputTriangles"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          When on (default), output triangles: the surface FFD Bind and FFD Deform need. When
          off, output the polygons of the chosen level: a refined control mesh, for
          multiresolution editing.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
        <Visibility replace_input="0" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================================== -->
    <SourceProxy name="FFDBind"
                 class="vtkFFDBind"
                 label="FFD Bind">
      <Documentation
          short_help="Attach an object to a subdivision control surface."
          long_help="Binds every point of an object to its nearest point on the control surface and stores the local coordinates that let FFD Deform move it with the surface.">
        FFD Bind attaches any object (a surface, a point cloud, a volume mesh: any point set)
        to the output of FFD Control Surface. For every object point it finds the nearest
        point on the surface and stores, as point arrays, the surface triangle
        ("FFDTriangle"), the barycentric weights of the nearest point in it ("FFDBarycentric")
        and the point's coordinates in the local frame of the surface there ("FFDLocal"); the
        surface signature is copied to the field data. The object itself passes through
        unchanged. Give the result to FFD Deform, or save it: the binding is plain arrays.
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
          The object to deform: any point set (polygonal data, unstructured grid, point
          cloud, structured grid).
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
          The control surface the object is bound to: the output of FFD Control Surface on
          the undeformed control mesh (triangles, point array "Normals", field data
          "FFDSignature").
        </Documentation>
      </InputProperty>

      <IdTypeVectorProperty name="InfluenceControlPoint"
                            command="SetInfluenceControlPoint"
                            number_of_elements="1"
                            default_values="-1">
        <IntRangeDomain name="range" min="-1" />
        <Documentation>
          A control point id (0 to the number of control points minus one) whose influence to
          show, or -1 (default: none). When set, the output also holds the point array
          "FFDInfluence": for every object point, the weight of that control point in the
          point's anchor on the surface, zero where the anchor does not depend on it. Colour
          the object by it to see the region the control point moves (paper figures 12, 15
          and 22); a control point of a refined control mesh moves a smaller region. Changing
          it binds the object again.
        </Documentation>
      </IdTypeVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================================== -->
    <SourceProxy name="FFDDeform"
                 class="vtkFFDDeform"
                 label="FFD Deform">
      <Documentation
          short_help="Move a bound object with the subdivision surface of a moved control mesh."
          long_help="Moves every point of an object bound by FFD Bind so that it keeps its local coordinates on the subdivision surface of the moved control mesh.">
        FFD Deform takes an object bound by FFD Bind (or a file saved from it) and the output
        of FFD Control Surface on the moved control mesh, which must have the same
        connectivity, scheme and level as the surface the object was bound to (their
        signatures are compared). Every point is rebuilt from its stored triangle,
        barycentric weights and local coordinates on the moved surface. Cells and all other
        arrays pass through. Nothing is searched: dragging control points only re-runs FFD
        Control Surface on the moved mesh and this filter.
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
          "FFDBarycentric", "FFDLocal" and the field data "FFDSignature".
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
          The control surface of the moved control mesh: the output of FFD Control Surface,
          with the same scheme and level as the one given to FFD Bind.
        </Documentation>
      </InputProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
      </Hints>
    </SourceProxy>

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
