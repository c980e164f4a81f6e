# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Separate filter instances updated from 2 and 4 Python threads at once, each on a
cloud of its own (the smoothing in Tangent Plane mode with normals and a Python
progress observer, chained into a decimation; the smoothing in Distance mode; the
decimation with the locator strategy): every output equals the same filters run
alone, bit for bit, and the observers are called on their own thread only.

It also prints whether VTK releases the Python lock while Update() runs (then the
executions overlap) or holds it (then the threads take turns): a pure-Python loop on
the main thread counts how far it gets during one long Update() on another thread."""
import sys
import threading
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

from rbfknn import vtkGridDecimatePoints, vtkRBFKNNSmoothFilter


def cloud(n, seed):
    rng = np.random.default_rng(seed)
    xyz = rng.normal(size=(n, 3))
    xyz /= np.linalg.norm(xyz, axis=1)[:, None]
    xyz += rng.normal(scale=0.01, size=(n, 3))
    points = vtkPoints()
    points.SetData(numpy_to_vtk(xyz, deep=True))
    data = vtkPolyData()
    data.SetPoints(points)
    return data


def bits(output):
    """The output's points and every point-data array, as bytes."""
    parts = [vtk_to_numpy(output.GetPoints().GetData()).tobytes()]
    pd = output.GetPointData()
    for i in range(pd.GetNumberOfArrays()):
        parts.append(pd.GetArrayName(i).encode())
        parts.append(vtk_to_numpy(pd.GetArray(i)).tobytes())
    return b"".join(parts)


def run(configuration, data, foreign):
    """Configuration 0-2 on `data` with new instances; the output's bits. Observer
    calls from another thread than this one are counted into foreign[0]."""
    caller = threading.get_ident()

    def observer(algorithm, event):
        if threading.get_ident() != caller:
            foreign[0] += 1

    smooth = vtkRBFKNNSmoothFilter()
    decimate = vtkGridDecimatePoints()
    smooth.AddObserver(vtkCommand.ProgressEvent, observer)
    decimate.AddObserver(vtkCommand.ProgressEvent, observer)
    decimate.SetGridResolution(30, 30, 30)
    if configuration == 0:
        smooth.SetMappingModeToTangentPlane()
        smooth.SetComputeNormals(True)
        smooth.SetInputData(data)
        decimate.SetInputConnection(smooth.GetOutputPort())
        decimate.Update()
        return bits(decimate.GetOutput())
    if configuration == 1:
        smooth.SetMappingModeToDistance()
        smooth.SetNumberOfIterations(2)
        smooth.SetInputData(data)
        smooth.Update()
        return bits(smooth.GetOutput())
    decimate.SetSearchStrategyToLocator()
    decimate.SetInputData(data)
    decimate.Update()
    return bits(decimate.GetOutput())


def lock_released():
    """Whether the main thread runs Python while another thread is inside Update()."""
    data = cloud(200000, 99)
    smooth = vtkRBFKNNSmoothFilter()
    smooth.SetInputData(data)
    inside, done = threading.Event(), threading.Event()
    times = []

    def work():
        inside.set()
        start = time.perf_counter()
        smooth.Update()
        times.append(time.perf_counter() - start)
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    inside.wait()
    count = 0
    while not done.is_set():
        count += 1
    worker.join()
    # The loop's own pace, alone: released, it keeps at least a quarter of it (the
    # filter's threads share the cores with it); held, it only runs in the few
    # milliseconds before Update() takes over and after it returns.
    free, stop = 0, time.perf_counter() + 0.2
    while time.perf_counter() < stop:
        free += 1
    expected = free / 0.2 * times[0]
    print(f"a {times[0]:.2f} s Update() on another thread; the main thread's loop ran "
          f"{count} times meanwhile, {count / expected:.1%} of its pace alone")
    return count > 0.25 * expected


def main():
    configurations = 3
    clouds = [cloud(12000 + 1700 * t, 100 + t) for t in range(4)]
    foreign = [0]
    alone = [[run(c, clouds[t], foreign) for c in range(configurations)] for t in range(4)]
    failures = []
    for threads in (2, 4):
        def thread_work(t):
            for r in range(2):
                for k in range(configurations):
                    c = (k + t + r) % configurations
                    if run(c, clouds[t], foreign) != alone[t][c]:
                        failures.append(f"{threads} threads: thread {t}, configuration {c} "
                                        "differs from the single run")

        pool = [threading.Thread(target=thread_work, args=(t,)) for t in range(threads)]
        for thread in pool:
            thread.start()
        for thread in pool:
            thread.join()
        print(f"{threads} Python threads, {configurations} configurations twice each: done")
    released = lock_released()
    print("VTK releases the Python lock during Update(): " + ("yes" if released else "no"))
    if foreign[0]:
        failures.append(f"{foreign[0]} observer calls from another thread than the caller's")
    for failure in failures:
        print("FAILED: " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
