# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Run by the ParaView GUI for Scripts/paraview-gui-picture.sh: paraview --script=THIS.

Loads the plugin ($RBFKNN_PLUGIN), opens the sample ($RBFKNN_DATA), applies RBF KNN
Smooth and Grid Decimate Points with their defaults, shows the decimated cloud coloured
by SupportCount with its colour bar, selects the smoothing filter so that the
Properties panel shows its properties, and then writes the file $RBFKNN_READY for the
shell script, which grabs the screen once the GUI has drawn all that.
"""
import os

from paraview.simple import (ColorBy, GetActiveViewOrCreate, Hide, LoadPlugin, OpenDataFile,
                             RenameSource, Render, ResetCamera, SetActiveSource, Show)
import paraview.simple

LoadPlugin(os.environ["RBFKNN_PLUGIN"], remote=False)
cloud = OpenDataFile(os.environ["RBFKNN_DATA"])
smooth = paraview.simple.RBFKNNSmooth(Input=cloud)
decimate = paraview.simple.GridDecimatePoints(Input=smooth)
RenameSource("scan.vtp", cloud)
view = GetActiveViewOrCreate("RenderView")
for proxy in (cloud, smooth):
    Show(proxy, view)
    Hide(proxy, view)
display = Show(decimate, view)
display.SetRepresentationType("Points")
display.PointSize = 3
ColorBy(display, ("POINTS", "SupportCount"))
display.SetScalarBarVisibility(view, True)
view.CameraPosition = [0.0, 0.0, 10.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
ResetCamera(view)
view.OrientationAxesVisibility = 1
SetActiveSource(smooth)
Render(view)
with open(os.environ["RBFKNN_READY"], "w", encoding="utf-8") as ready:
    ready.write(f"{smooth.GetDataInformation().GetNumberOfPoints()} "
                f"{decimate.GetDataInformation().GetNumberOfPoints()}\n")
