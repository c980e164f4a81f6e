# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Examples/rbfknn_tool.py refuses what makes no sense, run as a user would: each numeric
option out of range (and not finite), each option given where it has no effect, the
filters' own errors, missing, empty, truncated and wrong-format input files, and an
output that would replace the input or another output. Each must exit non-zero with a
message naming the option or the file, write nothing and leave the input's bytes as
they were; the cases are printed as a table (case, exit code, first line of the
message). The tool's defaults and ranges are checked against the filters' initialisers
and clamps. Then the positive side: --overwrite, --save-outliers (removed + kept = input,
and the kept cloud the same bytes as without it; with --mpiexec also on 3 MPI ranks) and
--info.

  python3 TestRBFKNNToolBadInput.py --pvbatch /usr/bin/pvbatch --tool Examples/rbfknn_tool.py
                                    --temp DIR [--mpiexec /usr/bin/mpiexec] [--python python3]
"""
import argparse
import hashlib
import math
import os
import random
import shutil
import subprocess
import sys

from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

FAILURES = []
CHECKS = [0]


def check(condition, what):
    CHECKS[0] += 1
    print(("ok     " if condition else "FAILED ") + what)
    if not condition:
        FAILURES.append(what)


def noisy_sphere(path, n=2000, strays=20, seed=3):
    """A unit sphere with a little noise and a few stray points far from it (the
    outliers), with a point array, written by VTK's PLY writer (binary) and as a VTP."""
    rng = random.Random(seed)
    points = vtkPoints()
    weight = vtkFloatArray()
    weight.SetName("Weight")
    for i in range(n + strays):
        if i < n:
            x, y, z = (rng.gauss(0, 1) for _ in range(3))
            r = math.sqrt(x * x + y * y + z * z) / (1 + rng.gauss(0, 0.01))
            p = (x / r, y / r, z / r)
        else:
            p = tuple(rng.uniform(-3, 3) for _ in range(3))
        points.InsertNextPoint(p)
        weight.InsertNextValue(float(i))
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    cloud.GetPointData().AddArray(weight)
    writer = vtkPLYWriter()
    writer.SetFileName(path)
    writer.SetInputData(cloud)
    writer.SetFileTypeToBinary()
    writer.Write()
    xml = vtkXMLPolyDataWriter()  # VTK's PLY reader drops the Weight array: a VTP keeps it
    xml.SetFileName(os.path.splitext(path)[0] + ".vtp")
    xml.SetInputData(cloud)
    xml.SetDataModeToBinary()
    xml.Write()
    return n + strays


def read(path):
    reader = vtkPLYReader() if path.endswith(".ply") else vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def digest(path):
    with open(path, "rb") as handle:
        return hashlib.sha256(handle.read()).hexdigest()


def first_message_line(stderr):
    """The line a user reads first: the tool's or argparse's error, else the first line."""
    lines = [line.strip() for line in stderr.splitlines() if line.strip()]
    for line in lines:
        if line.startswith("rbfknn_tool") and "warning" not in line:
            return line
    return lines[0] if lines else ""


def make_bad_files(temp, ply, tool):
    """Missing, empty, truncated and wrong-format inputs, as (case, path)."""
    pcd, las, vtp = (os.path.join(temp, f"good.{ext}") for ext in ("pcd", "las", "vtp"))
    for path in (pcd, las, vtp):
        subprocess.run([*tool, ply, path, "--iterations", "0"], capture_output=True, check=True)
    ascii_ply = os.path.join(temp, "good-ascii.ply")
    writer = vtkPLYWriter()
    writer.SetFileName(ascii_ply)
    writer.SetInputData(read(ply))
    writer.SetFileTypeToASCII()
    writer.Write()
    legacy = []
    for mode, name in ((1, "ascii"), (2, "binary")):
        legacy.append((f"{name} .vtk", os.path.join(temp, f"good-{name}.vtk")))
        writer = vtkPolyDataWriter()
        writer.SetFileName(legacy[-1][1])
        writer.SetInputData(read(ply))
        writer.SetFileType(mode)
        writer.Write()
    files = [("missing file", os.path.join(temp, "missing.ply"))]
    for ext in ("ply", "vtp", "vtk", "pcd", "las", "xyz", "csv", "pts"):
        path = os.path.join(temp, f"empty.{ext}")
        open(path, "wb").close()
        files.append((f"empty .{ext}", path))
    for name, source in [("binary .ply", ply), ("ascii .ply", ascii_ply), (".vtp", vtp),
                         (".pcd", pcd), (".las", las)] + legacy:
        with open(source, "rb") as handle:
            data = handle.read()
        path = os.path.join(temp, "truncated-" + os.path.basename(source))
        with open(path, "wb") as handle:
            handle.write(data[:len(data) // 2])
        files.append((f"truncated {name}", path))
    for ext in ("ply", "vtp", "vtk", "pcd", "las", "xyz", "csv", "pts"):
        path = os.path.join(temp, f"wrong.{ext}")
        with open(path, "w", encoding="ascii") as handle:
            handle.write("this is not a point cloud\n" * 20)
        files.append((f"wrong-format .{ext}", path))
    return files


def option_cases(temp):
    """(case, arguments after INPUT OUTPUT, the word the message must hold, exit code)."""
    side = os.path.join(temp, "side.vtp")
    dec = ["--decimate"]
    bad = [
        # Each numeric option out of its range, and not finite.
        ("--neighbors 0", ["--neighbors", "0"], "--neighbors", 2),
        ("--neighbors -3", ["--neighbors", "-3"], "--neighbors", 2),
        ("--neighbors 1 (below the outlier threshold)", ["--neighbors", "1"], "--neighbors", 2),
        ("--neighbors abc", ["--neighbors", "abc"], "--neighbors", 2),
        ("--iterations -2", ["--iterations", "-2"], "--iterations", 2),
        ("--iterations 1001", ["--iterations", "1001"], "--iterations", 2),
        ("--kernel-size 0", ["--kernel-size", "0"], "--kernel-size", 2),
        ("--kernel-size 101", ["--kernel-size", "101"], "--kernel-size", 2),
        ("--kernel-size 4 (even)", ["--kernel-size", "4"], "--kernel-size", 2),
        ("--kernel-size 7 (above m = 5)", ["--kernel-size", "7"], "--kernel-size", 2),
        ("--sigma-scale 0", ["--sigma-scale", "0"], "--sigma-scale", 2),
        ("--sigma-scale nan", ["--sigma-scale", "nan"], "--sigma-scale", 2),
        ("--radius -1", ["--radius", "-1"], "--radius", 2),
        ("--radius inf", ["--radius", "inf"], "--radius", 2),
        ("--initial-radius -1", ["--initial-radius", "-1"], "--initial-radius", 2),
        ("--radius-step 0", ["--radius-step", "0"], "--radius-step", 2),
        ("--feature-angle 0", ["--feature-preserving", "--feature-angle", "0"],
         "--feature-angle", 2),
        ("--feature-angle 90", ["--feature-preserving", "--feature-angle", "90"],
         "--feature-angle", 2),
        ("--outlier-threshold -1", ["--outlier-threshold", "-1"], "--outlier-threshold", 2),
        ("--outlier-deviations -1", ["--outliers", "statistical", "--outlier-deviations", "-1"],
         "--outlier-deviations", 2),
        ("--outlier-deviations 2e6", ["--outliers", "statistical", "--outlier-deviations",
                                      "2e6"], "--outlier-deviations", 2),
        ("--viewpoint nan 0 0", ["--normals", "--orientation", "viewpoint", "--viewpoint", "nan",
                                 "0", "0"], "--viewpoint", 2),
        ("--grid 0 0 0", dec + ["--grid", "0", "0", "0"], "--grid", 2),
        ("--grid -5 10 10", dec + ["--grid", "-5", "10", "10"], "--grid", 2),
        ("--grid 2.5 10 10", dec + ["--grid", "2.5", "10", "10"], "--grid", 2),
        ("--support-neighbors 0", dec + ["--support-neighbors", "0"], "--support-neighbors", 2),
        ("--support-radius -1", dec + ["--support-radius", "-1"], "--support-radius", 2),
        ("--support-radius nan", dec + ["--support-radius", "nan"], "--support-radius", 2),
        ("--minimum-support 0", dec + ["--minimum-support", "0"], "--minimum-support", 2),
        ("--minimum-support 30 > --support-neighbors 25", dec + ["--minimum-support", "30"],
         "--minimum-support", 2),
        # An option given where it has no effect.
        ("--grid without --decimate", ["--grid", "5", "5", "5"], "--grid", 2),
        ("--search-strategy without --decimate", ["--search-strategy", "locator"],
         "--search-strategy", 2),
        ("--iterations with --decimate only", dec + ["--iterations", "2"], "--iterations", 2),
        ("--feature-preserving in Distance mode", ["--mapping", "distance",
                                                   "--feature-preserving"],
         "--feature-preserving", 2),
        ("--feature-angle without --feature-preserving", ["--feature-angle", "30"],
         "--feature-angle", 2),
        ("--outlier-deviations with count outliers", ["--outlier-deviations", "2"],
         "--outlier-deviations", 2),
        ("--outlier-threshold with statistical", ["--outliers", "statistical",
                                                  "--outlier-threshold", "4"],
         "--outlier-threshold", 2),
        ("--orientation without --normals", ["--orientation", "viewpoint"], "--orientation", 2),
        ("--viewpoint without --orientation viewpoint", ["--normals", "--viewpoint", "0", "0",
                                                         "5"], "--viewpoint", 2),
        ("--outlier-flags without --keep-outliers", ["--outlier-flags"], "--outlier-flags", 2),
        ("--keep-outliers with --iterations 0", ["--iterations", "0", "--keep-outliers"],
         "--keep-outliers", 2),
        ("--kernel-size with --iterations 0", ["--iterations", "0", "--kernel-size", "3"],
         "--kernel-size", 2),
        ("--initial-radius with a fixed --radius", ["--radius", "0.1", "--initial-radius",
                                                    "1e-5"], "--initial-radius", 2),
        ("--radius-mode with --support-radius", dec + ["--support-radius", "0.1",
                                                       "--radius-mode", "density"],
         "--radius-mode", 2),
        ("--save-smoothed without --decimate", ["--save-smoothed", side], "--save-smoothed", 2),
        ("--save-outliers with --keep-outliers", ["--save-outliers", side, "--keep-outliers"],
         "--save-outliers", 2),
        ("--save-outliers without --smooth", dec + ["--save-outliers", side],
         "--save-outliers", 2),
        ("--overwrite, output not the input", ["--overwrite"], "--overwrite", 2),
        # The filters' own errors: their text, once, exit 1.
        ("--grid 1e7 1e7 1e7 (the filter's error)", dec + ["--grid", "1e7", "1e7", "1e7"],
         "GridResolution", 1),
    ]
    return bad, [side]


# Each numeric option and the filter property it sets.
PROPERTIES = {
    "neighbors": ("smooth", "NumberOfNeighbors"), "iterations": ("smooth", "NumberOfIterations"),
    "kernel_size": ("smooth", "KernelSize"), "sigma_scale": ("smooth", "SigmaScale"),
    "radius": ("smooth", "Radius"), "initial_radius": ("smooth", "InitialRadius"),
    "radius_step": ("smooth", "RadiusStep"), "feature_angle": ("smooth", "FeatureAngle"),
    "outlier_threshold": ("smooth", "OutlierThreshold"),
    "outlier_deviations": ("smooth", "OutlierDeviations"), "viewpoint": ("smooth", "Viewpoint"),
    "grid": ("decimate", "GridResolution"), "support_neighbors": ("decimate", "NumberOfNeighbors"),
    "support_radius": ("decimate", "Radius"), "minimum_support": ("decimate", "MinimumSupport"),
}


def check_tables(tool):
    """The tool's defaults and ranges are the filters' initialisers and clamps: a value
    just outside a range comes back clamped to its end."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(tool)))
    from rbfknn_tool_options import (DECIMATION_OPTIONS, DEFAULTS, INT_MAX, RANGES,
                                     SMOOTHING_OPTIONS)
    import rbfknn_tool
    # Every option left out gets its real default, every numeric one has a range and
    # every stage option names its stage, so an option added to the parser without its
    # rules is caught here.
    general = ("smooth", "decimate", "save_smoothed", "overwrite", "info", "precision",
               "threading", "progress", "initial_radius", "radius_step")  # the last two: both
    for action in rbfknn_tool.build_parser()._actions:
        if action.dest in ("help", "input", "output"):
            continue
        numeric = action.type in (int, float, rbfknn_tool.integer)
        flag = action.option_strings[0]
        check(action.dest in general + SMOOTHING_OPTIONS + DECIMATION_OPTIONS,
              f"{flag}: general or in the tuple of its stage")
        if action.const is None and action.metavar != "FILE":
            check(action.default is None and action.dest in DEFAULTS and
                  (not numeric or action.dest in RANGES),
                  f"{flag}: parser default None, a default in DEFAULTS"
                  f"{', a range in RANGES' if numeric else ''}")
    from rbfknn import vtkGridDecimatePoints, vtkRBFKNNSmoothFilter
    make = {"smooth": vtkRBFKNNSmoothFilter, "decimate": vtkGridDecimatePoints}
    for dest, (stage, name) in PROPERTIES.items():
        flag = "--" + dest.replace("_", "-")
        default = getattr(make[stage](), "Get" + name)()
        check(tuple(default) == tuple(DEFAULTS[dest]) if isinstance(default, tuple) else
              default == DEFAULTS[dest], f"{flag} default {DEFAULTS[dest]} = {name} {default}")
        low, high = RANGES[dest]
        for end, outside in ((low, None if low is None else low - max(abs(low), 1.0)),
                             (high, None if high in (None, INT_MAX) else high + 1.0)):
            if outside is None or dest == "viewpoint":
                continue
            f = make[stage]()
            value = int(outside) if isinstance(end, int) else outside
            if dest == "grid":
                f.SetGridResolution(value, value, value)
                got = f.GetGridResolution()[0]
            else:
                getattr(f, "Set" + name)(value)
                got = getattr(f, "Get" + name)()
            check(got == end, f"{flag} range end {end}: {name} clamps {value} to {got}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--pvbatch", required=True)
    parser.add_argument("--tool", required=True)
    parser.add_argument("--temp", required=True)
    parser.add_argument("--mpiexec")
    parser.add_argument("--python",
                        help="the interpreter of the single-process runs (default: --pvbatch); "
                             "python3 starts in a fifth of pvbatch's time, and TestRBFKNNTool.py "
                             "runs the tool under pvbatch")
    args = parser.parse_args()
    shutil.rmtree(args.temp, ignore_errors=True)
    os.makedirs(args.temp)
    tool = [args.python or args.pvbatch, args.tool]
    check_tables(args.tool)
    ply = os.path.join(args.temp, "sphere.ply")
    count = noisy_sphere(ply)
    table = []

    def bad_case(case, arguments, word, code, outputs, inputs):
        for path in outputs:
            if os.path.exists(path):
                os.remove(path)
        before = {path: digest(path) for path in inputs if os.path.exists(path)}
        run = subprocess.run([*tool, *arguments], capture_output=True, text=True, timeout=300)
        message = first_message_line(run.stderr)
        table.append((case, run.returncode, message))
        written = [path for path in outputs if os.path.exists(path)]
        changed = [path for path, value in before.items() if digest(path) != value]
        good = (run.returncode == code and word in message and not written and not changed)
        check(good, f"{case}: exit {run.returncode} (want {code}), '{word}' in the message, "
              f"nothing written{'' if not written else ' (wrote ' + ', '.join(written) + ')'}"
              f"{', the input unchanged' if not changed else ', THE INPUT CHANGED'}")
        return run

    out = os.path.join(args.temp, "out.vtp")
    cases, sides = option_cases(args.temp)
    for case, arguments, word, code in cases:
        run = bad_case(case, [ply, out, *arguments], word, code, [out, *sides], [ply])
        if code == 1:
            text = run.stdout + run.stderr
            check(text.count(word) == 1 and "vtkExecutive" not in text and
                  "returned failure" not in text,
                  f"{case}: the filter's message once, without the executive's dump")

    # Outputs that would replace the input or each other.
    side = os.path.join(args.temp, "side.vtp")
    copy = os.path.join(args.temp, "copy.ply")
    shutil.copy(ply, copy)
    link = os.path.join(args.temp, "link.ply")
    if os.path.lexists(link):
        os.remove(link)
    os.symlink(copy, link)
    spelled = os.path.join(args.temp, "..", os.path.basename(args.temp), "copy.ply")
    for case, arguments, word, outputs in [
            ("output = input", [copy, copy], copy, []),
            ("output = input, spelled differently", [copy, spelled], spelled, []),
            ("output = input through a symlink", [copy, link], link, []),
            ("output = --save-smoothed", [ply, out, "--decimate", "--smooth",
                                          "--save-smoothed", out], out, [out]),
            ("output = --save-outliers", [ply, out, "--save-outliers", out], out, [out]),
            ("--save-smoothed = input", [ply, out, "--smooth", "--decimate", "--save-smoothed",
                                         ply], ply, [out]),
            ("unknown output format", [ply, os.path.join(args.temp, "out.stl")], "out.stl",
             [os.path.join(args.temp, "out.stl")]),
            ("no output without --info", [ply], "output", [])]:
        bad_case(case, arguments, word, 2, outputs, [copy, ply])

    # Input files that cannot be read.
    for case, path in make_bad_files(args.temp, ply, tool):
        bad_case(case, [path, out], path, 2, [out], [path])
    nan = os.path.join(args.temp, "nan.xyz")
    with open(nan, "w", encoding="ascii") as handle:
        handle.write("nan 0 0\n1 inf 2\n")
    bad_case("no point with finite coordinates", [nan, out], nan, 1, [out], [nan])

    print()
    print(f"{'case':<48} {'exit':>4}  first line of the message")
    for case, code, message in table:
        print(f"{case:<48} {code:>4}  {message}")
    print()

    # --overwrite: the input replaced by its smoothed cloud.
    code = subprocess.run([*tool, copy, copy, "--overwrite"], capture_output=True, text=True)
    replaced = read(copy)
    check(code.returncode == 0 and digest(copy) != digest(ply) and
          0 < replaced.GetNumberOfPoints() <= count and
          not [f for f in os.listdir(args.temp) if "partial" in f],
          f"--overwrite replaces the input with {replaced.GetNumberOfPoints()} points, "
          "no partial file left")

    # --save-outliers: removed + kept = input; the kept cloud as without the option.
    kept, removed, plain = (os.path.join(args.temp, f"{n}.vtp") for n in ("kept", "removed",
                                                                           "plain"))
    vtp = os.path.splitext(ply)[0] + ".vtp"
    for iterations in ("1", "3"):
        run = subprocess.run([*tool, vtp, kept, "--iterations", iterations, "--save-outliers",
                              removed], capture_output=True, text=True)
        subprocess.run([*tool, vtp, plain, "--iterations", iterations], capture_output=True)
        k, r = read(kept), read(removed)
        check(run.returncode == 0 and r.GetNumberOfPoints() > 0 and
              k.GetNumberOfPoints() + r.GetNumberOfPoints() == count and
              r.GetPointData().GetArray("Weight") is not None and
              digest(kept) == digest(plain),
              f"--save-outliers, {iterations} iteration(s): {k.GetNumberOfPoints()} kept + "
              f"{r.GetNumberOfPoints()} removed = {count}, the removed with their arrays, the "
              "kept file the same bytes as without --save-outliers")
        strays = sum(1 for i in range(r.GetNumberOfPoints())
                     if r.GetPointData().GetArray("Weight").GetValue(i) >= count - 20)
        check(strays >= 10, f"--save-outliers: {strays} of the 20 stray points among the removed")

    if args.mpiexec:
        # The same outliers and kept points on 3 ranks (the pieces gathered in rank order).
        kept3, removed3 = (os.path.join(args.temp, f"{n}-mpi.vtp") for n in ("kept", "removed"))
        run = subprocess.run(
            [args.mpiexec, "-n", "3", "--oversubscribe", args.pvbatch, "--mpi", "--symmetric",
             args.tool, vtp, kept3, "--iterations", "3", "--save-outliers", removed3],
            capture_output=True, text=True, timeout=300,
            env=dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1"))

        def points(path):
            data = read(path)
            return [data.GetPoint(i) for i in range(data.GetNumberOfPoints())]

        check(run.returncode == 0 and points(kept3) == points(kept) and
              points(removed3) == points(removed),
              f"--save-outliers on 3 MPI ranks: the serial files' points, in order "
              f"({len(points(removed3)) if os.path.exists(removed3) else 'no'} outliers)")

    # --info: the report, no output needed, nothing written.
    for arguments in ([vtp], [vtp, out], [vtp, "--decimate", "--grid", "10", "10", "10",
                                          "--radius-mode", "density"]):
        if os.path.exists(out):
            os.remove(out)
        run = subprocess.run([*tool, *arguments, "--info"], capture_output=True, text=True)
        text = run.stdout
        check(run.returncode == 0 and f"points    {count}" in text and "bounds" in text and
              "Weight (float, 1 component)" in text and not os.path.exists(out) and
              ("grid      10 x 10 x 10 intervals" in text if "--grid" in arguments else
               "density radius" in text and "nodes" in text),
              f"--info {' '.join(os.path.basename(a) for a in arguments)}: exit "
              f"{run.returncode}, nothing written ({text.strip().splitlines()[-1]})")

    passed = CHECKS[0] - len(FAILURES)
    print(f"{passed} passed, {len(FAILURES)} failed")
    sys.exit(1 if FAILURES else 0)


if __name__ == "__main__":
    main()
