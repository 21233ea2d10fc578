# SPDX-License-Identifier: BSD-3-Clause
"""The control-mesh check as a Python function: works with plain VTK, pyvista optional."""

from dataclasses import dataclass, field

from vtkmodules.vtkCommonDataModel import vtkPolyData

from .SubdivisionFFDControlMesh import vtkFFDCheckControlMesh


def _ids(array):
    return [int(array.GetValue(i)) for i in range(array.GetNumberOfTuples())]


@dataclass
class ControlMeshReport:
    """What :func:`check_control_mesh` found; ``ok`` is True for a valid control mesh.

    Face ids are cell ids of the mesh; point ids index its points.
    """

    ok: bool
    closed: bool
    euler_characteristic: int
    n_faces: int
    n_edges: int
    n_boundary_edges: int
    n_pieces: int
    non_manifold_edges: list = field(default_factory=list)
    bow_tie_vertices: list = field(default_factory=list)
    inconsistent_faces: list = field(default_factory=list)
    degenerate_faces: list = field(default_factory=list)
    non_finite_points: list = field(default_factory=list)
    duplicate_points: list = field(default_factory=list)
    inward_faces: list = field(default_factory=list)
    text: str = ""

    def __str__(self):
        return self.text


def check_control_mesh(mesh):
    """Check that a polygonal mesh is a valid control mesh and list every problem.

    Runs ``vtkFFDCheckControlMesh``: every edge in one or two faces, one fan of faces around
    every vertex, consistent orientation, outward normals on closed pieces, no degenerate face
    (fewer than 3 points, a repeated point, an id out of range, zero area), finite coordinates,
    shared points.

    Parameters
    ----------
    mesh : pyvista.PolyData or vtkPolyData
        The control mesh to check.

    Returns
    -------
    ControlMeshReport
        ``ok``, ``closed``, ``euler_characteristic`` (points used minus edges plus faces: 2
        for a sphere-like closed mesh, 0 for a torus or an open tube), counts, the lists
        ``non_manifold_edges`` (point-id pairs), ``bow_tie_vertices``,
        ``inconsistent_faces``, ``degenerate_faces``, ``non_finite_points``,
        ``duplicate_points``, ``inward_faces``, and the readable ``text`` (also ``str()``).

    Examples
    --------
    >>> import pyvista as pv
    >>> import subdivffd
    >>> report = subdivffd.check_control_mesh(pv.Box(level=1, quads=True).clean())
    >>> report.ok, report.closed, report.euler_characteristic
    (True, True, 2)
    >>> points = [[0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [1.0, 0, 0], [1.0, 1, 0]]
    >>> unshared = pv.PolyData(points, faces=[3, 0, 1, 2, 3, 3, 4, 2])
    >>> subdivffd.check_control_mesh(unshared).duplicate_points
    [3]
    """
    if not isinstance(mesh, vtkPolyData):
        raise TypeError(
            f"the control mesh must be a pyvista.PolyData or vtkPolyData, got "
            f"{type(mesh).__name__}"
        )
    check = vtkFFDCheckControlMesh()
    check.SetInputData(mesh)
    check.Update()
    edges = check.GetNonManifoldEdges()
    return ControlMeshReport(
        ok=bool(check.GetValid()),
        closed=bool(check.GetClosed()),
        euler_characteristic=int(check.GetEulerCharacteristic()),
        n_faces=int(check.GetNumberOfFaces()),
        n_edges=int(check.GetNumberOfEdges()),
        n_boundary_edges=int(check.GetNumberOfBoundaryEdges()),
        n_pieces=int(check.GetNumberOfPieces()),
        non_manifold_edges=[
            (int(edges.GetComponent(i, 0)), int(edges.GetComponent(i, 1)))
            for i in range(edges.GetNumberOfTuples())
        ],
        bow_tie_vertices=_ids(check.GetBowTieVertices()),
        inconsistent_faces=_ids(check.GetInconsistentFaces()),
        degenerate_faces=_ids(check.GetDegenerateFaces()),
        non_finite_points=_ids(check.GetNonFinitePoints()),
        duplicate_points=_ids(check.GetDuplicatePoints()),
        inward_faces=_ids(check.GetInwardFaces()),
        text=check.GetReport(),
    )
