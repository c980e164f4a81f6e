# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin's filters in a parallel pvbatch give the serial answer.

  mpirun -np N pvbatch --mpi TestRBFKNNPluginMPI.py --plugin RBFKNN.so --data Data/scan.vtp

The script (on the first rank; the others serve the pipeline) reads the sample,
spreads its points over the ranks with ParaView's Distribute Points filter, smooths
(4 iterations) and decimates (50^3) them with the plugin's proxies, fetches both
results, and compares them, sorted, with the wrapped classes run serially on the
whole file (controller None), to 1e-12.
"""
import argparse
import sys

from paraview import servermanager
from paraview.simple import DistributePoints, LoadPlugin, XMLPolyDataReader
import paraview.simple

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from rbfknn import vtkGridDecimatePoints, vtkRBFKNNSmoothFilter
from rbfknn_compare import max_difference, sorted_points


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    args, _ = parser.parse_known_args()
    LoadPlugin(args.plugin, remote=False)
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()

    reader = XMLPolyDataReader(FileName=[args.data])
    spread = DistributePoints(Input=reader)
    smooth = paraview.simple.RBFKNNSmooth(Input=spread, NumberOfIterations=4)
    decimate = paraview.simple.GridDecimatePoints(Input=smooth, GridResolution=[50, 50, 50])
    decimate.UpdatePipeline()
    pieces = [spread.GetDataInformation().DataInformation.GetNumberOfPoints()]
    got_smooth = sorted_points(servermanager.Fetch(smooth))
    got_decimate = sorted_points(servermanager.Fetch(decimate))

    r = vtkXMLPolyDataReader()
    r.SetFileName(args.data)
    s = vtkRBFKNNSmoothFilter()
    s.SetController(None)
    s.SetNumberOfIterations(4)
    s.SetInputConnection(r.GetOutputPort())
    d = vtkGridDecimatePoints()
    d.SetController(None)
    d.SetGridResolution(50, 50, 50)
    d.SetInputConnection(s.GetOutputPort())
    d.Update()
    failures = 0
    for name, got, expected in (("smoothing", got_smooth, sorted_points(s.GetOutput())),
                                ("decimation", got_decimate, sorted_points(d.GetOutput()))):
        diff = max_difference(got, expected)
        ok = diff <= 1e-12
        failures += 0 if ok else 1
        print(f"{ranks} rank(s), plugin {name}: {len(got)} points (serial {len(expected)}), "
              f"max difference {diff:.3g}: {'ok' if ok else 'FAILED'}", flush=True)
    print(f"{pieces[0]} points distributed", flush=True)
    if failures:
        sys.exit(1)  # on success, end normally: sys.exit skips pvbatch's MPI finalize


if __name__ == "__main__":
    main()
