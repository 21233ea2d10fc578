# SPDX-License-Identifier: BSD-3-Clause
"""Blended binding from Python: bind(..., binding="blended"), its arrays, files, the accessor."""

import numpy as np
import pytest
import pyvista as pv

import subdivffd

BLENDED_ARRAYS = ("FFDBlendTriangle", "FFDBlendBarycentric", "FFDBlendLocal", "FFDBlendWeight")
BLENDED_LIMIT_ARRAYS = ("FFDBlendLimitPatch", "FFDBlendLimitParameter", "FFDBlendLimitLocal",
                        "FFDBlendLimitWeight")


def sheared(control, amount=0.4):
    """Control points sheared: x moves with the square of z (a non-rigid edit)."""
    points = control.points.copy()
    points[:, 0] += amount * points[:, 2] ** 2
    return points


def test_blended_arrays_and_identity(box, sphere):
    binding = subdivffd.bind(sphere, box, scheme="catmull-clark", level=2, binding="blended",
                             max_anchors=6)
    bound = binding.bound
    for name, per_anchor in zip(BLENDED_ARRAYS, (1, 2, 3, 1)):
        assert bound.point_data[name].shape == (sphere.n_points, 6 * per_anchor)
    assert "FFDTriangle" not in bound.point_data
    weights = bound.point_data["FFDBlendWeight"]
    np.testing.assert_allclose(weights.sum(axis=1), 1.0, atol=1e-12)
    assert np.all(weights >= 0.0)
    same = binding.deform(box)
    assert np.abs(same.points - sphere.points).max() < 1e-9 * sphere.length
    for name in BLENDED_ARRAYS:
        assert name not in same.point_data


def test_blended_limit_anchors(box, sphere):
    """With limit=True the blended anchors are limit points: own arrays, stripped on deform."""
    binding = subdivffd.bind(sphere, box, scheme="catmull-clark", level=2, limit=True,
                             binding="blended", max_anchors=6)
    bound = binding.bound
    for name, per_anchor in zip(BLENDED_LIMIT_ARRAYS, (1, 2, 3, 1)):
        assert bound.point_data[name].shape == (sphere.n_points, 6 * per_anchor)
    assert "FFDBlendTriangle" not in bound.point_data
    np.testing.assert_allclose(bound.point_data["FFDBlendLimitWeight"].sum(axis=1), 1.0,
                               atol=1e-12)
    same = binding.deform(box)
    assert np.abs(same.points - sphere.points).max() < 1e-9 * sphere.length
    for name in BLENDED_LIMIT_ARRAYS:
        assert name not in same.point_data
    assert "FFDLimitSignature" not in same.field_data
    moved = binding.deform(sheared(box))
    assert np.abs(moved.points - sphere.points).max() > 1e-3 * sphere.length


def test_blended_rigid_motion(box, sphere):
    angle = np.radians(30.0)
    turn = np.array([[np.cos(angle), -np.sin(angle), 0.0], [np.sin(angle), np.cos(angle), 0.0],
                     [0.0, 0.0, 1.0]])
    moved = box.points @ turn.T + [1.0, -2.0, 0.5]
    result = subdivffd.bind(sphere, box, binding="blended").deform(moved)
    expected = sphere.points @ turn.T + [1.0, -2.0, 0.5]
    assert np.abs(result.points - expected).max() < 1e-7 * sphere.length


def test_blended_differs_from_nearest_and_saves(tmp_path, box, sphere):
    nearest = subdivffd.bind(sphere, box, binding="nearest")
    blended = subdivffd.bind(sphere, box, binding="blended")
    moved = sheared(box)
    assert np.abs(nearest.deform(moved).points - blended.deform(moved).points).max() > 1e-6
    path = tmp_path / "blended.vtp"
    blended.bound.save(path, binary=True)
    deform = subdivffd.vtkFFDDeform()
    deform.SetInputData(pv.read(path))
    surface = subdivffd.control_surface(pv.PolyData(moved, faces=box.faces))
    deform.SetSurfaceData(surface)
    deform.Update()
    np.testing.assert_array_equal(pv.wrap(deform.GetOutput()).points, blended.deform(moved).points)


def test_blended_through_the_accessor_and_refine(box, sphere):
    binding = sphere.ffd.bind(box, binding="blended", blend_width=1.0, max_anchors=4)
    assert binding.bind_filter.GetBlendWidth() == 1.0
    assert binding.bound.point_data["FFDBlendWeight"].shape[1] == 4
    finer = binding.refine(sheared(box))
    assert finer.bind_filter.GetBindingMode() == subdivffd.vtkFFDBind.BLENDED
    sphere.ffd.deform(box, sheared(box), binding="blended")
    assert sphere.ffd.binding.bind_filter.GetBindingMode() == subdivffd.vtkFFDBind.BLENDED
    sphere.ffd.deform(box, sheared(box))
    assert sphere.ffd.binding.bind_filter.GetBindingMode() == subdivffd.vtkFFDBind.VOLUME


@pytest.mark.parametrize(
    "keywords, words",
    [
        (dict(binding="smooth"), "unknown binding 'smooth'"),
        (dict(binding="blended", blend_width=-1.0), "blend_width must be between 0 and 100"),
        (dict(binding="blended", max_anchors=0), "max_anchors must be an integer from 1 to 64"),
        (dict(binding="blended", max_anchors=2.5), "max_anchors must be an integer from 1 to 64"),
    ],
)
def test_bad_blended_settings(box, sphere, keywords, words):
    with pytest.raises(ValueError, match=words):
        subdivffd.bind(sphere, box, **keywords)
