# SPDX-License-Identifier: BSD-3-Clause
"""Multiresolution editing (Binding.refine, refine_control) and influence regions (FFDInfluence)."""

import numpy as np
import pytest
import pyvista as pv
from scipy.spatial import cKDTree

import subdivffd

REFINED_SCHEMES = ("loop", "catmull-clark", "doo-sabin")


@pytest.fixture
def fine_sphere():
    """A sphere finer than the refined control mesh, so that local edits are resolved."""
    return pv.Sphere(radius=0.8, theta_resolution=48, phi_resolution=32)


def bend(points):
    """A smooth, non-rigid edit of control points: z rises with x squared."""
    moved = np.array(points, dtype=float)
    moved[:, 2] += 0.2 * moved[:, 0] ** 2
    return moved


def top_front_point(points):
    """The id of the highest control point (ties broken towards +x)."""
    return int(np.argmax(points[:, 2] + 0.01 * points[:, 0] + 0.001 * points[:, 1]))


def vertex_weights(surface, point_id):
    """The subdivision weight of control point ``point_id`` in every surface vertex."""
    field = surface.field_data
    offsets = np.asarray(field["FFDStencilOffsets"])
    indices = np.asarray(field["FFDStencilIndices"])
    weights = np.asarray(field["FFDStencilWeights"])
    rows = np.repeat(np.arange(surface.n_points), np.diff(offsets))
    chosen = indices == point_id
    return np.bincount(rows[chosen], weights[chosen], minlength=surface.n_points)


@pytest.mark.parametrize("scheme", REFINED_SCHEMES)
def test_refine_then_identity_gives_the_deformed_object(scheme, box, fine_sphere):
    binding = subdivffd.bind(fine_sphere, box, scheme, level=3, binding="nearest")
    bent = binding.deform(bend(box.points))
    refined = binding.refine()  # refines the last deform's control mesh

    assert refined.scheme == scheme and refined.level == 2
    expected_control = subdivffd.refine_control(binding.moved_control, scheme)
    np.testing.assert_array_equal(refined.control.points, expected_control.points)
    assert refined.control.n_points > 3 * box.n_points

    same = refined.deform(refined.control)
    diagonal = bent.length
    assert np.max(np.linalg.norm(same.points - bent.points, axis=1)) <= 1e-9 * diagonal
    np.testing.assert_array_equal(same.faces, fine_sphere.faces)


@pytest.mark.parametrize("scheme", REFINED_SCHEMES + ("modified-butterfly",))
def test_refined_surface_one_level_lower_is_the_coarse_surface(scheme, box):
    """The reason for level - 1: the same vertices, normals and triangles (in another order)."""
    moved = box.copy()
    moved.points = bend(box.points)
    coarse = subdivffd.control_surface(moved, scheme, level=3)
    fine = subdivffd.control_surface(subdivffd.refine_control(moved, scheme), scheme, level=2)
    assert fine.n_points == coarse.n_points and fine.n_cells == coarse.n_cells
    distance, match = cKDTree(coarse.points).query(fine.points)
    assert distance.max() <= 1e-12 * coarse.length
    assert len(set(match)) == coarse.n_points
    assert np.abs(coarse["Normals"][match] - fine["Normals"]).max() <= 1e-12
    as_sets = {tuple(sorted(match[t])) for t in fine.regular_faces}
    assert as_sets == {tuple(sorted(t)) for t in coarse.regular_faces}


def test_refine_with_a_moved_control_and_before_any_deform(box, sphere):
    binding = subdivffd.bind(sphere, box, "catmull-clark", level=2, binding="nearest")
    untouched = binding.refine()
    np.testing.assert_array_equal(untouched.bound.points, sphere.points)
    assert untouched.level == 1
    np.testing.assert_array_equal(
        untouched.control.points, subdivffd.refine_control(box, "catmull-clark").points
    )
    # Level 1 refines to level 1, not 0 (the piecewise-flat refined control mesh).
    assert untouched.refine().level == 1

    moved = bend(box.points)
    refined = binding.refine(moved)
    np.testing.assert_array_equal(binding.moved_control.points, moved)
    np.testing.assert_allclose(refined.bound.points, binding.deform(moved).points, rtol=0,
                               atol=1e-12)
    # The other arrays of the object pass through, the binding arrays are new.
    assert "height" in refined.bound.point_data
    assert refined.bound.field_data["FFDSignature"][0] != binding.bound.field_data[
        "FFDSignature"][0]


def test_refine_twice(box, fine_sphere):
    binding = subdivffd.bind(fine_sphere, box, "loop", level=3, binding="nearest")
    bent = binding.deform(bend(box.points))
    twice = binding.refine().refine()
    assert twice.level == 1
    same = twice.deform(twice.control)
    assert np.max(np.linalg.norm(same.points - bent.points, axis=1)) <= 1e-9 * bent.length


@pytest.mark.parametrize("scheme", REFINED_SCHEMES)
def test_local_edit_of_a_refined_control_point(scheme, box, fine_sphere):
    binding = subdivffd.bind(fine_sphere, box, scheme, level=3, binding="nearest")
    binding.deform(bend(box.points))
    refined = binding.refine()
    same = refined.deform(refined.control)
    k = top_front_point(refined.control.points)
    influence = refined.influence(k)["FFDInfluence"]

    moved = refined.control.points.copy()
    moved[k, 2] += 0.15
    edited = refined.deform(moved)
    motion = np.linalg.norm(edited.points - same.points, axis=1)
    changed = np.any(edited.points != same.points, axis=1)

    # Points whose anchor depends on k move; the motion is local.
    assert changed[influence > 0].all()
    assert changed.sum() < 0.1 * fine_sphere.n_points
    # A point with zero influence can still turn with the normals at its anchor triangle's
    # corners, averaged over their one-ring: a point moves only if some triangle touching a
    # corner of its anchor triangle has a corner that depends on k. The rest do not move, to
    # the bit.
    surface = refined.surface
    triangles = surface.regular_faces
    touched_triangle = (vertex_weights(surface, k)[triangles] != 0).any(axis=1)
    touched_vertex = np.zeros(surface.n_points, dtype=bool)
    touched_vertex[triangles[touched_triangle].ravel()] = True
    anchors = triangles[refined.bound["FFDTriangle"]]
    may_move = touched_vertex[anchors].any(axis=1)
    assert not changed[~may_move].any()
    assert (~may_move).sum() > 0.8 * fine_sphere.n_points
    # Zero-influence points that move (the normals' ring) move much less than the region.
    assert motion[(influence == 0)].max() < motion.max()


@pytest.mark.parametrize("scheme", ("catmull-clark", "loop"))
def test_refined_region_is_smaller_than_the_coarse_one(scheme, box, fine_sphere):
    binding = subdivffd.bind(fine_sphere, box, scheme, level=3, binding="nearest")
    refined = binding.refine()
    coarse_region = binding.influence(top_front_point(box.points))["FFDInfluence"] > 0
    fine_region = refined.influence(top_front_point(refined.control.points))["FFDInfluence"] > 0
    assert 0 < fine_region.sum() < coarse_region.sum()


def test_influence_array_from_bind(box, sphere):
    k = top_front_point(box.points)
    binding = subdivffd.bind(sphere, box, "catmull-clark", level=2, influence=k, binding="nearest")
    weights = binding.bound["FFDInfluence"]
    assert weights.shape == (sphere.n_points,) and weights.dtype == np.float64
    assert weights.min() >= 0.0 and 0.0 < weights.max() <= 1.0
    # Zero far from the control point (its support is two faces wide), positive near it.
    far = np.linalg.norm(sphere.points - box.points[k], axis=1) > 2.0
    assert far.sum() > sphere.n_points // 10
    assert np.all(weights[far] == 0.0)
    assert weights[np.argmax(sphere.points[:, 2])] > 0.0
    # The other binding arrays are there, and deform still works.
    for name in ("FFDTriangle", "FFDBarycentric", "FFDLocal"):
        assert name in binding.bound.point_data
    binding.deform(box)
    # The accessor takes it too.
    assert "FFDInfluence" in sphere.ffd.bind(box, "catmull-clark", 2, influence=k).bound.point_data


@pytest.mark.parametrize("scheme", ("catmull-clark", "doo-sabin", "modified-butterfly"))
def test_influence_method_matches_the_filter(scheme, box, sphere):
    binding = subdivffd.bind(sphere, box, scheme, level=2, binding="nearest")
    for k in (0, top_front_point(box.points), box.n_points - 1):
        colored = binding.influence(k)
        from_filter = subdivffd.bind(sphere, box, scheme, level=2, influence=k,
                                     binding="nearest").bound
        np.testing.assert_allclose(colored["FFDInfluence"], from_filter["FFDInfluence"],
                                   rtol=0, atol=1e-14)
        np.testing.assert_array_equal(colored.points, sphere.points)
        assert "FFDTriangle" not in colored.point_data
        assert "height" in colored.point_data


def test_influences_of_all_control_points_sum_to_one(box, sphere):
    binding = subdivffd.bind(sphere, box, "catmull-clark", level=2, binding="nearest")
    total = sum(binding.influence(k)["FFDInfluence"] for k in range(box.n_points))
    np.testing.assert_allclose(total, 1.0, rtol=0, atol=1e-12)


def test_influence_id_out_of_range_names_the_counts(box, sphere):
    with pytest.raises(ValueError, match=r"control point 56 .*56 points.*0 to 55"):
        subdivffd.bind(sphere, box, "catmull-clark", level=2, influence=56)
    binding = subdivffd.bind(sphere, box, "catmull-clark", level=2, binding="nearest")
    with pytest.raises(ValueError, match=r"control point -1 .*56 points"):
        binding.influence(-1)
    with pytest.raises(ValueError, match=r"control point 1000 .*56 points"):
        binding.influence(1000)
    with pytest.raises(TypeError, match="integer"):
        binding.influence(1.5)


def test_filter_reports_an_influence_id_out_of_range(box, sphere):
    """vtkFFDBind itself names both numbers, and its output is empty."""
    from subdivffd._vtk import _run

    surface = subdivffd.control_surface(box, "catmull-clark", level=2)
    bind_filter = subdivffd.vtkFFDBind()
    bind_filter.SetInputData(sphere)
    bind_filter.SetSurfaceData(surface)
    bind_filter.SetInfluenceControlPoint(56)
    with pytest.raises(RuntimeError, match=r"InfluenceControlPoint is 56 .*56 points"):
        _run(bind_filter, "binding the object")
    assert bind_filter.GetOutput().GetNumberOfPoints() == 0
    assert bind_filter.GetInfluenceControlPoint() == 56
    bind_filter.SetInfluenceControlPoint(-5)
    assert bind_filter.GetInfluenceControlPoint() == -1


def test_refine_control_accessor_and_errors(box):
    finer = box.ffd.refine_control("catmull-clark")
    assert finer.n_points == 218 and finer.n_cells == 216
    assert finer.is_manifold and finer.n_open_edges == 0
    with pytest.raises(ValueError, match="valid schemes"):
        subdivffd.refine_control(box, "sqrt3")
