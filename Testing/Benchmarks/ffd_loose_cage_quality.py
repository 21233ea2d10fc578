# SPDX-License-Identifier: BSD-3-Clause
"""Loose-cage quality: how each binding mode keeps an object's surface under a non-rigid edit of
the box around it (issue 26's case), against vtkDeformPointSet (mean value coordinates).

Spot after one Loop subdivision in the 4 x 4 x 4 box of Examples/binding_modes.py, with its edit,
level 3, Limit on. For each binding: the largest edge stretch (deformed over rest length), the
largest and the 99.9th-percentile change of the dihedral angle between neighbouring triangles,
and the time of one update. Run from the project's root after its set-up:

    .venv/bin/python Testing/Benchmarks/ffd_loose_cage_quality.py [--scheme loop] [--resolution 40]
        [--object-level 1]

`--object-level` sets how many Loop subdivisions of spot the object gets (1, the issue's case;
0 and 2 show how the stretch changes with the object's own resolution).
"""
import argparse
import sys
import time
from pathlib import Path

import numpy as np
import pyvista as pv
from vtkmodules.vtkFiltersGeneral import vtkDeformPointSet

import subdivffd

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "Examples"))
import binding_modes  # noqa: E402  (the edit of the example)


def edges_and_pairs(faces):
    """The edges of a triangle mesh, and the pairs of triangles sharing an interior edge."""
    share = {}
    for f, tri in enumerate(faces):
        for u, v in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            share.setdefault((min(u, v), max(u, v)), []).append(f)
    edges = np.array(list(share.keys()))
    pairs = np.array([v for v in share.values() if len(v) == 2])
    return edges, pairs


def dihedral(points, faces, pairs):
    """Angle in degrees between the normals of each pair of neighbouring triangles."""
    a, b, c = (points[faces[:, i]] for i in range(3))
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=1)[:, None]
    cosine = np.clip((n[pairs[:, 0]] * n[pairs[:, 1]]).sum(1), -1.0, 1.0)
    return np.degrees(np.arccos(cosine))


def issue_case(path=str(ROOT.parent / "shared/data/spot.obj"), level=1):
    """Issue 26's case: the object (`level` Loop subdivisions of spot), its 4 x 4 x 4 box and the
    example's edit of the box."""
    obj = pv.read(path).clean().triangulate()
    obj = obj.subdivide(level, "loop") if level > 0 else obj
    control = subdivffd.primitive_control_mesh(obj, "box", segments=(4, 4, 4), margin=0.05)
    return obj, control, binding_modes.issue_edit(control, obj.length)


class Measure:
    """Largest edge stretch and the largest and 99.9th-percentile dihedral-angle change of a
    deformed copy of a triangle mesh."""

    def __init__(self, mesh):
        self.rest = np.asarray(mesh.points, float)
        self.faces = mesh.faces.reshape(-1, 4)[:, 1:]
        self.edges, self.pairs = edges_and_pairs(self.faces)
        self.length = np.linalg.norm(self.rest[self.edges[:, 0]] - self.rest[self.edges[:, 1]],
                                     axis=1)
        self.angle = dihedral(self.rest, self.faces, self.pairs)

    def __call__(self, points):
        stretch = np.linalg.norm(points[self.edges[:, 0]] - points[self.edges[:, 1]],
                                 axis=1) / self.length
        change = np.abs(dihedral(points, self.faces, self.pairs) - self.angle)
        return stretch.max(), change.max(), np.percentile(change, 99.9)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scheme", default="catmull-clark")
    parser.add_argument("--resolution", type=int, default=40)
    parser.add_argument("--object", default=str(ROOT.parent / "shared/data/spot.obj"))
    parser.add_argument("--object-level", type=int, default=1)
    args = parser.parse_args()

    obj, control, moved = issue_case(args.object, args.object_level)
    measure = Measure(obj)
    print(f"{obj.n_points} points, {args.scheme} level 3, box of {control.n_points} vertices")
    print(f"{'binding':28s} {'stretch':>8s} {'dihedral max':>13s} {'p99.9':>7s} {'update':>9s}")

    def report(name, points, seconds):
        stretch, worst, p999 = measure(points)
        print(f"{name:28s} {stretch:8.2f} {worst:12.1f}° {p999:6.1f}° {seconds * 1e3:7.0f} ms",
              flush=True)

    for binding in ("nearest", "blended", "volume"):
        options = {"volume_resolution": args.resolution} if binding == "volume" else {}
        bound = subdivffd.bind(obj, control, scheme=args.scheme, level=3, limit=True,
                               binding=binding, **options)
        bound.deform(control.points)  # the first update builds what updates keep
        start = time.perf_counter()
        points = np.asarray(bound.deform(moved).points, float)
        report(f"{binding} + Limit", points, time.perf_counter() - start)

    triangles = control.triangulate()
    mvc = vtkDeformPointSet()
    mvc.SetInputData(obj)
    mvc.SetControlMeshData(triangles)
    mvc.InitializeWeightsOn()
    mvc.Update()
    target = triangles.copy()
    target.points = moved
    mvc.SetControlMeshData(target)
    mvc.InitializeWeightsOff()
    start = time.perf_counter()
    mvc.Update()
    report("vtkDeformPointSet (MVC)", np.asarray(pv.wrap(mvc.GetOutput()).points, float),
           time.perf_counter() - start)


if __name__ == "__main__":
    main()
