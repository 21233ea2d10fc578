"""The ``ffd`` accessor registered on pyvista datasets."""

import numpy as np

import subdivffd


def test_accessor_deform_equals_binding_deform(box, hex_grid):
    moved = box.points * [1.0, 1.3, 0.8]
    expected = subdivffd.bind(hex_grid, box, "catmull-clark", level=2).deform(moved)
    deformed = hex_grid.ffd.deform(box, moved, scheme="catmull-clark", level=2)
    assert type(deformed) is type(expected)
    np.testing.assert_array_equal(deformed.points, expected.points)


def test_accessor_binds_once_while_mesh_and_control_are_unchanged(box, sphere):
    for step in range(4):
        sphere.ffd.deform(box, box.points * (1.0 + 0.05 * step), "catmull-clark", level=2)
    binding = sphere.ffd.binding
    assert binding.bind_filter.GetNumberOfBindings() == 1
    assert binding.surface_filter.GetNumberOfTopologyBuilds() == 1

    box.points[:] *= 1.2  # a modified rest control mesh means a new binding
    sphere.ffd.deform(box, box.points, "catmull-clark", level=2)
    assert sphere.ffd.binding is not binding
    sphere.ffd.deform(box, box.points, "loop", level=2)  # so do other settings
    assert sphere.ffd.binding.scheme == "loop"


def test_accessor_bind_and_control_surface(box, sphere):
    binding = sphere.ffd.bind(box, "loop", level=2)
    assert isinstance(binding, subdivffd.Binding) and binding.level == 2
    surface = box.ffd.control_surface("loop", level=2)
    np.testing.assert_array_equal(surface.points, binding.surface.points)
