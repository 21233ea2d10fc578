# SPDX-License-Identifier: BSD-3-Clause
"""Local updates through pyvista: a drag places only the points it moves, with a full update's
bits, and Documentation/local_updates.md's example prints what it says."""

import re
import subprocess
import sys

import numpy as np
import pyvista as pv

import subdivffd


def documentation_block(repo_root):
    text = (repo_root / "Documentation" / "local_updates.md").read_text()
    return re.findall(r"```python\n(.*?)```", text, re.S)[0]


def test_documentation_example(repo_root, tmp_path):
    script = tmp_path / "local_updates.py"
    script.write_text(documentation_block(repo_root))
    completed = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                               timeout=300)
    assert completed.returncode == 0, completed.stderr
    placed, points, updated = map(int, re.search(
        r"(\d+) of (\d+) points placed, (\d+) surface vertices updated", completed.stdout).groups())
    assert 0 < placed < points and updated > 0, completed.stdout


def test_drags_equal_a_fresh_binding_bitwise(box):
    sphere = pv.Sphere(radius=0.7, theta_resolution=60, phi_resolution=60)
    binding = subdivffd.bind(sphere, box, "loop", level=2, binding="nearest")
    moved = box.points.copy()
    binding.deform(moved)
    rng = np.random.default_rng(3)
    placed = []
    for _ in range(6):
        moved[rng.integers(box.n_points)] += rng.uniform(-0.2, 0.2, 3)
        dragged = binding.deform(moved)
        placed.append(binding.deform_filter.GetNumberOfPlacedPoints())
        fresh = subdivffd.bind(sphere, box, "loop", level=2, binding="nearest").deform(moved)
        assert np.array_equal(dragged.points.view(np.uint64), fresh.points.view(np.uint64))
    assert 0 < min(placed) and max(placed) < sphere.n_points, placed
