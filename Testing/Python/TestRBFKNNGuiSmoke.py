# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""GUI smoke test, run by the `paraview` executable itself:

  xvfb-run -a paraview --script=TestRBFKNNGuiSmoke.py --exit

The plugin path, the sample and a result file come from the environment
(RBFKNN_PLUGIN, RBFKNN_DATA, RBFKNN_RESULT). The script loads the plugin, applies
"RBF KNN Smooth" and "Grid Decimate Points" to the sample, shows both, saves a
screenshot next to the result, and writes "ok <points> <points>" into the result
file. RunParaViewGui.cmake fails the test when that line is missing, so a missing
plugin or filter (the script raising) fails it too.
"""
import os

from paraview.simple import (GetActiveViewOrCreate, LoadPlugin, Render, SaveScreenshot, Show,
                             XMLPolyDataReader)
import paraview.simple

result = os.environ["RBFKNN_RESULT"]
LoadPlugin(os.environ["RBFKNN_PLUGIN"], remote=False)
reader = XMLPolyDataReader(FileName=[os.environ["RBFKNN_DATA"]])
smooth = paraview.simple.RBFKNNSmooth(Input=reader)
smooth.NumberOfIterations = 2
decimate = paraview.simple.GridDecimatePoints(Input=smooth)
view = GetActiveViewOrCreate("RenderView")
Show(smooth, view)
Show(decimate, view)
Render(view)
SaveScreenshot(os.path.splitext(result)[0] + ".png", view, ImageResolution=[400, 300])
smoothed = smooth.GetDataInformation().GetNumberOfPoints()
decimated = decimate.GetDataInformation().GetNumberOfPoints()
with open(result, "w", encoding="utf-8") as handle:
    handle.write(f"ok {smoothed} {decimated}\n")
