# SPDX-License-Identifier: BSD-3-Clause
"""The package documents itself: docstrings with runnable examples, warnings as Python warnings."""

import doctest
import inspect

import pytest
import pyvista as pv

import subdivffd
from subdivffd import _accessor, _control_mesh, _editor, _ffd, _paths, _scene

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
    subdivffd.FFDAccessor.edit,
    subdivffd.CageEditor,
    subdivffd.edit,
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


#: Docstrings whose examples need the CGAL module: not run in a build without it.
CGAL_EXAMPLES = ("FFDAccessor.boolean_union", "FFDAccessor.auto_control_mesh")

DOCUMENTED_MODULES = [subdivffd, _ffd, _control_mesh, _accessor, _editor, _paths, _scene]
if subdivffd.HAS_CGAL:
    from subdivffd import _control_mesh_cgal

    DOCUMENTED_MODULES.append(_control_mesh_cgal)
    PUBLIC += [
        subdivffd.boolean_union,
        subdivffd.auto_control_mesh,
        subdivffd.FFDAccessor.boolean_union,
        subdivffd.FFDAccessor.auto_control_mesh,
    ]


@pytest.mark.parametrize("module", DOCUMENTED_MODULES, ids=lambda module: module.__name__)
def test_docstring_examples_run(module):
    tests = [test for test in doctest.DocTestFinder().find(module) if test.examples
             and (subdivffd.HAS_CGAL or not test.name.endswith(CGAL_EXAMPLES))]
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    for test in tests:
        runner.run(test)
    result = runner.summarize(verbose=False)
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


def test_version_is_exported():
    assert subdivffd.__version__.count(".") == 2


def test_filter_warnings_become_python_warnings(box, capfd):
    with_line = pv.PolyData(box.points, faces=box.faces, lines=[2, 0, 1])
    with pytest.warns(RuntimeWarning, match="vtkFFDControlSurface"):
        surface = subdivffd.control_surface(with_line, "catmull-clark", level=1)
    assert surface.n_cells > 0
    assert "Warning" not in capfd.readouterr().err
