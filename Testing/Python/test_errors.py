# SPDX-License-Identifier: BSD-3-Clause
"""Bad input: clear Python exceptions naming the problem, and no VTK 'ERROR:' lines on stderr."""

import numpy as np
import pytest
import pyvista as pv

import subdivffd


@pytest.fixture
def binding(box, sphere):
    """The sphere bound to the quad box with Catmull-Clark, level 2."""
    return subdivffd.bind(sphere, box, scheme="catmull-clark", level=2)


def test_array_of_wrong_shape_names_the_expected_shape(binding, box):
    with pytest.raises(ValueError, match=r"\(56, 3\).*\(56, 2\)"):
        binding.deform(box.points[:, :2])
    with pytest.raises(ValueError, match=r"\(56, 3\)"):
        binding.deform(box.points.ravel())


def test_array_with_wrong_point_count_names_both_counts(binding, box):
    with pytest.raises(ValueError, match=r"55 .*56"):
        binding.deform(box.points[:-1])


def test_polydata_with_wrong_point_count_names_both_counts(binding):
    other = pv.Box(level=1, quads=True)
    with pytest.raises(ValueError, match=rf"{other.n_points} .*56"):
        binding.deform(other)


def test_unknown_scheme_lists_the_valid_ones(box, sphere):
    with pytest.raises(ValueError, match=r"'sqrt3'.*'loop'.*'catmull-clark'"):
        subdivffd.bind(sphere, box, scheme="sqrt3")
    with pytest.raises(ValueError, match="valid schemes"):
        subdivffd.control_surface(box, scheme="kobbelt")


def test_level_out_of_range(box, sphere):
    with pytest.raises(ValueError, match="level"):
        subdivffd.bind(sphere, box, level=11)
    with pytest.raises(ValueError, match="level"):
        subdivffd.control_surface(box, level=-1)


def test_objects_of_the_wrong_kind(box, sphere):
    image = pv.ImageData(dimensions=(3, 3, 3))
    with pytest.raises(TypeError, match="cast_to_unstructured_grid"):
        subdivffd.bind(image, box)
    with pytest.raises(TypeError, match="control mesh"):
        subdivffd.bind(sphere, image.cast_to_unstructured_grid())


def test_other_connectivity_is_refused_with_the_signatures(binding, box, capfd):
    triangulated = box.triangulate()
    assert triangulated.n_points == box.n_points
    bound_signature = str(binding.bound.field_data["FFDSignature"][0])
    other_signature = str(subdivffd.control_surface(
        triangulated, "catmull-clark", level=2).field_data["FFDSignature"][0])
    assert bound_signature != other_signature
    with pytest.raises(RuntimeError) as raised:
        binding.deform(triangulated)
    assert bound_signature in str(raised.value) and other_signature in str(raised.value)
    assert "ERROR" not in capfd.readouterr().err


def test_binding_still_works_after_an_error(binding, box, sphere):
    with pytest.raises(RuntimeError):
        binding.deform(box.triangulate())
    deformed = binding.deform(box.points)
    assert np.max(np.abs(deformed.points - sphere.points)) <= 1e-9 * sphere.length


def test_non_finite_control_points_raise_without_printing(binding, box, capfd):
    moved = box.points.copy()
    moved[5, 1] = np.nan
    with pytest.raises(RuntimeError, match="vtkFFDControlSurface"):
        binding.deform(moved)
    captured = capfd.readouterr()
    assert "ERROR" not in captured.err and "ERR|" not in captured.err


def test_non_manifold_control_mesh_is_refused(box, sphere, capfd):
    # A fourth face on an edge of a closed mesh: that edge is in three faces.
    extra = box.points.shape[0]
    points = np.vstack([box.points, [[0.0, 0.0, 3.0]]])
    first_face = box.faces[1:5]
    faces = np.hstack([box.faces, [3, first_face[0], first_face[1], extra]])
    with pytest.raises(RuntimeError, match="(?i)edge"):
        subdivffd.bind(sphere, pv.PolyData(points, faces), scheme="catmull-clark")
    assert "ERROR" not in capfd.readouterr().err


def test_non_finite_object_points_are_refused(box):
    cloud = pv.PolyData(np.array([[0.0, 0.0, 0.0], [np.inf, 0.0, 0.0]]))
    with pytest.raises(RuntimeError, match="vtkFFDBind"):
        subdivffd.bind(cloud, box, level=1)
