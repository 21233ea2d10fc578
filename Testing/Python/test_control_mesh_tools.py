# SPDX-License-Identifier: BSD-3-Clause
"""Control-mesh tools from Python: valid meshes by the check and pyvista, errors as exceptions."""

import doctest

import numpy as np
import pytest
import pyvista as pv

import subdivffd
from subdivffd import _check


def assert_valid(mesh, closed, euler):
    """The mesh is valid by check_control_mesh and, independently, by pyvista's edge counts."""
    report = subdivffd.check_control_mesh(mesh)
    assert report.ok, report.text
    assert report.closed == closed
    assert report.euler_characteristic == euler
    assert mesh.is_manifold == closed
    assert mesh.n_open_edges == report.n_boundary_edges
    edges = mesh.extract_feature_edges(
        boundary_edges=False, feature_edges=False, manifold_edges=False, non_manifold_edges=True
    )
    assert edges.n_cells == 0
    # pyvista's own count of distinct edges gives the same Euler characteristic.
    all_edges = mesh.extract_all_edges()
    assert mesh.n_points - all_edges.n_cells + mesh.n_cells == euler
    for scheme in ("loop", "catmull-clark"):
        surface = subdivffd.control_surface(mesh, scheme=scheme, level=2)
        assert surface.n_cells > 0
    return report


def test_check_doctests():
    result = doctest.testmod(_check, optionflags=doctest.ELLIPSIS)
    assert result.failed == 0 and result.attempted > 0


@pytest.mark.parametrize(
    "shape, segments, cells",
    [("box", (3, 2, 4), 52), ("sphere", (10, 5), 50), ("cylinder", (9, 3), 45)],
)
def test_primitive_fits_the_object(shape, segments, cells):
    obj = pv.Sphere(radius=2.0, center=(1.0, -2.0, 0.5))
    mesh = subdivffd.primitive_control_mesh(obj, shape, segments=segments, margin=0.1, axis="y")
    assert mesh.n_cells == cells
    assert_valid(mesh, closed=True, euler=2)
    low, high = np.array(obj.bounds[::2]), np.array(obj.bounds[1::2])
    grow = 0.1 * np.linalg.norm(high - low)
    np.testing.assert_allclose(mesh.bounds[::2], low - grow, atol=1e-12)
    np.testing.assert_allclose(mesh.bounds[1::2], high + grow, atol=1e-12)
    assert mesh.volume > 0


def test_revolution_sphere_ring_and_tube():
    t = np.linspace(0.0, np.pi, 7)
    ball = subdivffd.revolution_control_mesh(np.c_[np.sin(t), 0 * t, -np.cos(t)], sections=8)
    assert_valid(ball, closed=True, euler=2)
    np.testing.assert_allclose(ball.bounds, (-1, 1, -1, 1, -1, 1), atol=1e-12)
    u = np.linspace(0.0, 2 * np.pi, 7)[:-1]
    circle = pv.PolyData(
        np.c_[2 + 0.5 * np.cos(u), 0 * u, 0.5 * np.sin(u)], lines=[7, 0, 1, 2, 3, 4, 5, 0]
    )
    ring = subdivffd.revolution_control_mesh(circle, sections=12)
    assert_valid(ring, closed=True, euler=0)
    tube = subdivffd.revolution_control_mesh([[1, 0, 0], [1, 0, 1]], sections=6)
    report = assert_valid(tube, closed=False, euler=0)
    assert report.n_boundary_edges == 12


def test_sweep_capped_open_and_closed():
    t = np.linspace(0, 2 * np.pi, 9)[:-1]
    circle = np.c_[0.2 * np.cos(t), 0.2 * np.sin(t), 0 * t]
    s = np.linspace(0, np.pi, 12)
    arc = np.c_[np.sin(s), 0 * s, -np.cos(s)]
    handle, frames = subdivffd.sweep_control_mesh(circle, arc, frames=True)
    assert_valid(handle, closed=True, euler=2)
    tangent, normal = frames.point_data["Tangent"], frames.point_data["Normal"]
    np.testing.assert_allclose(np.einsum("ij,ij->i", tangent, normal), 0.0, atol=1e-12)
    # A path in the xz plane: the frame starts with its normal in that plane (the profile's
    # first axis, x, turned onto the path) and a rotation-minimizing frame keeps it there.
    binormal = frames.point_data["Binormal"]
    np.testing.assert_allclose(normal[:, 1], 0.0, atol=1e-12)
    np.testing.assert_allclose(np.abs(binormal[:, 1]), 1.0, atol=1e-12)
    tube = subdivffd.sweep_control_mesh(circle, arc, capping=False)
    assert_valid(tube, closed=False, euler=0)
    u = np.linspace(0, 2 * np.pi, 25)[:-1]
    loop = pv.PolyData(np.c_[2 * np.cos(u), 2 * np.sin(u), 0.3 * np.sin(3 * u)],
                       lines=[25, *range(24), 0])
    ring = subdivffd.sweep_control_mesh(circle, loop)
    assert_valid(ring, closed=True, euler=0)


def test_extrude_keeps_the_mesh_valid():
    sphere = subdivffd.primitive_control_mesh(shape="sphere", segments=(8, 4))
    arm = subdivffd.extrude_faces(sphere, [8, 9], distance=0.8, segments=3)
    assert_valid(arm, closed=True, euler=2)
    # Faces 8 and 9: a pole triangle and the quad below it, 5 border edges between them.
    assert arm.n_cells == sphere.n_cells + 5 * 3
    up = subdivffd.extrude_faces(sphere, [0, 1, 2], distance=0.5, direction=(0, 0, 2))
    assert_valid(up, closed=True, euler=2)
    assert up.bounds[5] == pytest.approx(1.5, abs=1e-12)


def test_report_lists_each_problem():
    fin = pv.PolyData(
        np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0, 1.0]]),
        faces=[3, 0, 1, 2, 3, 1, 0, 3, 3, 0, 1, 4],
    )
    report = subdivffd.check_control_mesh(fin)
    assert not report.ok
    assert report.non_manifold_edges == [(0, 1)]
    assert "non-manifold" in str(report)
    box = subdivffd.primitive_control_mesh()
    flipped = box.copy()
    faces = flipped.faces.reshape(-1, 5).copy()
    faces[3, 1:] = faces[3, 1:][::-1]
    flipped.faces = faces.ravel()
    assert subdivffd.check_control_mesh(flipped).inconsistent_faces == [3]
    points = [[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [1.0, 0, 0], [1.0, 1, 0]]
    unshared = pv.PolyData(points, faces=[3, 0, 1, 2, 3, 3, 4, 2])
    assert subdivffd.check_control_mesh(unshared).duplicate_points == [3]
    with pytest.raises(TypeError, match="control mesh"):
        subdivffd.check_control_mesh(pv.ImageData(dimensions=(2, 2, 2)))


@pytest.mark.parametrize(
    "call, words",
    [
        (lambda: subdivffd.primitive_control_mesh(segments=(0, 2, 2)), "box resolution"),
        (lambda: subdivffd.revolution_control_mesh([[1, 0, 0]]), "at least 2"),
        (lambda: subdivffd.revolution_control_mesh([[1, 0, 0], [1, 0, 1]], sections=0),
         "Resolution is 0"),
        (lambda: subdivffd.sweep_control_mesh(
            pv.lines_from_points([[0, 0, 0], [1, 0, 0], [1, 1, 0]]), [[0, 0, 0], [0, 0, 1]]),
         "open"),
        (lambda: subdivffd.sweep_control_mesh([[0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 0]],
                                              [[0, 0, 0], [0, 0, 1]]), "not planar"),
        (lambda: subdivffd.extrude_faces(subdivffd.primitive_control_mesh(), [99]),
         "face id 99 is out of range"),
        (lambda: subdivffd.revolution_control_mesh([[1, 0, 0], [np.nan, 0, 1]]), "non-finite"),
    ],
)
def test_bad_input_raises_with_the_filter_message(call, words, capfd):
    with pytest.raises(RuntimeError, match=words):
        call()
    assert "ERROR" not in capfd.readouterr().err


def test_frames_static_method_from_python():
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints

    s = np.linspace(0, 4 * np.pi, 200)
    points = vtkPoints()
    for x, y, z in np.c_[np.cos(s), np.sin(s), 0.3 * s]:
        points.InsertNextPoint(x, y, z)
    t, n, b = vtkDoubleArray(), vtkDoubleArray(), vtkDoubleArray()
    assert subdivffd.vtkFFDSweepControlMesh.ComputeRotationMinimizingFrames(
        points, False, (1.0, 0.0, 0.0), t, n, b
    )
    normals = np.array([n.GetTuple3(i) for i in range(n.GetNumberOfTuples())])
    assert normals.shape == (200, 3)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-12)
