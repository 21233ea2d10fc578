"""The example scripts run and write their pictures; a real scanned mesh (spot) deforms well."""

import re
import subprocess
import sys

import numpy as np
import pytest
import pyvista as pv

import subdivffd

PICTURES = ("bend_before.png", "bend_after.png", "bend_airplane.png")


def test_bend_airplane_example_writes_its_pictures(repo_root, tmp_path):
    script = repo_root / "Examples" / "bend_airplane.py"
    completed = subprocess.run(
        [sys.executable, str(script), "--output-dir", str(tmp_path), "--off-screen",
         "--level", "2"],
        cwd=repo_root, capture_output=True, text=True, timeout=300,
    )
    assert completed.returncode == 0, completed.stderr
    for figure in ("object:", "control mesh:", "bind:", "deform:"):
        assert figure in completed.stdout
    for name in PICTURES:
        picture = tmp_path / name
        assert picture.is_file(), f"{name} not written"
        image = pv.read(picture)
        assert image.dimensions[0] >= 800
        colors = image.point_data.active_scalars
        assert np.unique(colors.reshape(len(colors), -1), axis=0).shape[0] > 10, f"{name} is blank"


@pytest.fixture
def spot(repo_root):
    """The spot cow (Keenan Crane), from the shared data folder next to the checkout."""
    path = repo_root.parent / "shared" / "data" / "spot.obj"
    if not path.is_file():
        pytest.skip(f"{path} is absent: the spot test needs the shared data folder")
    return pv.read(path)


def test_spot_identity_rigid_motion_and_bend(spot):
    low, high = np.array(spot.bounds).reshape(3, 2).T
    padding = 0.1 * np.max(high - low)
    control = pv.Box(np.column_stack([low - padding, high + padding]).ravel(), level=2,
                     quads=True).clean()
    binding = subdivffd.bind(spot, control, scheme="catmull-clark", level=3)
    diagonal = spot.length

    rest = binding.deform(control.points)
    assert np.max(np.linalg.norm(rest.points - spot.points, axis=1)) <= 1e-9 * diagonal

    shift = np.array([0.3, -0.2, 1.1])
    shifted = binding.deform(control.points + shift)
    assert np.max(np.linalg.norm(shifted.points - spot.points - shift, axis=1)) <= 1e-7 * diagonal

    moved = control.points.copy()
    moved[:, 1] += 0.5 * moved[:, 0] ** 2
    bent = binding.deform(moved)
    assert np.all(np.isfinite(bent.points))
    np.testing.assert_array_equal(bent.faces, spot.faces)
    assert np.max(np.linalg.norm(bent.points - spot.points, axis=1)) > 0.05 * diagonal


COMPARED_SCHEMES = ("Doo-Sabin", "Loop", "Modified Butterfly", "Catmull-Clark", "Loop, limit",
                    "Catmull-Clark, limit")


def test_compare_schemes_example_writes_its_picture_and_table(repo_root, tmp_path):
    script = repo_root / "Examples" / "compare_schemes.py"
    completed = subprocess.run(
        [sys.executable, str(script), "--output-dir", str(tmp_path), "--off-screen",
         "--level", "2"],
        cwd=repo_root, capture_output=True, text=True, timeout=300,
    )
    assert completed.returncode == 0, completed.stderr
    picture = tmp_path / "compare_schemes.png"
    assert picture.is_file(), "compare_schemes.png not written"
    assert picture.stat().st_size > 10_000, "compare_schemes.png is nearly empty"
    # One row per scheme: label, surface triangles, bind ms, deform ms, max displacement, ...
    for label in COMPARED_SCHEMES:
        row = re.compile(rf"^{re.escape(label)}\s+\d+(\s+[0-9.]+){{4,}}\s*$", re.MULTILINE)
        assert row.search(completed.stdout), f"no table row for {label}:\n{completed.stdout}"


MULTIRESOLUTION_PICTURES = (
    "multires_0_rest.png", "multires_1_bend.png", "multires_2_refine.png",
    "multires_3_edit.png", "multires_influence.png", "multiresolution.png",
)


def test_multiresolution_example_writes_its_pictures_and_regions(repo_root, tmp_path):
    script = repo_root / "Examples" / "multiresolution.py"
    completed = subprocess.run(
        [sys.executable, str(script), "--output-dir", str(tmp_path), "--off-screen",
         "--level", "2"],
        cwd=repo_root, capture_output=True, text=True, timeout=300,
    )
    assert completed.returncode == 0, completed.stderr
    for figure in ("object:", "coarse control:", "1 bend:", "2 refine:", "3 edit:"):
        assert figure in completed.stdout
    regions = re.search(r"coarse control point \d+: (\d+) points.*refined control point \d+: "
                        r"(\d+) points", completed.stdout)
    assert regions, completed.stdout
    coarse, refined = map(int, regions.groups())
    assert 0 < refined < coarse
    moved = re.search(r"the object moved by ([0-9.e+-]+) of the diagonal", completed.stdout)
    assert moved and float(moved.group(1)) <= 1e-9
    for name in MULTIRESOLUTION_PICTURES:
        picture = tmp_path / name
        assert picture.is_file(), f"{name} not written"
        image = pv.read(picture)
        colors = image.point_data.active_scalars
        assert np.unique(colors.reshape(len(colors), -1), axis=0).shape[0] > 10, f"{name} is blank"
