# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The Python package: `from rbfknn import vtkRBFKNNSmoothFilter, vtkGridDecimatePoints`
works in the interpreter running this test (Debian's /usr/bin/python3, pvpython or
pvbatch), the defaults are the documented ones, both filters run in a VTK pipeline,
and a Python progress observer on either filter gets its events on the calling
thread, can abort, and never deadlocks (VTK 9.3 takes the interpreter lock in
observers), and the LAS reader and writer round-trip a cloud through a file."""
import math
import os
import random
import sys
import tempfile
import threading

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

from rbfknn import (vtkGridDecimatePoints, vtkRBFKNNLASReader, vtkRBFKNNLASWriter,
                    vtkRBFKNNSmoothFilter)


def check(condition, what):
    if not condition:
        print(f"FAILED: {what}")
        sys.exit(1)


def sphere_cloud(n, seed):
    rng = random.Random(seed)
    points = vtkPoints()
    for _ in range(n):
        x, y, z = (rng.gauss(0, 1) for _ in range(3))
        r = math.sqrt(x * x + y * y + z * z)
        points.InsertNextPoint(x / r, y / r, z / r)
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    return cloud


def check_progress(make, cloud, expected):
    """A Python progress observer on the filter `make()` builds: its events come from
    this thread, in order, many of them; an abort from it empties the output, and the
    next run works again."""
    from vtkmodules.vtkCommonCore import vtkCommand
    f = make()
    name = f.GetClassName()
    events, threads = [], set()
    abort = [False]

    def observer(algorithm, event):
        value = algorithm.GetProgress()
        events.append(value)
        threads.add(threading.get_ident())
        if abort[0] and value > 0.0:
            algorithm.SetAbortExecute(1)

    f.AddObserver(vtkCommand.ProgressEvent, observer)
    f.SetInputData(cloud)
    f.Update()
    inside = sum(1 for v in events if 0.0 < v < 1.0)
    check(inside >= 3, f"{name}: {inside} progress events inside (0, 1)")
    check(all(b >= a for a, b in zip(events, events[1:])), f"{name}: progress in order")
    check(threads == {threading.get_ident()}, f"{name}: progress from the calling thread only")
    check(f.GetOutput().GetNumberOfPoints() == expected,
          f"{name}: {f.GetOutput().GetNumberOfPoints()} points, expected {expected}")
    seen = len(events)
    events.clear()
    abort[0] = True
    f.Modified()
    f.Update()
    check(f.GetOutput().GetNumberOfPoints() == 0, f"{name}: an abort empties the output")
    check(len(events) < seen, f"{name}: the abort stopped the run early")
    abort[0] = False
    f.SetAbortExecute(0)
    f.Modified()
    f.Update()
    check(f.GetOutput().GetNumberOfPoints() == expected, f"{name}: runs again after an abort")
    return inside


def check_las(cloud):
    """vtkRBFKNNLASWriter -> vtkRBFKNNLASReader: the points within the written scale."""
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "cloud.las")
        writer = vtkRBFKNNLASWriter()
        writer.SetInputData(cloud)
        writer.SetFileName(path)
        writer.SetFileVersionToLAS12()
        check(writer.Write() == 1 and writer.GetWrittenPointFormat() == 0, "LAS written")
        reader = vtkRBFKNNLASReader()
        reader.SetFileName(path)
        reader.Update()
        out = reader.GetOutput()
        check(out.GetNumberOfPoints() == cloud.GetNumberOfPoints(), "LAS read back")
        scale = writer.GetWrittenScale()[0]
        worst = max(abs(a - b) for i in range(out.GetNumberOfPoints())
                    for a, b in zip(out.GetPoint(i), cloud.GetPoint(i)))
        check(worst <= 0.5 * scale + 1e-12, f"LAS points within {scale} / 2: {worst}")
        check(out.GetPointData().GetArray("Intensity") is not None, "LAS Intensity array")


def main():
    f = vtkRBFKNNSmoothFilter()
    defaults = {
        "NumberOfNeighbors": 25, "KernelSize": 5, "SigmaScale": 1.0, "InitialRadius": 1e-6,
        "RadiusStep": 0.1, "Radius": 0.0, "OutlierThreshold": 3, "RemoveOutliers": True,
        "NumberOfIterations": -1, "OutputPointsPrecision": 2, "MappingMode": 1,
        "OutlierMode": 0, "OutlierDeviations": 3.0, "MappingModeAsString": "TangentPlane",
        "OutlierModeAsString": "NeighborCount", "ComputeNormals": False,
        "NormalOrientationMode": 0, "NormalOrientationModeAsString": "None",
        "Viewpoint": (0.0, 0.0, 0.0), "ComputeDisplacement": False, "ComputeOutlierFlags": False,
        "FeaturePreserving": False,
    }
    for name, value in defaults.items():
        got = getattr(f, "Get" + name)()
        check(got == value, f"{name} default {got} != {value}")
    check(f.GetLocator().GetClassName() == "vtkKdTreePointLocator", "default locator")

    rng = random.Random(5)
    points = vtkPoints()
    for _ in range(2000):
        x, y, z = (rng.gauss(0, 1) for _ in range(3))
        r = math.sqrt(x * x + y * y + z * z)
        points.InsertNextPoint(x / r, y / r, z / r)
    points.InsertNextPoint(10, 10, 10)  # an isolated point: an outlier
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    check_las(cloud)
    f.SetInputData(cloud)
    f.SetNumberOfIterations(2)
    f.Update()
    out = f.GetOutput()
    check(out.GetNumberOfPoints() == 2000, f"{out.GetNumberOfPoints()} points, expected 2000")
    check(out.GetNumberOfVerts() == 2000, "one vertex cell per point")
    check(out.GetPointData().GetArray("RBFKNNNeighborCount") is not None, "neighbour counts")
    radius = out.GetFieldData().GetArray("RBFKNNRadius").GetValue(0)
    check(abs(radius - f.GetComputedRadius()) < 1e-15 and radius > 0, "RBFKNNRadius")

    # The options, through their VTK-style helpers.
    t = vtkRBFKNNSmoothFilter()
    t.SetMappingModeToDistance()
    check(t.GetMappingMode() == vtkRBFKNNSmoothFilter.DISTANCE, "SetMappingModeToDistance")
    t.SetMappingModeToTangentPlane()
    t.SetOutlierModeToStatistical()
    t.SetOutlierDeviations(3.0)
    t.FeaturePreservingOn()
    check(t.GetFeaturePreserving(), "FeaturePreservingOn")
    t.FeaturePreservingOff()
    check(t.GetMappingMode() == vtkRBFKNNSmoothFilter.TANGENT_PLANE and
          t.GetOutlierMode() == vtkRBFKNNSmoothFilter.STATISTICAL, "mode helpers and enums")
    t.SetInputData(cloud)
    t.SetNumberOfIterations(2)
    t.Update()
    kept = t.GetOutput().GetPoints()
    check(1900 < kept.GetNumberOfPoints() <= 2000 and
          all(max(abs(c) for c in kept.GetPoint(i)) < 2 for i in range(kept.GetNumberOfPoints())),
          "Statistical removes the isolated point")

    # Normals, oriented outward, and the diagnostics.
    n = vtkRBFKNNSmoothFilter()
    n.ComputeNormalsOn()
    n.SetNormalOrientationModeToConsistent()
    n.ComputeDisplacementOn()
    n.ComputeOutlierFlagsOn()
    n.RemoveOutliersOff()
    n.SetInputData(cloud)
    n.Update()
    pd = n.GetOutput().GetPointData()
    normals = pd.GetNormals()
    check(normals is not None and normals.GetName() == "Normals" and
          pd.GetArray("Curvature") is not None, "Normals (active) and Curvature")
    outward = sum(1 for i in range(2000)
                  if sum(a * b for a, b in zip(normals.GetTuple3(i), cloud.GetPoint(i))) > 0)
    check(outward == 2000, f"CONSISTENT: {outward} of 2000 sphere normals outward")
    flags = pd.GetArray("RBFKNNOutlier")
    check(flags.GetValue(2000) == 1 and sum(flags.GetValue(i) for i in range(2000)) == 0,
          "RBFKNNOutlier flags the isolated point only")
    check(pd.GetArray("RBFKNNDisplacement").GetTuple3(2000) == (0.0, 0.0, 0.0),
          "RBFKNNDisplacement: the kept outlier did not move")
    for mode, helper in ((0, "None"), (1, "Viewpoint"), (2, "Consistent")):
        getattr(n, "SetNormalOrientationModeTo" + helper)()
        check(n.GetNormalOrientationMode() == mode and n.GetNormalOrientationModeAsString() == helper,
              f"orientation helper {helper}")

    d = vtkGridDecimatePoints()
    check(d.GetGridResolution() == (50, 50, 50), "GridResolution default")
    for name, value in {"NumberOfNeighbors": 25, "Radius": 0.0, "MinimumSupport": 1,
                        "RadiusMode": 0, "OutputPointsPrecision": 2, "GridSizing": 0,
                        "Spacing": (0.0, 0.0, 0.0), "TargetNumberOfPoints": 10000}.items():
        got = getattr(d, "Get" + name)()
        check(got == value, f"decimation {name} default {got} != {value}")
    d.SetInputConnection(f.GetOutputPort())
    d.SetGridResolution(10, 10, 10)
    d.Update()
    dec = d.GetOutput()
    check(0 < dec.GetNumberOfPoints() < 2000, f"{dec.GetNumberOfPoints()} decimated points")
    check(dec.GetPointData().GetArray("SupportCount") is not None, "SupportCount")
    spacing = dec.GetFieldData().GetArray("GridSpacing").GetTuple3(0)
    check(all(abs(a - b) < 1e-15 for a, b in zip(spacing, d.GetComputedSpacing())), "GridSpacing")
    check(d.GetComputedGridResolution() == (10, 10, 10) and
          dec.GetFieldData().GetArray("GridResolution").GetTuple3(0) == (10, 10, 10),
          "GridResolution")
    d.SetGridSizingToTargetCount()
    d.SetTargetNumberOfPoints(300)
    d.Update()
    check(0 < d.GetOutput().GetNumberOfPoints() <= 300 and d.GetGridSizingAsString() == "TargetCount",
          f"TargetNumberOfPoints 300: {d.GetOutput().GetNumberOfPoints()} points")
    print(f"rbfknn from {sys.executable}: {out.GetNumberOfPoints()} smoothed points, "
          f"radius {radius:.4g}; {dec.GetNumberOfPoints()} decimated on 10^3")

    # Progress observers, on enough points for several slabs on every thread.
    big = sphere_cloud(60000, 11)

    def smoother():
        s = vtkRBFKNNSmoothFilter()
        s.SetNumberOfIterations(2)
        return s

    def decimator():
        g = vtkGridDecimatePoints()
        g.SetGridResolution(200, 200, 200)
        return g

    def normal_estimator():
        s = vtkRBFKNNSmoothFilter()
        s.SetNumberOfIterations(1)
        s.ComputeNormalsOn()
        s.SetNormalOrientationModeToConsistent()
        return s

    smooth_events = check_progress(smoother, big, 60000)
    normal_events = check_progress(normal_estimator, big, 60000)
    decimator_probe = decimator()
    decimator_probe.SetInputData(big)
    decimator_probe.Update()
    decimate_events = check_progress(decimator, big, decimator_probe.GetOutput().GetNumberOfPoints())
    print(f"progress observers: {smooth_events}, {normal_events} (with normals) and "
          f"{decimate_events} events inside (0, 1), all on the calling thread; abort and rerun "
          "work")
    print("4 passed, 0 failed")


if __name__ == "__main__":
    main()
