# SPDX-License-Identifier: BSD-3-Clause
"""The model of the cage editor (CageEditor), its file names and files, without a browser.

The trame app and the notebook widget only show this model and send it mouse events, so the
properties that matter are checked here: a drag is the scripted deformation, undo and redo
restore bit for bit, the falloff moves neighbours, file names never leave the served folder.
"""

import numpy as np
import pytest
import pyvista as pv

import subdivffd
from subdivffd._mesh_io import MeshFileError, read_control, read_object
from subdivffd._paths import UnsafePathError, resolve_inside


@pytest.fixture
def editor(sphere):
    return subdivffd.CageEditor(sphere, level=2)


def test_a_drag_gives_the_scripted_deformation(editor, sphere):
    editor.begin_drag(5)
    start = editor.control.points[5].copy()
    for step in (0.1, 0.2, 0.3):
        editor.drag_to(start + (step, 0.0, -step))
    editor.end_drag()
    moved = editor.rest_control.points.copy()
    moved[5] = start + (0.3, 0.0, -0.3)
    scripted = subdivffd.bind(sphere, editor.rest_control, "catmull-clark", level=2,
                              volume_resolution=subdivffd.CageEditor.VOLUME_RESOLUTION)
    np.testing.assert_allclose(editor.deformed.points, scripted.deform(moved).points,
                               rtol=0, atol=1e-12)
    assert len(editor.drag_milliseconds) == 3
    assert np.abs(editor.deformed.points - sphere.points).max() > 0.01


def test_a_deferred_binding_shows_the_rest_and_binds_at_the_first_edit(editor, sphere):
    deferred = subdivffd.CageEditor(sphere, level=2, bind=False)
    assert not deferred.is_bound and deferred.binding is None
    np.testing.assert_array_equal(pv.wrap(deferred.output()).points, sphere.points)
    np.testing.assert_allclose(pv.wrap(deferred.surface_output()).points,
                               pv.wrap(editor.surface_output()).points, rtol=0, atol=1e-12)
    deferred.move(5, (0.2, 0.0, -0.1))
    editor.move(5, (0.2, 0.0, -0.1))
    assert deferred.is_bound
    np.testing.assert_array_equal(deferred.deformed.points, editor.deformed.points)
    with pytest.raises(RuntimeError, match="Limit"):
        subdivffd.CageEditor(sphere, scheme="doo-sabin", limit=True, bind=False)
    with pytest.raises(ValueError, match="unknown binding"):
        subdivffd.CageEditor(sphere, binding="glued", bind=False)


def test_undo_and_redo_restore_exactly(editor, sphere):
    editor.move(0, (0.2, 0.1, 0.0))
    after_first = editor.deformed.points.copy()
    editor.move(7, (0.0, 0.0, 0.4))
    editor.undo()
    np.testing.assert_array_equal(editor.deformed.points, after_first)
    editor.undo()
    np.testing.assert_allclose(editor.deformed.points, sphere.points, atol=1e-12)
    assert not editor.can_undo and editor.can_redo
    editor.redo()
    np.testing.assert_array_equal(editor.deformed.points, after_first)
    editor.move(1, (0.1, 0.0, 0.0))
    assert not editor.can_redo, "a new edit after undo drops the redo steps"


def test_the_falloff_moves_near_control_points_less(editor):
    rest = editor.rest_control.points
    editor.falloff = 0.6 * editor.rest_control.length
    editor.move(0, (0.0, 0.0, 0.5))
    shift = np.linalg.norm(editor.control.points - rest, axis=1)
    distance = np.linalg.norm(rest - rest[0], axis=1)
    assert shift[0] == pytest.approx(0.5)
    inside = (distance > 0) & (distance < editor.falloff)
    assert np.all(shift[inside] > 0) and np.all(shift[inside] < 0.5)
    assert np.all(shift[distance >= editor.falloff] == 0)


def test_a_refused_setting_keeps_the_binding(editor):
    editor.move(3, (0.1, 0.1, 0.1))
    before = editor.deformed.points.copy()
    with pytest.raises((ValueError, RuntimeError)):
        editor.configure(scheme="doo-sabin", limit=True)
    assert editor.settings["scheme"] == "catmull-clark" and not editor.settings["limit"]
    editor.configure(scheme="loop")
    assert editor.settings["scheme"] == "loop"
    assert not np.array_equal(editor.deformed.points, before), "loop moves it otherwise"


def test_colours_by_influence_and_stretch(editor):
    assert np.abs(editor.colours("stretch")).max() < 1e-6, "no edit, no stretch (to rounding)"
    editor.move(0, (0.4, 0.0, 0.0))
    influence = editor.colours("influence")
    # The volume binding (the editor's default): a harmonic weight, between 0 and 1 to the solve's
    # tolerance, nowhere quite zero inside the box.
    assert -1e-6 < influence.min() and influence.max() < 1 + 1e-6 and influence.max() > 0.1
    assert np.abs(editor.colours("stretch")).max() > 0.01
    nearest = subdivffd.CageEditor(editor.rest_object, level=2, binding="nearest")
    nearest.move(0, (0.4, 0.0, 0.0))
    local = nearest.colours("influence")
    assert local.max() > 0 and (local == 0).any(), "the nearest binding's influence is local"
    assert editor.colours("none") is None
    with pytest.raises(ValueError, match="unknown colouring"):
        editor.colours("rainbow")


def test_save_writes_what_was_edited(editor, tmp_path):
    editor.move(2, (0.0, 0.3, 0.0))
    editor.save(tmp_path / "deformed.vtp", tmp_path / "control.vtp")
    np.testing.assert_allclose(pv.read(tmp_path / "deformed.vtp").points,
                               editor.deformed.points, atol=1e-6)
    np.testing.assert_allclose(pv.read(tmp_path / "control.vtp").points,
                               editor.control.points, atol=1e-6)
    assert "FFDLocal" not in pv.read(tmp_path / "deformed.vtp").point_data


@pytest.mark.parametrize("name", ["../x.vtp", "a/../../x.vtp", "/etc/passwd", "~/x.vtp",
                                  "C:\\x.vtp", "\\\\host\\share\\x.vtp", "..\\x.vtp", " "])
def test_names_outside_the_folder_are_refused(tmp_path, name):
    with pytest.raises(UnsafePathError):
        resolve_inside(tmp_path, name)


def test_a_link_out_of_the_folder_is_refused(tmp_path):
    served = tmp_path / "served"
    served.mkdir()
    (served / "link.vtp").symlink_to(tmp_path / "outside.vtp")
    with pytest.raises(UnsafePathError, match="leads outside"):
        resolve_inside(served, "link.vtp")
    assert resolve_inside(served, "sub/ok.vtp") == (served / "sub" / "ok.vtp").resolve()


def test_bad_files_give_plain_errors(tmp_path):
    (tmp_path / "broken.vtp").write_text("<VTKFile>not a mesh</VTKFile>")
    (tmp_path / "empty.stl").write_bytes(b"")
    pv.PolyData(np.random.default_rng(0).random((5, 3))).save(tmp_path / "cloud.vtp")
    for name, reason in (("missing.ply", "no such file"),
                         ("broken.vtp", "cannot be read|no points"),
                         ("empty.stl", "cannot be read|no points")):
        with pytest.raises(MeshFileError, match=reason):
            read_object(tmp_path / name)
    assert read_object(tmp_path / "cloud.vtp").n_points == 5
    with pytest.raises(MeshFileError, match="needs polygons"):
        read_control(tmp_path / "cloud.vtp")


@pytest.mark.parametrize("kind", ["surface", "volume", "cloud"])
def test_the_drag_proxy_is_made_of_the_objects_points(kind):
    from subdivffd._scene import drag_proxy

    objects = {
        "surface": lambda: pv.Sphere(theta_resolution=300, phi_resolution=300),
        "volume": lambda: pv.ImageData(dimensions=(50, 50, 50)).cast_to_unstructured_grid(),
        "cloud": lambda: pv.PolyData(np.random.default_rng(3).random((50_000, 3))),
    }
    obj = objects[kind]()
    proxy, ids = drag_proxy(obj, points=4000)
    assert 1000 < proxy.n_points < 8000 < obj.n_points
    np.testing.assert_array_equal(proxy.points, obj.points[ids])
    assert len(np.unique(ids)) == len(ids)
    if kind == "cloud":
        assert proxy.n_faces == 0
    else:
        # Triangles between the proxy's own points, none collapsed, covering the surface.
        faces = proxy.regular_faces
        assert len(faces) > proxy.n_points
        assert np.all((faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2])
                      & (faces[:, 2] != faces[:, 0]))
        np.testing.assert_allclose(proxy.bounds, obj.bounds, atol=0.05 * obj.length)
    assert drag_proxy(pv.Sphere(), points=4000) is None
