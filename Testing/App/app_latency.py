# SPDX-License-Identifier: BSD-3-Clause
"""How fast the trame app follows the mouse: startup and drag latency on a 200k-point object.

Run with the project's venv, from anywhere (it runs the app under xvfb-run without a display)::

    .venv/bin/python Testing/App/app_latency.py [--points 200000] [--events 100]

It writes a sphere of about ``--points`` points into a scratch folder, starts
``python -m subdivffd.app`` on it (server-side rendering), opens it in headless Debian
Chromium and prints

- startup: from the launch to the line ``serving ...``, to the first picture in the page
  (Chromium starts beside the app, as a browser a user has open), and to the page's status
  saying the object is bound (the app binds after its first picture; a drag waits for it);
- per drag event (real mouse moves over a control point, ``--pause`` apart): the server's time in
  the editor's filters (vtkFFDMoveControlPoints, vtkFFDControlSurface, vtkFFDDeform: the local
  update), the server's time with the update of what is shown, and the time from the mouse
  move reaching the page to the next picture shown there (server render, JPEG, websocket);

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


#: JavaScript that timestamps the mouse moves the page receives (performance.now()).
_WATCH_MOVES = """() => { window.ffdMoves = [];
  window.addEventListener('pointermove', () => window.ffdMoves.push(performance.now()), true); }"""


def drag_events(page, start, end, events, pause=0.03):
    """Drag from ``start`` to ``end`` in ``events`` moves ``pause`` seconds apart.

    Returns, per move, the milliseconds from the move reaching the page to the next picture
    the page showed (NaN when none came after it), both on the page's clock.
    """
    page.evaluate(_WATCH_MOVES)
    page.mouse.move(*start)
    page.mouse.down()
    page.evaluate("() => window.ffdMoves.length = 0")
    for step in range(1, events + 1):
        page.mouse.move(*(start + step / events * (end - start)))
        time.sleep(pause)
    page.mouse.up()
    browser.wait_until_still(page, quiet=1.0)
    moves = np.array(page.evaluate("() => window.ffdMoves"))
    pictures = np.array(page.evaluate("() => window.ffdPictures"))
    following = np.searchsorted(pictures, moves)
    shown = following < len(pictures)
    latency = np.full(len(moves), np.nan)
    latency[shown] = pictures[following[shown]] - moves[shown]
    return latency


def server_times(page):
    """The server's times per drag event of the last drag: (filters, filters and scene)."""
    read = "(key) => window.trame.state.get(key)"
    browser.wait_for_text(page, "ffd-status", r"last drag: \d+ events")
    return (page.evaluate(read, "ffd1_filter_ms"), page.evaluate(read, "ffd1_drag_ms"))


def summary(name, values, target=None):
    """One line: median, 90th percentile and maximum of ``values``."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    line = (f"{name:<42} n={len(values):3d}  median {np.median(values):8.2f}  "
            f"p90 {np.percentile(values, 90):8.2f}  max {values.max():8.2f}")
    return line + ("" if target is None else f"   (target {target})")


def main():
    """Measure and print."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=200_000)
    parser.add_argument("--events", type=int, default=100)
    parser.add_argument("--pause", type=float, default=0.03, help="seconds between moves")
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
        with browser.app_in_chromium(["object.vtp"], folder) as (_, page, _, times):
            serving, first_picture = times
            shown = time.perf_counter()
            browser.wait_for_text(page, "ffd-status", "last update", timeout=60.0)
            bound = first_picture + time.perf_counter() - shown
            pictures_before = page.evaluate("() => window.ffdPictures.length")
            browser.wait_until_still(page)
            box, size = browser.view_geometry(page)
            start = np.array(browser.page_position(camera, rest.points[index], box, size))
            refresh = drag_events(page, start, start + (80.0, -60.0), arguments.events,
                                  arguments.pause)
            filters, scene = server_times(page)
            pictures = page.evaluate("() => window.ffdPictures.length") - pictures_before
    print(f"object: {obj.n_points:,} points, control mesh {rest.n_points} points, "
          f"catmull-clark level 3, server-side rendering, window {size[0]}x{size[1]}")
    print(f"startup: serving after {serving:.2f} s, first picture in the page after "
          f"{first_picture:.2f} s (target 5 s), bound (the drag ready) after {bound:.2f} s")
    print("per drag event, milliseconds:")
    print(summary("server: the editor's filters", filters, "5 ms"))
    print(summary("server: filters and the scene's update", scene))
    print(summary("mouse move to the next picture shown", refresh, "100 ms"))
    print(f"{len(refresh)} moves sent {1e3 * arguments.pause:.0f} ms apart reached the page, "
          f"{len(filters)} reached the editor, the page showed {pictures} pictures")


if __name__ == "__main__":
    main()
