#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Smooth a point cloud with vtkRBFKNNSmoothFilter, decimate it with
vtkGridDecimatePoints, and picture the three clouds.

Reads a .vtp, .vtk or .ply point set, smooths it (4 iterations by default, as in the
paper's figures), decimates the result on a 50^3 grid (as the paper's Fig. 5 does),
and writes into --output-dir:

  <name>_smoothed.vtp      the smoothed cloud
  <name>_decimated.vtp     the smoothed, then decimated cloud
  <name>_three_clouds.png  input, smoothed and decimated clouds side by side

The VTP files are written in XML Binary (inline) mode, which Debian 12's VTK reads
back; appended mode it cannot (VTK issue 19258).

Run with Debian's /usr/bin/python3, pvpython or pvbatch, with the build tree's
package on PYTHONPATH (`. Scripts/env.sh`); rendering needs a display (xvfb-run -a).
"""
import argparse
import os
import sys
import time

from vtkmodules.vtkFiltersCore import vtkElevationFilter
from vtkmodules.vtkIOLegacy import vtkPolyDataReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
from vtkmodules.vtkIOImage import vtkPNGWriter
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL factories)

from rbfknn import vtkGridDecimatePoints, vtkRBFKNNSmoothFilter


def read_points(path):
    """Read a point set; exits with a message when there is nothing to read."""
    ext = os.path.splitext(path)[1].lower()
    readers = {".vtp": vtkXMLPolyDataReader, ".ply": vtkPLYReader, ".vtk": vtkPolyDataReader}
    if ext not in readers:
        sys.exit(f"rbfknn_demo: {path}: unsupported extension (use .vtp, .ply or .vtk)")
    if not os.path.isfile(path):
        sys.exit(f"rbfknn_demo: {path}: no such file")
    reader = readers[ext]()
    reader.SetFileName(path)
    reader.Update()
    cloud = reader.GetOutput()
    if cloud.GetNumberOfPoints() == 0:
        sys.exit(f"rbfknn_demo: {path}: no points")
    return cloud


def render_side_by_side(clouds, png_path, height_px=600):
    """The clouds as points coloured by height, side by side, under one side-on camera."""
    window = vtkRenderWindow()
    window.SetSize(height_px * len(clouds) // 2, height_px)
    window.SetMultiSamples(0)
    window.SetOffScreenRendering(1)
    bounds = clouds[0].GetBounds()
    cameras = []
    width = 1.0 / len(clouds)
    for index, cloud in enumerate(clouds):
        height = vtkElevationFilter()
        height.SetInputData(cloud)
        height.SetLowPoint(0.0, bounds[2], 0.0)
        height.SetHighPoint(0.0, bounds[3], 0.0)
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(height.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetRepresentationToPoints()
        actor.GetProperty().SetPointSize(2)
        renderer = vtkRenderer()
        renderer.SetViewport(width * index, 0.0, width * (index + 1), 1.0)
        renderer.SetBackground(0.1, 0.1, 0.15)
        renderer.AddActor(actor)
        window.AddRenderer(renderer)
        cameras.append(renderer)
    # A three-quarter view from the side, where noise along a scanner's rays shows as
    # fuzz.
    first = cameras[0]
    first.ResetCamera()
    camera = first.GetActiveCamera()
    camera.Azimuth(-45)
    camera.Elevation(10)
    camera.Zoom(1.9)
    first.ResetCameraClippingRange()
    for renderer in cameras[1:]:
        renderer.SetActiveCamera(camera)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(png_path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--input", required=True, help="input point set (.vtp, .ply, .vtk)")
    parser.add_argument("--output-dir", default="results", help="where results go")
    parser.add_argument("--iterations", type=int, default=4, help="NumberOfIterations (4)")
    parser.add_argument("--neighbors", type=int, default=25, help="NumberOfNeighbors (25)")
    parser.add_argument("--kernel-size", type=int, default=5, help="KernelSize (5)")
    parser.add_argument("--grid", type=int, nargs=3, default=(50, 50, 50), metavar=("U", "V", "W"),
                        help="GridResolution of the decimation (50 50 50)")
    parser.add_argument("--no-picture", action="store_true", help="skip the PNG")
    args = parser.parse_args(argv)

    cloud = read_points(args.input)
    smooth = vtkRBFKNNSmoothFilter()
    smooth.SetInputData(cloud)
    smooth.SetNumberOfIterations(args.iterations)
    smooth.SetNumberOfNeighbors(args.neighbors)
    smooth.SetKernelSize(args.kernel_size)
    start = time.perf_counter()
    smooth.Update()
    smooth_seconds = time.perf_counter() - start
    smoothed = smooth.GetOutput()

    decimate = vtkGridDecimatePoints()
    decimate.SetInputData(smoothed)
    decimate.SetGridResolution(*args.grid)
    start = time.perf_counter()
    decimate.Update()
    decimate_seconds = time.perf_counter() - start
    decimated = decimate.GetOutput()

    os.makedirs(args.output_dir, exist_ok=True)
    name = os.path.splitext(os.path.basename(args.input))[0]
    print(f"input       {args.input}: {cloud.GetNumberOfPoints()} points")
    print(f"smoothed    {smoothed.GetNumberOfPoints()} points "
          f"({cloud.GetNumberOfPoints() - smoothed.GetNumberOfPoints()} outliers removed), "
          f"{args.iterations} iteration(s), radius {smooth.GetComputedRadius():.6g}, "
          f"{smooth_seconds * 1e3:.0f} ms")
    print(f"decimated   {decimated.GetNumberOfPoints()} points on a "
          f"{args.grid[0]} x {args.grid[1]} x {args.grid[2]} grid, "
          f"radius {decimate.GetComputedRadius():.6g}, {decimate_seconds * 1e3:.0f} ms")
    for label, data in (("smoothed", smoothed), ("decimated", decimated)):
        vtp_path = os.path.join(args.output_dir, f"{name}_{label}.vtp")
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(vtp_path)
        writer.SetInputData(data)
        writer.SetDataModeToBinary()
        if not writer.Write():
            sys.exit(f"rbfknn_demo: could not write {vtp_path}")
        print(f"wrote       {vtp_path}")
    if not args.no_picture and not os.environ.get("DISPLAY"):
        print("no X display: no picture (run under xvfb-run -a, or pass --no-picture)")
    elif not args.no_picture:
        png_path = os.path.join(args.output_dir, f"{name}_three_clouds.png")
        render_side_by_side((cloud, smoothed, decimated), png_path)
        print(f"wrote       {png_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
