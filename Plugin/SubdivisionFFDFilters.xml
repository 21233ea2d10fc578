<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!--
    Server-manager proxies of SubdivisionFFD::Filters: free-form deformation through the
    subdivision surface of a control mesh (Feng, Shao, Jin, Peng and Forrest, 2005).

    Pipeline:   control mesh       -> FFD Control Surface -> FFD Bind (Input = object)
                control mesh -> FFD Move Control Points (drag the handle)
                             -> FFD Control Surface -> FFD Deform (Input = FFD Bind)
    or in one step:
                object, control mesh, FFD Move Control Points -> FFD Free Form Deformation

    The labels are the pvpython function names (FFDControlSurface, FFDBind, FFDDeform,
    FFDFreeFormDeformation, FFDMoveControlPoints). The ShowInMenu hints put every filter of the
    plugin together in the "Subdivision FFD" category of the Filters menu.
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
          vertices and averaged normals, and let FFD Bind (nearest mode) bind every point to its
          nearest point on the exact limit surface (a limit patch and its parameters) rather
          than to a facet: the deformation then has no kinks along the facets. In blended mode
          the anchors become limit points too. Loop and
          Catmull-Clark only: with Doo-Sabin or Modified Butterfly it reports an error. Default
          off.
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
        surface signature is copied to the field data. On a surface made with Limit (Loop,
        Catmull-Clark) the nearest point is on the exact limit surface instead: the arrays are
        then "FFDLimitPatch", "FFDLimitParameter" and "FFDLimitLocal". The object itself passes through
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

      <IntVectorProperty name="BindingMode"
                         command="SetBindingMode"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest" />
          <Entry value="1" text="Blended" />
          <Entry value="2" text="Volume" />
        </EnumerationDomain>
        <Documentation>
          How object points are bound. Nearest (the paper's rule): one anchor, the
          nearest surface point ("FFDTriangle", "FFDBarycentric", "FFDLocal"); an object deep
          inside a loose control mesh (the middle of a Box) can tear where two sides of the
          surface are about equally near. Blended: up to Maximum Anchors anchors with smooth
          weights ("FFDBlendTriangle", "FFDBlendBarycentric", "FFDBlendLocal",
          "FFDBlendWeight"), continuous everywhere, no tears, for 56 bytes an anchor slot and
          about as many times the deformation cost. On a surface made with Limit the blended
          anchors are exact limit points ("FFDBlendLimitPatch", "FFDBlendLimitParameter",
          "FFDBlendLimitLocal", "FFDBlendLimitWeight"), with the same search and weights.
          Volume (default): for a control mesh around the object, the points read a smooth
          displacement field of the volume inside the surface (a grid whose nodes near the
          surface follow it by the nearest rule and whose deeper nodes are the harmonic
          extension of those), by cubic B-spline: no tears, no crumples, exact rigid motions,
          24 bytes a point ("FFDVolumeRest"; the grid in field data). An open control mesh has
          no inside and is bound by the nearest rule, with a warning. FFD Adaptive Refine
          and drags that update only the points they move need Nearest or Blended.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="VolumeResolution"
                         command="SetVolumeResolution"
                         number_of_elements="1"
                         default_values="40">
        <IntRangeDomain name="range" min="8" max="512" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BindingMode" value="2" />
        </Hints>
        <Documentation>
          Volume binding: the grid's nodes along the longest side of the control surface.
          Finer follows the surface's bends more closely and costs more to bind and update.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="VolumeBand"
                            command="SetVolumeBand"
                            number_of_elements="1"
                            default_values="1.5">
        <DoubleRangeDomain name="range" min="0.5" max="16" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BindingMode" value="2" />
        </Hints>
        <Documentation>
          Volume binding: the depth, in grid spacings, of the band inside the surface whose
          nodes follow the surface by the nearest rule.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="BlendWidth"
                            command="SetBlendWidth"
                            number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BindingMode" value="1" />
        </Hints>
        <Documentation>
          Blended binding: the band of anchors, relative to a point's nearest distance (anchors
          up to 1 + Blend Width times as far count, with weights falling to zero at the band's
          edge). Wider is smoother and uses more anchors.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaximumAnchors"
                         command="SetMaximumAnchors"
                         number_of_elements="1"
                         default_values="24">
        <IntRangeDomain name="range" min="1" max="64" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BindingMode" value="1" />
        </Hints>
        <Documentation>
          Blended binding: the most anchors a point keeps, which fixes the number of components
          of its arrays (56 bytes a point per anchor, whatever the control mesh).
        </Documentation>
      </IntVectorProperty>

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

      <IdTypeVectorProperty name="NumberOfPlacedPoints"
                            label="Number Of Placed Points"
                            command="GetNumberOfPlacedPoints"
                            information_only="1"
                            number_of_elements="1"
                            default_values="0">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          Read only: how many object points the last update placed. After a drag of a few
          control points only the points anchored to the moved part of the surface are placed
          again (a local update, bit for bit a full one); a full update places them all.
        </Documentation>
      </IdTypeVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================================== -->
    <SourceProxy name="FFDFreeFormDeformation"
                 class="vtkFFDFreeFormDeformation"
                 label="FFD Free Form Deformation">
      <Documentation
          short_help="Deform an object with a control mesh and its moved copy, in one filter."
          long_help="Binds an object to the subdivision surface of a control mesh and moves it with the surface of the moved control mesh: FFD Control Surface, FFD Bind and FFD Deform in one filter.">
        FFD Free Form Deformation is the whole deformation in one filter. Its three inputs are
        the Object (any point set), the Control Mesh it is bound to and the Moved Control Mesh
        (the same mesh with moved points, typically FFD Move Control Points on the Control
        Mesh). Scheme, Level and Limit apply to the subdivision surfaces of both control
        meshes, so the two always agree. The output is the object with moved points, its cells
        and arrays unchanged. The binding is kept while the Object, the Control Mesh and the
        settings are unchanged: dragging control points only re-runs the deformation, exactly
        (bitwise) as FFD Control Surface, FFD Bind and FFD Deform would. Use those three filters
        to keep, look at or save the binding. Errors name the input they concern.
      </Documentation>

      <InputProperty name="Object"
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

      <InputProperty name="ControlMesh"
                     label="Control Mesh"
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
          The control mesh at rest, the one the object is bound to: polygons whose faces share
          their points (use Clean after a source that duplicates them), every edge in one or
          two faces, e.g. FFD Primitive Control Mesh on the object.
        </Documentation>
      </InputProperty>

      <InputProperty name="MovedControlMesh"
                     label="Moved Control Mesh"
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
          The control mesh with moved points and the same faces: FFD Move Control Points on
          the Control Mesh, a Transform of it, a file series of edits.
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
          The subdivision scheme of both control surfaces (see FFD Control Surface): Loop
          (default), Catmull-Clark, Doo-Sabin or Modified Butterfly.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Level"
                         command="SetLevel"
                         number_of_elements="1"
                         default_values="3">
        <IntRangeDomain name="range" min="0" max="10" />
        <Documentation>
          Subdivision steps of both control surfaces, 0 to 10 (default 3; 2 to 4 is usual).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Limit"
                         command="SetLimit"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Exact limit-surface positions and normals for both control surfaces (Loop and
          Catmull-Clark only; default off).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="BindingMode"
                         command="SetBindingMode"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest" />
          <Entry value="1" text="Blended" />
          <Entry value="2" text="Volume" />
        </EnumerationDomain>
        <Documentation>
          How object points are bound. Nearest (the paper's rule): one anchor, the
          nearest surface point ("FFDTriangle", "FFDBarycentric", "FFDLocal"); an object deep
          inside a loose control mesh (the middle of a Box) can tear where two sides of the
          surface are about equally near. Blended: up to Maximum Anchors anchors with smooth
          weights ("FFDBlendTriangle", "FFDBlendBarycentric", "FFDBlendLocal",
          "FFDBlendWeight"), continuous everywhere, no tears, for 56 bytes an anchor slot and
          about as many times the deformation cost. On a surface made with Limit the blended
          anchors are exact limit points ("FFDBlendLimitPatch", "FFDBlendLimitParameter",
          "FFDBlendLimitLocal", "FFDBlendLimitWeight"), with the same search and weights.
          Volume (default): for a control mesh around the object, the points read a smooth
          displacement field of the volume inside the surface (a grid whose nodes near the
          surface follow it by the nearest rule and whose deeper nodes are the harmonic
          extension of those), by cubic B-spline: no tears, no crumples, exact rigid motions,
          24 bytes a point ("FFDVolumeRest"; the grid in field data). An open control mesh has
          no inside and is bound by the nearest rule, with a warning. FFD Adaptive Refine
          and drags that update only the points they move need Nearest or Blended.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="VolumeResolution"
                         command="SetVolumeResolution"
                         number_of_elements="1"
                         default_values="40">
        <IntRangeDomain name="range" min="8" max="512" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BindingMode" value="2" />
        </Hints>
        <Documentation>
          Volume binding: the grid's nodes along the longest side of the control surface.
          Finer follows the surface's bends more closely and costs more to bind and update.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="VolumeBand"
                            command="SetVolumeBand"
                            number_of_elements="1"
                            default_values="1.5">
        <DoubleRangeDomain name="range" min="0.5" max="16" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BindingMode" value="2" />
        </Hints>
        <Documentation>
          Volume binding: the depth, in grid spacings, of the band inside the surface whose
          nodes follow the surface by the nearest rule.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="BlendWidth"
                            command="SetBlendWidth"
                            number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BindingMode" value="1" />
        </Hints>
        <Documentation>
          Blended binding: the band of anchors, relative to a point's nearest distance (anchors
          up to 1 + Blend Width times as far count, with weights falling to zero at the band's
          edge). Wider is smoother and uses more anchors.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaximumAnchors"
                         command="SetMaximumAnchors"
                         number_of_elements="1"
                         default_values="24">
        <IntRangeDomain name="range" min="1" max="64" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BindingMode" value="1" />
        </Hints>
        <Documentation>
          Blended binding: the most anchors a point keeps, which fixes the number of components
          of its arrays (56 bytes a point per anchor, whatever the control mesh).
        </Documentation>
      </IntVectorProperty>


      <IdTypeVectorProperty name="NumberOfBindings"
                            label="Number Of Bindings"
                            command="GetNumberOfBindings"
                            information_only="1"
                            panel_visibility="advanced"
                            number_of_elements="1"
                            default_values="0">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          Read only: how many times the object was bound. Moving control points leaves it
          unchanged.
        </Documentation>
      </IdTypeVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================================== -->
    <SourceProxy name="FFDMoveControlPoints"
                 class="vtkFFDMoveControlPoints"
                 label="FFD Move Control Points">
      <Documentation
          short_help="Move the selected control points with a 3D handle, with an optional smooth falloff."
          long_help="Moves the selected points of a control mesh by the distance a 3D handle is dragged (plus an optional typed translation); neighbours within a falloff radius follow smoothly.">
        FFD Move Control Points edits a control mesh: pick points on it in the render view
        (Select Points On, or any selection), then add this filter to the mesh; it takes the
        active selection (later, Copy Active Selection takes a new one). After Apply the 3D
        handle sits at the centroid of the chosen points: drag it and they follow by exactly
        the distance it moved, Translation + (Handle Position - Handle Origin); with FFD Free
        Form Deformation (or FFD Control Surface and FFD Deform) downstream, the bound object
        follows live. With a Falloff Radius r above 0, the other points move too, by the same
        displacement times (1 - (d/r)^2)^2, d being their distance to the nearest chosen point
        at rest: a smooth (C1) bump instead of a single moved vertex; the radius shows as a
        sphere around the handle. Point Ids adds points by id. Connectivity and every array
        pass through unchanged. Undo and redo cover every change.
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
          The control mesh to edit (the same one the object was bound to).
        </Documentation>
      </InputProperty>

      <InputProperty name="Selection"
                     command="SetInputConnection"
                     port_index="1"
                     panel_visibility="default">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkSelection" />
        </DataTypeDomain>
        <Documentation>
          The control points to move: a selection of points (or cells, for their points) of the
          control mesh. The selection active when the filter is created is copied in; Copy
          Active Selection replaces it with the current one.
        </Documentation>
        <Hints>
          <!-- The selection panel of Extract Selection: Copy Active Selection. -->
          <SelectionInput />
        </Hints>
      </InputProperty>

      <IntVectorProperty name="PointIds"
                         label="Point Ids"
                         command="AddPointId"
                         clean_command="RemoveAllPointIds"
                         repeat_command="1"
                         number_of_elements_per_command="1"
                         number_of_elements="0">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          More control points to move, by id, besides the selected ones (0 to the number of
          control points minus one; default: none). An id out of range is reported as an error
          naming it, with an empty output.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="HandlePosition"
                            label="Handle Position"
                            command="SetHandlePosition"
                            number_of_elements="3"
                            default_values="0.0 0.0 0.0">
        <BoundsDomain name="range" mode="normal" default_mode="mid">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>
          Where the 3D handle is. The chosen points move by Handle Position - Handle Origin
          (plus Translation). Both start at the centre of the control mesh's bounds, so
          nothing moves; after an Apply that chose other points, the panel moves both to the
          centroid of the chosen points (keeping their difference).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="HandleOrigin"
                            label="Handle Origin"
                            command="SetHandleOrigin"
                            number_of_elements="3"
                            default_values="0.0 0.0 0.0"
                            panel_visibility="advanced">
        <BoundsDomain name="range" mode="normal" default_mode="mid">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>
          Where the handle was when nothing had moved: the reference of the handle's
          displacement. The panel keeps it at Chosen Center; in a script, set Handle Origin
          and Handle Position to Chosen Center to start the handle at the chosen points.
        </Documentation>
      </DoubleVectorProperty>

      <!-- The plugin's handle widget (pqFFDMoveHandlePropertyWidget): ParaView's point
           handle, placed at Chosen Center after an update that chose other points, with the
           falloff radius drawn as a sphere around it. -->
      <PropertyGroup label="Handle" panel_widget="FFDMoveHandle">
        <Property function="WorldPosition" name="HandlePosition" />
        <Property function="Input" name="Input" />
      </PropertyGroup>

      <DoubleVectorProperty name="Translation"
                            command="SetTranslation"
                            number_of_elements="3"
                            default_values="0.0 0.0 0.0">
        <DoubleRangeDomain name="range" />
        <Documentation>
          A typed translation of the chosen points, added to the handle's displacement
          (default 0, 0, 0). NaN or infinite values are reported as errors.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="FalloffRadius"
                            label="Falloff Radius"
                            command="SetFalloffRadius"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" />
        <Documentation>
          Radius of the smooth falloff, in the units of the control mesh (default 0: only the
          chosen points move). Points closer than this to a chosen point (at rest) move by the
          displacement times (1 - (d/r)^2)^2, which is 1 at the chosen points and falls to 0,
          with zero slope, at distance r.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ChosenCenter"
                            label="Chosen Center"
                            command="GetChosenCenter"
                            information_only="1"
                            panel_visibility="advanced"
                            number_of_elements="3"
                            default_values="0.0 0.0 0.0">
        <SimpleDoubleInformationHelper />
        <Documentation>
          Read only: the centroid of the chosen points at rest, after the last Apply.
        </Documentation>
      </DoubleVectorProperty>

      <IdTypeVectorProperty name="NumberOfChosenPoints"
                            label="Number Of Chosen Points"
                            command="GetNumberOfChosenPoints"
                            information_only="1"
                            panel_visibility="advanced"
                            number_of_elements="1"
                            default_values="0">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          Read only: how many points the selection and Point Ids chose, after the last Apply.
        </Documentation>
      </IdTypeVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
        <RepresentationType view="RenderView" type="Wireframe" />
        <!-- Extract Selection's helper: the active selection is copied in at creation. -->
        <InitializationHelper class="vtkSMExtractSelectionProxyInitializationHelper" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
