# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# Whether the plugin embeds its help: ParaView's plugin macros turn the server-manager
# XML's Documentation elements into HTML pages, compile them into a Qt help file (.qch)
# and embed it in the plugin, which is what the "?" button of a panel shows. That needs
# Qt's help tools, and a Qt 5 ParaView (5.11; 5.13's macros skip the help with Qt 6).
# Without them the build goes on without the pages (the panels keep their tooltips)
# and says so, rather than failing inside ParaView's macros.
# Sets rbfknn_disable_plugin_help (for paraview_plugin_build) and RBFKNN_PLUGIN_HELP_FILE.
option(RBFKNN_PLUGIN_HELP "Embed the help pages of the plugin's filters, readers and writers (needs Qt's help tools)" ON)

set(rbfknn_plugin_help_missing)
set(rbfknn_plugin_help_impossible OFF)
if (RBFKNN_PLUGIN_HELP)
  # ParaView 5.11 builds with Qt 5; later releases name their Qt.
  set(rbfknn_qt "Qt5")
  if (PARAVIEW_QT_MAJOR_VERSION)
    set(rbfknn_qt "Qt${PARAVIEW_QT_MAJOR_VERSION}")
  endif ()
  if (NOT PARAVIEW_USE_QT)
    list(APPEND rbfknn_plugin_help_missing "a ParaView built with Qt")
  elseif (NOT rbfknn_qt STREQUAL "Qt5")
    # ParaView 5.13's paraview_add_plugin skips the help of a plugin built against a
    # Qt 6 ParaView (Debian 13's), with only an author warning (ParaView issue 19742):
    # nothing to install, so a status line rather than a warning.
    set(rbfknn_plugin_help_impossible ON)
    message(STATUS "RBFKNN: the plugin is built without its help pages: ParaView's macros "
      "build no plugin help against a Qt 6 ParaView (the panels' \"?\" shows ParaView's own help)")
  else ()
    find_package(${rbfknn_qt} QUIET COMPONENTS Help)
    set(rbfknn_qhelpgenerator)
    # The imported tool's file: IMPORTED_LOCATION, or that of one of its configurations.
    if (TARGET ${rbfknn_qt}::qhelpgenerator)
      get_target_property(rbfknn_qhelpgenerator ${rbfknn_qt}::qhelpgenerator IMPORTED_LOCATION)
      get_target_property(rbfknn_configs ${rbfknn_qt}::qhelpgenerator IMPORTED_CONFIGURATIONS)
      foreach (rbfknn_config IN LISTS rbfknn_configs)
        if (NOT rbfknn_qhelpgenerator)
          get_target_property(rbfknn_qhelpgenerator ${rbfknn_qt}::qhelpgenerator
            IMPORTED_LOCATION_${rbfknn_config})
        endif ()
      endforeach ()
    endif ()
    if (NOT ${rbfknn_qt}Help_FOUND OR NOT rbfknn_qhelpgenerator OR NOT EXISTS "${rbfknn_qhelpgenerator}")
      list(APPEND rbfknn_plugin_help_missing "${rbfknn_qt} Help with qhelpgenerator")
    endif ()
    # ParaView 5.11's and 5.13's macros transform the XML with Qt 5's xmlpatterns, and
    # stop the configuration when it is missing: look for it as they do, where they do.
    file(STRINGS "${ParaView_DIR}/ParaViewClient.cmake" rbfknn_uses_xmlpatterns REGEX "xmlpatterns")
    if (rbfknn_uses_xmlpatterns)
      find_program(qt_xmlpatterns_executable
        NAMES xmlpatterns-qt5 xmlpatterns
        HINTS "${Qt5_DIR}/../../../bin" "${Qt5_DIR}/../../../libexec/qt5/bin"
        DOC   "Path to xmlpatterns")
      mark_as_advanced(qt_xmlpatterns_executable)
      if (NOT qt_xmlpatterns_executable)
        list(APPEND rbfknn_plugin_help_missing "xmlpatterns")
      endif ()
    endif ()
  endif ()
  if (rbfknn_plugin_help_missing)
    string(REPLACE ";" ", " rbfknn_plugin_help_missing "${rbfknn_plugin_help_missing}")
    message(WARNING "RBFKNN: the plugin is built without its help pages (the panels' \"?\" "
      "shows ParaView's own help): missing ${rbfknn_plugin_help_missing}. Scripts/setup.sh "
      "installs what they need; -DRBFKNN_PLUGIN_HELP=OFF silences this.")
  endif ()
endif ()

if (RBFKNN_PLUGIN_HELP AND NOT rbfknn_plugin_help_missing AND NOT rbfknn_plugin_help_impossible)
  set(rbfknn_disable_plugin_help OFF)
  # Where paraview_add_plugin compiles the pages (its binary folder's paraview_help).
  set(RBFKNN_PLUGIN_HELP_FILE "${CMAKE_BINARY_DIR}/ParaViewPlugin/paraview_help/RBFKNN.qch")
else ()
  set(rbfknn_disable_plugin_help ON)
  set(RBFKNN_PLUGIN_HELP_FILE "")
endif ()
