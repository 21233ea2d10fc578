# SPDX-License-Identifier: BSD-3-Clause
"""Adaptive refinement of a bound object under its deformation (vtkFFDAdaptiveRefine)."""

import math
import operator

import pyvista as pv

from .SubdivisionFFDFilters import vtkFFDAdaptiveRefine
from ._ffd import _make_surface_filter
from ._vtk import _run


class AdaptiveRefinement:
    """Deform a :class:`Binding`'s object and refine it where the deformation is finer than it.

    A multiresolution edit can sculpt detail finer than the object's mesh: a coarse object then
    shows a few moved vertices and flat facets. :meth:`deform` moves the object like
    :meth:`Binding.deform` and splits its triangles, polygons and lines where an edge's deformed
    midpoint lies farther than ``tolerance`` (a fraction of the object's diagonal) from the
    midpoint of its deformed ends, without cracks. New points are bound like the others.

    Parameters
    ----------
    binding : Binding
        The bound object, from :func:`bind` with ``binding="nearest"`` or ``"blended"`` (Limit
        off): refinement reads the anchors of a facet binding; the volume default has none.
    tolerance : float, default: 1e-3
        How far, as a fraction of the diagonal of the object at rest, an edge's deformed
        midpoint may lie from the midpoint of its deformed ends. Positive.
    maximum_level : int, default: 4
        The most times an input edge is halved, 0 to 10.
    coarsen : bool, default: False
        Refine the input mesh anew on every call (regions a previous edit refined go back to
        the input mesh where the current one is flat). By default refinement is only added,
        so every call keeps the points of the one before.

    Attributes
    ----------
    refine_filter : vtkFFDAdaptiveRefine
        The filter; it keeps the refinement and the bindings of the new points between calls
        (``GetNumberOfBoundPoints()`` counts the bindings).

    Examples
    --------
    >>> import numpy as np
    >>> import pyvista as pv
    >>> import subdivffd
    >>> box = pv.Box(level=0, quads=True).scale(1.3).clean()
    >>> fine_box = subdivffd.refine_control(subdivffd.refine_control(box, "catmull-clark"),
    ...                                     "catmull-clark")
    >>> sphere = pv.Sphere(radius=1.0, theta_resolution=20, phi_resolution=20)
    >>> binding = subdivffd.bind(sphere, fine_box, "catmull-clark", level=2, binding="nearest")
    >>> moved = fine_box.points.copy()
    >>> moved[np.argmax(moved[:, 0]), 0] += 0.5
    >>> refinement = subdivffd.AdaptiveRefinement(binding)
    >>> bumped = refinement.deform(moved)
    >>> bool(bumped.n_points > sphere.n_points)
    True
    """

    def __init__(self, binding, tolerance=1e-3, maximum_level=4, coarsen=False):
        self._binding = binding
        self._bound = binding.bound
        self._surface_filter = _make_surface_filter(binding.scheme, binding.level, binding.limit)
        self.refine_filter = vtkFFDAdaptiveRefine()
        self.refine_filter.SetInputData(self._bound)
        self.refine_filter.SetSurfaceConnection(self._surface_filter.GetOutputPort())
        self.refine_filter.SetRestSurfaceData(binding.surface)
        self.tolerance = tolerance
        self.maximum_level = maximum_level
        self.coarsen = coarsen

    @property
    def tolerance(self):
        """float: the tolerance, a fraction of the object's diagonal at rest."""
        return self.refine_filter.GetTolerance()

    @tolerance.setter
    def tolerance(self, value):
        value = float(value)
        if not (value > 0.0 and math.isfinite(value)):
            raise ValueError(f"tolerance must be a positive, finite number, got {value!r}")
        self.refine_filter.SetTolerance(value)

    @property
    def maximum_level(self):
        """int: the most times an input edge is halved."""
        return self.refine_filter.GetMaximumLevel()

    @maximum_level.setter
    def maximum_level(self, value):
        value = operator.index(value)
        if not 0 <= value <= 10:
            raise ValueError(f"maximum_level must be between 0 and 10, got {value}")
        self.refine_filter.SetMaximumLevel(value)

    @property
    def coarsen(self):
        """bool: whether every call refines the input mesh anew."""
        return bool(self.refine_filter.GetCoarsen())

    @coarsen.setter
    def coarsen(self, value):
        self.refine_filter.SetCoarsen(bool(value))

    def deform(self, moved_control, *, progress_bar=False):
        """Return the object deformed by ``moved_control`` and refined where it bends.

        Parameters
        ----------
        moved_control : pyvista.PolyData, vtkPolyData or array_like
            The moved control mesh (the connectivity of the binding's control mesh) or its
            ``(n, 3)`` points, as for :meth:`Binding.deform`.
        progress_bar : bool, default: False
            Show the progress of the refinement.

        Returns
        -------
        pyvista.DataSet
            A new mesh of the object's type: the input's points first (same ids), then the new
            ones; the refined cells, each with its input cell's arrays; the point arrays
            interpolated, and the binding arrays (``FFDTriangle``, ``FFDBarycentric``,
            ``FFDLocal``) and ``FFDSignature`` of every point kept, so it can be saved and
            deformed later by vtkFFDDeform or ParaView's FFD Deform.

        Raises
        ------
        ValueError, RuntimeError
            As :meth:`Binding.deform` for a moved control mesh that does not fit; RuntimeError
            with the filter's message for anything the filter refuses.
        """
        moved_input = self._binding._moved_control_input(moved_control)
        self._surface_filter.SetInputData(moved_input)
        moved_input.Modified()
        _run(self.refine_filter, "refining the deformed object", self._surface_filter,
             progress_bar=progress_bar)
        return pv.wrap(self.refine_filter.GetOutputDataObject(0)).copy(deep=True)

    def __repr__(self):
        return (
            f"AdaptiveRefinement(tolerance={self.tolerance}, maximum_level={self.maximum_level}, "
            f"coarsen={self.coarsen}, {self.refine_filter.GetNumberOfBoundPoints()} points bound)"
        )
