# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch baseline image: the sample smoothed by "RBF KNN Smooth" (grey points) and
decimated by "Grid Decimate Points" (larger points coloured by SupportCount), shown
in one 300x300 render view with a fixed camera, compared with a PNG baseline by VTK's
image comparison.

  pvbatch TestRBFKNNPluginImage.py --plugin RBFKNN.so --data Data/scan.vtp \\
      -V Testing/Data/Baseline/TestRBFKNNPluginImage.png -T <temporary folder>

The screenshot is compared with vtkTesting.RegressionTest (threshold 0.15) rather
than smtesting.DoRegressionTesting, which fails with GLXBadContext under Xvfb here.
"""
import argparse
import os
import sys

from paraview.simple import (ColorBy, CreateView, LoadPlugin, Render, SaveScreenshot, Show,
                             XMLPolyDataReader)
import paraview.simple
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("-V", dest="baseline", required=True)
    parser.add_argument("-T", dest="temporary", required=True)
    args, _ = parser.parse_known_args()

    LoadPlugin(args.plugin, remote=False)
    reader = XMLPolyDataReader(FileName=[args.data])
    smooth = paraview.simple.RBFKNNSmooth(Input=reader, MappingMode="Distance")  # the baseline's mode
    smooth.NumberOfIterations = 4
    decimate = paraview.simple.GridDecimatePoints(Input=smooth)
    decimate.GridResolution = [50, 50, 50]

    view = CreateView("RenderView")
    view.ViewSize = [300, 300]
    view.OrientationAxesVisibility = 0
    view.Background = [0.1, 0.1, 0.15]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    smoothed = Show(smooth, view)
    smoothed.SetRepresentationType("Points")
    ColorBy(smoothed, None)
    smoothed.AmbientColor = smoothed.DiffuseColor = [0.6, 0.6, 0.6]
    smoothed.PointSize = 1
    decimated = Show(decimate, view)
    decimated.SetRepresentationType("Points")
    ColorBy(decimated, ("POINTS", "SupportCount"))
    decimated.RescaleTransferFunctionToDataRange(False, True)
    decimated.PointSize = 3
    view.CameraPosition = [1.6, 1.4, 5.6]
    view.CameraFocalPoint = [0.0, 0.5, 0.1]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30
    Render(view)
    name = os.path.splitext(os.path.basename(args.baseline))[0]
    os.makedirs(args.temporary, exist_ok=True)
    screenshot = os.path.join(args.temporary, name + ".png")
    SaveScreenshot(screenshot, view, ImageResolution=[300, 300])

    testing = vtkTesting()
    for argument in ("-V", args.baseline, "-T", args.temporary):
        testing.AddArgument(argument)
    image = vtkPNGReader()
    image.SetFileName(screenshot)
    image.Update()
    passed = False
    if not os.path.isfile(args.baseline):
        print(f"no baseline {args.baseline}: the image is {screenshot}")
    else:
        passed = testing.RegressionTest(image, 0.15) == vtkTesting.PASSED
    print(f"{1 if passed else 0} passed, {0 if passed else 1} failed")
    # Exiting with a live render view ends pvbatch with GLXBadContext under Xvfb.
    paraview.simple.Delete(view)
    del view
    sys.exit(0 if passed else 1)


if __name__ == "__main__":
    main()
