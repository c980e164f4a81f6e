# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The Python package: `from rbfknn import vtkRBFKNNSmoothFilter, vtkGridDecimatePoints`
works in the interpreter running this test (Debian's /usr/bin/python3, pvpython or
pvbatch), the defaults are those of ALGORITHM.md, and both filters run in a VTK
pipeline."""
import math
import random
import sys

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

from rbfknn import vtkGridDecimatePoints, vtkRBFKNNSmoothFilter


def check(condition, what):
    if not condition:
        print(f"FAILED: {what}")
        sys.exit(1)


def main():
    f = vtkRBFKNNSmoothFilter()
    defaults = {
        "NumberOfNeighbors": 25, "KernelSize": 5, "SigmaScale": 1.0, "InitialRadius": 1e-6,
        "RadiusStep": 0.1, "Radius": 0.0, "OutlierThreshold": 3, "RemoveOutliers": True,
        "NumberOfIterations": 1, "OutputPointsPrecision": 2, "MappingMode": 0,
        "OutlierMode": 0, "OutlierDeviations": 3.0, "MappingModeAsString": "Distance",
        "OutlierModeAsString": "NeighborCount",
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
    t.SetMappingModeToTangentPlane()
    t.SetOutlierModeToStatistical()
    t.SetOutlierDeviations(3.0)
    check(t.GetMappingMode() == vtkRBFKNNSmoothFilter.TANGENT_PLANE and
          t.GetOutlierMode() == vtkRBFKNNSmoothFilter.STATISTICAL, "mode helpers and enums")
    t.SetInputData(cloud)
    t.SetNumberOfIterations(2)
    t.Update()
    kept = t.GetOutput().GetPoints()
    check(1900 < kept.GetNumberOfPoints() <= 2000 and
          all(max(abs(c) for c in kept.GetPoint(i)) < 2 for i in range(kept.GetNumberOfPoints())),
          "Statistical removes the isolated point")

    d = vtkGridDecimatePoints()
    check(d.GetGridResolution() == (50, 50, 50), "GridResolution default")
    for name, value in {"NumberOfNeighbors": 25, "Radius": 0.0, "MinimumSupport": 1,
                        "RadiusMode": 0, "OutputPointsPrecision": 2}.items():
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
    print(f"rbfknn from {sys.executable}: {out.GetNumberOfPoints()} smoothed points, "
          f"radius {radius:.4g}; {dec.GetNumberOfPoints()} decimated on 10^3")
    print("2 passed, 0 failed")


if __name__ == "__main__":
    main()
