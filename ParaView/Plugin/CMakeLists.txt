# SPDX-License-Identifier: BSD-3-Clause
paraview_add_plugin(PhysCamParaView
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  SERVER_MANAGER_XML PhysCamFilters.xml
  MODULES PhysCamParaView::Interactor
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Interactor/vtk.module"
  MODULE_ARGS LIBRARY_NAME_SUFFIX "pv${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}")
