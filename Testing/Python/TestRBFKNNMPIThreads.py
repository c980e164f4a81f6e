# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The ThreadingPolicy under MPI: with ALL_CORES (the default) each rank runs on its
share of its node's cores (the node's cores divided among the ranks on the node, at
least one), never on all of them; with AS_CONFIGURED, on what vtkSMPTools says.

  mpirun -np N pvbatch --mpi --symmetric TestRBFKNNMPIThreads.py

Every rank runs both filters on its own small cloud with the global controller and
reads GetNumberOfThreadsUsed(). All ranks of a test run on one machine, so the ranks
on the node are all N of them.
"""
import os
import random
import sys

from paraview.simple import *  # noqa: F401,F403 (without it pvbatch --mpi hangs at exit)
from vtkmodules.vtkCommonCore import vtkPoints, vtkSMPTools
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkParallelCore import vtkMultiProcessController

from rbfknn import vtkGridDecimatePoints, vtkRBFKNNSmoothFilter
from TestRBFKNNMPI import finish  # the failures summed over the ranks


def cloud(seed):
    rng = random.Random(seed)
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for _ in range(3000):
        points.InsertNextPoint(rng.random(), rng.random(), 0.01 * rng.random())
    data = vtkPolyData()
    data.SetPoints(points)
    return data


def main():
    controller = vtkMultiProcessController.GetGlobalController()
    ranks = controller.GetNumberOfProcesses()
    rank = controller.GetLocalProcessId()
    cores = max(1, os.cpu_count() or 1)
    share = max(1, cores // ranks)
    failures = []
    data = cloud(rank + 5)
    for filter in (vtkRBFKNNSmoothFilter(), vtkGridDecimatePoints()):
        name = filter.GetClassName()
        filter.SetInputData(data)
        if filter.GetThreadingPolicy() != filter.ALL_CORES:
            failures.append("%s: the default policy is %s" % (name, filter.GetThreadingPolicyAsString()))
        filter.Update()
        used = filter.GetNumberOfThreadsUsed()
        # ALL_CORES: at most this rank's share (fewer where VTK_SMP_MAX_THREADS or an
        # explicit thread count asks for fewer).
        expected = min(share, vtkSMPTools.GetEstimatedNumberOfThreads()) \
            if vtkSMPTools.GetBackend() != "Sequential" else share
        if "VTK_SMP_MAX_THREADS" in os.environ:
            expected = min(expected, int(os.environ["VTK_SMP_MAX_THREADS"]))
        print("rank %d of %d, %d core(s): %s AllCores used %d thread(s), expected %d"
              % (rank, ranks, cores, name, used, expected))
        if used != expected:
            failures.append("%s: AllCores used %d threads, expected %d" % (name, used, expected))
        filter.SetThreadingPolicyToAsConfigured()
        filter.Update()
        configured = vtkSMPTools.GetEstimatedNumberOfThreads()
        used = filter.GetNumberOfThreadsUsed()
        print("rank %d: %s AsConfigured used %d thread(s), vtkSMPTools says %d"
              % (rank, name, used, configured))
        if used != configured:
            failures.append("%s: AsConfigured used %d threads, vtkSMPTools says %d"
                            % (name, used, configured))
    for failure in failures:
        print("rank %d: FAILED: %s" % (rank, failure), flush=True)
    finish(controller, rank, data, len(failures))


if __name__ == "__main__":
    main()
