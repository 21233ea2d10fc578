# SPDX-License-Identifier: BSD-3-Clause
"""The blocks of the manual that use the CGAL tools, run as printed (see test_readme.py).

They are Python.pytest.test_readme_cgal, which a build without the CGAL module reports as skipped.
"""

from test_readme import block, run_script


def test_pyvista_control_meshes(repo_root, tmp_path):
    output = run_script(block(repo_root, "Documentation/pyvista.md", 2), tmp_path)
    assert "no problems: a valid control mesh" in output
    assert output.strip().splitlines()[-1] == "True True"


def test_pyvista_boolean_union(repo_root, tmp_path):
    assert run_script(block(repo_root, "Documentation/pyvista.md", 3), tmp_path).strip() == \
        "True True"
