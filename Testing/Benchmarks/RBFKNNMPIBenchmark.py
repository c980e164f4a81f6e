# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Time both filters on N MPI ranks (not run by the tests).

  mpirun -np N pvbatch --mpi --symmetric Testing/Benchmarks/RBFKNNMPIBenchmark.py [--points 1000000]

Every rank generates its slab of one noisy bumpy sphere (the points sorted along x and
cut into equal pieces, as a spatial decomposition would give), then times, between
barriers, one smoothing iteration (k = 25) and a 400^3 decimation on the pieces;
rank 0 prints the slowest rank's time. Use VTK_SMP_MAX_THREADS to choose the
threads per rank.
"""
import argparse
import math
import random
import time

from paraview.simple import *  # noqa: F401,F403 (without it pvbatch --mpi hangs at exit)
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkParallelCore import vtkMultiProcessController

from rbfknn import vtkGridDecimatePoints, vtkRBFKNNSmoothFilter


def slab(n, rank, size):
    """This rank's share of n points: the x-sorted noisy sphere, cut evenly."""
    rng = random.Random(7)
    pts = []
    for _ in range(n):
        u, v = rng.uniform(-1.0, 1.0), rng.uniform(0.0, 2.0 * math.pi)
        s = math.sqrt(1.0 - u * u)
        r = 1.0 + 0.05 * math.sin(6 * v) * s + rng.gauss(0.0, 0.005)
        pts.append((r * s * math.cos(v), r * s * math.sin(v), r * u))
    pts.sort()
    lo, hi = n * rank // size, n * (rank + 1) // size
    points = vtkPoints()
    points.SetDataTypeToDouble()
    points.SetNumberOfPoints(hi - lo)
    for i, p in enumerate(pts[lo:hi]):
        points.SetPoint(i, p)
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    return cloud


def timed(controller, algorithm):
    controller.Barrier()
    start = time.perf_counter()
    algorithm.Update()
    local = vtkDoubleArray()
    local.InsertNextValue(time.perf_counter() - start)
    slowest = vtkDoubleArray()
    controller.AllReduce(local, slowest, 0)  # vtkCommunicator.MAX_OP
    return slowest.GetValue(0)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--points", type=int, default=1000000)
    args, _ = parser.parse_known_args()
    controller = vtkMultiProcessController.GetGlobalController()
    rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    cloud = slab(args.points, rank, size)
    smooth = vtkRBFKNNSmoothFilter()
    smooth.SetInputData(cloud)
    decimate = vtkGridDecimatePoints()
    decimate.SetInputData(cloud)
    decimate.SetGridResolution(400, 400, 400)
    seconds = (timed(controller, smooth), timed(controller, decimate))
    if rank == 0:
        print(f"{size} rank(s), {args.points} points: smoothing 1 iteration {seconds[0]:.2f} s, "
              f"decimation 400^3 {seconds[1]:.2f} s", flush=True)


if __name__ == "__main__":
    main()
