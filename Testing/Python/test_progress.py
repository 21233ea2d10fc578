# SPDX-License-Identifier: BSD-3-Clause
"""``progress_bar=True`` shows the progress of the long steps, as pyvista's own filters do."""

import builtins

import numpy as np
import pytest

import subdivffd


def _bind_and_deform(box, sphere):
    binding = subdivffd.bind(sphere, box, "catmull-clark", level=2, progress_bar=True)
    deformed = binding.deform(box.points * 1.2, progress_bar=True)
    finer = binding.refine(progress_bar=True)
    return binding, deformed, finer


def test_progress_bars_name_each_step_and_reach_the_end(box, sphere, capfd):
    pytest.importorskip("tqdm")  # installed by Scripts/setup.sh (Debian's python3-tqdm)
    binding, deformed, finer = _bind_and_deform(box, sphere)
    err = capfd.readouterr().err
    for label in ("Subdividing the control mesh", "Binding the object", "Deforming the object",
                  "Refining the control mesh"):
        assert f"{label}: 100%" in err, f"no finished bar for {label!r}:\n{err}"
    # The results are those without a bar.
    plain = subdivffd.bind(sphere, box, "catmull-clark", level=2).deform(box.points * 1.2)
    np.testing.assert_array_equal(deformed.points, plain.points)
    assert finer.level == 1


def test_without_a_bar_nothing_is_printed(box, sphere, capfd):
    subdivffd.bind(sphere, box, "catmull-clark", level=2).deform(box.points * 1.2)
    assert capfd.readouterr().err == ""


def test_without_tqdm_a_plain_progress_line(box, sphere, capfd, monkeypatch):
    real_import = builtins.__import__

    def no_tqdm(name, *args, **kwargs):
        if name == "tqdm" or name.startswith("tqdm."):
            raise ImportError("No module named 'tqdm'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_tqdm)
    _bind_and_deform(box, sphere)
    lines = capfd.readouterr().err.splitlines()
    assert "Binding the object: 0% .. 10% .. 20% .. 30% .. 40% .. 50% .. 60% .. 70% .. 80% " \
           ".. 90% .. 100%" in lines, lines
    assert any(line.startswith("Deforming the object: 0%") and line.endswith("100%")
               for line in lines), lines


def test_accessor_methods_take_progress_bar(box, sphere, capfd):
    deformed = sphere.ffd.deform(box, box.points, "loop", level=1, progress_bar=True)
    surface = box.ffd.control_surface("loop", level=1, progress_bar=True)
    assert deformed.n_points == sphere.n_points and surface.n_cells > 0
    err = capfd.readouterr().err
    assert "Binding the object" in err and "Deforming the object" in err
