# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# The plugin wraps the module built by the top level (one module, every consumer)
# for ParaView's client-server layer and adds the server-manager XML.
paraview_add_plugin(RBFKNN
  VERSION             "${PROJECT_VERSION}"
  MODULES             RBFKNN::Filters
  SERVER_MANAGER_XML  RBFKNN.xml)
