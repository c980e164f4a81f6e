# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""What the Python tests of the readers and writers share (TestRBFKNNPCD.py,
TestRBFKNNPLY.py, TestRBFKNNText.py)."""
import sys


def check(condition, what):
    """Exit 1 with `what` when `condition` does not hold."""
    if not condition:
        print(f"FAILED: {what}")
        sys.exit(1)


def reading(reader_class):
    """A function that reads a path with a new `reader_class` and returns its output."""
    def read(path):
        reader = reader_class()
        reader.SetFileName(path)
        reader.Update()
        return reader.GetOutput()
    return read
