# SPDX-License-Identifier: BSD-3-Clause
"""subdivffd.AdaptiveRefinement: the pyvista helper of vtkFFDAdaptiveRefine (issue 18)."""

import doctest

import numpy as np
import pytest
import pyvista as pv

import subdivffd
from subdivffd import _refine


@pytest.fixture(scope="module")
def binding():
    box = pv.Box(level=0, quads=True).scale(1.3).clean()
    fine = subdivffd.refine_control(subdivffd.refine_control(box, "catmull-clark"),
                                    "catmull-clark")
    sphere = pv.Sphere(radius=1.0, theta_resolution=20, phi_resolution=20)
    return subdivffd.bind(sphere, fine, "catmull-clark", level=2, binding="nearest")


def bump(binding, axis, amount=0.5):
    moved = binding.control.points.copy()
    moved[np.argmax(moved[:, axis]), axis] += amount
    return moved


def test_docstring_examples_run():
    result = doctest.testmod(_refine, optionflags=doctest.ELLIPSIS, raise_on_error=False)
    assert result.failed == 0
    assert result.attempted > 0


def test_identity_refines_nothing_and_equals_deform(binding):
    refinement = subdivffd.AdaptiveRefinement(binding)
    same = refinement.deform(binding.control)
    assert same.n_points == binding.bound.n_points
    assert same.n_cells == binding.bound.n_cells
    np.testing.assert_array_equal(same.points, binding.deform(binding.control).points)


def test_bump_refines_keeps_binding_and_refinement(binding):
    refinement = subdivffd.AdaptiveRefinement(binding)
    first = refinement.deform(bump(binding, 0))
    n = binding.bound.n_points
    assert first.n_points > n
    for name in ("FFDTriangle", "FFDBarycentric", "FFDLocal"):
        assert first.point_data[name].shape[0] == first.n_points
    # The output deforms again with vtkFFDDeform to the same points.
    deform = subdivffd.vtkFFDDeform()
    deform.SetInputData(first)
    deform.SetSurfaceConnection(refinement._surface_filter.GetOutputPort())
    deform.Update()
    np.testing.assert_array_equal(pv.wrap(deform.GetOutput()).points, first.points)
    bound = refinement.refine_filter.GetNumberOfBoundPoints()
    second = refinement.deform(bump(binding, 1))
    assert second.n_points > first.n_points
    again = refinement.deform(bump(binding, 0))
    assert again.n_points == second.n_points
    assert refinement.refine_filter.GetNumberOfBoundPoints() > bound
    refinement.coarsen = True
    assert refinement.deform(binding.control).n_points == n


@pytest.mark.parametrize("tolerance", [0.0, -1.0, float("nan"), float("inf")])
def test_bad_tolerance(binding, tolerance):
    with pytest.raises(ValueError, match="tolerance"):
        subdivffd.AdaptiveRefinement(binding, tolerance=tolerance)


@pytest.mark.parametrize("level", [-1, 11])
def test_bad_level(binding, level):
    with pytest.raises(ValueError, match="maximum_level"):
        subdivffd.AdaptiveRefinement(binding, maximum_level=level)


def test_wrong_control_point_count(binding):
    with pytest.raises(ValueError, match="control"):
        subdivffd.AdaptiveRefinement(binding).deform(np.zeros((5, 3)))


def test_documentation_python_block_runs():
    """The Python block of Documentation/adaptive-refine.md runs as printed."""
    from pathlib import Path
    page = Path(__file__).resolve().parents[2] / "Documentation" / "adaptive-refine.md"
    text = page.read_text()
    block = text.split("```python\n", 1)[1].split("```", 1)[0]
    exec(compile(block, str(page), "exec"), {})
