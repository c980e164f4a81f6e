# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# The plugin wraps the module built by the top level (one module, every consumer)
# for ParaView's client-server layer and adds the server-manager XML.
paraview_add_plugin(RBFKNN
  VERSION             "${PROJECT_VERSION}"
  MODULES             RBFKNN::Filters
  SERVER_MANAGER_XML  RBFKNN.xml)

# ParaView 5.11's macros leave the help pages' commands without a dependency on the XML
# (and the .qch without one on the pages), so an edited Documentation text would not
# reach the "?" pages until a clean build: add both, where those commands exist under
# these names (other ParaView releases may name them otherwise).
if (NOT rbfknn_disable_plugin_help)
  set(rbfknn_help_dir "${CMAKE_CURRENT_BINARY_DIR}/paraview_help")
  get_source_file_property(rbfknn_pages "${rbfknn_help_dir}/RBFKNN_doc.xslt" GENERATED)
  get_source_file_property(rbfknn_qch "${rbfknn_help_dir}/RBFKNN.qch" GENERATED)
  if (rbfknn_pages AND rbfknn_qch)
    add_custom_command(OUTPUT "${rbfknn_help_dir}/RBFKNN_doc.xslt" APPEND
      DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/RBFKNN.xml")
    add_custom_command(OUTPUT "${rbfknn_help_dir}/RBFKNN.qch" APPEND
      DEPENDS "${rbfknn_help_dir}/RBFKNN_doc.xslt")
  endif ()
endif ()
