# SPDX-License-Identifier: BSD-3-Clause
"""The ``ffd`` accessor registered on pyvista datasets."""

import importlib.metadata
import subprocess
import sys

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


FRESH_PROCESS = """
import sys
import pyvista
sphere = pyvista.Sphere()
assert "subdivffd" not in sys.modules, "subdivffd imported before mesh.ffd"
accessor = sphere.ffd
assert "subdivffd" in sys.modules, "mesh.ffd did not load subdivffd"
print(type(accessor).__module__, type(accessor).__name__)
box = pyvista.Box(level=1, quads=True).clean()
print(sphere.ffd.deform(box, box.points + [0.3, 0, 0], "catmull-clark", level=2).bounds[1])
"""


def test_accessor_is_found_through_the_entry_point_without_import():
    """A fresh ``import pyvista; pyvista.Sphere().ffd`` works: pyvista reads our entry point."""
    completed = subprocess.run([sys.executable, "-c", FRESH_PROCESS], capture_output=True,
                               text=True, timeout=120)
    assert completed.returncode == 0, completed.stderr
    lines = completed.stdout.split()
    assert lines[:2] == ["subdivffd._accessor", "FFDAccessor"], completed.stdout
    # The default sphere reaches x = 0.5 (to its tessellation); moving the box moves it along.
    assert abs(float(lines[2]) - 0.8) < 0.01, completed.stdout


def test_distribution_metadata_names_the_accessor_module():
    assert importlib.metadata.version("subdivffd") == subdivffd.__version__
    entry_points = importlib.metadata.entry_points(group="pyvista.accessors")
    ours = [entry for entry in entry_points if entry.name == "ffd"]
    assert len(ours) == 1 and ours[0].value == "subdivffd._accessor"
    assert ours[0].dist.name == "subdivffd"
