# SPDX-License-Identifier: BSD-3-Clause
"""The package documents itself: docstrings with runnable examples, warnings as Python warnings."""

import doctest
import inspect

import pytest
import pyvista as pv

import subdivffd
from subdivffd import _accessor, _control_mesh, _ffd

PUBLIC = [
    subdivffd.bind,
    subdivffd.control_surface,
    subdivffd.refine_control,
    subdivffd.Binding,
    subdivffd.Binding.deform,
    subdivffd.Binding.refine,
    subdivffd.Binding.influence,
    subdivffd.FFDAccessor,
    subdivffd.FFDAccessor.bind,
    subdivffd.FFDAccessor.deform,
    subdivffd.FFDAccessor.control_surface,
    subdivffd.FFDAccessor.refine_control,
]

#: The long steps take ``progress_bar`` (keyword only, default off), as pyvista's filters do.
WITH_PROGRESS_BAR = [
    subdivffd.bind,
    subdivffd.control_surface,
    subdivffd.refine_control,
    subdivffd.Binding.deform,
    subdivffd.Binding.refine,
    subdivffd.FFDAccessor.bind,
    subdivffd.FFDAccessor.deform,
    subdivffd.FFDAccessor.control_surface,
    subdivffd.FFDAccessor.refine_control,
]


@pytest.mark.parametrize(
    "module", [subdivffd, _ffd, _control_mesh, _accessor], ids=lambda module: module.__name__
)
def test_docstring_examples_run(module):
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS, raise_on_error=False)
    assert result.failed == 0
    assert result.attempted > 0


@pytest.mark.parametrize("function", PUBLIC, ids=lambda function: function.__qualname__)
def test_public_docstrings_have_parameters_and_examples(function):
    text = function.__doc__
    for section in ("Parameters", "Examples"):
        assert section in text, f"{function.__qualname__} has no {section} section"


@pytest.mark.parametrize("function", WITH_PROGRESS_BAR, ids=lambda function: function.__qualname__)
def test_long_steps_take_a_documented_progress_bar(function):
    parameter = inspect.signature(function).parameters["progress_bar"]
    assert parameter.kind is inspect.Parameter.KEYWORD_ONLY and parameter.default is False
    assert "progress_bar : bool, default: False" in function.__doc__


def test_bind_help_answers_the_usual_questions():
    text = subdivffd.bind.__doc__
    for topic in ("UnstructuredGrid", "point cloud", "FFDTriangle", "FFDBarycentric", "FFDLocal",
                  "deform", "(n, 3)", "loop", "catmull-clark", "doo-sabin", "modified-butterfly",
                  "0 to 10", "once", "bytes per point", "Raises", "RuntimeError", "TypeError",
                  "progress_bar", "Binding.refine", "Traceback"):
        assert topic in text, f"help(subdivffd.bind) does not mention {topic!r}"


def test_version_and_wrapped_classes_are_exported():
    assert subdivffd.__version__.count(".") == 2
    for name in ("vtkFFDControlSurface", "vtkFFDBind", "vtkFFDDeform"):
        assert getattr(subdivffd, name).__name__ == name


def test_filter_warnings_become_python_warnings(box, capfd):
    with_line = pv.PolyData(box.points, faces=box.faces, lines=[2, 0, 1])
    with pytest.warns(RuntimeWarning, match="vtkFFDControlSurface"):
        surface = subdivffd.control_surface(with_line, "catmull-clark", level=1)
    assert surface.n_cells > 0
    assert "Warning" not in capfd.readouterr().err
