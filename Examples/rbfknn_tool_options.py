# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The rules of rbfknn_tool.py's command line, checked before any file is read: each
numeric option's range (the clamp of the filter property it sets, which would otherwise
clamp silently), finite numbers, the options that have no effect in the chosen mode, the
options that limit each other, and the output paths. validate() fills the defaults of the
options left out (the parser's defaults are None, so that "given" is known) and raises
UsageError with a message naming the option.

A new option joins DEFAULTS, RANGES when it is numeric, and the tuple of its stage
(SMOOTHING_OPTIONS, DECIMATION_OPTIONS) or a rule of RULES.
"""
import math
import os

OUTPUT_FORMATS = (".ply", ".pcd", ".las", ".vtp", ".xyz", ".csv")


class UsageError(Exception):
    """A command line the tool refuses (exit code 2)."""


INT_MAX = 2 ** 31 - 1


def iterations(text):
    """--iterations: "auto" (-1, the filter's AUTOMATIC_ITERATIONS) or a count."""
    return -1 if text.strip().lower() == "auto" else integer(text)


def integer(text):
    """An int option's value; 1e7 is accepted as 10000000, 2.5 is not an integer."""
    try:
        return int(text)
    except ValueError:
        value = float(text)  # a ValueError here is argparse's "invalid integer value"
        if not math.isfinite(value) or value != int(value):
            raise
        return int(value)


# The real defaults of the options whose parser default is None, so that "given on the
# command line" is known (an option given where it has no effect is an error).
DEFAULTS = {
    "precision": "input", "threading": "all-cores", "progress": "auto",
    "neighbors": 25, "iterations": -1, "kernel_size": 5, "sigma_scale": 1.0, "radius": 0.0,
    "initial_radius": 1e-6, "radius_step": 0.1, "mapping": "tangent-plane",
    "feature_angle": 20.0, "outliers": "count", "outlier_threshold": 3,
    "outlier_deviations": 3.0, "orientation": "none", "viewpoint": (0.0, 0.0, 0.0),
    "grid": (50, 50, 50), "support_neighbors": 25, "support_radius": 0.0,
    "radius_mode": "grid", "minimum_support": 1, "search_strategy": "binning",
    "voxel_size": None, "target_points": None,  # None: --grid sizes the grid
}

# The valid range of each numeric option: the clamp of the filter property it sets
# (vtkRBFKNNSmoothFilter.h, vtkGridDecimatePoints.h), which would otherwise clamp a
# value out of range silently. None: no bound but finite.
RANGES = {
    "neighbors": (1, INT_MAX), "iterations": (-1, 1000), "kernel_size": (1, 99),
    "sigma_scale": (1e-6, 1e6), "radius": (0.0, None), "initial_radius": (0.0, None),
    "radius_step": (1e-9, None), "feature_angle": (1.0, 89.0),
    "outlier_threshold": (0, INT_MAX), "outlier_deviations": (0.0, 1e6),
    "viewpoint": (None, None), "grid": (1, INT_MAX), "support_neighbors": (1, INT_MAX),
    "support_radius": (0.0, None), "minimum_support": (1, INT_MAX),
    "voxel_size": (0.0, None), "target_points": (1, None),  # voxel_size: > 0, check_grid_sizing
}

SMOOTHING_OPTIONS = (
    "neighbors", "iterations", "kernel_size", "sigma_scale", "radius", "mapping",
    "feature_preserving", "feature_angle", "outliers", "outlier_threshold",
    "outlier_deviations", "keep_outliers", "normals", "orientation", "viewpoint",
    "displacement", "outlier_flags", "save_outliers")
# A new decimation option joins this tuple, RANGES and DEFAULTS.
DECIMATION_OPTIONS = (
    "grid", "support_neighbors", "support_radius", "radius_mode", "minimum_support",
    "search_strategy", "voxel_size", "target_points")


class Plan:
    """What a command line does: the stages it runs and the modes they run in."""

    def __init__(self, args):
        a = args
        self.smooth, self.decimate = a.smooth, a.decimate
        self.moves = a.smooth and a.iterations != 0
        self.removes = self.moves and not a.keep_outliers
        self.count = a.outliers == "count"
        self.flags_outliers = self.moves or a.outlier_flags
        self.estimates = ((a.smooth and a.radius == 0.0) or
                          (a.decimate and a.support_radius == 0.0 and a.radius_mode == "density"))


# Each option given explicitly must pass every rule naming it, in this order: (options,
# whether they have an effect in the plan, what the message says when they have none).
RULES = [
    (SMOOTHING_OPTIONS, lambda p, a: p.smooth, "is a smoothing option: add --smooth"),
    (DECIMATION_OPTIONS, lambda p, a: p.decimate, "is a decimation option: add --decimate"),
    (("initial_radius", "radius_step"), lambda p, a: p.estimates,
     "has no effect: no density radius is estimated (the smoothing's needs --radius 0, "
     "the decimation's --radius-mode density and --support-radius 0)"),
    (("kernel_size", "sigma_scale", "mapping"), lambda p, a: p.moves,
     "has no effect with --iterations 0 (no point moves)"),
    (("feature_preserving",), lambda p, a: p.moves and a.mapping == "tangent-plane",
     "needs --mapping tangent-plane and --iterations 1 or more"),
    (("feature_angle",), lambda p, a: a.feature_preserving, "needs --feature-preserving"),
    (("outlier_threshold",), lambda p, a: p.count, "needs --outliers count (the default)"),
    (("outlier_deviations",), lambda p, a: not p.count, "needs --outliers statistical"),
    (("outliers", "outlier_threshold", "outlier_deviations"), lambda p, a: p.flags_outliers,
     "has no effect with --iterations 0 unless --outlier-flags shows the outliers"),
    (("keep_outliers",), lambda p, a: p.moves,
     "has no effect with --iterations 0 (no outlier is removed)"),
    (("outlier_flags",), lambda p, a: a.keep_outliers or not p.moves,
     "needs --keep-outliers (with the outliers removed, every kept point's flag is 0)"),
    (("orientation",), lambda p, a: a.normals, "needs --normals"),
    (("viewpoint",), lambda p, a: a.orientation == "viewpoint", "needs --orientation viewpoint"),
    (("radius_mode",), lambda p, a: a.support_radius == 0.0,
     "has no effect with --support-radius above 0"),
    (("save_smoothed",), lambda p, a: p.smooth and p.decimate,
     "needs both --smooth and --decimate"),
    (("save_outliers",), lambda p, a: p.removes,
     "needs outliers removed: --iterations 1 or more and no --keep-outliers"),
]


def option(dest):
    return "--" + dest.replace("_", "-")


def fill_defaults(args):
    """The set of options given on the command line; the others get their defaults."""
    given = set()
    for dest, value in vars(args).items():
        if dest in DEFAULTS and value is None:
            setattr(args, dest, DEFAULTS[dest])
        elif value is not None and value is not False:
            given.add(dest)
    return given


def bound(value):
    return str(value) if isinstance(value, int) else f"{value:g}"


def check_ranges(args, given):
    for dest, (low, high) in RANGES.items():
        if dest not in given:
            continue
        values = getattr(args, dest)
        for value in values if isinstance(values, (list, tuple)) else [values]:
            kind = "an integer" if isinstance(value, int) else "a number"
            if isinstance(value, float) and not math.isfinite(value):
                raise UsageError(f"{option(dest)} {value}: must be a finite number")
            if (low is not None and value < low) or (high is not None and value > high):
                span = (f"from {bound(low)} to {bound(high)}" if high is not None else
                        f"of at least {bound(low)}")
                raise UsageError(f"{option(dest)} {value}: out of range, must be {kind} {span}")


def check_values(args, given, plan, matrix_side):
    """The options that limit each other: the cases the filters would clamp, warn about
    or turn into an empty output."""
    if "kernel_size" in given and args.kernel_size % 2 == 0:
        raise UsageError(f"--kernel-size {args.kernel_size}: must be odd (the mask has a centre cell)")
    side = matrix_side(args.neighbors)
    if "kernel_size" not in given:
        args.kernel_size = min(args.kernel_size, side)  # the default fits any k, unwarned
    elif args.kernel_size > side:
        raise UsageError(f"--kernel-size {args.kernel_size}: at most the mapping matrix side {side} "
                f"of --neighbors {args.neighbors}")
    if plan.removes and plan.count and args.neighbors < args.outlier_threshold:
        raise UsageError(f"--neighbors {args.neighbors} is below --outlier-threshold "
                f"{args.outlier_threshold}: every point would be removed as an outlier")
    if plan.decimate and args.minimum_support > args.support_neighbors:
        raise UsageError(f"--minimum-support {args.minimum_support} is above --support-neighbors "
                f"{args.support_neighbors}: no node could keep a point")


def check_grid_sizing(args, given):
    """--grid, --voxel-size and --target-points each size the grid: one at most. A single
    --voxel-size value is every axis's."""
    sizing = [option(dest) for dest in ("grid", "voxel_size", "target_points") if dest in given]
    if len(sizing) > 1:
        raise UsageError(f"{' and '.join(sizing)} are mutually exclusive: give one of --grid, "
                         "--voxel-size and --target-points")
    if args.voxel_size is not None:
        if len(args.voxel_size) not in (1, 3):
            raise UsageError(f"--voxel-size takes 1 or 3 values, not {len(args.voxel_size)}")
        if not all(math.isfinite(v) and v > 0 for v in args.voxel_size):
            raise UsageError(f"--voxel-size {' '.join(f'{v:g}' for v in args.voxel_size)}: each "
                             "value must be finite and greater than 0")
        if len(args.voxel_size) == 1:
            args.voxel_size = args.voxel_size * 3


def same_file(a, b):
    if os.path.exists(a) and os.path.exists(b):
        return os.path.samefile(a, b)
    return os.path.realpath(a) == os.path.realpath(b)


def check_paths(args, given):
    """The output files: a known format, none the same as another, and the input replaced
    only with --overwrite."""
    if args.output is None and not args.info:
        raise UsageError("the output file is missing (only --info runs without one)")
    outputs = [(name, path) for name, path in (("output", args.output),
                                               ("--save-smoothed", args.save_smoothed),
                                               ("--save-outliers", args.save_outliers)) if path]
    for name, path in outputs:
        if os.path.splitext(path)[1].lower() not in OUTPUT_FORMATS:
            raise UsageError(f"{path}: unknown output format (use .ply, .pcd, .las, .vtp, .xyz or .csv)")
    for i, (name, path) in enumerate(outputs):
        for other, other_path in outputs[i + 1:]:
            if same_file(path, other_path):
                raise UsageError(f"{path}: {name} and {other} name the same file")
    replaces = args.output is not None and same_file(args.input, args.output)
    if replaces and "overwrite" not in given:
        raise UsageError(f"{args.output}: the output is the input file; add --overwrite to replace it")
    if "overwrite" in given and not replaces:
        raise UsageError("--overwrite has no effect: the output is not the input file")
    for name, path in outputs[1:]:
        if same_file(args.input, path):
            raise UsageError(f"{path}: {name} names the input file")


def validate(args, matrix_side):
    """Every option checked before anything is read or written; a usage error exits 2."""
    given = fill_defaults(args)
    if not args.smooth and not args.decimate:
        # With neither stage named, smoothing runs; --info reports on both.
        args.smooth = True
        args.decimate = args.info
    plan = Plan(args)
    check_grid_sizing(args, given)
    check_ranges(args, given)
    for options, effective, reason in RULES:
        for dest in options:
            if dest in given and not effective(plan, args):
                raise UsageError(f"{option(dest)} {reason}")
    check_values(args, given, plan, matrix_side)
    check_paths(args, given)
    # A --viewpoint typed wins over the scanner position the data may carry.
    args.use_scanner_position = "viewpoint" not in given
    return plan
