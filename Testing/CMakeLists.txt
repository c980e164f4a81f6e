# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
add_subdirectory(Fuzz)
if (RBFKNN_FUZZ)
  return () # the fuzz build needs nothing else
endif ()
add_subdirectory(Cxx)
add_subdirectory(Benchmarks)
if (RBFKNN_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
