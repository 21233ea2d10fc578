# SPDX-License-Identifier: BSD-3-Clause
"""A control point dragged in a real browser moves the object as a script moving it does.

The test starts ``python -m subdivffd.app`` on a free localhost port in a scratch folder,
opens it in headless Debian Chromium (Playwright) and drags with real mouse events; CTest's
App.BrowserDrag, skipped where Playwright or Chromium is missing (run_app_test.py).
"""

from pathlib import Path

import numpy as np
import pytest
import pyvista as pv
from PIL import Image

import browser
import subdivffd
from subdivffd._scene import camera_for

pytestmark = pytest.mark.skipif(browser.missing_tools() is not None,
                                reason=str(browser.missing_tools()))

BASELINE = Path(__file__).resolve().parents[1] / "Data" / "Baseline" / "BrowserDrag.png"
#: The mouse's way, in CSS pixels: right and up.
DRAG = np.array([70.0, -50.0])


@pytest.fixture
def folder(tmp_path):
    """A scratch folder the app serves, holding ``sphere.vtp``."""
    served = tmp_path / "served"
    served.mkdir()
    pv.Sphere(radius=0.5, theta_resolution=40, phi_resolution=30).save(served / "sphere.vtp")
    return served


def compare_with_baseline(picture, baseline, tolerance=0.001):
    """Fail unless ``picture`` differs from ``baseline`` in under ``tolerance`` of its pixels.

    A pixel differs when a channel is off by more than 40 levels (JPEG and anti-aliasing
    stay below). Repeated runs here gave the same picture to the pixel; the view before the
    drag differs from the baseline in 0.41% of its pixels, so 0.1% tells the two apart.
    Without a baseline, the picture is kept beside it as ``*.new.png``.
    """
    if not baseline.is_file():
        candidate = baseline.with_suffix(".new.png")
        Image.open(picture).convert("RGB").save(candidate)
        pytest.fail(f"no baseline {baseline}: this run's picture is {candidate}")
    shown = np.asarray(Image.open(picture).convert("RGB"), dtype=int)
    expected = np.asarray(Image.open(baseline).convert("RGB"), dtype=int)
    assert shown.shape == expected.shape, (shown.shape, expected.shape)
    differing = (np.abs(shown - expected).max(axis=2) > 40).mean()
    assert differing < tolerance, f"{differing:.2%} of the pixels differ from {baseline.name}"


def test_drag_in_the_browser_equals_the_scripted_edit(folder, tmp_path):
    sphere = pv.read(folder / "sphere.vtp")
    rest = subdivffd.primitive_control_mesh(sphere)
    camera = camera_for(rest.bounds)
    index = browser.nearest_point(camera, rest.points)
    with browser.app_in_chromium(["sphere.vtp"], folder) as (_, page, _, _):
        browser.wait_until_still(page)
        box, size = browser.view_geometry(page)
        start = np.array(browser.page_position(camera, rest.points[index], box, size))
        browser.drag(page, start, start + DRAG)
        browser.wait_for_text(page, "ffd-status", r"last drag: \d+ events")
        browser.wait_until_still(page)
        page.query_selector(browser.VIEW_IMAGE).screenshot(path=tmp_path / "view.png")
        browser.fill_and_click(page, {}, "ffd-save")
        browser.wait_for_text(page, "ffd-message", "saved deformed.vtp and control.vtp")
        page.click(".ffd-undo")
        page.wait_for_selector(".ffd-undo:disabled")
        undone = {"ffd-save-object": "undone.vtp", "ffd-save-control": "undone-control.vtp"}
        browser.fill_and_click(page, undone, "ffd-save")
        browser.wait_for_text(page, "ffd-message", "saved undone.vtp")

    control = pv.read(folder / "control.vtp")
    others = np.delete(np.arange(rest.n_points), index)
    np.testing.assert_array_equal(control.points[others], rest.points[others])
    displacement = control.points[index] - rest.points[index]
    assert np.linalg.norm(displacement) > 0.05 * rest.length, displacement
    end = browser.page_position(camera, control.points[index], box, size)
    assert np.linalg.norm(np.subtract(end, start + DRAG)) < 3.0, (end, start + DRAG)

    moved = rest.points.copy()
    moved[index] = control.points[index]
    scripted = subdivffd.bind(sphere, rest, "catmull-clark", level=3,
                              volume_resolution=subdivffd.CageEditor.VOLUME_RESOLUTION).deform(moved)
    dragged = pv.read(folder / "deformed.vtp")
    assert np.max(np.abs(dragged.points - scripted.points)) <= 1e-9 * sphere.length
    assert np.max(np.linalg.norm(dragged.points - sphere.points, axis=1)) > 0.02 * sphere.length
    compare_with_baseline(tmp_path / "view.png", BASELINE)
    # Undo in the page puts the control mesh back at rest, and the object with it.
    np.testing.assert_array_equal(pv.read(folder / "undone-control.vtp").points, rest.points)
    np.testing.assert_allclose(pv.read(folder / "undone.vtp").points, sphere.points,
                               rtol=0, atol=1e-6 * sphere.length)
