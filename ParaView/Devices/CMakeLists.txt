# SPDX-License-Identifier: BSD-3-Clause
# The files of Devices/, unchanged, linked as in the build against Debian's
# VTK (Devices/PhysCamDevicesSources.cmake lists them and what they link, once).
set(source "${PHYSCAM_SOURCE_DIR}/Devices")
include("${source}/PhysCamDevicesSources.cmake")
set(sources)
set(headers)
foreach (class IN LISTS physcam_devices_classes)
  list(APPEND sources "${source}/${class}.cxx")
  list(APPEND headers "${source}/${class}.h")
endforeach ()
foreach (name IN LISTS physcam_devices_sources)
  list(APPEND sources "${source}/${name}")
endforeach ()
vtk_module_add_module(PhysCamParaView::Devices
  SOURCES ${sources}
  HEADERS ${headers})
vtk_module_include(PhysCamParaView::Devices PUBLIC "$<BUILD_INTERFACE:${source}>")
physcam_devices_link(PhysCamParaView::Devices "${source}")
