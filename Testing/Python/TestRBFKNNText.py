# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The text-cloud reader and writer from Python: `from rbfknn import vtkRBFKNNTextReader,
vtkRBFKNNTextWriter` reads PDAL's autzen.pts (10 points, x y z intensity r g b, UTM
coordinates in double) and writes it back as CSV and XYZ. With --plugin (pvpython or
pvbatch), also through the plugin: the reader factory offers the Text Point Cloud
Reader for .xyz .pts .asc .txt .csv (beside ParaView's own readers of those
extensions), the proxy reads the file, and the writer proxy writes .csv and .xyz.

  python3 TestRBFKNNText.py --data Testing/Data/Text --temp build/Testing/Temporary
  pvpython TestRBFKNNText.py --data ... --temp ... --plugin RBFKNN.so
"""
import argparse
import os
import shutil

from rbfknn import vtkRBFKNNTextReader, vtkRBFKNNTextWriter
from rbfknn_format_test import check, reading


read = reading(vtkRBFKNNTextReader)


def check_autzen(cloud, where):
    check(cloud.GetNumberOfPoints() == 10, f"{where}: 10 points")
    check(cloud.GetNumberOfVerts() == 10, f"{where}: a vertex a point")
    check(cloud.GetPoints().GetDataType() == 11, f"{where}: double points")  # VTK_DOUBLE
    check(cloud.GetPoint(0) == (636110.300003, 849345.050003, 512.139999), f"{where}: first point")
    pd = cloud.GetPointData()
    check(pd.GetArray("Intensity") is not None and pd.GetArray("Intensity").GetValue(0) == -1613,
          f"{where}: Intensity")
    rgb = pd.GetArray("RGB")
    check(rgb is not None and rgb.GetTuple3(0) == (52, 70, 64), f"{where}: RGB")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--data", required=True)
    parser.add_argument("--temp", required=True)
    parser.add_argument("--plugin")
    args = parser.parse_args()
    os.makedirs(args.temp, exist_ok=True)
    source = os.path.join(args.data, "autzen.pts")
    autzen = read(source)
    check_autzen(autzen, "vtkRBFKNNTextReader")
    for ext in ("csv", "xyz"):
        path = os.path.join(args.temp, f"TestRBFKNNText.{ext}")
        writer = vtkRBFKNNTextWriter()
        writer.SetInputData(autzen)
        writer.SetFileName(path)
        check(writer.Write() == 1, f"vtkRBFKNNTextWriter .{ext}")
        check_autzen(read(path), f"written .{ext}")
    print("rbfknn's text reader and writer: autzen.pts read and written back")
    if not args.plugin:
        return
    from paraview import servermanager
    from paraview.simple import LoadPlugin
    LoadPlugin(args.plugin, ns=globals())
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    for ext in ("xyz", "pts", "asc", "txt", "csv"):
        path = os.path.join(args.temp, f"TestRBFKNNText-factory.{ext}")
        shutil.copy(source, path)
        readers = factory.GetPossibleReaders(path, servermanager.ActiveConnection.Session)
        names = [readers.GetString(i) for i in range(readers.GetNumberOfStrings())]
        check("RBFKNNTextReader" in names, f"the reader factory offers the text reader for .{ext}")
    proxy = TextPointCloudReader(FileName=source)  # noqa: F821 (the plugin's, in globals())
    proxy.UpdatePipeline()
    check_autzen(servermanager.Fetch(proxy), "Text Point Cloud Reader")
    for ext, separator in (("csv", "Comma"), ("xyz", "By extension")):
        path = os.path.join(args.temp, f"TestRBFKNNText-writer.{ext}")
        writer = servermanager.writers.TextPointCloudWriter(
            Input=proxy, FileName=path, Separator=separator)
        writer.UpdatePipeline()
        check_autzen(read(path), f"Text Point Cloud Writer .{ext}")
        with open(path) as written:
            header = written.readline().strip()
        expected = "x,y,z,Intensity,r,g,b" if ext == "csv" else "x y z Intensity r g b"
        check(header == expected, f"Text Point Cloud Writer .{ext} header {header}")
    writer_proxy = servermanager.ProxyManager().NewProxy("writers", "RBFKNNTextWriter")
    check(writer_proxy.GetProperty("Separator").GetElement(0) ==
          vtkRBFKNNTextWriter().GetSeparator(),
          "the writer's XML default Separator is the C++ one")
    print("the plugin: the text reader and writer proxies on .pts, .csv and .xyz")


if __name__ == "__main__":
    main()
