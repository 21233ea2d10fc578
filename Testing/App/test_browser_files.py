# SPDX-License-Identifier: BSD-3-Clause
"""Files named in the page of the trame app: bad ones are reported, outside ones refused;
the app answers on the loopback address only, and the settings in the page bind again.

One ``python -m subdivffd.app`` in a scratch folder, opened in headless Debian Chromium
(Playwright), serves these tests (CTest's App.BrowserFiles, skipped where Playwright or
Chromium is missing, see run_app_test.py): names are typed into the page's fields and its
buttons clicked, as a user does.
"""

import re
import socket
import subprocess
import urllib.parse
import urllib.request
from pathlib import Path

import pytest
import pyvista as pv

import browser

pytestmark = pytest.mark.skipif(browser.missing_tools() is not None,
                                reason=str(browser.missing_tools()))


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    """The served folder: a sphere, a broken and an empty file; a sphere beside it."""
    served = tmp_path_factory.mktemp("app") / "served"
    served.mkdir()
    pv.Sphere(radius=0.5).save(served / "sphere.vtp")
    (served / "broken.vtp").write_text("<VTKFile>this is not a mesh</VTKFile>\n")
    (served / "empty.stl").write_bytes(b"")
    pv.Sphere().save(served.parent / "outside.vtp")
    return served


@pytest.fixture(scope="module")
def app(folder):
    """``(process, page, url, times)`` of the app serving ``folder``, shown in Chromium."""
    with browser.app_in_chromium(["sphere.vtp"], folder) as running:
        yield running


def test_a_bad_file_shows_an_error_and_the_server_still_serves(app):
    process, page, url, _ = app
    for name, reason in (("broken.vtp", "cannot be read|no points"),
                         ("empty.stl", "cannot be read|no points"),
                         ("missing.ply", "no such file")):
        browser.fill_and_click(page, {"ffd-load-object": name}, "ffd-load")
        browser.wait_for_text(page, "ffd-error", f"{re.escape(name)}.*({reason})")
    assert process.poll() is None, "the server stopped"

    pictures = page.evaluate("() => window.ffdPictures.length")
    browser.fill_and_click(page, {"ffd-load-object": "sphere.vtp"}, "ffd-load")
    browser.wait_for_text(page, "ffd-message", "loaded sphere.vtp")
    assert page.query_selector(".ffd-error").inner_text().strip() == ""
    page.wait_for_function(f"() => window.ffdPictures.length > {pictures}")
    with urllib.request.urlopen(url) as answer:
        assert answer.status == 200


def test_paths_outside_the_served_folder_are_refused(app, folder):
    _, page, _, _ = app
    outside = folder.parent / "outside.vtp"
    for name, reason in (("../outside.vtp", "has a '..' part"),
                         (str(outside), "is an absolute path")):
        browser.fill_and_click(page, {"ffd-load-object": name}, "ffd-load")
        browser.wait_for_text(page, "ffd-error", re.escape(f"{name!r} {reason}"))
    for object_name, control_name, refused, reason in (
            ("../escaped.vtp", str(outside), "../escaped.vtp", "has a '..' part"),
            ("fine.vtp", "/tmp/../abs.vtp", "/tmp/../abs.vtp", "is an absolute path")):
        fields = {"ffd-save-object": object_name, "ffd-save-control": control_name}
        browser.fill_and_click(page, fields, "ffd-save")
        browser.wait_for_text(page, "ffd-error", re.escape(f"{refused!r} {reason}"))
    assert not (folder.parent / "escaped.vtp").exists()
    assert not Path("/abs.vtp").exists()
    assert not (folder / "fine.vtp").exists(), "a refused save wrote one of its two files"
    assert pv.read(outside).n_points == pv.Sphere().n_points, "the file outside was changed"


def _other_addresses():
    """This machine's addresses that are not loopback ones (``hostname -I``)."""
    listed = subprocess.run(["hostname", "-I"], capture_output=True, text=True).stdout.split()
    return [address for address in listed if ":" not in address and
            not address.startswith("127.")]


def test_the_app_listens_on_localhost_only(app):
    _, _, url, _ = app
    address = urllib.parse.urlsplit(url)
    assert address.hostname == "127.0.0.1"
    others = _other_addresses()
    if not others:
        pytest.skip("no address other than loopback to try")
    for other in others:
        with pytest.raises(OSError), socket.create_connection((other, address.port), 2):
            pass


def test_settings_rebind_and_a_refused_one_is_reported(app):
    _, page, _, _ = app
    page.focus(".ffd-level .v-slider-thumb")
    page.keyboard.press("ArrowRight")
    browser.wait_for_text(page, "ffd-message", r"bound again: .*level 4")
    page.click(".ffd-limit input")
    browser.wait_for_text(page, "ffd-message", r"bound again: .*limit True")
    page.click(".ffd-scheme")
    page.click(".v-overlay .v-list-item:has-text('doo-sabin')")
    browser.wait_for_text(page, "ffd-error", "(?i)limit")
    assert "catmull-clark" in page.query_selector(".ffd-scheme").inner_text(), \
        "a refused setting goes back to the one in use"
