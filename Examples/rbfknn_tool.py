#!/usr/bin/env pvbatch
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Denoise and/or decimate a point cloud file with RBFKNN.

  pvbatch Examples/rbfknn_tool.py INPUT OUTPUT [--smooth] [--decimate] [options]

INPUT: .ply, .vtp, .vtk (legacy), .pcd (PCL), .las (LAS 1.0-1.4, uncompressed; a .laz
file must be decompressed first), .xyz (whitespace-separated x y z [more columns]), .csv
(a header naming x, y and z columns; other numeric columns become point arrays), or .pts
(Leica). OUTPUT: .ply (binary), .pcd (binary, every numeric array), .las (LAS 1.4 with
the LAS point arrays: Intensity, Classification, RGB ...) or .vtp (XML Binary inline
mode, which Debian 12's VTK reads back; .ply keeps the normals of --normals). With both
--smooth and --decimate the cloud is smoothed, then decimated; with neither, --smooth is
assumed. Every filter property is an option (see --help). Also runs with pvpython or
/usr/bin/python3 when the `rbfknn` package is on PYTHONPATH (`. Scripts/env.sh`);
without it, the build tree next to this script is tried.

In parallel, `mpirun -np N pvbatch --mpi --symmetric Examples/rbfknn_tool.py ...`:
every rank reads the file and keeps its share of the points (contiguous, in file
order), the filters exchange what they need between the ranks and give the serial
result, and the first rank writes it (the pieces in rank order). Add
`--bind-to none` to let each rank use several threads: with --threading all-cores
(the default) the ranks on a node share its cores.

Exit status: 0 on success, 1 when the input holds no points or a filter fails,
2 for a usage error or an unreadable file.
"""
import argparse
import glob
import os
import sys
import time


def import_filters():
    """The rbfknn package: from PYTHONPATH, else from the build tree next to this script."""
    try:
        import rbfknn
        return rbfknn
    except ImportError:
        here = os.path.dirname(os.path.abspath(__file__))
        for build in (os.environ.get("RBFKNN_BUILD_DIR"), os.path.join(here, "..", "build")):
            if not build:
                continue
            for folder in glob.glob(os.path.join(build, "lib", "python3*", "site-packages")):
                if os.path.isdir(os.path.join(folder, "rbfknn")):
                    sys.path.insert(0, folder)
                    import rbfknn
                    return rbfknn
    fail(2, "cannot import the rbfknn package: build the project and run `. Scripts/env.sh`")


def fail(code, message):
    print(f"rbfknn_tool: {message}", file=sys.stderr)
    sys.exit(code)


def read_text_table(path, delimiter):
    """Columns of a text file as a dict name -> numpy array, names from a CSV header or
    x, y, z, column3, ... for XYZ files. The file is parsed line by line into one flat
    array of doubles (8 bytes a value), not held as lines and lists of Python floats
    (some 300 bytes a point), so a scan of 10^7 points reads in well under 1 GB."""
    import array
    import numpy as np
    values = array.array("d")
    lengths = array.array("l")
    names = None
    with open(path, "r", encoding="utf-8", errors="replace") as handle:
        for line in handle:
            text = line.strip()
            if not text or text.startswith("#"):
                continue
            if delimiter == "," and names is None:
                header = [h.strip().strip('"').lower() for h in text.split(",")]
                if not {"x", "y", "z"} <= set(header):
                    fail(2, f"{path}: the CSV header must name x, y and z columns (found {text})")
                names = header
                continue
            try:
                row = [float(v) for v in (text.split(",") if delimiter == "," else text.split())]
            except ValueError as error:
                fail(2, f"{path}: not a table of numbers ({error})")
            values.extend(row)
            lengths.append(len(row))
    if not lengths:
        return None
    width = min(lengths)
    if width < 3:
        fail(2, f"{path}: each row needs at least x, y and z")
    flat = np.frombuffer(values, dtype=float)
    if max(lengths) == width:
        data = flat.reshape(len(lengths), width)
    else:
        starts = np.concatenate(([0], np.cumsum(np.frombuffer(lengths, dtype=np.int_))[:-1]))
        data = flat[starts[:, None] + np.arange(width)[None, :]]
    if names is None:
        names = ["x", "y", "z"] + [f"column{c}" for c in range(3, width)]
    return {name: np.ascontiguousarray(data[:, c]) for c, name in enumerate(names[:width])}


def table_to_cloud(columns):
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    import numpy as np
    xyz = np.column_stack([columns["x"], columns["y"], columns["z"]])
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz), deep=1))
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    for name, values in columns.items():
        if name in ("x", "y", "z"):
            continue
        array = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
        array.SetName(name)
        cloud.GetPointData().AddArray(array)
    return cloud


def read_cloud(path):
    """A vtkPointSet with the file's points and point data."""
    if not os.path.isfile(path):
        fail(2, f"{path}: no such file")
    ext = os.path.splitext(path)[1].lower()
    if ext in (".xyz", ".txt", ".csv"):
        columns = read_text_table(path, "," if ext == ".csv" else None)
        if columns is None:
            fail(1, f"{path}: no points")
        return table_to_cloud(columns)
    if ext == ".ply":
        Reader = import_filters().vtkRBFKNNPLYReader  # every vertex property, not only xyz
    elif ext == ".vtp":
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader as Reader
    elif ext == ".vtk":
        from vtkmodules.vtkIOLegacy import vtkDataSetReader as Reader
    elif ext == ".pts":
        from vtkmodules.vtkIOGeometry import vtkPTSReader as Reader
    elif ext == ".pcd":
        Reader = import_filters().vtkRBFKNNPCDReader
    elif ext in (".las", ".laz"):
        Reader = import_filters().vtkRBFKNNLASReader
    else:
        fail(2, f"{path}: unknown format '{ext}' (use .ply, .vtp, .vtk, .pcd, .las, .xyz, .csv or .pts)")
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING
    from vtkmodules.vtkCommonCore import vtkCommand
    reader = Reader()
    reader.SetFileName(path)
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        # "ERROR: In file, line n\nvtkClass (0x...): text": the text is what the user reads.
        errors.append(message.split("): ", 1)[-1].strip())

    reader.AddObserver(vtkCommand.ErrorEvent, on_error)
    # The executive's "returned failure" dump adds nothing to the reader's own message.
    reader.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda *args: None)
    reader.Update()
    data = reader.GetOutputDataObject(0)
    if errors or data is None or not data.IsA("vtkPointSet"):
        detail = f": {errors[0]}" if errors else ""
        fail(2, f"{path}: could not read a point set from it{detail}")
    return data


def write_cloud(data, path):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".ply":
        writer = import_filters().vtkRBFKNNPLYWriter()  # every point-data array
        writer.SetDataModeToBinary()
    elif ext == ".vtp":
        from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
        writer = vtkXMLPolyDataWriter()
        writer.SetDataModeToBinary()  # appended mode is unreadable on Debian 12 (VTK 19258)
    elif ext == ".pcd":
        writer = import_filters().vtkRBFKNNPCDWriter()
        writer.SetDataModeToBinary()
    elif ext == ".las":
        writer = import_filters().vtkRBFKNNLASWriter()
    else:
        fail(2, f"{path}: unknown output format '{ext}' (use .ply, .pcd, .las or .vtp)")
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    writer.SetFileName(path)
    writer.SetInputData(data)
    if not writer.Write():
        fail(2, f"{path}: could not write")


def mpi_controller():
    """The global controller when there are several MPI ranks, else None."""
    try:
        from vtkmodules.vtkParallelCore import vtkMultiProcessController
    except ImportError:
        return None
    controller = vtkMultiProcessController.GetGlobalController()
    if controller is None or controller.GetNumberOfProcesses() < 2:
        return None
    # pvbatch --mpi waits forever at exit unless paraview.simple was loaded.
    import paraview.simple  # noqa: F401
    return controller


def share(data, controller):
    """This rank's contiguous share of the points of `data`, with their point data."""
    from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    n = data.GetNumberOfPoints()
    lo, hi = n * rank // size, n * (rank + 1) // size
    ids = vtkIdList()
    for i in range(lo, hi):
        ids.InsertNextId(i)
    points = vtkPoints()
    points.SetDataType(data.GetPoints().GetDataType())
    data.GetPoints().GetPoints(ids, points)
    piece = vtkPolyData()
    piece.SetPoints(points)
    piece.GetPointData().CopyAllocate(data.GetPointData(), hi - lo)
    piece.GetPointData().CopyData(data.GetPointData(), ids, 0)
    return piece


def gather(data, controller):
    """All ranks' pieces, in rank order, on the first rank (None elsewhere)."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkAppendPolyData
    rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    tag = 8272
    if rank != 0:
        controller.Send(data, 0, tag)
        return None
    append = vtkAppendPolyData()
    append.AddInputData(data)
    for other in range(1, size):
        piece = vtkPolyData()
        controller.Receive(piece, other, tag)
        append.AddInputData(piece)
    append.Update()
    return append.GetOutput()


class Progress:
    """Progress of one stage on standard error, once it has run `delay` seconds: a
    percentage updated in place on a terminal, a plain line every 10% otherwise.
    `stages` names the equal parts of the filter's progress (the smoothing's passes,
    then its normals), shown beside the percentage when there are several.
    The filters fire progress from the calling thread only, so this Python observer
    is safe on every ParaView."""

    def __init__(self, label, stages=(), enabled=True, delay=1.0):
        self.label = label
        self.stages = list(stages)
        self.enabled = enabled
        self.terminal = sys.stderr.isatty()
        self.step = 1 if self.terminal else 10
        self.start = time.perf_counter()
        self.delay = delay
        self.last = -1

    def __call__(self, algorithm, event):
        percent = int(100 * algorithm.GetProgress())
        if (not self.enabled or percent < self.last + self.step or
                time.perf_counter() - self.start < self.delay):
            return
        self.last = percent - percent % self.step
        text = f"{self.label}: {percent:3d}%"
        if len(self.stages) > 1:
            current = min(len(self.stages) - 1, int(algorithm.GetProgress() * len(self.stages)))
            text += f" ({self.stages[current]})"
        if self.terminal:
            print(f"\r{text}\033[K", end="", file=sys.stderr, flush=True)
        else:
            print(text, file=sys.stderr, flush=True)

    def done(self):
        if self.last >= 0:
            text = f"{self.label}: done"
            print(f"\r{text}\033[K" if self.terminal else text, file=sys.stderr)


PROGRESS_DELAY = {"auto": 1.0, "always": 0.0, "never": None}


def run(algorithm, data, label, args, stages=(), report=True):
    from vtkmodules.vtkCommonCore import vtkCommand
    delay = PROGRESS_DELAY[args.progress]
    progress = Progress(label, stages, report and delay is not None, delay or 0.0)
    algorithm.AddObserver(vtkCommand.ProgressEvent, progress)
    errors = []
    algorithm.AddObserver(vtkCommand.ErrorEvent, lambda *args: errors.append(1))
    algorithm.SetInputData(data)
    start = time.perf_counter()
    algorithm.Update()
    progress.done()
    if errors:
        fail(1, f"{label} failed (see the message above)")
    output = algorithm.GetOutputDataObject(0)
    return output, time.perf_counter() - start


PRECISION = {"single": 0, "double": 1, "input": 2}
THREADING = {"all-cores": 0, "as-configured": 1}
ORIENTATION = {"none": 0, "viewpoint": 1, "consistent": 2}


def build_parser():
    parser = argparse.ArgumentParser(
        prog="rbfknn_tool.py", description=__doc__.split("\n")[0],
        epilog="Example: pvbatch Examples/rbfknn_tool.py scan.ply clean.vtp --smooth "
               "--iterations 4 --decimate --grid 50 50 50")
    parser.add_argument("input", help="input point file (.ply .vtp .vtk .pcd .las .xyz .csv .pts)")
    parser.add_argument("output", help="output file (.ply, .pcd, .las or .vtp)")
    parser.add_argument("--smooth", action="store_true", help="denoise with RBF KNN Smooth")
    parser.add_argument("--decimate", action="store_true",
                        help="decimate with Grid Decimate Points (after smoothing, if both)")
    parser.add_argument("--save-smoothed", metavar="FILE",
                        help="with --smooth --decimate: also write the smoothed cloud")
    parser.add_argument("--precision", choices=PRECISION, default="input",
                        help="output point precision (default: input)")
    parser.add_argument("--threading", choices=THREADING, default="all-cores",
                        help="ThreadingPolicy: all-cores (a parallel backend on this process's "
                             "share of the cores, under MPI the node's cores divided among its "
                             "ranks) or as-configured (vtkSMPTools as VTK_SMP_BACKEND_IN_USE and "
                             "VTK_SMP_MAX_THREADS set it) (all-cores)")
    parser.add_argument("--progress", choices=PROGRESS_DELAY, default="auto",
                        help="progress of each stage on standard error, in place on a "
                             "terminal, a line every 10%% otherwise: for stages longer than "
                             "a second (auto), always, or never (default: auto)")
    s = parser.add_argument_group("smoothing (vtkRBFKNNSmoothFilter)")
    s.add_argument("--neighbors", type=int, default=25, help="NumberOfNeighbors k (25)")
    s.add_argument("--iterations", type=int, default=1, help="NumberOfIterations (1)")
    s.add_argument("--kernel-size", type=int, default=5, help="KernelSize, odd (5)")
    s.add_argument("--sigma-scale", type=float, default=1.0, help="SigmaScale (1)")
    s.add_argument("--radius", type=float, default=0.0,
                   help="Radius in data units; 0 estimates it (0)")
    s.add_argument("--initial-radius", type=float, default=1e-6, help="InitialRadius (1e-6)")
    s.add_argument("--radius-step", type=float, default=0.1, help="RadiusStep (0.1)")
    s.add_argument("--mapping", choices=("distance", "tangent-plane"), default="tangent-plane",
                   help="MappingMode: the paper's distance ranks, or tangent-plane positions "
                        "with motion along the normal only (tangent-plane)")
    s.add_argument("--feature-preserving", action="store_true",
                   help="FeaturePreserving, --mapping tangent-plane: filter the normals and move "
                        "points near a crease onto their own face, so sharp edges stay sharp")
    s.add_argument("--feature-angle", type=float, default=20.0,
                   help="FeatureAngle, --feature-preserving: the crease angle in degrees (20)")
    s.add_argument("--outliers", choices=("count", "statistical"), default="count",
                   help="OutlierMode: fewer than --outlier-threshold neighbours, or a mean "
                        "neighbour distance beyond --outlier-deviations sd (count)")
    s.add_argument("--outlier-threshold", type=int, default=3,
                   help="OutlierThreshold, --outliers count (3)")
    s.add_argument("--outlier-deviations", type=float, default=3.0,
                   help="OutlierDeviations, --outliers statistical (3)")
    s.add_argument("--keep-outliers", action="store_true",
                   help="RemoveOutliers off: pass outliers through unmoved")
    s.add_argument("--normals", action="store_true",
                   help="ComputeNormals: add Normals and Curvature (with --iterations 0, only "
                        "estimate normals)")
    s.add_argument("--orientation", choices=ORIENTATION, default="none",
                   help="NormalOrientationMode, with --normals: none (largest component "
                        "positive), viewpoint (facing --viewpoint), consistent (neighbours "
                        "agree, outward; one process only) (none)")
    s.add_argument("--viewpoint", type=float, nargs=3, default=(0.0, 0.0, 0.0),
                   metavar=("X", "Y", "Z"),
                   help="Viewpoint, with --orientation viewpoint: the scanner position (0 0 0)")
    s.add_argument("--displacement", action="store_true",
                   help="ComputeDisplacement: add RBFKNNDisplacement (output - input position)")
    s.add_argument("--outlier-flags", action="store_true",
                   help="ComputeOutlierFlags: add RBFKNNOutlier (1 for outliers; with "
                        "--keep-outliers)")
    d = parser.add_argument_group("decimation (vtkGridDecimatePoints)")
    d.add_argument("--grid", type=int, nargs=3, default=(50, 50, 50), metavar=("U", "V", "W"),
                   help="GridResolution (50 50 50)")
    d.add_argument("--support-neighbors", type=int, default=25,
                   help="NumberOfNeighbors of the decimation (25)")
    d.add_argument("--support-radius", type=float, default=0.0,
                   help="Radius of the decimation in data units; 0: --radius-mode (0)")
    d.add_argument("--radius-mode", choices=("grid", "density"), default="grid",
                   help="RadiusMode: grid |h|/3 or the density radius (grid)")
    d.add_argument("--minimum-support", type=int, default=1, help="MinimumSupport (1)")
    d.add_argument("--search-strategy", choices=("binning", "locator"), default="binning",
                   help="SearchStrategy: bin the points to the nodes, or query a k-d tree at "
                        "each node; the same output either way (binning)")
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    if not args.smooth and not args.decimate:
        args.smooth = True
    if args.save_smoothed and not (args.smooth and args.decimate):
        fail(2, "--save-smoothed needs both --smooth and --decimate")
    for path in [args.output] + ([args.save_smoothed] if args.save_smoothed else []):
        if os.path.splitext(path)[1].lower() not in (".ply", ".pcd", ".las", ".vtp"):
            fail(2, f"{path}: unknown output format (use .ply, .pcd, .las or .vtp)")
    if (args.orientation != "none" or tuple(args.viewpoint) != (0.0, 0.0, 0.0)) and not args.normals:
        fail(2, "--orientation and --viewpoint need --normals")
    data = read_cloud(args.input)
    rbfknn = import_filters()
    if data.GetNumberOfPoints() == 0:
        fail(1, f"{args.input}: no points")
    controller = mpi_controller()
    rank0 = controller is None or controller.GetLocalProcessId() == 0
    say = print if rank0 else (lambda *a, **k: None)
    say(f"read      {args.input}: {data.GetNumberOfPoints()} points" +
        (f", {controller.GetNumberOfProcesses()} MPI ranks" if controller else ""))
    if controller and args.normals and args.orientation == "consistent":
        fail(2, "--orientation consistent needs the whole cloud: run it on one process")
    if controller:
        data = share(data, controller)

    def total(count):
        """`count` summed over the ranks."""
        if controller is None:
            return count
        from vtkmodules.vtkCommonCore import vtkDoubleArray
        local, summed = vtkDoubleArray(), vtkDoubleArray()
        local.InsertNextValue(count)
        controller.AllReduce(local, summed, 2)  # vtkCommunicator.SUM_OP
        return int(summed.GetValue(0))

    def write(cloud, path):
        whole = gather(cloud, controller) if controller else cloud
        if whole is not None:
            write_cloud(whole, path)
            print(f"wrote     {path}")

    if args.smooth:
        f = rbfknn.vtkRBFKNNSmoothFilter()
        f.SetNumberOfNeighbors(args.neighbors)
        f.SetNumberOfIterations(args.iterations)
        f.SetKernelSize(args.kernel_size)
        f.SetSigmaScale(args.sigma_scale)
        f.SetRadius(args.radius)
        f.SetInitialRadius(args.initial_radius)
        f.SetRadiusStep(args.radius_step)
        f.SetMappingMode(1 if args.mapping == "tangent-plane" else 0)
        f.SetFeaturePreserving(args.feature_preserving)
        f.SetFeatureAngle(args.feature_angle)
        f.SetOutlierMode(1 if args.outliers == "statistical" else 0)
        f.SetOutlierThreshold(args.outlier_threshold)
        f.SetOutlierDeviations(args.outlier_deviations)
        f.SetRemoveOutliers(not args.keep_outliers)
        f.SetOutputPointsPrecision(PRECISION[args.precision])
        f.SetThreadingPolicy(THREADING[args.threading])
        f.SetComputeNormals(args.normals)
        f.SetNormalOrientationMode(ORIENTATION[args.orientation])
        f.SetViewpoint(*args.viewpoint)
        f.SetComputeDisplacement(args.displacement)
        f.SetComputeOutlierFlags(args.outlier_flags)
        count = total(data.GetNumberOfPoints())
        passes = max(1, args.iterations)
        stages = [f"pass {i} of {passes}" for i in range(1, passes + 1)]
        stages += ["normals"] if args.normals else []
        data, seconds = run(f, data, "smoothing", args, stages, rank0)
        kept = total(data.GetNumberOfPoints())
        say(f"smoothed  {kept} points ({count - kept} "
            f"outliers removed), {args.iterations} iteration(s), "
            f"{f.GetMappingModeAsString()} mapping" +
            (" (feature-preserving)" if f.GetFeaturePreserving() else "") +
            f", {f.GetOutlierModeAsString()} outliers, radius "
            f"{f.GetComputedRadius():.6g}, {seconds * 1e3:.0f} ms" +
            (f", normals ({f.GetNormalOrientationModeAsString()} orientation)"
             if args.normals else ""))
        if args.save_smoothed:
            write(data, args.save_smoothed)
    if args.decimate:
        f = rbfknn.vtkGridDecimatePoints()
        f.SetGridResolution(*args.grid)
        f.SetNumberOfNeighbors(args.support_neighbors)
        f.SetRadius(args.support_radius)
        f.SetRadiusMode(1 if args.radius_mode == "density" else 0)
        f.SetInitialRadius(args.initial_radius)
        f.SetRadiusStep(args.radius_step)
        f.SetMinimumSupport(args.minimum_support)
        f.SetSearchStrategy(1 if args.search_strategy == "locator" else 0)
        f.SetOutputPointsPrecision(PRECISION[args.precision])
        f.SetThreadingPolicy(THREADING[args.threading])
        data, seconds = run(f, data, "decimating", args, (), rank0)
        grid = " x ".join(str(v) for v in f.GetGridResolution())
        say(f"decimated {total(data.GetNumberOfPoints())} points on a {grid} grid, radius "
            f"{f.GetComputedRadius():.6g}, {seconds * 1e3:.0f} ms")
    write(data, args.output)
    return 0


if __name__ == "__main__":
    # On success, end normally: sys.exit skips pvbatch's MPI finalize.
    if main() != 0:
        sys.exit(1)
