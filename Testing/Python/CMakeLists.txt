# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# The Python package from the build tree, with the environment the README gives
# (PYTHONPATH = the folder holding rbfknn/), in each interpreter a user may run.
set(rbfknn_python_path "${CMAKE_BINARY_DIR}/${RBFKNN_PYTHON_DESTINATION}")
find_program(RBFKNN_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(RBFKNN_PVPYTHON NAMES pvpython)
find_program(RBFKNN_PVBATCH NAMES pvbatch)

function (rbfknn_add_python_test name interpreter script)
  add_test(NAME "RBFKNN::${name}"
    COMMAND ${interpreter} "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${ARGN})
  set_tests_properties("RBFKNN::${name}" PROPERTIES
    LABELS "RBFKNN;python"
    ENVIRONMENT "PYTHONPATH=${rbfknn_python_path};VTK_TESTING=1")
endfunction ()

if (RBFKNN_SYSTEM_PYTHON)
  rbfknn_add_python_test(PythonSystem "${RBFKNN_SYSTEM_PYTHON}" TestRBFKNNPython.py)
  rbfknn_add_python_test(ExampleDemo "${RBFKNN_SYSTEM_PYTHON}"
    ../../Examples/rbfknn_demo.py --input "${PROJECT_SOURCE_DIR}/Data/scan.vtp"
    --output-dir "${CMAKE_BINARY_DIR}/Testing/Temporary/rbfknn_demo" --iterations 1)
endif ()
if (RBFKNN_PVPYTHON)
  rbfknn_add_python_test(PythonPvpython "${RBFKNN_PVPYTHON}" TestRBFKNNPython.py)
endif ()
if (RBFKNN_PVBATCH)
  rbfknn_add_python_test(PythonPvbatch "${RBFKNN_PVBATCH}" TestRBFKNNPython.py)
endif ()
