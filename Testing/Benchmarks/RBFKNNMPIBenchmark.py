# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Both filters on 1 to N MPI ranks, with what their halos cost (not run by the tests).

  python3 Testing/Benchmarks/RBFKNNMPIBenchmark.py [--ranks 1,2,4,8,16] [--points 1000000]
      [--pvbatch pvbatch] [--mpiexec mpiexec]

For each rank count it starts `mpiexec -n N pvbatch --mpi --symmetric` on this script.
Every rank generates the same noisy bumpy sphere and keeps its piece, partitioned two
ways: spatially (recursive coordinate bisection, the kd-tree cuts that
RedistributeDataSet makes) and in file order (the points in random order, cut into
contiguous chunks, as a reader's pieces are). Then, between barriers, one smoothing
iteration (k = 25) and a 400^3 decimation; the table gives the slowest rank's time and,
per rank, the points, the halo points received (mean, max, and the mean against the
rank's own points), the messages sent (mean, max) and the bytes sent (mean). More
ranks than cores are fine for the counts; the times are then only indicative.
"""
import argparse
import os
import subprocess
import sys
import time


def cloud(n):
    """The benchmark's cloud, the same on every rank: a bumpy sphere with 0.5% noise,
    in random order."""
    import numpy as np
    rng = np.random.default_rng(7)
    u = rng.uniform(-1.0, 1.0, n)
    v = rng.uniform(0.0, 2.0 * np.pi, n)
    s = np.sqrt(1.0 - u * u)
    r = 1.0 + 0.05 * np.sin(6 * v) * s + rng.normal(0.0, 0.005, n)
    return np.column_stack((r * s * np.cos(v), r * s * np.sin(v), r * u))


def bisect(points, ids, parts):
    """Recursive coordinate bisection of `ids` into `parts` pieces of sizes in
    proportion, cutting the longest side of each piece's box."""
    import numpy as np
    if parts == 1:
        return [ids]
    box = points[ids]
    axis = int(np.argmax(box.max(axis=0) - box.min(axis=0)))
    order = ids[np.argsort(box[:, axis], kind="stable")]
    left = parts // 2
    cut = len(order) * left // parts
    return bisect(points, order[:cut], left) + bisect(points, order[cut:], parts - left)


def piece(points, rank, size, spatial):
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    n = len(points)
    if spatial:
        mine = np.sort(bisect(points, np.arange(n), size)[rank])
    else:
        mine = np.arange(n * rank // size, n * (rank + 1) // size)
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points[mine]), deep=True))
    data = vtkPolyData()
    data.SetPoints(vtk_points)
    return data


def child(args):
    import paraview.simple  # noqa: F401 (without it pvbatch --mpi hangs at exit)
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    from rbfknn import vtkGridDecimatePoints, vtkRBFKNNSmoothFilter
    controller = vtkMultiProcessController.GetGlobalController()
    rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    points = cloud(args.points)
    for spatial in (True, False):
        data = piece(points, rank, size, spatial)
        smooth = vtkRBFKNNSmoothFilter()
        smooth.SetMappingModeToDistance()  # the paper's mapping, as Parallel.md's tables
        decimate = vtkGridDecimatePoints()
        decimate.SetGridResolution(400, 400, 400)
        for name, f in (("smooth k=25, 1 it.", smooth), ("decimate 400^3", decimate)):
            f.SetInputData(data)
            controller.Barrier()
            start = time.perf_counter()
            f.Update()
            seconds = time.perf_counter() - start
            local = vtkDoubleArray()
            local.SetNumberOfComponents(5)
            local.InsertNextTuple((seconds, data.GetNumberOfPoints(), f.GetHaloPointsReceived(),
                                   f.GetHaloMessagesSent(), f.GetHaloBytesSent()))
            every = vtkDoubleArray()
            controller.AllGatherV(local, every)
            if rank == 0:
                rows = [every.GetTuple(r) for r in range(size)]
                mean = [sum(row[c] for row in rows) / size for c in range(5)]
                peak = [max(row[c] for row in rows) for c in range(5)]
                own = max(mean[1], 1.0)
                print(f"| {size} | {'spatial' if spatial else 'file order'} | {name} | "
                      f"{peak[0]:.2f} s | {mean[1]:.0f} | {mean[2]:.0f} | {peak[2]:.0f} | "
                      f"{100 * mean[2] / own:.1f}% | {mean[3]:.1f} | {peak[3]:.0f} | "
                      f"{mean[4] / 2**20:.1f} MiB |", flush=True)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ranks", default="1,2,4,8,16")
    parser.add_argument("--points", type=int, default=1000000)
    parser.add_argument("--pvbatch", default="pvbatch")
    parser.add_argument("--mpiexec", default="mpiexec")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args, _ = parser.parse_known_args()
    if args.child:
        child(args)
        return
    print(f"RBFKNN MPI benchmark: {args.points} points, {os.cpu_count()} cores; "
          "halo and bytes per rank and filter run; VTK_SMP_MAX_THREADS="
          f"{os.environ.get('VTK_SMP_MAX_THREADS', 'unset')}\n")
    print("| ranks | partition | work | slowest rank | points per rank | halo points per "
          "rank, mean | max | halo / own points | messages per rank, mean | max | "
          "bytes sent per rank, mean |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    for ranks in (int(r) for r in args.ranks.split(",")):
        run = subprocess.run(
            [args.mpiexec, "-n", str(ranks), "--oversubscribe", "--bind-to", "none",
             args.pvbatch, "--mpi", "--symmetric", os.path.abspath(__file__), "--child",
             "--points", str(args.points)],
            env=env, capture_output=True, text=True)
        rows = [line for line in run.stdout.splitlines() if line.startswith("|")]
        print("\n".join(rows) if rows else f"| {ranks} | failed: {run.stderr[-300:]} |",
              flush=True)
    return 0


if __name__ == "__main__":
    # On success, end normally: sys.exit skips pvbatch's MPI finalize.
    if main():
        sys.exit(1)
