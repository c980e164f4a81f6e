# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The PCD reader and writer from Python: `from rbfknn import vtkRBFKNNPCDReader,
vtkRBFKNNPCDWriter` reads PCL's bun0.pcd and writes it back, binary and ascii. With
--plugin (pvpython or pvbatch), also through the plugin: File > Open's
OpenDataFile("x.pcd") gives the points and arrays, SaveData("y.pcd") writes them.

  python3 TestRBFKNNPCD.py --data Testing/Data/PCD --temp build/Testing/Temporary
  pvpython TestRBFKNNPCD.py --data ... --temp ... --plugin RBFKNN.so
"""
import argparse
import os

from rbfknn import vtkRBFKNNPCDReader, vtkRBFKNNPCDWriter
from rbfknn_format_test import check, reading


read = reading(vtkRBFKNNPCDReader)


def check_bun0(cloud, where):
    check(cloud.GetNumberOfPoints() == 397, f"{where}: 397 points")
    check(cloud.GetNumberOfVerts() == 397, f"{where}: a vertex a point")
    normals = cloud.GetPointData().GetArray("Normals")
    check(normals is not None and normals.GetNumberOfComponents() == 3, f"{where}: Normals")
    check(cloud.GetPointData().GetArray("Curvature") is not None, f"{where}: Curvature")
    check(abs(cloud.GetPoint(0)[0] - 0.0054215998) < 1e-9, f"{where}: the first point")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--data", required=True)
    parser.add_argument("--temp", required=True)
    parser.add_argument("--plugin")
    args = parser.parse_args()
    os.makedirs(args.temp, exist_ok=True)
    source = os.path.join(args.data, "bun0.pcd")
    bun0 = read(source)
    check_bun0(bun0, "vtkRBFKNNPCDReader")
    for mode in ("Binary", "Ascii"):
        path = os.path.join(args.temp, f"TestRBFKNNPCD-{mode}.pcd")
        writer = vtkRBFKNNPCDWriter()
        writer.SetInputData(bun0)
        writer.SetFileName(path)
        getattr(writer, f"SetDataModeTo{mode}")()
        check(writer.Write() == 1, f"vtkRBFKNNPCDWriter {mode}")
        check_bun0(read(path), f"written {mode}")
    print("rbfknn's PCD reader and writer: bun0.pcd read and written back")
    if not args.plugin:
        return
    from paraview.simple import LoadPlugin, OpenDataFile, SaveData
    from paraview import servermanager
    LoadPlugin(args.plugin, ns=globals())
    opened = OpenDataFile(source)
    check(opened is not None and opened.GetXMLName() == "RBFKNNPCDReader",
          "OpenDataFile picks the PCD reader")
    opened.UpdatePipeline()
    check_bun0(servermanager.Fetch(opened), "OpenDataFile")
    for mode in ("Binary", "Ascii"):
        path = os.path.join(args.temp, f"TestRBFKNNPCD-SaveData-{mode}.pcd")
        SaveData(path, proxy=opened, DataMode=mode)
        check_bun0(read(path), f"SaveData {mode}")
        with open(path, "rb") as written:
            check(f"DATA {mode.lower()}\n".encode() in written.read(), f"SaveData DATA {mode}")
    writer_proxy = servermanager.ProxyManager().NewProxy("writers", "RBFKNNPCDWriter")
    check(writer_proxy.GetProperty("DataMode").GetElement(0) == vtkRBFKNNPCDWriter().GetDataMode(),
          "the writer's XML default DataMode is the C++ one")
    print("the plugin: OpenDataFile and SaveData on .pcd")


if __name__ == "__main__":
    main()
