# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Both filters under MPI give the serial answer.

  mpirun -np N pvbatch --mpi --symmetric TestRBFKNNMPI.py [--redistribute]

Every rank builds the same cloud (a noisy sphere with a few far points, in the order
of increasing x), takes an uneven contiguous piece of it (on 3 ranks and more, rank 1
holds nothing), and runs the filters on its piece with the global controller. With
--redistribute the pieces are first spread spatially by vtkRedistributeDataSetFilter,
as RedistributeDataSet does in ParaView; then rank 1's piece is emptied and the last
rank's made all NaN, and the serial reference is the pieces in rank order. The
pieces' outputs, gathered, must equal the serial run on the whole cloud (on rank 0,
controller None), compared after sorting, to 1e-12: smoothing with 1 and 4
iterations in the default modes, with TangentPlane + Statistical and with
TangentPlane + FeaturePreserving; the normals
(NONE, and VIEWPOINT facing a fixed point or each point's own ScannerPosition),
curvature, displacement and outlier flags, with
outliers kept; the CONSISTENT orientation, refused with an error on more than one
rank (and run on one); decimation on
10^3 and 40^3 grids, with the grid and the density radius, point data included. A
composite input with a block on rank 0 only: every rank walks every leaf, so nothing
hangs, and each block equals its serial result.
"""
import random
import sys

from paraview.simple import *  # noqa: F401,F403 (without it pvbatch --mpi hangs at exit)
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkParallelCore import vtkMultiProcessController

from rbfknn import vtkGridDecimatePoints, vtkRBFKNNSmoothFilter
from rbfknn_compare import max_difference, sorted_points


def cloud_points():
    rng = random.Random(71)
    pts = []
    for _ in range(6000):
        x, y, z = (rng.gauss(0, 1) for _ in range(3))
        r = (x * x + y * y + z * z) ** 0.5
        s = 1.0 + rng.gauss(0, 0.01)
        pts.append((s * x / r, s * y / r, s * z / r))
    pts += [(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5))
            for _ in range(60)]
    pts.sort()
    return pts


def polydata(pts):
    points = vtkPoints()
    points.SetDataTypeToDouble()
    value = vtkDoubleArray()
    value.SetName("Value")
    # Two scans merged: the upper half seen from above, the lower from below.
    scanner = vtkDoubleArray()
    scanner.SetName("ScannerPosition")
    scanner.SetNumberOfComponents(3)
    for p in pts:
        points.InsertNextPoint(p)
        value.InsertNextValue(p[0] + 2 * p[1] * p[2])
        scanner.InsertNextTuple3(0.0, 0.0, 4.0 if p[2] >= 0.0 else -4.0)
    data = vtkPolyData()
    data.SetPoints(points)
    data.GetPointData().AddArray(value)
    data.GetPointData().AddArray(scanner)
    return data


def piece(pts, rank, size):
    """Uneven contiguous pieces; rank 1 of 3 or more gets nothing."""
    weights = [1.0 + 2.0 * r for r in range(size)]
    if size >= 3:
        weights[1] = 0.0
    total = sum(weights)
    bounds = [0]
    for w in weights:
        bounds.append(bounds[-1] + w / total)
    lo, hi = (int(round(b * len(pts))) for b in (bounds[rank], bounds[rank + 1]))
    return pts[lo:hi]


def redistribute(data, controller):
    """`data` spread spatially over the ranks; then rank 1 holds nothing and the last
    rank only NaN points (on 3 ranks or more). Returns the new piece and the whole
    cloud, the pieces in rank order."""
    import math
    from vtkmodules.vtkCommonDataModel import vtkCellArray
    from vtkmodules.vtkFiltersParallelDIY2 import vtkRedistributeDataSetFilter
    rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    verts = vtkCellArray()
    for i in range(data.GetNumberOfPoints()):
        verts.InsertNextCell(1)
        verts.InsertCellPoint(i)
    data.SetVerts(verts)
    spread = vtkRedistributeDataSetFilter()
    spread.SetController(controller)
    spread.SetInputData(data)
    spread.Update()
    out = spread.GetOutputDataObject(0)
    values = out.GetPointData().GetArray("Value")
    pts = [out.GetPoint(i) + (values.GetValue(i),) for i in range(out.GetNumberOfPoints())]
    if size >= 3 and rank == 1:
        pts = []
    if size >= 3 and rank == size - 1:
        pts = [(math.nan, math.nan, math.nan, 0.0)] * len(pts)
    local = vtkDoubleArray()
    local.SetNumberOfComponents(4)
    for row in pts:
        local.InsertNextTuple(row)
    everything = vtkDoubleArray()
    controller.AllGatherV(local, everything)
    rows = [everything.GetTuple(i) for i in range(everything.GetNumberOfTuples())]

    def cloud(rows):
        result = polydata([row[:3] for row in rows])
        column = result.GetPointData().GetArray("Value")
        for i, row in enumerate(rows):
            column.SetValue(i, row[3])
        return result

    return cloud(pts), cloud(rows), out.GetNumberOfPoints()


WIDTH = {"Value": 1, "Normals": 3, "Curvature": 1, "RBFKNNDisplacement": 3, "RBFKNNOutlier": 1}


def gather(controller, data, arrays=("Value",)):
    rows = sorted_points(data, *arrays)
    local = vtkDoubleArray()
    local.SetNumberOfComponents(3 + sum(WIDTH[a] for a in arrays))  # an empty piece has no arrays
    for row in rows:
        local.InsertNextTuple(row)
    everything = vtkDoubleArray()
    controller.AllGatherV(local, everything)
    return sorted(everything.GetTuple(i) for i in range(everything.GetNumberOfTuples()))


def main():
    controller = vtkMultiProcessController.GetGlobalController()
    rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    spread = "--redistribute" in sys.argv
    pts = cloud_points()
    mine = polydata(piece(pts, rank, size))
    whole = polydata(pts)
    if spread:
        mine, whole, received = redistribute(mine, controller)
        print(f"rank {rank}: {received} points after the redistribution", flush=True)
    failures = 0
    diagnostics = ("Value", "Normals", "Curvature", "RBFKNNDisplacement", "RBFKNNOutlier")
    normals = {"SetNumberOfIterations": 4, "SetMappingMode": 1, "SetComputeNormals": 1,
               "SetComputeDisplacement": 1, "SetComputeOutlierFlags": 1, "SetRemoveOutliers": 0}
    cases = [("smoothing, default modes, 1 iteration", vtkRBFKNNSmoothFilter,
              {"SetNumberOfIterations": 1}),
             ("smoothing, default modes, 4 iterations", vtkRBFKNNSmoothFilter,
              {"SetNumberOfIterations": 4}),
             ("smoothing, TangentPlane + Statistical, 4 iterations", vtkRBFKNNSmoothFilter,
              {"SetNumberOfIterations": 4, "SetMappingMode": 1, "SetOutlierMode": 1}),
             ("smoothing, TangentPlane + NeighborCount, 2 iterations", vtkRBFKNNSmoothFilter,
              {"SetNumberOfIterations": 2, "SetMappingMode": 1}),
             ("smoothing, TangentPlane + FeaturePreserving, 4 iterations", vtkRBFKNNSmoothFilter,
              {"SetNumberOfIterations": 4, "SetMappingMode": 1, "SetFeaturePreserving": 1}),
             ("smoothing, Distance + Statistical, 2 iterations", vtkRBFKNNSmoothFilter,
              {"SetNumberOfIterations": 2, "SetOutlierMode": 1}),
             # The noise estimate's median and the stopping rule's sums go through the
             # ranks: the serial passes and share, bit for bit.
             ("smoothing, the defaults (automatic iterations)", vtkRBFKNNSmoothFilter, {}),
             ("smoothing, Distance + Statistical, automatic iterations", vtkRBFKNNSmoothFilter,
              {"SetNumberOfIterations": -1, "SetMappingMode": 0, "SetOutlierMode": 1}),
             ("decimation, 10^3", vtkGridDecimatePoints, {"SetGridResolution": (10, 10, 10)}),
             ("decimation, 40^3", vtkGridDecimatePoints, {"SetGridResolution": (40, 40, 40)}),
             ("decimation, 25^3, density radius", vtkGridDecimatePoints,
              {"SetGridResolution": (25, 25, 25), "SetRadiusMode": 1}),
             ("decimation, Spacing 0.07 0.05 0.09", vtkGridDecimatePoints,
              {"SetGridSizing": 1, "SetSpacing": (0.07, 0.05, 0.09)}),
             ("normals NONE, diagnostics, TangentPlane, 4 iterations", vtkRBFKNNSmoothFilter,
              dict(normals, SetNormalOrientationMode=0), diagnostics),
             ("normals VIEWPOINT, diagnostics, Distance, 1 iteration", vtkRBFKNNSmoothFilter,
              dict(normals, SetNormalOrientationMode=1, SetViewpoint=(0.3, -4.0, 2.0),
                   SetUseScannerPosition=0, SetMappingMode=0, SetNumberOfIterations=1),
              diagnostics),
             ("normals VIEWPOINT, per-point ScannerPosition, TangentPlane, 1 iteration",
              vtkRBFKNNSmoothFilter, dict(normals, SetNormalOrientationMode=1,
                                          SetNumberOfIterations=1), diagnostics),
             ("normals NONE, 0 iterations (estimator)", vtkRBFKNNSmoothFilter,
              {"SetNumberOfIterations": 0, "SetComputeNormals": 1}, ("Value", "Normals"))]
    if size == 1:
        cases.append(("normals CONSISTENT, one rank", vtkRBFKNNSmoothFilter,
                      dict(normals, SetNormalOrientationMode=2), diagnostics))
    for case in cases:
        name, cls, options = case[:3]
        arrays = case[3] if len(case) > 3 else ("Value",)
        f = cls()
        for setter, value in options.items():
            getattr(f, setter)(*(value if isinstance(value, tuple) else (value,)))
        f.SetInputData(mine)
        f.Update()
        got = gather(controller, f.GetOutput(), arrays)
        traffic = vtkDoubleArray()
        traffic.SetNumberOfComponents(2)
        traffic.InsertNextTuple2(f.GetHaloMessagesSent(), f.GetHaloPointsReceived())
        traffics = vtkDoubleArray()
        controller.AllGatherV(traffic, traffics)
        if rank == 0:
            s = cls()
            s.SetController(None)
            for setter, value in options.items():
                getattr(s, setter)(*(value if isinstance(value, tuple) else (value,)))
            s.SetInputData(whole)
            s.Update()
            expected = sorted_points(s.GetOutput(), *arrays)
            diff = max_difference(got, expected)
            radius_ok = abs(f.GetComputedRadius() - s.GetComputedRadius()) <= 1e-12
            ok = diff <= 1e-12 and radius_ok
            failures += 0 if ok else 1
            print(f"{size} rank(s), {name}: {len(got)} points (serial {len(expected)}), "
                  f"max difference {diff:.3g}, radius {f.GetComputedRadius():.6g} "
                  f"(serial {s.GetComputedRadius():.6g}); halo messages per rank "
                  f"{[int(traffics.GetComponent(r, 0)) for r in range(size)]}: "
                  f"{'ok' if ok else 'FAILED'}", flush=True)
    # CONSISTENT needs the whole graph: on several ranks every rank refuses, with an
    # error and an empty output, and nothing hangs.
    if size > 1:
        from vtkmodules.vtkCommonCore import vtkCommand

        def refused(f, what):
            """One error and an empty output on this rank; 1 when not."""
            errors = []
            f.AddObserver(vtkCommand.ErrorEvent, lambda *args: errors.append(1))
            f.SetInputData(mine)
            f.Update()
            ok = len(errors) == 1 and f.GetOutput().GetNumberOfPoints() == 0
            print(f"{size} rank(s), rank {rank}, {what} refused: {len(errors)} error(s), "
                  f"{f.GetOutput().GetNumberOfPoints()} points: {'ok' if ok else 'FAILED'}",
                  flush=True)
            return 0 if ok else 1

        f = vtkRBFKNNSmoothFilter()
        f.SetComputeNormals(1)
        f.SetNormalOrientationModeToConsistent()
        failures += refused(f, "CONSISTENT")
        # So is the target search, before any collective call.
        f = vtkGridDecimatePoints()
        f.SetGridSizingToTargetCount()
        f.SetTargetNumberOfPoints(500)
        failures += refused(f, "TargetCount")
    if spread:
        finish(controller, rank, mine, failures)
        return
    # A composite input whose second block exists on rank 0 only: every rank walks
    # every leaf (collective calls meet, no hang); block 0 is the distributed cloud,
    # block 1 the cloud of rank 0's piece alone.
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
    blocks = vtkMultiBlockDataSet()
    blocks.SetBlock(0, mine)
    blocks.SetBlock(1, mine if rank == 0 else None)
    f = vtkRBFKNNSmoothFilter()
    f.SetInputData(blocks)
    f.Update()
    got = gather(controller, f.GetOutputDataObject(0).GetBlock(0))
    if rank == 0:
        whole_run = vtkRBFKNNSmoothFilter()
        whole_run.SetController(None)
        whole_run.SetInputData(whole)
        whole_run.Update()
        alone = vtkRBFKNNSmoothFilter()
        alone.SetController(None)
        alone.SetInputData(mine)
        alone.Update()
        second = f.GetOutputDataObject(0).GetBlock(1)
        diffs = (max_difference(got, sorted_points(whole_run.GetOutput(), "Value")),
                 max_difference(sorted_points(second, "Value"),
                                sorted_points(alone.GetOutput(), "Value")))
        ok = max(diffs) <= 1e-12
        failures += 0 if ok else 1
        print(f"{size} rank(s), composite input, block 1 on rank 0 only: max differences "
              f"{diffs[0]:.3g} (block 0), {diffs[1]:.3g} (block 1): {'ok' if ok else 'FAILED'}",
              flush=True)
    finish(controller, rank, mine, failures)


def finish(controller, rank, mine, failures):
    print(f"rank {rank}: piece of {mine.GetNumberOfPoints()} points", flush=True)
    status = vtkDoubleArray()
    status.InsertNextValue(failures)
    total = vtkDoubleArray()
    controller.AllReduce(status, total, 2)  # vtkCommunicator.SUM_OP
    if total.GetValue(0) > 0:
        sys.exit(1)  # on success, end normally: sys.exit skips pvbatch's MPI finalize


if __name__ == "__main__":
    main()
