# SPDX-License-Identifier: BSD-3-Clause
"""The ``ffd`` accessor: SubdivisionFFD as methods of every pyvista dataset.

pyvista finds it without ``import subdivffd``: the build (and an installed tree) holds the
distribution metadata ``subdivffd-<version>.dist-info`` next to the package, whose
``entry_points.txt`` names this module in pyvista's entry-point group ``pyvista.accessors``.
The first ``mesh.ffd`` on any pyvista dataset imports this module, which registers the
accessor with :func:`pyvista.register_dataset_accessor`; importing :mod:`subdivffd` does the
same.
"""

import pyvista as pv

from ._ffd import Binding, _scheme_name, control_surface, refine_control
from ._notebook import edit as _edit


@pv.register_dataset_accessor("ffd", pv.DataSet)
class FFDAccessor:
    """SubdivisionFFD methods on pyvista datasets, available as ``mesh.ffd.<method>``.

    pyvista loads it on the first ``mesh.ffd`` through the ``pyvista.accessors`` entry point
    of the ``subdivffd`` distribution, so no import is needed; importing :mod:`subdivffd`
    registers it too. Its methods are the package helpers with the dataset as the object (or,
    for :meth:`control_surface` and :meth:`refine_control`, as the control mesh).

    Parameters
    ----------
    mesh : pyvista.DataSet
        The dataset the accessor belongs to.

    Examples
    --------
    >>> import pyvista as pv
    >>> box = pv.Box(level=2, quads=True)
    >>> sphere = pv.Sphere(radius=0.7)
    >>> moved = box.points * [1.0, 1.0, 1.4]
    >>> taller = sphere.ffd.deform(box, moved, scheme="catmull-clark", level=2)
    >>> surface = box.ffd.control_surface("catmull-clark", level=2)
    """

    def __init__(self, mesh):
        self._mesh = mesh
        self._binding = None
        self._binding_key = None

    @property
    def binding(self):
        """subdivffd.Binding or None: the binding :meth:`deform` keeps and reuses."""
        return self._binding

    def bind(self, control, scheme="loop", level=3, limit=False, influence=None, *,
             binding="volume", blend_width=None, max_anchors=None, volume_resolution=None,
             volume_band=None, progress_bar=False):
        """Bind this mesh to the subdivision surface of ``control``.

        Parameters
        ----------
        control : pyvista.PolyData or vtkPolyData
            The control mesh at rest.
        scheme : str, default: "loop"
            Subdivision scheme, see :func:`subdivffd.control_surface`.
        level : int, default: 3
            Subdivision level.
        limit : bool, default: False
            Use the exact limit surface.
        influence : int, optional
            A control point whose influence to write as ``FFDInfluence``, see
            :func:`subdivffd.bind`.
        binding : str, default: "volume"
            ``"nearest"``, ``"blended"`` or ``"volume"`` (smooth in loose control meshes),
            see :func:`subdivffd.bind`, which also explains the other settings.
        blend_width, max_anchors : float, int, optional
            Blended binding's settings.
        volume_resolution, volume_band : int, float, optional
            Volume binding's settings.
        progress_bar : bool, default: False
            Show the progress of the subdivision and of the binding.

        Returns
        -------
        subdivffd.Binding
            The same as ``subdivffd.bind(mesh, control, scheme, level, limit, influence)``.

        Examples
        --------
        >>> import pyvista as pv
        >>> import subdivffd
        >>> box = pv.Box(level=2, quads=True)
        >>> binding = pv.Sphere(radius=0.7).ffd.bind(box, "catmull-clark", level=2)
        >>> same = binding.deform(box.points)
        """
        return Binding(self._mesh, control, scheme=scheme, level=level, limit=limit,
                       influence=influence, binding=binding, blend_width=blend_width,
                       max_anchors=max_anchors, volume_resolution=volume_resolution,
                       volume_band=volume_band, progress_bar=progress_bar)

    def deform(self, control, moved_control, scheme="loop", level=3, limit=False, *,
               binding="volume", progress_bar=False):
        """Return this mesh deformed from ``control`` to ``moved_control``.

        The binding is kept in the accessor and reused while this mesh, ``control`` (the same
        object, unmodified: compared by ``GetMTime()``) and the settings stay the same, so a
        loop over moved control meshes binds once.

        Parameters
        ----------
        control : pyvista.PolyData or vtkPolyData
            The control mesh at rest.
        moved_control : pyvista.PolyData, vtkPolyData or array_like
            The moved control mesh, or its ``(n, 3)`` points, see
            :meth:`subdivffd.Binding.deform`.
        scheme : str, default: "loop"
            Subdivision scheme.
        level : int, default: 3
            Subdivision level.
        limit : bool, default: False
            Use the exact limit surface.
        binding : str, default: "volume"
            ``"nearest"``, ``"blended"`` or ``"volume"``, see :func:`subdivffd.bind`.
        progress_bar : bool, default: False
            Show the progress of the binding (when it is made) and of the deformation.

        Returns
        -------
        pyvista.DataSet
            A new mesh of this mesh's type with moved points.

        Examples
        --------
        >>> import numpy as np
        >>> import pyvista as pv
        >>> import subdivffd
        >>> box = pv.Box(level=2, quads=True)
        >>> sphere = pv.Sphere(radius=0.7)
        >>> frames = [sphere.ffd.deform(box, box.points * [1.0, 1.0, 1.0 + 0.1 * step],
        ...                             scheme="catmull-clark", level=2)
        ...           for step in range(5)]
        """
        key = (
            self._mesh.GetMTime(),
            id(control),
            control.GetMTime(),
            _scheme_name(scheme),
            level,
            bool(limit),
            binding,
        )
        if key != self._binding_key:
            self._binding = self.bind(control, scheme=scheme, level=level, limit=limit,
                                      binding=binding, progress_bar=progress_bar)
            self._binding_key = key
        return self._binding.deform(moved_control, progress_bar=progress_bar)

    def control_surface(self, scheme="loop", level=3, limit=False, triangles=True, *,
                        progress_bar=False):
        """Return the subdivision surface of this mesh, taken as a control mesh.

        Parameters
        ----------
        scheme : str, default: "loop"
            Subdivision scheme.
        level : int, default: 3
            Subdivision level.
        limit : bool, default: False
            Use the exact limit surface.
        triangles : bool, default: True
            Output triangles; ``False`` gives the refined control mesh.
        progress_bar : bool, default: False
            Show the progress of the subdivision.

        Returns
        -------
        pyvista.PolyData
            See :func:`subdivffd.control_surface`.

        Examples
        --------
        >>> import pyvista as pv
        >>> import subdivffd
        >>> rounded = pv.Box(level=1, quads=True).ffd.control_surface("catmull-clark")
        """
        return control_surface(self._mesh, scheme, level, limit=limit, triangles=triangles,
                               progress_bar=progress_bar)

    def refine_control(self, scheme="loop", *, progress_bar=False):
        """Return this mesh, taken as a control mesh, refined once by ``scheme``.

        Parameters
        ----------
        scheme : str, default: "loop"
            Subdivision scheme.
        progress_bar : bool, default: False
            Show the progress of the refinement.

        Returns
        -------
        pyvista.PolyData
            The level-1 polygons of the scheme, see :func:`subdivffd.refine_control`.

        Examples
        --------
        >>> import pyvista as pv
        >>> import subdivffd
        >>> finer = pv.Box(level=1, quads=True).clean().ffd.refine_control("catmull-clark")
        >>> finer.n_points
        98
        """
        return refine_control(self._mesh, scheme, progress_bar=progress_bar)

    def edit(self, control=None, *, scheme="catmull-clark", level=3, limit=False,
             binding="volume", root=None, rendering="server", height="640px"):
        """Edit this mesh's control mesh in a Jupyter cell: drag control points, watch it follow.

        The editor of ``python -m subdivffd.app`` inline, through pyvista's trame backend.
        Needs the packages of the trame app (``Scripts/app-requirements.txt``).

        Parameters
        ----------
        control : pyvista.PolyData, optional
            The control mesh; by default a box around this mesh.
        scheme, level, limit, binding
            The binding's settings, see :class:`subdivffd.CageEditor`.
        root : str or pathlib.Path, optional
            The folder the page's file names are relative to (default: the working folder).
        rendering : str, default: "server"
            ``"server"``, ``"local"`` (vtk.js, view only) or ``"both"``.
        height : str, default: "640px"
            The height of the cell's iframe.

        Returns
        -------
        subdivffd._notebook.EditSession
            Shown as the editor; ``.control`` and ``.deformed`` are the edited control mesh
            and object, see :func:`subdivffd.edit`.

        Examples
        --------
        In a notebook cell:

        >>> import pyvista as pv
        >>> session = pv.Sphere().ffd.edit()  # doctest: +SKIP
        >>> session  # doctest: +SKIP
        """
        return _edit(self._mesh, control, scheme=scheme, level=level, limit=limit,
                    binding=binding, root=root, rendering=rendering, height=height)

    def boolean_union(self, other, remove_slivers=True):
        """Return the union of this closed mesh and ``other``, as one closed control mesh.

        Needs the CGAL module of the build (``subdivffd.HAS_CGAL``).

        Parameters
        ----------
        other : pyvista.PolyData or vtkPolyData
            The second closed surface.
        remove_slivers : bool, default: True
            Remove the slivers along the intersection curve, see
            :func:`subdivffd.boolean_union`.

        Returns
        -------
        pyvista.PolyData
            The same as ``subdivffd.boolean_union(mesh, other, remove_slivers)``.

        Examples
        --------
        >>> import subdivffd
        >>> body = subdivffd.primitive_control_mesh(bounds=(-1, 1, -1, 1, -1, 1))
        >>> arm = subdivffd.primitive_control_mesh(bounds=(0.5, 2.5, -0.5, 0.5, -0.5, 0.5))
        >>> union = body.ffd.boolean_union(arm)
        >>> union.n_open_edges
        0
        """
        from . import boolean_union

        return boolean_union(self._mesh, other, remove_slivers=remove_slivers)

    def auto_control_mesh(self, target_vertices=200, alpha=0.05, offset=0.02, attempts=4,
                          single_component=False, report=False):
        """Return a coarse closed control mesh around this dataset (alpha wrap, simplification).

        Needs the CGAL module of the build (``subdivffd.HAS_CGAL``).

        Parameters
        ----------
        target_vertices : int, default: 200
            The largest number of vertices.
        alpha : float, default: 0.05
            Gaps narrower than about ``alpha`` times the bounding-box diagonal are closed over.
        offset : float, default: 0.02
            Distance of the wrap from the object, relative to the diagonal.
        attempts : int, default: 4
            Wraps to try, doubling alpha each time.
        single_component : bool, default: False
            Retry until the control mesh is one connected surface.
        report : bool, default: False
            Also return a :class:`subdivffd.AutoControlMeshReport`.

        Returns
        -------
        pyvista.PolyData or tuple
            See :func:`subdivffd.auto_control_mesh`.

        Examples
        --------
        >>> import pyvista as pv
        >>> import subdivffd
        >>> cloud = pv.PolyData(pv.Sphere(radius=0.5).points)
        >>> cage = cloud.ffd.auto_control_mesh(target_vertices=40, alpha=0.3)
        >>> cage.n_points <= 40, cage.is_manifold
        (True, True)
        """
        from . import auto_control_mesh

        return auto_control_mesh(self._mesh, target_vertices=target_vertices, alpha=alpha,
                                 offset=offset, attempts=attempts,
                                 single_component=single_component, report=report)
