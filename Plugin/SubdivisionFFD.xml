<ServerManagerConfiguration>
  <!--
    Server-manager proxies of the SubdivisionFFD plugin: free-form deformation through the
    subdivision surface of a control mesh (Feng, Shao, Jin, Peng and Forrest, 2005).

    Pipeline:   control mesh       -> FFD Control Surface -> FFD Bind (Input = object)
                control mesh -> FFD Move Control Points (drag the handle)
                             -> FFD Control Surface -> FFD Deform (Input = FFD Bind)

    The labels are the pvpython function names (FFDControlSurface, FFDBind, FFDDeform,
    FFDMoveControlPoints). The ShowInMenu hints put every proxy of the plugin together in the
    "Subdivision FFD" category of the Filters menu.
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
    <SourceProxy name="FFDMoveControlPoints"
                 class="vtkFFDMoveControlPoints"
                 label="FFD Move Control Points">
      <Documentation
          short_help="Move chosen control points with a 3D handle, with an optional smooth falloff."
          long_help="Moves chosen points of a control mesh by the distance a 3D handle is dragged (plus an optional typed translation); neighbours within a falloff radius follow smoothly.">
        FFD Move Control Points edits a control mesh: the points listed in Point Ids move by
        Translation + (Handle Position - Handle Origin). Handle Position is the interactive
        handle in the render view: drag it (or type its coordinates) and the chosen points
        follow by exactly the distance it moved; with FFD Control Surface and FFD Deform
        downstream, the bound object follows live. Handle Position and Handle Origin both
        start at the centre of the control mesh's bounds, so the first Apply moves nothing.
        With a Falloff Radius r above 0, the other points move too, by the same displacement
        times (1 - (d/r)^2)^2, d being their distance to the nearest chosen point at rest: a
        smooth (C1) bump instead of a single moved vertex. Connectivity and every array pass
        through unchanged. Point ids are shown by the spreadsheet view, or by hovering over
        points (Hover Points On toolbar button). Undo and redo cover every change.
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
          The control mesh to edit (the same one the object was bound to, through FFD Control
          Surface and FFD Bind).
        </Documentation>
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
          The ids of the control points to move (0 to the number of control points minus one;
          default: none, the mesh passes unchanged). An id out of range is reported as an
          error naming it, with an empty output.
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
          (plus Translation). Default: the centre of the control mesh's bounds, the same as
          Handle Origin, so nothing moves until the handle is dragged.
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
          displacement. Default: the centre of the control mesh's bounds. To start the handle
          at the chosen points, set both Handle Origin and Handle Position to Chosen Center.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Handle" panel_widget="InteractiveHandle">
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
                            number_of_elements="3"
                            default_values="0.0 0.0 0.0">
        <SimpleDoubleInformationHelper />
        <Documentation>
          Read only: the centroid of the chosen points at rest, after the last Apply.
        </Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
        <RepresentationType view="RenderView" type="Wireframe" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================================== -->
    <!-- Control-mesh tools (paper section 3.1) and the control-mesh check.                   -->
    <SourceProxy name="FFDPrimitiveControlMesh"
                 class="vtkFFDPrimitiveControlMesh"
                 label="FFD Primitive Control Mesh">
      <Documentation
          short_help="A box, sphere or cylinder control mesh around the input."
          long_help="Makes a closed box, sphere or cylinder control mesh sized to the bounds of the input plus a margin.">
        FFD Primitive Control Mesh makes the simplest control meshes of the paper (figure 4): a
        box, a sphere or a cylinder whose bounds are the input's bounds grown on every side by
        Margin times their diagonal, with the segment counts you choose. The result is closed,
        outward, with shared points: give it to FFD Control Surface, FFD Extrude Faces or FFD
        Check Control Mesh. Quads where natural; the sphere's poles and the cylinder's ends are
        triangle fans to one vertex. Use FFD Primitive Control Mesh Source for explicit bounds.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
          <DataType value="vtkCompositeDataSet" />
        </DataTypeDomain>
        <Documentation>
          The object the control mesh goes around: any data set; only its bounds are used.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="Shape" command="SetShape" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Box" />
          <Entry value="1" text="Sphere" />
          <Entry value="2" text="Cylinder" />
        </EnumerationDomain>
        <Documentation>
          The primitive (paper figure 4). Box (default): a lattice of quads on the six sides.
          Sphere: a latitude-longitude sphere of quads with triangle fans at the two poles.
          Cylinder: quads around, each end a fan of triangles to a centre vertex.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="3" default_values="2 2 2">
        <IntRangeDomain name="range" min="1 1 1" max="64 64 64" />
        <Documentation>
          Box: the number of quads along x, y and z (each at least 1; default 2 2 2).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="0" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="LongitudeResolution" command="SetLongitudeResolution" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="3" max="128" />
        <Documentation>
          Sphere: the number of quads around the axis (at least 3; default 8).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="1" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="LatitudeResolution" command="SetLatitudeResolution" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="2" max="128" />
        <Documentation>
          Sphere: the number of rows from pole to pole (at least 2; default 4); the two pole rows
          are triangle fans.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="1" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="CircumferentialResolution" command="SetCircumferentialResolution" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="3" max="128" />
        <Documentation>
          Cylinder: the number of quads around the axis (at least 3; default 8).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="AxialResolution" command="SetAxialResolution" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="128" />
        <Documentation>
          Cylinder: the number of rows of quads along the axis (at least 1; default 2).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="Axis" command="SetAxis" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="X" />
          <Entry value="1" text="Y" />
          <Entry value="2" text="Z" />
        </EnumerationDomain>
        <Documentation>
          Sphere and cylinder: the axis of the poles and of the cylinder (default Z).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Margin" command="SetMargin" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Growth of the input's bounds on every side, relative to the length of their diagonal
          (default 0.05).
        </Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
        <Visibility replace_input="0" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================================== -->
    <SourceProxy name="FFDRevolutionControlMesh"
                 class="vtkFFDRevolutionControlMesh"
                 label="FFD Revolution Control Mesh">
      <Documentation
          short_help="Revolve a generatrix polyline about an axis into a control mesh."
          long_help="Copies a polyline around an axis and joins the copies by quads; ends on the axis become poles closed by triangle fans.">
        FFD Revolution Control Mesh makes the revolution mesh of the paper (figure 5a, the
        teapot body of figure 8): the input polyline (the generatrix, e.g. from the Poly Line
        source) is copied Resolution times about the axis and consecutive copies are joined by
        quads. An end of the generatrix on the axis (within Pole Tolerance) becomes one pole
        vertex with a fan of triangles, so a generatrix running from the axis back to the axis
        gives a closed, sphere-like mesh. Ends off the axis leave open circles; a closed
        generatrix gives a ring. Faces point outward and points are shared.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The generatrix: one polyline (several line segments are joined first). Repeat its
          first point at the end for a closed generatrix.
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="AxisPoint" command="SetAxisPoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>A point of the axis of revolution (default the origin).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="AxisDirection" command="SetAxisDirection" number_of_elements="3" default_values="0 0 1">
        <Documentation>The direction of the axis (default +Z); it need not be unit length.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="128" />
        <Documentation>
          The number of sections around the axis (default 8; at least 3 for a full turn).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Angle" command="SetAngle" number_of_elements="1" default_values="360">
        <DoubleRangeDomain name="range" min="0" max="360" />
        <Documentation>
          Degrees of revolution, in (0, 360] (default 360). Below 360 the two cut sides stay
          open.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PoleTolerance" command="SetPoleTolerance" number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>
          How close to the axis an end of the generatrix must be to become a pole, relative to
          the generatrix's size (default 0.001).
        </Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================================== -->
    <SourceProxy name="FFDSweepControlMesh"
                 class="vtkFFDSweepControlMesh"
                 label="FFD Sweep Control Mesh">
      <Documentation
          short_help="Sweep a closed planar profile along a path into a control mesh."
          long_help="Carries a closed planar polyline along a path with rotation-minimizing frames and joins the copies by quads.">
        FFD Sweep Control Mesh makes the sweeping mesh of the paper (the teapot handle of figure
        8): the closed planar profile (Input) is carried along the Path polyline in
        rotation-minimizing frames (double reflection, Wang et al. 2008: no twist about the
        path, unlike Frenet frames) and consecutive copies are joined by quads. The profile is
        placed with its centre on the path's first point, its plane turned normal to the path.
        Capping closes an open path's ends with triangle fans; a closed path gives a ring, with
        the frames' closing twist spread evenly along it. The second output is the path with
        the frames as point arrays Tangent, Normal and Binormal (show them with Glyph).
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The profile: a closed planar polyline (its last point id repeats the first, or its
          last point lies on the first) or one polygon, e.g. a Regular Polygon source.
        </Documentation>
      </InputProperty>

      <InputProperty name="Path" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The path: one polyline, open or closed (e.g. a Poly Line or Spline source).
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="Capping" command="SetCapping" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Close the ends of an open path with fans of triangles (default on): a closed mesh.
          Ignored for a closed path.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="PlanarityTolerance" command="SetPlanarityTolerance" number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>
          Largest distance of a profile point from the profile's plane, relative to the
          profile's size (default 0.001); a farther point is an error.
        </Documentation>
      </DoubleVectorProperty>

      <OutputPort name="Control Mesh" index="0" />
      <OutputPort name="Frames" index="1" />
      <Hints>
        <ShowInMenu category="Subdivision FFD" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================================== -->
    <SourceProxy name="FFDExtrudeFaces"
                 class="vtkFFDExtrudeFaces"
                 label="FFD Extrude Faces">
      <Documentation
          short_help="Extrude chosen faces of a control mesh along their normal or a direction."
          long_help="Moves chosen faces of a control mesh and adds side walls of quads so it stays a valid control mesh.">
        FFD Extrude Faces moves chosen faces of a control mesh along their averaged normals or
        a direction, by Distance, and adds NumberOfSegments rows of quads on every edge of the
        region's border, so the mesh stays manifold (paper figure 7; the teapot spout of
        figure 8). Choose faces by cell id (Face Ids; read them from the spreadsheet view with
        cell ids shown) or by a cell array that is non-zero on them. Faces touching only at a
        vertex each get their own copy of it. The input must be a valid control mesh (see FFD
        Check Control Mesh).
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The control mesh whose faces to extrude.
        </Documentation>
      </InputProperty>

      <IdTypeVectorProperty name="FaceIds"
                            command="AddFaceId"
                            clean_command="RemoveAllFaceIds"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            use_index="0"
                            number_of_elements="0">
        <Documentation>
          Cell ids of the faces to extrude (none by default).
        </Documentation>
      </IdTypeVectorProperty>

      <StringVectorProperty name="SelectionArrayName" command="SetSelectionArrayName" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>
          Optional: the name of a cell array choosing the faces where it is non-zero, in
          addition to Face Ids (default none).
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="DirectionMode" command="SetDirectionMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Normal" />
          <Entry value="1" text="Direction" />
        </EnumerationDomain>
        <Documentation>
          Normal (default): each vertex moves along the average of the normals of the chosen
          faces around it. Direction: every vertex moves along Direction.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Direction" command="SetDirection" number_of_elements="3" default_values="0 0 1">
        <Documentation>The direction of Direction mode (default +Z), normalized before use.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DirectionMode" value="1" />
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Distance" command="SetDistance" number_of_elements="1" default_values="0.5">
        <Documentation>How far the faces move (default 0.5; negative moves them the other way; not 0).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfSegments" command="SetNumberOfSegments" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="32" />
        <Documentation>The number of rows of quads across each side wall (default 1).</Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================================== -->
    <SourceProxy name="FFDCheckControlMesh"
                 class="vtkFFDCheckControlMesh"
                 label="FFD Check Control Mesh">
      <Documentation
          short_help="Check a control mesh and flag every problem in arrays."
          long_help="Passes a polygonal mesh through with arrays flagging non-manifold edges, bow-tie vertices, inconsistent or inward orientation, degenerate faces, non-finite and duplicate points.">
        FFD Check Control Mesh tells whether a polygonal mesh is a valid control mesh and
        shows what is wrong where: the mesh passes through with cell arrays FFDNonManifold,
        FFDInconsistent, FFDDegenerate, FFDInward and point arrays FFDBowTie, FFDNonFinite,
        FFDDuplicate and FFDBoundary (1 where the problem is; colour or threshold by them). The
        Report property (Information panel, or GetProperty("Report") in pvpython) gives the
        counts, the Euler characteristic and every problem with its ids. A faulty mesh is not
        an error here: FFD Control Surface is the one that refuses it.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The control mesh to check.</Documentation>
      </InputProperty>

      <StringVectorProperty name="Report" command="GetReport" number_of_elements="1" information_only="1">
        <Documentation>
          The account of the last check: counts, Euler characteristic, closed or open, then
          every problem with the ids involved.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="Valid" command="GetValid" number_of_elements="1" information_only="1" default_values="0">
        <Documentation>1 when the mesh is a valid control mesh, 0 otherwise.</Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Subdivision FFD" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
  <ProxyGroup name="sources">
    <!-- ================================================================================== -->
    <SourceProxy name="FFDPrimitiveControlMeshSource"
                 class="vtkFFDPrimitiveControlMesh"
                 label="FFD Primitive Control Mesh Source">
      <Documentation
          short_help="A box, sphere or cylinder control mesh with given bounds."
          long_help="Makes a closed box, sphere or cylinder control mesh whose bounds are the ones given.">
        FFD Primitive Control Mesh Source makes a box, sphere or cylinder control mesh (paper
        figure 4) whose bounds are exactly Bounds, with the segment counts you choose. Closed,
        outward, shared points. To size it to an object, use the FFD Primitive Control Mesh
        filter on the object instead.
      </Documentation>

      <IntVectorProperty name="Shape" command="SetShape" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Box" />
          <Entry value="1" text="Sphere" />
          <Entry value="2" text="Cylinder" />
        </EnumerationDomain>
        <Documentation>
          The primitive (paper figure 4). Box (default): a lattice of quads on the six sides.
          Sphere: a latitude-longitude sphere of quads with triangle fans at the two poles.
          Cylinder: quads around, each end a fan of triangles to a centre vertex.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="3" default_values="2 2 2">
        <IntRangeDomain name="range" min="1 1 1" max="64 64 64" />
        <Documentation>
          Box: the number of quads along x, y and z (each at least 1; default 2 2 2).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="0" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="LongitudeResolution" command="SetLongitudeResolution" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="3" max="128" />
        <Documentation>
          Sphere: the number of quads around the axis (at least 3; default 8).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="1" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="LatitudeResolution" command="SetLatitudeResolution" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="2" max="128" />
        <Documentation>
          Sphere: the number of rows from pole to pole (at least 2; default 4); the two pole rows
          are triangle fans.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="1" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="CircumferentialResolution" command="SetCircumferentialResolution" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="3" max="128" />
        <Documentation>
          Cylinder: the number of quads around the axis (at least 3; default 8).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="AxialResolution" command="SetAxialResolution" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="128" />
        <Documentation>
          Cylinder: the number of rows of quads along the axis (at least 1; default 2).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="Axis" command="SetAxis" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="X" />
          <Entry value="1" text="Y" />
          <Entry value="2" text="Z" />
        </EnumerationDomain>
        <Documentation>
          Sphere and cylinder: the axis of the poles and of the cylinder (default Z).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Bounds" command="SetBounds" number_of_elements="6" default_values="-1 1 -1 1 -1 1">
        <Documentation>
          The bounds of the control mesh: xmin, xmax, ymin, ymax, zmin, zmax (default the cube
          [-1, 1]^3); each extent must be positive.
        </Documentation>
      </DoubleVectorProperty>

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
