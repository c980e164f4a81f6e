# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Comparing point sets whose order differs (the MPI tests' pieces against serial)."""


def sorted_points(data, *arrays):
    """The points of `data`, each followed by its values (all components) of the named
    point arrays, sorted."""
    columns = [data.GetPointData().GetArray(name) for name in arrays]
    return sorted(data.GetPoint(i) + tuple(v for c in columns for v in c.GetTuple(i))
                  for i in range(data.GetNumberOfPoints()))


def max_difference(a, b):
    """The largest difference between two equally long lists of tuples, or inf."""
    if len(a) != len(b):
        return float("inf")
    return max((abs(u - v) for p, q in zip(a, b) for u, v in zip(p, q)), default=0.0)
