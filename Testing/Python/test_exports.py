# SPDX-License-Identifier: BSD-3-Clause
"""The package exports every wrapped class of its three VTK modules, and nothing it lacks.

``subdivffd/__init__.py`` lists its exports by name; these tests hold that list against the
wrapped modules as built, so a class added to a module and not to the package (or the other
way round) fails here.
"""

import importlib
import importlib.util
import inspect

import pytest

import subdivffd

MODULES = ("SubdivisionFFDFilters", "SubdivisionFFDControlMesh", "SubdivisionFFDControlMeshCGAL")


def wrapped_classes(module_name):
    module = importlib.import_module(f"subdivffd.{module_name}")
    return {name: value for name, value in vars(module).items() if name.startswith("vtkFFD")}


def built_modules():
    return [name for name in MODULES if importlib.util.find_spec(f"subdivffd.{name}")]


@pytest.mark.parametrize("module_name", built_modules())
def test_every_wrapped_class_is_exported(module_name):
    classes = wrapped_classes(module_name)
    assert classes, f"subdivffd.{module_name} holds no vtkFFD class"
    for name, value in classes.items():
        assert name in subdivffd.__all__, f"{name} of {module_name} is not in subdivffd.__all__"
        assert getattr(subdivffd, name) is value


def test_move_control_points_is_exported():
    assert "vtkFFDMoveControlPoints" in subdivffd.__all__
    assert subdivffd.vtkFFDMoveControlPoints().IsA("vtkPolyDataAlgorithm")


def test_exported_names_exist_and_vtk_classes_come_from_the_modules():
    wrapped = {name for module_name in built_modules() for name in wrapped_classes(module_name)}
    assert len(subdivffd.__all__) == len(set(subdivffd.__all__))
    for name in subdivffd.__all__:
        assert hasattr(subdivffd, name), name
        if name.startswith("vtk"):
            assert name in wrapped, f"{name} is exported but no wrapped module has it"


def test_the_cgal_part_follows_the_build():
    has_cgal = importlib.util.find_spec("subdivffd.SubdivisionFFDControlMeshCGAL") is not None
    assert subdivffd.HAS_CGAL is has_cgal
    for name in ("vtkFFDBooleanUnion", "vtkFFDAutoControlMesh", "boolean_union",
                 "auto_control_mesh", "AutoControlMeshReport"):
        assert (name in subdivffd.__all__) is has_cgal
        if not has_cgal:
            with pytest.raises(ImportError, match="ControlMeshCGAL"):
                getattr(subdivffd, name)


def test_helpers_have_a_docstring_with_an_example():
    for name in subdivffd.__all__:
        value = getattr(subdivffd, name)
        if inspect.isfunction(value):
            assert "Examples" in (value.__doc__ or ""), f"subdivffd.{name} has no example"
