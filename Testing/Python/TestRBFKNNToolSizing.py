# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The decimation's grid options of Examples/rbfknn_tool.py, run as a user would on
the sample: --voxel-size (one value or three) gives vtkVoxelGrid's divisions for that
LeafSize, --target-points N at most N points and at least 95% of N, the summary line
prints the grid; --grid, --voxel-size and --target-points are mutually exclusive and
bad values are usage errors (exit 2); with --mpiexec, --target-points on 2 ranks is
refused.

  python3 TestRBFKNNToolSizing.py --pvbatch /usr/bin/pvbatch --tool Examples/rbfknn_tool.py
                                  --data Data/scan.vtp --temp DIR [--mpiexec /usr/bin/mpiexec]
"""
import argparse
import os
import re
import subprocess
import sys

from vtkmodules.vtkFiltersPoints import vtkVoxelGrid
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

FAILURES = []


def check(condition, what):
    print(("ok     " if condition else "FAILED ") + what)
    if not condition:
        FAILURES.append(what)


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def summary_grid(out):
    """The U x V x W of the tool's "decimated ..." line, or None."""
    found = re.search(r"on a (\d+) x (\d+) x (\d+) grid", out)
    return tuple(int(v) for v in found.groups()) if found else None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--pvbatch", required=True)
    parser.add_argument("--tool", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--temp", required=True)
    parser.add_argument("--mpiexec")
    args = parser.parse_args()
    os.makedirs(args.temp, exist_ok=True)
    output = os.path.join(args.temp, "sized.vtp")

    def tool(*arguments):
        run = subprocess.run([args.pvbatch, args.tool, args.data, output, "--progress", "never",
                              *arguments], capture_output=True, text=True, timeout=300)
        return run.returncode, run.stdout + run.stderr

    cloud = read(args.data)
    for leaf in (["0.02"], ["0.02", "0.05", "0.01"]):
        code, out = tool("--decimate", "--voxel-size", *leaf)
        voxels = vtkVoxelGrid()
        voxels.SetConfigurationStyleToLeafSize()
        sizes = [float(v) for v in leaf] * (3 if len(leaf) == 1 else 1)
        voxels.SetLeafSize(*sizes)
        voxels.SetInputData(cloud)
        voxels.Update()
        expected = tuple(voxels.GetDivisions())
        check(code == 0 and summary_grid(out) == expected and "voxel size" in out,
              f"--voxel-size {' '.join(leaf)}: the grid {summary_grid(out)} is vtkVoxelGrid's "
              f"{expected}")

    code, out = tool("--decimate", "--target-points", "2000")
    count = read(output).GetNumberOfPoints() if code == 0 else -1
    check(code == 0 and 1900 <= count <= 2000 and "target 2000 points" in out,
          f"--target-points 2000: {count} points, grid {summary_grid(out)}")

    for arguments, expected in (
            (["--grid", "8", "8", "8", "--voxel-size", "0.1"], "--grid and --voxel-size"),
            (["--voxel-size", "0.1", "--target-points", "10"], "--voxel-size and --target-points"),
            (["--grid", "8", "8", "8", "--target-points", "10"], "--grid and --target-points"),
            (["--voxel-size", "0.1", "0.2"], "1 or 3 values"),
            (["--voxel-size", "0"], "greater than 0"),
            (["--voxel-size", "-0.1"], "greater than 0"),
            (["--voxel-size", "nan"], "greater than 0"),
            (["--target-points", "0"], "at least 1")):
        code, out = tool("--decimate", *arguments)
        check(code == 2 and expected in out,
              f"{' '.join(arguments)}: exit 2 naming {expected!r} ({out.strip()[-120:]})")
    code, out = tool("--voxel-size", "0.1")
    check(code == 2 and "add --decimate" in out, "--voxel-size without --decimate: exit 2")

    checks = 13
    if args.mpiexec:
        checks += 1
        run = subprocess.run(
            [args.mpiexec, "-n", "2", "--oversubscribe", args.pvbatch, "--mpi", "--symmetric",
             args.tool, args.data, output, "--decimate", "--target-points", "1000"],
            capture_output=True, text=True, timeout=300,
            env=dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1"))
        check(run.returncode == 2 and "one process" in run.stdout + run.stderr,
              "--target-points on 2 MPI ranks: a usage error")
    passed = checks - len(FAILURES)
    print(f"{passed} passed, {len(FAILURES)} failed")
    sys.exit(1 if FAILURES else 0)


if __name__ == "__main__":
    main()
