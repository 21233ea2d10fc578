# SPDX-License-Identifier: BSD-3-Clause
"""The Binding object: types and arrays passed through, binding arrays, caching, copies."""

import numpy as np
import pytest
import pyvista as pv
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkUnstructuredGrid

import subdivffd


def bent_points(control, amount=0.3):
    """Control points bent upwards as a quadratic function of x."""
    points = control.points.copy()
    points[:, 2] += amount * points[:, 0] ** 2
    return points


@pytest.mark.parametrize(
    "object_name, mesh_type",
    [
        ("sphere", pv.PolyData),
        ("point_cloud", pv.PolyData),
        ("hex_grid", pv.UnstructuredGrid),
        ("tet_grid", pv.UnstructuredGrid),
        ("structured_grid", pv.StructuredGrid),
        ("point_set", pv.PointSet),
    ],
)
def test_type_cells_and_arrays_are_preserved(request, box, object_name, mesh_type):
    obj = request.getfixturevalue(object_name)
    obj.point_data["label"] = np.arange(obj.n_points)
    deformed = subdivffd.bind(obj, box, scheme="catmull-clark", level=2).deform(bent_points(box))
    assert type(deformed) is mesh_type
    assert deformed.n_points == obj.n_points and deformed.n_cells == obj.n_cells
    if isinstance(obj, pv.UnstructuredGrid):
        np.testing.assert_array_equal(deformed.cells, obj.cells)
        np.testing.assert_array_equal(deformed.celltypes, obj.celltypes)
    elif isinstance(obj, pv.StructuredGrid):
        assert deformed.dimensions == obj.dimensions
    elif isinstance(obj, pv.PolyData):
        np.testing.assert_array_equal(deformed.faces, obj.faces)
        np.testing.assert_array_equal(deformed.verts, obj.verts)
    assert set(deformed.point_data.keys()) == set(obj.point_data.keys())
    assert set(deformed.cell_data.keys()) == set(obj.cell_data.keys())
    for name in obj.point_data.keys():
        np.testing.assert_array_equal(deformed.point_data[name], obj.point_data[name])
    for name in obj.cell_data.keys():
        np.testing.assert_array_equal(deformed.cell_data[name], obj.cell_data[name])
    assert deformed.points.dtype == np.float64
    assert np.max(np.abs(deformed.points - obj.points)) > 0.01


def test_the_default_binding_is_the_volume_one(box, sphere):
    binding = subdivffd.bind(sphere, box, scheme="loop", level=2)
    assert binding.bind_filter.GetBindingMode() == subdivffd.vtkFFDBind.VOLUME
    assert sphere.ffd.bind(box).bind_filter.GetBindingMode() == subdivffd.vtkFFDBind.VOLUME
    bound = binding.bound
    np.testing.assert_array_equal(bound.point_data["FFDVolumeRest"], sphere.points)
    assert "FFDTriangle" not in bound.point_data
    np.testing.assert_array_equal(bound.points, sphere.points)


def test_bound_object_carries_the_binding_arrays(box, sphere):
    binding = subdivffd.bind(sphere, box, scheme="loop", level=2, binding="nearest")
    bound = binding.bound
    assert type(bound) is pv.PolyData and bound.n_points == sphere.n_points
    triangles = bound.point_data["FFDTriangle"]
    assert np.issubdtype(triangles.dtype, np.integer)
    assert triangles.min() >= 0 and triangles.max() < binding.surface.n_cells
    assert bound.point_data["FFDBarycentric"].shape == (sphere.n_points, 2)
    assert bound.point_data["FFDLocal"].shape == (sphere.n_points, 3)
    assert "FFDSignature" in bound.field_data
    np.testing.assert_array_equal(bound.points, sphere.points)
    np.testing.assert_array_equal(bound.point_data["height"], sphere.point_data["height"])


@pytest.mark.parametrize("mode, limit, kind", [
    ("nearest", False, "Nearest"), ("nearest", True, "NearestLimit"),
    ("blended", False, "Blended"), ("blended", True, "BlendedLimit"),
    ("volume", False, "Volume"), ("volume", True, "Volume")])
def test_binding_arrays_are_the_kinds_of_the_cxx_table(box, sphere, mode, limit, kind):
    """The names the package strips and reads are vtkFFDBindingKind's, as vtkFFDBind writes."""
    kinds = subdivffd.vtkFFDBindingKind
    bound = subdivffd.bind(sphere, box, scheme="catmull-clark", level=2, limit=limit,
                           binding=mode, max_anchors=4).bound
    found = kinds.Find(bound)
    assert kinds.GetName(found) == kind
    expected = {kinds.GetArrayName(found, index) for index in range(kinds.GetNumberOfArrays(found))}
    written = set(bound.point_data.keys()) & set(subdivffd._ffd.BINDING_POINT_ARRAYS)
    assert written == expected
    assert len(subdivffd._ffd.BINDING_POINT_ARRAYS) == 15


def test_properties_and_repr(box, hex_grid):
    binding = subdivffd.bind(hex_grid, box, scheme="Catmull_Clark", level=2)
    assert binding.scheme == "catmull-clark"
    assert binding.level == 2 and binding.limit is False
    assert binding.control.n_points == box.n_points
    assert isinstance(binding.surface, pv.PolyData) and binding.surface.n_cells > box.n_cells
    assert "Normals" in binding.surface.point_data
    text = repr(binding)
    for expected in ("UnstructuredGrid", str(hex_grid.n_points), "56 points", "catmull-clark"):
        assert expected in text


def test_repeated_deform_neither_rebinds_nor_refines_again(box, sphere):
    binding = subdivffd.bind(sphere, box, scheme="catmull-clark", level=3)
    for amount in (0.1, 0.2, -0.3, 0.0):
        binding.deform(bent_points(box, amount))
    moved_mesh = box.copy()
    moved_mesh.points = bent_points(box, 0.4)
    binding.deform(moved_mesh)
    assert binding.bind_filter.GetNumberOfBindings() == 1
    assert binding.surface_filter.GetNumberOfTopologyBuilds() == 1


def test_results_are_independent_of_later_calls_and_of_inputs(box, sphere):
    binding = subdivffd.bind(sphere, box, scheme="loop", level=2)
    first = binding.deform(bent_points(box, 0.3))
    first_points = first.points.copy()
    binding.deform(bent_points(box, -0.5))
    np.testing.assert_array_equal(first.points, first_points)
    # Editing the inputs or the bound copy handed out leaves the binding as it was.
    diagonal = sphere.length
    sphere.points[:] += 10.0
    box.points[:] *= 3.0
    binding.bound.points[:] = 0.0
    again = binding.deform(bent_points(binding.control, 0.3))
    np.testing.assert_allclose(again.points, first_points, rtol=0, atol=1e-12 * diagonal)


def test_plain_vtk_and_numpy_inputs_give_pyvista_meshes(box, sphere, hex_grid):
    vtk_sphere = vtkPolyData()
    vtk_sphere.DeepCopy(sphere)
    vtk_box = vtkPolyData()
    vtk_box.DeepCopy(box)
    deformed = subdivffd.bind(vtk_sphere, vtk_box, level=2).deform(box.points)
    assert type(deformed) is pv.PolyData
    np.testing.assert_allclose(deformed.points, sphere.points, atol=1e-9 * sphere.length)

    vtk_grid = vtkUnstructuredGrid()
    vtk_grid.DeepCopy(hex_grid)
    assert type(subdivffd.bind(vtk_grid, box, level=2).deform(box.points)) is pv.UnstructuredGrid

    cloud = subdivffd.bind(np.asarray(sphere.points), box, level=2).deform(box.points)
    assert type(cloud) is pv.PolyData and cloud.n_points == sphere.n_points


def test_empty_object_gives_empty_result(box):
    deformed = subdivffd.bind(pv.PolyData(), box, level=2).deform(bent_points(box))
    assert type(deformed) is pv.PolyData and deformed.n_points == 0


def test_refined_control_mesh_keeps_polygons(box):
    finer = subdivffd.control_surface(box, scheme="catmull-clark", level=1, triangles=False)
    assert finer.n_cells == 4 * box.n_cells
    assert np.all(finer.faces.reshape(-1, 5)[:, 0] == 4)


@pytest.mark.parametrize(
    "alias, filter_name",
    [
        ("loop", "Loop"),
        ("LOOP", "Loop"),
        ("catmullclark", "CatmullClark"),
        ("catmull_clark", "CatmullClark"),
        ("Catmull-Clark", "CatmullClark"),
        ("doo-sabin", "DooSabin"),
        ("butterfly", "ModifiedButterfly"),
        ("modified_butterfly", "ModifiedButterfly"),
    ],
)
def test_scheme_names_are_accepted_and_forwarded(box, alias, filter_name):
    # The filter names its scheme in the surface signature.
    surface = subdivffd.control_surface(box, scheme=alias, level=1)
    assert filter_name in str(surface.field_data["FFDSignature"][0])
