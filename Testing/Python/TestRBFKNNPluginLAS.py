# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin's LAS reader and writer through paraview.simple, as File > Open and File >
Save Data use them: OpenDataFile picks the reader for a .las file (PDAL's
1.2-with-color.las: 1065 points, its first point and arrays as PDAL's tests give them),
SaveData writes a .las file through the writer in LAS 1.2 and 1.4, and each reads back
with the same points and arrays.

  pvpython TestRBFKNNPluginLAS.py --plugin RBFKNN.so --data Testing/Data/LAS --temp DIR
"""
import argparse
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, OpenDataFile, SaveData

from vtkmodules.util.numpy_support import vtk_to_numpy

FAILURES = []


def check(condition, what):
    if not condition:
        FAILURES.append(what)
        print(f"FAILED: {what}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--temp", required=True)
    args, _ = parser.parse_known_args()
    os.makedirs(args.temp, exist_ok=True)
    LoadPlugin(args.plugin, remote=False)

    reader = OpenDataFile(os.path.join(args.data, "1.2-with-color.las"))
    check(reader is not None and reader.GetXMLName() == "RBFKNNLASReader",
          "OpenDataFile picks the RBFKNN LAS reader for .las")
    if reader is None:
        sys.exit(1)
    cloud = servermanager.Fetch(reader)
    check(cloud.GetNumberOfPoints() == 1065, f"{cloud.GetNumberOfPoints()} points, not 1065")
    x, y, z = cloud.GetPoint(0)
    check(abs(x - 637012.24) < 1e-6 and abs(y - 849028.31) < 1e-6 and abs(z - 431.66) < 1e-6,
          f"first point {x} {y} {z}")
    names = [cloud.GetPointData().GetArrayName(i)
             for i in range(cloud.GetPointData().GetNumberOfArrays())]
    for name in ("Intensity", "ReturnNumber", "Classification", "GpsTime", "RGB"):
        check(name in names, f"array {name} in {names}")

    for version, text in ((2, "LAS 1.2"), (4, "LAS 1.4")):
        path = os.path.join(args.temp, f"plugin-1.{version}.las")
        if os.path.exists(path):
            os.remove(path)
        SaveData(path, proxy=reader, FileVersion=text)
        check(os.path.exists(path), f"SaveData wrote {path}")
        again = servermanager.Fetch(OpenDataFile(path))
        check(again.GetNumberOfPoints() == 1065, f"{path}: {again.GetNumberOfPoints()} points")
        a = vtk_to_numpy(cloud.GetPoints().GetData())
        b = vtk_to_numpy(again.GetPoints().GetData())
        check(a.shape == b.shape and abs(a - b).max() < 1e-5, f"{path}: the same points")
        for name in ("Intensity", "Classification", "GpsTime", "RGB"):
            same = (vtk_to_numpy(cloud.GetPointData().GetArray(name)) ==
                    vtk_to_numpy(again.GetPointData().GetArray(name))).all()
            check(same, f"{path}: array {name} unchanged")
        print(f"SaveData {text}: 1065 points read back")
    print(f"{0 if FAILURES else 1} passed, {len(FAILURES)} failed")
    sys.exit(1 if FAILURES else 0)


if __name__ == "__main__":
    main()
