# SPDX-License-Identifier: BSD-3-Clause
"""Drive ``python -m subdivffd.app`` in Debian's Chromium through Playwright, for the tests,
the latency benchmark and the documentation's screenshots.

The app runs as a user runs it, in a subprocess on a free localhost port; the browser is
headless Chromium (``/usr/bin/chromium``, never one Playwright would download), and the mouse
events are real input events (Playwright's mouse, the DevTools protocol's
``Input.dispatchMouseEvent``), which the page's view sends to the server like a user's.
"""

import contextlib
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time

import numpy as np
from vtkmodules.vtkRenderingCore import vtkCamera

CHROMIUM = os.environ.get("SUBDIVFFD_CHROMIUM", "/usr/bin/chromium")
#: The view's image in the page: vtk.js's remote view puts each picture in this <img>.
VIEW_IMAGE = "img[src^='blob:']"


def missing_tools():
    """Return why the browser tests cannot run here (a sentence), or None when they can."""
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "Playwright's Python package is not installed (Scripts/app-requirements.txt)"
    if not os.access(CHROMIUM, os.X_OK):
        return f"no Chromium at {CHROMIUM} (Debian's package chromium, Scripts/setup.sh)"
    if not (os.environ.get("DISPLAY") or shutil.which("xvfb-run")):
        return "no X display and no xvfb-run for the app's VTK rendering"
    return None


def missing_notebook_tools():
    """Return why the example notebook cannot run here (a sentence), or None when it can."""
    for module in ("nbclient", "ipykernel", "trame", "trame_vtk"):
        try:
            __import__(module)
        except ImportError:
            return f"{module} is not installed (Scripts/app-requirements.txt)"
    if not os.environ.get("DISPLAY"):
        return "no X display for the editor's VTK rendering in the kernel"
    return None


def free_port():
    """Return a TCP port on 127.0.0.1 that nothing listens on now."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _wait_for_url(process, timeout):
    deadline = time.monotonic() + timeout
    lines = []
    while time.monotonic() < deadline:
        line = process.stdout.readline()
        if not line:
            if process.poll() is not None:
                break
            continue
        lines.append(line)
        found = re.search(r"serving (http://\S+)", line)
        if found:
            return found[1]
    raise RuntimeError("the app did not start:\n" + "".join(lines))


@contextlib.contextmanager
def chromium_page(width=1280, height=800):
    """Yield a Playwright page of headless Debian Chromium with a ``width`` x ``height`` view."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, headless=True,
                                             args=["--no-sandbox"])
        try:
            yield browser.new_page(viewport={"width": width, "height": height})
        finally:
            browser.close()


@contextlib.contextmanager
def app_in_chromium(arguments, cwd, timeout=60.0):
    """Start the app and Chromium side by side; yield ``(process, page, url, times)``.

    The page has loaded the app and shown its first picture (:func:`open_app`); ``times``
    holds the seconds from the launch to the line ``serving ...`` and to that picture.
    """
    port = free_port()
    command = [sys.executable, "-u", "-m", "subdivffd.app", *arguments, "--port", str(port)]
    start = time.perf_counter()
    # A session of its own: without a display the app runs itself again under xvfb-run,
    # which does not pass a signal on to it; stopping the app is stopping that session.
    process = subprocess.Popen(command, cwd=cwd, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        with chromium_page() as page:
            url = _wait_for_url(process, timeout)
            serving = time.perf_counter() - start
            open_app(page, url)
            yield process, page, url, (serving, time.perf_counter() - start)
    finally:
        _stop(process)


def _stop(process):
    """Stop the app's session: the app, and xvfb-run and its Xvfb when it runs under them."""
    _signal_session(process, signal.SIGTERM)
    try:
        process.wait(timeout=10)
    except subprocess.TimeoutExpired:
        _signal_session(process, signal.SIGKILL)
        process.wait()


def _signal_session(process, number):
    with contextlib.suppress(ProcessLookupError):  # all of it has ended already
        os.killpg(process.pid, number)


#: JavaScript that counts the view's pictures and timestamps them (performance.now()).
_WATCH_PICTURES = """() => {
  if (window.ffdPictures) return;
  window.ffdPictures = [];
  const note = () => window.ffdPictures.push(performance.now());
  new MutationObserver(() => note()).observe(document.body,
      {subtree: true, attributes: true, attributeFilter: ['src'], childList: true});
}"""


def open_app(page, url, timeout=30.0):
    """Load the app's page and wait for its first picture; return the seconds that took."""
    start = time.perf_counter()
    page.goto(url)
    page.wait_for_selector(VIEW_IMAGE, state="attached", timeout=1e3 * timeout)
    page.wait_for_function(
        f"() => {{ const i = document.querySelector(\"{VIEW_IMAGE}\"); "
        "return i && i.complete && i.naturalWidth > 0; }", timeout=1e3 * timeout)
    seconds = time.perf_counter() - start
    page.evaluate(_WATCH_PICTURES)
    return seconds


def wait_until_still(page, quiet=1.0, timeout=20.0):
    """Wait until the view has shown no new picture for ``quiet`` seconds."""
    deadline = time.monotonic() + timeout
    count, since = -1, time.monotonic()
    while time.monotonic() < deadline:
        now = page.evaluate("() => window.ffdPictures.length")
        if now != count:
            count, since = now, time.monotonic()
        elif time.monotonic() - since >= quiet:
            return
        time.sleep(0.1)
    raise TimeoutError("the view kept changing")


def view_geometry(page):
    """Return the view's box in the page and its picture's size in pixels.

    Returns
    -------
    tuple
        ``(box, (width, height))``: ``box`` a dict with x, y, width, height (CSS pixels)
        of the element the picture fills, the size that of the render window.
    """
    image = page.query_selector(VIEW_IMAGE)
    box = image.bounding_box()
    size = page.evaluate(f"() => {{ const i = document.querySelector(\"{VIEW_IMAGE}\"); "
                         "return [i.naturalWidth, i.naturalHeight]; }")
    return box, tuple(size)


def page_position(camera, point, box, size):
    """Return where ``point`` is drawn in the page, for the camera of :func:`camera_for`.

    Parameters
    ----------
    camera : dict
        ``subdivffd._scene.camera_for``'s camera.
    point : sequence of 3 floats
        A point in world coordinates.
    box : dict
        The view's box in the page (:func:`view_geometry`).
    size : tuple of 2 ints
        The render window's size (:func:`view_geometry`): its aspect is the projection's.
    """
    vtk_camera = vtkCamera()
    vtk_camera.SetPosition(*camera["position"])
    vtk_camera.SetFocalPoint(*camera["focal_point"])
    vtk_camera.SetViewUp(*camera["view_up"])
    vtk_camera.SetViewAngle(camera["view_angle"])
    matrix = vtk_camera.GetCompositeProjectionTransformMatrix(size[0] / size[1], -1.0, 1.0)
    x, y, _, w = matrix.MultiplyPoint((*point, 1.0))
    return (box["x"] + 0.5 * (x / w + 1.0) * box["width"],
            box["y"] + 0.5 * (1.0 - y / w) * box["height"])


def nearest_point(camera, points):
    """Return the index of the point nearest the camera (drawn over the others)."""
    return int(np.argmin(np.linalg.norm(np.asarray(points) - camera["position"], axis=1)))


def drag(page, start, end, steps=12, pause=0.03):
    """Press the left button at ``start``, move to ``end`` in ``steps`` events, release."""
    page.mouse.move(*start)
    time.sleep(pause)
    page.mouse.down()
    for step in range(1, steps + 1):
        fraction = step / steps
        page.mouse.move(start[0] + fraction * (end[0] - start[0]),
                        start[1] + fraction * (end[1] - start[1]))
        time.sleep(pause)
    page.mouse.up()


def fill_and_click(page, fields, button):
    """Type ``fields`` ({css class: text}) into the page's text fields, then click ``button``."""
    for css_class, text in fields.items():
        page.fill(f".{css_class} input", text)
    page.click(f".{button}")


def wait_for_text(page, css_class, pattern, timeout=20.0):
    """Wait until the element of ``css_class`` shows text matching ``pattern``; return it."""
    deadline = time.monotonic() + timeout
    text = ""
    while time.monotonic() < deadline:
        element = page.query_selector(f".{css_class}")
        text = element.inner_text() if element else ""
        if re.search(pattern, text):
            return text
        time.sleep(0.1)
    raise TimeoutError(f".{css_class} shows {text!r}, not {pattern!r}")
