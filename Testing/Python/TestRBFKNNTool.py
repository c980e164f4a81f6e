# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The pvbatch command-line tool Examples/rbfknn_tool.py, run as a user would:
on a PLY written here (smooth, decimate, both; normals in each orientation mode, the
diagnostics), PCD out and in, on XYZ and CSV text files, with --help, with its progress lines, on a
missing file, on files with no points, and with a bad output format; on a LAS file PDAL
wrote (into .las) and a .laz one (the message); with --mpiexec,
also on 3 MPI ranks, whose files must equal the serial ones. --pvbatch names the
interpreter: pvbatch, or python3 without ParaView.

  python3 TestRBFKNNTool.py --pvbatch /usr/bin/pvbatch --tool Examples/rbfknn_tool.py --temp DIR
                            [--mpiexec /usr/bin/mpiexec]
"""
import argparse
import math
import os
import random
import subprocess
import sys

from vtkmodules.vtkCommonCore import vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

FAILURES = []


def check(condition, what):
    print(("ok     " if condition else "FAILED ") + what)
    if not condition:
        FAILURES.append(what)


def sphere(n, seed):
    rng = random.Random(seed)
    pts = []
    for _ in range(n):
        x, y, z = (rng.gauss(0, 1) for _ in range(3))
        r = math.sqrt(x * x + y * y + z * z) / (1 + rng.gauss(0, 0.01))
        pts.append((x / r, y / r, z / r))
    return pts


def sorted_points(path):
    reader = vtkPLYReader() if path.endswith(".ply") else vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    return sorted(data.GetPoint(i) for i in range(data.GetNumberOfPoints()))


def count_points(path):
    reader = vtkPLYReader() if path.endswith(".ply") else vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput().GetNumberOfPoints()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--pvbatch", required=True)
    parser.add_argument("--tool", required=True)
    parser.add_argument("--temp", required=True)
    parser.add_argument("--mpiexec")
    args = parser.parse_args()
    os.makedirs(args.temp, exist_ok=True)

    def tool(*arguments):
        run = subprocess.run([args.pvbatch, args.tool, *arguments], capture_output=True,
                             text=True, timeout=300)
        return run.returncode, run.stdout + run.stderr

    # A PLY with colours, written by VTK.
    pts = sphere(3000, 7)
    points = vtkPoints()
    colours = vtkUnsignedCharArray()
    colours.SetName("RGB")
    colours.SetNumberOfComponents(3)
    for p in pts:
        points.InsertNextPoint(p)
        colours.InsertNextTuple3(200, 100 if p[2] > 0 else 20, 50)
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    cloud.GetPointData().SetScalars(colours)
    ply = os.path.join(args.temp, "sphere.ply")
    writer = vtkPLYWriter()
    writer.SetFileName(ply)
    writer.SetInputData(cloud)
    writer.SetArrayName("RGB")
    writer.Write()

    code, out = tool("--help")
    check(code == 0 and "--grid" in out and "--iterations" in out, "--help lists the options")

    smoothed = os.path.join(args.temp, "smoothed.vtp")
    code, out = tool(ply, smoothed, "--smooth", "--iterations", "2")
    check(code == 0 and count_points(smoothed) == 3000, f"smooth a PLY into VTP ({out.strip()})")

    # PCD out and in (the module's reader and writer): the points and the colours.
    pcd = os.path.join(args.temp, "smoothed.pcd")
    code, out = tool(ply, pcd, "--iterations", "2")
    from rbfknn import vtkRBFKNNPCDReader
    reader = vtkRBFKNNPCDReader()
    reader.SetFileName(pcd)
    reader.Update()
    check(code == 0 and reader.GetOutput().GetNumberOfPoints() == 3000 and
          reader.GetOutput().GetPointData().GetArray("RGB") is not None,
          f"smooth a PLY into PCD, colours kept ({out.strip()})")
    code, out = tool(pcd, smoothed, "--iterations", "1")
    check(code == 0 and count_points(smoothed) == 3000, f"smooth a PCD into VTP ({out.strip()})")

    code, out = tool(ply, smoothed, "--iterations", "2", "--progress", "always")
    lines = [line for line in out.splitlines() if line.startswith("smoothing: ")]
    check(code == 0 and any(line.startswith("smoothing: done in ") for line in lines) and
          any("(pass 2 of 2), " in line and line.endswith(" s left") for line in lines) and
          "\r" not in out,
          f"--progress always: plain lines with the time elapsed and left when not on a "
          f"terminal ({len(lines)} lines, {lines[len(lines) // 2] if lines else ''})")
    code, out = tool(ply, smoothed, "--iterations", "2", "--progress", "never")
    check(code == 0 and "smoothing: " not in out, "--progress never: no progress lines")

    tangent = os.path.join(args.temp, "tangent.vtp")
    code, out = tool(ply, tangent, "--mapping", "tangent-plane", "--outliers", "statistical",
                     "--outlier-deviations", "2.5", "--iterations", "2")
    check(code == 0 and "TangentPlane mapping, Statistical outliers" in out and
          0 < count_points(tangent) <= 3000,
          f"--mapping tangent-plane --outliers statistical ({out.strip()})")
    code, out = tool(ply, tangent, "--mapping", "tangent-plane", "--feature-preserving",
                     "--feature-angle", "30", "--iterations", "2")
    check(code == 0 and "TangentPlane mapping (feature-preserving)" in out and
          0 < count_points(tangent) <= 3000, f"--feature-preserving ({out.strip()})")

    both = os.path.join(args.temp, "both.ply")
    middle = os.path.join(args.temp, "middle.vtp")
    code, out = tool(ply, both, "--smooth", "--decimate", "--grid", "8", "8", "8",
                     "--save-smoothed", middle, "--minimum-support", "2")
    check(code == 0 and 0 < count_points(both) < 3000 and count_points(middle) == 3000,
          "smooth then decimate a PLY into PLY, saving the smoothed cloud")

    def read(path):
        reader = vtkPLYReader() if path.endswith(".ply") else vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        return reader.GetOutput()

    def facing(data, eye):
        """The fraction of normals n with n . (eye - p) >= 0 (eye None: n . p > 0)."""
        normals = data.GetPointData().GetNormals()
        good = 0
        for i in range(data.GetNumberOfPoints()):
            n, p = normals.GetTuple3(i), data.GetPoint(i)
            d = [e - c for e, c in zip(eye, p)] if eye else [-c for c in p]
            dot = sum(a * b for a, b in zip(n, d))
            good += 1 if (dot >= 0 if eye else dot < 0) else 0
        return good / max(data.GetNumberOfPoints(), 1)

    estimated = os.path.join(args.temp, "normals.vtp")
    code, out = tool(ply, estimated, "--iterations", "0", "--normals", "--orientation",
                     "viewpoint", "--viewpoint", "0", "0", "5")
    data = read(estimated)
    check(code == 0 and "normals (Viewpoint orientation, facing the Viewpoint)" in out and
          data.GetPointData().GetArray("Curvature") is not None and
          facing(data, (0.0, 0.0, 5.0)) == 1.0 and
          sorted_points(estimated) == sorted_points(ply),
          f"--iterations 0 --normals --orientation viewpoint: unmoved, all facing ({out.strip()})")

    outward = os.path.join(args.temp, "outward.ply")
    code, out = tool(ply, outward, "--iterations", "2", "--mapping", "tangent-plane",
                     "--normals", "--orientation", "consistent")
    check(code == 0 and read(outward).GetPointData().GetNormals() is not None and
          facing(read(outward), None) == 1.0,
          f"--normals --orientation consistent into PLY: every normal outward ({out.strip()})")

    diagnostics = os.path.join(args.temp, "diagnostics.vtp")
    code, out = tool(ply, diagnostics, "--keep-outliers", "--displacement", "--outlier-flags")
    data = read(diagnostics)
    check(code == 0 and data.GetPointData().GetArray("RBFKNNDisplacement") is not None and
          data.GetPointData().GetArray("RBFKNNOutlier") is not None and
          data.GetPointData().GetNormals() is None and data.GetNumberOfPoints() == 3000,
          "--displacement --outlier-flags --keep-outliers")

    code, out = tool(ply, os.path.join(args.temp, "x.vtp"), "--orientation", "consistent")
    check(code == 2 and "needs --normals" in out, f"--orientation without --normals: exit 2")

    xyz = os.path.join(args.temp, "sphere.xyz")
    with open(xyz, "w", encoding="utf-8") as handle:
        handle.write("# x y z intensity\n")
        for p in pts:
            handle.write(f"{p[0]} {p[1]} {p[2]} 0.5\n")
    code, out = tool(xyz, os.path.join(args.temp, "from_xyz.vtp"), "--decimate")
    check(code == 0 and count_points(os.path.join(args.temp, "from_xyz.vtp")) > 0, "XYZ input")

    csv = os.path.join(args.temp, "sphere.csv")
    with open(csv, "w", encoding="utf-8") as handle:
        handle.write("id,X,Y,Z\n")
        for i, p in enumerate(pts):
            handle.write(f"{i},{p[0]},{p[1]},{p[2]}\n")
    code, out = tool(csv, os.path.join(args.temp, "from_csv.ply"))
    check(code == 0 and count_points(os.path.join(args.temp, "from_csv.ply")) == 3000,
          "CSV input with x, y, z columns (smoothing by default)")

    # Text clouds: a Leica PTS file keeps every point (VTK's vtkPTSReader drops the
    # first), and .csv / .xyz output has a header and one line a point.
    pts_file = os.path.join(args.temp, "sphere.pts")
    with open(pts_file, "w", encoding="utf-8") as handle:
        handle.write(f"{len(pts)}\r\n")
        for p in pts:
            handle.write(f"{p[0]} {p[1]} {p[2]} -100 10 20 30\r\n")
    code, out = tool(pts_file, os.path.join(args.temp, "from_pts.vtp"), "--iterations", "1")
    check(code == 0 and "3000 points" in out, f"PTS input keeps its 3000 points ({out.strip()})")
    for ext, header in ((".csv", "x,y,z,"), (".xyz", "x y z ")):
        text_out = os.path.join(args.temp, f"to_text{ext}")
        code, out = tool(pts_file, text_out, "--decimate", "--grid", "10", "10", "10")
        with open(text_out, encoding="utf-8") as handle:
            lines = handle.read().splitlines()
        check(code == 0 and lines[0].startswith(header) and len(lines) > 1,
              f"{ext} output: a header and one line a point ({out.strip()})")

    code, out = tool(os.path.join(args.temp, "missing.ply"), os.path.join(args.temp, "x.vtp"))
    check(code == 2 and "no such file" in out, f"a missing file: exit 2 ({out.strip()})")

    empty_ply = os.path.join(args.temp, "empty.ply")
    with open(empty_ply, "w", encoding="ascii") as handle:
        handle.write("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                     "property float y\nproperty float z\nend_header\n")
    code, out = tool(empty_ply, os.path.join(args.temp, "x.vtp"))
    check(code in (1, 2) and ("no points" in out or "could not read" in out),
          f"a PLY with no points: exit {code} ({out.strip()})")

    empty_csv = os.path.join(args.temp, "empty.csv")
    with open(empty_csv, "w", encoding="utf-8") as handle:
        handle.write("x,y,z\n")
    code, out = tool(empty_csv, os.path.join(args.temp, "x.vtp"))
    check(code == 1 and "no points" in out, f"a CSV with no rows: exit 1 ({out.strip()})")

    code, out = tool(ply, os.path.join(args.temp, "x.stl"))
    check(code == 2 and "unknown output format" in out, "an unknown output format: exit 2")

    # LAS: a file PDAL wrote, decimated into a .las that keeps the LAS arrays; a .laz file
    # gets the message that says how to decompress it.
    las_data = os.path.join(os.path.dirname(os.path.abspath(args.tool)), "..", "Testing", "Data",
                            "LAS")
    las_out = os.path.join(args.temp, "decimated.las")
    code, out = tool(os.path.join(las_data, "1.2-with-color.las"), las_out, "--decimate",
                     "--grid", "5", "5", "5")
    from rbfknn import vtkRBFKNNLASReader
    las = vtkRBFKNNLASReader()
    las.SetFileName(las_out)
    las.Update()
    kept = las.GetOutput()
    check(code == 0 and 0 < kept.GetNumberOfPoints() <= 6 * 6 * 6 and
          kept.GetPointData().GetArray("Classification") is not None and
          kept.GetPointData().GetArray("RGB") is not None,
          f"PDAL's 1.2-with-color.las decimated into .las: {kept.GetNumberOfPoints()} points "
          "with their LAS arrays")
    code, out = tool(os.path.join(las_data, "simple.laz"), os.path.join(args.temp, "x.vtp"))
    check(code == 2 and "pdal translate" in out, f"a .laz file: exit 2 and how to decompress it "
          f"({out.strip()[-160:]})")

    checks = 18
    if args.mpiexec:
        checks += 2
        run = subprocess.run(
            [args.mpiexec, "-n", "2", "--oversubscribe", args.pvbatch, "--mpi", "--symmetric",
             args.tool, ply, os.path.join(args.temp, "x.vtp"), "--normals", "--orientation",
             "consistent"],
            capture_output=True, text=True, timeout=300,
            env=dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1"))
        check(run.returncode != 0 and "one process" in run.stdout + run.stderr,
              "--orientation consistent on 2 MPI ranks: a usage error")
        parallel = os.path.join(args.temp, "both-mpi.ply")
        parallel_middle = os.path.join(args.temp, "middle-mpi.vtp")
        run = subprocess.run(
            [args.mpiexec, "-n", "3", "--oversubscribe", args.pvbatch, "--mpi", "--symmetric",
             args.tool, ply, parallel, "--smooth", "--decimate", "--grid", "8", "8", "8",
             "--save-smoothed", parallel_middle, "--minimum-support", "2"],
            capture_output=True, text=True, timeout=300,
            env=dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1"))
        same = (run.returncode == 0 and os.path.exists(parallel) and
                sorted_points(parallel) == sorted_points(both) and
                sorted_points(parallel_middle) == sorted_points(middle))
        check(same, "on 3 MPI ranks: the same files as in serial "
              f"({run.stdout.strip().splitlines()[0] if run.stdout.strip() else run.stderr[-300:]})")

    passed = checks - len(FAILURES)
    print(f"{passed} passed, {len(FAILURES)} failed")
    sys.exit(1 if FAILURES else 0)


if __name__ == "__main__":
    main()
