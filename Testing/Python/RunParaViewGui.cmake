# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# Run the ParaView GUI on a script and check the result file it must write.
#   cmake -DPARAVIEW=... -DSCRIPT=... -DRESULT=... -P RunParaViewGui.cmake
file(REMOVE "${RESULT}")
execute_process(
  COMMAND "${PARAVIEW}" "--script=${SCRIPT}" --exit
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE  err
  TIMEOUT 300)
message("${out}${err}")
if (NOT EXISTS "${RESULT}")
  message(FATAL_ERROR "paraview exited (${status}) without writing ${RESULT}: the plugin or a filter is missing")
endif ()
file(READ "${RESULT}" line)
if (NOT line MATCHES "^ok [1-9][0-9]* [1-9][0-9]* [1-9][0-9]*")
  message(FATAL_ERROR "unexpected result: ${line}")
endif ()
message("paraview GUI: ${line}1 passed, 0 failed")
