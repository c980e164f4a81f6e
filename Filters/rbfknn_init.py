"""RBFKNN: point-cloud denoising and decimation for VTK and ParaView.

Import the VTK classes from here, e.g. ``from rbfknn import vtkRBFKNNSmoothFilter``.
"""
from .RBFKNNFilters import *  # noqa: F401,F403
