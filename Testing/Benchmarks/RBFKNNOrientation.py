# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""How often CONSISTENT normals point outward on closed meshes (not run by the tests).

  . Scripts/env.sh
  python3 Testing/Benchmarks/RBFKNNOrientation.py MESH.obj|.ply ... [--points 40000]
      [--noise 0.005,0.01] [--iterations 4] [--repeats 3]

Each closed triangle mesh is sampled uniformly by area (a fixed seed), its points moved
along the mesh's outward normal by Gaussian noise of sigma = NOISE x the bounding-box
diagonal. The smoothing (Tangent Plane, ITERATIONS passes, k = 25) with ComputeNormals
and CONSISTENT orientation then gives each point a normal; a point counts as outward
when its normal makes a positive dot product with the true normal of the triangle it
was sampled on. The table gives that share (a whole shape flipped shows as a share near
0, a region flipped as a share short of 100%) and the time of the execution against the
same execution with NONE (the orientation's cost). Meshes whose
triangles are not consistently oriented, or with more than 0.5% of their edges on a
boundary, are reported as such and skipped.
Public meshes with limbs (animals, statues) are the interesting cases; the project
commits none.
"""
import argparse
import os
import sys
import time

import numpy as np


def read_mesh(path):
    from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter
    ext = os.path.splitext(path)[1].lower()
    if ext == ".obj":
        from vtkmodules.vtkIOGeometry import vtkOBJReader as Reader
    elif ext == ".ply":
        from vtkmodules.vtkIOPLY import vtkPLYReader as Reader
    else:
        sys.exit(f"{path}: use .obj or .ply")
    reader = Reader()
    reader.SetFileName(path)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(reader.GetOutputPort())
    clean = vtkCleanPolyData()
    clean.SetInputConnection(triangles.GetOutputPort())
    clean.Update()
    from vtkmodules.util.numpy_support import vtk_to_numpy
    mesh = clean.GetOutput()
    xyz = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    cells = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return xyz, cells


def outward_triangles(xyz, cells):
    """The triangles' unit normals and areas, flipped outward when the signed volume
    (the flux of the position through the surface) says they point inward."""
    a, b, c = xyz[cells[:, 0]], xyz[cells[:, 1]], xyz[cells[:, 2]]
    cross = np.cross(b - a, c - a)
    area = 0.5 * np.linalg.norm(cross, axis=1)
    volume = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0
    normals = cross / np.maximum(2.0 * area, 1e-300)[:, None]
    return (normals if volume > 0 else -normals), area, abs(volume)


def is_closed(cells):
    """Consistently oriented (no edge twice in one direction) and closed up to 0.5% of
    its edges (scanned statues often keep a few small holes)."""
    edges = np.concatenate([cells[:, [0, 1]], cells[:, [1, 2]], cells[:, [2, 0]]])
    directed = {tuple(e) for e in edges}
    if len(directed) != len(edges):
        return False
    boundary = sum((e[1], e[0]) not in directed for e in directed)
    return boundary <= 0.005 * len(edges)


def sample(xyz, cells, normals, area, n, noise, seed):
    rng = np.random.default_rng(seed)
    tri = rng.choice(len(cells), size=n, p=area / area.sum())
    u, v = rng.random(n), rng.random(n)
    flip = u + v > 1.0
    u[flip], v[flip] = 1.0 - u[flip], 1.0 - v[flip]
    a, b, c = xyz[cells[tri, 0]], xyz[cells[tri, 1]], xyz[cells[tri, 2]]
    p = a + u[:, None] * (b - a) + v[:, None] * (c - a)
    diagonal = np.linalg.norm(xyz.max(axis=0) - xyz.min(axis=0))
    p += normals[tri] * rng.normal(0.0, noise * diagonal, n)[:, None]
    return p, normals[tri]


def smooth(points, iterations, orientation):
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from rbfknn import vtkRBFKNNSmoothFilter
    cloud = vtkPolyData()
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=1))
    cloud.SetPoints(pts)
    f = vtkRBFKNNSmoothFilter()
    f.SetInputData(cloud)
    f.SetNumberOfIterations(iterations)
    f.SetComputeNormals(True)
    f.SetNormalOrientationMode(orientation)
    f.SetComputeOutlierFlags(True)
    f.SetRemoveOutliers(False)  # every input point keeps its row
    start = time.perf_counter()
    f.Update()
    seconds = time.perf_counter() - start
    out = f.GetOutput()
    return vtk_to_numpy(out.GetPointData().GetNormals()).astype(np.float64), seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("meshes", nargs="+")
    parser.add_argument("--points", type=int, default=40000)
    parser.add_argument("--noise", default="0.005,0.01")
    parser.add_argument("--iterations", type=int, default=4)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    levels = [float(x) for x in args.noise.split(",")]
    print(f"{args.points} points, {args.iterations} Tangent Plane passes, k = 25, "
          f"CONSISTENT; time: median of {args.repeats}")
    print("| mesh | noise | outward | cost vs NONE |")
    print("|---|---|---|---|")
    shares = []
    for path in args.meshes:
        xyz, cells = read_mesh(path)
        name = os.path.basename(path)
        if not is_closed(cells):
            print(f"| {name} | - | not a closed consistently oriented mesh: skipped | - |")
            continue
        normals, area, _ = outward_triangles(xyz, cells)
        for noise in levels:
            points, truth = sample(xyz, cells, normals, area, args.points, noise, 11)
            times = {0: [], 2: []}
            for _ in range(args.repeats):
                for mode in (0, 2):
                    estimated, seconds = smooth(points, args.iterations, mode)
                    times[mode].append(seconds)
                    if mode == 2:
                        oriented = estimated
            share = float(np.mean(np.einsum("ij,ij->i", oriented, truth) > 0.0))
            shares.append(share)
            cost = np.median(times[2]) / np.median(times[0])
            print(f"| {name} | {100 * noise:g}% | {100 * share:.2f}% | {cost:.2f}x |")
    if shares:
        print(f"cases at or above 99.5%: {sum(s >= 0.995 for s in shares)} of {len(shares)}; "
              f"lowest {100 * min(shares):.2f}%")


if __name__ == "__main__":
    main()
