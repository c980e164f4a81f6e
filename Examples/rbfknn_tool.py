#!/usr/bin/env pvbatch
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Denoise and/or decimate a point cloud file with RBFKNN.

  pvbatch Examples/rbfknn_tool.py INPUT [OUTPUT] [--smooth] [--decimate] [--info] [options]

INPUT: .ply, .vtp, .vtk (legacy), .pcd (PCL), .las (LAS 1.0-1.4, uncompressed; a .laz
file must be decompressed first), or a text cloud: .xyz .txt .asc .csv .pts (comma,
semicolon or blank separated; a header such as x,y,z or //X,Y,Z names the columns, normals,
colours and intensity recognised; without one, the column count decides; Leica PTS count
lines checked). OUTPUT: .ply (binary), .pcd (binary, every numeric array), .las (LAS 1.4
with the LAS point arrays: Intensity, Classification, RGB ...), .vtp (XML Binary inline
mode, which Debian 12's VTK reads back; .ply keeps the normals of --normals), or .xyz /
.csv (a header line, then x y z and every numeric array, spaces or commas). With both
--smooth and --decimate the cloud is smoothed, then decimated; with neither, --smooth is
assumed. Every filter property is an option (see --help). --save-outliers writes the
points the smoothing removed; --info prints the cloud and the radius and grid the options
give, and writes nothing. Also runs with pvpython or /usr/bin/python3 when the `rbfknn`
package is on PYTHONPATH (`. Scripts/env.sh`); without it, the build tree next to this
script is tried.

Every option is checked before a file is read: a value out of its range (the message
gives it), a non-finite number, and an option given where it has no effect (--grid
without --decimate, --feature-angle without --feature-preserving ...) are usage errors.
The output never replaces the input without --overwrite, and files are written only
once every stage has succeeded. The rules live in rbfknn_tool_options.py, beside this
script (copy both).

In parallel, `mpirun -np N pvbatch --mpi --symmetric Examples/rbfknn_tool.py ...`:
every rank reads the file and keeps its share of the points (contiguous, in file
order), the filters exchange what they need between the ranks and give the serial
result, and the first rank writes it (the pieces in rank order). Add
`--bind-to none` to let each rank use several threads: with --threading all-cores
(the default) the ranks on a node share its cores.

Exit status: 0 on success, 1 when the input holds no points or a filter fails (with the
filter's message), 2 for a usage error or an unreadable file; nothing is written unless 0.
"""
import argparse
import glob
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # for pvbatch and pvpython
from rbfknn_tool_options import UsageError, integer, iterations, validate  # noqa: E402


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


# The text clouds vtkRBFKNNTextReader reads (Documentation/Formats.md#text-clouds).
TEXT_FORMATS = (".xyz", ".txt", ".asc", ".csv", ".pts")


PLY_SIZES = {"char": 1, "int8": 1, "uchar": 1, "uint8": 1, "short": 2, "int16": 2,
             "ushort": 2, "uint16": 2, "int": 4, "int32": 4, "uint": 4, "uint32": 4,
             "float": 4, "float32": 4, "double": 8, "float64": 8}


def check_ply(path):
    """Why a PLY file cannot be read whole, or None: VTK's PLY reader fills a truncated
    binary file with zeros (warning once a value) and aborts the process on a truncated
    ASCII one (an assertion)."""
    elements, form = [], None
    with open(path, "rb") as handle:
        if handle.readline().strip() != b"ply":
            return "not a PLY file (it does not start with 'ply')"
        for line in handle:
            words = line.split()
            if words[:1] == [b"format"] and len(words) > 1:
                form = words[1]
            elif words[:1] == [b"element"] and len(words) > 2 and words[2].isdigit():
                elements.append([int(words[2]), 0, False])  # count, record size, has lists
            elif words[:1] == [b"property"] and elements and len(words) > 1:
                elements[-1][2] |= words[1] == b"list"
                elements[-1][1] += PLY_SIZES.get(words[1].decode(errors="replace"), 0)
            elif words[:1] == [b"end_header"]:
                break
        else:
            return "not a PLY file (no end_header line)"
        if form == b"ascii":
            need = sum(count for count, _, _ in elements)
            have = sum(1 for line in handle if line.strip())
            unit = "lines"
        else:
            need = 0
            for count, size, lists in elements:  # list records have no fixed size
                if lists:
                    break
                need += count * size
            have = os.path.getsize(path) - handle.tell()
            unit = "bytes"
    if have < need:
        return f"truncated: the header announces {need} {unit} of data, the file has {have}"
    return None


class CapturedMessages:
    """VTK's messages from objects the tool does not observe (a reader's parser, the
    legacy reader's inner reader, the PLY and legacy readers' static helpers, which warn
    and read on when a file ends early), kept in `messages` instead of printed. Under
    pvbatch, Python's standard output goes through the output window too: print nothing
    inside."""

    def __enter__(self):
        from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkStringOutputWindow
        self.previous = vtkOutputWindow.GetInstance()
        # VTK logs a message to standard error itself unless its stderr verbosity is off.
        self.cutoff = vtkLogger.GetCurrentVerbosityCutoff()
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
        self.window = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self.window)
        return self

    def __exit__(self, *exception):
        from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow
        vtkOutputWindow.SetInstance(self.previous)
        vtkLogger.SetStderrVerbosity(self.cutoff)
        # Each message: "ERROR: In file, line n" or "Generic Warning: ...", then its text.
        blocks = [b.split("\n", 1) for b in self.window.GetOutput().split("\n\n") if b.strip()]
        self.messages = [message_text(b[-1]) for b in blocks]
        return False


def check_signature(path, ext):
    """Why the file is not of the format its extension names, or None."""
    if ext == ".ply":
        return check_ply(path)
    with open(path, "rb") as handle:
        start = handle.read(64).lstrip()
    if ext == ".vtk" and not start.startswith(b"# vtk DataFile"):
        return "not a legacy VTK file (no '# vtk DataFile' line)"
    if ext == ".vtp" and not start.startswith(b"<"):
        return "not a VTK XML file"
    return None


def read_cloud(path):
    """A vtkPointSet with the file's points and point data."""
    if not os.path.isfile(path):
        fail(2, f"{path}: no such file")
    if os.path.getsize(path) == 0:
        fail(2, f"{path}: the file is empty")
    ext = os.path.splitext(path)[1].lower()
    if ext in TEXT_FORMATS:
        Reader = import_filters().vtkRBFKNNTextReader
    elif ext == ".ply":
        Reader = import_filters().vtkRBFKNNPLYReader  # every vertex property, not only xyz
    elif ext == ".vtp":
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader as Reader
    elif ext == ".vtk":
        from vtkmodules.vtkIOLegacy import vtkDataSetReader as Reader
    elif ext == ".pcd":
        Reader = import_filters().vtkRBFKNNPCDReader
    elif ext in (".las", ".laz"):
        Reader = import_filters().vtkRBFKNNLASReader
    else:
        fail(2, f"{path}: unknown format '{ext}' (use .ply, .vtp, .vtk, .pcd, .las, .xyz, .txt, "
                ".asc, .csv or .pts)")
    problem = check_signature(path, ext)
    if problem:
        fail(2, f"{path}: {problem}")
    reader = Reader()
    reader.SetFileName(path)
    errors, warnings = [], []
    observe_messages(reader, errors, warnings)
    with CapturedMessages() as captured:
        reader.Update()
    errors = captured.messages + errors  # a helper's message is the more precise one
    warn(path, warnings)
    data = reader.GetOutputDataObject(0)
    if errors and ext in TEXT_FORMATS and ("no rows of numbers" in errors[0] or
                                            "the file is empty" in errors[0]):
        fail(1, f"{path}: no points ({errors[0]})")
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
    elif ext in (".xyz", ".csv"):
        writer = import_filters().vtkRBFKNNTextWriter()  # commas for .csv, spaces for .xyz
    else:
        fail(2, f"{path}: unknown output format '{ext}' (use .ply, .pcd, .las, .vtp, .xyz or .csv)")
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
    rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    n = data.GetNumberOfPoints()
    return subset(data, range(n * rank // size, n * (rank + 1) // size))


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


def seconds_text(seconds):
    """A duration as a person reads it: 0.4 s, 12 s, 3 min 5 s."""
    if seconds < 10:
        return f"{seconds:.1f} s"
    if seconds < 120:
        return f"{seconds:.0f} s"
    return f"{int(seconds) // 60} min {int(seconds) % 60} s"


class Progress:
    """Progress of one stage on standard error, once it has run `delay` seconds: a
    percentage with the time elapsed and an estimate of the time left, updated in place
    on a terminal, a plain line every 10% otherwise. `stages` names the equal parts of
    the filter's progress (the smoothing's passes, then its normals), shown beside the
    percentage when there are several. The estimate assumes the rest runs at the pace
    so far. The filters fire progress from the calling thread only, so this Python
    observer is safe on every ParaView."""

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
        fraction = algorithm.GetProgress()
        percent = int(100 * fraction)
        elapsed = time.perf_counter() - self.start
        if not self.enabled or percent < self.last + self.step or elapsed < self.delay:
            return
        self.last = percent - percent % self.step
        text = f"{self.label}: {percent:3d}%"
        if len(self.stages) > 1:
            current = min(len(self.stages) - 1, int(fraction * len(self.stages)))
            text += f" ({self.stages[current]})"
        text += f", {seconds_text(elapsed)}"
        if 0.0 < fraction < 1.0:
            text += f", about {seconds_text(elapsed * (1.0 - fraction) / fraction)} left"
        if self.terminal:
            print(f"\r{text}\033[K", end="", file=sys.stderr, flush=True)
        else:
            print(text, file=sys.stderr, flush=True)

    def done(self):
        if self.last >= 0:
            text = f"{self.label}: done in {seconds_text(time.perf_counter() - self.start)}"
            print(f"\r{text}\033[K" if self.terminal else text, file=sys.stderr)


PROGRESS_DELAY = {"auto": 1.0, "always": 0.0, "never": None}


def message_text(message):
    """The text of a VTK error or warning event, without its "ERROR: In file, line n" and
    "vtkClass (0x...): " prefixes."""
    import re
    return re.split(r"\(0x[0-9a-fA-F]+\): ", message, maxsplit=1)[-1].strip()


def observe_messages(algorithm, errors, warnings):
    """Collect the algorithm's error and warning texts, and silence its executive, whose
    "returned failure" dump only repeats that the algorithm failed."""
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING
    from vtkmodules.vtkCommonCore import vtkCommand

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        errors.append(message_text(message))

    @calldata_type(VTK_STRING)
    def on_warning(caller, event, message):
        warnings.append(message_text(message))

    algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)
    algorithm.AddObserver(vtkCommand.WarningEvent, on_warning)
    algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda *args: None)


def warn(label, warnings):
    for text in warnings:
        print(f"rbfknn_tool: warning: {label}: {text}", file=sys.stderr)


def run(algorithm, data, label, args, stages=(), report=True):
    """Run `algorithm` on `data`: its output and the seconds it took. A filter error ends
    the tool with exit code 1 and the filter's own message (printed by the first rank
    only, as every rank meets the same error)."""
    from vtkmodules.vtkCommonCore import vtkCommand
    delay = PROGRESS_DELAY[args.progress]
    progress = Progress(label, stages, report and delay is not None, delay or 0.0)
    algorithm.AddObserver(vtkCommand.ProgressEvent, progress)
    errors, warnings = [], []
    observe_messages(algorithm, errors, warnings)
    algorithm.SetInputData(data)
    start = time.perf_counter()
    algorithm.Update()
    progress.done()
    warn(label, warnings if report else [])
    if errors:
        if report:
            print(f"rbfknn_tool: {label} failed: {errors[0]}", file=sys.stderr)
        sys.exit(1)
    output = algorithm.GetOutputDataObject(0)
    return output, time.perf_counter() - start


PRECISION = {"single": 0, "double": 1, "input": 2}
THREADING = {"all-cores": 0, "as-configured": 1}
ORIENTATION = {"none": 0, "viewpoint": 1, "consistent": 2}
def build_parser():
    parser = argparse.ArgumentParser(
        prog="rbfknn_tool.py", description=__doc__.split("\n")[0],
        epilog="An option given where it has no effect (e.g. --grid without --decimate) is "
               "an error. Example: pvbatch Examples/rbfknn_tool.py scan.ply clean.vtp --smooth "
               "--iterations 4 --decimate --grid 50 50 50")
    parser.add_argument("input", help="input point file (.ply .vtp .vtk .pcd .las .xyz .txt .asc "
                                      ".csv .pts)")
    parser.add_argument("output", nargs="?",
                        help="output file (.ply, .pcd, .las, .vtp, .xyz or .csv); optional with "
                             "--info")
    parser.add_argument("--smooth", action="store_true", help="denoise with RBF KNN Smooth")
    parser.add_argument("--decimate", action="store_true",
                        help="decimate with Grid Decimate Points (after smoothing, if both)")
    parser.add_argument("--save-smoothed", metavar="FILE",
                        help="with --smooth --decimate: also write the smoothed cloud")
    parser.add_argument("--save-outliers", metavar="FILE",
                        help="with --smooth: also write the points removed as outliers, at "
                             "their input positions with their input arrays")
    parser.add_argument("--overwrite", action="store_true",
                        help="let the output replace the input file (refused otherwise)")
    parser.add_argument("--info", action="store_true",
                        help="print the cloud's point count, bounds and arrays, the density "
                             "radius of the smoothing and the grid of the decimation, then "
                             "exit without writing (the other options are checked as for a run)")
    parser.add_argument("--precision", choices=PRECISION,
                        help="output point precision (default: input)")
    parser.add_argument("--threading", choices=THREADING,
                        help="ThreadingPolicy: all-cores (a parallel backend on this process's "
                             "share of the cores, under MPI the node's cores divided among its "
                             "ranks) or as-configured (vtkSMPTools as VTK_SMP_BACKEND_IN_USE and "
                             "VTK_SMP_MAX_THREADS set it) (all-cores)")
    parser.add_argument("--progress", choices=PROGRESS_DELAY,
                        help="progress of each stage on standard error with the time elapsed "
                             "and left, in place on a terminal, a line every 10%% otherwise: "
                             "for stages longer than a second (auto), always, or never "
                             "(default: auto)")
    s = parser.add_argument_group("smoothing (vtkRBFKNNSmoothFilter)")
    s.add_argument("--neighbors", type=integer, help="NumberOfNeighbors k, at least 1 (25)")
    s.add_argument("--iterations", type=iterations,
                   help="NumberOfIterations: auto (the default: the filter estimates the "
                        "noise and decides how far to smooth) or 0 to 1000")
    s.add_argument("--kernel-size", type=integer,
                   help="KernelSize, odd, at most the matrix side of k (5)")
    s.add_argument("--sigma-scale", type=float, help="SigmaScale, 1e-6 to 1e6 (1)")
    s.add_argument("--radius", type=float, help="Radius in data units; 0 estimates it (0)")
    s.add_argument("--initial-radius", type=float,
                   help="InitialRadius of the density radius estimation, at least 0 (1e-6)")
    s.add_argument("--radius-step", type=float,
                   help="RadiusStep of the density radius estimation, at least 1e-9 (0.1)")
    s.add_argument("--mapping", choices=("distance", "tangent-plane"),
                   help="MappingMode: the paper's distance ranks, or tangent-plane positions "
                        "with motion along the normal only (tangent-plane)")
    s.add_argument("--feature-preserving", action="store_true",
                   help="FeaturePreserving, --mapping tangent-plane: filter the normals and move "
                        "points near a crease onto their own face, so sharp edges stay sharp")
    s.add_argument("--feature-angle", type=float,
                   help="FeatureAngle, --feature-preserving: the crease angle in degrees, "
                        "1 to 89 (20)")
    s.add_argument("--outliers", choices=("count", "statistical"),
                   help="OutlierMode: fewer than --outlier-threshold neighbours, or a mean "
                        "neighbour distance beyond --outlier-deviations sd (count)")
    s.add_argument("--outlier-threshold", type=integer,
                   help="OutlierThreshold, --outliers count, at least 0 (3)")
    s.add_argument("--outlier-deviations", type=float,
                   help="OutlierDeviations, --outliers statistical, 0 to 1e6 (3)")
    s.add_argument("--keep-outliers", action="store_true",
                   help="RemoveOutliers off: pass outliers through unmoved")
    s.add_argument("--normals", action="store_true",
                   help="ComputeNormals: add Normals and Curvature (with --iterations 0, only "
                        "estimate normals)")
    s.add_argument("--orientation", choices=ORIENTATION,
                   help="NormalOrientationMode, with --normals: none (largest component "
                        "positive), viewpoint (facing --viewpoint), consistent (neighbours "
                        "agree, outward; one process only) (none)")
    s.add_argument("--viewpoint", type=float, nargs=3, metavar=("X", "Y", "Z"),
                   help="Viewpoint, with --orientation viewpoint: the scanner position; without it, "
                        "the data's ScannerPosition array if it has one, else 0 0 0")
    s.add_argument("--displacement", action="store_true",
                   help="ComputeDisplacement: add RBFKNNDisplacement (output - input position)")
    s.add_argument("--outlier-flags", action="store_true",
                   help="ComputeOutlierFlags: add RBFKNNOutlier (1 for outliers; with "
                        "--keep-outliers or --iterations 0)")
    d = parser.add_argument_group("decimation (vtkGridDecimatePoints)")
    d.add_argument("--grid", type=integer, nargs=3, metavar=("U", "V", "W"),
                   help="GridResolution, each at least 1 (50 50 50)")
    d.add_argument("--voxel-size", type=float, nargs="+", metavar="S",
                   help="GridSizing Spacing: the cell size in data units, one value for all "
                        "axes or three (x y z), as vtkVoxelGrid's LeafSize; not with --grid "
                        "(it takes every number that follows: give the files first)")
    d.add_argument("--target-points", type=integer, metavar="N",
                   help="GridSizing TargetCount: the grid giving the most points at most N, "
                        "N at least 1 (one process only); not with --grid or --voxel-size")
    d.add_argument("--support-neighbors", type=integer,
                   help="NumberOfNeighbors of the decimation, at least 1 (25)")
    d.add_argument("--support-radius", type=float,
                   help="Radius of the decimation in data units; 0: --radius-mode (0)")
    d.add_argument("--radius-mode", choices=("grid", "density"),
                   help="RadiusMode, with --support-radius 0: grid |h|/3 or the density "
                        "radius (grid)")
    d.add_argument("--minimum-support", type=integer,
                   help="MinimumSupport, 1 to --support-neighbors (1)")
    d.add_argument("--search-strategy", choices=("binning", "locator"),
                   help="SearchStrategy: bin the points to the nodes, or query a k-d tree at "
                        "each node; the same output either way (binning)")
    return parser


# --save-outliers tags the input points with their index, which the smoothing copies to
# the points it keeps: the removed ones are the indices missing from its output, found in
# the run the user asked for. RemoveOutliers off with ComputeOutlierFlags gives the same
# kept points only for one pass without normals: kept outliers stay in the neighbourhoods
# of the later passes and of the normals (vtkRBFKNNSmoothFilter drops them after each pass).
INPUT_INDEX = "rbfknn_tool InputIndex"


def subset(data, positions):
    """A vtkPolyData of the points of `data` at `positions`, with their point data."""
    from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    ids = vtkIdList()
    ids.SetNumberOfIds(len(positions))
    for i, position in enumerate(positions):
        ids.SetId(i, int(position))
    points = vtkPoints()
    points.SetDataType(data.GetPoints().GetDataType())
    data.GetPoints().GetPoints(ids, points)
    piece = vtkPolyData()
    piece.SetPoints(points)
    piece.GetPointData().CopyAllocate(data.GetPointData(), len(positions))
    piece.GetPointData().CopyData(data.GetPointData(), ids, 0)
    return piece


def tag_points(data):
    """Number the points in a point-data array the smoothing copies to its kept points."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.util.vtkConstants import VTK_ID_TYPE
    index = numpy_to_vtk(np.arange(data.GetNumberOfPoints(), dtype=np.int64), deep=1,
                         array_type=VTK_ID_TYPE)
    index.SetName(INPUT_INDEX)
    data.GetPointData().AddArray(index)


def removed_points(piece, smoothed):
    """The finite points of `piece` (tagged) missing from `smoothed`, with the input's
    arrays; the tag removed from both clouds."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    before = vtk_to_numpy(piece.GetPointData().GetArray(INPUT_INDEX))
    after = vtk_to_numpy(smoothed.GetPointData().GetArray(INPUT_INDEX))
    # The points with a NaN or Inf coordinate are skipped, not outliers.
    finite = np.isfinite(vtk_to_numpy(piece.GetPoints().GetData())).all(axis=1)
    positions = np.nonzero(~np.isin(before, after, assume_unique=True) & finite)[0]
    smoothed.GetPointData().RemoveArray(INPUT_INDEX)
    piece.GetPointData().RemoveArray(INPUT_INDEX)
    return subset(piece, positions)


def configure_smoothing(f, args):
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
    f.SetUseScannerPosition(args.use_scanner_position)
    f.SetComputeDisplacement(args.displacement)
    f.SetComputeOutlierFlags(args.outlier_flags)


def configure_decimation(f, args):
    f.SetGridResolution(*args.grid)
    if args.voxel_size is not None:
        f.SetGridSizingToSpacing()
        f.SetSpacing(*args.voxel_size)
    elif args.target_points is not None:
        f.SetGridSizingToTargetCount()
        f.SetTargetNumberOfPoints(args.target_points)
    f.SetNumberOfNeighbors(args.support_neighbors)
    f.SetRadius(args.support_radius)
    f.SetRadiusMode(1 if args.radius_mode == "density" else 0)
    f.SetInitialRadius(args.initial_radius)
    f.SetRadiusStep(args.radius_step)
    f.SetMinimumSupport(args.minimum_support)
    f.SetSearchStrategy(1 if args.search_strategy == "locator" else 0)
    f.SetOutputPointsPrecision(PRECISION[args.precision])
    f.SetThreadingPolicy(THREADING[args.threading])


def density_radius(data, neighbors, args, rbfknn):
    """The smoothing's density radius for `neighbors` neighbours, in data units. The
    filter sets GetComputedRadius() before its first pass: the run is aborted at the first
    progress report after that, so the passes cost next to nothing."""
    from vtkmodules.vtkCommonCore import vtkCommand
    f = rbfknn.vtkRBFKNNSmoothFilter()
    f.SetController(None)
    f.SetNumberOfNeighbors(neighbors)
    f.SetInitialRadius(args.initial_radius)
    f.SetRadiusStep(args.radius_step)
    f.SetNumberOfIterations(0)
    f.SetThreadingPolicy(THREADING[args.threading])

    def stop(caller, event):
        if caller.GetComputedRadius() > 0.0:
            caller.SetAbortExecute(1)

    f.AddObserver(vtkCommand.ProgressEvent, stop)
    errors, warnings = [], []
    observe_messages(f, errors, warnings)
    f.SetInputData(data)
    f.Update()
    warn("radius estimation", warnings)
    if errors:
        fail(1, f"radius estimation failed: {errors[0]}")
    return f.GetComputedRadius()


def print_info(data, args, plan, rbfknn):
    """--info: what the cloud holds and what the options would make of it."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    xyz = vtk_to_numpy(data.GetPoints().GetData()).reshape(-1, 3)
    finite = xyz[np.isfinite(xyz).all(axis=1)]
    lo, hi = finite.min(axis=0), finite.max(axis=0)
    print(f"points    {data.GetNumberOfPoints()} ({data.GetPoints().GetData().GetDataTypeAsString()}"
          f" coordinates, {len(xyz) - len(finite)} not finite)")
    print("bounds    " + ", ".join(f"{axis} {a:.6g} to {b:.6g}" for axis, a, b in zip("xyz", lo, hi)))
    pd = data.GetPointData()
    arrays = [pd.GetAbstractArray(i) for i in range(pd.GetNumberOfArrays())]
    print("arrays    " + (", ".join(f"{a.GetName()} ({a.GetDataTypeAsString()}, "
                                    f"{a.GetNumberOfComponents()} component"
                                    f"{'s' if a.GetNumberOfComponents() > 1 else ''})"
                                    for a in arrays) or "none"))
    if plan.smooth:
        if args.radius > 0.0:
            print(f"smoothing radius {args.radius:.6g} (--radius)")
        else:
            print(f"smoothing density radius {density_radius(data, args.neighbors, args, rbfknn):.6g}"
                  f" (k = {args.neighbors})")
    if plan.decimate and args.target_points is not None:
        print(f"grid      searched at run time for at most {args.target_points} points "
              "(--target-points)")
    elif plan.decimate:
        extent = hi - lo
        if args.voxel_size is not None:  # vtkGridDecimatePoints' rule for Spacing
            args.grid = [max(1, int(e / s)) if e > 0 else 1
                         for e, s in zip(extent, args.voxel_size)]
        spacing = [e / r if e > 0 else 0.0 for e, r in zip(extent, args.grid)]
        nodes = 1
        for e, r in zip(extent, args.grid):
            nodes *= r + 1 if e > 0 else 1
        if args.support_radius > 0.0:
            radius = f"{args.support_radius:.6g} (--support-radius)"
        elif args.radius_mode == "density":
            radius = (f"{density_radius(data, args.support_neighbors, args, rbfknn):.6g} "
                      f"(density, k = {args.support_neighbors})")
        else:
            radius = f"{math.sqrt(sum(h * h for h in spacing)) / 3.0:.6g} (|h|/3)"
        print(f"grid      {' x '.join(str(r) for r in args.grid)} intervals, spacing "
              f"{' x '.join(f'{h:.6g}' for h in spacing)}, {nodes} nodes, support radius {radius}")


def smooth(data, args, rbfknn, say, total, rank0, skipped):
    """The smoothing stage: the smoothed cloud and, with --save-outliers, the outliers.
    `skipped`: the input's points with a NaN or Inf coordinate, which the filter skips."""
    f = rbfknn.vtkRBFKNNSmoothFilter()
    configure_smoothing(f, args)
    count = total(data.GetNumberOfPoints()) - skipped
    passes = max(1, args.iterations)
    # Automatic: the filter counts progress on 4 passes, the 4th and later in the last.
    stages = (["pass 1", "pass 2", "pass 3", "passes 4 and on"] if args.iterations < 0 else
              [f"pass {i} of {passes}" for i in range(1, passes + 1)])
    stages += ["normals"] if args.normals else []
    smoothed, seconds = run(f, data, "smoothing", args, stages, rank0)
    outliers = removed_points(data, smoothed) if args.save_outliers else None
    kept = total(smoothed.GetNumberOfPoints())
    say(f"smoothed  {kept} points ({count - kept} outliers removed" +
        (f", {skipped} not finite skipped" if skipped else "") +
        f"), " + (f"{f.GetIterationsDone():.2f} iteration(s) for an estimated noise of "
                  f"{f.GetEstimatedNoise():.6g}, " if args.iterations < 0 else
                  f"{args.iterations} iteration(s), ") +
        f"{f.GetMappingModeAsString()} mapping" +
        (" (feature-preserving)" if f.GetFeaturePreserving() else "") +
        f", {f.GetOutlierModeAsString()} outliers, radius "
        f"{f.GetComputedRadius():.6g}, {seconds * 1e3:.0f} ms" +
        (f", normals ({f.GetNormalOrientationModeAsString()} orientation" +
         (f", facing the {f.GetUsedViewpoint()}" if f.GetUsedViewpoint() else "") + ")"
         if args.normals else ""))
    return smoothed, outliers


def decimate(data, args, rbfknn, say, total, rank0):
    f = rbfknn.vtkGridDecimatePoints()
    configure_decimation(f, args)
    decimated, seconds = run(f, data, "decimating", args, (), rank0)
    grid = " x ".join(str(v) for v in f.GetComputedGridResolution())
    sizing = (f" (voxel size {' '.join(f'{v:g}' for v in args.voxel_size)})"
              if args.voxel_size is not None else
              f" (target {args.target_points} points)" if args.target_points is not None else "")
    spacing = " ".join(f"{v:.6g}" for v in f.GetComputedSpacing())
    say(f"decimated {total(decimated.GetNumberOfPoints())} points on a {grid} grid{sizing}, "
        f"spacing {spacing}, radius {f.GetComputedRadius():.6g}, {seconds * 1e3:.0f} ms")
    return decimated


def count_not_finite(data):
    """The points with a NaN or Inf coordinate, which both filters skip."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return int((~np.isfinite(vtk_to_numpy(data.GetPoints().GetData())).all(axis=1)).sum())


def write_replacing(data, path):
    """Write through a temporary file beside `path`, renamed over it once complete, so a
    failed write leaves no file and an overwritten input stays whole until then."""
    stem, ext = os.path.splitext(path)
    temporary = f"{stem}.rbfknn-partial-{os.getpid()}{ext}"
    try:
        write_cloud(data, temporary)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


def main(argv=None):
    args = build_parser().parse_args(argv)
    rbfknn = import_filters()
    try:
        plan = validate(args, rbfknn.vtkRBFKNNSmoothFilter.GetMappingMatrixSide)
    except UsageError as error:
        fail(2, str(error))
    controller = mpi_controller()
    if controller and args.normals and args.orientation == "consistent":
        fail(2, "--orientation consistent needs the whole cloud: run it on one process")
    if controller and args.target_points is not None:
        fail(2, "--target-points counts the whole cloud's grids: run it on one process")
    data = read_cloud(args.input)
    if data.GetNumberOfPoints() == 0:
        fail(1, f"{args.input}: no points")
    skipped = count_not_finite(data)
    if skipped == data.GetNumberOfPoints():
        fail(1, f"{args.input}: no point has finite coordinates")
    rank0 = controller is None or controller.GetLocalProcessId() == 0
    say = print if rank0 else (lambda *a, **k: None)
    say(f"read      {args.input}: {data.GetNumberOfPoints()} points" +
        (f", {controller.GetNumberOfProcesses()} MPI ranks" if controller else ""))
    if args.info:
        if rank0:
            print_info(data, args, plan, rbfknn)
        return 0
    if args.save_outliers:
        tag_points(data)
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

    # Written once every stage has succeeded, so a failing stage leaves no file.
    outputs = []
    if args.smooth:
        data, outliers = smooth(data, args, rbfknn, say, total, rank0, skipped)
        if args.save_smoothed:
            outputs.append((data, args.save_smoothed))
        if args.save_outliers:
            outputs.append((outliers, args.save_outliers))
    if args.decimate:
        data = decimate(data, args, rbfknn, say, total, rank0)
    outputs.append((data, args.output))
    for cloud, path in outputs:
        whole = gather(cloud, controller) if controller else cloud
        if whole is not None:
            write_replacing(whole, path)
            print(f"wrote     {path}: {whole.GetNumberOfPoints()} points")
    return 0


if __name__ == "__main__":
    # On success, end normally: sys.exit skips pvbatch's MPI finalize.
    if main() != 0:
        sys.exit(1)
