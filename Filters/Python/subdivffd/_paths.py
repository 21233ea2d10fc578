# SPDX-License-Identifier: BSD-3-Clause
"""File names from a browser, kept inside the folder the editing app serves."""

from pathlib import Path, PurePosixPath, PureWindowsPath


class UnsafePathError(ValueError):
    """A file name from the page that would leave the served folder, or is not a file name."""


def resolve_inside(root, name):
    """Return the path of ``name`` inside the folder ``root``, or refuse it.

    Only relative names made of plain parts are taken: no absolute path (``/etc/passwd``,
    ``C:\\x``, ``\\\\host\\share``), no ``..`` part, no empty name, no home folder (``~``).
    Symbolic links are resolved: a name that is inside ``root`` as written but whose target
    is outside is refused too.

    Parameters
    ----------
    root : str or pathlib.Path
        The served folder.
    name : str
        The file name as typed in the page, relative to ``root``.

    Returns
    -------
    pathlib.Path
        The absolute, resolved path, inside ``root``.

    Raises
    ------
    UnsafePathError
        The name is empty, absolute, has a ``..`` part or leads outside ``root``.

    Examples
    --------
    >>> from subdivffd._paths import resolve_inside
    >>> resolve_inside("/srv/meshes", "parts/wing.vtp").as_posix()
    '/srv/meshes/parts/wing.vtp'
    >>> resolve_inside("/srv/meshes", "../secret.vtp")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    subdivffd._paths.UnsafePathError: '../secret.vtp' has a '..' part: give a file name ...
    """
    text = str(name).strip()
    if not text:
        raise UnsafePathError("no file name given")
    if text.startswith("~") or PurePosixPath(text).is_absolute() or \
            PureWindowsPath(text).drive or PureWindowsPath(text).is_absolute():
        raise UnsafePathError(f"{text!r} is an absolute path: give a file name inside the "
                              "served folder")
    parts = PureWindowsPath(text).parts  # splits on both / and \
    if ".." in parts:
        raise UnsafePathError(f"{text!r} has a '..' part: give a file name inside the served "
                              "folder")
    base = Path(root).resolve()
    path = (base / Path(*parts)).resolve()
    if path != base and base not in path.parents:
        raise UnsafePathError(f"{text!r} leads outside the served folder")
    return path
