# SPDX-License-Identifier: BSD-3-Clause
"""VTK plumbing of the pyvista helpers: errors and warnings as Python exceptions, progress bars,
running an algorithm, and wrapping inputs as pyvista meshes."""

import contextlib
import re
import sys
import warnings

import pyvista as pv
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPointSet, vtkPolyData

def _clean_vtk_message(text):
    """Strip the file/line header and object addresses from a VTK error or warning text."""
    text = re.sub(r"^\s*(ERROR|Warning|WARNING): In .*?, line \d+\s*", "", text)
    text = re.sub(r" \(0x[0-9a-fA-F]+\)", "", text)
    return text.strip()


class _VTKMessages:
    """Capture the errors and warnings of VTK algorithms and their executives.

    An observer on ``ErrorEvent`` or ``WarningEvent`` replaces VTK's default output, so
    nothing is printed to stderr while the capture is active. After the ``with`` block,
    :meth:`raise_if_failed` turns the warnings into Python warnings and the errors into one
    RuntimeError.
    """

    def __init__(self, *algorithms):
        self._subjects = [obj for alg in algorithms for obj in (alg, alg.GetExecutive())]
        self._observers = []
        self.errors = []
        self.warnings = []

    def __enter__(self):
        for subject in self._subjects:
            for event, callback in (
                (vtkCommand.ErrorEvent, self._on_error),
                (vtkCommand.WarningEvent, self._on_warning),
            ):
                self._observers.append((subject, subject.AddObserver(event, callback)))
        return self

    def __exit__(self, *exc_info):
        for subject, tag in self._observers:
            subject.RemoveObserver(tag)
        self._observers.clear()
        return False

    @calldata_type(VTK_STRING)
    def _on_error(self, caller, event, text):
        self.errors.append(_clean_vtk_message(text))

    @calldata_type(VTK_STRING)
    def _on_warning(self, caller, event, text):
        self.warnings.append(_clean_vtk_message(text))

    def raise_if_failed(self, action):
        """Emit the warnings; raise RuntimeError naming ``action`` if there were errors."""
        for text in self.warnings:
            warnings.warn(text, RuntimeWarning, stacklevel=4)
        if not self.errors:
            return
        # The executives only add "returned failure for request" after the filter's own text.
        specific = [text for text in self.errors if "returned failure for request" not in text]
        reasons = specific or [self.errors[0].splitlines()[0]]
        raise RuntimeError(f"{action} failed: " + "\n".join(reasons))


class _TextProgress:
    """Progress of a VTK algorithm as a plain line on stderr, when tqdm is not installed.

    Prints ``message: 0% .. 10% .. 100%`` as the algorithm's ``ProgressEvent`` goes by, one
    mark per tenth.
    """

    def __init__(self, algorithm, message):
        self._algorithm = algorithm
        self._message = message
        self._tag = None
        self._printed = -1

    def _on_progress(self, caller, event):
        tenth = min(10, int(10 * caller.GetProgress() + 1e-9))
        while self._printed < tenth:
            self._printed += 1
            prefix = f"{self._message}: " if self._printed == 0 else " .. "
            sys.stderr.write(f"{prefix}{10 * self._printed}%")
        sys.stderr.flush()

    def __enter__(self):
        self._tag = self._algorithm.AddObserver(vtkCommand.ProgressEvent, self._on_progress)
        return self

    def __exit__(self, *exc_info):
        self._algorithm.RemoveObserver(self._tag)
        if self._printed >= 0:
            sys.stderr.write("\n")
            sys.stderr.flush()
        return False


def _progress(algorithm, message, progress_bar):
    """Return a context that shows the progress of ``algorithm`` when ``progress_bar`` is true.

    The bar is pyvista's own, ``ProgressMonitor`` (the one ``progress_bar=True`` of pyvista's
    filters shows, drawn by tqdm); without tqdm, a plain line on stderr (:class:`_TextProgress`).
    """
    if not progress_bar:
        return contextlib.nullcontext()
    try:
        import tqdm  # noqa: F401
        from pyvista.core.utilities.observers import ProgressMonitor
    except ImportError:
        return _TextProgress(algorithm, message)
    return ProgressMonitor(algorithm, message=message)


def _run(algorithm, action, *upstream, progress_bar=False, message=None):
    """Update ``algorithm``; raise RuntimeError with the VTK error text if it fails.

    With ``progress_bar``, show the progress of ``algorithm`` (labelled ``message``, by default
    ``action``) while it runs, see :func:`_progress`.
    """
    label = message or action[:1].upper() + action[1:]
    with _VTKMessages(algorithm, *upstream) as messages:
        with _progress(algorithm, label, progress_bar):
            algorithm.Update()
    messages.raise_if_failed(action)


def _output_copy(algorithm):
    """Return a deep pyvista copy of an algorithm's output, independent of the pipeline."""
    return pv.wrap(algorithm.GetOutputDataObject(0)).copy(deep=True)


def _as_point_set(obj):
    """Wrap ``obj`` (pyvista mesh, VTK point set or (n, 3) points) as a pyvista point set."""
    try:
        mesh = pv.wrap(obj)
    except (NotImplementedError, TypeError, ValueError) as error:
        raise TypeError(
            f"cannot use {type(obj).__name__} as an object to deform: {error}"
        ) from error
    if not isinstance(mesh, vtkPointSet):
        raise TypeError(
            f"the object must be a point set (PolyData, UnstructuredGrid, StructuredGrid, "
            f"PointSet), got {type(mesh).__name__}; convert it first, e.g. with "
            "mesh.cast_to_unstructured_grid()"
        )
    return mesh


def _as_control_mesh(control):
    """Wrap ``control`` (pyvista or VTK polydata) as a pyvista PolyData."""
    if not isinstance(control, vtkPolyData):
        raise TypeError(
            f"the control mesh must be a pyvista.PolyData or vtkPolyData, got "
            f"{type(control).__name__}; a volume mesh gives one with mesh.extract_surface()"
        )
    return pv.wrap(control)
