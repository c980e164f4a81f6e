# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""GUI smoke test, run by the `paraview` executable itself:

  xvfb-run -a paraview --script=TestRBFKNNGuiSmoke.py --exit

The plugin path, the sample, the parameter page and a result file come from the
environment (RBFKNN_PLUGIN, RBFKNN_DATA, RBFKNN_PARAMETERS, RBFKNN_RESULT). The
script loads the plugin, applies "RBF KNN Smooth" and "Grid Decimate Points" to the
sample, shows both and saves a screenshot next to the result. It then holds each
filter's panel to Documentation/Parameters.md: every property the page lists in the
"default" or "advanced" panel is there, in that panel, with a documentation text, and
the ones the page says are shown in one mode only carry a visibility decorator; every
property the panel shows is on the page. It writes "ok <points> <points>
<properties>" into the result file. RunParaViewGui.cmake fails the test when that
line is missing, so a missing plugin or filter (the script raising) fails it too.
"""
import os
import re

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


def documented(page):
    """{label: {property: (panel, meaning)}} from the page's tables, per filter section."""
    tables, label = {}, None
    for line in open(page, encoding="utf-8"):
        heading = re.match(r'^## .*\("(.+)"\)', line)
        if heading:
            label = heading.group(1)
            tables[label] = {}
        row = re.match(r"^\| `(\w+)` \| (default|advanced|-) \| [^|]* \| (.*) \|$", line)
        if row and label:
            tables[label][row.group(1)] = (row.group(2), row.group(3))
    return tables


def check_panel(proxy, rows):
    """The panel of `proxy` against its table; returns the number of properties checked."""
    sm = proxy.SMProxy
    shown = set()
    it = sm.NewPropertyIterator()
    it.Begin()
    while not it.IsAtEnd():
        prop = it.GetProperty()
        if (not prop.GetInformationOnly() and it.GetKey() != "Input"
                and prop.GetPanelVisibility() != "never"):
            shown.add(it.GetKey())
        it.Next()
    listed = {name for name, (panel, _) in rows.items() if panel != "-"}
    if shown != listed:
        raise RuntimeError(f"{sm.GetXMLLabel()}: panel {sorted(shown)} but the page lists "
                           f"{sorted(listed)}")
    for name in listed:
        panel, meaning = rows[name]
        prop = sm.GetProperty(name)
        if prop.GetPanelVisibility() != panel:
            raise RuntimeError(f"{name}: panel {prop.GetPanelVisibility()}, page {panel}")
        doc = prop.GetDocumentation()
        if doc is None or not doc.GetDescription().strip():
            raise RuntimeError(f"{name}: no documentation in the panel")
        hints = prop.GetHints()
        decorated = hints is not None and hints.FindNestedElementByName(
            "PropertyWidgetDecorator") is not None
        if ("shown in that mode" in meaning) != decorated:
            raise RuntimeError(f"{name}: decorator {decorated}, page says '{meaning}'")
    return len(listed)


tables = documented(os.environ["RBFKNN_PARAMETERS"])
checked = check_panel(smooth, tables["RBF KNN Smooth"])
checked += check_panel(decimate, tables["Grid Decimate Points"])
with open(result, "w", encoding="utf-8") as handle:
    handle.write(f"ok {smoothed} {decimated} {checked}\n")
