# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# Python, ParaView and packaging tests: the build tree's package with the
# environment the README gives (PYTHONPATH = the folder holding rbfknn/), in each
# interpreter a user may run; the plugin in pvpython, pvbatch and the GUI; the pvbatch
# tools; the CMake package from the build tree and after `cmake --install`.
set(rbfknn_python_path "${CMAKE_BINARY_DIR}/${RBFKNN_PYTHON_DESTINATION}")
set(temp_dir "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(baseline_dir "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
set(sample "${PROJECT_SOURCE_DIR}/Data/scan.vtp")
find_program(RBFKNN_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(RBFKNN_PVPYTHON NAMES pvpython)
find_program(RBFKNN_PVBATCH NAMES pvbatch)
find_program(RBFKNN_PARAVIEW NAMES paraview)

function (rbfknn_add_python_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "PYTHONPATH" "COMMAND;LABELS;PROPERTIES")
  if (NOT arg_PYTHONPATH)
    set(arg_PYTHONPATH "${rbfknn_python_path}")
  endif ()
  add_test(NAME "RBFKNN::${name}" COMMAND ${arg_COMMAND})
  # ParaView's interpreters open the X display even when they do not render: one at
  # a time with the rendering tests (ctest -j2 made the pvbatch image test abort).
  set_tests_properties("RBFKNN::${name}" PROPERTIES
    LABELS "RBFKNN;python;${arg_LABELS}"
    ENVIRONMENT "PYTHONPATH=${arg_PYTHONPATH};VTK_TESTING=1"
    RESOURCE_LOCK x_display
    ${arg_PROPERTIES})
endfunction ()

set(here "${CMAKE_CURRENT_SOURCE_DIR}")
if (RBFKNN_SYSTEM_PYTHON)
  rbfknn_add_python_test(PythonSystem COMMAND "${RBFKNN_SYSTEM_PYTHON}" "${here}/TestRBFKNNPython.py")
  rbfknn_add_python_test(PythonThreadsSystem
    COMMAND "${RBFKNN_SYSTEM_PYTHON}" "${here}/TestRBFKNNPythonThreads.py" LABELS threading)
endif ()
# The scripts that make the documentation's pictures run the GUI and take a while, so
# they are not run here: they must parse.
add_test(NAME "RBFKNN::PictureScriptsParse"
  COMMAND bash -c "bash -n \"$0\" && bash -n \"$1\"" "${PROJECT_SOURCE_DIR}/Scripts/paraview-gui-picture.sh"
    "${PROJECT_SOURCE_DIR}/Scripts/make-doc-pictures.sh")
if (RBFKNN_SYSTEM_PYTHON)
  add_test(NAME "RBFKNN::PictureScriptsCompile"
    COMMAND "${RBFKNN_SYSTEM_PYTHON}" -c "import ast, sys; [ast.parse(open(f).read(), f) for f in sys.argv[1:]]"
      "${PROJECT_SOURCE_DIR}/Scripts/paraview_gui_picture.py" "${PROJECT_SOURCE_DIR}/Scripts/png-clean.py")
  set_tests_properties("RBFKNN::PictureScriptsCompile" PROPERTIES LABELS "RBFKNN")
endif ()
set_tests_properties("RBFKNN::PictureScriptsParse" PROPERTIES LABELS "RBFKNN")
# Every path README.md and Documentation/*.md cite exists in the source tree.
set(pcd_args --data "${PROJECT_SOURCE_DIR}/Testing/Data/PCD" --temp "${temp_dir}/pcd")
if (RBFKNN_SYSTEM_PYTHON)
  rbfknn_add_python_test(PCDSystem COMMAND "${RBFKNN_SYSTEM_PYTHON}" "${here}/TestRBFKNNPCD.py"
    ${pcd_args})
endif ()
if (RBFKNN_BUILD_PARAVIEW_PLUGIN AND RBFKNN_PVPYTHON)
  rbfknn_add_python_test(PluginPCD COMMAND "${RBFKNN_PVPYTHON}" "${here}/TestRBFKNNPCD.py"
    ${pcd_args} --plugin "$<TARGET_FILE:RBFKNN>" LABELS plugin)
endif ()
# Files other programs wrote through read, smooth, decimate, write and read again.
set(round_trip_args --source "${PROJECT_SOURCE_DIR}" --temp "${temp_dir}/formats")
if (RBFKNN_SYSTEM_PYTHON)
  rbfknn_add_python_test(FormatsRoundTripSystem
    COMMAND "${RBFKNN_SYSTEM_PYTHON}" "${here}/TestRBFKNNFormatsRoundTrip.py" ${round_trip_args})
endif ()
if (RBFKNN_PVPYTHON)
  rbfknn_add_python_test(FormatsRoundTripPvpython
    COMMAND "${RBFKNN_PVPYTHON}" "${here}/TestRBFKNNFormatsRoundTrip.py" ${round_trip_args})
endif ()
# The text-cloud reader and writer from Python and through the plugin.
set(text_args --data "${PROJECT_SOURCE_DIR}/Testing/Data/Text" --temp "${temp_dir}/text")
if (RBFKNN_SYSTEM_PYTHON)
  rbfknn_add_python_test(TextSystem COMMAND "${RBFKNN_SYSTEM_PYTHON}" "${here}/TestRBFKNNText.py"
    ${text_args})
endif ()
if (RBFKNN_BUILD_PARAVIEW_PLUGIN AND RBFKNN_PVPYTHON)
  rbfknn_add_python_test(PluginText COMMAND "${RBFKNN_PVPYTHON}" "${here}/TestRBFKNNText.py"
    ${text_args} --plugin "$<TARGET_FILE:RBFKNN>" LABELS plugin)
endif ()
# The PLY reader and writer from Python, through the plugin and through the tool.
set(ply_args --data "${PROJECT_SOURCE_DIR}/Testing/Data/PLY" --temp "${temp_dir}/ply")
if (RBFKNN_SYSTEM_PYTHON)
  rbfknn_add_python_test(PLYSystem COMMAND "${RBFKNN_SYSTEM_PYTHON}" "${here}/TestRBFKNNPLY.py"
    ${ply_args})
endif ()
if (RBFKNN_BUILD_PARAVIEW_PLUGIN AND RBFKNN_PVPYTHON)
  rbfknn_add_python_test(PluginPLY COMMAND "${RBFKNN_PVPYTHON}" "${here}/TestRBFKNNPLY.py"
    ${ply_args} --plugin "$<TARGET_FILE:RBFKNN>" LABELS plugin)
endif ()
if (RBFKNN_SYSTEM_PYTHON AND RBFKNN_PVBATCH)
  rbfknn_add_python_test(ToolPLY COMMAND "${RBFKNN_SYSTEM_PYTHON}" "${here}/TestRBFKNNPLY.py"
    ${ply_args} --tool "${PROJECT_SOURCE_DIR}/Examples/rbfknn_tool.py" --pvbatch "${RBFKNN_PVBATCH}")
endif ()
if (RBFKNN_SYSTEM_PYTHON)
  rbfknn_add_python_test(DocLinks COMMAND "${RBFKNN_SYSTEM_PYTHON}" "${here}/TestRBFKNNDocLinks.py" "${PROJECT_SOURCE_DIR}")
endif ()
if (RBFKNN_PVPYTHON)
  rbfknn_add_python_test(PythonPvpython COMMAND "${RBFKNN_PVPYTHON}" "${here}/TestRBFKNNPython.py")
  rbfknn_add_python_test(PythonThreadsPvpython
    COMMAND "${RBFKNN_PVPYTHON}" "${here}/TestRBFKNNPythonThreads.py" LABELS threading)
endif ()
if (RBFKNN_PVBATCH)
  rbfknn_add_python_test(PythonPvbatch COMMAND "${RBFKNN_PVBATCH}" "${here}/TestRBFKNNPython.py")
  if (RBFKNN_SYSTEM_PYTHON)
    set(tool_mpi)
    if (MPIEXEC_EXECUTABLE)
      set(tool_mpi --mpiexec "${MPIEXEC_EXECUTABLE}")
    endif ()
    rbfknn_add_python_test(Tool COMMAND "${RBFKNN_SYSTEM_PYTHON}" "${here}/TestRBFKNNTool.py"
      --pvbatch "${RBFKNN_PVBATCH}" --tool "${PROJECT_SOURCE_DIR}/Examples/rbfknn_tool.py"
      --temp "${temp_dir}/tool" ${tool_mpi})
    # Every bad option, option combination and input file: refused, nothing written.
    rbfknn_add_python_test(ToolBadInput COMMAND "${RBFKNN_SYSTEM_PYTHON}"
      "${here}/TestRBFKNNToolBadInput.py" --pvbatch "${RBFKNN_PVBATCH}"
      --python "${RBFKNN_SYSTEM_PYTHON}"
      --tool "${PROJECT_SOURCE_DIR}/Examples/rbfknn_tool.py" --temp "${temp_dir}/tool-bad"
      ${tool_mpi} PROPERTIES TIMEOUT 900)
    rbfknn_add_python_test(ToolSizing COMMAND "${RBFKNN_SYSTEM_PYTHON}"
      "${here}/TestRBFKNNToolSizing.py" --pvbatch "${RBFKNN_PVBATCH}"
      --tool "${PROJECT_SOURCE_DIR}/Examples/rbfknn_tool.py" --data "${sample}"
      --temp "${temp_dir}/tool-sizing" ${tool_mpi})
  endif ()
  # Every ```sh and ```python block of README.md, as written (the set-up and the
  # consumer build are skipped: the test names them).
  if (RBFKNN_SYSTEM_PYTHON AND RBFKNN_BUILD_PARAVIEW_PLUGIN AND RBFKNN_PVPYTHON)
    rbfknn_add_python_test(ReadmeSnippets COMMAND "${RBFKNN_SYSTEM_PYTHON}"
      "${here}/TestRBFKNNReadmeSnippets.py" --source "${PROJECT_SOURCE_DIR}" --build "${CMAKE_BINARY_DIR}"
      --temp "${temp_dir}/readme" --pvpython "${RBFKNN_PVPYTHON}" --python "${RBFKNN_SYSTEM_PYTHON}"
      --plugin "$<TARGET_FILE:RBFKNN>" PROPERTIES TIMEOUT 900 PROCESSORS 2)
  endif ()
  # The README's main job, through the same tools, on the embedded sample.
  rbfknn_add_python_test(DemoTool COMMAND "${RBFKNN_PVBATCH}"
    "${PROJECT_SOURCE_DIR}/Examples/rbfknn_tool.py" "${sample}" "${temp_dir}/demo/scan_decimated.vtp"
    --smooth --iterations 4 --decimate --save-smoothed "${temp_dir}/demo/scan_smoothed.vtp"
    PROPERTIES FIXTURES_SETUP demo)
  rbfknn_add_python_test(DemoToolDistance COMMAND "${RBFKNN_PVBATCH}"
    "${PROJECT_SOURCE_DIR}/Examples/rbfknn_tool.py" "${sample}"
    "${temp_dir}/demo/scan_smoothed_distance.vtp" --smooth --iterations 4 --mapping distance
    PROPERTIES FIXTURES_SETUP demo)
  rbfknn_add_python_test(DemoPicture COMMAND "${RBFKNN_PVBATCH}"
    "${PROJECT_SOURCE_DIR}/Examples/render_clouds.py" "${sample}"
    "${temp_dir}/demo/scan_smoothed.vtp" "${temp_dir}/demo/scan_smoothed_distance.vtp"
    "${temp_dir}/demo/scan_decimated.vtp" --slab y --slab-width 0.01 --zoom 1.0 --point-size 3
    --titles "input,Tangent Plane (default),Distance (paper),Tangent Plane + decimated"
    --output "${temp_dir}/demo/scan_slices.png"
    LABELS rendering PROPERTIES FIXTURES_REQUIRED demo)
  # The normals picture of the README (Documentation/sample_normals.png).
  rbfknn_add_python_test(NormalsPicture COMMAND "${RBFKNN_PVBATCH}"
    "${PROJECT_SOURCE_DIR}/Examples/render_normals.py" "${sample}"
    --output "${temp_dir}/demo/scan_normals.png" LABELS rendering)
elseif (RBFKNN_SYSTEM_PYTHON)
  # Without ParaView the tool runs in Debian's python3 with plain VTK's vtkmodules.
  rbfknn_add_python_test(Tool COMMAND "${RBFKNN_SYSTEM_PYTHON}" "${here}/TestRBFKNNTool.py"
    --pvbatch "${RBFKNN_SYSTEM_PYTHON}" --tool "${PROJECT_SOURCE_DIR}/Examples/rbfknn_tool.py"
    --temp "${temp_dir}/tool")
  rbfknn_add_python_test(ToolBadInput COMMAND "${RBFKNN_SYSTEM_PYTHON}"
    "${here}/TestRBFKNNToolBadInput.py" --pvbatch "${RBFKNN_SYSTEM_PYTHON}"
    --tool "${PROJECT_SOURCE_DIR}/Examples/rbfknn_tool.py" --temp "${temp_dir}/tool-bad"
    PROPERTIES TIMEOUT 900)
endif ()

# Both filters under MPI, 1 to 4 pvbatch ranks (more ranks than cores: oversubscribed),
# against the serial run. Open MPI refuses root unless told; CI runs as root.
if (RBFKNN_PVBATCH AND MPIEXEC_EXECUTABLE)
  set(RBFKNN_MPIEXEC_FLAGS "--oversubscribe" CACHE STRING "Extra flags of the MPI tests' mpiexec")
  separate_arguments(mpi_flags UNIX_COMMAND "${RBFKNN_MPIEXEC_FLAGS}")
  foreach (ranks RANGE 1 4)
    # The serial answer (TestRBFKNNMPI.py), and the threads of each rank under the
    # ThreadingPolicy (TestRBFKNNMPIThreads.py, on 2 ranks and more).
    foreach (test IN ITEMS MPI MPIThreads)
      if (test STREQUAL "MPIThreads" AND ranks EQUAL 1)
        continue ()
      endif ()
      add_test(NAME "RBFKNN::${test}-${ranks}ranks"
        COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${mpi_flags}
          ${MPIEXEC_PREFLAGS} "${RBFKNN_PVBATCH}" --mpi --symmetric "${here}/TestRBFKNN${test}.py"
          ${MPIEXEC_POSTFLAGS})
      set_tests_properties("RBFKNN::${test}-${ranks}ranks" PROPERTIES
        LABELS "RBFKNN;python;mpi"
        ENVIRONMENT "PYTHONPATH=${rbfknn_python_path};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
        RESOURCE_LOCK x_display
        PROCESSORS ${ranks}
        TIMEOUT 300)
    endforeach ()
    # 8 ranks after a spatial redistribution, with an empty and an all-NaN piece.
    if (ranks EQUAL 4)
      add_test(NAME "RBFKNN::MPI-8ranks-redistributed"
        COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 8 ${mpi_flags}
          ${MPIEXEC_PREFLAGS} "${RBFKNN_PVBATCH}" --mpi --symmetric "${here}/TestRBFKNNMPI.py"
          --redistribute ${MPIEXEC_POSTFLAGS})
      set_tests_properties("RBFKNN::MPI-8ranks-redistributed" PROPERTIES
        LABELS "RBFKNN;python;mpi"
        ENVIRONMENT "PYTHONPATH=${rbfknn_python_path};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
        RESOURCE_LOCK x_display
        PROCESSORS 2
        TIMEOUT 600)
    endif ()
    # The plugin's proxies in a parallel pvbatch, after Distribute Points.
    if (RBFKNN_BUILD_PARAVIEW_PLUGIN AND ranks GREATER 1)
      add_test(NAME "RBFKNN::PluginMPI-${ranks}ranks"
        COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${mpi_flags}
          ${MPIEXEC_PREFLAGS} "${RBFKNN_PVBATCH}" --mpi "${here}/TestRBFKNNPluginMPI.py"
          --plugin "$<TARGET_FILE:RBFKNN>" --data "${sample}" ${MPIEXEC_POSTFLAGS})
      set_tests_properties("RBFKNN::PluginMPI-${ranks}ranks" PROPERTIES
        LABELS "RBFKNN;python;mpi;plugin"
        ENVIRONMENT "PYTHONPATH=${rbfknn_python_path};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
        RESOURCE_LOCK x_display
        PROCESSORS ${ranks}
        TIMEOUT 300)
    endif ()
  endforeach ()
endif ()

# The client/server path: pvpython connected to `mpiexec -n 2 pvserver` on loopback.
find_program(RBFKNN_PVSERVER NAMES pvserver)
if (RBFKNN_BUILD_PARAVIEW_PLUGIN AND RBFKNN_PVPYTHON AND RBFKNN_PVSERVER AND MPIEXEC_EXECUTABLE)
  add_test(NAME "RBFKNN::PluginPvserver-2ranks"
    COMMAND "${RBFKNN_PVPYTHON}" "${here}/TestRBFKNNPluginMPI.py"
      --plugin "$<TARGET_FILE:RBFKNN>" --data "${sample}"
      --pvserver "${MPIEXEC_EXECUTABLE}" "${RBFKNN_PVSERVER}")
  set_tests_properties("RBFKNN::PluginPvserver-2ranks" PROPERTIES
    LABELS "RBFKNN;python;mpi;plugin"
    ENVIRONMENT "PYTHONPATH=${rbfknn_python_path}"
    RESOURCE_LOCK x_display
    PROCESSORS 2
    TIMEOUT 300)
endif ()

if (RBFKNN_BUILD_PARAVIEW_PLUGIN)
  foreach (interpreter IN ITEMS PVPYTHON PVBATCH)
    if (RBFKNN_${interpreter})
      string(TOLOWER "${interpreter}" lower)
      rbfknn_add_python_test(PluginProperties-${lower} COMMAND "${RBFKNN_${interpreter}}"
        "${here}/TestRBFKNNPluginProperties.py" --plugin "$<TARGET_FILE:RBFKNN>" --data "${sample}"
        LABELS plugin)
    endif ()
  endforeach ()
  # The help pages the panels' "?" shows, in the .qch and embedded in the plugin.
  if (RBFKNN_PLUGIN_HELP_FILE AND RBFKNN_SYSTEM_PYTHON)
    rbfknn_add_python_test(PluginHelp COMMAND "${RBFKNN_SYSTEM_PYTHON}" "${here}/TestRBFKNNPluginHelp.py"
      --xml "${PROJECT_SOURCE_DIR}/ParaViewPlugin/RBFKNN.xml" --qch "${RBFKNN_PLUGIN_HELP_FILE}"
      --plugin "$<TARGET_FILE:RBFKNN>" LABELS plugin)
  endif ()
  # The LAS reader and writer through OpenDataFile and SaveData.
  if (RBFKNN_PVPYTHON)
    rbfknn_add_python_test(PluginLAS COMMAND "${RBFKNN_PVPYTHON}" "${here}/TestRBFKNNPluginLAS.py"
      --plugin "$<TARGET_FILE:RBFKNN>" --data "${PROJECT_SOURCE_DIR}/Testing/Data/LAS"
      --temp "${temp_dir}/plugin-las" LABELS plugin)
  endif ()
  if (RBFKNN_PVBATCH)
    rbfknn_add_python_test(PluginImage COMMAND "${RBFKNN_PVBATCH}"
      "${here}/TestRBFKNNPluginImage.py" --plugin "$<TARGET_FILE:RBFKNN>" --data "${sample}"
      -V "${baseline_dir}/TestRBFKNNPluginImage.png" -T "${temp_dir}"
      LABELS plugin rendering)
  endif ()
  if (RBFKNN_PARAVIEW)
    add_test(NAME "RBFKNN::PluginGui"
      COMMAND "${CMAKE_COMMAND}" -DPARAVIEW=${RBFKNN_PARAVIEW}
        "-DSCRIPT=${here}/TestRBFKNNGuiSmoke.py" "-DRESULT=${temp_dir}/gui/result.txt"
        -P "${here}/RunParaViewGui.cmake")
    file(MAKE_DIRECTORY "${temp_dir}/gui")
    set_tests_properties("RBFKNN::PluginGui" PROPERTIES
      LABELS "RBFKNN;plugin;rendering"
      RESOURCE_LOCK x_display
      ENVIRONMENT "RBFKNN_PLUGIN=$<TARGET_FILE:RBFKNN>;RBFKNN_DATA=${sample};RBFKNN_PARAMETERS=${PROJECT_SOURCE_DIR}/Documentation/Parameters.md;RBFKNN_RESULT=${temp_dir}/gui/result.txt")
  endif ()
endif ()

# The CMake package: a consumer built against the build tree, then an installation
# into a temporary prefix with the consumer built against it and the installed
# plugin and Python package loaded from it.
set(consumer "${PROJECT_SOURCE_DIR}/Examples/Consumer")
set(prefix "${temp_dir}/install")
add_test(NAME "RBFKNN::ConsumerBuildTree"
  COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${consumer}" "${temp_dir}/consumer-build-tree"
    --build-generator "${CMAKE_GENERATOR}" --build-noclean
    --build-options "-DRBFKNN_DIR=${CMAKE_BINARY_DIR}/${RBFKNN_CMAKE_DESTINATION}"
      -DCMAKE_BUILD_TYPE=Release
    --test-command rbfknn_consumer)
add_test(NAME "RBFKNN::Install"
  COMMAND "${CMAKE_COMMAND}" --install "${CMAKE_BINARY_DIR}" --prefix "${prefix}")
set_tests_properties("RBFKNN::Install" PROPERTIES FIXTURES_SETUP installed)
add_test(NAME "RBFKNN::ConsumerInstalled"
  COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${consumer}" "${temp_dir}/consumer-installed"
    --build-generator "${CMAKE_GENERATOR}" --build-noclean
    --build-options "-DRBFKNN_DIR=${prefix}/${RBFKNN_CMAKE_DESTINATION}" -DCMAKE_BUILD_TYPE=Release
    --test-command rbfknn_consumer)
set_tests_properties("RBFKNN::ConsumerBuildTree" "RBFKNN::Install" "RBFKNN::ConsumerInstalled"
  PROPERTIES LABELS "RBFKNN;package")
set_tests_properties("RBFKNN::ConsumerInstalled" PROPERTIES FIXTURES_REQUIRED installed)
if (RBFKNN_BUILD_PARAVIEW_PLUGIN AND RBFKNN_PVPYTHON)
  rbfknn_add_python_test(PluginInstalled COMMAND "${RBFKNN_PVPYTHON}"
    "${here}/TestRBFKNNPluginProperties.py"
    --plugin "${prefix}/${CMAKE_INSTALL_LIBDIR}/${RBFKNN_PLUGIN_SUBDIRECTORY}/RBFKNN/$<TARGET_FILE_NAME:RBFKNN>"
    --data "${sample}"
    PYTHONPATH "${prefix}/${RBFKNN_PYTHON_DESTINATION}"
    LABELS plugin package PROPERTIES FIXTURES_REQUIRED installed)
endif ()
