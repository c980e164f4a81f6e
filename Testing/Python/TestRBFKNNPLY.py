# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The PLY reader and writer from Python: `from rbfknn import vtkRBFKNNPLYReader,
vtkRBFKNNPLYWriter` reads tinyply's icosahedron (points, normals, faces skipped), adds
a `confidence` array and writes it back, binary and ascii. With --plugin (pvpython or
pvbatch), also through the plugin: the reader by its label (PLYPointCloudReader, as
ParaView's own PLY reader is what OpenDataFile picks for .ply) and the writer proxy
RBFKNNPLYWriter.

  python3 TestRBFKNNPLY.py --data Testing/Data/PLY --temp build/Testing/Temporary
  pvpython TestRBFKNNPLY.py --data ... --temp ... --plugin RBFKNN.so
"""
import argparse
import os
import sys

from rbfknn import vtkRBFKNNPLYReader, vtkRBFKNNPLYWriter


def check(condition, what):
    if not condition:
        print(f"FAILED: {what}")
        sys.exit(1)


def read(path):
    reader = vtkRBFKNNPLYReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def check_icosahedron(cloud, where, confidence=False):
    check(cloud.GetNumberOfPoints() == 12, f"{where}: 12 points")
    check(cloud.GetNumberOfVerts() == 12, f"{where}: a vertex a point")
    normals = cloud.GetPointData().GetNormals()
    check(normals is not None and normals.GetName() == "Normals", f"{where}: Normals")
    check(cloud.GetPoint(0) == (0.0, 0.0, -1.0), f"{where}: the first point")
    if confidence:
        array = cloud.GetPointData().GetArray("confidence")
        check(array is not None and array.GetDataTypeAsString() == "float", f"{where}: confidence")
        check(array.GetValue(11) == 0.5 + 11 / 32, f"{where}: confidence values")


def with_confidence(cloud):
    from vtkmodules.vtkCommonCore import vtkFloatArray
    confidence = vtkFloatArray()
    confidence.SetName("confidence")
    for i in range(cloud.GetNumberOfPoints()):
        confidence.InsertNextValue(0.5 + i / 32)
    cloud.GetPointData().AddArray(confidence)
    return cloud


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--data", required=True)
    parser.add_argument("--temp", required=True)
    parser.add_argument("--plugin")
    args = parser.parse_args()
    os.makedirs(args.temp, exist_ok=True)
    source = os.path.join(args.data, "tinyply_icosahedron.ply")
    cloud = read(source)
    check_icosahedron(cloud, "vtkRBFKNNPLYReader")
    with_confidence(cloud)
    for mode in ("Binary", "Ascii"):
        path = os.path.join(args.temp, f"TestRBFKNNPLY-{mode}.ply")
        writer = vtkRBFKNNPLYWriter()
        writer.SetInputData(cloud)
        writer.SetFileName(path)
        getattr(writer, f"SetDataModeTo{mode}")()
        check(writer.Write() == 1, f"vtkRBFKNNPLYWriter {mode}")
        check_icosahedron(read(path), f"written {mode}", confidence=True)
    print("rbfknn's PLY reader and writer: the icosahedron read and written back")
    if not args.plugin:
        return
    from paraview.simple import LoadPlugin
    from paraview import servermanager
    LoadPlugin(args.plugin, ns=globals())
    opened = globals()["PLYPointCloudReader"](FileName=source)
    check(opened.GetXMLName() == "RBFKNNPLYReader", "the label names our reader")
    opened.UpdatePipeline()
    check_icosahedron(servermanager.Fetch(opened), "PLYPointCloudReader")
    default = vtkRBFKNNPLYWriter().GetDataMode()
    for mode in ("Binary", "Ascii"):
        path = os.path.join(args.temp, f"TestRBFKNNPLY-plugin-{mode}.ply")
        proxy = servermanager.ProxyManager().NewProxy("writers", "RBFKNNPLYWriter")
        check(proxy.GetProperty("DataMode").GetElement(0) == default,
              "the writer's XML default DataMode is the C++ one")
        writer = servermanager._getPyProxy(proxy)
        writer.Input = opened
        writer.FileName = path
        writer.DataMode = mode
        writer.UpdatePipeline()
        check_icosahedron(read(path), f"RBFKNNPLYWriter {mode}")
        with open(path, "rb") as written:
            encoding = "binary_little_endian" if mode == "Binary" else "ascii"
            check(f"format {encoding} 1.0\n".encode() in written.read(), f"format {mode}")
    print("the plugin: PLYPointCloudReader and the RBFKNNPLYWriter proxy on .ply")


if __name__ == "__main__":
    main()
