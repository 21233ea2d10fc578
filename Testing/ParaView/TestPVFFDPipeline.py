# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the SubdivisionFFD plugin: proxies, pipeline and numbers.

Usage: pvpython TestPVFFDPipeline.py --plugin-file <path to SubdivisionFFD.so>

Loads the plugin with LoadPlugin, builds the pipeline

    control mesh       -> FFDControlSurface -> FFDBind(Input=sphere)
    moved control mesh -> FFDControlSurface -> FFDDeform(Input=bind)

through the server manager and checks, on the fetched data:
- the plugin's proxies exist with their documented defaults and domains;
- the bind output carries FFDVolumeRest (the default volume binding) and FFDSignature, and in
  nearest mode FFDTriangle, FFDBarycentric and FFDLocal;
- identity: an unmoved control mesh leaves every point where it was (1e-9 of the diagonal);
- rigid motion: rotating and translating the control mesh moves the object by the same
  rotation and translation (1e-7 of the diagonal);
- the Catmull-Clark scheme is selectable through the Scheme property and gives the same
  two properties;
- a non-rigid edit moves the object, most near the moved control points, and editing the
  moved control mesh again re-runs the deformation but not the binding;
- a control mesh from a piece-aware source (split across ranks under mpiexec) deforms the
  object exactly like the same mesh made whole on every rank;
- FFDMoveControlPoints: documented, in the menu, its handle group is the plugin's
  FFDMoveHandle widget bound to HandlePosition, the handle starts at the centre of the
  control mesh (nothing moves on a first Apply); dragging the handle by (0, 0, 0.7) with the
  two top corners at x > 0 chosen deforms the object exactly (1e-12) like lifting those corners
  with a Calculator; a falloff radius moves the neighbours too; an id out of range empties the
  output;
- the session's VTK SMP backend is the same after loading the plugin, running its filters and
  then another VTK filter as before (the filters thread without changing it).
Every check runs and prints ok or FAIL; the exit status is 1 if any failed, 0 otherwise.
"""

import builtins
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager

# The tests' shared helpers live beside them.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import (  # noqa: E402
    Checker,
    diagonal,
    get_points,
    max_distance,
    plugin_argument_parser,
)



def parse_arguments():
    args, _ = plugin_argument_parser(__doc__.splitlines()[0]).parse_known_args()
    return args


def point_array_names(data):
    pd = data.GetPointData()
    return [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]


def apply_matrix(matrix, points):
    """The 4x4 vtkMatrix4x4 applied, in double precision, to a list of points."""
    out = []
    for p in points:
        q = []
        for r in range(3):
            q.append(
                matrix.GetElement(r, 0) * p[0]
                + matrix.GetElement(r, 1) * p[1]
                + matrix.GetElement(r, 2) * p[2]
                + matrix.GetElement(r, 3)
            )
        out.append(q)
    return out


def make_control_mesh():
    """A 2x2x2 cube as a closed manifold quad mesh with shared points.

    ParaView's Box gives 24 points (each face has its own four, for normals and texture
    coordinates); Clean merges them into the 8 corners the six quads share.
    """
    box = Box(XLength=2.0, YLength=2.0, ZLength=2.0)
    return Clean(Input=box)


def check_proxies(checker):
    checker.check(
        all(name in globals() for name in ("FFDControlSurface", "FFDBind", "FFDDeform",
                                           "FFDMoveControlPoints")),
        "LoadPlugin(ns=globals()) defines FFDControlSurface, FFDBind, FFDDeform and "
        "FFDMoveControlPoints",
    )
    source = Sphere()
    surface = FFDControlSurface(Input=source)
    checker.check(surface.Scheme == "Loop", "Scheme defaults to Loop (got %r)" % surface.Scheme)
    checker.check(surface.Level == 3, "Level defaults to 3 (got %r)" % surface.Level)
    checker.check(surface.Limit == 0, "Limit defaults to off")
    checker.check(surface.OutputTriangles == 1, "OutputTriangles defaults to on")
    schemes = list(surface.GetProperty("Scheme").Available)
    checker.check(
        schemes == ["Loop", "Catmull-Clark", "Doo-Sabin", "Modified Butterfly"],
        "Scheme enumeration lists the four schemes (got %r)" % schemes,
    )
    level_domain = surface.GetProperty("Level").SMProperty.FindDomain("vtkSMIntRangeDomain")
    checker.check(
        level_domain is not None
        and level_domain.GetMinimum(0) == 0
        and level_domain.GetMaximum(0) == 10,
        "Level has the range domain 0..10",
    )
    bind = FFDBind(Input=source, Surface=surface)
    deform = FFDDeform(Input=bind, Surface=surface)
    move = FFDMoveControlPoints(Input=source)
    for proxy, label in ((surface, "FFD Control Surface"), (bind, "FFD Bind"),
                         (deform, "FFD Deform"), (move, "FFD Move Control Points")):
        hints = proxy.SMProxy.GetHints()
        menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
        checker.check(
            menu is not None and menu.GetAttribute("category") == "Subdivision FFD",
            "%s sits in the Filters menu category 'Subdivision FFD'" % label,
        )
        documentation = proxy.SMProxy.GetDocumentation()
        checker.check(
            proxy.SMProxy.GetXMLLabel() == label
            and bool(documentation.GetShortHelp())
            and bool(documentation.GetLongHelp())
            and bool(documentation.GetDescription()),
            "%s has its label, short help, long help and description" % label,
        )
        undocumented = [name for name in proxy.ListProperties()
                        if not proxy.GetProperty(name).SMProperty.GetDocumentation()]
        checker.check(not undocumented,
                      "%s documents every property (missing: %s)" % (label, undocumented))
    checker.check(
        bind.GetProperty("Surface") is not None and bind.Input is not None,
        "FFDBind has the input properties Input and Surface",
    )
    checker.check(
        deform.GetProperty("Surface") is not None, "FFDDeform has the input property Surface"
    )
    # Limit applies to Loop and Catmull-Clark only: with Doo-Sabin it must give an empty output
    # (and an error message), not a crash.
    cube = make_control_mesh()
    pending = FFDControlSurface(Input=cube, Scheme="Doo-Sabin", Limit=1)
    print("---- an error from vtkFFDControlSurface about Limit with DooSabin is expected here:")
    empty = servermanager.Fetch(pending)
    checker.check(
        empty.GetNumberOfPoints() == 0,
        "Scheme Doo-Sabin with Limit gives an empty output, no crash",
    )
    for proxy in (pending, cube, move, deform, bind, surface, source):
        Delete(proxy)


def check_move(checker):
    """FFDMoveControlPoints: its handle, its defaults and the deformation it drives."""
    # A cube away from the origin, so that "the centre of the bounds" is a real value.
    center = [1.0, 2.0, 3.0]
    control = Clean(Input=Box(XLength=2.0, YLength=2.0, ZLength=2.0, Center=center))
    control_data = servermanager.Fetch(control, 0)
    rest = get_points(control_data)
    lifted = [i for i, p in enumerate(rest) if p[2] > center[2] and p[0] > center[0]]

    move = FFDMoveControlPoints(Input=control)
    checker.check(list(move.PointIds) == [] and move.FalloffRadius == 0.0
                  and list(move.Translation) == [0.0, 0.0, 0.0],
                  "FFDMoveControlPoints defaults: no point ids, no falloff, no translation")
    checker.check(list(move.HandlePosition) == center and list(move.HandleOrigin) == center,
                  "the handle starts at the centre of the control mesh's bounds (got %s, %s)"
                  % (list(move.HandlePosition), list(move.HandleOrigin)))
    groups = [move.SMProxy.GetPropertyGroup(i)
              for i in range(move.SMProxy.GetNumberOfPropertyGroups())]
    handles = [g for g in groups if g.GetPanelWidget() == "FFDMoveHandle"]
    checker.check(
        len(handles) == 1
        and handles[0].GetProperty("WorldPosition")
        is move.GetProperty("HandlePosition").SMProperty,
        "the property group 'FFDMoveHandle' binds the plugin's handle widget to HandlePosition",
    )
    for name, domain_class in (("PointIds", "vtkSMIntRangeDomain"),
                               ("FalloffRadius", "vtkSMDoubleRangeDomain"),
                               ("HandlePosition", "vtkSMBoundsDomain"),
                               ("Translation", "vtkSMDoubleRangeDomain")):
        checker.check(move.GetProperty(name).SMProperty.FindDomain(domain_class) is not None,
                      "FFDMoveControlPoints.%s has a %s" % (name, domain_class))
    first_apply = get_points(servermanager.Fetch(move, 0))
    checker.check(max_distance(first_apply, rest) == 0.0 and len(first_apply) == len(rest),
                  "a first Apply with the default handle moves nothing")

    sphere = Sphere(Radius=0.6, ThetaResolution=24, PhiResolution=24, Center=center)
    bind = FFDBind(Input=sphere, Surface=FFDControlSurface(Input=control))

    # Drag the handle up by 0.7 with the two top corners at x > centre chosen.
    move.PointIds = lifted
    move.HandlePosition = [center[0], center[1], center[2] + 0.7]
    moved_data = servermanager.Fetch(move, 0)
    expected = [[p[0], p[1], p[2] + (0.7 if i in lifted else 0.0)] for i, p in enumerate(rest)]
    checker.check(len(lifted) == 2 and max_distance(get_points(moved_data), expected) <= 1e-15,
                  "dragging the handle by (0, 0, 0.7) lifts control points %s by 0.7, nothing else"
                  % lifted)
    chosen_center = move.GetProperty("ChosenCenter")
    move.UpdatePropertyInformation()
    want_center = [math.fsum(rest[i][k] for i in lifted) / len(lifted) for k in range(3)]
    checker.check(max_distance([list(chosen_center)], [want_center]) <= 1e-15,
                  "ChosenCenter is the centroid of the chosen points (%s)" % list(chosen_center))
    deform = FFDDeform(Input=bind, Surface=FFDControlSurface(Input=move))
    got = get_points(servermanager.Fetch(deform))

    reference_mesh = Calculator(Input=control, CoordinateResults=1,
                                Function="coords + 0.7*kHat*(coordsZ>%r)*(coordsX>%r)"
                                % (center[2], center[0]))
    reference = FFDDeform(Input=bind, Surface=FFDControlSurface(Input=reference_mesh))
    want = get_points(servermanager.Fetch(reference))
    error = max_distance(got, want) if len(got) == len(want) else float("inf")
    moved_most = max_distance(got, get_points(servermanager.Fetch(sphere)))
    checker.check(error <= 1e-12 and moved_most > 0.1,
                  "the object follows the handle exactly like the Calculator edit (max "
                  "difference %.3g; the object moved up to %.3g)" % (error, moved_most))

    # Falloff: a neighbour of the chosen corners follows partly.
    move.FalloffRadius = 2.5
    falloff = get_points(servermanager.Fetch(move, 0))
    partly = [i for i in range(len(rest)) if i not in lifted and 0.0 < falloff[i][2] - rest[i][2]
              < 0.7]
    checker.check(len(partly) >= 2,
                  "with FalloffRadius 2.5, %d unchosen control points follow partly" % len(partly))

    move.PointIds = lifted + [len(rest)]
    print("---- an error from vtkFFDMoveControlPoints about point id %d is expected here:"
          % len(rest))
    bad = servermanager.Fetch(move, 0)
    checker.check(bad.GetNumberOfPoints() == 0,
                  "a point id out of range gives an empty output, no crash")
    for proxy in (reference, reference_mesh, deform, bind, sphere, move, control):
        Delete(proxy)


def check_scheme(checker, scheme):
    """Identity, rigid motion and a non-rigid edit for one scheme."""
    control = make_control_mesh()
    # Box is not split into pieces: under mpiexec every rank has all of it, and a plain Fetch
    # would append the copies. Fetch one rank's output (in serial the rank is ignored).
    control_data = servermanager.Fetch(control, 0)
    checker.check(
        control_data.GetNumberOfPoints() == 8 and control_data.GetNumberOfPolys() == 6,
        "[%s] control mesh is 8 shared points and 6 quads (got %d points, %d polygons)"
        % (scheme, control_data.GetNumberOfPoints(), control_data.GetNumberOfPolys()),
    )
    diag = diagonal(control_data)

    sphere = Sphere(Radius=0.6, ThetaResolution=24, PhiResolution=24)
    sphere_data = servermanager.Fetch(sphere)
    input_points = get_points(sphere_data)

    surface = FFDControlSurface(Input=control, Scheme=scheme, Level=3)
    surface_data = servermanager.Fetch(surface)
    checker.check(
        surface_data.GetNumberOfPolys() > 0,
        "[%s] control surface has %d triangles" % (scheme, surface_data.GetNumberOfPolys()),
    )
    checker.check(
        surface_data.GetPointData().GetArray("Normals") is not None,
        "[%s] control surface has the point array Normals" % scheme,
    )
    checker.check(
        surface_data.GetFieldData().GetAbstractArray("FFDSignature") is not None,
        "[%s] control surface has the field data FFDSignature" % scheme,
    )

    bind = FFDBind(Input=sphere, Surface=surface)
    bind_data = servermanager.Fetch(bind)
    checker.check(bind.BindingMode == "Volume",
                  "[%s] FFD Bind's default Binding Mode is Volume (got %s)"
                  % (scheme, bind.BindingMode))
    nearest_data = servermanager.Fetch(FFDBind(Input=sphere, Surface=surface,
                                               BindingMode="Nearest"))
    for data, name, components in ((bind_data, "FFDVolumeRest", 3),
                                   (nearest_data, "FFDTriangle", 1),
                                   (nearest_data, "FFDBarycentric", 2),
                                   (nearest_data, "FFDLocal", 3)):
        array = data.GetPointData().GetArray(name)
        checker.check(
            array is not None
            and array.GetNumberOfComponents() == components
            and array.GetNumberOfTuples() == sphere_data.GetNumberOfPoints(),
            "[%s] bind output has %s with %d component(s) for every point (arrays: %s)"
            % (scheme, name, components, point_array_names(data)),
        )
    checker.check(
        bind_data.GetFieldData().GetAbstractArray("FFDSignature") is not None,
        "[%s] bind output has the field data FFDSignature" % scheme,
    )
    checker.check(
        max_distance(get_points(bind_data), input_points) == 0.0,
        "[%s] bind output points are the input points, unchanged" % scheme,
    )

    # Identity: the moved control mesh is the control mesh itself, through its own surface.
    same_surface = FFDControlSurface(Input=control, Scheme=scheme, Level=3)
    identity = FFDDeform(Input=bind, Surface=same_surface)
    identity_data = servermanager.Fetch(identity)
    error = max_distance(get_points(identity_data), input_points)
    checker.check(
        identity_data.GetNumberOfPoints() == len(input_points) and error <= 1e-9 * diag,
        "[%s] identity: unmoved control leaves the points (max error %.3g, %.3g of diagonal)"
        % (scheme, error, error / diag),
    )
    checker.check(
        identity_data.GetNumberOfPolys() == sphere_data.GetNumberOfPolys(),
        "[%s] deform output keeps the %d cells" % (scheme, sphere_data.GetNumberOfPolys()),
    )

    # Rigid motion: rotate and translate the control mesh with a Transform filter; the
    # object must follow by the same matrix.
    moved = Transform(Input=control)
    moved.Transform = "Transform"
    moved.Transform.Rotate = [25.0, -40.0, 60.0]
    moved.Transform.Translate = [0.7, -1.3, 2.1]
    moved_surface = FFDControlSurface(Input=moved, Scheme=scheme, Level=3)
    rigid = FFDDeform(Input=bind, Surface=moved_surface)
    rigid_data = servermanager.Fetch(rigid)
    matrix = moved.Transform.GetClientSideObject().GetMatrix()
    expected = apply_matrix(matrix, input_points)
    error = max_distance(get_points(rigid_data), expected)
    checker.check(
        rigid_data.GetNumberOfPoints() == len(input_points) and error <= 1e-7 * diag,
        "[%s] rigid motion: object follows the rotation and translation (max error %.3g, "
        "%.3g of diagonal)" % (scheme, error, error / diag),
    )

    # Non-rigid edit: lift the two top corners at x > 0. The object moves, and more near
    # the lifted corners than at the opposite side.
    edited = Calculator(Input=control)
    edited.CoordinateResults = 1
    edited.Function = "coords + 0.7*kHat*(coordsZ>0)*(coordsX>0)"
    edited_surface = FFDControlSurface(Input=edited, Scheme=scheme, Level=3)
    deform = FFDDeform(Input=bind, Surface=edited_surface)
    deform_data = servermanager.Fetch(deform)
    deformed = get_points(deform_data)
    near = [i for i, p in enumerate(input_points) if p[0] > 0.3 and p[2] > 0.3]
    far = [i for i, p in enumerate(input_points) if p[0] < -0.3 and p[2] < -0.3]
    lift_near = builtins.min(deformed[i][2] - input_points[i][2] for i in near)
    lift_far = builtins.max(builtins.abs(deformed[i][2] - input_points[i][2]) for i in far)
    checker.check(
        lift_near > 0.05 and lift_far < lift_near,
        "[%s] non-rigid edit: points near the lifted corners rise (min %.3g) more than "
        "the far side moves (max %.3g)" % (scheme, lift_near, lift_far),
    )

    # Changing the moved control mesh re-runs only its own surface and the deformation: the
    # bind filter does not execute again (its output keeps its modification time). The
    # filters' Python classes are not loaded in pvpython, so only vtkAlgorithm API is used.
    bind_output = bind.GetClientSideObject().GetOutputDataObject(0)
    bind_time = bind_output.GetMTime()
    deform_output = deform.GetClientSideObject().GetOutputDataObject(0)
    deform_time = deform_output.GetMTime()
    edited.Function = "coords + 0.4*kHat*(coordsZ>0)*(coordsX>0)"
    deform.UpdatePipeline()
    checker.check(
        bind.GetClientSideObject().GetOutputDataObject(0).GetMTime() == bind_time,
        "[%s] editing the moved control mesh does not re-bind the object" % scheme,
    )
    checker.check(
        deform.GetClientSideObject().GetOutputDataObject(0).GetMTime() > deform_time,
        "[%s] editing the moved control mesh re-runs the deformation" % scheme,
    )

    for proxy in (deform, edited_surface, edited, rigid, moved_surface, moved, identity,
                  same_surface, bind, surface, sphere, control):
        Delete(proxy)


WHOLE_SPHERE_SCRIPT = """
from vtkmodules.vtkFiltersSources import vtkSphereSource
sphere = vtkSphereSource()
sphere.SetRadius(1.5)
sphere.SetThetaResolution(8)
sphere.SetPhiResolution(6)
sphere.Update()
self.GetOutput().ShallowCopy(sphere.GetOutput())
"""


def check_distributed_control(checker):
    """A control mesh split across ranks must give the result of a whole one.

    Sphere is piece-aware: under `mpiexec pvbatch` each rank makes only its part. The same
    sphere made inside a ProgrammableSource is whole on every rank. Bind and Deform ask for
    the whole control surface on port 1, so the two pipelines must agree point for point.
    In one process both are whole and this is a plain consistency check.
    """
    results = []
    proxies = []
    split = Sphere(Radius=1.5, ThetaResolution=8, PhiResolution=6)
    whole = ProgrammableSource(Script=WHOLE_SPHERE_SCRIPT, OutputDataSetType="vtkPolyData")
    for control in (split, whole):
        obj = Sphere(Radius=0.8, ThetaResolution=16, PhiResolution=16)
        surface = FFDControlSurface(Input=control, Level=2)
        bind = FFDBind(Input=obj, Surface=surface)
        edited = Calculator(Input=control)
        edited.CoordinateResults = 1
        edited.Function = "coords + 0.8*iHat*(coordsX>0.5)"
        edited_surface = FFDControlSurface(Input=edited, Level=2)
        deform = FFDDeform(Input=bind, Surface=edited_surface)
        results.append(get_points(servermanager.Fetch(deform)))
        proxies.extend([deform, edited_surface, edited, bind, surface, obj, control])
    error = max_distance(results[0], results[1]) if len(results[0]) == len(results[1]) else -1
    checker.check(
        len(results[0]) > 0 and 0.0 <= error <= 1e-9 * 3.0 * math.sqrt(3.0),
        "a piece-aware (split under MPI) control mesh deforms like a whole one "
        "(max difference %.3g over %d points)" % (error, len(results[0])),
    )
    for proxy in proxies:
        Delete(proxy)


def smp_backend():
    """VTK's SMP backend in the server process (the same process in pvpython and pvbatch)."""
    from vtkmodules.vtkCommonCore import vtkSMPTools

    return vtkSMPTools.GetBackend()


def check_smp_backend_unchanged(checker, backend_before):
    other = Shrink(Input=Sphere())  # another VTK filter, after ours ran
    other.UpdatePipeline()
    checker.check(
        smp_backend() == backend_before,
        "VTK's SMP backend is still %r after our filters and another VTK filter ran (now %r)"
        % (backend_before, smp_backend()),
    )
    Delete(other)


def main():
    args = parse_arguments()
    checker = Checker()
    backend_before = smp_backend()
    try:
        LoadPlugin(args.plugin_file, ns=globals())
    except Exception as error:  # a missing or broken plugin is a failure, not a crash
        print("FAIL LoadPlugin(%r): %s" % (args.plugin_file, error))
        return 1
    print("ok   LoadPlugin(%r)" % args.plugin_file)

    check_proxies(checker)
    for scheme in ("Loop", "Catmull-Clark", "Doo-Sabin", "Modified Butterfly"):
        check_scheme(checker, scheme)
    check_distributed_control(checker)
    check_move(checker)
    check_smp_backend_unchanged(checker, backend_before)

    return checker.summary()


if __name__ == "__main__":
    # Exit only on failure: under `mpiexec pvbatch` an explicit sys.exit(0) on the root rank
    # skips the shutdown of the other ranks, which mpiexec then reports as a failure.
    status = main()
    if status:
        sys.exit(status)
