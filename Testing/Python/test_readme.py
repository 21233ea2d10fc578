# SPDX-License-Identifier: BSD-3-Clause
"""The README and the manual in Documentation/ work as printed: every code block runs here.

Each test runs blocks of one page as a user would (a script in a scratch folder, the venv's
Python, pvpython, or a C++ project built against an installed copy of the build) and checks
what they print or write. ``test_every_code_block_is_run`` holds the list below against the
pages, so a block added to a page without a test fails.
"""

import os
import re
import shutil
import subprocess
import sys

import pytest

#: Every fenced block with a language, as (page, index among that page's blocks): the test
#: that runs it, or why none does.
RUN_BY = {
    ("README.md", 0): ".ci/run (Scripts/run-tests.sh; run-example.sh runs Example.bend_airplane)",
    ("README.md", 1): "test_readme_pyvista",
    ("README.md", 2): "test_readme_vtk_python",
    ("README.md", 3): "test_readme_pvpython",
    ("README.md", 4): "test_readme_cxx_lines_are_the_manuals_program",
    ("Documentation/pyvista.md", 0): "test_pyvista_quick_start",
    ("Documentation/pyvista.md", 1): "test_pyvista_accessor",
    ("Documentation/pyvista.md", 2): "Python.pytest.test_readme_cgal",
    ("Documentation/pyvista.md", 3): "Python.pytest.test_readme_cgal",
    ("Documentation/pyvista.md", 4): "test_pyvista_multiresolution",
    ("Documentation/vtk-python.md", 0): "test_vtk_python_pipeline",
    ("Documentation/vtk-python.md", 1): "test_vtk_python_save_and_read_back",
    ("Documentation/vtk-python.md", 2): "test_vtk_python_control_meshes",
    ("Documentation/pvpython.md", 0): "test_pvpython_pipeline",
    ("Documentation/cxx.md", 0): "test_cxx_installed_build",
    ("Documentation/cxx.md", 1): "test_cxx_installed_build",
    ("Documentation/cxx.md", 2): "test_cxx_installed_build",
    ("Documentation/install.md", 0): "ParaView.Install (TestPVFFDInstall.py installs the build)",
    ("Documentation/install.md", 1): "Scripts/test-pip-install.sh in .ci/run, Python.PipInstalled",
    ("Documentation/adaptive-refine.md", 0): "Python.pytest.test_adaptive_refine",
    ("Documentation/adaptive-refine.md", 1): "the calls of Cxx.TestFFDAdaptiveRefine",
    ("Documentation/local_updates.md", 0): "Python.pytest.test_local_updates",
    ("Documentation/app.md", 0): "App.BrowserDrag and App.BrowserFiles start the app so; "
                                 "Testing/App/app_latency.py printed the page's figures",
    ("Documentation/app.md", 1): "App.Notebook (Examples/edit_in_notebook.ipynb: these calls)",
}

FENCE = re.compile(r"^```(\w+)\n(.*?)^```$", re.S | re.M)


def code_blocks(repo_root, page, language=None):
    """The fenced blocks with a language of ``page``, as (language, code), in order."""
    blocks = FENCE.findall((repo_root / page).read_text())
    return [code for lang, code in blocks if language in (None, lang)]


def block(repo_root, page, index):
    return code_blocks(repo_root, page)[index]


def run_script(code, cwd, command=(sys.executable,)):
    """Run ``code`` as a script in ``cwd`` with ``command``; fail with its output if it fails."""
    script = cwd / "block.py"
    script.write_text(code)
    environment = dict(os.environ, PYVISTA_OFF_SCREEN="true")
    completed = subprocess.run([*command, str(script)], cwd=cwd, capture_output=True, text=True,
                               timeout=300, env=environment)
    assert completed.returncode == 0, completed.stdout + completed.stderr
    return completed.stdout


def pvpython():
    path = shutil.which("pvpython")
    if path is None:
        pytest.fail("pvpython not found: Scripts/setup.sh installs Debian's paraview")
    return path


def test_every_code_block_is_run(repo_root):
    pages = ["README.md", *sorted(
        str(path.relative_to(repo_root)) for path in (repo_root / "Documentation").glob("*.md"))]
    found = {(page, index) for page in pages for index in range(len(code_blocks(repo_root, page)))}
    assert found == set(RUN_BY), (
        f"blocks without a test: {sorted(found - set(RUN_BY))}; "
        f"tests of blocks that are gone: {sorted(set(RUN_BY) - found)}")
    tests = {name for name in globals() if name.startswith("test_")}
    assert {name for name in RUN_BY.values() if name.startswith("test_")} <= tests


def test_readme_quick_start_commands_are_the_ones_ci_runs(repo_root):
    commands = [line.split("#")[0].strip()
                for line in block(repo_root, "README.md", 0).splitlines()]
    assert commands == ["bash Scripts/run-example.sh", "bash Scripts/run-tests.sh"]
    assert "bash Scripts/run-tests.sh" in (repo_root / ".ci" / "run").read_text()
    assert "Examples/bend_airplane.py" in (repo_root / "Scripts" / "run-example.sh").read_text()


def test_readme_pyvista(repo_root, tmp_path):
    assert float(run_script(block(repo_root, "README.md", 1), tmp_path)) == 0.77


def test_readme_vtk_python(repo_root, tmp_path):
    assert run_script(block(repo_root, "README.md", 2), tmp_path).strip() == "1"


def test_readme_pvpython(repo_root, tmp_path):
    (tmp_path / "build").symlink_to(repo_root / "build")  # the block loads build/lib/...
    run_script(block(repo_root, "README.md", 3), tmp_path, command=(pvpython(),))
    assert (tmp_path / "deformed.vtp").stat().st_size > 10_000


def test_readme_cxx_lines_are_the_manuals_program(repo_root):
    """The README's C++ lines are lines of the program of cxx.md, which is built and run."""
    program = [line.strip() for line in code_blocks(repo_root, "Documentation/cxx.md", "cpp")[0]
               .splitlines()]
    snippet = [line.strip() for line in block(repo_root, "README.md", 4).splitlines()]
    starts = [i for i, line in enumerate(program) if line == snippet[0]]
    assert any(program[i:i + len(snippet)] == snippet for i in starts)


def test_pyvista_quick_start(repo_root, tmp_path):
    output = run_script(block(repo_root, "Documentation/pyvista.md", 0), tmp_path)
    x_min, x_max = map(float, output.split())
    assert abs(x_min + 0.622) < 0.001 and abs(x_max - 0.652) < 0.001, output
    assert (tmp_path / "deformed.png").stat().st_size > 10_000


def test_pyvista_accessor(repo_root, tmp_path):
    code = block(repo_root, "Documentation/pyvista.md", 1) + "print(taller.bounds.z_max)\n"
    assert abs(float(run_script(code, tmp_path)) - 0.764) < 0.001


def test_pyvista_multiresolution(repo_root, tmp_path):
    assert run_script(block(repo_root, "Documentation/pyvista.md", 4), tmp_path).strip() == \
        "True True"


def test_vtk_python_pipeline(repo_root, tmp_path):
    output = run_script(block(repo_root, "Documentation/vtk-python.md", 0), tmp_path)
    x_min, x_max = map(float, output.strip().strip("()").split(","))
    assert abs(x_min + 0.749) < 0.001 and abs(x_max - 0.749) < 0.001, output


def test_vtk_python_save_and_read_back(repo_root, tmp_path):
    """The saving block continues the pipeline block: the same bounds, read from the file."""
    code = block(repo_root, "Documentation/vtk-python.md", 0) + \
        block(repo_root, "Documentation/vtk-python.md", 1)
    in_memory, from_file = run_script(code, tmp_path).strip().splitlines()
    assert in_memory == from_file
    assert (tmp_path / "bound.vtp").stat().st_size > 5_000


def test_vtk_python_control_meshes(repo_root, tmp_path):
    assert run_script(block(repo_root, "Documentation/vtk-python.md", 2), tmp_path).strip() == \
        "True 2"


def test_pvpython_pipeline(repo_root, tmp_path):
    (tmp_path / "build").symlink_to(repo_root / "build")
    run_script(block(repo_root, "Documentation/pvpython.md", 0), tmp_path, command=(pvpython(),))
    assert (tmp_path / "deformed.vtp").stat().st_size > 100_000
    assert (tmp_path / "deformed.png").stat().st_size > 5_000


def test_cxx_installed_build(repo_root, tmp_path):
    """cxx.md's commands, with $HOME a scratch folder holding the page's two files."""
    shell, cmake, cpp = (code_blocks(repo_root, "Documentation/cxx.md", language)[0]
                         for language in ("sh", "cmake", "cpp"))
    project = tmp_path / "my_deformer"
    project.mkdir()
    (project / "CMakeLists.txt").write_text(cmake)
    (project / "my_deformer.cxx").write_text(cpp)
    completed = subprocess.run(["sh", "-e", "-c", shell], cwd=repo_root, capture_output=True,
                               text=True, timeout=600, env=dict(os.environ, HOME=str(tmp_path)))
    assert completed.returncode == 0, completed.stdout + completed.stderr
    assert "deformed 962 points, x from -0.621561 to 0.651779 (was -0.5 to 0.5)" in \
        completed.stdout
