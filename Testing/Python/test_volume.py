# SPDX-License-Identifier: BSD-3-Clause
"""The volume binding from Python: exactness, smoothness against vtkDeformPointSet in a loose
box, its settings and their bad values, and the names of its arrays."""

import numpy as np
import pytest
import pyvista as pv
from vtkmodules.vtkFiltersGeneral import vtkDeformPointSet

import subdivffd


def squeezed(control):
    """The box's top half pinched towards the z axis: a non-rigid edit of a loose cage."""
    points = control.points.copy()
    top = points[:, 2] > 0.0
    points[top, :2] *= 0.6
    return points


def largest_stretch(rest, deformed):
    """The largest ratio of deformed to rest edge length over the triangles' edges."""
    faces = rest.faces.reshape(-1, 4)[:, 1:]
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    before = np.linalg.norm(rest.points[edges[:, 0]] - rest.points[edges[:, 1]], axis=1)
    moved = np.asarray(deformed.points)
    after = np.linalg.norm(moved[edges[:, 0]] - moved[edges[:, 1]], axis=1)
    return float((after / before).max())


@pytest.mark.parametrize("scheme, limit", [("catmull-clark", True), ("loop", True),
                                           ("doo-sabin", False), ("modified-butterfly", False)])
def test_identity_and_rigid_motion_are_exact(box, sphere, scheme, limit):
    binding = subdivffd.bind(sphere, box, scheme=scheme, level=2, limit=limit, binding="volume")
    assert subdivffd.vtkFFDBindingKind.Find(binding.bound) == subdivffd.vtkFFDBindingKind.VOLUME
    diagonal = sphere.length
    same = binding.deform(box.points)
    assert np.abs(same.points - sphere.points).max() <= 1e-9 * diagonal
    angle = np.radians(40.0)
    rotation = np.array([[np.cos(angle), -np.sin(angle), 0.0],
                         [np.sin(angle), np.cos(angle), 0.0], [0.0, 0.0, 1.0]])
    shift = np.array([0.4, -1.5, 2.0])
    moved = binding.deform(box.points @ rotation.T + shift)
    expected = sphere.points @ rotation.T + shift
    assert np.abs(moved.points - expected).max() <= 1e-7 * diagonal


def test_smooth_as_mean_value_coordinates_in_a_loose_box(box, sphere):
    """vtkDeformPointSet is the independent reference: stretch within 10 % of its."""
    target = squeezed(box)
    volume = subdivffd.bind(sphere, box, scheme="catmull-clark", level=3, limit=True,
                            binding="volume").deform(target)
    nearest = subdivffd.bind(sphere, box, scheme="catmull-clark", level=3, limit=True,
                             binding="nearest").deform(target)
    triangles = box.triangulate()
    mvc = vtkDeformPointSet()
    mvc.SetInputData(sphere)
    mvc.SetControlMeshData(triangles)
    mvc.InitializeWeightsOn()
    mvc.Update()
    moved_triangles = triangles.copy()
    moved_triangles.points = target
    mvc.SetControlMeshData(moved_triangles)
    mvc.InitializeWeightsOff()
    mvc.Update()
    reference = largest_stretch(sphere, pv.wrap(mvc.GetOutput()))
    assert largest_stretch(sphere, volume) <= 1.1 * reference
    assert largest_stretch(sphere, nearest) > largest_stretch(sphere, volume)


def test_settings_reach_the_filter_and_bad_values_are_refused(box, sphere):
    binding = subdivffd.bind(sphere, box, scheme="catmull-clark", level=2, binding="volume",
                             volume_resolution=24, volume_band=2.0)
    assert binding.bind_filter.GetVolumeResolution() == 24
    assert binding.bind_filter.GetVolumeBand() == 2.0
    grid = binding.bound.field_data["FFDVolumeGrid"]
    assert max(grid[4:7]) == 24 + 4  # the longest side's nodes and two cells on either side
    for bad in ({"volume_resolution": 7}, {"volume_resolution": 40.5},
                {"volume_band": 0.1}, {"volume_band": 17}):
        with pytest.raises(ValueError, match="volume_"):
            subdivffd.bind(sphere, box, binding="volume", **bad)


def test_deformed_output_carries_no_volume_arrays(box, sphere):
    deformed = subdivffd.bind(sphere, box, scheme="catmull-clark", level=2,
                              binding="volume").deform(squeezed(box))
    assert not [name for name in deformed.field_data.keys() if name.startswith("FFDVolume")]
    assert "FFDVolumeRest" not in deformed.point_data
