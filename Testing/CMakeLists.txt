# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# The module's tests, added by vtk_module_build (the top level's TEST_DIRECTORY_NAME):
# the fuzz target and its replay, and the C++ tests. The Python, plugin and package
# tests and the benchmarks are added by the top level, after the plugin.
add_subdirectory(Fuzz)
if (RBFKNN_FUZZ)
  return () # the fuzz build needs nothing else
endif ()
add_subdirectory(Cxx)
