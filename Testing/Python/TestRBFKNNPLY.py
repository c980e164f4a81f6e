# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The PLY reader and writer from Python: `from rbfknn import vtkRBFKNNPLYReader,
vtkRBFKNNPLYWriter` reads tinyply's icosahedron (points, normals, faces skipped), adds
a `confidence` array and writes it back, binary and ascii. With --plugin (pvpython or
pvbatch), also through the plugin: the reader by its label (PLYPointCloudReader, as
ParaView's own PLY reader is what OpenDataFile picks for .ply) and the writer proxy
RBFKNNPLYWriter. With --tool and --pvbatch, Examples/rbfknn_tool.py smooths a PLY with
confidence and intensity into a PLY: both survive, with the filter's
Normals, Curvature and RBFKNNNeighborCount.

  python3 TestRBFKNNPLY.py --data Testing/Data/PLY --temp build/Testing/Temporary
  pvpython TestRBFKNNPLY.py --data ... --temp ... --plugin RBFKNN.so
  python3 TestRBFKNNPLY.py --data ... --temp ... --tool Examples/rbfknn_tool.py --pvbatch pvbatch
"""
import argparse
import os

from rbfknn import vtkRBFKNNPLYReader, vtkRBFKNNPLYWriter
from rbfknn_format_test import check, reading


read = reading(vtkRBFKNNPLYReader)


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


def check_tool(args):
    """The tool keeps every vertex property of a PLY through smoothing."""
    import math
    import subprocess
    from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints, vtkUnsignedShortArray
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    points = vtkPoints()
    confidence = vtkFloatArray()
    confidence.SetName("confidence")
    intensity = vtkUnsignedShortArray()
    intensity.SetName("intensity")
    for i in range(400):
        theta, phi = 0.7 * i, math.acos(1 - 2 * (i + 0.5) / 400)
        points.InsertNextPoint(math.sin(phi) * math.cos(theta), math.sin(phi) * math.sin(theta),
                               math.cos(phi))
        confidence.InsertNextValue(i / 400)
        intensity.InsertNextValue(1000 + i)
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    cloud.GetPointData().AddArray(confidence)
    cloud.GetPointData().AddArray(intensity)
    source = os.path.join(args.temp, "TestRBFKNNPLY-tool-in.ply")
    target = os.path.join(args.temp, "TestRBFKNNPLY-tool-out.ply")
    writer = vtkRBFKNNPLYWriter()
    writer.SetInputData(cloud)
    writer.SetFileName(source)
    check(writer.Write() == 1, "write the tool's input")
    run = subprocess.run([args.pvbatch, args.tool, source, target, "--iterations", "2", "--normals"],
                         capture_output=True, text=True, timeout=300)
    check(run.returncode == 0, f"the tool smooths a PLY into a PLY ({run.stdout + run.stderr})")
    out = read(target)
    pd = out.GetPointData()
    check(out.GetNumberOfPoints() == 400, "the tool's output: 400 points")
    check(pd.GetNormals() is not None, "the tool's output has its Normals as nx ny nz")
    for name, kind in (("confidence", "float"), ("intensity", "unsigned short"),
                       ("Curvature", None), ("RBFKNNNeighborCount", "int")):
        array = pd.GetArray(name)
        check(array is not None and (kind is None or array.GetDataTypeAsString() == kind),
              f"the tool's output keeps {name}")
    check(pd.GetArray("intensity").GetRange() == (1000.0, 1399.0), "intensity values")
    print("the tool: a PLY's confidence and intensity survive smoothing into a PLY")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--data", required=True)
    parser.add_argument("--temp", required=True)
    parser.add_argument("--plugin")
    parser.add_argument("--tool")
    parser.add_argument("--pvbatch")
    args = parser.parse_args()
    os.makedirs(args.temp, exist_ok=True)
    if args.tool:
        check_tool(args)
        return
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
