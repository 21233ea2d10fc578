# SPDX-License-Identifier: BSD-3-Clause
"""The README's quick starts work as printed: each code block runs and gives what it says."""

import os
import re
import shutil
import subprocess
import sys

import pytest


def readme_block(repo_root, section, language="python", index=0):
    """The ``index``-th ``language`` code block under the README heading ``section``."""
    text = (repo_root / "README.md").read_text()
    start = text.index(f"\n### {section}\n")
    end = text.find("\n## ", start + 1)
    blocks = re.findall(rf"```{language}\n(.*?)```", text[start:end], re.S)
    assert len(blocks) > index, f"no {language} block {index} under {section!r}"
    return blocks[index]


def run_block(code, cwd, command=(sys.executable,)):
    script = cwd / "quick_start.py"
    script.write_text(code)
    environment = dict(os.environ, PYVISTA_OFF_SCREEN="true")
    completed = subprocess.run([*command, str(script)], cwd=cwd, capture_output=True, text=True,
                               timeout=300, env=environment)
    assert completed.returncode == 0, completed.stdout + completed.stderr
    return completed.stdout


def test_pyvista_quick_start(repo_root, tmp_path):
    output = run_block(readme_block(repo_root, "pyvista"), tmp_path)
    x_min, x_max = map(float, output.split())
    assert abs(x_min + 0.663) < 0.001 and abs(x_max - 0.678) < 0.001, output
    assert (tmp_path / "deformed.png").stat().st_size > 10_000


def test_pyvista_accessor_quick_start(repo_root, tmp_path):
    code = readme_block(repo_root, "pyvista", index=1) + "print(taller.bounds.z_max)\n"
    assert abs(float(run_block(code, tmp_path)) - 1.0) < 0.01


def test_vtk_python_quick_start(repo_root, tmp_path):
    output = run_block(readme_block(repo_root, "VTK from Python"), tmp_path)
    x_min, x_max = map(float, output.strip().strip("()").split(","))
    assert abs(x_min + 0.813) < 0.001 and abs(x_max - 0.813) < 0.001, output


def test_pvpython_quick_start(repo_root, tmp_path):
    pvpython = shutil.which("pvpython")
    if pvpython is None:
        pytest.fail("pvpython not found: Scripts/setup.sh installs Debian's paraview")
    (tmp_path / "build").symlink_to(repo_root / "build")  # the block loads build/lib/...
    run_block(readme_block(repo_root, "pvpython and pvbatch"), tmp_path, command=(pvpython,))
    assert (tmp_path / "deformed.vtp").stat().st_size > 100_000
    assert (tmp_path / "deformed.png").stat().st_size > 5_000
