# SPDX-License-Identifier: BSD-3-Clause
"""How fast the trame app follows the mouse: startup and drag latency on a 200k-point object.

Run with the project's venv, from anywhere (it runs the app under xvfb-run without a display)::

    .venv/bin/python Testing/App/app_latency.py [--points 200000] [--events 100]

It writes a sphere of about ``--points`` points into a scratch folder, starts
``python -m subdivffd.app`` on it (server-side rendering), opens it in headless Debian
Chromium and prints

- startup: from the launch to the line ``serving ...``, and to the first picture in the page;
- per drag event (real mouse moves over a control point, one at a time): the server's time in
  the editor's filters (vtkFFDMoveControlPoints, vtkFFDControlSurface, vtkFFDDeform: the local
  update), the server's time with the update of what is shown, and the time from the mouse
  event sent to the next picture shown in the page (server render, JPEG, websocket, decode);

as median, 90th percentile and maximum, against the issue's targets (5 ms, 100 ms, 5 s).
"""

import argparse
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pyvista as pv

sys.path.insert(0, str(Path(__file__).resolve().parent))
import browser  # noqa: E402
import subdivffd  # noqa: E402
from subdivffd._scene import camera_for  # noqa: E402


def sphere_of(points):
    """A UV sphere of radius 0.5 with about ``points`` points."""
    theta = int(math.sqrt(1.25 * points))
    return pv.Sphere(radius=0.5, theta_resolution=theta, phi_resolution=int(points / theta) + 2)


def drag_events(page, start, end, events):
    """Drag from ``start`` to ``end`` in ``events`` moves, each waiting for its picture.

    Returns the milliseconds from each mouse move to the next picture in the page.
    """
    page.mouse.move(*start)
    page.mouse.down()
    browser.wait_until_still(page, quiet=0.3)
    latencies = []
    for step in range(1, events + 1):
        count = page.evaluate("() => window.ffdPictures.length")
        fraction = step / events
        sent = time.perf_counter()
        page.mouse.move(*(start + fraction * (end - start)))
        page.wait_for_function(f"() => window.ffdPictures.length > {count}", timeout=10e3)
        latencies.append(1e3 * (time.perf_counter() - sent))
    page.mouse.up()
    return latencies


def server_times(page):
    """The server's times per drag event of the last drag: (filters, filters and scene)."""
    read = "(key) => window.trame.state.get(key)"
    browser.wait_for_text(page, "ffd-status", r"last drag: \d+ events")
    return (page.evaluate(read, "ffd1_filter_ms"), page.evaluate(read, "ffd1_drag_ms"))


def summary(name, values, target=None):
    """One line: median, 90th percentile and maximum of ``values``."""
    values = np.asarray(values, dtype=float)
    line = (f"{name:<42} n={len(values):3d}  median {np.median(values):8.2f}  "
            f"p90 {np.percentile(values, 90):8.2f}  max {values.max():8.2f}")
    return line + ("" if target is None else f"   (target {target})")


def main():
    """Measure and print."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=200_000)
    parser.add_argument("--events", type=int, default=100)
    arguments = parser.parse_args()
    missing = browser.missing_tools()
    if missing:
        sys.exit(f"app_latency.py: {missing}")
    with tempfile.TemporaryDirectory() as folder:
        obj = sphere_of(arguments.points)
        obj.save(Path(folder) / "object.vtp")
        rest = subdivffd.primitive_control_mesh(obj)
        camera = camera_for(rest.bounds)
        index = browser.nearest_point(camera, rest.points)
        launched = time.perf_counter()
        with browser.running_app(["object.vtp"], folder) as (_, url, serving), \
                browser.chromium_page() as page:
            browser.open_app(page, url)
            first_picture = time.perf_counter() - launched
            browser.wait_until_still(page)
            box, size = browser.view_geometry(page)
            start = np.array(browser.page_position(camera, rest.points[index], box, size))
            refresh = drag_events(page, start, start + (80.0, -60.0), arguments.events)
            filters, scene = server_times(page)
    print(f"object: {obj.n_points:,} points, control mesh {rest.n_points} points, "
          f"catmull-clark level 3, server-side rendering, window {size[0]}x{size[1]}")
    print(f"startup: serving after {serving:.2f} s, first picture in the page after "
          f"{first_picture:.2f} s (target 5 s)")
    print("per drag event, milliseconds:")
    print(summary("server: the editor's filters (local update)", filters, "5 ms"))
    print(summary("server: filters and the scene's update", scene))
    print(summary("mouse event to the next picture shown", refresh, "100 ms"))


if __name__ == "__main__":
    main()
