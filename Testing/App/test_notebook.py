# SPDX-License-Identifier: BSD-3-Clause
"""The example notebook Examples/edit_in_notebook.ipynb, run from a clean kernel by nbclient.

The kernel is the venv's Python (the one running this test), so it imports subdivffd and
pyvista's trame backend as a user's notebook does; the test checks the editor's page is in
the cell's output and that the scripted edit matches a scripted deformation.
"""

import re
from pathlib import Path

import nbformat
from nbclient import NotebookClient

NOTEBOOK = Path(__file__).resolve().parents[2] / "Examples" / "edit_in_notebook.ipynb"


def _text(cell):
    """The text a code cell printed or returned, and its HTML output."""
    parts = []
    for output in cell.get("outputs", []):
        parts.append(output.get("text", ""))
        data = output.get("data", {})
        parts.append(data.get("text/html", ""))
        parts.append(data.get("text/plain", ""))
    return "".join(parts)


def test_the_example_notebook_runs_from_a_clean_kernel(tmp_path):
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    client = NotebookClient(notebook, timeout=90, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}})
    client.execute()
    code = [cell for cell in notebook.cells if cell.cell_type == "code"]
    page = _text(code[0])
    assert re.search(r'<iframe src="http://[^"]+\?ui=ffd\d+_page', page), page[:500]
    heights = re.search(r"top of the object: ([\d.]+) -> ([\d.]+)", _text(code[1]))
    assert heights, _text(code[1])
    assert float(heights[1]) == 0.5 and float(heights[2]) > 0.55
    difference = re.search(r"largest difference: (\S+)", _text(code[2]))
    assert difference and float(difference[1]) < 1e-9, _text(code[2])
