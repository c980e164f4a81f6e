# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Print a SHA-256 digest of every output of both filters over a matrix of settings,
one line per run, so that two builds can be compared bit for bit:

  . Scripts/env.sh
  /usr/bin/python3 Scripts/output-digest.py > before.txt     # on the old build
  /usr/bin/python3 Scripts/output-digest.py > after.txt      # on the new build
  diff before.txt after.txt                         # empty: bit for bit the same

Under MPI every rank runs the same matrix on its contiguous piece of the cloud and
writes its own lines, prefixed by its rank:

  mpiexec -np 2 pvbatch --mpi --symmetric Scripts/output-digest.py --mpi --output d
  cat d.rank* > mpi.txt

(each rank writes its own file, d.rank0, d.rank1, ..., so that no lines interleave).

The inputs are synthetic (a noisy sphere with far points, a noisy plane with a
crease, a float copy, a polydata with cells), made from a fixed seed. Each line
names the filter, the settings, the number of output points and the digest of the
points, every point-data array and every field-data array.
"""
import argparse
import hashlib
import itertools
import sys

import numpy as np
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

import rbfknn


def cloud(name, dtype):
    rng = np.random.default_rng(20261215)
    if name == "sphere":
        d = rng.normal(size=(8000, 3))
        d /= np.linalg.norm(d, axis=1)[:, None]
        d *= 1.0 + 0.01 * rng.normal(size=(8000, 1))
        d = np.vstack([d, rng.uniform(-1.5, 1.5, size=(80, 3))])
    else:  # a folded plane: two faces meeting at a 90 degree crease, and noise
        u = rng.uniform(-1, 1, size=(8000, 2))
        d = np.c_[u[:, 0], u[:, 1], np.abs(u[:, 0])] + 0.005 * rng.normal(size=(8000, 3))
    data = vtkPolyData()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(d.astype(dtype)), deep=True))
    data.SetPoints(points)
    value = numpy_to_vtk(d[:, 0] + 2 * d[:, 1] * d[:, 2], deep=True)
    value.SetName("Value")
    data.GetPointData().AddArray(value)
    label = numpy_to_vtk((np.arange(len(d)) % 7).astype(np.int32), deep=True)
    label.SetName("Label")
    data.GetPointData().AddArray(label)
    if name == "plane":  # cells: vertices for the first half, lines over the rest
        cells = vtkCellArray()
        for i in range(0, len(d) // 2):
            cells.InsertNextCell(1)
            cells.InsertCellPoint(i)
        data.SetVerts(cells)
        lines = vtkCellArray()
        for i in range(len(d) // 2, len(d) - 1, 2):
            lines.InsertNextCell(2)
            lines.InsertCellPoint(i)
            lines.InsertCellPoint(i + 1)
        data.SetLines(lines)
    return data


def piece(data, rank, size):
    """Rank's contiguous share of the points (with point data), no cells."""
    n = data.GetNumberOfPoints()
    lo, hi = n * rank // size, n * (rank + 1) // size
    whole = dsa.WrapDataObject(data)
    out = vtkPolyData()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(whole.Points[lo:hi]), deep=True))
    out.SetPoints(points)
    for name in ("Value", "Label"):
        array = numpy_to_vtk(np.ascontiguousarray(whole.PointData[name][lo:hi]), deep=True)
        array.SetName(name)
        out.GetPointData().AddArray(array)
    return out


def digest(output):
    h = hashlib.sha256()
    o = dsa.WrapDataObject(output)
    if output.GetNumberOfPoints():
        h.update(np.ascontiguousarray(o.Points).tobytes())
    for attributes in (output.GetPointData(), output.GetFieldData()):
        for a in range(attributes.GetNumberOfArrays()):
            array = attributes.GetAbstractArray(a)
            h.update((array.GetName() or "").encode())
            if array.IsNumeric():
                h.update(np.ascontiguousarray(vtk_to_numpy(array)).tobytes())
            else:
                values = (array.GetVariantValue(i).ToString() for i in range(array.GetNumberOfValues()))
                h.update("\0".join(values).encode())
    for cells in ("GetVerts", "GetLines"):
        c = getattr(output, cells)()
        h.update(str(c.GetNumberOfCells()).encode())
        if c.GetNumberOfCells():
            h.update(vtk_to_numpy(c.GetConnectivityArray()).tobytes())
    return output.GetNumberOfPoints(), h.hexdigest()[:16]


SMOOTH = {
    "MappingMode": ["Distance", "TangentPlane"],
    "OutlierMode": ["NeighborCount", "Statistical"],
    "NumberOfIterations": [0, 1, 3],
    "RemoveOutliers": [1, 0],
}
SMOOTH_EXTRAS = [
    {},
    {"NumberOfNeighbors": 12, "KernelSize": 3, "Radius": 0.2},
    {"ComputeNormals": 1, "NormalOrientationMode": "None", "ComputeDisplacement": 1,
     "ComputeOutlierFlags": 1},
    {"ComputeNormals": 1, "NormalOrientationMode": "Viewpoint", "Viewpoint": (0, 0, 5)},
    {"ComputeNormals": 1, "NormalOrientationMode": "Consistent"},
]
DECIMATE = [
    {"GridResolution": (10, 10, 10)},
    {"GridResolution": (40, 40, 40)},
    {"GridResolution": (40, 40, 40), "MinimumSupport": 5, "NumberOfNeighbors": 10},
    {"GridResolution": (25, 30, 35), "RadiusMode": "DensityRadius"},
    {"GridResolution": (20, 20, 20), "Radius": 0.3},
    {"GridResolution": (200, 200, 200)},
]


def configure(f, settings):
    for key, value in settings.items():
        if isinstance(value, str):
            getattr(f, "Set%sTo%s" % (key, value))()
        elif isinstance(value, tuple):
            getattr(f, "Set" + key)(*value)
        else:
            getattr(f, "Set" + key)(value)


def run(make, settings, data, controller, locator):
    f = make()
    configure(f, settings)
    if controller is not None:
        f.SetController(controller)
    if locator:
        from vtkmodules.vtkCommonDataModel import vtkKdTreePointLocator
        f.SetLocator(vtkKdTreePointLocator())
    f.SetInputData(data)
    f.Update()
    return digest(f.GetOutput())


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--mpi", action="store_true", help="each rank runs on its piece")
    parser.add_argument("--output", help="write here (under MPI: OUTPUT.rankN) instead of stdout")
    args = parser.parse_args()
    controller, prefix, rank = None, "", None
    inputs = {(c, t): cloud(c, t) for c in ("sphere", "plane") for t in ("float64", "float32")}
    if args.mpi:
        from vtkmodules.vtkParallelCore import vtkMultiProcessController
        controller = vtkMultiProcessController.GetGlobalController()
        rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
        prefix = "rank %d/%d " % (rank, size)
        inputs = {key: piece(data, rank, size) for key, data in inputs.items()}
    out = sys.stdout
    if args.output:
        out = open(args.output + ("" if rank is None else ".rank%d" % rank), "w")
    for (name, dtype), data in inputs.items():
        keys = list(SMOOTH)
        for values in itertools.product(*(SMOOTH[k] for k in keys)):
            for extra in SMOOTH_EXTRAS:
                settings = dict(zip(keys, values), **extra)
                if args.mpi and settings.get("NormalOrientationMode") == "Consistent":
                    continue
                n, d = run(rbfknn.vtkRBFKNNSmoothFilter, settings, data, controller, False)
                print(prefix + "smooth %s %s %s -> %d %s" % (name, dtype, settings, n, d), file=out, flush=True)
        for settings in DECIMATE:
            for locator in (False, True):
                n, d = run(rbfknn.vtkGridDecimatePoints, settings, data, controller, locator)
                print(prefix + "decimate %s %s %s locator=%s -> %d %s"
                      % (name, dtype, settings, locator, n, d), file=out, flush=True)


main()
