# SPDX-License-Identifier: BSD-3-Clause
"""Shared fixtures of the pytest tests of the `subdivffd` package."""

from pathlib import Path

import numpy as np
import pytest
import pyvista as pv

# No window ever opens: the example and any plot render off screen (under xvfb-run in CTest).
pv.OFF_SCREEN = True

REPO_ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def repo_root():
    """The root of the SubdivisionFFD checkout."""
    return REPO_ROOT


@pytest.fixture
def box():
    """A closed quad control mesh around [-1, 1]^3: three faces per edge, shared vertices."""
    control = pv.Box((-1.0, 1.0, -1.0, 1.0, -1.0, 1.0), level=2, quads=True).clean()
    assert control.n_points == 56 and control.n_cells == 54
    assert control.is_manifold and control.n_open_edges == 0
    return control


@pytest.fixture
def sphere():
    """A triangulated sphere inside the box, with a point and a cell array to pass through."""
    mesh = pv.Sphere(radius=0.8, theta_resolution=24, phi_resolution=16)
    mesh.point_data["height"] = mesh.points[:, 2].copy()
    mesh.cell_data["cell_index"] = np.arange(mesh.n_cells)
    return mesh


@pytest.fixture
def point_cloud():
    """Random points filling a ball inside the box, as a vertex-only PolyData."""
    rng = np.random.default_rng(7)
    directions = rng.normal(size=(500, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    radii = 0.9 * rng.random(500) ** (1.0 / 3.0)
    return pv.PolyData(directions * radii[:, np.newaxis])


@pytest.fixture
def hex_grid():
    """A hexahedral UnstructuredGrid inside the box, with a point array."""
    image = pv.ImageData(dimensions=(6, 6, 6), spacing=(0.3, 0.3, 0.3), origin=(-0.75,) * 3)
    grid = image.cast_to_unstructured_grid()
    grid.point_data["distance"] = np.linalg.norm(grid.points, axis=1)
    return grid


@pytest.fixture
def tet_grid(sphere):
    """A tetrahedral UnstructuredGrid: the Delaunay tetrahedralization of the sphere."""
    grid = pv.PolyData(sphere.points).delaunay_3d()
    assert isinstance(grid, pv.UnstructuredGrid) and grid.n_cells > 0
    return grid


@pytest.fixture
def structured_grid():
    """A StructuredGrid inside the box."""
    image = pv.ImageData(dimensions=(4, 5, 6), spacing=(0.4, 0.3, 0.25), origin=(-0.6,) * 3)
    return image.cast_to_structured_grid()


@pytest.fixture
def point_set(point_cloud):
    """The point cloud as a cell-less pyvista.PointSet."""
    return pv.PointSet(point_cloud.points)
