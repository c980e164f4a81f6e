#!/usr/bin/env pvbatch
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Render point clouds side by side into a PNG, under one camera.

  pvbatch Examples/render_clouds.py BEFORE.vtp AFTER.vtp [MORE ...] --output PICTURE.png
          [--titles "input,smoothed,..."] [--zoom 1.9] [--point-size 2]
          [--slab y [--slab-width 0.03] [--slab-at 0.5]]

Each file (.vtp, .ply or .vtk) gets a panel, under one camera. By default the points
are coloured by height (the second axis) over the first cloud's bounds, seen in a
three-quarter view. With --slab AXIS each panel shows only the points of a thin slab
across that axis (--slab-width of the first cloud's extent along it, centred at the
fraction --slab-at of that extent), seen straight along the axis: the surface's cross
section, whose thickness is the noise. Needs a display: run under `xvfb-run -a` on a
machine without one. Also runs with pvpython or /usr/bin/python3.
"""
import argparse
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkBox
from vtkmodules.vtkFiltersCore import vtkElevationFilter
from vtkmodules.vtkFiltersPoints import vtkExtractPoints
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOLegacy import vtkDataSetReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkDataSetMapper, vtkRenderer,
                                         vtkRenderWindow, vtkTextActor,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL factories)

READERS = {".vtp": vtkXMLPolyDataReader, ".ply": vtkPLYReader, ".vtk": vtkDataSetReader}


def read(path):
    reader_class = READERS.get(os.path.splitext(path)[1].lower())
    if reader_class is None or not os.path.isfile(path):
        sys.exit(f"render_clouds: {path}: not a readable .vtp, .ply or .vtk file")
    reader = reader_class()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutputDataObject(0)


AXES = {"x": 0, "y": 1, "z": 2}


def slab(cloud, bounds, axis, width, at):
    """The points of `cloud` within the slab across `axis` (0, 1, 2) of `bounds`."""
    box = list(bounds)
    extent = bounds[2 * axis + 1] - bounds[2 * axis]
    centre = bounds[2 * axis] + at * extent
    box[2 * axis], box[2 * axis + 1] = centre - 0.5 * width * extent, centre + 0.5 * width * extent
    for a in range(3):
        if a != axis:  # a margin, so the decimated cloud's points near the box stay in
            margin = 0.05 * (bounds[2 * a + 1] - bounds[2 * a])
            box[2 * a], box[2 * a + 1] = box[2 * a] - margin, box[2 * a + 1] + margin
    function = vtkBox()
    function.SetBounds(box)
    extract = vtkExtractPoints()
    extract.SetInputData(cloud)
    extract.SetImplicitFunction(function)
    extract.GenerateVerticesOn()
    extract.Update()
    return extract.GetOutput()


def render(clouds, png_path, panel_size=(300, 600), titles=(), zoom=1.9, point_size=2,
           slab_axis=None, slab_width=0.03, slab_at=0.5):
    if slab_axis is not None:
        whole = clouds[0].GetBounds()
        clouds = [slab(cloud, whole, slab_axis, slab_width, slab_at) for cloud in clouds]
        panel_size = (360, 360)
    window = vtkRenderWindow()
    window.SetSize(panel_size[0] * len(clouds), panel_size[1])
    window.SetMultiSamples(0)
    window.SetOffScreenRendering(1)
    bounds = clouds[0].GetBounds()
    renderers = []
    width = 1.0 / len(clouds)
    for index, cloud in enumerate(clouds):
        height = vtkElevationFilter()
        height.SetInputData(cloud)
        height.SetLowPoint(0.0, bounds[2], 0.0)
        height.SetHighPoint(0.0, bounds[3], 0.0)
        mapper = vtkDataSetMapper()
        mapper.SetInputConnection(height.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        if slab_axis is not None:  # one colour: the outline's thickness is what matters
            mapper.ScalarVisibilityOff()
            actor.GetProperty().SetColor(0.95, 0.85, 0.55)
        actor.GetProperty().SetRepresentationToPoints()
        actor.GetProperty().SetPointSize(point_size)
        renderer = vtkRenderer()
        renderer.SetViewport(width * index, 0.0, width * (index + 1), 1.0)
        renderer.SetBackground(0.1, 0.1, 0.15)
        renderer.AddActor(actor)
        if index < len(titles) and titles[index]:
            text = vtkTextActor()
            text.SetInput(titles[index])
            text.GetTextProperty().SetFontSize(18)
            text.SetPosition(10, 10)
            renderer.AddActor2D(text)
        window.AddRenderer(renderer)
        renderers.append(renderer)
    write_png(window, renderers, png_path, azimuth=-45, elevation=10, zoom=zoom,
              along=slab_axis)


def write_png(window, renderers, png_path, azimuth, elevation, zoom, along=None):
    """One camera for all `renderers`, fitted to the first and turned by `azimuth`
    and `elevation` (degrees), or looking straight along the axis `along`; render
    `window` into the PNG `png_path`."""
    first = renderers[0]
    camera = first.GetActiveCamera()
    if along is None:
        first.ResetCamera()
        camera.Azimuth(azimuth)
        camera.Elevation(elevation)
    else:
        direction = [0.0, 0.0, 0.0]
        direction[along] = 1.0
        camera.SetFocalPoint(0.0, 0.0, 0.0)
        camera.SetPosition(*direction)
        camera.SetViewUp(*([0.0, 0.0, -1.0] if along == 1 else [0.0, 1.0, 0.0]))
        first.ResetCamera()
    camera.Zoom(zoom)
    first.ResetCameraClippingRange()
    for renderer in renderers[1:]:
        renderer.SetActiveCamera(camera)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    folder = os.path.dirname(os.path.abspath(png_path))
    os.makedirs(folder, exist_ok=True)
    writer = vtkPNGWriter()
    writer.SetFileName(png_path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("files", nargs="+", help="point clouds, left to right")
    parser.add_argument("--output", required=True, help="the PNG to write")
    parser.add_argument("--titles", default="", help="comma-separated panel titles")
    parser.add_argument("--zoom", type=float, default=1.9, help="camera zoom (1.9)")
    parser.add_argument("--point-size", type=float, default=2, help="point size in pixels (2)")
    parser.add_argument("--slab", choices=sorted(AXES), help="show a thin slab across this axis")
    parser.add_argument("--slab-width", type=float, default=0.03,
                        help="the slab's width, a fraction of the extent (0.03)")
    parser.add_argument("--slab-at", type=float, default=0.5,
                        help="the slab's centre, a fraction of the extent (0.5)")
    args = parser.parse_args(argv)
    if not os.environ.get("DISPLAY"):
        sys.exit("render_clouds: no X display (run under xvfb-run -a)")
    render([read(path) for path in args.files], args.output,
           titles=args.titles.split(",") if args.titles else (), zoom=args.zoom,
           point_size=args.point_size, slab_axis=AXES.get(args.slab), slab_width=args.slab_width,
           slab_at=args.slab_at)
    print(f"wrote     {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
