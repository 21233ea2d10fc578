# SPDX-License-Identifier: BSD-3-Clause
"""Cost of the volume binding (issue 26, target 3): a dense sphere of about 1M points in a box
of 98 vertices and in one of 1,946 (4 and 18 segments a side, Catmull-Clark level 3, Limit on),
bind time, update time (a new edit every update, so no cache hit is timed) and bytes a point,
against the nearest binding in the same run; then the grid-resolution frontier on issue 26's
case (quality against bind and update time). Run from the project's root after its set-up:

    .venv/bin/python Testing/Benchmarks/ffd_volume_cost.py [--points 1000000] [--updates 5]
        [--threads]

--threads runs on VTK's STDThread SMP backend (every core) instead of the default Sequential.
"""
import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import pyvista as pv

import subdivffd

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT))
import ffd_loose_cage_quality as quality  # noqa: E402


def timed(call, *args, **kwargs):
    """``call(*args, **kwargs)`` and the seconds it took."""
    start = time.perf_counter()
    result = call(*args, **kwargs)
    return result, time.perf_counter() - start


def cost_rows(points, updates):
    side = int(round(np.sqrt(points)))
    sphere = pv.Sphere(radius=1.0, theta_resolution=side, phi_resolution=side)
    print(f"\n{sphere.n_points} points; update = median of {updates} edits")
    print(f"{'cage':>10s} {'binding':>8s} {'bind s':>8s} {'update ms':>10s} {'B/point':>8s}")
    for segments in (4, 18):
        control = subdivffd.primitive_control_mesh(sphere, "box", segments=(segments,) * 3,
                                                   margin=0.05)
        for binding in ("nearest", "volume"):
            bound, bind_time = timed(subdivffd.bind, sphere, control, scheme="catmull-clark",
                                     level=3, limit=True, binding=binding)
            arrays = [bound.bound.point_data[name] for name in bound.bound.point_data.keys()
                      if name.startswith("FFD")]
            per_point = sum(a.nbytes for a in arrays) / sphere.n_points
            deform = bound.deform_filter
            surface = bound.surface_filter
            rest = np.asarray(control.points, float)
            seconds = []
            for k in range(updates + 1):
                moved = control.copy()
                moved.points = rest * (1.0 + 0.01 * (k + 1) * np.array([1.0, -0.5, 0.3]))
                surface.SetInputData(moved)
                _, t = timed(deform.Update)
                if k:
                    seconds.append(t)
            print(f"{control.n_points:10d} {binding:>8s} {bind_time:8.2f} "
                  f"{statistics.median(seconds) * 1e3:10.1f} {per_point:8.0f}", flush=True)


def frontier():
    print("\nresolution frontier on issue 26's case (Catmull-Clark level 3, Limit on)")
    obj, control, moved = quality.issue_case()
    measure = quality.Measure(obj)
    print(f"{'resolution':>10s} {'deep nodes':>10s} {'bind s':>7s} {'update ms':>10s} "
          f"{'stretch':>8s} {'dihedral':>9s} {'p99.9':>7s}")
    for resolution in (16, 24, 32, 40, 56):
        bound, bind_time = timed(subdivffd.bind, obj, control, scheme="catmull-clark", level=3,
                                 limit=True, binding="volume", volume_resolution=resolution)
        bound.deform(control.points)
        deformed, update = timed(bound.deform, moved)
        deep = int(np.sum(bound.bound.field_data["FFDVolumeDeep"]))
        stretch, worst, p999 = measure(np.asarray(deformed.points, float))
        print(f"{resolution:10d} {deep:10d} {bind_time:7.2f} {update * 1e3:10.0f} "
              f"{stretch:8.2f} {worst:8.1f}° {p999:6.1f}°", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=1000000)
    parser.add_argument("--updates", type=int, default=5)
    parser.add_argument("--threads", action="store_true")
    parser.add_argument("--no-frontier", action="store_true")
    args = parser.parse_args()
    if args.threads:
        from vtkmodules.vtkCommonCore import vtkSMPTools
        vtkSMPTools.SetBackend("STDThread")
        print(f"{vtkSMPTools.GetEstimatedNumberOfThreads()} threads")
    if not args.no_frontier:
        frontier()
    cost_rows(args.points, args.updates)


if __name__ == "__main__":
    main()
