<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!--
    Server-manager proxies of SubdivisionFFD::ControlMesh: the control-mesh tools of the paper's
    section 3.1 that need only VTK, and the control-mesh check. Filters sit in the "Subdivision
    FFD" category of the Filters menu, the primitive source in the Sources menu.
  -->
  <ProxyGroup name="internal_sources">
    <!-- ================================================================================== -->
    <!-- The properties that the primitive filter and the primitive source share. Not in any
         menu: FFDPrimitiveControlMesh and FFDPrimitiveControlMeshSource inherit them through
         base_proxygroup/base_proxyname and add their own (Input and Margin, or Bounds). -->
    <SourceProxy name="FFDPrimitiveControlMeshBase"
                 class="vtkFFDPrimitiveControlMesh">
      <Documentation>The shape and resolution properties of the primitive control meshes.</Documentation>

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
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <!-- ================================================================================== -->
    <!-- Control-mesh tools (paper section 3.1) and the control-mesh check.                   -->
    <SourceProxy name="FFDPrimitiveControlMesh"
                 class="vtkFFDPrimitiveControlMesh"
                 label="FFD Primitive Control Mesh"
                 base_proxygroup="internal_sources"
                 base_proxyname="FFDPrimitiveControlMeshBase">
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
                 label="FFD Primitive Control Mesh Source"
                 base_proxygroup="internal_sources"
                 base_proxyname="FFDPrimitiveControlMeshBase">
      <Documentation
          short_help="A box, sphere or cylinder control mesh with given bounds."
          long_help="Makes a closed box, sphere or cylinder control mesh whose bounds are the ones given.">
        FFD Primitive Control Mesh Source makes a box, sphere or cylinder control mesh (paper
        figure 4) whose bounds are exactly Bounds, with the segment counts you choose. Closed,
        outward, shared points. To size it to an object, use the FFD Primitive Control Mesh
        filter on the object instead.
      </Documentation>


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
  </ProxyGroup>
</ServerManagerConfiguration>
