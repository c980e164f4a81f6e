# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Generate RBFKNN's embedded sample point cloud, ``Data/scan.vtp``.

The sample is a *virtual range scan*: one view of a procedural "statue"
taken by a simulated optical range scanner, in the spirit of a single raw
view of the Stanford bunny (bun000.ply).

The statue is an implicit solid: a round body and a head joined by a
smooth blend, two capsule "ears", a raised collar ridge around the neck,
three engraved grooves around the belly, a flat facet on its flank and a flat
base (both with sharp creases), and a fine sinusoidal bump texture over
the whole surface.

The scanner is a pinhole camera that casts a regular grid of rays (a range
image).  The rays are traced analytically by sphere tracing the implicit
function; only rays that hit the statue are kept, and rays that meet the
surface at a very grazing angle return nothing, as on a real scanner.  Each
hit is then moved along its own view ray by Gaussian depth noise whose
sigma is a fixed fraction of the statue's bounding-box diagonal.

The output is a vtkPolyData with float32 points, one vertex cell per
point, a float32 point array "Depth" (the noisy range along the ray) and
a 3-component double field array "ScannerPosition".  It is written by
vtkXMLPolyDataWriter in binary inline mode with zlib compression (the
appended mode is not used: Debian 12's expat breaks VTK 9.2's reader on
such files, VTK issue 19258).

The noise uses ``numpy.random.default_rng(20261213)``, so the output is
deterministic.  To regenerate::

    /usr/bin/python3 Data/make_sample.py [--output PATH] [--stats]

Only numpy and VTK's ``vtkmodules`` are needed.
"""

import argparse
import os
import sys

import numpy as np

from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData, vtkStaticPointLocator
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

SEED = 20261213

# Scanner set-up: a pinhole camera in front of the statue, a little to its
# right and above it, looking at the middle of the statue.
SCANNER_POSITION = (1.3, 1.1, 4.6)
SCANNER_TARGET = (0.0, 0.35, 0.0)
SCANNER_UP = (0.0, 1.0, 0.0)
IMAGE_SIZE = (280, 325)          # range-image columns x rows
VERTICAL_FOV_DEGREES = 33.0
GRAZING_COS_LIMIT = 0.08         # no return when |cos(incidence)| is below this
NOISE_FRACTION = 0.004           # depth noise sigma / bounding-box diagonal

# Bump texture: amplitude and spatial frequency of the sinusoidal displacement.
BUMP_AMPLITUDE = 0.024
BUMP_FREQUENCY = 16.0


# --------------------------------------------------------------------------
# Implicit shape
# --------------------------------------------------------------------------

def _sphere(p, centre, radius):
    return np.linalg.norm(p - np.asarray(centre), axis=-1) - radius


def _capsule(p, a, b, radius):
    a = np.asarray(a)
    b = np.asarray(b)
    ab = b - a
    h = np.clip(((p - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(p - a - h[..., None] * ab, axis=-1) - radius


def _torus_y(p, centre, major, minor):
    """Torus around a vertical axis through ``centre``."""
    q = p - np.asarray(centre)
    ring = np.hypot(q[..., 0], q[..., 2]) - major
    return np.hypot(ring, q[..., 1]) - minor


def _smooth_union(a, b, k):
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0.0, 1.0)
    return b + (a - b) * h - k * h * (1.0 - h)


def _bump_texture(p):
    f = BUMP_FREQUENCY
    return BUMP_AMPLITUDE * (np.sin(f * p[..., 0]) * np.sin(f * p[..., 1] + 0.7)
                             * np.sin(f * p[..., 2] + 1.3))


def shape_lipschitz():
    """Upper bound of the gradient norm of :func:`statue` (for sphere tracing)."""
    return 1.0 + BUMP_AMPLITUDE * BUMP_FREQUENCY * np.sqrt(3.0)


def statue(p):
    """Implicit function of the statue: negative inside, about a distance outside.

    ``p`` is an (..., 3) array; the result has shape (...).
    """
    body = _sphere(p, (0.0, -0.1, 0.0), 0.8)
    head = _sphere(p, (0.05, 0.82, 0.08), 0.42)
    f = _smooth_union(body, head, 0.18)
    ears = np.minimum(_capsule(p, (-0.12, 1.05, 0.0), (-0.32, 1.62, -0.12), 0.085),
                      _capsule(p, (0.18, 1.05, 0.02), (0.30, 1.66, -0.05), 0.085))
    f = _smooth_union(f, ears, 0.08)

    # Raised collar ridge around the neck.
    f = np.minimum(f, _torus_y(p, (0.02, 0.45, 0.03), 0.52, 0.04))

    # Fine sinusoidal bumps over the whole surface.
    f = f + _bump_texture(p)

    # Three engraved grooves around the belly: the part of a thin horizontal
    # slab that lies within `depth` of the surface is carved away.
    shell = f
    for y0 in (-0.02, -0.2, -0.38):
        groove = np.maximum(np.abs(p[..., 1] - y0) - 0.026, -shell - 0.045)
        f = np.maximum(f, -groove)

    # A flat facet cut into the body's front-right flank (seen obliquely by
    # the scanner; its rim is a sharp crease that the grooves run into) and
    # a flat base.
    facet_normal = np.array([0.7, 0.15, 0.7]) / np.linalg.norm([0.7, 0.15, 0.7])
    f = np.maximum(f, (p - np.array([0.0, -0.1, 0.0])) @ facet_normal - 0.66)
    f = np.maximum(f, -(p[..., 1] + 0.72))
    return f


def statue_normal(p, h=1e-4):
    """Unit outward normal of the statue by central differences."""
    grad = np.empty_like(p)
    for axis in range(3):
        e = np.zeros(3)
        e[axis] = h
        grad[:, axis] = statue(p + e) - statue(p - e)
    return grad / np.linalg.norm(grad, axis=1, keepdims=True)


def statue_bounds(resolution=160):
    """Axis-aligned bounds of the statue, sampled on a regular grid.

    Returns (lower corner, upper corner), each padded by half a grid step.
    """
    lo = np.array([-1.2, -1.2, -1.2])
    hi = np.array([1.2, 2.0, 1.2])
    axes = [np.linspace(lo[i], hi[i], resolution) for i in range(3)]
    step = (hi - lo) / (resolution - 1)
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
    inside = statue(grid.reshape(-1, 3)).reshape(grid.shape[:3]) < 0.0
    index = np.argwhere(inside)
    lower = lo + index.min(axis=0) * step - 0.5 * step
    upper = lo + index.max(axis=0) * step + 0.5 * step
    return lower, upper


# --------------------------------------------------------------------------
# Scanner
# --------------------------------------------------------------------------

def scanner_rays(position, target, up, image_size, vertical_fov_degrees):
    """Unit directions of a pinhole camera's pixel rays, row-major (rows, cols)."""
    position = np.asarray(position, dtype=float)
    forward = np.asarray(target, dtype=float) - position
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, np.asarray(up, dtype=float))
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)

    cols, rows = image_size
    half_height = np.tan(0.5 * np.radians(vertical_fov_degrees))
    half_width = half_height * cols / rows
    u = (np.arange(cols) + 0.5) / cols * 2.0 - 1.0
    v = 1.0 - (np.arange(rows) + 0.5) / rows * 2.0
    uu, vv = np.meshgrid(u * half_width, v * half_height)
    directions = (forward + uu[..., None] * right + vv[..., None] * true_up).reshape(-1, 3)
    return directions / np.linalg.norm(directions, axis=1, keepdims=True)


def sphere_trace(origin, directions, near, far, lipschitz, tolerance=1e-6, max_steps=600):
    """March each ray from ``near`` until it meets the surface or passes ``far``.

    Returns (hit mask, ray parameter t).  The step f/L never overshoots the
    surface, because L bounds the gradient of the implicit function.
    """
    t = np.full(len(directions), near, dtype=float)
    hit = np.zeros(len(directions), dtype=bool)
    active = np.arange(len(directions))
    for _ in range(max_steps):
        if active.size == 0:
            break
        p = origin + t[active, None] * directions[active]
        d = statue(p)
        done = d < tolerance
        hit[active[done]] = True
        t[active] += np.where(done, 0.0, d / lipschitz)
        active = active[~done & (t[active] < far)]
    return hit, t


def virtual_scan(rng):
    """Scan the statue once.

    Returns (points (N, 3), noisy depths (N,), scanner position, sigma, bounds).
    """
    position = np.asarray(SCANNER_POSITION, dtype=float)
    lower, upper = statue_bounds()
    diagonal = np.linalg.norm(upper - lower)
    sigma = NOISE_FRACTION * diagonal

    directions = scanner_rays(position, SCANNER_TARGET, SCANNER_UP,
                              IMAGE_SIZE, VERTICAL_FOV_DEGREES)
    centre = 0.5 * (lower + upper)
    radius = 0.5 * diagonal
    distance = np.linalg.norm(centre - position)
    hit, t = sphere_trace(position, directions, max(distance - radius, 0.0),
                          distance + radius, shape_lipschitz())
    directions = directions[hit]
    t = t[hit]

    # Drop returns at very grazing incidence, as a real scanner does.
    normals = statue_normal(position + t[:, None] * directions)
    facing = np.abs(np.einsum("ij,ij->i", normals, directions)) >= GRAZING_COS_LIMIT
    directions = directions[facing]
    t = t[facing]

    depth = t + rng.normal(0.0, sigma, size=t.shape)
    points = position + depth[:, None] * directions
    return points, depth, position, sigma, (lower, upper)


# --------------------------------------------------------------------------
# Output
# --------------------------------------------------------------------------

def make_polydata(points, depth, scanner_position):
    """Pack the scan into a vtkPolyData with one vertex cell per point."""
    n = len(points)
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float32), deep=True))

    offsets = numpy_to_vtkIdTypeArray(np.arange(n + 1, dtype=np.int64), deep=True)
    connectivity = numpy_to_vtkIdTypeArray(np.arange(n, dtype=np.int64), deep=True)
    verts = vtkCellArray()
    verts.SetData(offsets, connectivity)

    polydata = vtkPolyData()
    polydata.SetPoints(vtk_points)
    polydata.SetVerts(verts)

    depth_array = numpy_to_vtk(np.ascontiguousarray(depth, dtype=np.float32), deep=True)
    depth_array.SetName("Depth")
    polydata.GetPointData().AddArray(depth_array)
    polydata.GetPointData().SetActiveScalars("Depth")

    scanner = vtkDoubleArray()
    scanner.SetName("ScannerPosition")
    scanner.SetNumberOfComponents(3)
    scanner.InsertNextTuple3(*(float(x) for x in scanner_position))
    polydata.GetFieldData().AddArray(scanner)
    return polydata


def write_polydata(polydata, path):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(polydata)
    writer.SetDataModeToBinary()
    writer.SetCompressorTypeToZLib()
    if writer.Write() != 1:
        raise RuntimeError(f"could not write {path}")


def mean_spacing(polydata):
    """Mean distance from each point to its nearest other point."""
    locator = vtkStaticPointLocator()
    locator.SetDataSet(polydata)
    locator.BuildLocator()
    points = polydata.GetPoints()
    ids = vtkIdList()
    neighbours = np.empty(polydata.GetNumberOfPoints(), dtype=np.int64)
    for i in range(polydata.GetNumberOfPoints()):
        locator.FindClosestNPoints(2, points.GetPoint(i), ids)
        first, second = ids.GetId(0), ids.GetId(1)
        neighbours[i] = second if first == i else first
    xyz = np.array([points.GetPoint(i) for i in range(points.GetNumberOfPoints())])
    return float(np.linalg.norm(xyz - xyz[neighbours], axis=1).mean())


def print_stats(polydata, sigma, object_bounds, stream=sys.stdout):
    b = polydata.GetBounds()
    lower, upper = object_bounds
    print(f"points:           {polydata.GetNumberOfPoints()}", file=stream)
    print(f"scan bounds:      x [{b[0]:.4f}, {b[1]:.4f}]  y [{b[2]:.4f}, {b[3]:.4f}]  "
          f"z [{b[4]:.4f}, {b[5]:.4f}]", file=stream)
    print(f"object bbox diag: {np.linalg.norm(upper - lower):.4f}", file=stream)
    print(f"noise sigma:      {sigma:.5f} ({100 * NOISE_FRACTION:.2f}% of the object's "
          f"bounding-box diagonal, along each view ray)", file=stream)
    print(f"mean NN spacing:  {mean_spacing(polydata):.5f}", file=stream)


def main(argv=None):
    default_output = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scan.vtp")
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default=default_output,
                        help="output .vtp file (default: scan.vtp next to this script)")
    parser.add_argument("--stats", action="store_true",
                        help="print point count, bounds, noise sigma and mean spacing")
    args = parser.parse_args(argv)

    rng = np.random.default_rng(SEED)
    points, depth, position, sigma, object_bounds = virtual_scan(rng)
    polydata = make_polydata(points, depth, position)
    write_polydata(polydata, args.output)
    if args.stats:
        print_stats(polydata, sigma, object_bounds)
    return 0


if __name__ == "__main__":
    sys.exit(main())
