# SPDX-License-Identifier: BSD-3-Clause
"""The trame app in a real browser: headless Debian Chromium driven by Playwright.

Each test starts ``python -m subdivffd.app`` on a free localhost port in a scratch folder,
opens it in Chromium and uses it with real mouse and keyboard events. They skip (CTest shows
them skipped) where Playwright or Chromium is missing.
"""

import re
import urllib.request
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


def compare_with_baseline(picture, baseline, tolerance=0.02):
    """Fail unless ``picture`` differs from ``baseline`` in under ``tolerance`` of its pixels.

    A pixel differs when a channel is off by more than 40 levels (JPEG and anti-aliasing
    stay below). Without a baseline, the picture is kept beside it as ``*.new.png``.
    """
    if not baseline.is_file():
        candidate = baseline.with_suffix(".new.png")
        Image.open(picture).convert("RGB").save(candidate)
        pytest.fail(f"no baseline {baseline}: this run's picture is {candidate}")
    shown = np.asarray(Image.open(picture).convert("RGB"), dtype=int)
    expected = np.asarray(Image.open(baseline).convert("RGB"), dtype=int)
    assert shown.shape == expected.shape, (shown.shape, expected.shape)
    differing = (np.abs(shown - expected).max(axis=2) > 40).mean()
    assert differing < tolerance, f"{differing:.1%} of the pixels differ from {baseline.name}"


def test_drag_in_the_browser_equals_the_scripted_edit(folder, tmp_path):
    sphere = pv.read(folder / "sphere.vtp")
    rest = subdivffd.primitive_control_mesh(sphere)
    camera = camera_for(rest.bounds)
    index = browser.nearest_point(camera, rest.points)
    with browser.running_app(["sphere.vtp"], folder) as (_, url, _), \
            browser.chromium_page() as page:
        browser.open_app(page, url)
        browser.wait_until_still(page)
        box, size = browser.view_geometry(page)
        start = np.array(browser.page_position(camera, rest.points[index], box, size))
        browser.drag(page, start, start + DRAG)
        browser.wait_for_text(page, "ffd-status", r"last drag: \d+ events")
        browser.wait_until_still(page)
        page.query_selector(browser.VIEW_IMAGE).screenshot(path=tmp_path / "view.png")
        browser.fill_and_click(page, {}, "ffd-save")
        browser.wait_for_text(page, "ffd-message", "saved deformed.vtp and control.vtp")

    control = pv.read(folder / "control.vtp")
    others = np.delete(np.arange(rest.n_points), index)
    np.testing.assert_array_equal(control.points[others], rest.points[others])
    displacement = control.points[index] - rest.points[index]
    assert np.linalg.norm(displacement) > 0.05 * rest.length, displacement
    end = browser.page_position(camera, control.points[index], box, size)
    assert np.linalg.norm(np.subtract(end, start + DRAG)) < 3.0, (end, start + DRAG)

    moved = rest.points.copy()
    moved[index] = control.points[index]
    scripted = subdivffd.bind(sphere, rest, "catmull-clark", level=3).deform(moved)
    dragged = pv.read(folder / "deformed.vtp")
    assert np.max(np.abs(dragged.points - scripted.points)) <= 1e-9 * sphere.length
    assert np.max(np.linalg.norm(dragged.points - sphere.points, axis=1)) > 0.02 * sphere.length
    compare_with_baseline(tmp_path / "view.png", BASELINE)


def test_a_bad_file_shows_an_error_and_the_server_still_serves(folder):
    (folder / "broken.vtp").write_text("<VTKFile>this is not a mesh</VTKFile>\n")
    (folder / "empty.stl").write_bytes(b"")
    with browser.running_app(["sphere.vtp"], folder) as (process, url, _), \
            browser.chromium_page() as page:
        browser.open_app(page, url)
        for name in ("broken.vtp", "empty.stl", "missing.ply"):
            browser.fill_and_click(page, {"ffd-load-object": name}, "ffd-load")
            text = browser.wait_for_text(page, "ffd-error", re.escape(name))
            assert "cannot be read" in text or "no points" in text or "no such file" in text
        assert process.poll() is None, "the server stopped"

        pictures = page.evaluate("() => window.ffdPictures.length")
        browser.fill_and_click(page, {"ffd-load-object": "sphere.vtp"}, "ffd-load")
        browser.wait_for_text(page, "ffd-message", "loaded sphere.vtp")
        assert page.query_selector(".ffd-error").inner_text().strip() == ""
        page.wait_for_function(f"() => window.ffdPictures.length > {pictures}")
        with urllib.request.urlopen(url) as answer:
            assert answer.status == 200


def test_paths_outside_the_served_folder_are_refused(folder):
    outside = folder.parent / "outside.vtp"
    pv.Sphere().save(outside)
    with browser.running_app(["sphere.vtp"], folder) as (_, url, _), \
            browser.chromium_page() as page:
        browser.open_app(page, url)
        for name, reason in (("../outside.vtp", "'..'"), (str(outside), "absolute path")):
            browser.fill_and_click(page, {"ffd-load-object": name}, "ffd-load")
            assert reason in browser.wait_for_text(page, "ffd-error", re.escape(reason))
        written = {"ffd-save-object": "../escaped.vtp", "ffd-save-control": str(outside)}
        browser.fill_and_click(page, written, "ffd-save")
        browser.wait_for_text(page, "ffd-error", "'..'")
        written = {"ffd-save-object": "fine.vtp", "ffd-save-control": "/tmp/../abs.vtp"}
        browser.fill_and_click(page, written, "ffd-save")
        browser.wait_for_text(page, "ffd-error", "absolute path")
    assert not (folder.parent / "escaped.vtp").exists()
    assert not Path("/abs.vtp").exists()
    assert not (folder / "fine.vtp").exists(), "a refused save wrote one of its two files"
    assert pv.read(outside).n_points == pv.Sphere().n_points
