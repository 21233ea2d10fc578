# SPDX-License-Identifier: BSD-3-Clause
"""Every example has its CTest test; a real scanned mesh (spot) deforms well.

The examples themselves run in Testing/Examples (CTest tests Example.<script>).
"""

import re

import numpy as np
import pytest
import pyvista as pv

import subdivffd


def test_every_example_script_is_a_ctest_test(repo_root):
    """A new script in Examples/ without an Example.<script> test fails here, so none rots."""
    scripts = {path.stem for path in (repo_root / "Examples").glob("*.py")}
    listed = (repo_root / "Testing" / "Examples" / "CMakeLists.txt").read_text()
    tested = set(re.findall(r"^\s+(\w+)$", listed.split("set(_ffd_examples", 1)[1].split(")")[0],
                            re.MULTILINE))
    for names in re.findall(r"list\(APPEND _ffd_examples ([\w ]+)\)", listed):
        tested |= set(names.split())
    assert scripts, "no example scripts found"
    assert scripts <= tested, f"examples without a CTest test: {sorted(scripts - tested)}"
    checks = (repo_root / "Testing" / "Examples" / "test_examples.py").read_text()
    for script in scripts:
        assert f"def test_{script}(" in checks, f"no test_{script} in Testing/Examples"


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
