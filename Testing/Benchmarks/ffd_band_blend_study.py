# SPDX-License-Identifier: BSD-3-Clause
"""How wide must a blend band be to stop the nearest-point rule's tears?

A blended binding: each object point bound to the nearest points of the surface
regions within a band ``d < (1 + w) d0`` of its nearest distance ``d0``, with weights falling
smoothly to zero at the band's edge, a fixed maximum number of anchors, and on the issue's spot
edit a maximum edge stretch within 1.5x that of vtkDeformPointSet (mean value coordinates) and no
edge stretched more than 1.5x the MVC result.

This study measures the best such a blend can do, before any cap on the anchors: every triangle
of the level-3 Loop surface is an anchor (its point nearest to the object point, found by
projecting onto the triangle's plane and clamping the barycentric weights, which is continuous),
weighted by its area times a falloff of ``t = (d - d0) / (w d0)``. Each anchor alone reproduces
the point exactly at rest (the paper's frame, eqs. 1-8), so the blend keeps identity and rigid
motion, and it is a continuous function of the rest position by construction. Whatever a
capped, faster implementation does, it cannot be smoother than this.

Run after the build (numpy from Debian):

    PYTHONPATH=build/lib/python3.11/site-packages /usr/bin/python3 \\
        Testing/Benchmarks/ffd_band_blend_study.py [--widths 0.3,1,3] [--falloff quartic]

It prints, for the nearest rule and each band width: the largest edge stretch |e'| / |e|, the
number of edges stretched more than 1.5x the MVC result, and the number of anchors a point
would need. Uses ``../shared/data/spot.obj`` when present, else a generated ellipsoid.
"""

import argparse
import os
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersGeneral import vtkDeformPointSet, vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOGeometry import vtkOBJReader
from vtkmodules.vtkCommonTransforms import vtkTransform

import subdivffd

SPOT = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data", "spot.obj")
FALLOFFS = {
    "quartic": lambda t: (1.0 - t * t) ** 2,
    "smoothstep": lambda t: 1.0 - t * t * (3.0 - 2.0 * t),
    "linear": lambda t: 1.0 - t,
}


def load_object():
    """Spot (duplicates merged, triangles), or an ellipsoid when the shared data is absent."""
    if os.path.exists(SPOT):
        reader = vtkOBJReader()
        reader.SetFileName(SPOT)
        source, name = reader, "spot"
    else:
        sphere = vtkSphereSource()
        sphere.SetThetaResolution(60)
        sphere.SetPhiResolution(40)
        scale = vtkTransform()
        scale.Scale(1.0, 0.7, 0.5)
        source = vtkTransformPolyDataFilter()
        source.SetInputConnection(sphere.GetOutputPort())
        source.SetTransform(scale)
        name = "generated ellipsoid"
    clean = vtkCleanPolyData()
    clean.SetInputConnection(source.GetOutputPort())
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(clean.GetOutputPort())
    triangles.Update()
    mesh = vtkPolyData()
    mesh.CopyStructure(triangles.GetOutput())
    return mesh, name


def issue_edit(control, diagonal):
    """The issue's edit: the top 20 % of control points (by y) move 10 % of the object's
    diagonal along +x, then the lowest 20 % by x turn 15 degrees about the x-parallel axis
    through their centroid."""
    rest = vtk_to_numpy(control.GetPoints().GetData()).astype(float)
    moved = rest.copy()
    count = int(0.2 * len(rest))
    moved[np.argsort(rest[:, 1])[-count:], 0] += 0.1 * diagonal
    low = np.argsort(rest[:, 0])[:count]
    centre = moved[low].mean(axis=0)
    angle = np.radians(15.0)
    turn = np.array(
        [[1, 0, 0], [0, np.cos(angle), -np.sin(angle)], [0, np.sin(angle), np.cos(angle)]]
    )
    moved[low] = (moved[low] - centre) @ turn.T + centre
    result = vtkPolyData()
    result.DeepCopy(control)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(moved, deep=True))
    result.SetPoints(points)
    return result


def edge_stretch(mesh, deformed):
    rest = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    faces = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    edges = np.unique(np.sort(edges, axis=1), axis=0)
    length = np.linalg.norm(rest[edges[:, 0]] - rest[edges[:, 1]], axis=1)
    return np.linalg.norm(deformed[edges[:, 0]] - deformed[edges[:, 1]], axis=1) / length


def surface(control):
    filter = subdivffd.vtkFFDControlSurface()
    filter.SetInputData(control)
    filter.SetSchemeToLoop()
    filter.SetLevel(3)
    filter.Update()
    return filter.GetOutput()


class Triangles:
    """The corners, normals and areas of a surface's triangles as numpy arrays."""

    def __init__(self, surface):
        self.Points = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
        self.Normals = vtk_to_numpy(surface.GetPointData().GetArray("Normals")).astype(float)
        self.Corners = vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        a, b, c = (self.Points[self.Corners[:, k]] for k in range(3))
        self.Areas = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)

    def feet(self, x):
        """Barycentric weights of x's clamped projection onto every triangle."""
        a, b, c = (self.Points[self.Corners[:, k]] for k in range(3))
        e1, e2, d = b - a, c - a, x - a
        d11, d12, d22 = (e1 * e1).sum(1), (e1 * e2).sum(1), (e2 * e2).sum(1)
        p1, p2 = (d * e1).sum(1), (d * e2).sum(1)
        det = d11 * d22 - d12 * d12
        v = (d22 * p1 - d12 * p2) / det
        w = (d11 * p2 - d12 * p1) / det
        weights = np.clip(np.stack([1.0 - v - w, v, w], axis=1), 0.0, None)
        return weights / weights.sum(axis=1, keepdims=True)

    def frames(self, chosen, weights):
        """Anchor q and frame matrix [U V W] (paper eqs. 1-3) on triangles `chosen`."""
        corners = self.Corners[chosen]
        v = [self.Points[corners[:, k]] for k in range(3)]
        n = sum(weights[:, k : k + 1] * self.Normals[corners[:, k]] for k in range(3))
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        q = sum(weights[:, k : k + 1] * v[k] for k in range(3))
        return q, np.stack([v[1] - v[0], v[2] - v[0], n], axis=-1)


def band_blend(points, rest, moved, width, falloff):
    """Deformed points of the uncapped blend, and the mean number of anchors per point."""
    result = np.empty_like(points)
    anchors = 0
    for i, x in enumerate(points):
        weights = rest.feet(x)
        corners = rest.Corners
        q = sum(weights[:, k : k + 1] * rest.Points[corners[:, k]] for k in range(3))
        distance = np.linalg.norm(x - q, axis=1)
        nearest = distance.min()
        t = (distance - nearest) / (width * nearest)
        chosen = np.nonzero(t < 1.0)[0]
        blend = rest.Areas[chosen] * falloff(t[chosen])
        q0, frame0 = rest.frames(chosen, weights[chosen])
        local = np.linalg.solve(frame0, (x - q0)[..., None])
        q1, frame1 = moved.frames(chosen, weights[chosen])
        placed = q1 + (frame1 @ local)[..., 0]
        result[i] = (blend[:, None] * placed).sum(axis=0) / blend.sum()
        anchors += len(chosen)
    return result, anchors / len(points)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--widths", default="0.3,1,2,3", help="band widths w, comma-separated")
    parser.add_argument("--falloff", default="quartic", choices=sorted(FALLOFFS))
    options = parser.parse_args()

    mesh, name = load_object()
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    diagonal = np.linalg.norm(points.max(axis=0) - points.min(axis=0))
    box = subdivffd.vtkFFDPrimitiveControlMesh()
    box.SetInputData(mesh)
    box.SetResolution(4, 4, 4)
    box.SetMargin(0.05)
    triangulate = vtkTriangleFilter()
    triangulate.SetInputConnection(box.GetOutputPort())
    triangulate.Update()
    control = vtkPolyData()
    control.DeepCopy(triangulate.GetOutput())
    moved = issue_edit(control, diagonal)

    mvc = vtkDeformPointSet()
    mvc.SetInputData(mesh)
    mvc.SetControlMeshData(control)
    mvc.InitializeWeightsOn()
    mvc.Update()
    mvc.SetControlMeshData(moved)
    mvc.InitializeWeightsOff()
    mvc.Update()
    reference = edge_stretch(mesh, vtk_to_numpy(mvc.GetOutput().GetPoints().GetData()))

    rest_surface, moved_surface = surface(control), surface(moved)
    bind = subdivffd.vtkFFDBind()
    bind.SetInputData(mesh)
    bind.SetSurfaceData(rest_surface)
    deform = subdivffd.vtkFFDDeform()
    deform.SetInputConnection(bind.GetOutputPort())
    deform.SetSurfaceData(moved_surface)
    deform.Update()
    nearest = edge_stretch(mesh, vtk_to_numpy(deform.GetOutput().GetPoints().GetData()))

    print(
        f"{name}: {len(points)} points, {len(reference)} edges; control box "
        f"{control.GetNumberOfPoints()} points; Loop level 3, "
        f"{rest_surface.GetNumberOfPolys()} triangles; falloff {options.falloff}"
    )
    print(f"{'binding':<28} {'max stretch':>11} {'> 1.5x MVC':>10} {'anchors/pt':>10} {'s':>5}")
    print(f"{'vtkDeformPointSet (MVC)':<28} {reference.max():11.3f} {'-':>10} {'-':>10}")
    print(f"{'nearest (the paper)':<28} {nearest.max():11.3f} "
          f"{int((nearest > 1.5 * reference).sum()):10d} {1:10d}")
    rest, after = Triangles(rest_surface), Triangles(moved_surface)
    for width in (float(w) for w in options.widths.split(",")):
        start = time.time()
        blended, anchors = band_blend(points, rest, after, width, FALLOFFS[options.falloff])
        stretch = edge_stretch(mesh, blended)
        print(f"{'band blend, w = %g' % width:<28} {stretch.max():11.3f} "
              f"{int((stretch > 1.5 * reference).sum()):10d} {anchors:10.0f} "
              f"{time.time() - start:5.0f}")
    print(f"targets: max stretch <= {1.5 * reference.max():.3f} (1.5x MVC) and 0 edges > 1.5x MVC")


if __name__ == "__main__":
    main()
