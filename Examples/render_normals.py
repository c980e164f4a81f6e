#!/usr/bin/env pvbatch
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Render a scan smoothed with ComputeNormals, shaded with its normals (the README's
picture of the normals).

  pvbatch Examples/render_normals.py Data/scan.vtp --output Documentation/sample_normals.png

The cloud is smoothed by vtkRBFKNNSmoothFilter in the Tangent Plane mode (4
iterations) with ComputeNormals, the normals facing the scanner (the Viewpoint
orientation, from the file's ScannerPosition field array; Consistent when it has
none). Left: the input, which has no normals, so its points are unlit; middle: the
smoothed points lit with their normals; right: the same, coloured by Curvature.
Needs a display: run under `xvfb-run -a` on a machine without one. Also runs with
pvpython or /usr/bin/python3 when the `rbfknn` package is on PYTHONPATH.
"""
import argparse
import os
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkPolyDataMapper,
                                         vtkRenderer, vtkRenderWindow, vtkTextActor)
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL factories)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rbfknn_tool import import_filters  # noqa: E402 (the package, or the build tree's)
from render_clouds import write_png  # noqa: E402


def panel(window, index, count, cloud, title, curvature=False):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(cloud)
    if curvature:
        colours = vtkColorTransferFunction()
        colours.AddRGBPoint(0.0, 0.23, 0.3, 0.75)
        colours.AddRGBPoint(0.02, 0.87, 0.87, 0.87)
        colours.AddRGBPoint(0.04, 0.71, 0.02, 0.15)
        mapper.SetLookupTable(colours)
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray("Curvature")
        mapper.ScalarVisibilityOn()
    else:
        mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetRepresentationToPoints()
    actor.GetProperty().SetPointSize(2)
    actor.GetProperty().SetColor(0.85, 0.8, 0.7)
    renderer = vtkRenderer()
    renderer.SetViewport(index / count, 0.0, (index + 1) / count, 1.0)
    renderer.SetBackground(0.1, 0.1, 0.15)
    renderer.AddActor(actor)
    text = vtkTextActor()
    text.SetInput(title)
    text.GetTextProperty().SetFontSize(16)
    text.SetPosition(10, 10)
    renderer.AddActor2D(text)
    window.AddRenderer(renderer)
    return renderer


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("data", help="the cloud (.vtp)")
    parser.add_argument("--output", required=True, help="the PNG to write")
    args = parser.parse_args()
    if not os.environ.get("DISPLAY"):
        sys.exit("render_normals: no X display (run under xvfb-run -a)")
    rbfknn = import_filters()

    reader = vtkXMLPolyDataReader()
    reader.SetFileName(args.data)
    reader.Update()
    cloud = reader.GetOutput()
    scanner = cloud.GetFieldData().GetArray("ScannerPosition")
    smooth = rbfknn.vtkRBFKNNSmoothFilter()
    smooth.SetInputData(cloud)
    smooth.SetMappingModeToTangentPlane()
    smooth.SetNumberOfIterations(4)
    smooth.ComputeNormalsOn()
    if scanner is not None:
        smooth.SetNormalOrientationModeToViewpoint()
        smooth.SetViewpoint(*scanner.GetTuple3(0))
    else:
        smooth.SetNormalOrientationModeToConsistent()
    smooth.Update()
    smoothed = smooth.GetOutput()

    window = vtkRenderWindow()
    window.SetSize(900, 400)
    window.SetMultiSamples(0)
    window.SetOffScreenRendering(1)
    renderers = [panel(window, 0, 3, cloud, "input (no normals)"),
                 panel(window, 1, 3, smoothed, "smoothed, lit by its Normals"),
                 panel(window, 2, 3, smoothed, "coloured by Curvature", curvature=True)]
    # Towards the scanner, which looks from +x +z.
    write_png(window, renderers, args.output, azimuth=20, elevation=10, zoom=1.5)
    print(f"wrote     {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
