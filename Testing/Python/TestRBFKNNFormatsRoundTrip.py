# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Files other programs wrote, through the whole job: read, smooth, decimate, write in
their own format, read back.

  python3 TestRBFKNNFormatsRoundTrip.py --source SOURCE_TREE --temp FOLDER

For every committed file of PCL (PCD: ascii, binary, binary_compressed), PDAL (LAS 1.0
to 1.4, text clouds) and the PLY libraries (ascii, binary both endians) with at least 5
points: the point count and the arrays survive the smoothing (every array, the points'
precision); the decimation on a 10^3 grid keeps every array; the written file reads back
with the decimated count, the arrays the format carries and their values (to the
format's precision: LAS stores coordinates as scaled integers, PCD floats as they are).
"""
import argparse
import glob
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import rbfknn

# (reader, writer, file pattern under the source tree, arrays the writer keeps)
FORMATS = [
    ("vtkRBFKNNPCDReader", "vtkRBFKNNPCDWriter", "Testing/Data/PCD/*.pcd", None),
    ("vtkRBFKNNLASReader", "vtkRBFKNNLASWriter", "Testing/Data/LAS/*.las",
     {"Intensity", "ReturnNumber", "NumberOfReturns", "Classification", "ScanAngle",
      "UserData", "PointSourceId", "GpsTime", "RGB"}),
    ("vtkRBFKNNLASReader", "vtkRBFKNNLASWriter", "Testing/Data/LAS/permutations/*.las",
     {"Intensity", "Classification", "PointSourceId"}),
]
FORMATS += [
    ("vtkRBFKNNPLYReader", "vtkRBFKNNPLYWriter", "Testing/Data/PLY/*.ply", None),
    ("vtkRBFKNNTextReader", "vtkRBFKNNTextWriter", "Testing/Data/Text/*.txt", None),
    ("vtkRBFKNNTextReader", "vtkRBFKNNTextWriter", "Testing/Data/Text/*.pts", None),
]
# Files that are corrupt on purpose (their readers' bad-input tests use them).
CORRUPT = {"1.2-with-color-clipped.las", "1.2-no-points.las", "pcl_ascii_typed_properties.ply",
           "badheader.txt", "PDAL-LICENSE.txt"}


def arrays(data):
    pd = data.GetPointData()
    return {pd.GetArrayName(i): pd.GetArray(i) for i in range(pd.GetNumberOfArrays())}


def read(reader_name, path):
    reader = getattr(rbfknn, reader_name)()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def check_file(reader_name, writer_name, path, kept, source, temp):
    """A list of failures for one file, or None when it is too small to smooth."""
    cloud = read(reader_name, path)
    if cloud.GetNumberOfPoints() < 5:
        return None
    failures = []
    smooth = rbfknn.vtkRBFKNNSmoothFilter()
    smooth.SetInputData(cloud)
    smooth.SetRemoveOutliers(False)  # every point keeps its row
    smooth.Update()
    smoothed = smooth.GetOutput()
    if smoothed.GetNumberOfPoints() != cloud.GetNumberOfPoints():
        failures.append(f"smoothing kept {smoothed.GetNumberOfPoints()} points")
    if smoothed.GetPoints().GetDataType() != cloud.GetPoints().GetDataType():
        failures.append("smoothing changed the points' precision")
    before, after = arrays(cloud), arrays(smoothed)
    for name, array in before.items():
        if name not in after or after[name].GetDataType() != array.GetDataType():
            failures.append(f"smoothing lost or retyped {name}")
        elif not np.array_equal(vtk_to_numpy(after[name]), vtk_to_numpy(array)):
            failures.append(f"smoothing changed the values of {name}")
    decimate = rbfknn.vtkGridDecimatePoints()
    decimate.SetInputData(smoothed)
    decimate.SetGridResolution(10, 10, 10)
    decimate.Update()
    decimated = decimate.GetOutput()
    missing = set(before) - set(arrays(decimated))
    if missing:
        failures.append(f"decimation lost {sorted(missing)}")
    out = os.path.join(temp, os.path.basename(path))
    writer = getattr(rbfknn, writer_name)()
    writer.SetInputData(decimated)
    writer.SetFileName(out)
    if writer.Write() != 1:
        return failures + ["the writer failed"]
    back = read(reader_name, out)
    if back.GetNumberOfPoints() != decimated.GetNumberOfPoints():
        failures.append(f"read back {back.GetNumberOfPoints()} of {decimated.GetNumberOfPoints()}")
        return failures
    extent = max(np.ptp(vtk_to_numpy(decimated.GetPoints().GetData()), axis=0).max(), 1e-300)
    moved = np.abs(vtk_to_numpy(back.GetPoints().GetData()).astype(float) -
                   vtk_to_numpy(decimated.GetPoints().GetData()).astype(float)).max()
    if moved > 1e-6 * extent:
        failures.append(f"points moved by {moved:.3g} (extent {extent:.3g})")
    wanted = set(before) if kept is None else set(before) & kept
    written, came = arrays(decimated), arrays(back)
    for name in sorted(wanted):
        if name not in came:
            failures.append(f"{name} not written")
            continue
        a = vtk_to_numpy(written[name]).astype(float)
        b = vtk_to_numpy(came[name]).astype(float)
        tolerance = 1e-6 * max(np.abs(a).max(), 1.0) if name != "ScanAngle" else 1.0
        if a.shape != b.shape or np.abs(a - b).max() > tolerance:
            failures.append(f"{name} read back different")
    print(f"{os.path.relpath(path, source)}: {cloud.GetNumberOfPoints()} points, "
          f"{len(before)} arrays; decimated to {decimated.GetNumberOfPoints()}, written and "
          f"read back with {len(wanted)} of them: " + ("ok" if not failures else
                                                        "; ".join(failures)))
    return failures


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    parser.add_argument("--temp", required=True)
    args = parser.parse_args()
    os.makedirs(args.temp, exist_ok=True)
    failed = tested = 0
    for reader_name, writer_name, pattern, kept in FORMATS:
        for path in sorted(glob.glob(os.path.join(args.source, pattern))):
            if os.path.basename(path) in CORRUPT:
                continue
            failures = check_file(reader_name, writer_name, path, kept, args.source, args.temp)
            if failures is None:
                continue
            tested += 1
            failed += 1 if failures else 0
    print(f"{tested} files through read, smooth, decimate, write, read: {failed} failed")
    return 1 if failed or tested == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
