# SPDX-License-Identifier: BSD-3-Clause
# The client's side: the physical camera in every render view (an auto-start
# that follows the active view), its toolbar and its panel.
paraview_plugin_add_auto_start(
  CLASS_NAME pqPhysCamNavigation
  INTERFACES navigation_interfaces
  SOURCES navigation_sources)
paraview_plugin_add_toolbar(
  CLASS_NAME pqPhysCamToolBar
  INTERFACES toolbar_interfaces
  SOURCES toolbar_sources)
paraview_plugin_add_dock_window(
  CLASS_NAME pqPhysCamPanel
  DOCK_AREA Right
  INTERFACES panel_interfaces
  SOURCES panel_sources)

paraview_add_plugin(PhysCamParaView
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  SERVER_MANAGER_XML PhysCamFilters.xml
  UI_INTERFACES ${navigation_interfaces} ${toolbar_interfaces} ${panel_interfaces}
  SOURCES
    pqPhysCamNavigation.cxx pqPhysCamNavigation.h
    pqPhysCamToolBar.cxx pqPhysCamToolBar.h
    pqPhysCamPanel.cxx pqPhysCamPanel.h
    PhysCamXKeyState.cxx PhysCamXKeyState.h
    PhysCamProxyTargets.cxx PhysCamProxyTargets.h
    PhysCamCameraTrack.cxx PhysCamCameraTrack.h
    ${navigation_sources} ${toolbar_sources} ${panel_sources}
  MODULES PhysCamParaView::Interactor PhysCamParaView::Devices
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/../Interactor/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Devices/vtk.module"
  MODULE_ARGS LIBRARY_NAME_SUFFIX "pv${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}")
# The navigation drives the model of the plugin's own module, and ParaView's
# Qt classes (pqComponents comes with the UI interfaces).
target_link_libraries(PhysCamParaView PRIVATE PhysCamParaView::Interactor PhysCamParaView::Devices)
# The input pipeline's ranges (PhysCamInputPipeline.h) for the panel's device settings.
target_include_directories(PhysCamParaView PRIVATE
  $<TARGET_PROPERTY:PhysCamDeviceProtocols,INTERFACE_INCLUDE_DIRECTORIES>)
# X's key state, asked on a connection of the plugin's own (PhysCamXKeyState.h):
# how a release Qt calls real is told from X's autorepeat.
find_package(X11)
if (TARGET X11::xcb)
  target_link_libraries(PhysCamParaView PRIVATE X11::xcb)
  target_compile_definitions(PhysCamParaView PRIVATE PHYSCAM_HAVE_XCB)
endif ()
