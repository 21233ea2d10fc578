# SPDX-License-Identifier: BSD-3-Clause
"""The pictures of Documentation/app.md: the trame app, and the editor in a notebook cell.

Run with the project's venv, under a display (``xvfb-run -a -s "-screen 0 1920x1080x24"``)::

    .venv/bin/python Testing/App/screenshots.py Documentation

``app.png``: ``python -m subdivffd.app`` on a sphere in its box (a control mesh by default),
after a drag with a falloff, coloured by the influence of the dragged point, in headless
Chromium. ``notebook.png``: the first cell of Examples/edit_in_notebook.ipynb run in a
kernel (jupyter_client), its code and its output (the editor's iframe, served by the kernel)
laid out as a notebook shows a cell, in the same browser.
"""

import html
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pyvista as pv
from jupyter_client.manager import start_new_kernel

sys.path.insert(0, str(Path(__file__).resolve().parent))
import browser  # noqa: E402
import subdivffd  # noqa: E402
from subdivffd._scene import camera_for  # noqa: E402

NOTEBOOK = Path(__file__).resolve().parents[2] / "Examples" / "edit_in_notebook.ipynb"


def app_picture(path):
    """Drag a control point with a falloff, colour by influence, take the page's picture."""
    with tempfile.TemporaryDirectory() as folder:
        sphere = pv.Sphere(radius=0.5, theta_resolution=80, phi_resolution=60)
        sphere.save(Path(folder) / "sphere.vtp")
        rest = subdivffd.primitive_control_mesh(sphere)
        camera = camera_for(rest.bounds)
        index = browser.nearest_point(camera, rest.points)
        with browser.app_in_chromium(["sphere.vtp"], folder) as (_, page, _, _):
            browser.wait_until_still(page)
            page.evaluate("() => window.trame.state.set('ffd1_falloff', 0.6)")
            page.evaluate("() => window.trame.state.set('ffd1_colouring', 'influence')")
            box, size = browser.view_geometry(page)
            start = np.array(browser.page_position(camera, rest.points[index], box, size))
            browser.drag(page, start, start + (90.0, -70.0))
            browser.wait_for_text(page, "ffd-status", r"last drag: \d+ events")
            browser.wait_until_still(page)
            page.screenshot(path=str(path))


def _cell_output(client, code):
    """Run ``code`` in the kernel; return its text/html output."""
    client.execute(code)
    output = ""
    while True:
        message = client.get_iopub_msg(timeout=120)
        content = message["content"]
        if message["msg_type"] in ("execute_result", "display_data"):
            output = content["data"].get("text/html", output)
        if message["msg_type"] == "error":
            raise RuntimeError("\n".join(content["traceback"]))
        if message["msg_type"] == "status" and content["execution_state"] == "idle" and output:
            return output


def notebook_picture(path):
    """The notebook's first code cell and its output, shown as a notebook shows them."""
    cells = json.loads(NOTEBOOK.read_text())["cells"]
    code = "".join(next(cell for cell in cells if cell["cell_type"] == "code")["source"])
    manager, client = start_new_kernel(kernel_name="python3")
    try:
        output = _cell_output(client, code)
        with tempfile.TemporaryDirectory() as folder:
            page_file = Path(folder) / "cell.html"
            page_file.write_text(
                "<html><body style='font-family: sans-serif; margin: 16px; background: #fff'>"
                "<div style='color:#888'>In [1]:</div><pre style='background:#f5f5f5;"
                f"padding:8px; border:1px solid #ddd'>{html.escape(code)}</pre>"
                f"<div style='color:#888'>Out[1]:</div>{output}</body></html>")
            with browser.chromium_page(1280, 900) as page:
                page.goto(page_file.as_uri())
                frame = page.wait_for_selector("iframe").content_frame()
                frame.wait_for_selector(browser.VIEW_IMAGE, state="attached", timeout=60e3)
                time.sleep(3)
                page.screenshot(path=str(path))
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=True)


if __name__ == "__main__":
    folder = Path(sys.argv[1])
    app_picture(folder / "app.png")
    notebook_picture(folder / "notebook.png")
    print(f"wrote {folder / 'app.png'} and {folder / 'notebook.png'}")
