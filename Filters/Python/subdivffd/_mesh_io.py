# SPDX-License-Identifier: BSD-3-Clause
"""Reading an object and a control mesh from files for the editing app, with plain errors."""

import pyvista as pv
from vtkmodules.vtkCommonDataModel import vtkPointSet, vtkPolyData


class MeshFileError(ValueError):
    """A file that cannot be used as an object or a control mesh; the message says why."""


def read_mesh(path):
    """Read ``path`` with pyvista (``.vtp``, ``.vtu``, ``.stl``, ``.obj``, ``.ply``, ...).

    A multiblock file is combined into one mesh.

    Parameters
    ----------
    path : str or pathlib.Path
        The file.

    Returns
    -------
    pyvista.DataSet
        What the file holds.

    Raises
    ------
    MeshFileError
        The file is missing, its format unknown, or VTK's reader failed or read nothing.
    """
    try:
        mesh = pv.read(str(path))
    except FileNotFoundError:
        raise MeshFileError(f"{path}: no such file") from None
    except Exception as error:  # pyvista and VTK readers raise many kinds  # noqa: BLE001
        raise MeshFileError(f"{path}: cannot be read ({error})") from None
    if isinstance(mesh, pv.MultiBlock):
        mesh = mesh.combine()
    if mesh is None or mesh.n_points == 0:
        raise MeshFileError(f"{path}: the file holds no points (empty or not a mesh file)")
    return mesh


def read_object(path):
    """Read an object to deform: any point set (a surface, a volume mesh, a point cloud).

    Parameters
    ----------
    path : str or pathlib.Path
        The file, see :func:`read_mesh`.

    Returns
    -------
    pyvista.DataSet
        A point set; an image or rectilinear grid is cast to an UnstructuredGrid.

    Raises
    ------
    MeshFileError
        See :func:`read_mesh`.
    """
    mesh = read_mesh(path)
    if not isinstance(mesh, vtkPointSet):
        mesh = mesh.cast_to_unstructured_grid()
    return mesh


def read_control(path):
    """Read a control mesh: polygons with shared points.

    Parameters
    ----------
    path : str or pathlib.Path
        The file, see :func:`read_mesh`.

    Returns
    -------
    pyvista.PolyData
        The surface of what the file holds, its duplicated points merged (``clean()``).

    Raises
    ------
    MeshFileError
        See :func:`read_mesh`; also when the file has no polygons.
    """
    mesh = read_mesh(path)
    if not isinstance(mesh, vtkPolyData):
        mesh = mesh.extract_surface()
    if mesh.GetNumberOfPolys() == 0:
        raise MeshFileError(f"{path}: a control mesh needs polygons, the file has none")
    return mesh.clean()
