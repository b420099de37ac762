# SPDX-License-Identifier: BSD-3-Clause
# The files of the Devices module and what it links, once: for its build
# against Debian's VTK (Devices/CMakeLists.txt) and against ParaView's
# (ParaView/Devices).
set(physcam_devices_classes vtkSpaceballDevice)
set(physcam_devices_sources
  PhysCamDeviceReader.cxx PhysCamHidBackend.cxx PhysCamSerialBackend.cxx PhysCamSpnavBackend.cxx
  PhysCamXWake.cxx PhysCamProfileFiles.cxx PhysCamPushedHid.cxx vtkSpaceballDeviceProfiles.cxx
  vtkSpaceballDeviceHidReports.cxx)
set(physcam_devices_private_headers PhysCamDeviceBackend.h PhysCamDeviceReader.h PhysCamXWake.h
  PhysCamProfileFiles.h PhysCamPushedHid.h vtkSpaceballDeviceInternals.h)

# physcam_devices_link(MODULE SOURCE_DIR): hidapi (Debian ships no CMake
# config: pkg-config), the hidraw backend by default so that spacenavd keeps
# working; libspnav when found; X (xcb) for waking the event loop; threads;
# and the protocols' library (the target PhysCamDeviceProtocols).
function (physcam_devices_link module source_dir)
  find_package(PkgConfig REQUIRED)
  set(PHYSCAM_HIDAPI_BACKEND "hidraw" CACHE STRING "hidapi backend: hidraw or libusb")
  set_property(CACHE PHYSCAM_HIDAPI_BACKEND PROPERTY STRINGS hidraw libusb)
  pkg_check_modules(PHYSCAM_HIDAPI REQUIRED IMPORTED_TARGET "hidapi-${PHYSCAM_HIDAPI_BACKEND}")
  find_path(PHYSCAM_SPNAV_INCLUDE_DIR spnav.h)
  find_library(PHYSCAM_SPNAV_LIBRARY spnav)
  vtk_module_link(${module} PRIVATE PhysCamDeviceProtocols PkgConfig::PHYSCAM_HIDAPI)
  vtk_module_definitions(${module} PRIVATE
    "PHYSCAM_HIDAPI_BACKEND=\"${PHYSCAM_HIDAPI_BACKEND}\"")
  if (PHYSCAM_SPNAV_INCLUDE_DIR AND PHYSCAM_SPNAV_LIBRARY)
    vtk_module_include(${module} PRIVATE "${PHYSCAM_SPNAV_INCLUDE_DIR}")
    vtk_module_link(${module} PRIVATE "${PHYSCAM_SPNAV_LIBRARY}")
    vtk_module_definitions(${module} PRIVATE PHYSCAM_HAVE_SPNAV)
  endif ()
  vtk_module_include(${module} PRIVATE "$<BUILD_INTERFACE:${source_dir}/Protocols>")
  # A device at rest wakes VTK's X event loop from its reader thread
  # (PhysCamXWake.h) instead of polling with a short timer.
  find_package(X11)
  if (X11_FOUND AND X11_xcb_FOUND)
    vtk_module_link(${module} PRIVATE X11::X11 X11::xcb)
    vtk_module_definitions(${module} PRIVATE PHYSCAM_HAVE_XCB)
  endif ()
  find_package(Threads REQUIRED)
  vtk_module_link(${module} PRIVATE Threads::Threads)
endfunction ()
