# SPDX-License-Identifier: BSD-3-Clause
"""Each script in Examples/ runs as a user runs it and writes what it says it writes.

One test per example; CTest runs each as ``Example.<script>`` (see CMakeLists.txt here). Every
test runs the script in a subprocess with its own command line, into a scratch folder, then
checks its outputs: the pictures exist and are not blank (many colours), the animation has its
frames and they differ, and the printed figures say the object really moved.
"""

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

REPO_ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = REPO_ROOT / "Examples"


def run_example(command, timeout=300):
    """Run ``command`` from the repository root; fail with its stderr if it fails."""
    completed = subprocess.run([str(part) for part in command], cwd=REPO_ROOT,
                               capture_output=True, text=True, timeout=timeout)
    assert completed.returncode == 0, f"{command} failed:\n{completed.stdout}\n{completed.stderr}"
    return completed.stdout


def python_example(name, *arguments, timeout=300):
    """Run Examples/<name>.py with the test's Python (the venv with pyvista)."""
    return run_example([sys.executable, EXAMPLES / f"{name}.py", *arguments], timeout=timeout)


def assert_picture(path, min_width=400, min_colours=50):
    """``path`` is a PNG at least ``min_width`` wide with more than ``min_colours`` colours."""
    assert path.is_file(), f"{path.name} not written"
    with Image.open(path) as image:
        assert image.width >= min_width, f"{path.name} is {image.width} pixels wide"
        colours = image.convert("RGB").getcolors(maxcolors=1 << 20)
    assert colours is not None and len(colours) > min_colours, f"{path.name} is blank"


def figure(pattern, text):
    """The float captured by ``pattern`` in ``text``; fail naming the pattern if absent."""
    match = re.search(pattern, text)
    assert match, f"no {pattern!r} in the output:\n{text}"
    return float(match.group(1))


def test_bend_airplane(tmp_path):
    output = python_example("bend_airplane", "--output-dir", tmp_path, "--off-screen",
                            "--level", "2")
    for label in ("object:", "control mesh:", "bind:", "deform:"):
        assert label in output
    for name in ("bend_before.png", "bend_after.png", "bend_airplane.png"):
        assert_picture(tmp_path / name, min_width=800)
    # The bent picture differs from the rest one: the object and its box moved.
    with Image.open(tmp_path / "bend_before.png") as before, \
         Image.open(tmp_path / "bend_after.png") as after:
        difference = np.abs(np.asarray(before.convert("L"), dtype=float)
                            - np.asarray(after.convert("L"), dtype=float))
    assert (difference > 30).mean() > 0.01


def test_animate_bend(tmp_path):
    gif = tmp_path / "flap.gif"
    output = python_example("animate_bend", "--output", gif, "--frames", "8", "--level", "2",
                            "--size", "320", "240")
    assert "8 frames" in output and figure(r"deform:\s+([0-9.]+) ms per frame", output) > 0
    assert gif.is_file(), "the GIF was not written"
    with Image.open(gif) as animation:
        assert animation.n_frames == 8
        frames = []
        for index in range(animation.n_frames):
            animation.seek(index)
            frames.append(np.asarray(animation.convert("RGB"), dtype=float))
    assert frames[0].shape == (240, 320, 3)
    for frame in frames:
        assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 20, "a blank frame"
    # Frame 4 is the top of the flap: the wings and the box are elsewhere than in frame 0.
    assert (np.abs(frames[4] - frames[0]).max(axis=2) > 30).mean() > 0.01


def test_interactive_control(tmp_path):
    # A large object (the airplane's triangles split 5 times: over a million points), as a scan
    # is, in a box of 4 faces per edge, whose vertices each move a part of it.
    picture = tmp_path / "interactive.png"
    output = python_example("interactive_control", "--screenshot", picture, "--level", "2",
                            "--subdivide", "5", "--divisions", "4", timeout=560)
    assert_picture(picture, min_width=800)
    moved_ids = re.search(r"moved control points \[([0-9, ]+)\]", output)
    assert moved_ids and len(moved_ids.group(1).split(",")) >= 3, output
    assert figure(r"moved by up to ([0-9.]+) of its diagonal", output) > 0.05
    moved, total = map(int, re.search(r"(\d+) of (\d+) points moved", output).groups())
    assert 0 < moved <= total and total >= 1_000_000, output
    # Every drag event reports its filter time; dragging one vertex places only the points
    # anchored near it: no event places them all, and some place a few.
    events = re.findall(r"drag event \d+: control vertex (\d+), filters ([0-9.]+) ms, "
                        r"(\d+) of (\d+) points placed", output)
    assert len(events) == len(moved_ids.group(1).split(",")), output
    for _, milliseconds, placed, points in events:
        assert float(milliseconds) > 0 and int(placed) < int(points) == total, output
    assert any(int(placed) > 0 for _, _, placed, _ in events), output
    assert "filters per drag event: median" in output


def test_multiresolution(tmp_path):
    output = python_example("multiresolution", "--output-dir", tmp_path, "--off-screen",
                            "--level", "2")
    for label in ("object:", "coarse control:", "1 bend:", "2 refine:", "3 edit:"):
        assert label in output
    regions = re.search(r"coarse control point \d+: (\d+) points.*refined control point \d+: "
                        r"(\d+) points", output)
    assert regions, output
    coarse, refined = map(int, regions.groups())
    assert 0 < refined < coarse
    assert figure(r"the object moved by ([0-9.e+-]+) of the diagonal", output) <= 1e-9
    for name in ("multires_0_rest.png", "multires_1_bend.png", "multires_2_refine.png",
                 "multires_3_edit.png", "multires_influence.png", "multiresolution.png"):
        assert_picture(tmp_path / name)


def test_adaptive_refine(tmp_path):
    output = python_example("adaptive_refine", "--output-dir", tmp_path, "--off-screen")
    counts = re.search(r"adaptive:\s+(\d+) points, distance ([0-9.e+-]+)", output)
    assert counts, output
    assert int(counts.group(1)) > 362
    assert float(counts.group(2)) <= 1e-3
    assert figure(r"without resampling: \d+ points, distance ([0-9.e+-]+)", output) > 1e-3
    assert_picture(tmp_path / "adaptive_refine.png", min_width=1200)


SCHEME_ROWS = ("Doo-Sabin", "Loop", "Modified Butterfly", "Catmull-Clark", "Loop, limit",
               "Catmull-Clark, limit")


def test_compare_schemes(tmp_path):
    output = python_example("compare_schemes", "--output-dir", tmp_path, "--off-screen",
                            "--level", "2")
    assert_picture(tmp_path / "compare_schemes.png", min_width=800)
    # One row per scheme: label, surface triangles, bind ms, deform ms, max displacement, ...
    for label in SCHEME_ROWS:
        row = re.compile(rf"^{re.escape(label)}\s+\d+(\s+[0-9.]+){{4,}}\s*$", re.MULTILINE)
        assert row.search(output), f"no table row for {label}:\n{output}"


def test_binding_modes(tmp_path):
    output = python_example("binding_modes", "--output-dir", tmp_path, "--off-screen")
    assert_picture(tmp_path / "binding-modes.png", min_width=800)
    # The nearest rule tears this loose-box edit; blended binding does not, but crumples; the
    # volume binding is as smooth as mean value coordinates (issue 26's targets: stretch within
    # 1.1 times, dihedral change within 1.2 times theirs).
    stretch = {mode: figure(rf"{mode} binding: largest edge stretch ([0-9.]+)", output)
               for mode in ("nearest", "blended", "volume", "mean value coordinates")}
    dihedral = {mode: figure(rf"{mode} binding: .* change ([0-9.]+) degrees", output)
                for mode in stretch}
    assert stretch["nearest"] > 2.0 * stretch["blended"], output
    assert stretch["volume"] <= 1.1 * stretch["mean value coordinates"], output
    assert dihedral["volume"] <= 1.2 * dihedral["mean value coordinates"], output
    assert dihedral["blended"] > 3.0 * dihedral["volume"], output


TEAPOT_PICTURES = ("teapot_pieces.png", "teapot_deform.png", "teapot_recipe.png")


@pytest.mark.parametrize("teapot", ["utah", "stand-in"])
def test_teapot_control_mesh(tmp_path, teapot):
    # "stand-in": a teapot path that does not exist, so the script builds its pyvista teapot.
    utah = REPO_ROOT.parent / "shared" / "data" / "teapot.obj"
    if teapot == "utah" and not utah.is_file():
        pytest.skip(f"{utah} is absent: the Utah case needs the shared data folder")
    path = utah if teapot == "utah" else tmp_path / "no-teapot.obj"
    output = python_example("teapot_control_mesh", "--output-dir", tmp_path, "--off-screen",
                            "--teapot", path)
    expected_name = "teapot.obj" if teapot == "utah" else "stand-in"
    assert re.search(rf"^teapot:\s+{re.escape(expected_name)}", output, re.MULTILINE), output
    # The union of body + spout and handle is one closed, valid control mesh; the handle joins
    # the body at both ends, so it has one hole through it: genus 1, Euler characteristic 0.
    assert "valid True, closed True, 1 piece(s)" in output, output
    assert figure(r"Euler characteristic (-?\d+)", output) == 0
    assert figure(r"(\d+) edges on the intersection curve", output) > 0
    # A coarse mesh that follows the teapot: a hundred-odd vertices, every teapot point within a
    # tenth of the diagonal of its surface.
    vertices = figure(r"control mesh:\s+(\d+) vertices", output)
    assert 60 <= vertices <= 300, output
    assert figure(r"at most [0-9.]+ \(([0-9.]+) of the diagonal\)", output) < 0.1
    # The edits move the teapot, locally: the bottom of the body stays where it was.
    assert figure(r"largest displacement: ([0-9.]+)", output) > 0
    assert figure(r"largest displacement: [0-9.]+ \(([0-9.]+) of the diagonal\)", output) > 0.05
    still, total = map(int, re.search(r"(\d+) of (\d+) points did not move", output).groups())
    assert 0 < still < total, output
    for name in TEAPOT_PICTURES:
        assert_picture(tmp_path / name, min_width=1000)


def pvpython_and_plugin():
    """pvpython and the plugin file CTest passes in the environment."""
    plugin = os.environ.get("SUBDIVFFD_PLUGIN_FILE")
    if not plugin:
        pytest.fail("SUBDIVFFD_PLUGIN_FILE is not set: run this test through CTest")
    return os.environ.get("SUBDIVFFD_PVPYTHON") or "pvpython", plugin


def test_ffd_pvpython(tmp_path):
    pvpython, plugin = pvpython_and_plugin()
    picture = tmp_path / "ffd_pvpython.png"
    output = run_example([pvpython, EXAMPLES / "ffd_pvpython.py", "--plugin-file", plugin,
                          "--output", picture])
    assert_picture(picture)
    assert figure(r"the largest move is ([0-9.]+)", output) > 0.3
    assert int(re.search(r"deformed (\d+) points", output).group(1)) > 1000


def test_make_ffd_state(tmp_path):
    pvpython, plugin = pvpython_and_plugin()
    state = tmp_path / "ffd_workflow.pvsm"
    run_example([pvpython, EXAMPLES / "make_ffd_state.py", "--plugin-file", plugin,
                 "--output", state])
    assert state.is_file() and state.stat().st_size > 10000, "no state written"
    # The written state loads and deforms as the checked-in one does (the same checker).
    checker = REPO_ROOT / "Testing" / "ParaView" / "TestPVFFDExampleState.py"
    run_example([pvpython, checker, "--plugin-file", plugin, "--state", state,
                 "--temp-dir", tmp_path])
