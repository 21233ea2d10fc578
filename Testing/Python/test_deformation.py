# SPDX-License-Identifier: BSD-3-Clause
"""Properties of the deformation through the pyvista helpers: identity, rigid motion, locality."""

import numpy as np
import pytest

import subdivffd

SCHEME_LEVELS = [("loop", 2), ("loop", 3), ("catmull-clark", 2), ("catmull-clark", 3)]
OBJECTS = ["sphere", "point_cloud", "hex_grid", "tet_grid", "structured_grid", "point_set"]


def rotation_matrix(axis, angle):
    """Rotation by ``angle`` radians about ``axis`` (Rodrigues' formula)."""
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    cross = np.array(
        [[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]]
    )
    return np.eye(3) + np.sin(angle) * cross + (1.0 - np.cos(angle)) * cross @ cross


def max_distance(points_a, points_b):
    """Largest distance between corresponding points."""
    return np.max(np.linalg.norm(np.asarray(points_a) - np.asarray(points_b), axis=1))


@pytest.mark.parametrize("scheme, level", SCHEME_LEVELS)
@pytest.mark.parametrize("object_name", OBJECTS)
def test_unchanged_control_gives_identity(request, box, object_name, scheme, level):
    obj = request.getfixturevalue(object_name)
    binding = subdivffd.bind(obj, box, scheme=scheme, level=level)
    deformed = binding.deform(box.points)
    assert deformed.n_points == obj.n_points
    assert max_distance(deformed.points, obj.points) <= 1e-9 * obj.length


@pytest.mark.parametrize("scheme, level", SCHEME_LEVELS)
@pytest.mark.parametrize("object_name", OBJECTS)
def test_rigid_motion_of_control_moves_object_rigidly(request, box, object_name, scheme, level):
    obj = request.getfixturevalue(object_name)
    rotation = rotation_matrix([1.0, 2.0, 0.5], 0.7)
    translation = np.array([3.0, -1.5, 0.25])
    binding = subdivffd.bind(obj, box, scheme=scheme, level=level)
    deformed = binding.deform(box.points @ rotation.T + translation)
    expected = obj.points @ rotation.T + translation
    assert max_distance(deformed.points, expected) <= 1e-7 * obj.length


def test_moving_one_control_vertex_is_local(box, sphere):
    corner = np.argmin(np.linalg.norm(box.points - [1.0, 1.0, 1.0], axis=1))
    moved = box.points.copy()
    moved[corner] += [0.5, 0.5, 0.5]
    binding = subdivffd.bind(sphere, box, scheme="catmull-clark", level=3, binding="nearest")
    displacement = np.linalg.norm(binding.deform(moved).points - sphere.points, axis=1)
    # The corner's support ends two control faces away, at x = -1/3.
    far_side = sphere.points[:, 0] < -0.4
    near_corner = np.all(sphere.points > 0.3, axis=1)
    assert np.any(far_side) and np.any(near_corner)
    assert np.max(displacement[far_side]) <= 1e-12 * sphere.length
    assert np.min(displacement[near_corner]) > 1e-3


def test_deform_with_array_equals_deform_with_polydata(box, sphere):
    rng = np.random.default_rng(3)
    points = box.points + 0.15 * rng.standard_normal(box.points.shape)
    moved_mesh = box.copy()
    moved_mesh.points = points
    binding = subdivffd.bind(sphere, box, scheme="catmull-clark", level=3)
    from_array = binding.deform(points)
    from_mesh = binding.deform(moved_mesh)
    assert max_distance(from_array.points, from_mesh.points) <= 1e-12 * sphere.length
    assert max_distance(from_array.points, sphere.points) > 0.01


def test_control_surface_matches_rest_surface_of_binding(box, sphere):
    binding = subdivffd.bind(sphere, box, scheme="loop", level=2)
    surface = subdivffd.control_surface(box, scheme="loop", level=2)
    np.testing.assert_array_equal(surface.points, binding.surface.points)
    np.testing.assert_array_equal(surface.faces, binding.surface.faces)
    normals = surface.point_data["Normals"]
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-6)
    assert "FFDSignature" in surface.field_data
