# SPDX-License-Identifier: BSD-3-Clause
"""The CGAL control-mesh tools from Python: vtkFFDAutoControlMesh and vtkFFDBooleanUnion.

pyvista meshes go in (they are VTK objects), the outputs wrap back into pyvista meshes, and a
control mesh made automatically drives a deformation through ``subdivffd.bind``. The helpers
``subdivffd.boolean_union`` and ``subdivffd.auto_control_mesh`` (and the accessor methods) give
the filters' outputs and raise their errors. Skipped in a build without the CGAL module.
"""

import numpy as np
import pytest
import pyvista as pv
from pyvista import examples

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkFiltersModeling import vtkSelectEnclosedPoints
from vtkmodules.util.vtkConstants import VTK_STRING

import subdivffd

pytest.importorskip("subdivffd.SubdivisionFFDControlMeshCGAL",
                    reason="the build has no SubdivisionFFD::ControlMeshCGAL module")


def auto_control(obj, target=200, **settings):
    control = subdivffd.vtkFFDAutoControlMesh()
    control.SetInputData(obj)
    control.SetTargetVertexCount(target)
    for name, value in settings.items():
        getattr(control, f"Set{name}")(value)
    control.Update()
    return pv.wrap(control.GetOutput()), control


def unite(first, second):
    union = subdivffd.vtkFFDBooleanUnion()
    union.SetInputData(0, first)
    union.SetSourceData(second)
    union.Update()
    return pv.wrap(union.GetOutput()), union


def euler_characteristic(mesh):
    return mesh.n_points - mesh.extract_all_edges().n_cells + mesh.n_cells


def assert_closed_control_mesh(mesh):
    assert mesh.n_cells > 0 and mesh.n_verts == 0 and mesh.n_lines == 0
    assert mesh.is_manifold and mesh.n_open_edges == 0
    assert mesh.volume > 0.0
    assert mesh.clean(tolerance=0.0).n_points == mesh.n_points  # points shared, all used


@pytest.fixture(scope="module")
def airplane():
    """pyvista's airplane: several open pieces (fuselage, wings, tail), 1335 points."""
    return examples.load_airplane()


def test_airplane_gets_a_closed_control_mesh_that_follows_it(airplane):
    control, filter_ = auto_control(airplane, target=150)
    assert_closed_control_mesh(control)
    assert 4 <= control.n_points <= 150
    regions = control.connectivity().point_data["RegionId"].max() + 1
    assert euler_characteristic(control) == 2 * regions
    distance = np.abs(airplane.compute_implicit_distance(control)["implicit_distance"]).max()
    assert distance < 0.06 * airplane.length
    assert filter_.GetObjectDistance() == pytest.approx(distance, rel=1e-4,
                                                        abs=1e-9 * airplane.length)


def test_airplane_deforms_through_its_automatic_control_mesh(airplane):
    control, _ = auto_control(airplane, target=150)
    binding = subdivffd.bind(airplane, control, scheme="loop", level=2)
    unchanged = binding.deform(control.points)
    assert np.abs(unchanged.points - airplane.points).max() < 1e-9 * airplane.length
    shift = np.array([10.0, -5.0, 2.5])
    moved = binding.deform(control.points + shift)
    assert np.abs(moved.points - airplane.points - shift).max() < 1e-9 * airplane.length


def test_point_cloud_with_single_component(point_cloud):
    control, filter_ = auto_control(point_cloud, target=60, SingleComponent=True)
    assert_closed_control_mesh(control)
    assert control.n_points <= 60
    assert euler_characteristic(control) == 2
    # The cloud fills a ball: its inner points are far from any surface, so what is checked
    # is that the mesh encloses every point and hugs the cloud's bounds.
    assert filter_.GetNumberOfPointsOutside() == 0
    selector = vtkSelectEnclosedPoints()
    selector.SetInputData(pv.PolyData(point_cloud.points))
    selector.SetSurfaceData(control)
    selector.CheckSurfaceOn()
    selector.Update()
    assert all(selector.IsInside(i) for i in range(point_cloud.n_points))
    np.testing.assert_allclose(control.bounds, point_cloud.bounds, atol=0.1 * point_cloud.length)


def test_union_of_overlapping_spheres_is_one_closed_mesh():
    first = pv.Sphere(radius=1.0, theta_resolution=20, phi_resolution=14).clean()
    second = pv.Sphere(radius=0.7, center=(0.9, 0.2, 0.0), theta_resolution=20,
                       phi_resolution=14).clean()
    union, filter_ = unite(first, second)
    assert_closed_control_mesh(union)
    assert euler_characteristic(union) == 2
    assert filter_.GetNumberOfIntersectionEdges() > 0
    # Inclusion-exclusion with pyvista's own (VTK) Boolean intersection would be circular;
    # the volume lies between the larger input and the sum of the inputs.
    assert max(first.volume, second.volume) < union.volume < first.volume + second.volume
    np.testing.assert_allclose(
        union.bounds, np.array(first.merge(second).bounds), atol=1e-12
    )
    surface = subdivffd.control_surface(union, "loop", level=2)
    assert surface.n_cells == 16 * union.n_cells


def run_collecting_errors(algorithm):
    """Update `algorithm` with observers on it and its executive; the error texts."""
    errors = []

    @calldata_type(VTK_STRING)
    def collect(_object, _event, text):
        errors.append(text)

    algorithm.AddObserver("ErrorEvent", collect)
    algorithm.GetExecutive().AddObserver("ErrorEvent", collect)
    algorithm.Update()
    return errors


def test_union_error_names_the_open_input():
    closed = pv.Box(level=1, quads=True).clean()
    opened = closed.remove_cells([0])
    union = subdivffd.vtkFFDBooleanUnion()
    union.SetInputData(0, closed)
    union.SetSourceData(opened)
    errors = run_collecting_errors(union)
    assert any("second input (port 1) is not closed" in text for text in errors)
    assert union.GetOutput().GetNumberOfPoints() == 0


def test_auto_control_mesh_refuses_a_target_below_four(airplane):
    control = subdivffd.vtkFFDAutoControlMesh()
    control.SetInputData(airplane)
    control.SetTargetVertexCount(3)
    errors = run_collecting_errors(control)
    assert any("TargetVertexCount is 3" in text for text in errors)
    assert control.GetOutput().GetNumberOfPoints() == 0


def overlapping_spheres():
    first = pv.Sphere(radius=1.0, theta_resolution=20, phi_resolution=14).clean()
    second = pv.Sphere(radius=0.7, center=(0.9, 0.2, 0.0), theta_resolution=20,
                       phi_resolution=14).clean()
    return first, second


@pytest.mark.parametrize("remove_slivers", [True, False])
def test_boolean_union_helper_gives_the_filters_output(remove_slivers):
    first, second = overlapping_spheres()
    union = subdivffd.vtkFFDBooleanUnion()
    union.SetInputData(0, first)
    union.SetSourceData(second)
    union.SetRemoveSlivers(remove_slivers)
    union.Update()
    helper = subdivffd.boolean_union(first, second, remove_slivers=remove_slivers)
    assert isinstance(helper, pv.PolyData)
    assert_closed_control_mesh(helper)
    np.testing.assert_array_equal(helper.points, pv.wrap(union.GetOutput()).points)
    np.testing.assert_array_equal(helper.faces, pv.wrap(union.GetOutput()).faces)
    # The helper's output is a copy: a later update of a filter does not change it.
    assert helper.GetPoints() is not union.GetOutput().GetPoints()


def test_boolean_union_slivers_option_changes_the_result():
    first, second = overlapping_spheres()
    clean = subdivffd.boolean_union(first, second)
    raw = subdivffd.boolean_union(first, second, remove_slivers=False)
    assert clean.n_points < raw.n_points
    assert clean.volume == pytest.approx(raw.volume, rel=1e-3)


def test_boolean_union_helper_raises_the_filters_error():
    closed = pv.Box(level=1, quads=True).clean()
    with pytest.raises(RuntimeError,
                       match=r"boolean_union failed: .*second input \(port 1\) is not closed"):
        subdivffd.boolean_union(closed, closed.remove_cells([0]))
    with pytest.raises(TypeError, match="control mesh must be a pyvista.PolyData"):
        subdivffd.boolean_union(closed, np.zeros((4, 3)))


def test_boolean_union_accessor_is_the_helper():
    first, second = overlapping_spheres()
    np.testing.assert_array_equal(first.ffd.boolean_union(second).points,
                                  subdivffd.boolean_union(first, second).points)


def test_auto_control_mesh_helper_gives_the_filters_output_and_report(airplane):
    control, filter_ = auto_control(airplane, target=120, RelativeAlpha=0.08, SingleComponent=True)
    helper, report = subdivffd.auto_control_mesh(airplane, target_vertices=120, alpha=0.08,
                                                 single_component=True, report=True)
    np.testing.assert_array_equal(helper.points, control.points)
    np.testing.assert_array_equal(helper.faces, control.faces)
    assert report == subdivffd.AutoControlMeshReport(
        alpha=filter_.GetAlphaUsed(), attempts=filter_.GetNumberOfAttempts(),
        wrap_vertices=filter_.GetWrapVertexCount(), object_distance=filter_.GetObjectDistance(),
        points_outside=filter_.GetNumberOfPointsOutside())
    assert report.alpha >= 0.08 * airplane.length * (1 - 1e-12)
    assert report.attempts >= 1 and report.wrap_vertices >= helper.n_points
    assert helper.connectivity().point_data["RegionId"].max() == 0


def test_auto_control_mesh_accessor_is_the_helper(point_cloud):
    helper = subdivffd.auto_control_mesh(point_cloud, target_vertices=60, single_component=True)
    accessor = point_cloud.ffd.auto_control_mesh(target_vertices=60, single_component=True)
    np.testing.assert_array_equal(accessor.points, helper.points)
    assert_closed_control_mesh(helper)


def test_auto_control_mesh_helper_refuses_bad_settings(airplane):
    with pytest.raises(ValueError, match="alpha must be between 0.001 and 10"):
        subdivffd.auto_control_mesh(airplane, alpha=0.0)
    with pytest.raises(ValueError, match="attempts must be between 1 and 10"):
        subdivffd.auto_control_mesh(airplane, attempts=0)
    with pytest.raises(RuntimeError, match="auto_control_mesh failed: .*TargetVertexCount is 3"):
        subdivffd.auto_control_mesh(airplane, target_vertices=3)
