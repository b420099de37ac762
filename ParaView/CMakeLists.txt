# SPDX-License-Identifier: BSD-3-Clause
# PhysCam for ParaView: the Interactor module built again, from the same
# sources, against the VTK that ParaView carries (Debian's ParaView 5.11 has
# VTK 9.2, and a library built against Debian's VTK 9.1 cannot be loaded into
# it), inside the PhysCamParaView plugin, and wrapped for pvpython as the
# package physcam_paraview. Its libraries have names of their own
# (libvtkPhysCamInteractor-pv5.11.so), so that they never meet the VTK 9.1
# build's. scripts/paraview-plugin configures it against ParaView's CMake
# package (see there for how it is found on Debian).
cmake_minimum_required(VERSION 3.16)
project(PhysCamParaView VERSION 0.1 LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
include(GNUInstallDirs)

find_package(ParaView 5.11 REQUIRED)
if (NOT PARAVIEW_USE_PYTHON)
  message(FATAL_ERROR "ParaView without Python: pvpython could not script the plugin")
endif ()
# A plugin is a shared module (a static one cannot be loaded).
set(BUILD_SHARED_LIBS ON)
set(PHYSCAM_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/..")

# The devices' protocols (plain C++, no VTK), for the Devices module.
add_subdirectory("${PHYSCAM_SOURCE_DIR}/Devices/Protocols" protocols)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS ${plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")

# The module for pvpython: physcam_paraview.vtkPhysCamInteractor.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
set(PHYSCAM_PARAVIEW_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
vtk_module_wrap_python(
  MODULES PhysCamParaView::Interactor
  TARGET PhysCamParaViewPython
  PYTHON_PACKAGE "physcam_paraview"
  MODULE_DESTINATION "${PHYSCAM_PARAVIEW_PYTHON_DESTINATION}"
  # Where the module's library is installed: the plugin's folder (the
  # Python module finds it there by its run path).
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/PhysCamParaView"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)
file(WRITE "${CMAKE_BINARY_DIR}/${PHYSCAM_PARAVIEW_PYTHON_DESTINATION}/physcam_paraview/__init__.py"
  "\"\"\"PhysCam built against ParaView's VTK, for pvpython.\"\"\"\n"
  "from physcam_paraview.vtkPhysCamInteractor import *  # noqa: F401,F403\n")
# The targets of ParaView's own objects (a light, a representation, the
# center of rotation), for pvpython and the Python shell.
# And a flight as a camera track of ParaView's animation.
foreach (script IN ITEMS targets animation)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Python/${script}.py"
    "${CMAKE_BINARY_DIR}/${PHYSCAM_PARAVIEW_PYTHON_DESTINATION}/physcam_paraview/${script}.py" COPYONLY)
endforeach ()
install(FILES "${CMAKE_BINARY_DIR}/${PHYSCAM_PARAVIEW_PYTHON_DESTINATION}/physcam_paraview/__init__.py"
  "${CMAKE_BINARY_DIR}/${PHYSCAM_PARAVIEW_PYTHON_DESTINATION}/physcam_paraview/targets.py"
  "${CMAKE_BINARY_DIR}/${PHYSCAM_PARAVIEW_PYTHON_DESTINATION}/physcam_paraview/animation.py"
  DESTINATION "${PHYSCAM_PARAVIEW_PYTHON_DESTINATION}/physcam_paraview")
