# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The ParaView plugin, in pvpython or pvbatch: it loads, both proxies exist under
their labels (paraview.simple names RBFKNNSmooth and GridDecimatePoints) in the
"Point Cloud" menu category, each property's XML default equals the C++ initialiser,
each range domain equals the C++ clamp, every property can be set and read back, and
the filters run through paraview.simple on the sample with the same output as the
wrapped classes.

  pvpython TestRBFKNNPluginProperties.py --plugin RBFKNN.so --data Data/scan.vtp
"""
import argparse
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, XMLPolyDataReader
import paraview.simple

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
# Imported first, so that the proxies' VTK objects come wrapped as their own classes.
from rbfknn import vtkGridDecimatePoints, vtkRBFKNNSmoothFilter

FAILURES = []


def check(condition, what):
    if not condition:
        FAILURES.append(what)
        print(f"FAILED: {what}")


def c_object(proxy):
    return proxy.GetClientSideObject()


def check_proxy(proxy, label, values):
    """Defaults, domains, set and read back."""
    xml = proxy.SMProxy
    check(xml.GetXMLLabel() == label, f"label {xml.GetXMLLabel()} != {label}")
    hints = xml.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    check(menu is not None and menu.GetAttribute("category") == "Point Cloud",
          f"{label}: ShowInMenu category Point Cloud")
    vtk_object = c_object(proxy)
    names = [p for p in proxy.ListProperties() if p not in ("Input", "ComputedRadius")]
    for name in names:
        prop = xml.GetProperty(name)
        elements = [prop.GetElement(i) for i in range(prop.GetNumberOfElements())]
        default = elements if len(elements) > 1 else elements[0]
        getter = getattr(vtk_object, "Get" + name)
        cxx = getter()
        if isinstance(cxx, tuple):
            cxx = list(cxx)
        if isinstance(cxx, bool):
            cxx = int(cxx)
        check(default == cxx, f"{label}.{name}: XML default {default} != C++ {cxx}")
        # Range domains against the clamp macros: below the minimum (above the
        # maximum) the C++ setter must land on the domain's bound.
        domain = prop.FindDomain("vtkSMIntRangeDomain") or prop.FindDomain("vtkSMDoubleRangeDomain")
        if domain is not None:
            setter = getattr(vtk_object, "Set" + name)
            width = prop.GetNumberOfElements()
            for bound, exists, outside in (
                    (domain.GetMinimum, domain.GetMinimumExists, lambda b: b - 1 - abs(b)),
                    (domain.GetMaximum, domain.GetMaximumExists, lambda b: 10 * b + 1)):
                if not exists(0):
                    continue
                limit = bound(0)
                setter(*([outside(limit)] * width))
                got = getter()
                got = got[0] if isinstance(got, tuple) else got
                check(abs(got - limit) <= 1e-12 * max(1.0, abs(limit)),
                      f"{label}.{name}: clamped to {got}, domain bound {limit}")
            prop.ResetToDefault()
            proxy.UpdateVTKObjects()
    # Set through the proxy, read back from the proxy and from the VTK object.
    for name, value in values.items():
        proxy.SetPropertyWithName(name, value)
        proxy.UpdateVTKObjects()
        got = proxy.GetPropertyValue(name)
        if isinstance(value, str):  # an enumeration, read back as its text
            got = proxy.GetProperty(name).GetData()
        elif not isinstance(got, (int, float)):
            got = list(got)
        check(got == value, f"{label}.{name}: set {value}, proxy reads {got}")
        cxx = getattr(vtk_object, "Get" + name)()
        cxx = list(cxx) if isinstance(cxx, tuple) else cxx
        if not isinstance(value, str):
            check(cxx == value or (isinstance(cxx, bool) and int(cxx) == value),
                  f"{label}.{name}: set {value}, C++ reads {cxx}")
    for name in values:
        xml.GetProperty(name).ResetToDefault()
    proxy.UpdateVTKObjects()


def points_of(data):
    return vtk_to_numpy(data.GetPoints().GetData())


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    args, _ = parser.parse_known_args()

    LoadPlugin(args.plugin, remote=False)  # adds the filters to paraview.simple
    check(hasattr(paraview.simple, "RBFKNNSmooth"), "paraview.simple.RBFKNNSmooth exists")
    check(hasattr(paraview.simple, "GridDecimatePoints"), "paraview.simple.GridDecimatePoints")

    reader = XMLPolyDataReader(FileName=[args.data])
    smooth = paraview.simple.RBFKNNSmooth(Input=reader)
    decimate = paraview.simple.GridDecimatePoints(Input=smooth)
    check_proxy(smooth, "RBF KNN Smooth", {
        "NumberOfNeighbors": 16, "NumberOfIterations": 3, "RemoveOutliers": 0,
        "OutlierThreshold": 5, "KernelSize": 3, "SigmaScale": 0.75, "Radius": 0.05,
        "InitialRadius": 0.01, "RadiusStep": 0.2, "OutputPointsPrecision": "Double",
        "MappingMode": "Tangent Plane", "OutlierMode": "Statistical", "OutlierDeviations": 2.5,
        "ComputeNormals": 1, "NormalOrientationMode": "Consistent", "Viewpoint": [1.0, -2.0, 3.5],
        "ComputeDisplacement": 1, "ComputeOutlierFlags": 1, "FeaturePreserving": 1})
    # FeaturePreserving shows in the Tangent Plane mode only.
    hints = smooth.SMProxy.GetProperty("FeaturePreserving").GetHints()
    decorator = hints.FindNestedElementByName("PropertyWidgetDecorator") if hints else None
    check(decorator is not None and decorator.GetAttribute("property") == "MappingMode" and
          decorator.GetAttribute("value") == "1", "FeaturePreserving: shown with Tangent Plane")
    # The orientation shows with the normals only, the viewpoint for its mode only.
    hints = smooth.SMProxy.GetProperty("NormalOrientationMode").GetHints()
    decorator = hints.FindNestedElementByName("PropertyWidgetDecorator") if hints else None
    check(decorator is not None and decorator.GetAttribute("property") == "ComputeNormals" and
          decorator.GetAttribute("value") == "1", "NormalOrientationMode: shown with ComputeNormals")
    hints = smooth.SMProxy.GetProperty("Viewpoint").GetHints()
    composite = hints.FindNestedElementByName("PropertyWidgetDecorator") if hints else None
    expression = composite.FindNestedElementByName("Expression") if composite else None
    gates = set()
    for i in range(expression.GetNumberOfNestedElements() if expression else 0):
        element = expression.GetNestedElement(i)
        gates.add((element.GetAttribute("property"), element.GetAttribute("value")))
    check(composite is not None and composite.GetAttribute("type") == "CompositeDecorator" and
          expression.GetAttribute("type") == "and" and
          gates == {("ComputeNormals", "1"), ("NormalOrientationMode", "1")},
          f"Viewpoint: shown with ComputeNormals and Viewpoint orientation only ({gates})")
    # The enumeration's values are the C++ constants.
    domain = smooth.SMProxy.GetProperty("NormalOrientationMode").FindDomain("vtkSMEnumerationDomain")
    entries = {domain.GetEntryText(i): domain.GetEntryValue(i) for i in range(domain.GetNumberOfEntries())}
    check(entries == {"None": vtkRBFKNNSmoothFilter.NONE, "Viewpoint": vtkRBFKNNSmoothFilter.VIEWPOINT,
                      "Consistent": vtkRBFKNNSmoothFilter.CONSISTENT},
          f"NormalOrientationMode entries {entries}")
    # The outlier parameters show only for their own mode.
    for name, mode in (("OutlierThreshold", "0"), ("OutlierDeviations", "1")):
        hints = smooth.SMProxy.GetProperty(name).GetHints()
        decorator = hints.FindNestedElementByName("PropertyWidgetDecorator") if hints else None
        check(decorator is not None and decorator.GetAttribute("property") == "OutlierMode" and
              decorator.GetAttribute("value") == mode,
              f"{name}: shown only for OutlierMode {mode}")
    check_proxy(decimate, "Grid Decimate Points", {
        "GridResolution": [20, 30, 40], "NumberOfNeighbors": 9, "MinimumSupport": 2,
        "RadiusMode": "Density Radius", "Radius": 0.03, "InitialRadius": 0.01,
        "RadiusStep": 0.2, "OutputPointsPrecision": "Single", "GridSizing": "Target Count",
        "Spacing": [0.01, 0.02, 0.03], "TargetNumberOfPoints": 5000})
    for name, mode in (("GridResolution", "0"), ("Spacing", "1"), ("TargetNumberOfPoints", "2")):
        hints = decimate.SMProxy.GetProperty(name).GetHints()
        decorator = hints.FindNestedElementByName("PropertyWidgetDecorator") if hints else None
        check(decorator is not None and decorator.GetAttribute("property") == "GridSizing" and
              decorator.GetAttribute("value") == mode, f"{name}: shown with GridSizing {mode}")

    # The same results as the wrapped classes.
    smooth.NumberOfIterations = 2
    decimate.GridResolution = [30, 30, 30]
    decimate.UpdatePipeline()
    via_proxy = servermanager.Fetch(decimate)
    via_smooth = servermanager.Fetch(smooth)

    r = vtkXMLPolyDataReader()
    r.SetFileName(args.data)
    s = vtkRBFKNNSmoothFilter()
    s.SetInputConnection(r.GetOutputPort())
    s.SetNumberOfIterations(2)
    d = vtkGridDecimatePoints()
    d.SetInputConnection(s.GetOutputPort())
    d.SetGridResolution(30, 30, 30)
    d.Update()
    check((points_of(s.GetOutput()) == points_of(via_smooth)).all(), "smoothing equals the class")
    smooth.ComputeNormals = 1
    smooth.NormalOrientationMode = "Viewpoint"
    smooth.Viewpoint = [0.0, 0.0, 5.0]
    with_normals = servermanager.Fetch(smooth)
    s.ComputeNormalsOn()
    s.SetNormalOrientationModeToViewpoint()
    s.SetViewpoint(0.0, 0.0, 5.0)
    s.Update()
    check((vtk_to_numpy(s.GetOutput().GetPointData().GetNormals()) ==
           vtk_to_numpy(with_normals.GetPointData().GetNormals())).all(),
          "normals through the proxy equal the class's")
    smooth.ComputeNormals = 0
    check((points_of(d.GetOutput()) == points_of(via_proxy)).all(), "decimation equals the class")
    smooth.UpdatePropertyInformation()
    check(abs(smooth.ComputedRadius - s.GetComputedRadius()) < 1e-15, "ComputedRadius information")
    print(f"{via_smooth.GetNumberOfPoints()} smoothed, {via_proxy.GetNumberOfPoints()} decimated "
          f"points through paraview.simple, equal to the wrapped classes")
    print(f"{0 if FAILURES else 1} passed, {len(FAILURES)} failed")
    sys.exit(1 if FAILURES else 0)


if __name__ == "__main__":
    main()
